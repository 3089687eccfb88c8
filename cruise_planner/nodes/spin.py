# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Running a node until SIGINT or SIGTERM, cleanly, every time.

rclpy's own signal handlers are off; the flag of ``stop_signals`` ends the spinning, which
goes in short slices (why: docs/design-notes.md, "Nodes").
"""

import sys
from typing import Callable, List, Optional

from cruise_planner.nodes import stop_signals
import rclpy
from rclpy.executors import MultiThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

SPIN_SLICE_S = 0.25


def run_node(node_factory: Callable[[], Node], args: Optional[List[str]] = None,
             threads: int = 4) -> int:
    """
    Create a node with node_factory(), spin it until a signal, destroy it; exit code.

    The node may define ``close()``, called after spinning stops and before destruction
    (for example to flush and close files). A node that fails to start (bad parameters)
    gives exit code 2 after its error is printed. A SIGINT/SIGTERM received at any time since
    ``stop_signals.install()`` (the console entry points call it first of all) stops the node.
    """
    stop = stop_signals.install()
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    node = None
    executor = None
    try:
        try:
            node = node_factory()
        except (ValueError, RuntimeError) as error:
            print(f'error: {error}', file=sys.stderr)
            return 2
        executor = MultiThreadedExecutor(num_threads=threads)
        executor.add_node(node)
        while not stop.is_set() and rclpy.ok():
            executor.spin_once(timeout_sec=SPIN_SLICE_S)
    finally:
        if node is not None and hasattr(node, 'close'):
            node.close()
        if executor is not None:
            executor.shutdown(timeout_sec=2.0)
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
        stop_signals.restore()
    return 0
