# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
What the nodes publish on ``/diagnostics``: the planner's request figures, the logger's health.

:class:`PlannerStatistics` counts the planner's answers by outcome (thread-safe; one call per
answered request or rejected goal) and keeps two windows of the last N: the outcomes (for the
share of rejected requests) and the planning_time of the plans served (latency percentiles,
nearest rank). :func:`planner_status` and :func:`logger_status` turn figures into one
diagnostic_msgs/DiagnosticStatus each, named ``<node>: <task>`` with the keys of
:mod:`cruise_planner.interface`; :class:`DiagnosticsPublisher` publishes a node's status at
``DIAGNOSTICS_PERIOD_S``. The level rules are the status functions':

- planner: WARN when more than half of the last N requests were rejected (any error but
  CANCELED, which the client asked for), else OK;
- logger: ERROR when the bag cannot be written (the directory is not writable, or the last
  split failed and is being retried), WARN when the last CSV failed, else OK.
"""

import collections
import dataclasses
import socket
import threading
from typing import Callable, Dict, Optional

from builtin_interfaces.msg import Time
from cruise_planner import interface
from cruise_planner.interface import ErrorCode, LoggerDiagnosticKey, PlannerDiagnosticKey
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
import numpy as np
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup

#: Outcomes that are not a rejection: a plan served, a cancel the client asked for.
_NOT_REJECTED = (ErrorCode.NONE, ErrorCode.CANCELED)


def seconds_text(nanoseconds: Optional[int]) -> str:
    """Return nanoseconds as seconds with 9 decimals (exact), '' for None."""
    if nanoseconds is None:
        return ''
    sign = '-' if nanoseconds < 0 else ''
    whole, fraction = divmod(abs(int(nanoseconds)), 1_000_000_000)
    return f'{sign}{whole}.{fraction:09d}'


@dataclasses.dataclass(frozen=True)
class PlannerFigures:
    """A snapshot of the planner's answers."""

    requests: int
    plans_served: int
    failures: Dict[ErrorCode, int]
    busy_rejections: int
    inactive_rejections: int
    window: int
    outcomes_in_window: int
    rejected_in_window: int
    latency_samples: int
    latency_p50_ns: Optional[int]
    latency_p95_ns: Optional[int]

    @property
    def mostly_rejected(self) -> bool:
        """Whether more than half of the requests in the window were rejected."""
        return 2 * self.rejected_in_window > self.outcomes_in_window


class PlannerStatistics:
    """Counts of the planner's answers by outcome, and windows of the last ``window``."""

    def __init__(self, window: int):
        """Start with nothing counted; the windows hold the last ``window`` entries."""
        self._lock = threading.Lock()
        self._window = int(window)
        self._counts: collections.Counter = collections.Counter()
        self._outcomes: collections.deque = collections.deque(maxlen=self._window)
        self._latencies_ns: collections.deque = collections.deque(maxlen=self._window)

    def record(self, code: int, planning_time_ns: Optional[int] = None) -> None:
        """Count one answer; a plan served (NONE) adds its planning_time to the latencies."""
        code = ErrorCode(code)
        with self._lock:
            self._counts[code] += 1
            self._outcomes.append(code)
            if code == ErrorCode.NONE and planning_time_ns is not None:
                self._latencies_ns.append(int(planning_time_ns))

    def figures(self) -> PlannerFigures:
        """Return the counts now and the window's rejected share and latency percentiles."""
        with self._lock:
            counts = dict(self._counts)
            outcomes = list(self._outcomes)
            latencies = list(self._latencies_ns)
        p50 = p95 = None
        if latencies:
            # 'inverted_cdf' is the nearest-rank percentile: always one of the samples.
            p50, p95 = (int(v) for v in np.percentile(
                np.asarray(latencies, dtype=np.int64), [50, 95], method='inverted_cdf'))
        return PlannerFigures(
            requests=sum(counts.values()), plans_served=counts.get(ErrorCode.NONE, 0),
            failures={code: counts.get(code, 0) for code in interface.FAILURE_CODES},
            busy_rejections=counts.get(ErrorCode.BUSY, 0),
            inactive_rejections=counts.get(ErrorCode.INACTIVE, 0),
            window=self._window, outcomes_in_window=len(outcomes),
            rejected_in_window=sum(1 for code in outcomes if code not in _NOT_REJECTED),
            latency_samples=len(latencies), latency_p50_ns=p50, latency_p95_ns=p95)


def _values(pairs):
    return [KeyValue(key=str(key), value=str(value)) for key, value in pairs]


def planner_status(node_name: str, hardware_id: str, figures: PlannerFigures, state: str,
                   managed: bool, active_plans: int) -> DiagnosticStatus:
    """Return the planner's DiagnosticStatus (level rule: module docstring)."""
    key = PlannerDiagnosticKey
    if figures.mostly_rejected:
        level = DiagnosticStatus.WARN
        message = (f'rejecting most requests: {figures.rejected_in_window} of the last '
                   f'{figures.outcomes_in_window}')
    else:
        level = DiagnosticStatus.OK
        message = 'serving' if state == 'active' else f'{state}: not serving requests'
    values = [
        (key.STATE, state), (key.MANAGED, str(bool(managed)).lower()),
        (key.REQUESTS, figures.requests), (key.PLANS_SERVED, figures.plans_served),
        *((interface.failure_key(code), count) for code, count in figures.failures.items()),
        (key.BUSY_REJECTIONS, figures.busy_rejections),
        (key.INACTIVE_REJECTIONS, figures.inactive_rejections),
        (key.ACTIVE_PLANS, active_plans), (key.WINDOW, figures.window),
        (key.REJECTED_IN_WINDOW, figures.rejected_in_window),
        (key.LATENCY_SAMPLES, figures.latency_samples),
        (key.LATENCY_P50_S, seconds_text(figures.latency_p50_ns)),
        (key.LATENCY_P95_S, seconds_text(figures.latency_p95_ns)),
    ]
    return DiagnosticStatus(level=level, name=f'{node_name}: {interface.PLANNER_DIAGNOSTIC_TASK}',
                            message=message, hardware_id=hardware_id, values=_values(values))


@dataclasses.dataclass(frozen=True)
class LoggerHealth:
    """A snapshot of the logger's recording."""

    messages_recorded: int
    bytes_recorded: int
    messages_pending: int
    messages_dropped: int
    bag: str
    free_disk_bytes: Optional[int]
    last_write_error: str
    #: Why the bag cannot be written now (directory or last split), None if it can.
    bag_problem: Optional[str]
    #: Whether the last CSV could not be written.
    csv_failing: bool


def logger_status(node_name: str, hardware_id: str, health: LoggerHealth) -> DiagnosticStatus:
    """Return the logger's DiagnosticStatus (level rule: module docstring)."""
    key = LoggerDiagnosticKey
    if health.bag_problem is not None:
        level, message = DiagnosticStatus.ERROR, f'cannot write the bag: {health.bag_problem}'
    elif health.csv_failing:
        level, message = DiagnosticStatus.WARN, f'cannot write a CSV: {health.last_write_error}'
    else:
        level, message = DiagnosticStatus.OK, 'recording'
    free = '' if health.free_disk_bytes is None else health.free_disk_bytes
    values = [
        (key.MESSAGES_RECORDED, health.messages_recorded),
        (key.BYTES_RECORDED, health.bytes_recorded),
        (key.MESSAGES_PENDING, health.messages_pending),
        (key.MESSAGES_DROPPED, health.messages_dropped),
        (key.BAG, health.bag), (key.FREE_DISK_BYTES, free),
        (key.LAST_WRITE_ERROR, health.last_write_error),
    ]
    return DiagnosticStatus(level=level, name=f'{node_name}: {interface.LOGGER_DIAGNOSTIC_TASK}',
                            message=message, hardware_id=hardware_id, values=_values(values))


def diagnostic_array(stamp: Time, *statuses: DiagnosticStatus) -> DiagnosticArray:
    """Return a DiagnosticArray of the statuses, its header stamped (builtin_interfaces/Time)."""
    array = DiagnosticArray(status=list(statuses))
    array.header.stamp = stamp
    return array


class DiagnosticsPublisher:
    """
    Publishes one node's DiagnosticStatus on ``/diagnostics`` every ``DIAGNOSTICS_PERIOD_S``.

    ``status_of(node_name, hardware_id)`` returns the status now (:func:`planner_status`,
    :func:`logger_status`); the name is the node's fully qualified name without the leading
    slash, the hardware id the host name. The stamp is taken before the status, so the
    figures count everything done before it. A failure is logged, never raised: a node must
    not die of its diagnostics.
    """

    def __init__(self, node, status_of: Callable[[str, str], DiagnosticStatus]):
        """Create the publisher and its timer (a callback group of its own) on node."""
        self._node = node
        self._status_of = status_of
        self._hardware_id = socket.gethostname()
        self._node_name = node.get_fully_qualified_name().lstrip('/')
        self._publisher = node.create_publisher(
            DiagnosticArray, interface.DIAGNOSTICS_TOPIC, interface.diagnostics_qos())
        self._timer = node.create_timer(interface.DIAGNOSTICS_PERIOD_S, self.publish,
                                        callback_group=MutuallyExclusiveCallbackGroup())

    def publish(self) -> None:
        """Publish the status now."""
        try:
            stamp = self._node.get_clock().now().to_msg()
            status = self._status_of(self._node_name, self._hardware_id)
            self._publisher.publish(diagnostic_array(stamp, status))
        except Exception as error:  # noqa: B902 - the node must never die of diagnostics
            self._node.get_logger().error(f'diagnostics: {error!r}')
