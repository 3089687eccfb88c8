# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The levels the planner chooses (``cruise_levels`` auto), flown, against brute force.

- the chosen plan, flown, costs no more (within 0.2 %) than the best constant level of the
  rule or single-step profile that this test builds itself (waypoints placed on the great
  circle by geographiclib, each profile flown by the planner at fixed levels) among those
  the aircraft can climb to at 300 ft/min (OpenAP's own thrust and drag);
- every leg's level obeys the semicircular rule for its true track, east- and westbound;
  ``level_rule`` none never costs more;
- a heavy long-haul departure starts lower than a light one and steps up; the steps are at
  least ``min_step_interval_min`` apart in the flown time;
- an explicit cruise altitude stays the first level; bad fields name themselves.
"""

from dataclasses import replace

from cruise_planner.fleet import aircraft_named
from cruise_planner.physics import plan
from cruise_planner.physics import RouteRequest
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.request import Waypoint
from cruise_planner.physics.vertical.request import VerticalRequest
from geographiclib.geodesic import Geodesic
from openap import aero
from openap import Drag
from openap import Thrust
import pytest

JFK = (40.6413, -73.7781)
LHR = (51.4700, -0.4543)
MACH = 0.84
HEAVY_KG = 330000.0
LIGHT_KG = 250000.0
FOOT = 0.3048
ISA_RADIUS_M = 6356766.0
THRUST = Thrust('b744')
DRAG = Drag('b744')
# ICAO Annex 2 App. 3 table a), RVSM and below: eastern and western semicircles.
EAST = set(range(10, 420, 20)) | {450, 490}
WEST = set(range(20, 410, 20)) | {430, 470}


def altitude_of(flight_level):
    """Return the ISA geometric altitude (m) of a flight level, written out here."""
    h = flight_level * 100 * FOOT
    return ISA_RADIUS_M * h / (ISA_RADIUS_M - h)


def level_of(altitude_m):
    """Return the flight level of an ISA geometric altitude, to the nearest 1,000 ft level."""
    h = ISA_RADIUS_M * altitude_m / (ISA_RADIUS_M + altitude_m)
    return int(round(h / FOOT / 1000.0)) * 10


@pytest.fixture(scope='module')
def b744():
    return aircraft_named('b744')


def request_for(mass_kg, origin=JFK, destination=LHR, **vertical):
    return RouteRequest(*origin, *destination, 10000.0, MACH, mass_kg, 'b744',
                        ('rotating_sphere',), 60.0, 'rk4',
                        vertical=VerticalRequest('auto', **vertical))


def fuel_of(route_plan):
    return route_plan.models[0].summary.fuel_burned_kg


def climb_rate_fpm(mass_kg, flight_level, reserve):
    """
    Return the climb rate (ft/min) a level change can have at a level and Mach, by OpenAP.

    As the cruise's level-change law: OpenAP's maximum cruise thrust (Thrust.cruise) less the
    planner's thrust reserve, minus OpenAP's Drag.clean (lift = weight at 9.80665 m/s^2),
    the energy equation at constant Mach in the ISA (below the tropopause the TAS falls as
    it cools).
    """
    altitude_ft = flight_level * 100.0
    altitude_m = altitude_ft * FOOT
    tas_mps = aero.mach2tas(MACH, altitude_m)
    tas_kt = tas_mps / aero.kts
    thrust = (1.0 - reserve) * THRUST.cruise(tas=tas_kt, alt=altitude_ft)
    drag = DRAG.clean(mass=mass_kg, tas=tas_kt, alt=altitude_ft)
    temperature_k = max(216.65, 288.15 - 0.0065 * altitude_m)
    lapse = -0.0065 if altitude_m < 11000.0 else 0.0
    share = 1.0 + tas_mps ** 2 * lapse / (2.0 * 9.80665 * temperature_k)
    return (thrust - drag) * tas_mps / (mass_kg * 9.80665 * share) / FOOT * 60.0


def fly_fixed(request, aircraft, settings, first_fl, step=None):
    """
    Fly a constant level or one step (route fraction, new level); its fuel, None if not allowed.

    Not allowed: a level the thrust cannot hold, or a level (the first, or the step's at the
    mass there) the aircraft cannot climb to at 300 ft/min (with 5 % margin: the planner's
    own rule, which these brute-force profiles must keep to compete).
    """
    reserve = settings.thrust_reserve_fraction
    if climb_rate_fpm(request.mass_kg, first_fl, reserve) < 315.0:
        return None
    waypoints = ()
    if step is not None:
        fraction, to_fl = step
        line = Geodesic.WGS84.InverseLine(*request_ends(request))
        point = line.Position(fraction * line.s13)
        waypoints = (Waypoint('STEP', point['lat2'], point['lon2'],
                              altitude_m=altitude_of(to_fl)),)
    fixed = replace(request, cruise_altitude_m=altitude_of(first_fl), waypoints=waypoints,
                    vertical=VerticalRequest())
    try:
        route_plan = plan(fixed, aircraft, settings, replays=False)
    except Exception:     # a level the thrust cannot hold: no competitor
        return None
    if step is not None and climb_rate_fpm(route_plan.models[0].nav_log[0].mass_end_kg,
                                           step[1], reserve) < 315.0:
        return None
    return fuel_of(route_plan)


def request_ends(request):
    return (request.origin_latitude_deg, request.origin_longitude_deg,
            request.destination_latitude_deg, request.destination_longitude_deg)


@pytest.fixture(scope='module')
def heavy(b744, settings):
    return plan(request_for(HEAVY_KG), b744, settings, replays=False)


def test_chosen_levels_beat_every_constant_level_and_single_step(heavy, b744, settings):
    request = request_for(HEAVY_KG)
    chosen = fuel_of(heavy)
    brute = {}
    for first in sorted(EAST):
        if not 290 <= first <= 410:
            continue
        brute[(first,)] = fly_fixed(request, b744, settings, first)
        for fraction in (0.1, 0.2, 0.4, 0.6):
            to_fl = first + 20 if first < 410 else None
            if to_fl is not None:
                brute[(first, fraction, to_fl)] = fly_fixed(request, b744, settings, first,
                                                            (fraction, to_fl))
    flown = {key: value for key, value in brute.items() if value is not None}
    assert len(flown) >= 5
    best = min(flown.values())
    assert chosen <= best * 1.002, (chosen, min(flown, key=flown.get), best)
    # The plan's own report is the flight's, and beside it the request's fixed level.
    vertical = heavy.vertical.as_dict()
    assert vertical['vertical_plan']['fuel_kg'] == pytest.approx(chosen, rel=1e-12)
    assert vertical['fixed_level_plan']['fuel_kg'] >= chosen


@pytest.mark.parametrize('origin, destination', [(JFK, LHR), (LHR, JFK)])
def test_every_leg_obeys_the_semicircular_rule(origin, destination, b744, settings):
    route_plan = plan(request_for(HEAVY_KG, origin, destination), b744, settings,
                      replays=False)
    legs = route_plan.models[0].nav_log
    assert len(legs) >= 2
    for leg in legs:
        track_deg = (leg.initial_course_rad * 180.0 / 3.141592653589793) % 360.0
        level = level_of(leg.altitude_m)
        assert level in (EAST if track_deg < 180.0 else WEST), (track_deg, level)


def test_no_rule_never_costs_more(heavy, b744, settings):
    free = plan(request_for(HEAVY_KG, level_rule='none'), b744, settings, replays=False)
    assert free.vertical.predicted_cost_kg <= heavy.vertical.predicted_cost_kg + 1e-6
    assert fuel_of(free) <= fuel_of(heavy) * 1.0005


def test_heavy_starts_low_and_steps_up_light_starts_high(heavy, b744, settings):
    light = plan(request_for(LIGHT_KG), b744, settings, replays=False)
    heavy_levels = [level_of(leg.altitude_m) for leg in heavy.models[0].nav_log]
    light_levels = [level_of(leg.altitude_m) for leg in light.models[0].nav_log]
    assert heavy_levels[0] < light_levels[0]
    assert heavy_levels == sorted(heavy_levels) and heavy_levels[-1] > heavy_levels[0]
    assert len(heavy.vertical.steps) >= 1


@pytest.mark.parametrize('interval_min', [30.0, 90.0])
def test_steps_are_at_least_the_interval_apart(interval_min, b744, settings):
    route_plan = plan(request_for(HEAVY_KG, min_step_interval_min=interval_min), b744,
                      settings, replays=False)
    legs = route_plan.models[0].nav_log
    # A leg ends at each step; the elapsed times of the step points.
    at_s = [leg.elapsed_s for leg, after in zip(legs[:-1], legs[1:])
            if after.altitude_m != leg.altitude_m]
    assert at_s
    gaps_s = [b - a for a, b in zip(at_s[:-1], at_s[1:])]
    assert all(gap >= interval_min * 60.0 for gap in gaps_s), gaps_s


def test_an_explicit_altitude_stays_the_first_level(b744, settings):
    request = replace(request_for(HEAVY_KG), cruise_altitude_m=altitude_of(310),
                      vertical=VerticalRequest('auto', altitude_given=True))
    route_plan = plan(request, b744, settings, replays=False)
    assert level_of(route_plan.models[0].nav_log[0].altitude_m) == 310


@pytest.mark.parametrize('field, vertical', [
    ('cruise_levels', VerticalRequest('sometimes')),
    ('level_rule', VerticalRequest('auto', level_rule='quadrantal')),
    ('min_step_interval_min', VerticalRequest('auto', min_step_interval_min=-1.0)),
    ('min_step_interval_min', VerticalRequest('auto', min_step_interval_min=float('nan')))])
def test_bad_fields_name_themselves(field, vertical, b744, settings):
    with pytest.raises(InvalidRequest) as error:
        plan(replace(request_for(HEAVY_KG), vertical=vertical), b744, settings)
    assert error.value.field == field
