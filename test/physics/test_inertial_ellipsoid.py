# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
rotating_ellipsoid against Newton's law integrated in an Earth-centred inertial frame.

The sphere test's method (test_inertial_crosscheck.py), over the WGS-84 ellipsoid. In the
inertial frame m dv/dt = F_aero - m grad(gravitation), gravitation GM (+ J2 as an option,
Cartesian form); the aerodynamic force depends on the Earth-relative velocity
v_r = v - Omega x x and on the local vertical, here the *ellipsoid normal* at the geodetic
latitude of the current position (converted from Cartesian by its own iteration here). No
rotating-frame term is written anywhere in this file. The end state, turned into Earth-fixed
Cartesian coordinates, must match the model's geodetic end point (gravitation + centripetal
terms, open-loop forces) to 1 m after 30 minutes; planted errors must miss by kilometres.
"""

import json
import math
import os
import subprocess
import sys

from cruise_planner.physics import layout as L
from cruise_planner.physics import planner as planner_module
from cruise_planner.physics.integrate import _rhs
import numpy as np
import pytest
from scipy.integrate import solve_ivp

GM = 3.986004418e14
A_M, F = 6378137.0, 1.0 / 298.257223563
E2 = F * (2.0 - F)
OMEGA = 7.292115e-5
J2 = 1.08262982131e-3
DURATION_S = 1800.0
TANGENTIAL, LIFT, BANK = 0.05, 9.76, math.radians(-0.5)
START = {'lat': math.radians(45.8), 'lon': math.radians(16.0), 'h': 11000.0, 'speed': 265.0,
         'gamma': 0.0, 'course': math.radians(304.0)}


def geodetic_to_cartesian(lat, lon, h):
    """Earth-fixed Cartesian position (m) of a geodetic point on WGS-84."""
    prime_vertical = A_M / math.sqrt(1.0 - E2 * math.sin(lat) ** 2)
    return np.array([(prime_vertical + h) * math.cos(lat) * math.cos(lon),
                     (prime_vertical + h) * math.cos(lat) * math.sin(lon),
                     (prime_vertical * (1.0 - E2) + h) * math.sin(lat)])


def cartesian_to_geodetic(x):
    """(lat, lon, h) of an Earth-fixed position: fixed-point iteration on the latitude."""
    rho = math.hypot(x[0], x[1])
    lat = math.atan2(x[2], rho * (1.0 - E2))
    for _ in range(10):
        prime_vertical = A_M / math.sqrt(1.0 - E2 * math.sin(lat) ** 2)
        lat = math.atan2(x[2] + E2 * prime_vertical * math.sin(lat), rho)
    prime_vertical = A_M / math.sqrt(1.0 - E2 * math.sin(lat) ** 2)
    return lat, math.atan2(x[1], x[0]), rho / math.cos(lat) - prime_vertical


def _rotate_z(vector, angle):
    c, s = math.cos(angle), math.sin(angle)
    return np.array([c * vector[0] - s * vector[1], s * vector[0] + c * vector[1], vector[2]])


def _gravitation(x, j2):
    r2 = x @ x
    r = math.sqrt(r2)
    k = 1.5 * j2 * A_M ** 2 / r2
    z2 = x[2] ** 2 / r2
    return -GM / r ** 3 * np.array([x[0] * (1 + k * (1 - 5 * z2)), x[1] * (1 + k * (1 - 5 * z2)),
                                    x[2] * (1 + k * (3 - 5 * z2))])


def _acceleration(t, x, v, j2):
    omega = np.array([0.0, 0.0, OMEGA])
    v_r = v - np.cross(omega, x)
    lat, lon, _ = cartesian_to_geodetic(_rotate_z(x, -OMEGA * t))
    up = _rotate_z(np.array([math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon),
                             math.sin(lat)]), OMEGA * t)
    e_a = v_r / np.linalg.norm(v_r)
    normal_up = up - (up @ e_a) * e_a
    normal_up /= np.linalg.norm(normal_up)
    right = np.cross(e_a, normal_up)
    force = TANGENTIAL * e_a + LIFT * (math.cos(BANK) * normal_up + math.sin(BANK) * right)
    return force + _gravitation(x, j2)


def inertial_end_point(j2):
    """Earth-fixed Cartesian position after DURATION_S from Newton's law (inertial frame)."""
    s = START
    lat, lon = s['lat'], s['lon']
    east = np.array([-math.sin(lon), math.cos(lon), 0.0])
    north = np.array([-math.sin(lat) * math.cos(lon), -math.sin(lat) * math.sin(lon),
                      math.cos(lat)])
    up = np.array([math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)])
    x0 = geodetic_to_cartesian(lat, lon, s['h'])
    v_r0 = s['speed'] * (math.cos(s['gamma']) * (math.sin(s['course']) * east
                                                 + math.cos(s['course']) * north)
                         + math.sin(s['gamma']) * up)
    v0 = v_r0 + np.cross([0.0, 0.0, OMEGA], x0)

    def rhs(t, z):
        return np.concatenate([z[3:], _acceleration(t, z[:3], z[3:], j2)])
    z = solve_ivp(rhs, (0.0, DURATION_S), np.concatenate([x0, v0]), method='DOP853',
                  rtol=1e-13, atol=1e-7).y[:, -1]
    return _rotate_z(z[:3], -OMEGA * DURATION_S)


def model_parameters(request, b747, settings, earth_rate, centripetal, j2):
    """Return the rotating_ellipsoid kernel's arrays: gravitation, open-loop forces."""
    p, tables = planner_module.kernel_parameters(
        request, b747, 'rotating_ellipsoid', settings, earth_rate_radps=earth_rate,
        gravity_model=L.GRAVITY_GRAVITATION, centripetal=centripetal, j2=j2)
    p[L.P_CONTROLS] = L.CONTROLS_FIXED
    p[L.P_FIXED_TANGENTIAL], p[L.P_FIXED_LIFT], p[L.P_FIXED_BANK] = TANGENTIAL, LIFT, BANK
    return p, tables


def start_state():
    """Return the model's state at START."""
    s = START
    y0 = np.zeros(L.STATE_SIZE)
    y0[L.SPEED], y0[L.GAMMA], y0[L.COURSE] = s['speed'], s['gamma'], s['course']
    y0[L.LATITUDE], y0[L.LONGITUDE], y0[L.ALTITUDE], y0[L.MASS] = s['lat'], s['lon'], s['h'], 3e5
    return y0


def model_end_point(p, tables):
    """Earth-fixed Cartesian position after DURATION_S from the model's equations."""
    y = solve_ivp(_rhs, (0.0, DURATION_S), start_state(), method='DOP853', rtol=1e-13,
                  atol=1e-9, args=(p, tables)).y[:, -1]
    return geodetic_to_cartesian(y[L.LATITUDE], y[L.LONGITUDE], y[L.ALTITUDE])


@pytest.fixture(scope='module')
def inertial():
    """End points of the inertial integration, point-mass GM and with J2."""
    return {0.0: inertial_end_point(0.0), J2: inertial_end_point(J2)}


@pytest.mark.parametrize('j2', [0.0, J2])
def test_rotating_ellipsoid_equals_the_inertial_integration(inertial, zagreb_london, b747,
                                                            settings, j2):
    p, tables = model_parameters(zagreb_london, b747, settings, OMEGA, True, j2)
    error_m = float(np.linalg.norm(inertial[j2] - model_end_point(p, tables)))
    print(f'inertial cross-check over WGS-84, J2 = {j2:g}: {error_m:.3e} m after '
          f'{DURATION_S:.0f} s')
    assert error_m < 1.0


@pytest.mark.parametrize('earth_rate, centripetal, j2_model, j2_world, why', [
    (0.0, False, 0.0, 0.0, 'no rotation terms at all'),
    (OMEGA, False, 0.0, 0.0, 'centripetal term dropped with pure gravitation'),
    (-OMEGA, True, 0.0, 0.0, 'Coriolis and centripetal with the wrong sense of rotation'),
    (OMEGA, True, J2, 0.0, 'J2 in the model, not in the world'),
    (OMEGA, True, 0.0, J2, 'J2 in the world, not in the model'),
])
def test_the_cross_check_sees_planted_errors(inertial, zagreb_london, b747, settings,
                                             earth_rate, centripetal, j2_model, j2_world, why):
    p, tables = model_parameters(zagreb_london, b747, settings, earth_rate, centripetal,
                                 j2_model)
    assert np.linalg.norm(inertial[j2_world] - model_end_point(p, tables)) > 1000.0, why


_SWAPPED_RADII = r"""
import json, sys
from cruise_planner.physics import dynamics
sys.path.insert(0, sys.argv[1])
import test_inertial_ellipsoid as check
from cruise_planner.config import load_planner_defaults
from cruise_planner.fleet import load_aircraft
from cruise_planner.physics import PlannerSettings, RouteRequest
request = RouteRequest(**json.loads(sys.argv[2]))
settings = PlannerSettings.from_parameters(load_planner_defaults())
p, tables = check.model_parameters(request, load_aircraft('b747'), settings, check.OMEGA, True,
                                   0.0)
radii = dynamics.ellipsoid_radii_m
dynamics.ellipsoid_radii_m = lambda latitude, p: radii(latitude, p)[::-1]
print(json.dumps(check.model_end_point(p, tables).tolist()))
"""


def test_the_cross_check_sees_meridian_and_prime_vertical_radii_swapped(inertial, zagreb_london):
    # A code error, not a parameter: the kernels run interpreted (NUMBA_DISABLE_JIT=1) in a
    # subprocess, with M and N swapped in every equation that uses them.
    import dataclasses
    output = subprocess.run(
        [sys.executable, '-c', _SWAPPED_RADII, os.path.dirname(__file__),
         json.dumps(dataclasses.asdict(zagreb_london))],
        env=dict(os.environ, NUMBA_DISABLE_JIT='1'), check=True, capture_output=True,
        text=True).stdout
    assert np.linalg.norm(inertial[0.0] - np.array(json.loads(output))) > 1000.0
