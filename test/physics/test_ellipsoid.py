# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
rotating_ellipsoid against independent results: geographiclib, closed forms, JSBSim.

- the track: geographiclib's WGS-84 geodesic (its length scaled to the cruise height, the
  distance of each sample from it found by a search over the GeodesicLine, the arrival's
  geodesic distance to London);
- the time: that length over the ISA speed at Mach 0.9, computed here;
- the bank: the closed form of the bank that holds a geodesic against Coriolis, with the
  geodetic latitude, M and N; and JSBSim's 747 trimmed near Zagreb on its WGS-84 rotating
  Earth (-0.155 deg at 11000 m, Mach 0.85, /work/shared/notes/physics.md);
- normal gravity: Somigliana's end values, the free-air gradient, and GM + J2 + centrifugal;
- f = 0: the rotating_sphere model with R = a, to 1e-9.
"""

import dataclasses
import math

from cruise_planner.physics import layout as L
from cruise_planner.physics import plan
from cruise_planner.physics import planner as planner_module
from cruise_planner.physics.earth import WGS84_EARTH_RATE_RADPS
from cruise_planner.physics.earth import WGS84_FLATTENING
from cruise_planner.physics.earth import WGS84_GAMMA_EQUATOR_MPS2
from cruise_planner.physics.earth import WGS84_GAMMA_POLE_MPS2
from cruise_planner.physics.earth import WGS84_J2
from cruise_planner.physics.earth import WGS84_SEMI_MAJOR_AXIS_M
from cruise_planner.physics.gravity import gravitation_meridian_mps2
from cruise_planner.physics.gravity import normal_gravity_mps2
from cruise_planner.physics.gravity import somigliana_gravity_mps2
from geographiclib.geodesic import Geodesic
import numpy as np
import pytest
from scipy.optimize import brentq

A_M, F = 6378137.0, 1.0 / 298.257223563
E2 = F * (2.0 - F)
OMEGA = 7.292115e-5
ALTITUDE_M = 11000.0


def _radii(lat_rad):
    w = np.sqrt(1.0 - E2 * np.sin(lat_rad) ** 2)
    return A_M * (1.0 - E2) / w ** 3, A_M / w


def _somigliana(lat_rad, h_m):
    # TR8350.2 ch. 4 (Somigliana and the height correction), typed here, not imported.
    s2 = np.sin(lat_rad) ** 2
    m = 0.00344978650684
    return (9.7803253359 * (1 + 0.00193185265241 * s2) / np.sqrt(1 - E2 * s2)
            * (1 - 2 / A_M * (1 + F + m - 2 * F * s2) * h_m + 3 * h_m ** 2 / A_M ** 2))


def _isa_speed_of_sound_mps(geometric_m):
    geopotential = 6356766.0 * geometric_m / (6356766.0 + geometric_m)
    return math.sqrt(1.4 * 287.05287 * (288.15 - 0.0065 * geopotential))


@pytest.fixture(scope='module')
def ellipsoid_plan(zagreb_london, b747, settings):
    """Zagreb-London on the rotating ellipsoid (the seed's cruise)."""
    request = dataclasses.replace(zagreb_london, earth_models=('rotating_ellipsoid',))
    return request, plan(request, b747, settings).model('rotating_ellipsoid')


@pytest.fixture(scope='module')
def line(zagreb_london):
    """Return geographiclib's WGS-84 GeodesicLine Zagreb -> London."""
    r = zagreb_london
    return Geodesic.WGS84.InverseLine(r.origin_latitude_deg, r.origin_longitude_deg,
                                      r.destination_latitude_deg, r.destination_longitude_deg)


def _length_at_height_m(line, height_m, count=4001):
    # ds_h / ds = sqrt(((M+h)/M cos a)^2 + ((N+h)/N sin a)^2): north and east speeds of a point
    # at height h above a foot point moving along the geodesic; Simpson's rule.
    s = np.linspace(0.0, line.s13, count)
    points = [line.Position(x) for x in s]
    lat = np.radians([q['lat2'] for q in points])
    azimuth = np.radians([q['azi2'] for q in points])
    meridian, prime_vertical = _radii(lat)
    rate = np.hypot((meridian + height_m) / meridian * np.cos(azimuth),
                    (prime_vertical + height_m) / prime_vertical * np.sin(azimuth))
    weights = np.ones(count)
    weights[1:-1:2], weights[2:-1:2] = 4.0, 2.0
    return float(weights @ rate) * (s[1] - s[0]) / 3.0


def test_distance_flown_is_the_geodesic_scaled_to_the_cruise_height(ellipsoid_plan, line):
    _, result = ellipsoid_plan
    expected_m = _length_at_height_m(line, ALTITUDE_M)
    print(f'flown {result.summary.ground_distance_m:.3f} m, geodesic at 11 km '
          f'{expected_m:.3f} m, at the surface {line.s13:.3f} m')
    assert result.summary.ground_distance_m == pytest.approx(expected_m, abs=1.0)
    # The sphere's great circle (1337.07 km at the surface) is far outside that.
    assert abs(result.summary.ground_distance_m - expected_m) < 1e-3 * (line.s13 - 1337073.0)


def test_arrival_within_10_m_of_the_destination(ellipsoid_plan):
    request, result = ellipsoid_plan
    summary = result.summary
    miss = Geodesic.WGS84.Inverse(summary.arrival_latitude_deg, summary.arrival_longitude_deg,
                                  request.destination_latitude_deg,
                                  request.destination_longitude_deg)['s12']
    print(f'arrival {miss:.4f} m from London (summary {summary.arrival_miss_m:.4f} m)')
    assert miss < 10.0
    assert summary.arrival_miss_m == pytest.approx(miss, abs=1e-3)


def test_cross_track_within_10_m_along_the_route(ellipsoid_plan, line):
    _, result = ellipsoid_plan
    trajectory = result.trajectory
    distances = []
    for lat, lon, flown in zip(trajectory.latitude_deg, trajectory.longitude_deg,
                               trajectory.distance_m):
        # The foot point: where the line's direction is perpendicular to the way to the sample.
        def ahead_m(s, lat=lat, lon=lon):
            foot = line.Position(s)
            way = Geodesic.WGS84.Inverse(foot['lat2'], foot['lon2'], lat, lon)
            return way['s12'] * math.cos(math.radians(way['azi1'] - foot['azi2']))
        guess = flown * line.s13 / trajectory.distance_m[-1]
        foot = line.Position(brentq(ahead_m, guess - 3000.0, guess + 3000.0, xtol=1e-7))
        distances.append(Geodesic.WGS84.Inverse(foot['lat2'], foot['lon2'], lat, lon)['s12'])
    distances = np.array(distances)
    print(f'largest distance from the geodesic {distances.max():.4f} m')
    assert distances.max() < 10.0
    # The published cross-track is that distance, signed.
    assert np.abs(trajectory.cross_track_m) == pytest.approx(distances, abs=1e-3)


def test_calm_flight_time_is_geodesic_length_over_ground_speed(ellipsoid_plan, line):
    request, result = ellipsoid_plan
    ground_speed = request.mach * _isa_speed_of_sound_mps(ALTITUDE_M)
    expected_s = _length_at_height_m(line, ALTITUDE_M) / ground_speed
    assert result.summary.flight_time_s == pytest.approx(expected_s, rel=5e-4)
    # 0.05 % is much tighter than the sphere's 0.24 % shorter route.
    assert 5e-4 < 1 - 1337073.0 / line.s13


def test_bank_is_the_closed_form_with_geodetic_latitude_and_radii(ellipsoid_plan):
    # Level, holding the geodesic: lateral specific force -2 Omega V sin(phi) (the geodesic's
    # own turning cancels the curvature term), vertical g - V^2 (sin^2 psi/(N+h) +
    # cos^2 psi/(M+h)) - 2 Omega V cos(phi) sin(psi); tan(bank) = lateral / vertical.
    _, result = ellipsoid_plan
    t = result.trajectory
    inner = slice(2, -2)
    lat = np.radians(t.latitude_deg[inner])
    speed, course = t.ground_speed_mps[inner], t.course_rad[inner]
    meridian, prime_vertical = _radii(lat)
    h = t.altitude_m[inner]
    vertical = (_somigliana(lat, h) - speed ** 2 * (np.sin(course) ** 2 / (prime_vertical + h)
                                                    + np.cos(course) ** 2 / (meridian + h))
                - 2 * OMEGA * speed * np.cos(lat) * np.sin(course))
    expected = np.arctan2(-2 * OMEGA * speed * np.sin(lat), vertical)
    # The issue asks for 0.5 %; it agrees to 0.01 %, which also tells the geodetic latitude
    # from the geocentric one (0.19 deg apart here: 0.3 % in the bank).
    assert t.bank_angle_rad[inner] == pytest.approx(expected, rel=5e-4)
    geocentric = np.arctan((1 - E2) * np.tan(lat))
    assert not np.allclose(np.arctan2(-2 * OMEGA * speed * np.sin(geocentric), vertical),
                           t.bank_angle_rad[inner], rtol=5e-4, atol=0)


def test_bank_near_zagreb_matches_jsbsim(zagreb_london, b747, settings):
    # JSBSim's 747 trimmed at 11000 m, Mach 0.85, on its rotating WGS-84 Earth near Zagreb
    # needs -0.155 deg of bank to hold its track.
    request = dataclasses.replace(zagreb_london, mach=0.85, earth_models=('rotating_ellipsoid',))
    t = plan(request, b747, settings).model('rotating_ellipsoid').trajectory
    near_zagreb = t.time_s <= 600.0
    bank_deg = np.degrees(t.bank_angle_rad[near_zagreb])
    print(f'bank near Zagreb {bank_deg.min():.4f} .. {bank_deg.max():.4f} deg')
    assert bank_deg == pytest.approx(-0.155, rel=0.03)


def test_zero_flattening_is_the_rotating_sphere_of_radius_a(zagreb_london, b747, settings):
    request = dataclasses.replace(zagreb_london, earth_models=('rotating_sphere',))
    common = {'gravity_model': L.GRAVITY_GRAVITATION, 'centripetal': True,
              'earth_rate_radps': WGS84_EARTH_RATE_RADPS, 'radius_m': WGS84_SEMI_MAJOR_AXIS_M}
    runs = []
    for model, extra in (('rotating_sphere', {}), ('rotating_ellipsoid', {'flattening': 0.0})):
        arrays = planner_module.kernel_parameters(request, b747, model, settings, **common,
                                                  **extra)
        runs.append(planner_module.integrate_model(request, b747, model, settings,
                                                   arrays=arrays))
    (t_s, y_s, _, _), (t_e, y_e, _, _) = runs
    assert t_s.shape == t_e.shape
    assert np.max(np.abs(t_s - t_e)) < 1e-9
    # Every state to 1e-9, relative to its size where that is above 1 (distance, mass, time).
    assert np.max(np.abs(y_s - y_e) / np.maximum(1.0, np.abs(y_s))) < 1e-9
    # Not the same flight as WGS-84's: the check is not vacuous.
    arrays = planner_module.kernel_parameters(request, b747, 'rotating_ellipsoid', settings,
                                              **common)
    t_w, _, _, _ = planner_module.integrate_model(request, b747, 'rotating_ellipsoid', settings,
                                                  arrays=arrays)
    assert abs(t_w[-1] - t_s[-1]) > 1.0


def test_somigliana_ends_and_free_air_gradient():
    # k is consistent with both end values (a typo in k or e^2 shows at the pole).
    assert somigliana_gravity_mps2(0.0, 0.0) == pytest.approx(WGS84_GAMMA_EQUATOR_MPS2, abs=1e-12)
    assert somigliana_gravity_mps2(math.pi / 2, 0.0) == pytest.approx(WGS84_GAMMA_POLE_MPS2,
                                                                      abs=1e-9)
    # Free-air gradient at 45 deg: 0.3086 mGal/m.
    phi = math.radians(45.0)
    gradient = (somigliana_gravity_mps2(phi, 0.0) - somigliana_gravity_mps2(phi, 100.0)) / 100.0
    assert gradient == pytest.approx(3.086e-6, rel=1e-3)
    for lat in (0.0, 30.0, 45.0, 89.0):
        for h in (0.0, 11000.0):
            assert somigliana_gravity_mps2(math.radians(lat), h) == pytest.approx(
                _somigliana(math.radians(lat), h), rel=1e-14)


@pytest.mark.parametrize('lat_deg', [0.0, 20.0, 45.8, 60.0, 89.0])
@pytest.mark.parametrize('h_m', [0.0, 11000.0])
def test_gravitation_with_j2_and_centrifugal_is_normal_gravity(lat_deg, h_m):
    # Two independent formulas for the same field: Somigliana's closed form, and GM + J2 +
    # the centrifugal term as vectors. They agree to the size of the J4 terms left out
    # (1.5e-5), and the sum acts along the ellipsoid normal to 2e-5 rad; without the
    # centrifugal term or J2 they differ by 3e-3 and 1e-3.
    phi = math.radians(lat_deg)
    g_north, g_down = gravitation_meridian_mps2(phi, h_m, WGS84_SEMI_MAJOR_AXIS_M,
                                                WGS84_FLATTENING, WGS84_J2)
    _, prime_vertical = _radii(phi)
    centrifugal = OMEGA ** 2 * (prime_vertical + h_m) * math.cos(phi)
    g_north -= centrifugal * math.sin(phi)
    g_down -= centrifugal * math.cos(phi)
    normal = somigliana_gravity_mps2(phi, h_m)
    assert math.hypot(g_north, g_down) == pytest.approx(normal, rel=1.5e-5)
    assert abs(g_north / g_down) < 2e-5
    # The seed's eq. 3.8 agrees with it to 1e-4 too.
    assert normal_gravity_mps2(phi, h_m) == pytest.approx(normal, rel=1e-4)
