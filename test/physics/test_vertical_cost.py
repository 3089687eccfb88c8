# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The objective ``cost`` (track, levels and ECON speeds at once) and levels at a cost index.

- through a jet stream, the 4-D plan flown costs (fuel + CI x time) no more (within 0.2 %)
  than the lateral-only least-fuel search flown at any constant level of the rule from FL290
  to the 4-D plan's first level (the levels its climb rule allows at the start), each flown
  by the planner at the same cost index;
- at a higher cost index the chosen plan flies faster (its ECON Mach is higher);
- ``cost`` with via waypoints is InvalidRequest naming route_objective.
"""

from dataclasses import replace

from cruise_planner.fleet import aircraft_named
from cruise_planner.physics import plan
from cruise_planner.physics import RouteRequest
from cruise_planner.physics import WeatherField
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.request import Waypoint
from cruise_planner.physics.vertical.request import VerticalRequest
from cruise_planner.weather.synthetic import jet_stream_arrays
import pytest

JFK = (40.6413, -73.7781)
LHR = (51.4700, -0.4543)
MASS_KG = 200000.0
FOOT = 0.3048
ISA_RADIUS_M = 6356766.0
EAST = list(range(290, 420, 20))


def altitude_of(flight_level):
    h = flight_level * 100 * FOOT
    return ISA_RADIUS_M * h / (ISA_RADIUS_M - h)


@pytest.fixture(scope='module')
def a359():
    return aircraft_named('a359')


@pytest.fixture(scope='module')
def jet():
    arrays = jet_stream_arrays(1.0, (20.0, 75.0, -90.0, 30.0), (0.0, 12.0))
    return WeatherField(arrays['latitude_deg'], arrays['longitude_deg'], arrays['pressure_pa'],
                        arrays['unix_time_s'], arrays['wind_east_mps'],
                        arrays['wind_north_mps'], arrays['temperature_k'], name='jet')


def request_for(cost_index, objective='cost', **fields):
    return RouteRequest(*JFK, *LHR, altitude_of(350), 0.82, MASS_KG, 'a359',
                        ('rotating_sphere',), 60.0, 'rk4', route_objective=objective,
                        cost_index_kg_per_min=cost_index, **fields)


def cost_of(summary, cost_index):
    return summary.fuel_burned_kg + cost_index / 60.0 * summary.flight_time_s


def test_four_d_never_worse_than_the_lateral_search_at_a_fixed_level(a359, settings, jet):
    cost_index = 50.0
    chosen = plan(request_for(cost_index, weather_id='jet'), a359, settings, jet,
                  replays=False)
    first_fl = chosen.vertical.levels[0][2]
    assert first_fl in EAST
    chosen_cost = cost_of(chosen.models[0].summary, cost_index)
    assert chosen.vertical.flown.cost_kg_equivalent == pytest.approx(chosen_cost, rel=1e-12)
    lateral = {}
    for level in EAST:
        if level > first_fl:
            break
        fixed = replace(request_for(cost_index, 'fuel', weather_id='jet'),
                        cruise_altitude_m=altitude_of(level))
        lateral[level] = cost_of(plan(fixed, a359, settings, jet, replays=False)
                                 .models[0].summary, cost_index)
    assert lateral
    assert chosen_cost <= min(lateral.values()) * 1.002, (chosen_cost, lateral)


def test_a_higher_cost_index_flies_faster(a359, settings):
    calm = {ci: plan(replace(request_for(ci, 'great_circle', vertical=VerticalRequest('auto')),
                             mass_kg=195000.0), a359, settings, replays=False)
            for ci in (0.0, 50.0)}
    slow, fast = calm[0.0].models[0].summary, calm[50.0].models[0].summary
    assert fast.flight_time_s < slow.flight_time_s
    assert calm[50.0].vertical.levels[0][3] > calm[0.0].vertical.levels[0][3]


def test_cost_with_waypoints_names_the_objective(a359, settings):
    request = replace(request_for(50.0), waypoints=(Waypoint('MID', 50.0, -40.0),))
    with pytest.raises(InvalidRequest) as error:
        plan(request, a359, settings)
    assert error.value.field == 'route_objective'
