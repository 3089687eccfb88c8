# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
A /diagnostics subscriber for tests and tools: every status received, by name, with its stamp.

:class:`DiagnosticsMonitor` subscribes on the node of a
:class:`~cruise_planner.nodes.planner_client.PlanRouteClient` (spun by its thread). A status's
figures are taken after its header stamp (the nodes stamp first), so
:meth:`DiagnosticsMonitor.wait_for` with ``stamped_after`` (a ``time.time()`` taken once an
answer was received) returns a status that counts that answer.
"""

import threading
import time
from typing import Any, Callable, List, Optional, Sequence, Union

from cruise_planner import interface
from cruise_planner.nodes.processes import NodeProcess, wait_until
from diagnostic_msgs.msg import DiagnosticArray

NANOSECONDS_PER_SECOND = 1_000_000_000


def planner_status_name(planner_node: str = interface.PLANNER_NODE) -> str:
    """Return the DiagnosticStatus name of a planner node (``cruise_planner: planning``)."""
    return f'{planner_node.strip("/")}: {interface.PLANNER_DIAGNOSTIC_TASK}'


def logger_status_name(logger_node: str = interface.LOGGER_NODE) -> str:
    """Return the DiagnosticStatus name of a logger node (``cruise_logger: recording``)."""
    return f'{logger_node.strip("/")}: {interface.LOGGER_DIAGNOSTIC_TASK}'


class Received:
    """One DiagnosticStatus as received: its level, message, values, stamp and arrival."""

    def __init__(self, status, stamp_s, received_s):
        """Keep the status's fields as plain values (values as a dict of text)."""
        self.level = int.from_bytes(status.level, 'little') if isinstance(
            status.level, bytes) else int(status.level)
        self.name = status.name
        self.message = status.message
        self.hardware_id = status.hardware_id
        self.values = {pair.key: pair.value for pair in status.values}
        self.stamp_s = stamp_s
        self.received_s = received_s

    def number(self, key: str) -> Union[int, float]:
        """Return a value as an int (or float when it has a decimal point)."""
        text = self.values[key]
        return float(text) if '.' in text else int(text)

    def __repr__(self):
        """Show level, message and values."""
        return f'<{self.name} level {self.level} {self.message!r} {self.values}>'


class DiagnosticsMonitor:
    """Keeps every DiagnosticStatus received on /diagnostics."""

    def __init__(self, client):
        """Subscribe on client's node (under its spin lock)."""
        self._lock = threading.Lock()
        self._received = []
        with client.holding_lock():
            self.subscription = client.node.create_subscription(
                DiagnosticArray, interface.DIAGNOSTICS_TOPIC, self._on_array,
                interface.diagnostics_qos())

    def _on_array(self, array):
        now = time.monotonic()
        stamp_s = array.header.stamp.sec + array.header.stamp.nanosec / NANOSECONDS_PER_SECOND
        with self._lock:
            self._received.extend(Received(status, stamp_s, now) for status in array.status)

    def statuses(self, name: str) -> List['Received']:
        """Return the statuses of that name received so far, oldest first."""
        with self._lock:
            return [r for r in self._received if r.name == name]

    def latest(self, name: str) -> Optional['Received']:
        """Return the last status of that name received, or None."""
        found = self.statuses(name)
        return found[-1] if found else None

    def wait_for(self, name: str, timeout_s: float,
                 predicate: Callable[['Received'], Any] = lambda status: True,
                 stamped_after: Optional[float] = None,
                 processes: Sequence[NodeProcess] = ()) -> 'Received':
        """
        Wait for a status of that name that satisfies predicate; return it.

        Only statuses stamped after ``stamped_after`` (a ``time.time()``) count, when given.
        TimeoutError names the last status received; ProcessExited if one of ``processes``
        has exited.
        """
        def found() -> Optional['Received']:
            for status in reversed(self.statuses(name)):
                if stamped_after is not None and status.stamp_s <= stamped_after:
                    return None
                if predicate(status):
                    return status
            return None
        return wait_until(found, timeout_s, processes,
                          lambda: f'a {name!r} status as wanted; last: {self.latest(name)}')
