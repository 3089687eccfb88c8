# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
rotating_sphere against Newton's law integrated in an Earth-centred inertial frame.

Derivation: in the inertial frame m dv/dt = F_aero - m GM x/|x|^3, where the aerodynamic
force depends on the Earth-relative velocity v_r = v - Omega x x (no wind) and the local
vertical x/|x|. Integrating that, with no rotating-frame terms at all, and turning the end
state into Earth-fixed longitude/latitude/altitude must give what the Earth-fixed equations
(gravitation GM/r^2 with the centripetal terms on) give under the same forces. Forces are
held open loop: (T - D)/m, L/m and bank fixed, lift normal to v_r in the plane that contains
the local vertical, rotated by the bank about v_r.
"""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics.earth import EARTH_GM_M3PS2
from cruise_planner.physics.earth import EARTH_RADIUS_M
from cruise_planner.physics.earth import EARTH_RATE_RADPS
from cruise_planner.physics.integrate import _rhs
import numpy as np
import pytest
from scipy.integrate import solve_ivp

OMEGA = EARTH_RATE_RADPS
DURATION_S = 1800.0
TANGENTIAL, LIFT, BANK = 0.05, 9.76, math.radians(-0.5)
START = {'lat': math.radians(45.8), 'lon': math.radians(16.0), 'h': 11000.0, 'speed': 265.0,
         'gamma': 0.0, 'course': math.radians(304.0)}


def _inertial_acceleration(x, v):
    v_r = v - np.cross([0.0, 0.0, OMEGA], x)
    e_a = v_r / np.linalg.norm(v_r)
    up = x / np.linalg.norm(x)
    normal_up = up - (up @ e_a) * e_a
    normal_up /= np.linalg.norm(normal_up)
    right = np.cross(e_a, normal_up)
    force = TANGENTIAL * e_a + LIFT * (math.cos(BANK) * normal_up + math.sin(BANK) * right)
    return force - EARTH_GM_M3PS2 * x / np.linalg.norm(x) ** 3


def _enu_basis(lat, lon):
    east = np.array([-math.sin(lon), math.cos(lon), 0.0])
    north = np.array([-math.sin(lat) * math.cos(lon), -math.sin(lat) * math.sin(lon),
                      math.cos(lat)])
    up = np.array([math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)])
    return east, north, up


def inertial_end_point():
    """(lat, lon, h) after DURATION_S from Newton's law in the inertial frame."""
    s = START
    east, north, up = _enu_basis(s['lat'], s['lon'])
    x0 = (EARTH_RADIUS_M + s['h']) * up
    v_r0 = s['speed'] * (math.cos(s['gamma']) * (math.sin(s['course']) * east
                                                 + math.cos(s['course']) * north)
                         + math.sin(s['gamma']) * up)
    v0 = v_r0 + np.cross([0.0, 0.0, OMEGA], x0)

    def rhs(t, z):
        return np.concatenate([z[3:], _inertial_acceleration(z[:3], z[3:])])
    z = solve_ivp(rhs, (0.0, DURATION_S), np.concatenate([x0, v0]), method='DOP853',
                  rtol=1e-13, atol=1e-7).y[:, -1]
    angle = -OMEGA * DURATION_S  # inertial -> Earth-fixed: rotate by -Omega t about z
    c, s_ = math.cos(angle), math.sin(angle)
    x = np.array([c * z[0] - s_ * z[1], s_ * z[0] + c * z[1], z[2]])
    r = np.linalg.norm(x)
    return math.asin(x[2] / r), math.atan2(x[1], x[0]), r - EARTH_RADIUS_M


def earth_fixed_end_point(earth_rate, centripetal):
    """(lat, lon, h) after DURATION_S from the project's rotating_sphere equations."""
    p = np.zeros(L.PARAMETER_SIZE)
    p[L.P_MODEL] = L.MODEL_ROTATING_SPHERE
    p[L.P_EARTH_RATE] = earth_rate
    p[L.P_CENTRIPETAL] = 1.0 if centripetal else 0.0
    p[L.P_GRAVITY_MODEL] = L.GRAVITY_GRAVITATION
    p[L.P_RADIUS] = EARTH_RADIUS_M
    p[L.P_AREA], p[L.P_CD_MIN], p[L.P_CL_ALPHA], p[L.P_CM_DELTA] = 510.97, 0.03, 5.5, -1.2
    p[L.P_STATIC_THRUST], p[L.P_LAPSE], p[L.P_TSFC] = 1e6, 0.75, 1.6e-5
    p[L.P_ROUTE_LENGTH], p[L.P_NORMAL + 2] = 1e7, 1.0
    p[L.P_ORIGIN], p[L.P_TANGENT + 1] = 1.0, 1.0
    p[L.P_CONTROLS] = 1.0
    p[L.P_FIXED_TANGENTIAL], p[L.P_FIXED_LIFT], p[L.P_FIXED_BANK] = TANGENTIAL, LIFT, BANK
    s = START
    y0 = np.zeros(L.STATE_SIZE)
    y0[L.SPEED], y0[L.GAMMA], y0[L.COURSE] = s['speed'], s['gamma'], s['course']
    y0[L.LATITUDE], y0[L.LONGITUDE], y0[L.ALTITUDE], y0[L.MASS] = s['lat'], s['lon'], s['h'], 3e5
    y = solve_ivp(_rhs, (0.0, DURATION_S), y0, method='DOP853', rtol=1e-13, atol=1e-9,
                  args=(p, L.NO_TABLES)).y[:, -1]
    return y[L.LATITUDE], y[L.LONGITUDE], y[L.ALTITUDE]


def separation_m(a, b):
    """Straight-line distance (m) between two (lat, lon, h) points."""
    def cartesian(point):
        lat, lon, h = point
        return (EARTH_RADIUS_M + h) * np.array(
            [math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)])
    return float(np.linalg.norm(cartesian(a) - cartesian(b)))


@pytest.fixture(scope='module')
def inertial():
    """End point of the inertial-frame integration."""
    return inertial_end_point()


def test_rotating_sphere_equals_the_inertial_integration(inertial):
    error_m = separation_m(inertial, earth_fixed_end_point(OMEGA, centripetal=True))
    print(f'inertial cross-check: {error_m:.3e} m after {DURATION_S:.0f} s')
    assert error_m < 1.0


@pytest.mark.parametrize('earth_rate, centripetal, why', [
    (0.0, False, 'no rotation terms at all'),
    (OMEGA, False, 'centripetal terms dropped with pure gravitation'),
    (-OMEGA, True, 'Coriolis and centripetal with the wrong sense of rotation'),
])
def test_the_cross_check_sees_planted_errors(inertial, earth_rate, centripetal, why):
    # The check is only worth something if wrong equations fail it by far.
    assert separation_m(inertial, earth_fixed_end_point(earth_rate, centripetal)) > 1000.0, why
