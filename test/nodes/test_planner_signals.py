# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The planner process stops cleanly on SIGINT and SIGTERM, and refuses bad parameters at start.

Clean means exit code 0 within a couple of seconds, every time (rclpy 7.1.6's own signal
handling did not manage that here; see shared/notes/ros-jazzy-on-pip.md).
"""

import signal

from cruise_planner.nodes.processes import EVENT_TIMEOUT_S
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.srv import PlanRoute
import pytest

pytestmark = pytest.mark.timeout(60)

REPEATS = 3
EXIT_WITHIN_S = 2.0


@pytest.fixture(scope='module')
def client(make_client):
    return make_client('signals_client')


@pytest.mark.parametrize('round_', range(REPEATS))
@pytest.mark.parametrize('signum', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_node_exits_cleanly_on_signal(start_planner, client, signum, round_):
    planner = start_planner()
    client.wait_ready(processes=[planner])
    assert client.call(PlanRoute.Request()).success
    code = planner.stop(signum, timeout_s=5.0)
    assert code == 0, planner.output()
    assert planner.stop_seconds < EXIT_WITHIN_S, planner.stop_seconds


@pytest.mark.parametrize('signum', [signal.SIGINT, signal.SIGTERM], ids=['SIGINT', 'SIGTERM'])
def test_node_exits_cleanly_during_a_long_plan(start_planner, client, tools, signum):
    planner = start_planner()
    client.wait_ready(processes=[planner])
    feedback = []
    handle = client.send_goal(tools.long_request(PlanRouteAction.Goal), feedback)
    assert tools.wait_until(lambda: feedback, EVENT_TIMEOUT_S)
    code = planner.stop(signum, timeout_s=5.0)
    assert code == 0, planner.output()
    assert planner.stop_seconds < EXIT_WITHIN_S, planner.stop_seconds
    del handle


@pytest.mark.parametrize('ros_args, named', [
    (['-p', 'max_concurrent_requests:=0'], 'max_concurrent_requests'),
    (['-p', 'default_mach:=3.0'], 'default_mach'),
    (['-p', 'default_aircraft:=a380'], 'default_aircraft'),
    (['-p', 'default_earth_models:=[flat, moon]'], 'default_earth_models'),
    (['-p', 'max_samples:=lots'], 'max_samples'),
    (['-p', 'default_cruise_altitude_m:=15000.0'], 'cruise_altitude_m'),
])
def test_invalid_parameter_at_start_exits_with_code_2(start_planner, ros_args, named):
    planner = start_planner(*ros_args)
    code = planner.wait(30.0)
    output = planner.output()
    assert code == 2, output
    assert named in output, output
    assert 'Traceback' not in output, output
