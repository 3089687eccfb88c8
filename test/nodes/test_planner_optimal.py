# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
``planner_node`` with a route objective, as a separate process, through a jet stream file.

- the service's ``route_objective`` "time": the response's OptimizedRoute is the track flown
  (its waypoints are the nav log's legs), its saving the great-circle answer of the same node
  minus the flown plan's; the figures equal the physics core's called here on the same file;
- an unknown objective: INVALID_REQUEST naming route_objective and the allowed values, by
  service and action (aborted), and the node goes on serving;
- the action's feedback reports the search, then each model's flight, then the comparison,
  with a fraction that never falls and ends at 1; its result equals the service's;
- the node's default_route_objective fills an empty route_objective; a field that covers the
  great circle but not the corridor is INVALID_REQUEST naming weather_id and its bounds.
"""

import os

from action_msgs.msg import GoalStatus
from cruise_planner.config import load_planner_defaults, load_routes
from cruise_planner.conversion.messages import to_inputs
from cruise_planner.fleet import load_aircraft
from cruise_planner.interface import FeedbackStage
from cruise_planner.nodes.processes import EVENT_TIMEOUT_S
from cruise_planner.physics import plan, PlannerSettings
from cruise_planner.resolver import RequestDefaults, resolve_inputs
from cruise_planner.weather.reader import read_weather
from cruise_planner.weather.synthetic import write_jet_stream_file
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.srv import PlanRoute
import pytest
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient

pytestmark = pytest.mark.timeout(180)

CODES = PlanRoute.Response
FIELD = 'atlantic.grib2'
NARROW = 'narrow.grib2'
JFK = (40.6413, -73.7781)
LHR = (51.4700, -0.4543)


@pytest.fixture(scope='module')
def weather_dir(tmp_path_factory):
    folder = tmp_path_factory.mktemp('optimal_node') / 'weather'
    folder.mkdir()
    write_jet_stream_file(folder / FIELD, resolution_deg=1.0, area_deg=(20.0, 75.0, -90.0, 30.0),
                          hours=(0.0, 6.0, 12.0))
    # Zagreb-London's great circle is inside it, its search corridor (267 km) is not.
    write_jet_stream_file(folder / NARROW, resolution_deg=0.5, area_deg=(45.5, 52.0, -1.0, 16.5))
    return folder


@pytest.fixture(scope='module')
def planner(start_planner, weather_dir):
    return start_planner('-p', f'weather_dir:={weather_dir}')


@pytest.fixture(scope='module')
def client(planner, make_client):
    client = make_client('optimal_client')
    client.wait_ready(processes=[planner])
    return client


def transatlantic(objective='time', cls=PlanRoute.Request, models=('rotating_sphere',)):
    request = cls()
    request.route_id = 'jfk_lhr'
    request.origin.latitude, request.origin.longitude = JFK
    request.destination.latitude, request.destination.longitude = LHR
    request.earth_models = list(models)
    request.weather_id = FIELD
    request.route_objective = objective
    return request


def planned_here(request, weather_dir):
    """Plan a request message in this process through the same file."""
    parameters = load_planner_defaults()
    resolved = resolve_inputs(
        to_inputs(request), RequestDefaults.from_parameters(parameters, load_routes()[0]),
        load_aircraft, lambda weather_id: read_weather(os.path.join(weather_dir, weather_id),
                                                       name=weather_id))
    return plan(resolved.request, resolved.aircraft, PlannerSettings.from_parameters(parameters),
                weather=resolved.weather)


def test_the_service_returns_the_track_flown_and_its_saving(client, weather_dir):
    answer = client.call(transatlantic('time'))
    assert answer.success, answer.message
    optimized = answer.optimized
    assert optimized.route_objective == 'time' and optimized.earth_model == 'rotating_sphere'
    assert len(optimized.waypoints) > 10
    legs = answer.nav_logs[0].legs
    assert [leg.to_id for leg in legs[:-1]] == [w.id for w in optimized.waypoints]
    assert [(leg.to_position.latitude, leg.to_position.longitude) for leg in legs[:-1]] == [
        (w.position.latitude, w.position.longitude) for w in optimized.waypoints]
    great = client.call(transatlantic(''))
    assert great.success, great.message
    assert great.optimized.route_objective == 'great_circle' and not great.optimized.waypoints
    assert optimized.great_circle_time_s == pytest.approx(great.summaries[0].flight_time_s,
                                                          rel=1e-9)
    assert optimized.great_circle_fuel_kg == pytest.approx(great.summaries[0].fuel_burned_kg,
                                                           rel=1e-9)
    assert optimized.saving_s == pytest.approx(
        great.summaries[0].flight_time_s - answer.summaries[0].flight_time_s, abs=1e-6)
    assert optimized.saving_kg == pytest.approx(
        great.summaries[0].fuel_burned_kg - answer.summaries[0].fuel_burned_kg, abs=1e-6)
    assert optimized.saving_s > 60.0
    # The transport changes nothing: the physics core here gives the same plan.
    expected = planned_here(transatlantic('time'), weather_dir)
    assert answer.summaries[0].flight_time_s == expected.models[0].summary.flight_time_s
    assert optimized.saving_s == expected.optimized.saving_s
    assert [w.id for w in optimized.waypoints] == [w[0] for w in expected.optimized.waypoints]


@pytest.mark.parametrize('interface', ['service', 'action'])
def test_an_unknown_objective_is_an_invalid_request_and_the_node_goes_on(client, interface):
    if interface == 'service':
        answer = client.call(transatlantic('shortest'))
    else:
        handle = client.send_goal(transatlantic('shortest', PlanRouteAction.Goal))
        done = client.result(client.result_async(handle), 60.0)
        assert done.status == GoalStatus.STATUS_ABORTED
        answer = done.result
    assert not answer.success and answer.error_code == CODES.INVALID_REQUEST
    assert answer.message.startswith('route_objective: ')
    assert all(name in answer.message for name in ('great_circle', 'time', 'fuel'))
    assert answer.trajectories == [] and answer.optimized.waypoints == []
    assert client.call(transatlantic('fuel')).success


def test_action_feedback_reports_the_search_then_the_flights_then_the_comparison(client):
    models = ('sphere', 'rotating_sphere')
    goal = transatlantic('time', PlanRouteAction.Goal, models)
    goal.sample_interval_s = 1.0
    feedback = []
    handle = client.send_goal(goal, feedback)
    done = client.result(client.result_async(handle), 120.0)
    assert done.status == GoalStatus.STATUS_SUCCEEDED, done.result.message
    messages = [f for _, f in feedback]
    stages = [(f.stage, f.earth_model) for f in messages]
    order = [stage for index, stage in enumerate(stages) if stage not in stages[:index]]
    assert order[0] == (FeedbackStage.ROUTE_SEARCH, 'rotating_sphere')
    flights = [stage for stage in order if stage[0] == FeedbackStage.FLIGHT]
    assert flights == [(FeedbackStage.FLIGHT, model) for model in models]
    assert (FeedbackStage.COMPARISON, 'rotating_sphere') in order
    # Stages in their order of work: no search after a flight, no flight before the search.
    kinds = [f.stage for f in messages]
    last_search = max(i for i, kind in enumerate(kinds) if kind == FeedbackStage.ROUTE_SEARCH)
    first_flight = kinds.index(FeedbackStage.FLIGHT)
    first_comparison = kinds.index(FeedbackStage.COMPARISON)
    assert last_search < first_flight < first_comparison
    fractions = [f.fraction_complete for f in messages]
    assert all(b >= a for a, b in zip(fractions, fractions[1:])), fractions
    # Four equal parts: the search, two flights, the comparison.
    assert fractions[last_search] <= 0.25 and fractions[first_comparison] >= 0.75
    assert fractions[-1] == 1.0
    request = transatlantic('time', PlanRoute.Request, models)
    request.sample_interval_s = 1.0
    answer = client.call(request)
    assert [s.flight_time_s for s in done.result.summaries] == [
        s.flight_time_s for s in answer.summaries]
    assert done.result.optimized == answer.optimized


def test_the_default_objective_is_the_parameter_and_a_short_field_is_named(client):
    remote = AsyncParameterClient(client.node, 'cruise_planner')
    assert remote.wait_for_services(EVENT_TIMEOUT_S)

    def set_objective(value):
        return client.result(remote.set_parameters(
            [Parameter('default_route_objective', value=value)]), EVENT_TIMEOUT_S).results[0]
    assert set_objective('time').successful
    try:
        answer = client.call(transatlantic(''))
        assert answer.success, answer.message
        assert answer.optimized.route_objective == 'time' and answer.optimized.waypoints
    finally:
        assert set_objective('great_circle').successful
    assert client.call(transatlantic('')).optimized.route_objective == 'great_circle'
    request = PlanRoute.Request(weather_id=NARROW, earth_models=['rotating_sphere'])
    assert client.call(request).success
    request.route_objective = 'time'
    answer = client.call(request)
    assert not answer.success and answer.error_code == CODES.INVALID_REQUEST
    assert answer.message.startswith('weather_id: the route search needs the field over its '
                                     'corridor')
    assert 'latitudes 45.50 N to 52.00 N, longitudes 1.00 W to 16.50 E' in answer.message
