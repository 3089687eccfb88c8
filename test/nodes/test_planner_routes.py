# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Routes through a real ``planner_node`` process: codes, waypoints and the navigation log.

The same route (LDZA via LOWW and EDDF, climbing to 12000 m at EDDF, to EGLL, three models)
through the service, the action and the command line gives the same navigation log; the
latched ``~/nav_log`` topic carries it too. Bad routes are refused naming the waypoint.
"""

import json
import math
import os
import subprocess
import sys
import threading

from action_msgs.msg import GoalStatus
import airportsdata
from cruise_planner import interface
from cruise_planner.nodes.processes import EVENT_TIMEOUT_S
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.msg import NavLog, Waypoint
from cruise_planner_msgs.srv import PlanRoute
import pytest

pytestmark = pytest.mark.timeout(180)

MODELS = ('flat', 'sphere', 'rotating_sphere')
CODES = PlanRoute.Response
ICAO = airportsdata.load('ICAO')


@pytest.fixture(scope='module')
def client(start_planner, make_client):
    process = start_planner()
    client = make_client('routes_client')
    client.wait_ready(processes=[process])
    return client


def route_request(cls=PlanRoute.Request):
    request = cls()
    request.route_id = 'ldza_egll'
    request.origin_id, request.destination_id = 'LDZA', 'EGLL'
    request.waypoints = [Waypoint(id='LOWW'), Waypoint(id='EDDF', altitude_m=12000.0)]
    request.earth_models = list(MODELS)
    request.mach = 0.85
    return request


def cli_nav_logs():
    done = subprocess.run(
        [sys.executable, '-m', 'cruise_planner.cli', 'plan', '--route-id', 'ldza_egll',
         '--origin', 'LDZA', '--via', 'LOWW', '--via', 'EDDF:12000', '--destination', 'EGLL',
         '--models', ','.join(MODELS), '--mach', '0.85', '--json'],
        capture_output=True, text=True, timeout=300, env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    data = json.loads(done.stdout)
    return {model: entry['nav_log'] for model, entry in data['models'].items()}


def assert_same_nav_logs(messages, expected):
    assert [log.earth_model for log in messages] == list(MODELS)
    for log in messages:
        legs = expected[log.earth_model]
        assert len(log.legs) == len(legs)
        for leg, want in zip(log.legs, legs):
            assert (leg.from_id, leg.to_id) == (want['from'], want['to'])
            assert math.degrees(leg.initial_course_rad) % 360.0 == pytest.approx(
                want['initial_course_deg'], rel=1e-12)
            for name in ('distance_m', 'altitude_m', 'mach', 'time_s', 'elapsed_s', 'fuel_kg',
                         'fuel_total_kg', 'mass_end_kg', 'mean_ground_speed_mps',
                         'mean_wind_component_mps', 'passed_within_m'):
                assert getattr(leg, name) == pytest.approx(want[name], rel=1e-12,
                                                           abs=1e-9), name


def test_service_action_and_cli_give_the_same_nav_log(client):
    expected = cli_nav_logs()
    response = client.call(route_request())
    assert response.success, response.message
    assert_same_nav_logs(response.nav_logs, expected)
    for log, summary in zip(response.nav_logs, response.summaries):
        assert log.route_id == 'ldza_egll' and log.earth_model == summary.earth_model
        assert log.legs[-1].elapsed_s == summary.flight_time_s
        assert log.legs[-1].fuel_total_kg == summary.fuel_burned_kg
        first = log.legs[0]
        assert (first.from_position.latitude, first.from_position.longitude) == (
            ICAO['LDZA']['lat'], ICAO['LDZA']['lon'])
        assert (first.to_position.latitude, first.to_position.longitude) == (
            ICAO['LOWW']['lat'], ICAO['LOWW']['lon'])

    handle = client.send_goal(route_request(PlanRouteAction.Goal))
    answer = client.result(client.result_async(handle), 120.0)
    assert answer.status == GoalStatus.STATUS_SUCCEEDED, answer.result.message
    assert_same_nav_logs(answer.result.nav_logs, expected)


def test_nav_log_topic_is_latched_and_equals_the_response(client, tools):
    response = client.call(route_request())
    assert response.success, response.message
    stamp = response.nav_logs[0].header.stamp
    received = []
    lock = threading.Lock()

    def on_message(message):
        with lock:
            received.append(message)

    def ours():
        with lock:
            return [m for m in received if (m.header.stamp.sec, m.header.stamp.nanosec) == (
                stamp.sec, stamp.nanosec)]
    with client.holding_lock():
        subscription = client.node.create_subscription(
            NavLog, interface.NAV_LOG_TOPIC_NAME, on_message, interface.plan_topic_qos(100))
    try:
        # A late subscriber gets the kept history (transient local), this plan's among it.
        assert tools.wait_until(lambda: len(ours()) >= len(MODELS), EVENT_TIMEOUT_S)
        assert [m.earth_model for m in ours()] == list(MODELS)
        for message, sent in zip(ours(), response.nav_logs):
            assert message == sent
    finally:
        with client.holding_lock():
            client.node.destroy_subscription(subscription)


def test_a_waypoint_with_a_position_is_named_by_its_id(client):
    request = route_request()
    request.waypoints = [Waypoint(id='VIENNA'), Waypoint(id='FIX1')]
    request.waypoints[0].position.latitude, request.waypoints[0].position.longitude = (
        48.11, 16.57)
    request.waypoints[1].position.latitude, request.waypoints[1].position.longitude = (
        50.03, 8.57)
    response = client.call(request)
    assert response.success, response.message
    assert [leg.to_id for leg in response.nav_logs[0].legs] == ['VIENNA', 'FIX1', 'EGLL']
    assert response.nav_logs[0].legs[0].to_position.latitude == 48.11


@pytest.mark.parametrize('change, code, text', [
    (lambda r: setattr(r.waypoints[0], 'id', 'LOWX'), CODES.INVALID_REQUEST,
     'via[0]: unknown ICAO airport code'),
    (lambda r: setattr(r, 'destination_id', 'ZZZ'), CODES.INVALID_REQUEST, 'destination: '),
    (lambda r: setattr(r.waypoints[1], 'id', 'LOWW'), CODES.INVALID_REQUEST, 'via[1]'),
    (lambda r: setattr(r.waypoints[1], 'altitude_m', 15000.0), CODES.INFEASIBLE,
     'via[1].altitude_m'),
    (lambda r: setattr(r.waypoints[1], 'id', 'LJLJ'), CODES.INVALID_REQUEST,
     'the course changes by'),
    (lambda r: setattr(r.waypoints[0], 'id', '4690N01630E'), CODES.INVALID_REQUEST,
     'via[0]: bad coordinates'),
], ids=['unknown_code', 'unknown_destination', 'duplicate', 'above_ceiling', 'reversal',
        'bad_field15'])
def test_bad_routes_are_refused_naming_the_waypoint(client, change, code, text):
    request = route_request()
    change(request)
    response = client.call(request)
    assert not response.success
    assert response.error_code == code, response.message
    assert text in response.message
    assert list(response.nav_logs) == []
    assert client.call(PlanRoute.Request()).success      # the node goes on
