# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Plans flown with a cost index: the kernel flies ECON, and ECON is the cheapest constant speed.

- the cruise Mach of a CI plan equals ``econ_mach_at`` of its own flown states (mass,
  altitude, the ISA there, the wind along and across its course, the flat model's gravity);
- its cost fuel + CI x time is at most (within 0.1 %) that of the same flight flown at fixed
  Machs around it by the planner (brute force over Mach at the same CI);
- CI 0 burns less fuel than CI 200, CI 200 is faster;
- a complete flight's climb and descent speeds rise with CI within the type's WRAP ranges,
  and its cruise flies ECON;
- a bad cost index is an error naming ``cost_index`` (CLI: exit 2, one stderr line).
"""

import dataclasses
import math

from cruise_planner import cli
from cruise_planner import fleet
from cruise_planner.conversion.plan_json import plan_to_dict
from cruise_planner.physics import plan
from cruise_planner.physics import RouteRequest
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.cost_index_summary import flight_cost_kg
from cruise_planner.physics.econ import aircraft_parameters
from cruise_planner.physics.econ import econ_mach_at
from cruise_planner.physics.gravity import normal_gravity_mps2
from cruise_planner.physics.whole_flight_request import WholeFlightRequest
import numpy as np
import pytest

ZAGREB, LISBON = (45.8142, 15.9778), (38.7742, -9.1342)       # 2,202 km, westbound
#: The a320 at 9 km and 56 t: ECON at CI 5 kg/min is M0.73, inside its bounds.
ALTITUDE_M, MASS_KG, CI = 9000.0, 56000.0, 5.0


def a320_request(**changes):
    """Return Zagreb-Lisbon for the a320 in the flat model, 9 km, a 20 m/s south-west wind."""
    (lat1, lon1), (lat2, lon2) = ZAGREB, LISBON
    request = RouteRequest(lat1, lon1, lat2, lon2, ALTITUDE_M, 0.76, MASS_KG, 'a320',
                           ('flat',), 60.0, 'rk4', wind_east_mps=-14.0, wind_north_mps=-14.0,
                           route_id='ci')
    return dataclasses.replace(request, **changes)


@pytest.fixture(scope='module')
def a320():
    """Return the OpenAP a320."""
    pytest.importorskip('openap')
    return fleet.load_aircraft('a320')


@pytest.fixture(scope='module')
def econ_plan(a320, settings):
    """Return the CI 5 plan of the a320 and its request."""
    request = a320_request(cost_index_kg_per_min=CI)
    return request, plan(request, a320, settings, replays=False)


def test_the_kernel_flies_the_econ_mach_of_its_own_states(a320, econ_plan):
    request, route_plan = econ_plan
    trajectory = route_plan.models[0].trajectory
    p = aircraft_parameters(a320)
    # The flat model's one gravity value: eq. 3.8 at the origin and the cruise level.
    gravity = normal_gravity_mps2(math.radians(request.origin_latitude_deg), ALTITUDE_M)
    expected = []
    for mass, altitude, course in zip(trajectory.mass_kg, trajectory.altitude_m,
                                      trajectory.course_rad):
        _, pressure, density, sound_speed = isa_state(float(altitude))
        along = request.wind_east_mps * math.sin(course) + request.wind_north_mps * math.cos(
            course)
        cross = request.wind_east_mps * math.cos(course) - request.wind_north_mps * math.sin(
            course)
        expected.append(econ_mach_at(float(mass), float(altitude), pressure, density,
                                     sound_speed, gravity, along, cross, CI / 60.0, p))
    expected = np.array(expected)
    flown = np.asarray(trajectory.mach)
    assert expected[-1] < expected[0] - 0.003           # ECON slows down as fuel burns
    # The speed law's lag is anticipated (the mass tau ahead): 6e-6 flown, 3e-4 without it.
    assert np.max(np.abs(flown - expected)) < 3e-5
    summary = plan_to_dict(route_plan)['models']['flat']['cost_index']
    assert summary['cost_index_kg_per_min'] == CI
    assert summary['cruise_mach_min'] == pytest.approx(flown.min())
    assert summary['cruise_mach_max'] == pytest.approx(flown.max())
    assert summary['cost_kg'] == pytest.approx(summary['fuel_kg'] + CI * summary['time_s'] / 60)


def test_econ_costs_no_more_than_any_fixed_mach_at_the_same_ci(a320, settings, econ_plan):
    _, route_plan = econ_plan
    econ = route_plan.models[0]
    econ_cost = flight_cost_kg(econ.summary.fuel_burned_kg, econ.summary.flight_time_s, CI)
    mean_mach = float(np.mean(econ.trajectory.mach))
    costs = {}
    for offset in (-0.02, -0.01, -0.005, 0.0, 0.005, 0.01, 0.02):
        mach = round(mean_mach + offset, 4)
        fixed = plan(a320_request(mach=mach), a320, settings, replays=False).models[0].summary
        costs[mach] = flight_cost_kg(fixed.fuel_burned_kg, fixed.flight_time_s, CI)
    best = min(costs.values())
    assert econ_cost <= best * 1.001, (econ_cost, costs)
    # The brute force has a real minimum inside: the ends cost more than its best.
    machs = sorted(costs)
    assert costs[machs[0]] > best and costs[machs[-1]] > best


def test_ci0_burns_less_and_ci200_is_faster(b747, settings, zagreb_london):
    low = plan(dataclasses.replace(zagreb_london, earth_models=('flat',),
                                   cost_index_kg_per_min=0.0), b747, settings, replays=False)
    high = plan(dataclasses.replace(zagreb_london, earth_models=('flat',),
                                    cost_index_kg_per_min=200.0), b747, settings,
                replays=False)
    low_s, high_s = low.models[0].summary, high.models[0].summary
    assert low_s.fuel_burned_kg < high_s.fuel_burned_kg - 10.0
    assert high_s.flight_time_s < low_s.flight_time_s - 60.0
    # CI 200 is at the B747's MMO - 0.02 all the way.
    assert np.allclose(high.models[0].trajectory.mach, b747.maximum_operating_mach - 0.02,
                       atol=1e-4)


def test_complete_flight_climbs_and_descends_faster_with_ci_and_cruises_at_econ(a320, settings):
    request = a320_request(flight_profile='complete', whole_flight=WholeFlightRequest(),
                           wind_east_mps=0.0, wind_north_mps=0.0, sample_interval_s=30.0)
    ranges = a320.whole_flight.schedule_ranges
    profiles = {}
    for ci in (0.0, 200.0):
        route_plan = plan(dataclasses.replace(request, cost_index_kg_per_min=ci), a320,
                          settings, replays=False)
        result = route_plan.models[0]
        profiles[ci] = result.profile
        speeds = (result.profile.climb_cas_mps, result.profile.climb_mach,
                  result.profile.descent_mach, result.profile.descent_cas_mps)
        for value, (low, high) in zip(speeds, ranges):
            assert low - 1e-9 <= value <= high + 1e-9
        summary = plan_to_dict(route_plan)['models']['flat']['cost_index']
        cruise = ((result.trajectory.time_s > result.profile.top_of_climb.time_s + 1200.0)
                  & (result.trajectory.time_s < result.profile.top_of_descent.time_s))
        assert summary['cruise_mach_min'] <= np.min(result.trajectory.mach[cruise])
    assert profiles[200.0].climb_cas_mps > profiles[0.0].climb_cas_mps + 5.0
    assert profiles[200.0].descent_cas_mps > profiles[0.0].descent_cas_mps + 5.0
    assert profiles[200.0].climb_mach > profiles[0.0].climb_mach


@pytest.mark.parametrize('value', ['-1', '1000', 'nan'])
def test_bad_cost_index_is_exit_2_naming_cost_index(value, capsys):
    code = cli.main(['plan', '--cost-index', value, '--models', 'flat'])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2
    assert len(err) == 1 and 'cost_index' in err[0] and '[0, 999] kg/min' in err[0]
