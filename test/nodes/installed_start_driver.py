# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Run by test_installed_start.py inside a network namespace of its own (``unshare -n``).

Starts ``.venv/bin/planner_node`` and ``.venv/bin/logger_node`` with an environment of PATH
and HOME only (no AMENT_PREFIX_PATH, no ROS variables: the namespace, which has only its own
loopback, keeps them apart from every other ROS process on the machine), plans once through
the service, waits for the plan on disk, stops both with SIGINT and prints one JSON line:
exit codes, the nodes' environment as the kernel has it, their output, and what a test
subscriber received. Usage: ``installed_start_driver.py IP_PROGRAM OUTPUT_DIR LOG_DIR``.
"""

import json
import os
from pathlib import Path
import signal
import subprocess
import sys

from cruise_planner.nodes.processes import EVENT_TIMEOUT_S
from cruise_planner.nodes.processes import LOGGER_READY_LINE
from cruise_planner.nodes.processes import NodeProcess
import logger_fixtures as lf


def node_environment(pid):
    """Return the names of the variables in a running process's environment."""
    data = Path(f'/proc/{pid}/environ').read_bytes()
    return sorted(entry.split(b'=', 1)[0].decode() for entry in data.split(b'\0') if entry)


def main():
    """Start, plan, record, stop; print the result as one JSON line."""
    ip_program, output_dir, log_dir = sys.argv[1:4]
    subprocess.run([ip_program, 'link', 'set', 'lo', 'up'], check=True)
    env = {'PATH': os.environ['PATH'], 'HOME': os.environ['HOME']}
    planner = NodeProcess([lf.VENV_BIN / 'planner_node'], env, Path(log_dir) / 'planner.log',
                          'planner', cwd=log_dir)
    logger = NodeProcess([lf.VENV_BIN / 'logger_node', '--ros-args',
                          '-p', f'output_dir:={output_dir}'], env, Path(log_dir) / 'logger.log',
                         'logger', cwd=log_dir)
    client = None
    try:
        logger.wait_for_output(LOGGER_READY_LINE)
        environments = {'planner': node_environment(planner.pid),
                        'logger': node_environment(logger.pid)}
        client = lf.PlanClient(0)
        client.plan()
        lf.wait_for(lambda: lf.recorded_count(output_dir) >= lf.PER_PLAN, EVENT_TIMEOUT_S,
                    message='the plan on disk')
        codes = {'logger': logger.stop(signal.SIGINT), 'planner': planner.stop(signal.SIGINT)}
        print(json.dumps({'codes': codes, 'environments': environments,
                          'output': {'logger': logger.output(), 'planner': planner.output()},
                          'received': {topic: client.plain(topic) for topic in lf.TOPICS}}))
    finally:
        if client is not None:
            client.close()
        for process in (logger, planner):
            if process.alive():
                process.kill()


if __name__ == '__main__':
    main()
