# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Eq. 3.8 normal gravity against WGS-84 normal gravity (Somigliana) and the inverse square."""

import math

from cruise_planner.physics.gravity import gravitation_mps2
from cruise_planner.physics.gravity import normal_gravity_mps2
import pytest


def somigliana_mps2(latitude_rad):
    """WGS-84 normal gravity on the ellipsoid (NIMA TR8350.2, eq. 4-1)."""
    k, e2, gamma_e = 0.00193185265241, 0.00669437999013, 9.7803253359
    s2 = math.sin(latitude_rad) ** 2
    return gamma_e * (1 + k * s2) / math.sqrt(1 - e2 * s2)


@pytest.mark.parametrize('latitude_deg', [0.0, 30.0, 45.8, 51.5, 90.0])
def test_eq_3_8_is_normal_gravity(latitude_deg):
    # Normal gravity includes the centrifugal part: it agrees with WGS-84 within ~1e-4.
    latitude = math.radians(latitude_deg)
    assert normal_gravity_mps2(latitude, 0.0) == pytest.approx(somigliana_mps2(latitude),
                                                               rel=1.5e-4)


def test_altitude_falls_as_inverse_square():
    # g(h)/g(0) = (R/(R+h))^2 with R = 6371 km (the seed prints 1/(1+h/R), a slip).
    ratio = normal_gravity_mps2(0.8, 11000.0) / normal_gravity_mps2(0.8, 0.0)
    assert ratio == pytest.approx((6371000.0 / 6382000.0) ** 2, rel=1e-12)


def test_gravitation_is_gm_over_r_squared():
    assert gravitation_mps2(6378137.0) == pytest.approx(9.7982, abs=1e-4)
