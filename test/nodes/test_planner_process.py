# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
``planner_node`` as a separate process (console entry point, config/planner.yaml).

Service and action results, bad requests, cancellation, concurrency and parameters, seen
from a client in the test process.
"""

import math
import time

from action_msgs.msg import GoalStatus
from cruise_planner.config import load_planner_defaults, load_routes
from cruise_planner.fleet import load_aircraft
from cruise_planner.nodes.processes import EVENT_TIMEOUT_S
from cruise_planner.physics import plan, PlannerSettings, RouteRequest, TRAJECTORY_FIELDS
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.msg import RouteSummary, Waypoint
from cruise_planner_msgs.srv import PlanRoute
import numpy as np
import pytest
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy

pytestmark = pytest.mark.timeout(90)

ZAGREB = (45.814167, 15.977778)
LONDON = (51.509722, -0.118056)
CODES = PlanRoute.Response


@pytest.fixture(scope='module')
def planner(start_planner):
    return start_planner()


@pytest.fixture(scope='module')
def client(planner, make_client):
    client = make_client('process_client')
    client.wait_ready(processes=[planner])
    return client


def explicit_request(cls=PlanRoute.Request):
    """Return Zagreb-London with every position given (not the default route)."""
    request = cls()
    request.route_id = 'explicit'
    request.origin.latitude, request.origin.longitude = ZAGREB
    request.destination.latitude, request.destination.longitude = LONDON
    return request


def run_goal(client, goal, feedback=None, timeout_s=60.0):
    """Send a goal and wait for its result: (status, result)."""
    handle = client.send_goal(goal, feedback)
    answer = client.result(client.result_async(handle), timeout_s)
    return answer.status, answer.result


def assert_good_request_served(client):
    response = client.call(PlanRoute.Request())
    assert response.success, response.message
    assert len(response.trajectories) == 2


def test_service_against_the_process(client):
    """Default request answered by the process; figures equal the physics core's."""
    response = client.call(PlanRoute.Request())
    assert response.success, response.message
    aircraft = load_aircraft('b747')
    route = load_routes()[0]['zagreb_london']
    (lat1, lon1), (lat2, lon2) = route.origin.position_deg, route.destination.position_deg
    expected = plan(RouteRequest(lat1, lon1, lat2, lon2, 11000.0, 0.9,
                                 aircraft.reference_mass_kg, 'b747', ('flat', 'rotating_sphere'),
                                 30.0, 'rk4'),
                    aircraft, PlannerSettings.from_parameters(load_planner_defaults()))
    for msg, model in zip(response.summaries, expected.models):
        assert msg.earth_model == model.earth_model
        assert (msg.flight_time_s, msg.fuel_burned_kg, msg.arrival_miss_m) == (
            model.summary.flight_time_s, model.summary.fuel_burned_kg,
            model.summary.arrival_miss_m)


def set_field(path, value):
    def mutate(request):
        target = request
        *parents, last = path.split('.')
        for name in parents:
            target = getattr(target, name)
        setattr(target, last, value)
    return mutate


def both(*mutations):
    def mutate(request):
        for mutation in mutations:
            mutation(request)
    return mutate


NAN, INF = float('nan'), float('inf')
BAD_REQUESTS = {
    'nan_latitude': (set_field('origin.latitude', NAN), CODES.INVALID_REQUEST,
                     'origin.latitude'),
    'latitude_91': (set_field('origin.latitude', 91.0), CODES.INVALID_REQUEST,
                    'origin.latitude'),
    'longitude_181': (set_field('destination.longitude', 181.0), CODES.INVALID_REQUEST,
                      'destination.longitude'),
    'inf_mach': (set_field('mach', INF), CODES.INVALID_REQUEST, 'mach'),
    'minus_inf_wind': (set_field('wind_mps.x', -INF), CODES.INVALID_REQUEST, 'wind_mps.x'),
    'nan_mass': (set_field('mass_kg', NAN), CODES.INVALID_REQUEST, 'mass_kg'),
    'altitude_minus_1': (set_field('cruise_altitude_m', -1.0), CODES.INVALID_REQUEST,
                         'cruise_altitude_m'),
    'altitude_above_ceiling': (set_field('cruise_altitude_m', 15000.0),
                               CODES.INFEASIBLE, 'cruise_altitude_m'),
    'mach_negative': (set_field('mach', -0.8), CODES.INVALID_REQUEST, 'mach'),
    'mach_too_high': (set_field('mach', 1.5), CODES.INVALID_REQUEST, 'mach'),
    'mach_too_low_to_fly': (set_field('mach', 0.1), CODES.INFEASIBLE, 'mach'),
    'mass_negative': (set_field('mass_kg', -1.0), CODES.INVALID_REQUEST, 'mass_kg'),
    'mass_absurd': (set_field('mass_kg', 1e9), CODES.INVALID_REQUEST, 'mass_kg'),
    'wind_at_airspeed': (set_field('wind_mps.y', 270.0), CODES.INVALID_REQUEST, 'wind_mps'),
    'unknown_aircraft': (set_field('aircraft', 'a380'), CODES.INVALID_REQUEST, 'aircraft'),
    'aircraft_10kB': (set_field('aircraft', 'x' * 10240), CODES.INVALID_REQUEST, 'aircraft'),
    'unknown_model': (set_field('earth_models', ['flat', 'moon']), CODES.INVALID_REQUEST,
                      'earth_models'),
    'duplicated_models': (set_field('earth_models', ['sphere', 'sphere']),
                          CODES.INVALID_REQUEST, 'earth_models'),
    'unknown_integrator': (set_field('integrator', 'euler'), CODES.INVALID_REQUEST,
                           'integrator'),
    'route_id_10kB': (set_field('route_id', 'r' * 10240), CODES.INVALID_REQUEST, 'route_id'),
    'route_id_control_chars': (set_field('route_id', 'a\nb'), CODES.INVALID_REQUEST,
                               'route_id'),
    'origin_equals_destination': (both(set_field('destination.latitude', ZAGREB[0]),
                                       set_field('destination.longitude', ZAGREB[1])),
                                  CODES.INVALID_REQUEST, 'destination'),
    'antipodal': (both(set_field('origin.latitude', 10.0), set_field('origin.longitude', 20.0),
                       set_field('destination.latitude', -10.0),
                       set_field('destination.longitude', -160.0)),
                  CODES.INVALID_REQUEST, 'destination'),
    'sample_interval_1e-6': (set_field('sample_interval_s', 1e-6), CODES.INVALID_REQUEST,
                             'sample_interval_s'),
    'sample_interval_negative': (set_field('sample_interval_s', -30.0), CODES.INVALID_REQUEST,
                                 'sample_interval_s'),
    'above_sample_cap': (both(set_field('sample_interval_s', 0.1),
                              set_field('origin.latitude', 25.2528),
                              set_field('origin.longitude', 55.3644),
                              set_field('destination.latitude', 1.3644),
                              set_field('destination.longitude', 103.9915)),
                         CODES.INVALID_REQUEST, 'cap of 100000'),
}


def bad_request_answer(client, interface, mutate):
    """Send the explicit request changed by mutate; return the answer (an aborted goal's)."""
    if interface == 'service':
        request = explicit_request()
        mutate(request)
        return client.call(request)
    goal = explicit_request(PlanRouteAction.Goal)
    mutate(goal)
    status, result = run_goal(client, goal)
    assert status == GoalStatus.STATUS_ABORTED
    return result


@pytest.mark.parametrize('interface', ['service', 'action'])
@pytest.mark.parametrize('case', sorted(BAD_REQUESTS))
def test_bad_request_is_answered_and_the_node_goes_on(client, case, interface):
    mutate, code, field = BAD_REQUESTS[case]
    result = bad_request_answer(client, interface, mutate)
    assert not result.success
    assert result.error_code == code, result.message
    assert field in result.message, result.message
    assert len(result.message) < 600
    assert result.trajectories == [] and result.summaries == []
    assert_good_request_served(client)


def twice_the_same_waypoint(request):
    request.waypoints = [Waypoint(id='LOWW'), Waypoint(id='LOWW')]


#: A bad request and the field its answer's error_field names.
ERROR_FIELDS = {
    'mach_too_high': (set_field('mach', 1.5), 'mach'),
    'second_waypoint_repeats_the_first': (twice_the_same_waypoint, 'via[1]'),
}


@pytest.mark.parametrize('interface', ['service', 'action'])
@pytest.mark.parametrize('case', sorted(ERROR_FIELDS))
def test_error_field_names_the_field_at_fault(client, case, interface):
    mutate, field = ERROR_FIELDS[case]
    result = bad_request_answer(client, interface, mutate)
    assert not result.success and result.error_code == CODES.INVALID_REQUEST, result.message
    assert result.error_field == field, result.message
    assert result.message.startswith(f'{field}: '), result.message


def test_mach_zero_means_the_default_mach(client):
    request = explicit_request()
    request.mach = 0.0
    response = client.call(request)
    assert response.success, response.message
    assert [s.mach for s in response.summaries] == [0.9, 0.9]


def comparable_summary(msg):
    return {name: getattr(msg, name) for name in RouteSummary.get_fields_and_field_types()
            if name not in ('header', 'compute_time_s', 'planning_time')}


def test_action_feedback_grows_and_result_equals_service(client):
    goal = explicit_request(PlanRouteAction.Goal)
    goal.earth_models = ['flat', 'sphere', 'rotating_sphere']
    goal.sample_interval_s = 1.0
    feedback = []
    status, result = run_goal(client, goal, feedback)
    assert status == GoalStatus.STATUS_SUCCEEDED
    assert result.success, result.message
    # The feedback topic and the result service are separate channels: the final feedback
    # (sent before the result) may still be on its way when the result arrives.
    deadline = time.monotonic() + 5.0
    while feedback[-1][1].fraction_complete < 1.0 and time.monotonic() < deadline:
        time.sleep(0.01)
    assert len(feedback) >= 3, len(feedback)
    fractions = [f.fraction_complete for _, f in feedback]
    assert all(b >= a for a, b in zip(fractions, fractions[1:])), fractions
    assert 0.0 <= fractions[0] < 1.0 and fractions[-1] == 1.0
    assert {f.earth_model for _, f in feedback} <= set(goal.earth_models)
    assert all(math.isfinite(f.sim_time_s) and f.distance_to_go_m >= 0 for _, f in feedback)

    request = explicit_request()
    request.earth_models = list(goal.earth_models)
    request.sample_interval_s = 1.0
    response = client.call(request)
    assert response.success
    assert [comparable_summary(s) for s in result.summaries] == [
        comparable_summary(s) for s in response.summaries]
    assert result.comparisons == response.comparisons
    for from_action, from_service in zip(result.trajectories, response.trajectories):
        for name in TRAJECTORY_FIELDS:
            np.testing.assert_array_equal(np.asarray(getattr(from_action, name)),
                                          np.asarray(getattr(from_service, name)))


def test_cancel_stops_the_integration(client, tools):
    feedback = []
    handle = client.send_goal(tools.long_request(PlanRouteAction.Goal), feedback)
    assert tools.wait_until(lambda: feedback, EVENT_TIMEOUT_S), 'no feedback'
    canceled_at = time.monotonic()
    cancel = client.result(client.cancel_async(handle), EVENT_TIMEOUT_S)
    assert len(cancel.goals_canceling) == 1
    answer = client.result(client.result_async(handle), EVENT_TIMEOUT_S)
    stopped_s = time.monotonic() - canceled_at
    assert answer.status == GoalStatus.STATUS_CANCELED, answer.result.message
    assert answer.result.error_code == CODES.CANCELED
    assert not answer.result.success and answer.result.trajectories == []
    assert max(f.fraction_complete for _, f in feedback) < 1.0
    assert stopped_s < 2.0, stopped_s
    assert_good_request_served(client)


@pytest.mark.parametrize('long_via', ['action', 'service'])
def test_short_request_is_answered_while_a_long_plan_runs(client, tools, long_via):
    if long_via == 'action':
        feedback = []
        handle = client.send_goal(tools.long_request(PlanRouteAction.Goal), feedback)
        long_result = client.result_async(handle)
        assert tools.wait_until(lambda: feedback, EVENT_TIMEOUT_S), 'no feedback'
    else:
        long_result = client.service.call_async(tools.long_request())
        time.sleep(0.15)    # the long plan takes ~1 s; let it start
    short = client.call(PlanRoute.Request(route_id='short'))
    short_done = time.monotonic()
    assert short.success, short.message
    assert not long_result.done(), 'the long plan finished before the short one'
    answer = client.result(long_result, 60.0)
    long_done = time.monotonic()
    if long_via == 'action':
        assert answer.status == GoalStatus.STATUS_SUCCEEDED, answer.result.message
        answer = answer.result
    assert answer.success, answer.message
    assert short_done < long_done
    assert len(answer.trajectories[0].time_s) > 50000


@pytest.fixture(scope='module')
def parameters(client):
    remote = AsyncParameterClient(client.node, 'cruise_planner')
    assert remote.wait_for_services(EVENT_TIMEOUT_S)
    return remote


def get_value(client, parameters, name):
    return client.result(parameters.get_parameters([name]), EVENT_TIMEOUT_S).values[0]


def set_value(client, parameters, name, value):
    return client.result(parameters.set_parameters([Parameter(name, value=value)]),
                         EVENT_TIMEOUT_S).results[0]


@pytest.mark.parametrize('name, value, reason', [
    ('default_mach', 5.0, ''),
    ('default_mach', -0.9, ''),
    ('max_concurrent_requests', 0, ''),
    ('max_samples', 10 ** 9, ''),
    ('default_sample_interval_s', 1e-6, ''),
    ('default_aircraft', 'a380', 'unknown aircraft'),
    ('default_earth_models', ['flat', 'flat'], 'default_earth_models'),
    ('default_integrator', 'euler', 'default_integrator'),
    ('default_route', 'nowhere', 'unknown route'),
    ('default_route_objective', 'shortest', 'great_circle, time, fuel'),
    ('history_depth', 20, ''),
    ('default_mach', 'fast', ''),
])
def test_invalid_parameter_is_rejected_and_the_old_value_kept(
        client, parameters, name, value, reason):
    before = get_value(client, parameters, name)
    result = set_value(client, parameters, name, value)
    assert not result.successful
    assert reason in result.reason
    assert get_value(client, parameters, name) == before
    assert_good_request_served(client)


def test_parameters_change_the_defaults_and_the_sample_cap(client, parameters):
    assert set_value(client, parameters, 'default_mach', 0.8).successful
    assert set_value(client, parameters, 'max_samples', 1000).successful
    try:
        response = client.call(PlanRoute.Request())
        assert response.success and response.summaries[0].mach == 0.8
        response = client.call(PlanRoute.Request(sample_interval_s=2.0))
        assert response.error_code == CODES.INVALID_REQUEST
        assert 'cap of 1000' in response.message
    finally:
        assert set_value(client, parameters, 'default_mach', 0.9).successful
        assert set_value(client, parameters, 'max_samples', 100000).successful
    assert client.call(PlanRoute.Request()).summaries[0].mach == 0.9


def test_a_burst_of_requests_is_answered_every_one(client, tools):
    """40 requests at once (past the cap of 4): each gets an answer, success or BUSY."""
    deep = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=100,
                      reliability=ReliabilityPolicy.RELIABLE)
    # A deep client queue too: the 40 responses all reach this client's reader.
    burst_client = client.node.create_client(PlanRoute, '/cruise_planner/plan_route',
                                             qos_profile=deep)
    try:
        assert burst_client.wait_for_service(EVENT_TIMEOUT_S)
        futures = [burst_client.call_async(PlanRoute.Request(route_id=f'burst-{i}'))
                   for i in range(40)]
        assert tools.wait_until(lambda: all(f.done() for f in futures), 30.0), \
            f'{sum(not f.done() for f in futures)} of 40 requests never answered'
        codes = [f.result().error_code for f in futures]
        assert set(codes) <= {CODES.NONE, CODES.BUSY}, codes
        assert codes.count(CODES.NONE) >= 4
    finally:
        client.node.destroy_client(burst_client)
