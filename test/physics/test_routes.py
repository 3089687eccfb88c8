# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Routes through waypoints: legs, fly-by turns, step climbs and the navigation log.

Every expected figure is computed here independently: geographiclib for the great circles and
geodesics (``Geodesic(R, 0)`` is the sphere), the fly-by geometry for the turns (radius
R = Vg^2 / (g0 tan(bank)), anticipation R tan(turn / 2), closest approach
R (1 / cos(turn / 2) - 1), saving 2 R tan(turn / 2) - R turn), the ISA and the aircraft's
data for a hand integration of the climb law.
"""

import dataclasses
import math

from cruise_planner.physics import Infeasible, InvalidRequest, plan
from cruise_planner.physics.gravity import normal_gravity_mps2
from cruise_planner.physics.request import Waypoint
from cruise_planner.testing.interpreted import compiled_and_interpreted
from cruise_planner.testing.interpreted import KERNEL_SCRIPT
from geographiclib.geodesic import Geodesic
import numpy as np
import pytest

SPHERE = Geodesic(6371000.0, 0.0)
WGS84 = Geodesic.WGS84
G0 = 9.80665
ISA_R, ISA_GAMMA = 287.05287, 1.4
LDZA, LOWW, EDDF, EGLL = (45.7429, 16.0688), (48.1103, 16.5697), (50.0333, 8.5706), (
    51.4706, -0.46194)


def stratosphere(height_m):
    """ISA above 11 km geopotential: (density, speed of sound), written out here."""
    geopotential = 6356766.0 * height_m / (6356766.0 + height_m)
    pressure = 22632.06 * math.exp(-G0 * (geopotential - 11000.0) / (ISA_R * 216.65))
    return pressure / (ISA_R * 216.65), math.sqrt(ISA_GAMMA * ISA_R * 216.65)


def turn_radius_m(settings, ground_speed_mps):
    bank = math.radians(settings.bank_limit_deg - settings.turn_bank_margin_deg)
    return ground_speed_mps ** 2 / (G0 * math.tan(bank))


def route(request, points, **changes):
    """Return the request flown from points[0] to points[-1] through the points between."""
    waypoints = tuple(p if isinstance(p, Waypoint) else Waypoint(f'P{i}', *p)
                      for i, p in enumerate(points[1:-1], start=1))
    first = points[0] if not isinstance(points[0], Waypoint) else (
        points[0].latitude_deg, points[0].longitude_deg)
    return dataclasses.replace(
        request, origin_latitude_deg=first[0], origin_longitude_deg=first[1],
        destination_latitude_deg=points[-1][0], destination_longitude_deg=points[-1][1],
        waypoints=waypoints, **changes)


def on_the_path(geodesic, start, end, fractions):
    line = geodesic.InverseLine(*start, *end)
    return [(line.Position(f * line.s13)['lat2'], line.Position(f * line.s13)['lon2'])
            for f in fractions]


def course_changes(geodesic, points):
    """Course change (rad, + right) at every inner point: azimuth out minus azimuth in."""
    changes = []
    for a, b, c in zip(points[:-2], points[1:-1], points[2:]):
        into = geodesic.Inverse(*a, *b)['azi2']
        out = geodesic.Inverse(*b, *c)['azi1']
        changes.append(math.radians((out - into + 180.0) % 360.0 - 180.0))
    return changes


def closest_approach_m(track, point):
    """
    Return the track's closest approach to a point (m).

    The haversine distance at each sample, then a parabola through the squared distances of
    the five samples around the nearest one.
    """
    lat, lon = np.radians(track.latitude_deg), np.radians(track.longitude_deg)
    lat0, lon0 = np.radians(point)
    apart = 2 * 6371000.0 * np.arcsin(np.sqrt(
        np.sin((lat - lat0) / 2) ** 2
        + np.cos(lat) * np.cos(lat0) * np.sin((lon - lon0) / 2) ** 2))
    j = int(np.clip(np.argmin(apart), 2, apart.size - 3))
    t = track.time_s[j - 2:j + 3] - track.time_s[j]
    a, b, c = np.polyfit(t, apart[j - 2:j + 3] ** 2, 2)
    return math.sqrt(c - b * b / (4 * a))


def zigzag(start, course_deg, turns_deg, leg_m=250000.0):
    """Points from start: legs of leg_m on the sphere, turning by each of turns_deg."""
    points, heading = [start], course_deg
    for turn in list(turns_deg) + [0.0]:
        step = SPHERE.Direct(*points[-1], heading, leg_m)
        points.append((step['lat2'], step['lon2']))
        heading = step['azi2'] + turn
    return points


ALL_MODELS = ('flat', 'sphere', 'rotating_sphere', 'rotating_ellipsoid')


@pytest.mark.parametrize('model', ALL_MODELS)
def test_waypoints_on_the_direct_path_give_the_direct_plan(zagreb_london, b747, settings,
                                                           model):
    direct = dataclasses.replace(zagreb_london, earth_models=(model,))
    geodesic = WGS84 if model == 'rotating_ellipsoid' else SPHERE
    ends = ((direct.origin_latitude_deg, direct.origin_longitude_deg),
            (direct.destination_latitude_deg, direct.destination_longitude_deg))
    middle = on_the_path(geodesic, *ends, (0.2, 0.45, 0.8))
    through = route(direct, [ends[0], *middle, ends[1]])
    reference = plan(direct, b747, settings, replays=False).models[0].summary
    result = plan(through, b747, settings, replays=False).models[0]
    assert len(result.nav_log) == 4
    # The issue asks for 0.1 %; the legs on one path differ only by rounding.
    assert result.summary.flight_time_s == pytest.approx(reference.flight_time_s, rel=1e-6)
    assert result.summary.fuel_burned_kg == pytest.approx(reference.fuel_burned_kg, rel=1e-6)
    assert max(e.passed_within_m for e in result.nav_log) < 1.0


def test_legs_are_their_great_circles_less_the_fly_by_savings(zagreb_london, b747, settings):
    points = [LDZA, LOWW, EDDF, EGLL]
    request = route(zagreb_london, points, earth_models=('sphere', 'flat'), mach=0.85,
                    sample_interval_s=10.0)
    result = plan(request, b747, settings, replays=False)
    speed = 0.85 * stratosphere(11000.0)[1]
    radius = turn_radius_m(settings, speed)

    def expected(lengths, changes, scale):
        savings = [0.0] + [2 * radius * math.tan(abs(c) / 2) - radius * abs(c)
                           for c in changes] + [0.0]
        return [scale * (length - 0.5 * (savings[k] + savings[k + 1]))
                for k, length in enumerate(lengths)]

    sphere = result.model('sphere')
    lengths = [SPHERE.Inverse(*a, *b)['s12'] for a, b in zip(points[:-1], points[1:])]
    want = expected(lengths, course_changes(SPHERE, points), 1.0 + 11000.0 / 6371000.0)
    got = [e.distance_m for e in sphere.nav_log]
    assert got == pytest.approx(want, abs=5.0)
    assert sum(got) == pytest.approx(sphere.summary.ground_distance_m, rel=1e-12)

    # The flat model's legs: straight lines between the points' azimuthal equidistant images.
    plane = []
    for point in points:
        line = SPHERE.Inverse(*points[0], *point)
        plane.append((line['s12'] * math.sin(math.radians(line['azi1'])),
                      line['s12'] * math.cos(math.radians(line['azi1']))))
    plane = np.array(plane)
    steps = np.diff(plane, axis=0)
    courses = np.arctan2(steps[:, 0], steps[:, 1])
    changes = [(b - a + math.pi) % (2 * math.pi) - math.pi for a, b in zip(courses, courses[1:])]
    flat = result.model('flat')
    want = expected(np.hypot(steps[:, 0], steps[:, 1]), changes, 1.0)
    got = [e.distance_m for e in flat.nav_log]
    assert got == pytest.approx(want, abs=5.0)
    assert sum(got) == pytest.approx(flat.summary.ground_distance_m, rel=1e-12)
    # The savings are what is tested: far larger than the tolerance.
    assert 2 * radius * math.tan(abs(changes[0]) / 2) - radius * abs(changes[0]) > 1500.0


def test_ellipsoid_legs_are_their_geodesics_less_the_fly_by_savings(zagreb_london, b747,
                                                                    settings):
    points = [LDZA, LOWW, EDDF, EGLL]
    request = route(zagreb_london, points, earth_models=('rotating_ellipsoid',), mach=0.85,
                    sample_interval_s=10.0)
    result = plan(request, b747, settings, replays=False).models[0]
    height = 11000.0
    radius = turn_radius_m(settings, 0.85 * stratosphere(height)[1])
    e2 = WGS84.f * (2 - WGS84.f)

    def flown_m(a, b, cut_start, cut_end):
        # The geodesic at height h: ds (1 + h (cos^2 az / M + sin^2 az / N)), cut at its ends.
        line = WGS84.InverseLine(*a, *b)
        s = np.linspace(cut_start, line.s13 - cut_end, 400)
        total = 0.0
        for s0, s1 in zip(s[:-1], s[1:]):
            mid = line.Position(0.5 * (s0 + s1))
            phi, az = math.radians(mid['lat2']), math.radians(mid['azi2'])
            w2 = 1 - e2 * math.sin(phi) ** 2
            n = WGS84.a / math.sqrt(w2)
            m = n * (1 - e2) / w2
            total += (s1 - s0) * (1 + height * (math.cos(az) ** 2 / m + math.sin(az) ** 2 / n))
        return total

    changes = [0.0] + course_changes(WGS84, points) + [0.0]
    want = []
    for k, (a, b) in enumerate(zip(points[:-1], points[1:])):
        cut = [radius * math.tan(abs(c) / 2) for c in (changes[k], changes[k + 1])]
        arcs = [0.5 * radius * abs(c) for c in (changes[k], changes[k + 1])]
        want.append(flown_m(a, b, *cut) + (1 + height / 6371000.0) * sum(arcs))
    assert [e.distance_m for e in result.nav_log] == pytest.approx(want, abs=5.0)


def test_the_track_passes_within_the_fly_by_bound_of_turns_up_to_45_deg(
        zagreb_london, b747, settings):
    turns = (40.0, -45.0, 30.0, -20.0)
    points = zigzag(LDZA, 300.0, turns)
    base = route(zagreb_london, points, earth_models=('sphere', 'rotating_sphere'), mach=0.85)
    fine = plan(dataclasses.replace(base, sample_interval_s=1.0), b747, settings,
                replays=False)
    coarse = plan(base, b747, settings, replays=False)
    radius = turn_radius_m(settings, 0.85 * stratosphere(11000.0)[1])
    for model in ('sphere', 'rotating_sphere'):
        track = fine.model(model).trajectory
        for index, (change, point) in enumerate(zip(course_changes(SPHERE, points),
                                                    points[1:-1])):
            assert abs(math.degrees(change)) == pytest.approx(abs(turns[index]), abs=1.0)
            closest = closest_approach_m(track, point)
            bound = radius * (1 / math.cos(change / 2) - 1)
            assert closest == pytest.approx(bound, abs=20.0), (model, index)
            assert closest < 2000.0
            # The nav log's passing distance (30 s samples, an integrator event) agrees.
            assert coarse.model(model).nav_log[index].passed_within_m == pytest.approx(
                closest, abs=15.0)


def test_a_turn_across_a_strong_wind_is_flown_by_the_lift_not_the_engines(zagreb_london, b747,
                                                                          settings):
    # Turning at a constant TAS in a steady wind, the air-relative motion is a steady banked
    # turn: the ground speed changes by the wind's projection, the lift's horizontal part
    # provides that, and the thrust stays the drag (written out here: q S CD from the ISA
    # density, the TAS and the drag coefficient). 60 m/s across 30 deg turns, 1 s samples.
    points = zigzag(LDZA, 300.0, (30.0, -30.0))
    request = route(zagreb_london, points, earth_models=('sphere', 'rotating_sphere'),
                    mach=0.85, sample_interval_s=1.0, wind_north_mps=60.0)
    # The ISA at 11000 m (10981 m geopotential, just below the tropopause), written out.
    temperature = 288.15 - 0.0065 * 6356766.0 * 11000.0 / (6356766.0 + 11000.0)
    density = 101325.0 * (temperature / 288.15) ** (G0 / (0.0065 * ISA_R)) / (
        ISA_R * temperature)
    speed = 0.85 * math.sqrt(ISA_GAMMA * ISA_R * temperature)
    for model in plan(request, b747, settings, replays=False).models:
        track = model.trajectory
        assert np.max(np.abs(track.bank_angle_rad)) > math.radians(15.0)      # the arcs
        drag = (0.5 * density * track.airspeed_mps ** 2 * b747.reference_area_m2
                * track.drag_coefficient)
        assert np.max(np.abs(track.thrust_n / drag - 1.0)) < 0.01, model.earth_model
        np.testing.assert_allclose(track.airspeed_mps, speed, rtol=1e-6)


def test_step_climb_matches_a_hand_integration_of_the_climb_law(zagreb_london, b747,
                                                                settings):
    ends = ((zagreb_london.origin_latitude_deg, zagreb_london.origin_longitude_deg),
            (zagreb_london.destination_latitude_deg, zagreb_london.destination_longitude_deg))
    top = 12000.0
    (point,) = on_the_path(SPHERE, *ends, (0.3,))
    request = route(zagreb_london, [ends[0], Waypoint('CLIMB', *point, top), ends[1]],
                    earth_models=ALL_MODELS, mach=0.85, sample_interval_s=10.0)
    result = plan(request, b747, settings, replays=False)
    for model in result.models:
        track, log = model.trajectory, model.nav_log
        after = track.time_s > log[0].elapsed_s + 600.0
        assert np.all(np.abs(track.altitude_m[after] - top) < 50.0), model.earth_model
        assert abs(track.altitude_m[-1] - top) < 1.0
        assert np.all(track.altitude_m <= top + 50.0)
        assert [e.altitude_m for e in log] == [11000.0, top]

    # The climb law, integrated here for the flat model (constant gravity, no curvature):
    # vertical speed (h_ref - h) / tau_h at most 1000 ft/min, the flight-path angle following
    # it with tau_gamma, constant Mach (constant TAS in the isothermal stratosphere), thrust
    # = drag + m g sin(gamma), fuel flow = TSFC x thrust.
    flat = result.model('flat')
    start_s, mass = flat.nav_log[0].elapsed_s, flat.nav_log[0].mass_end_kg
    g = normal_gravity_mps2(math.radians(ends[0][0]), 11000.0)
    speed = 0.85 * stratosphere(11000.0)[1]
    data = b747.performance
    area = b747.reference_area_m2
    h, gamma, step, t = 11000.0, 0.0, 0.05, 0.0
    reached, fuel_at = None, {}
    while t < 1200.0 + 1e-9:
        sin_cmd = min((top - h) / (settings.tau_altitude_s * speed),
                      settings.level_change_vertical_speed_mps / speed)
        gamma_rate = (math.asin(sin_cmd) - gamma) / settings.tau_gamma_s
        lift = mass * (speed * gamma_rate + g * math.cos(gamma))
        q = 0.5 * stratosphere(h)[0] * speed ** 2
        cl = lift / (q * area)
        drag = q * area * (data.cd_min + data.induced_drag_factor * (cl - data.cl_min_drag) ** 2)
        thrust = drag + mass * g * math.sin(gamma)
        if reached is None and top - h <= 50.0:
            reached = t
        for mark in (300.0, 600.0, 1200.0):
            if abs(t - mark) < 0.5 * step:
                fuel_at[mark] = mass
        h += step * speed * math.sin(gamma)
        gamma += step * gamma_rate
        mass -= step * data.tsfc_kgpns * thrust
        t += step
    times = flat.trajectory.time_s - start_s
    heights = flat.trajectory.altitude_m
    planned_reach = np.interp(top - 50.0, heights[times > 0], times[times > 0])
    assert planned_reach == pytest.approx(reached, abs=1.0)
    start_mass = flat.nav_log[0].mass_end_kg
    assert sorted(fuel_at) == [300.0, 600.0, 1200.0]
    for mark, hand_mass in fuel_at.items():
        planned = start_mass - np.interp(mark, times, flat.trajectory.mass_kg)
        assert planned == pytest.approx(start_mass - hand_mass, rel=1e-3), mark
    assert planned_reach > 200.0       # a real climb: 1000 m at 1000 ft/min and the capture


def test_nav_log_adds_up_to_the_summary(zagreb_london, b747, settings):
    request = route(zagreb_london, [LDZA, LOWW, Waypoint('EDDF', *EDDF, 12000.0), EGLL],
                    earth_models=ALL_MODELS, wind_east_mps=25.0, wind_north_mps=-10.0)
    result = plan(request, b747, settings, replays=False)
    for model in result.models:
        log, summary = model.nav_log, model.summary
        assert [(e.from_name, e.to_name) for e in log] == [
            ('origin', 'P1'), ('P1', 'EDDF'), ('EDDF', 'destination')]
        assert log[-1].elapsed_s == summary.flight_time_s
        assert log[-1].fuel_total_kg == summary.fuel_burned_kg
        assert sum(e.time_s for e in log) == pytest.approx(summary.flight_time_s, rel=1e-12)
        assert sum(e.fuel_kg for e in log) == pytest.approx(summary.fuel_burned_kg, rel=1e-12)
        for entry in log:
            assert entry.mean_ground_speed_mps == pytest.approx(entry.distance_m / entry.time_s)
            # The wind along the leg's course (constant wind; the turns are short).
            along = 25.0 * math.sin(entry.initial_course_rad) - 10.0 * math.cos(
                entry.initial_course_rad)
            assert entry.mean_wind_component_mps == pytest.approx(along, abs=2.5)
        assert log[0].initial_course_rad == pytest.approx(
            math.radians(SPHERE.Inverse(*LDZA, *LOWW)['azi1']) % (2 * math.pi), abs=2e-3)


def test_bad_routes_are_refused_naming_the_waypoint(zagreb_london, b747, settings):
    def refused(points, error, field, **changes):
        with pytest.raises(error) as caught:
            plan(route(zagreb_london, points, **changes), b747, settings)
        assert caught.value.field.startswith(field), caught.value
        return str(caught.value)

    reverse = SPHERE.Direct(*LOWW, SPHERE.Inverse(*LDZA, *LOWW)['azi2'] + 150.0, 200000.0)
    message = refused([LDZA, LOWW, (reverse['lat2'], reverse['lon2']), EGLL], InvalidRequest,
                      'via[0]')
    assert '120' in message
    refused([LDZA, LOWW, LOWW, EGLL], InvalidRequest, 'via[1]')
    refused([LDZA, (91.0, 10.0), EGLL], InvalidRequest, 'via[0].latitude')
    refused([LDZA, Waypoint('HIGH', *LOWW, 14500.0), EGLL], Infeasible, 'via[0].altitude_m')
    refused([LDZA, Waypoint('FAST', *LOWW, None, 0.99), EGLL], Infeasible, 'via[0].mach')
    near = SPHERE.Direct(*LOWW, 300.0, 5000.0)
    refused([LDZA, LOWW, (near['lat2'], near['lon2']), EGLL], InvalidRequest, 'via[')


def test_a_climb_the_thrust_cannot_fly_is_infeasible_naming_the_waypoint(zagreb_london,
                                                                         settings):
    from cruise_planner.fleet import load_aircraft
    a320 = load_aircraft('a320')
    request = route(zagreb_london, [LDZA, Waypoint('UP', *LOWW, a320.ceiling_m - 10.0), EGLL],
                    aircraft='a320', mass_kg=a320.maximum_takeoff_mass_kg, mach=0.78,
                    cruise_altitude_m=10000.0, earth_models=('sphere',))
    with pytest.raises(Infeasible) as caught:
        plan(request, a320, settings)
    assert caught.value.field.startswith('via[0]')


def test_rk4_on_a_route_equals_dop853(zagreb_london, b747, settings):
    request = route(zagreb_london, [LDZA, LOWW, Waypoint('EDDF', *EDDF, 12000.0), EGLL],
                    earth_models=ALL_MODELS, mach=0.85, wind_east_mps=20.0)
    fast = plan(request, b747, settings, replays=False)
    reference = plan(dataclasses.replace(request, integrator='adaptive'), b747,
                     dataclasses.replace(settings, adaptive_rtol=1e-11), replays=False)
    for f, r in zip(fast.models, reference.models):
        assert f.summary.flight_time_s == pytest.approx(r.summary.flight_time_s, abs=0.05)
        assert f.summary.fuel_burned_kg == pytest.approx(r.summary.fuel_burned_kg, abs=0.2)
        for a, b in zip(f.nav_log, r.nav_log):
            assert a.passed_within_m == pytest.approx(b.passed_within_m, abs=5.0)
            assert a.distance_m == pytest.approx(b.distance_m, abs=5.0)
            assert a.elapsed_s == pytest.approx(b.elapsed_s, abs=0.05)
        assert np.max(np.abs(f.trajectory.cross_track_m - r.trajectory.cross_track_m)) < 20.0


_INTERPRETED = KERNEL_SCRIPT + r"""
from cruise_planner.physics.route_events import passage_rate_m
for model in request.earth_models:
    p, tables = kernel_parameters(request, load_aircraft(request.aircraft), model, settings)
    y = initial_state(request, p)
    # On the second leg's fly-by arc near LOWW, and on the third leg, climbing.
    for leg, lat, lon, altitude in ((1.5, 48.05, 16.52, 11000.0), (2.0, 50.2, 7.5, 11400.0)):
        y[L.LEG], y[L.ALTITUDE] = leg, altitude
        y[L.LATITUDE], y[L.LONGITUDE] = np.radians([lat, lon])
        y[L.FLAT_EAST], y[L.FLAT_NORTH] = 30000.0 * leg, 250000.0 * leg
        y[L.COURSE], y[L.GAMMA] = 5.0, 0.004
        dydt, aux = np.empty(L.STATE_SIZE), np.empty(L.AUX_SIZE)
        evaluate(y, p, tables, dydt, aux)
        out.append(np.concatenate([dydt, aux, [passage_rate_m(y, p, tables)]]).tolist())
print(json.dumps(out))
"""


def test_the_compiled_route_kernel_equals_interpreted_python(zagreb_london):
    import json
    request = route(zagreb_london, [LDZA, LOWW, Waypoint('EDDF', *EDDF, 12000.0), EGLL],
                    earth_models=ALL_MODELS, wind_east_mps=20.0)
    argument = json.dumps(dataclasses.asdict(request))
    compiled, interpreted = compiled_and_interpreted(_INTERPRETED, argument)
    assert np.isfinite(compiled).all()
    assert compiled == pytest.approx(interpreted, rel=1e-12, abs=1e-15)
