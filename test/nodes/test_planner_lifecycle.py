# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The managed planner (``planner_node --ros-args -p managed:=true``), driven from this process.

Each test starts its own planner process and drives it through the standard lifecycle_msgs
services ``~/change_state`` and ``~/get_state``, as nav2's lifecycle manager does, and looks
at it from outside only: service answers, action goal responses, the ROS graph, the plan
topics and /diagnostics. The planner runs with a small RK4 step (``rk4_max_step_s``), so
that the long route takes seconds while its messages stay small; the quick requests use the
adaptive integrator, which that step does not slow down.
"""

import itertools
import os
import signal
import time

from action_msgs.msg import GoalStatus
from cruise_planner import interface
from cruise_planner.nodes.environment import ros_environment
from cruise_planner.nodes.processes import EVENT_TIMEOUT_S
from cruise_planner.nodes.processes import start_planner, wait_until
from cruise_planner.testing.diagnostics import DiagnosticsMonitor, planner_status_name
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.msg import RouteSummary
from cruise_planner_msgs.srv import PlanRoute
from lifecycle_msgs.msg import Transition
import pytest
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient

pytestmark = pytest.mark.timeout(120)

CODES = PlanRoute.Response
MANAGED = ('-p', f'{interface.MANAGED_PARAMETER}:=true', '-p', 'rk4_max_step_s:=0.05')
#: Dubai - Singapore, every model, 30 s samples: ~2.6 s of RK4 at a 0.05 s step here.
LONG_ROUTE = ((25.2528, 55.3644), (1.3644, 103.9915))
_planner_numbers = itertools.count()


def quick(cls=PlanRoute.Request, route_id='quick'):
    """Return the default route with the adaptive integrator (milliseconds to plan)."""
    return cls(route_id=route_id, integrator='adaptive')


def long_goal(cls=PlanRouteAction.Goal, route_id='long'):
    request = cls(route_id=route_id, earth_models=['flat', 'sphere', 'rotating_sphere'])
    (request.origin.latitude, request.origin.longitude), (
        request.destination.latitude, request.destination.longitude) = LONG_ROUTE
    return request


def run_goal(client, goal, timeout_s=60.0):
    handle = client.send_goal(goal)
    answer = client.result(client.result_async(handle), timeout_s)
    return answer.status, answer.result


def nanoseconds(duration):
    return duration.sec * 10**9 + duration.nanosec


class Managed:
    """A managed planner process under a namespace of its own, with its client and monitor."""

    def __init__(self, planner, client, monitor, namespace):
        """Keep the four together."""
        self.planner, self.client, self.monitor, self.namespace = (
            planner, client, monitor, namespace)
        self.node = f'{namespace}/{interface.PLANNER_NODE}'

    def planning_services(self):
        """Return the planner's PlanRoute service and action services seen in the graph now."""
        names = self.client.node.get_service_names_and_types_by_node(
            interface.PLANNER_NODE, f'/{self.namespace}')
        return [name for name, _ in names if 'plan_route' in name]

    def expect_state(self, label):
        """Assert that the state seen through ~/get_state and on /diagnostics is label."""
        assert self.client.get_state() == label
        since = time.time()
        status = self.monitor.wait_for(planner_status_name(self.node), EVENT_TIMEOUT_S,
                                       stamped_after=since, processes=[self.planner])
        assert status.values['state'] == label, status
        assert status.values['managed'] == 'true'


@pytest.fixture
def managed(ros_domain, make_client, tmp_path):
    """
    Return a starter of managed planners; each is stopped after the test.

    Each planner has its own namespace (so a stopped planner that lingers in the graph of the
    DDS discovery, up to its lease of ~20 s when its goodbye is lost, is never taken for the
    next one) and its own client.
    """
    started = []

    def start(*extra):
        namespace = f'lifecycle_{os.getpid()}_{next(_planner_numbers)}'
        planner = start_planner(ros_environment(ros_domain), tmp_path / f'{namespace}.log',
                                *MANAGED, '-r', f'__ns:=/{namespace}', *extra,
                                ready_line='')    # serves once activated: lifecycle waits
        started.append(planner)
        client = make_client(f'client_{namespace}',
                             planner_node=f'{namespace}/{interface.PLANNER_NODE}')
        client.wait_lifecycle_ready(processes=[planner])
        return Managed(planner, client, DiagnosticsMonitor(client), namespace)
    yield start
    for planner in started:
        assert planner.stop(signal.SIGINT, timeout_s=10.0) == 0, planner.output()[-3000:]


def test_configure_then_activate_then_a_plan_succeeds(managed):
    m = managed()
    client = m.client
    summaries = []
    with client.holding_lock():
        client.node.create_subscription(
            RouteSummary, interface.planner_endpoint(interface.SUMMARY_TOPIC, m.node),
            summaries.append, interface.plan_topic_qos())
    m.expect_state('unconfigured')
    time.sleep(1.0)                  # discovery has had time: no planning endpoints yet
    assert m.planning_services() == []

    assert client.change_state('configure')
    m.expect_state('inactive')
    client.wait_ready(processes=[m.planner])    # the endpoints exist; the handshake is answered
    refused = client.call(quick())
    assert (refused.success, refused.error_code) == (False, CODES.INACTIVE)
    assert 'inactive' in refused.message and 'activated' in refused.message, refused.message
    goal = client.result(client.send_goal_async(quick(PlanRouteAction.Goal)), EVENT_TIMEOUT_S)
    assert not goal.accepted

    assert client.change_state('activate')
    m.expect_state('active')
    before = time.monotonic()
    response = client.call(quick(route_id='served'))
    wall_ns = (time.monotonic() - before) * 1e9
    assert response.success, response.message
    assert [s.earth_model for s in response.summaries] == ['flat', 'rotating_sphere']
    # planning_time covers every model's integration and is within the round trip.
    planning_ns = nanoseconds(response.planning_time)
    assert sum(nanoseconds(s.planning_time) for s in response.summaries) <= planning_ns
    assert 0 < planning_ns < wall_ns
    status, result = run_goal(client, quick(PlanRouteAction.Goal, 'served_goal'))
    assert status == GoalStatus.STATUS_SUCCEEDED and result.success, result.message
    # Only the active node published: the plans served, none of the refused requests.
    assert wait_until(lambda: {s.route_id for s in summaries} == {'served', 'served_goal'},
                      EVENT_TIMEOUT_S, what='the summaries of the plans served')
    time.sleep(0.3)
    assert {s.route_id for s in summaries} == {'served', 'served_goal'}


def activated_with_a_long_goal(m):
    """Configure and activate a Managed planner, start a long goal: (client, goal handle)."""
    client = m.client
    assert client.change_state('configure') and client.change_state('activate')
    client.wait_ready(processes=[m.planner])
    feedback = []
    handle = client.send_goal(long_goal(), feedback)
    assert wait_until(lambda: feedback, EVENT_TIMEOUT_S, [m.planner], 'the long goal to start')
    return client, handle


def test_deactivate_refuses_new_requests_and_finishes_the_running_plan(managed):
    m = managed()
    client, handle = activated_with_a_long_goal(m)
    result_future = client.result_async(handle)
    deactivate = client.change_state_async(Transition.TRANSITION_DEACTIVATE)
    wait_until(lambda: client.get_state() == 'deactivating', EVENT_TIMEOUT_S, [m.planner],
               'the deactivating state')

    # Deactivating: a new request is refused at once with a clear message, a goal rejected.
    refused = client.call(quick())
    assert (refused.success, refused.error_code) == (False, CODES.INACTIVE)
    assert 'deactivating' in refused.message, refused.message
    goal = client.result(client.send_goal_async(quick(PlanRouteAction.Goal)), EVENT_TIMEOUT_S)
    assert not goal.accepted
    assert not result_future.done() and not deactivate.done(), 'the plan did not outlast us'

    # The running plan finishes and is delivered; the deactivation then completes.
    answer = client.result(result_future, 60.0)
    assert answer.status == GoalStatus.STATUS_SUCCEEDED, answer.result.message
    assert [s.earth_model for s in answer.result.summaries] == [
        'flat', 'sphere', 'rotating_sphere']
    assert client.result(deactivate, 30.0).success
    assert client.get_state() == 'inactive'
    refused = client.call(quick())
    assert refused.error_code == CODES.INACTIVE and 'inactive' in refused.message

    # Activated again: served.
    assert client.change_state('activate')
    response = client.call(quick())
    assert response.success, response.message


def test_a_deactivation_past_its_timeout_cancels_the_running_plan(managed):
    m = managed('-p', 'deactivate_timeout_s:=0.2')
    client, handle = activated_with_a_long_goal(m)
    started = time.monotonic()
    assert client.change_state('deactivate')
    deactivated_s = time.monotonic() - started
    answer = client.result(client.result_async(handle), EVENT_TIMEOUT_S)
    assert answer.status == GoalStatus.STATUS_ABORTED
    assert answer.result.error_code == CODES.CANCELED, answer.result.message
    assert deactivated_s < 2.0, deactivated_s        # 0.2 s, then the cancel at the next chunk
    assert 'cancelling them' in m.planner.output()
    assert client.change_state('activate')
    assert client.call(quick()).success


@pytest.mark.parametrize('transition', [
    'activate', 'deactivate', 'cleanup', Transition.TRANSITION_ACTIVATE,
    Transition.TRANSITION_ON_CONFIGURE_SUCCESS, 99, 'fly'], ids=str)
def test_an_invalid_transition_is_refused_and_the_node_keeps_running(managed, transition):
    m = managed()
    client = m.client
    assert not client.change_state(transition)
    assert client.get_state() == 'unconfigured'
    assert m.planner.alive()
    assert 'change_state refused' in m.planner.output()
    # ... and it still goes through its lifecycle and plans.
    assert client.change_state('configure') and client.change_state('activate')
    client.wait_ready(processes=[m.planner])
    assert client.call(quick()).success


def test_transitions_from_every_state(managed):
    """Refused where the state machine has no such transition; cleanup releases endpoints."""
    m = managed()
    client = m.client
    assert client.change_state('configure')
    for transition in ('configure', 'deactivate', Transition.TRANSITION_CONFIGURE):
        assert not client.change_state(transition), transition
    assert client.get_state() == 'inactive'
    assert client.change_state('activate')
    for transition in ('activate', 'configure', 'cleanup'):
        assert not client.change_state(transition), transition
    assert client.get_state() == 'active'
    client.wait_ready(processes=[m.planner])
    assert client.call(quick()).success

    assert client.change_state('deactivate') and client.change_state('cleanup')
    assert client.get_state() == 'unconfigured'
    assert wait_until(lambda: m.planning_services() == [], EVENT_TIMEOUT_S,
                      what='the planning endpoints to be released')
    summary_topic = interface.planner_endpoint(interface.SUMMARY_TOPIC, m.node)
    assert client.node.count_publishers(summary_topic) == 0
    # Configured again from scratch: served again.
    assert client.change_state('configure') and client.change_state('activate')
    client.wait_ready(processes=[m.planner])
    assert client.call(quick()).success

    assert client.change_state('shutdown')
    assert client.get_state() == 'finalized'
    assert not client.change_state('configure')
    assert client.get_state() == 'finalized'
    assert wait_until(lambda: m.planning_services() == [], EVENT_TIMEOUT_S,
                      what='the planning endpoints to be released at shutdown')
    assert m.planner.alive()


def test_configure_fails_on_a_bad_parameter_and_succeeds_once_it_is_fixed(managed):
    m = managed('-p', 'default_aircraft:=a380')
    client = m.client
    assert not client.change_state('configure')
    assert client.get_state() == 'unconfigured'
    assert wait_until(lambda: "invalid parameter 'default_aircraft'" in m.planner.output(),
                      EVENT_TIMEOUT_S)
    assert 'a380' in m.planner.output()
    parameters = AsyncParameterClient(client.node, m.node)
    assert parameters.wait_for_services(EVENT_TIMEOUT_S)
    result = client.result(parameters.set_parameters(
        [Parameter('default_aircraft', value='b747')]), EVENT_TIMEOUT_S).results[0]
    assert result.successful, result.reason
    assert client.change_state('configure') and client.change_state('activate')
    client.wait_ready(processes=[m.planner])
    response = client.call(quick())
    assert response.success and response.summaries[0].aircraft == 'b747'
