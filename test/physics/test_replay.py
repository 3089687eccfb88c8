# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Replays: each simpler model's plan flown open loop in the rotating-ellipsoid world.

Independent results: the Coriolis closed form (wings level, the lateral offset of a rotating
world from a non-rotating one grows as Omega V sin(phi) t^2), geographiclib (where a geodesic
launched at the great circle's course ends; geodesic lengths), and the rotating_ellipsoid
plan's own world (its replay must end where it did).
"""

import dataclasses
import math

from cruise_planner.conversion.plan_json import plan_to_dict
from cruise_planner.physics import plan
from cruise_planner.physics import RouteRequest
from cruise_planner.physics.replay import replay_in_ellipsoid
from cruise_planner.physics.request import MAX_ROUTE_LATITUDE_DEG
from geographiclib.geodesic import Geodesic
import numpy as np
import pytest

OMEGA = 7.292115e-5
MODELS = ('flat', 'sphere', 'rotating_sphere', 'rotating_ellipsoid')


@pytest.fixture(scope='module')
def four_models(zagreb_london, b747, settings):
    """Zagreb-London planned on all four Earth models (so with three replays)."""
    request = dataclasses.replace(zagreb_london, earth_models=MODELS)
    return request, plan(request, b747, settings)


def _lateral_m(lat_a, lon_a, course_a, lat_b, lon_b):
    # Offset of b from a, perpendicular to the course at a (+ right), geographiclib.
    way = Geodesic.WGS84.Inverse(lat_a, lon_a, lat_b, lon_b)
    return way['s12'] * math.sin(math.radians(way['azi1']) - course_a)


def test_a_replay_for_each_simpler_model(four_models):
    _, route_plan = four_models
    assert [r.model for r in route_plan.replays] == ['flat', 'sphere', 'rotating_sphere']
    replays = plan_to_dict(route_plan)['comparison']['replay']
    assert set(replays) == {'flat', 'sphere', 'rotating_sphere'}
    for name, entry in replays.items():
        assert {'miss_m', 'max_deviation_m'} <= set(entry)
        assert entry['miss_m'] == route_plan.replay(name).miss_m
        # It ends where the plan said it would arrive: at the plan's flight time.
        assert entry['flight_time_s'] == pytest.approx(
            route_plan.model(name).summary.flight_time_s, abs=1e-6)
    # Wings level across a rotating Earth: hundreds of km; with the sphere's Coriolis: ~km.
    assert replays['flat']['miss_m'] > 200e3 and replays['sphere']['miss_m'] > 200e3
    assert 1e3 < replays['rotating_sphere']['miss_m'] < 10e3


def test_wings_level_drift_is_the_coriolis_closed_form(four_models, b747, settings):
    # The sphere plan (no Coriolis: wings level) flown in the rotating world and in the same
    # world at rest: apart by Omega V sin(phi) t^2 across the track, for small t.
    request, route_plan = four_models
    sphere = route_plan.model('sphere')
    rotating = route_plan.replay('sphere').trajectory
    at_rest = replay_in_ellipsoid(request, b747, settings, sphere,
                                  earth_rate_radps=0.0).trajectory
    speed = sphere.trajectory.ground_speed_mps[0]
    for index in (4, 10, 20):
        t = rotating.time_s[index]
        lateral = _lateral_m(at_rest.latitude_deg[index], at_rest.longitude_deg[index],
                             at_rest.course_rad[index], rotating.latitude_deg[index],
                             rotating.longitude_deg[index])
        phi = math.radians(rotating.latitude_deg[index // 2])
        expected = OMEGA * speed * math.sin(phi) * t * t
        print(f't = {t:.0f} s: lateral {lateral:.1f} m, Omega V sin(phi) t^2 {expected:.1f} m')
        assert lateral == pytest.approx(expected, rel=0.01)


def test_rotating_sphere_plan_ends_where_its_geometry_sends_it(four_models):
    # With Coriolis cancelled, the rotating_sphere plan flies a geodesic launched at the
    # great circle's initial course, for the great circle's time. Across the track it ends
    # where geographiclib's geodesic of that course and the route's length ends; along it,
    # short by the geodesic's length at height minus the sphere plan's distance flown.
    request, route_plan = four_models
    replay = route_plan.replay('rotating_sphere')
    trajectory = route_plan.model('rotating_sphere').trajectory
    ends = (request.origin_latitude_deg, request.origin_longitude_deg,
            request.destination_latitude_deg, request.destination_longitude_deg)
    line = Geodesic.WGS84.InverseLine(*ends)
    launched = Geodesic.WGS84.Direct(ends[0], ends[1], math.degrees(trajectory.course_rad[0]),
                                     line.s13)
    off = Geodesic.WGS84.Inverse(ends[2], ends[3], launched['lat2'], launched['lon2'])['s12']
    print(f'end cross-track {replay.end_cross_track_m:.1f} m, launched geodesic {off:.1f} m')
    assert abs(replay.end_cross_track_m) == pytest.approx(off, rel=0.03)
    ellipsoid = route_plan.model('rotating_ellipsoid').summary
    at_height = ellipsoid.ground_distance_m  # = the geodesic at 11 km (test_ellipsoid)
    short_m = (at_height - trajectory.distance_m[-1]) * line.s13 / at_height
    assert replay.end_along_track_to_go_m == pytest.approx(short_m, rel=0.01)
    assert replay.miss_m == pytest.approx(math.hypot(off, short_m), rel=0.02)


def test_the_ellipsoid_plan_replayed_in_its_own_world_ends_where_it_did(
        zagreb_london, b747, settings):
    # The converged plan (DOP853): its replay must land within 10 m of London. At the
    # default RK4 step (30 s) the plan's bank is within 2e-7 rad of the converged one, which
    # an 84-minute open-loop flight turns into ~25 m; see docs/design-notes.md.
    request = dataclasses.replace(zagreb_london, earth_models=('rotating_ellipsoid',),
                                  integrator='adaptive')
    result = plan(request, b747, settings).model('rotating_ellipsoid')
    replay = replay_in_ellipsoid(request, b747, settings, result)
    print(f'own-world replay: {replay.miss_m:.3f} m from London, max deviation '
          f'{replay.max_deviation_m:.3f} m')
    assert replay.miss_m < 10.0
    assert replay.max_deviation_m < 10.0
    assert np.max(np.abs(replay.trajectory.altitude_m - result.trajectory.altitude_m)) < 1.0


def test_a_replay_that_drifts_over_a_pole_ends_before_it(b747, settings):
    # A plan near the pole whose start is turned due north: flown open loop it would cross
    # the pole, where latitude/longitude are singular; the replay stops at the last sample
    # within the latitudes routes may reach.
    request = RouteRequest(88.0, 0.0, 88.0, 90.0, 11000.0, 0.85, 300000.0, 'b747', ('sphere',),
                           30.0, 'rk4')
    result = plan(request, b747, settings).model('sphere')
    result.trajectory.course_rad[0] = 0.0
    replay = replay_in_ellipsoid(request, b747, settings, result)
    assert replay.flight_time_s < result.summary.flight_time_s
    assert np.all(np.abs(replay.trajectory.latitude_deg) <= MAX_ROUTE_LATITUDE_DEG)
    assert replay.trajectory.latitude_deg[-1] > 89.0
    assert math.isfinite(replay.miss_m) and math.isfinite(replay.max_deviation_m)


def test_no_replays_without_the_ellipsoid(zagreb_london, b747, settings):
    route_plan = plan(zagreb_london, b747, settings)
    assert route_plan.replays == []
    assert 'replay' not in plan_to_dict(route_plan)['comparison']
