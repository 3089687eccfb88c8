# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The planner's /diagnostics, seen from this process: counts by outcome, latency, level.

A planner process (unmanaged, ``diagnostics_window:=5``, ``max_concurrent_requests:=1``, a
small RK4 step so that the long route takes seconds) answers N good and M bad requests of
known outcomes; the status published after the last answer must count exactly those (as
differences from the status before them: the handshake's probes are counted too), its
latency percentiles must be the nearest-rank percentiles of the planning_time of the last 5
plans served (computed here from the results), and its level WARN exactly while more than
half of the last 5 requests were rejected.
"""

import math
import time

from cruise_planner import interface
from cruise_planner.interface import ErrorCode, PlannerDiagnosticKey as Key
from cruise_planner.nodes.processes import EVENT_TIMEOUT_S
from cruise_planner.nodes.processes import wait_until
from cruise_planner.testing.diagnostics import DiagnosticsMonitor, planner_status_name
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.srv import PlanRoute
from diagnostic_msgs.msg import DiagnosticStatus
import pytest

pytestmark = pytest.mark.timeout(120)

WINDOW = 5
LONG_ROUTE = ((25.2528, 55.3644), (1.3644, 103.9915))
NAME = planner_status_name()
OK = int.from_bytes(DiagnosticStatus.OK, 'little')
WARN = int.from_bytes(DiagnosticStatus.WARN, 'little')


@pytest.fixture(scope='module')
def planner(start_planner):
    return start_planner('-p', f'diagnostics_window:={WINDOW}', '-p',
                         'max_concurrent_requests:=1', '-p', 'rk4_max_step_s:=0.05')


@pytest.fixture(scope='module')
def client(planner, make_client):
    client = make_client('diagnostics_client')
    client.wait_ready(processes=[planner])
    return client


@pytest.fixture(scope='module')
def monitor(client):
    return DiagnosticsMonitor(client)


def quick(cls=PlanRoute.Request, **fields):
    """Return the default route with the adaptive integrator (milliseconds to plan)."""
    return cls(integrator='adaptive', **fields)


def long_goal():
    goal = PlanRouteAction.Goal(route_id='long', earth_models=['flat', 'sphere',
                                                               'rotating_sphere'])
    (goal.origin.latitude, goal.origin.longitude), (
        goal.destination.latitude, goal.destination.longitude) = LONG_ROUTE
    return goal


def nanoseconds(duration):
    return duration.sec * 10**9 + duration.nanosec


def nearest_rank(values, fraction):
    """Return the nearest-rank percentile, written out: the ceil(fraction * n)-th smallest."""
    ordered = sorted(values)
    return ordered[math.ceil(fraction * len(ordered)) - 1]


def status_after(monitor, planner, **conditions):
    """Return the first status stamped after now (with conditions on its values, if any)."""
    since = time.time()
    return monitor.wait_for(
        NAME, EVENT_TIMEOUT_S, lambda s: all(s.values[k] == str(v) for k, v in conditions.items()),
        stamped_after=since, processes=[planner])


def test_counts_latency_and_level_after_good_and_bad_requests(client, monitor, planner):
    before = status_after(monitor, planner)
    assert before.values[Key.STATE] == 'active' and before.values[Key.MANAGED] == 'false'
    assert before.values[Key.WINDOW] == str(WINDOW)
    served_ns = []
    for index in range(6):
        response = client.call(quick(route_id=f'good{index}'))
        assert response.success, response.message
        served_ns.append(nanoseconds(response.planning_time))
    for request, code in ((quick(mach=-2.0), ErrorCode.INVALID_REQUEST),
                          (quick(mass_kg=-5.0), ErrorCode.INVALID_REQUEST),
                          (quick(mach=0.1), ErrorCode.INFEASIBLE)):
        response = client.call(request)
        assert response.error_code == code, response.message

    # A long plan fills the planner (cap 1): two service requests BUSY, a goal rejected.
    feedback = []
    handle = client.send_goal(long_goal(), feedback)
    assert wait_until(lambda: feedback, EVENT_TIMEOUT_S, [planner], 'the long goal to start')
    status_after(monitor, planner, **{Key.ACTIVE_PLANS: 1})    # seen while it runs
    for _ in range(2):
        assert client.call(quick()).error_code == ErrorCode.BUSY
    assert not client.result(client.send_goal_async(quick(PlanRouteAction.Goal)),
                             EVENT_TIMEOUT_S).accepted
    answer = client.result(client.result_async(handle), 60.0)
    assert answer.result.success, answer.result.message
    served_ns.append(nanoseconds(answer.result.planning_time))

    after = status_after(monitor, planner)

    def grew(key):
        return after.number(key) - before.number(key)
    assert grew(Key.REQUESTS) == 6 + 3 + 1 + 3
    assert grew(Key.PLANS_SERVED) == 7
    assert grew(interface.failure_key(ErrorCode.INVALID_REQUEST)) == 2
    assert grew(interface.failure_key(ErrorCode.INFEASIBLE)) == 1
    assert grew(interface.failure_key(ErrorCode.CANCELED)) == 0
    assert grew(interface.failure_key(ErrorCode.INTERNAL)) == 0
    assert grew(Key.BUSY_REJECTIONS) == 3
    assert grew(Key.INACTIVE_REJECTIONS) == 0
    assert after.values[Key.ACTIVE_PLANS] == '0'
    # Latency: the planning_time of the last 5 plans served, to the nanosecond.
    last = served_ns[-WINDOW:]
    assert after.values[Key.LATENCY_SAMPLES] == str(WINDOW)
    assert round(after.number(Key.LATENCY_P50_S) * 1e9) == nearest_rank(last, 0.50)
    assert round(after.number(Key.LATENCY_P95_S) * 1e9) == nearest_rank(last, 0.95)
    assert nearest_rank(last, 0.95) == served_ns[-1]       # the long plan, the slowest
    # The last 5 requests: INFEASIBLE, BUSY, BUSY, BUSY (goal), the long plan: 4 rejected.
    assert after.values[Key.REJECTED_IN_WINDOW] == '4'
    assert after.level == WARN, after
    assert 'rejecting most requests' in after.message

    # Three good requests later only one of the last 5 was rejected: OK again.
    for index in range(3):
        assert client.call(quick(route_id=f'again{index}')).success
    recovered = status_after(monitor, planner)
    assert recovered.values[Key.REJECTED_IN_WINDOW] == '1'
    assert recovered.level == OK, recovered
    assert recovered.message == 'serving'


def test_published_once_a_second(monitor, planner):
    since = time.time()
    wait_until(lambda: len([s for s in monitor.statuses(NAME) if s.stamp_s > since]) >= 4,
               EVENT_TIMEOUT_S, [planner], 'four statuses')
    stamps = [s.stamp_s for s in monitor.statuses(NAME) if s.stamp_s > since][:4]
    periods = [b - a for a, b in zip(stamps, stamps[1:])]
    assert all(0.8 < period < 1.2 for period in periods), periods
