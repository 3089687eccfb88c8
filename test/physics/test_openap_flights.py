# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Whole flights of OpenAP types: every type arrives; the fuel equals OpenAP's along the path.

The fuel check replays the planned trajectory through ``openap.FuelFlow.enroute`` (with
OpenAP's wave drag, as the kernels model it) at every sample, with the plan's own mass, true
airspeed, altitude (OpenAP's geopotential, in ft) and vertical speed, and integrates it over
time with the trapezoid rule. The infeasibility boundary is found with OpenAP's own drag and
cruise thrust, by bisection on the mass.
"""

import dataclasses
import math
import warnings

from cruise_planner import fleet
from cruise_planner.physics import Infeasible
from cruise_planner.physics import plan
from cruise_planner.physics import RouteRequest
from cruise_planner.physics.atmosphere import geopotential_altitude_m
from cruise_planner.physics.atmosphere import isa_state
import numpy as np
import pytest

openap = pytest.importorskip('openap')

KT, FT, FPM = 0.514444, 0.3048, 0.00508           # openap.aero's units
ZAGREB, LISBON = (45.8142, 15.9778), (38.7742, -9.1342)       # 2,202 km: mid-range
LONDON_HEATHROW, NEW_YORK_JFK = (51.4700, -0.4543), (40.6413, -73.7781)
OPENAP_TYPES = [a.name for a in fleet.fleet().listing() if a.source == 'openap']
#: OpenAP's c550 (Citation II) needs more than its own cruise thrust at its typical cruise
#: (M0.67, 11000 m) at any mass (asserted below with OpenAP's models): it flies M0.6, and at
#: 6 t, since at its reference mass it carries 1.3 t above OEW and burns 2 t on 2,200 km.
CHANGES = {'c550': {'mach': 0.6, 'mass_kg': 6000.0}}


def request_for(aircraft, ends=(ZAGREB, LISBON), models=('flat', 'rotating_sphere'), **kw):
    """Return a RouteRequest at the type's typical cruise, reference mass, 30 s samples."""
    (lat1, lon1), (lat2, lon2) = ends
    values = {'cruise_altitude_m': aircraft.typical_cruise_altitude_m,
              'mach': aircraft.typical_cruise_mach, 'mass_kg': aircraft.reference_mass_kg}
    values.update(CHANGES.get(aircraft.name, {}))
    values.update(kw)
    return RouteRequest(lat1, lon1, lat2, lon2, values['cruise_altitude_m'], values['mach'],
                        values['mass_kg'], aircraft.name, tuple(models), 30.0, 'rk4',
                        route_id='openap')


def openap_fuel_flow(code):
    """Return OpenAP's FuelFlow of a type with its wave drag on."""
    with warnings.catch_warnings():
        warnings.simplefilter('ignore')
        model = openap.FuelFlow(code)
        model.drag = openap.Drag(code, wave_drag=True)
    return model


@pytest.mark.parametrize('code', OPENAP_TYPES)
def test_every_type_flies_a_mid_range_route_and_burns_openaps_fuel(code, settings):
    aircraft = fleet.aircraft_named(code)
    route_plan = plan(request_for(aircraft), aircraft, settings)
    fuel_model = openap_fuel_flow(code)
    for result in route_plan.models:
        s, t = result.summary, result.trajectory
        if result.earth_model == 'rotating_sphere':
            assert s.arrival_miss_m < 1.0
        else:       # the flat plan flies the great-circle length on a constant course
            assert s.ground_distance_m == pytest.approx(s.great_circle_distance_m, rel=5e-3)
        assert s.max_thrust_fraction <= 1.0
        assert abs(t.altitude_m - aircraft.typical_cruise_altitude_m).max() < 1.0
        vertical_fpm = t.ground_speed_mps * np.tan(t.flight_path_angle_rad) / FPM
        openap_kgps = fuel_model.enroute(
            t.mass_kg, t.airspeed_mps / KT, geopotential_altitude_m(t.altitude_m) / FT,
            vs=vertical_fpm)
        openap_kg = np.trapezoid(openap_kgps, t.time_s)
        assert s.fuel_burned_kg == pytest.approx(openap_kg, rel=1e-2), result.earth_model
        assert np.isnan(t.elevator_rad).all()
        assert np.isfinite(t.angle_of_attack_rad).all()
    assert route_plan.unavailable_series == ('elevator_rad',)
    assert any('elevator_rad' in note and 'NaN' in note for note in route_plan.notes)


@pytest.mark.parametrize('code', ['b744', 'a359', 'b77w', 'a332'])
def test_long_haul_types_cross_the_atlantic(code, settings):
    aircraft = fleet.aircraft_named(code)
    route_plan = plan(request_for(aircraft, (LONDON_HEATHROW, NEW_YORK_JFK)), aircraft,
                      settings)
    rotating = route_plan.model('rotating_sphere').summary
    assert rotating.arrival_miss_m < 1.0
    assert rotating.ground_distance_m == pytest.approx(5.55e6, rel=0.01)
    assert rotating.fuel_burned_kg < (aircraft.reference_mass_kg
                                      - aircraft.operating_empty_mass_kg)


def test_c550_at_its_typical_cruise_is_infeasible_as_openap_says(settings):
    aircraft = fleet.aircraft_named('c550')
    altitude, mach = aircraft.typical_cruise_altitude_m, aircraft.typical_cruise_mach
    tas_kt = mach * isa_state(altitude)[3] / KT
    alt_ft = geopotential_altitude_m(altitude) / FT
    with warnings.catch_warnings():
        warnings.simplefilter('ignore')
        drag_n = openap.Drag('c550', wave_drag=True).clean(aircraft.operating_empty_mass_kg,
                                                           tas_kt, alt_ft)
    assert drag_n > openap.Thrust('c550').cruise(tas_kt, alt_ft)      # even at OEW
    with pytest.raises(Infeasible) as error:
        plan(request_for(aircraft, mach=mach), aircraft, settings)
    assert error.value.field == 'cruise_altitude_m, mach, mass_kg'
    assert 'thrust required' in error.value.reason and 'JT15D-4' in error.value.reason


@pytest.mark.parametrize('code, altitude_m', [('a388', 12800.0), ('b772', 11000.0),
                                              ('a320', 12000.0)])
def test_thrust_limit_is_openaps(code, altitude_m, settings):
    """Feasible just below the mass at which OpenAP's drag equals its cruise thrust."""
    aircraft = fleet.aircraft_named(code)
    mach = aircraft.typical_cruise_mach
    tas_kt = mach * isa_state(altitude_m)[3] / KT
    alt_ft = geopotential_altitude_m(altitude_m) / FT
    with warnings.catch_warnings():
        warnings.simplefilter('ignore')
        drag = openap.Drag(code, wave_drag=True)
    thrust_n = float(openap.Thrust(code).cruise(tas_kt, alt_ft))
    low, high = aircraft.operating_empty_mass_kg, 3.0 * aircraft.maximum_takeoff_mass_kg
    for _ in range(60):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if drag.clean(middle, tas_kt, alt_ft) < thrust_n else (
            low, middle)
    assert aircraft.operating_empty_mass_kg < low < aircraft.maximum_takeoff_mass_kg
    short = ((45.0, 10.0), (45.0, 11.0))
    feasible = request_for(aircraft, short, ('sphere',), cruise_altitude_m=altitude_m,
                           mass_kg=0.99 * low)
    plan(feasible, aircraft, settings)
    with pytest.raises(Infeasible) as error:
        plan(dataclasses.replace(feasible, mass_kg=1.01 * low), aircraft, settings)
    assert error.value.field == 'cruise_altitude_m, mach, mass_kg'


@pytest.mark.parametrize('changes, field, words', [
    ({'mach': 0.83}, 'mach', 'above the maximum operating Mach of a320; must be within (0, 0.82]'),
    ({'cruise_altitude_m': 12600.0}, 'cruise_altitude_m', 'above the ceiling of a320, 12500 m'),
    ({'cruise_altitude_m': 12500.0, 'mass_kg': 78000.0}, 'cruise_altitude_m, mach, mass_kg',
     'thrust required'),
])
def test_beyond_the_limits_of_an_openap_type_is_infeasible(changes, field, words, settings):
    aircraft = fleet.aircraft_named('a320')
    with pytest.raises(Infeasible) as error:
        plan(dataclasses.replace(request_for(aircraft), **changes), aircraft, settings)
    assert error.value.field == field
    assert words in str(error.value)


def test_the_seeds_b747_is_unchanged(zagreb_london, b747, settings):
    """The seed's figures as README and the brief give them (rounded as printed there)."""
    route_plan = plan(zagreb_london, b747, settings)
    flat = route_plan.model('flat').summary
    rotating = route_plan.model('rotating_sphere').summary
    assert (round(flat.flight_time_s, 1), round(flat.fuel_burned_kg, 1),
            round(flat.arrival_miss_m, 1)) == (5033.4, 20810.1, 128672.5)
    assert (round(rotating.flight_time_s, 1), round(rotating.fuel_burned_kg, 1),
            round(rotating.arrival_miss_m, 3),
            round(math.degrees(rotating.mean_bank_angle_rad), 4)) == (
        5042.1, 20858.6, 0.011, -0.1707)
    assert route_plan.notes == () and route_plan.unavailable_series == ()
    assert np.isfinite(route_plan.model('flat').trajectory.elevator_rad).all()
