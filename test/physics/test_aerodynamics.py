# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Aerodynamics and propulsion of the B747 against hand calculations of the seed's case."""

import math

from cruise_planner.physics.aerodynamics import drag_coefficient
from cruise_planner.physics.aerodynamics import trim_alpha_elevator
from cruise_planner.physics.propulsion import thrust_available_n
import numpy as np
import pytest


def test_trim_solves_the_2x2_system_of_eq_4_2(b747):
    a = b747.performance
    for cl, cm0 in ((0.42, 0.0), (0.6, 0.05), (0.2, -0.03)):
        alpha, delta = trim_alpha_elevator(cl, a.cl0, a.cl_alpha_per_rad, a.cl_delta_per_rad, cm0,
                                           a.cm_alpha_per_rad, a.cm_delta_per_rad)
        matrix = np.array([[a.cl_alpha_per_rad, a.cl_delta_per_rad],
                           [a.cm_alpha_per_rad, a.cm_delta_per_rad]])
        expected = np.linalg.solve(matrix, [cl - a.cl0, -cm0])
        assert (alpha, delta) == pytest.approx(tuple(expected), rel=1e-12)


def test_drag_polar_minimum_and_curvature(b747):
    k = 1.0 / (math.pi * 7.0 * 0.85)
    assert b747.performance.induced_drag_factor == pytest.approx(k)
    assert drag_coefficient(0.0, 0.0305, k, 0.0) == 0.0305
    # CD = CDmin + K (CL - CL_minD)^2, not CDmin + K (CL - CL_minD^2) as printed.
    assert drag_coefficient(0.5, 0.0305, k, 0.1) == pytest.approx(0.0305 + k * 0.16)


def test_seed_case_needs_about_260_kn_and_is_feasible(b747):
    # M0.9 at 11 km: rho = 0.36480, a = 295.154 (USSA-76 table), W = m g (eq. 3.8 at 45.8 N).
    rho, speed = 0.36480, 0.9 * 295.154
    weight = b747.reference_mass_kg * 9.7775
    q_s = 0.5 * rho * speed ** 2 * 510.97
    cl = weight / q_s
    thrust_required = q_s * (0.0305 + cl ** 2 / (math.pi * 7.0 * 0.85))
    assert thrust_required == pytest.approx(263e3, rel=0.01)
    seed = b747.performance
    available = thrust_available_n(rho, b747.engine_count * seed.static_thrust_per_engine_n,
                                   seed.thrust_lapse_density_exponent)
    assert available == pytest.approx(4 * 252.4e3 * (rho / 1.225) ** 0.75, rel=1e-9)
    assert thrust_required < available
