# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Great-circle geometry against geographiclib on a sphere (f = 0) and on WGS-84."""

import math

from cruise_planner.physics import geodesy
from geographiclib.geodesic import Geodesic
import numpy as np
import pytest

SPHERE = Geodesic(6371000.0, 0.0)
ZAGREB = (45.814166666666665, 15.977777777777778)
LONDON = (51.50972222222222, -0.11805555555555555)
PAIRS = [(ZAGREB, LONDON), ((-33.94, 151.17), (51.47, -0.45)), ((0.0, 0.0), (10.0, 100.0)),
         ((64.1, -21.9), (-54.8, -68.3)), ((10.0, 20.0), (30.0, 20.0))]


@pytest.mark.parametrize('a, b', PAIRS)
def test_distance_and_initial_course_match_geographiclib_sphere(a, b):
    line = SPHERE.Inverse(a[0], a[1], b[0], b[1])
    assert geodesy.great_circle_distance_m(a[0], a[1], b[0], b[1]) == pytest.approx(
        line['s12'], abs=1e-6)
    course = math.degrees(geodesy.initial_course_rad(*map(math.radians, (a[0], a[1], b[0], b[1]))))
    assert course == pytest.approx(line['azi1'] % 360.0, abs=1e-9)


def test_zagreb_london_anchor_figures():
    # Notes: 1337.073 km and 304.08 deg on R = 6371 km; 1340.218 km on WGS-84.
    sphere_km = geodesy.great_circle_distance_m(*ZAGREB, *LONDON) / 1000
    wgs84_km = geodesy.wgs84_geodesic_distance_m(*ZAGREB, *LONDON) / 1000
    assert sphere_km == pytest.approx(1337.073, abs=1e-3)
    assert wgs84_km == pytest.approx(1340.218, abs=1e-3)


@pytest.mark.parametrize('along_m, offset_m', [(300e3, 5000.0), (900e3, -20000.0), (10e3, 1.0)])
def test_cross_and_along_track(along_m, offset_m):
    # Build a point with geographiclib: along the great circle, then perpendicular to it
    # (to the right for a positive offset).
    line = SPHERE.InverseLine(*ZAGREB, *LONDON)
    foot = line.Position(along_m)
    point = SPHERE.Direct(foot['lat2'], foot['lon2'], foot['azi2'] + 90.0, offset_m)
    cross, along = geodesy.cross_and_along_track_m(
        *map(math.radians, (point['lat2'], point['lon2'], *ZAGREB, *LONDON)))
    assert cross == pytest.approx(offset_m, abs=1e-6)
    assert along == pytest.approx(along_m, abs=1e-3 + 1e-6 * abs(offset_m))


@pytest.mark.parametrize('a, b', [(ZAGREB, LONDON), ((0.0, 10.0), (40.0, 60.0)),
                                  ((-20.0, -60.0), (35.0, 10.0))])
def test_orthodrome_eq_3_9_passes_through_geographiclib_points(a, b):
    line = SPHERE.InverseLine(a[0], a[1], b[0], b[1])
    for fraction in np.linspace(0.0, 1.0, 11):
        point = line.Position(fraction * line.s13)
        latitude = geodesy.orthodrome_latitude_rad(math.radians(point['lon2']),
                                                   *map(math.radians, (a[0], a[1], b[0], b[1])))
        assert math.degrees(latitude) == pytest.approx(point['lat2'], abs=1e-9)


def test_orthodrome_refuses_meridional_routes():
    with pytest.raises(ValueError):
        geodesy.orthodrome_latitude_rad(0.1, 0.1, 0.1, 0.5, 0.1)


def test_azimuthal_equidistant_keeps_distance_and_azimuth_from_the_centre():
    east, north = geodesy.azimuthal_equidistant_m(*map(math.radians, (*LONDON, *ZAGREB)))
    line = SPHERE.Inverse(*ZAGREB, *LONDON)
    assert math.hypot(east, north) == pytest.approx(line['s12'], abs=1e-6)
    azimuth_deg = math.degrees(math.atan2(east, north)) % 360
    assert azimuth_deg == pytest.approx(line['azi1'] % 360, abs=1e-9)


def test_highest_latitude_of_a_segment():
    # London-Los Angeles style route bulges north of both ends; Clairaut gives the vertex.
    a, b = (51.47, -0.45), (33.94, -118.4)
    course = math.radians(SPHERE.Inverse(*a, *b)['azi1'])
    vertex = math.degrees(math.acos(abs(math.sin(course) * math.cos(math.radians(a[0])))))
    top = math.degrees(geodesy.highest_latitude_rad(*map(math.radians, (*a, *b))))
    assert top == pytest.approx(vertex, abs=1e-3)
    assert math.degrees(geodesy.highest_latitude_rad(*map(math.radians, (*ZAGREB, *LONDON)))) \
        == pytest.approx(LONDON[0], abs=1e-9)


@pytest.mark.parametrize('a, b', [((-33.94, 151.17), (-33.39, -70.79)), ((51.47, -0.45),
                                  (35.55, 139.78)), ((10.0, 20.0), (-10.0, 40.0)),
                                  ((60.0, 0.0), (60.0, 10.0)), ((-5.0, 0.0), (-70.0, 2.0))])
def test_highest_latitude_against_sampled_geographiclib_points(a, b):
    line = SPHERE.InverseLine(*a, *b)
    sampled = max(abs(line.Position(f * line.s13)['lat2']) for f in np.linspace(0, 1, 20001))
    top = math.degrees(geodesy.highest_latitude_rad(*map(math.radians, (*a, *b))))
    assert top == pytest.approx(sampled, abs=1e-4)
