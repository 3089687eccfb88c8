# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The cap on concurrent plans: a planner process started with max_concurrent_requests:=1.

Past the cap a service request is answered at once with BUSY (not queued, not lost) and an
action goal is rejected at once; a cancelled goal frees its slot at once.
"""

import time

from action_msgs.msg import GoalStatus
from cruise_planner.nodes.processes import EVENT_TIMEOUT_S
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.srv import PlanRoute
import pytest

pytestmark = pytest.mark.timeout(90)


@pytest.fixture(scope='module')
def planner(start_planner):
    return start_planner('-p', 'max_concurrent_requests:=1')


@pytest.fixture(scope='module')
def client(planner, make_client):
    client = make_client('limits_client')
    client.wait_ready(processes=[planner])
    return client


def wait(client, future, timeout_s, planner, what):
    """Wait for a future; on a timeout, fail with the planner's log."""
    try:
        return client.result(future, timeout_s, what)
    except TimeoutError as error:
        raise AssertionError(f'{error}; planner log:\n{planner.output()[-4000:]}') from None


def start_long_goal(client, tools):
    """Send a long goal and wait until it is integrating (first feedback)."""
    feedback = []
    handle = client.send_goal(tools.long_request(PlanRouteAction.Goal), feedback)
    assert tools.wait_until(lambda: feedback, EVENT_TIMEOUT_S), 'no feedback from the long goal'
    return handle, feedback


def test_second_long_request_past_the_cap_is_busy(client, tools, planner):
    handle, _ = start_long_goal(client, tools)
    first = client.result_async(handle)
    started = time.monotonic()
    second = client.call(tools.long_request(route_id='second'))
    busy_after_s = time.monotonic() - started
    assert not first.done(), 'the first plan ended before the second request was answered'
    assert not second.success
    assert second.error_code == PlanRoute.Response.BUSY, second.message
    assert 'max_concurrent_requests' in second.message
    # An action goal past the cap is rejected in the goal callback (GOAL_REJECTED, as nav2
    # does), at once: never accepted and then aborted.
    sent = time.monotonic()
    third = wait(client, client.send_goal_async(
        tools.long_request(PlanRouteAction.Goal, route_id='third')), EVENT_TIMEOUT_S, planner,
        'the goal response past the cap')
    rejected_after_s = time.monotonic() - sent
    assert not third.accepted
    assert not first.done(), 'the first plan ended before the goal past the cap was answered'
    assert rejected_after_s < 0.5, rejected_after_s
    assert 'goal rejected: BUSY' in planner.output()
    answer = wait(client, first, 60.0, planner, 'long result')
    assert answer.status == GoalStatus.STATUS_SUCCEEDED, answer.result.message
    assert busy_after_s < 0.5, busy_after_s
    # The slot is free again once the plan is done.
    after = client.call(PlanRoute.Request())
    assert after.success, after.message


def test_cancelled_goal_frees_its_slot_at_once(client, tools):
    handle, _ = start_long_goal(client, tools)
    client.result(client.cancel_async(handle), EVENT_TIMEOUT_S)
    answer = client.result(client.result_async(handle), EVENT_TIMEOUT_S)
    assert answer.status == GoalStatus.STATUS_CANCELED
    # With a cap of 1, BUSY here would mean the cancelled goal still held the planner.
    response = client.call(PlanRoute.Request())
    assert response.success, f'{response.error_code}: {response.message}'
