# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The ellipsoid's path geometry (geodesic_path) against geographiclib's GeodesicLine.

Truth: points a known distance c to the right of the geodesic, made with geographiclib
(Direct from a point of the line, at its azimuth + 90 deg, over c): their cross-track must be
c and their along-track the line's distance of the foot point; the path course on the line
is the line's azimuth. Independent of the table and the n-vector formulas under test.
"""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics.earth import WGS84_FLATTENING
from cruise_planner.physics.earth import WGS84_SEMI_MAJOR_AXIS_M
from cruise_planner.physics.geodesic_path import geodesic_table
from cruise_planner.physics.geodesic_path import geodesic_track
from cruise_planner.physics.geodesy import cross_and_along_track_m
from geographiclib.geodesic import Geodesic
import numpy as np
import pytest

ROUTES = {
    'zagreb_london': (45.814167, 15.977778, 51.509722, -0.118056),
    'frankfurt_singapore': (50.0379, 8.5622, 1.3644, 103.9915),
    'athens_sydney': (37.9364, 23.9445, -33.9461, 151.1772),
    'along_the_equator': (0.5, -30.0, 0.3, 60.0),
    'over_the_antimeridian_and_north': (60.0, -150.0, 62.0, 30.0),
    'along_a_meridian': (-40.0, 10.0, 50.0, 10.0),
}


def _parameters(ends, semi_major_m=WGS84_SEMI_MAJOR_AXIS_M, flattening=WGS84_FLATTENING):
    table, spacing_m, length_m, _ = geodesic_table(*ends, semi_major_m, flattening)
    p = np.zeros(L.PARAMETER_SIZE)
    p[L.P_MODEL] = L.MODEL_ROTATING_ELLIPSOID
    p[L.P_RADIUS], p[L.P_FLATTENING] = semi_major_m, flattening
    p[L.P_GEODESIC_OFFSET] = 0.0
    p[L.P_GEODESIC_SEGMENTS] = table.size // L.GEODESIC_ROW
    p[L.P_GEODESIC_SPACING] = spacing_m
    return p, table, length_m


def _track(p, table, lat_deg, lon_deg, height_m=0.0, distance_m=0.0):
    y = np.zeros(L.STATE_SIZE)
    y[L.LATITUDE], y[L.LONGITUDE] = math.radians(lat_deg), math.radians(lon_deg)
    y[L.ALTITUDE], y[L.DISTANCE], y[L.SPEED] = height_m, distance_m, 250.0
    return geodesic_track(y, p, table)


def _angle_apart_deg(a_deg, b_deg):
    return abs((a_deg - b_deg + 180.0) % 360.0 - 180.0)


def _offset_points(ends, count, offset_m, seed=1):
    """(along s, lat, lon, azimuth at the foot) of points offset_m right of the geodesic."""
    line = Geodesic.WGS84.InverseLine(*ends)
    rng = np.random.default_rng(seed)
    for s in np.concatenate([[0.0, line.s13], rng.uniform(0.0, line.s13, count)]):
        foot = line.Position(s)
        point = Geodesic.WGS84.Direct(foot['lat2'], foot['lon2'], foot['azi2'] + 90.0, offset_m)
        yield s, point['lat2'], point['lon2'], foot['azi2']


@pytest.mark.parametrize('name', ROUTES)
def test_points_on_the_geodesic(name):
    p, table, length_m = _parameters(ROUTES[name])
    assert length_m == pytest.approx(Geodesic.WGS84.Inverse(*ROUTES[name])['s12'], abs=1e-6)
    for s, lat, lon, azimuth in _offset_points(ROUTES[name], 150, 0.0):
        cross, along, course, _ = _track(p, table, lat, lon)
        assert abs(cross) < 1e-3
        assert along == pytest.approx(s, abs=1e-3)
        # At height 0 the path course is the geodesic's azimuth.
        assert _angle_apart_deg(math.degrees(course), azimuth) < 1e-6


@pytest.mark.parametrize('name', ROUTES)
@pytest.mark.parametrize('offset_m, tolerance_m', [(10.0, 1e-3), (-2000.0, 0.01),
                                                   (20000.0, 0.5)])
def test_points_off_the_geodesic(name, offset_m, tolerance_m):
    p, table, _ = _parameters(ROUTES[name])
    for s, lat, lon, _ in _offset_points(ROUTES[name], 60, offset_m):
        cross, along, _, _ = _track(p, table, lat, lon)
        assert cross == pytest.approx(offset_m, abs=tolerance_m)
        assert along == pytest.approx(s, abs=tolerance_m)


def test_far_off_the_geodesic_to_a_fraction_of_the_offset():
    # First order in the ellipsoid's variation over the offset: a replay's drift of hundreds
    # of km is measured to 0.03 %.
    for name in ('zagreb_london', 'frankfurt_singapore', 'over_the_antimeridian_and_north'):
        p, table, _ = _parameters(ROUTES[name])
        for _, lat, lon, _ in _offset_points(ROUTES[name], 40, -300e3):
            assert _track(p, table, lat, lon)[0] == pytest.approx(-300e3, rel=3e-4)


def test_the_segment_is_found_from_any_first_guess():
    p, table, length_m = _parameters(ROUTES['athens_sydney'])
    s, lat, lon, _ = next(_offset_points(ROUTES['athens_sydney'], 1, 500.0, seed=3))
    answers = {_track(p, table, lat, lon, distance_m=guess)[:2]
               for guess in (0.0, s, length_m, 3.0 * length_m)}
    assert len(answers) == 1


def test_course_at_height_keeps_the_foot_point_on_the_geodesic():
    # North and east speeds of the foot point are M/(M+h) and N/(N+h) of the aircraft's; the
    # course the geometry gives at 11 km must move the foot point at the geodesic's azimuth.
    ends = ROUTES['frankfurt_singapore']
    p, table, _ = _parameters(ends)
    a, f = WGS84_SEMI_MAJOR_AXIS_M, WGS84_FLATTENING
    e2 = f * (2 - f)
    largest_turn_deg = 0.0
    for _, lat, lon, azimuth in _offset_points(ends, 20, 0.0):
        _, _, course, _ = _track(p, table, lat, lon, height_m=11000.0)
        w = math.sqrt(1 - e2 * math.sin(math.radians(lat)) ** 2)
        meridian, prime_vertical = a * (1 - e2) / w ** 3, a / w
        foot = math.atan2(math.sin(course) * prime_vertical / (prime_vertical + 11000.0),
                          math.cos(course) * meridian / (meridian + 11000.0))
        assert _angle_apart_deg(math.degrees(foot), azimuth) < 1e-7
        largest_turn_deg = max(largest_turn_deg, _angle_apart_deg(math.degrees(course), azimuth))
    # Not vacuous: at 11 km the course differs from the azimuth by far more than that.
    assert largest_turn_deg > 1e-4


def test_with_zero_flattening_it_is_the_great_circle():
    radius = 6371000.0
    ends = ROUTES['frankfurt_singapore']
    p, table, length_m = _parameters(ends, semi_major_m=radius, flattening=0.0)
    lat1, lon1, lat2, lon2 = map(math.radians, ends)
    rng = np.random.default_rng(5)
    for lat, lon in zip(rng.uniform(5.0, 45.0, 50), rng.uniform(10.0, 100.0, 50)):
        cross, along, _, _ = _track(p, table, lat, lon)
        expected_cross, expected_along = cross_and_along_track_m(
            math.radians(lat), math.radians(lon), lat1, lon1, lat2, lon2, radius)
        assert cross == pytest.approx(expected_cross, abs=1e-6)
        assert along == pytest.approx(expected_along, abs=1e-6)
