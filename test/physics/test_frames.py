# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Transformation matrices of eq. 2.1-2.4 and the Coriolis acceleration of eq. 3.1-3.5."""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics.dynamics import rotating_sphere_accelerations
from cruise_planner.physics.dynamics import sphere_accelerations
from cruise_planner.testing.modules import import_beside
import numpy as np
import pytest

frames = import_beside(__file__, 'frames')

ANGLES = [(0.28, 0.80, 0.02, 5.3), (-2.0, -0.6, -0.05, 1.1), (1.0, 1.2, 0.0, 3.0)]


@pytest.mark.parametrize('lon, lat, gamma, chi', ANGLES)
def test_matrices_are_rotations_and_compose_as_eq_2_3(lon, lat, gamma, chi):
    loe = frames.carried_from_geocentric(lon, lat)
    lvo = frames.velocity_from_carried(gamma, chi)
    lve = frames.velocity_from_geocentric(lon, lat, gamma, chi)
    for matrix in (loe, lvo, lve):
        assert matrix @ matrix.T == pytest.approx(np.eye(3), abs=1e-14)
        assert np.linalg.det(matrix) == pytest.approx(1.0)
    assert lve == pytest.approx(lvo @ loe, abs=1e-15)


def test_eq_2_1_as_printed_is_the_azimuth_pi_over_2_case():
    lon, lat = 0.3, 0.7
    sl, cl, sp, cp = math.sin(lon), math.cos(lon), math.sin(lat), math.cos(lat)
    printed = np.array([[-sl, cl, 0.0], [cl * sp, sp * sl, -cp], [-cp * cl, -cp * sl, -sp]])
    loe = frames.carried_from_geocentric(lon, lat, math.pi / 2)
    assert loe == pytest.approx(printed, abs=1e-15)


def test_carried_frame_is_north_east_down():
    lon, lat = 0.3, 0.7
    loe = frames.carried_from_geocentric(lon, lat)
    up = np.array([math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)])
    east = np.array([-math.sin(lon), math.cos(lon), 0.0])
    assert loe[2] == pytest.approx(-up)
    assert loe[1] == pytest.approx(east)


@pytest.mark.parametrize('lon, lat, gamma, chi', ANGLES)
def test_eq_3_1_and_3_5_closed_forms_equal_the_matrix_products(lon, lat, gamma, chi):
    omega = 7.2921159e-5
    omega_v = frames.earth_rate_velocity_frame(lat, gamma, chi, omega)
    printed_3_1 = omega * np.array([
        math.sin(lat) * math.sin(gamma) + math.cos(lat) * math.cos(gamma) * math.cos(chi),
        -math.cos(lat) * math.sin(chi),
        -(math.cos(gamma) * math.sin(lat) - math.cos(lat) * math.cos(chi) * math.sin(gamma))])
    assert omega_v == pytest.approx(printed_3_1, abs=1e-18)
    by_matrices = frames.coriolis_acceleration_velocity_frame(250.0, lat, gamma, chi, omega)
    closed = frames.coriolis_acceleration_closed_form(250.0, lat, gamma, chi, omega)
    assert by_matrices == pytest.approx(closed, abs=1e-15)


@pytest.mark.parametrize('lon, lat, gamma, chi', ANGLES)
def test_dynamics_coriolis_terms_are_minus_a_k(lon, lat, gamma, chi):
    # In the velocity frame (x along V, y right, z down): V cos(g) dchi/dt gets -a_K,y and
    # V dgamma/dt (positive up, i.e. along -z) gets +a_K,z.
    omega = 7.2921159e-5
    y = np.zeros(L.STATE_SIZE)
    y[L.SPEED], y[L.GAMMA], y[L.COURSE] = 250.0, gamma, chi
    y[L.LONGITUDE], y[L.LATITUDE] = lon, lat
    y[L.ALTITUDE] = 11000.0
    p = np.zeros(L.PARAMETER_SIZE)
    p[L.P_MODEL], p[L.P_EARTH_RATE], p[L.P_RADIUS] = L.MODEL_ROTATING_SPHERE, omega, 6371000.0
    p[L.P_GRAVITY_MODEL] = L.GRAVITY_NORMAL
    a_rot = np.array(rotating_sphere_accelerations(y, p))
    a_sph = np.array(sphere_accelerations(y, p))
    a_k = frames.coriolis_acceleration_velocity_frame(250.0, lat, gamma, chi, omega)
    assert a_rot - a_sph == pytest.approx([-a_k[0], a_k[2], -a_k[1]], abs=1e-14)
