# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The fleet through a real ``planner_node`` process: ~/list_aircraft and PlanRoute by type.

The listing is checked against OpenAP's own data (openap.prop) and the planner's config; a
plan by an OpenAP id through the service equals physics.plan of the same request.
"""

from cruise_planner import fleet
from cruise_planner.config import load_planner_defaults
from cruise_planner.interface import LIST_AIRCRAFT_SERVICE
from cruise_planner.physics import plan
from cruise_planner.physics import PlannerSettings
from cruise_planner.physics import RouteRequest
from cruise_planner_msgs.srv import ListAircraft
from cruise_planner_msgs.srv import PlanRoute
import numpy as np
import pytest

pytestmark = pytest.mark.timeout(120)

openap = pytest.importorskip('openap')

LONDON_HEATHROW, NEW_YORK_JFK = (51.4700, -0.4543), (40.6413, -73.7781)
CODES = PlanRoute.Response


@pytest.fixture(scope='module')
def client(start_planner, make_client):
    """Return a PlanRoute client of one planner_node process, ready."""
    process = start_planner()
    client = make_client('fleet_test_client')
    client.wait_ready(processes=[process])
    return client


def test_list_aircraft_gives_every_type_with_openaps_data(client):
    response = client.call_service(ListAircraft, LIST_AIRCRAFT_SERVICE, ListAircraft.Request())
    ids = [entry.id for entry in response.aircraft]
    assert ids[0] == 'b747' and response.default_aircraft == 'b747'
    assert {'a320', 'b744', 'a359', 'b77w', 'a388'} <= set(ids)
    assert ids == list(fleet.fleet().ids) and len(ids) == len(set(ids)) == 27
    for entry in response.aircraft:
        if entry.source == 'seed':
            assert (entry.maximum_takeoff_mass_kg, entry.reference_mass_kg) == (
                396893.0, 283175.7)
            assert list(entry.unavailable_series) == []
            continue
        assert entry.source == 'openap'
        data = openap.prop.aircraft(entry.id)
        assert (entry.maximum_takeoff_mass_kg, entry.operating_empty_mass_kg,
                entry.maximum_operating_mach, entry.ceiling_m, entry.engine_count,
                entry.engine) == (
            data['mtow'], data['oew'], data['mmo'], data['ceiling'], data['engine']['number'],
            data['engine']['default'])
        assert entry.operating_empty_mass_kg < entry.reference_mass_kg < (
            entry.maximum_takeoff_mass_kg)
        assert list(entry.unavailable_series) == ['elevator_rad']
        assert any('NaN' in note for note in entry.notes)


def transatlantic(aircraft_id, mach):
    request = PlanRoute.Request(route_id='lhr-jfk', aircraft=aircraft_id, mach=mach,
                                earth_models=['flat', 'rotating_sphere'])
    (request.origin.latitude, request.origin.longitude) = LONDON_HEATHROW
    (request.destination.latitude, request.destination.longitude) = NEW_YORK_JFK
    return request


@pytest.mark.parametrize('aircraft_id', ['B744', 'a359'])
def test_an_openap_type_plans_through_the_service_as_in_the_physics(client, aircraft_id):
    response = client.call(transatlantic(aircraft_id, 0.85))
    assert response.success, response.message
    assert 'elevator_rad' in response.message and 'NaN' in response.message
    aircraft = fleet.aircraft_named(aircraft_id)
    expected = plan(RouteRequest(*LONDON_HEATHROW, *NEW_YORK_JFK,
                                 aircraft.typical_cruise_altitude_m, 0.85,
                                 aircraft.reference_mass_kg, aircraft.name,
                                 ('flat', 'rotating_sphere'), 30.0, 'rk4', route_id='lhr-jfk'),
                    aircraft, PlannerSettings.from_parameters(load_planner_defaults()))
    for summary, trajectory, model in zip(response.summaries, response.trajectories,
                                          expected.models):
        assert summary.aircraft == aircraft.name
        assert (summary.flight_time_s, summary.fuel_burned_kg, summary.initial_mass_kg) == (
            model.summary.flight_time_s, model.summary.fuel_burned_kg,
            aircraft.reference_mass_kg)
        assert np.isnan(np.frombuffer(trajectory.elevator_rad, dtype=np.float64)).all()
        assert np.isfinite(np.frombuffer(trajectory.angle_of_attack_rad, dtype=np.float64)).all()
    assert response.summaries[1].arrival_miss_m < 1.0


def test_unknown_type_is_invalid_and_names_the_known_ids(client):
    response = client.call(transatlantic('a380', 0.85))
    assert not response.success and response.error_code == CODES.INVALID_REQUEST
    assert response.message.startswith("aircraft: unknown aircraft 'a380'; known: b747, a20n")
    assert 'a388' in response.message and 'b744' in response.message


def test_above_the_types_maximum_operating_mach_is_infeasible(client):
    response = client.call(transatlantic('a320', 0.83))
    assert not response.success and response.error_code == CODES.INFEASIBLE
    assert response.message.startswith('mach: 0.83 is above the maximum operating Mach of a320')
    response = client.call(transatlantic('b747', 0.0))   # still serving
    assert response.success and response.message == ''
