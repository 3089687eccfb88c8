# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Gravity models.

``normal_gravity_mps2`` is the seed's eq. 3.8 (after ISO 5878):
g = g0 f(phi) / (1 + h/R)^2 with g0 = 9.80616 m/s^2 and
f = 1 - 0.0026372 cos(2 phi) + 0.0000059 cos^2(2 phi).
The seed prints the altitude factor as 1/(1 + h/R); the inverse square is the physics
(gravitation falls as 1/r^2) and is used here. This is *normal* (effective) gravity: it
already contains the centrifugal acceleration of the Earth's rotation, so the rotating
model used with it adds Coriolis only.

``gravitation_mps2`` is pure Newtonian attraction GM/r^2, to be used with the centripetal
terms switched on (the inertial-frame cross-check).
"""

import math

from cruise_planner.physics.earth import EARTH_GM_M3PS2
from cruise_planner.physics.earth import EARTH_RADIUS_M
from cruise_planner.physics.earth import NORMAL_GRAVITY_G0_MPS2
from numba import njit


@njit(cache=True, error_model='numpy')
def normal_gravity_mps2(latitude_rad, altitude_m):
    """Return normal gravity (m/s^2) of eq. 3.8 with the inverse-square altitude factor."""
    cos_2lat = math.cos(2.0 * latitude_rad)
    latitude_factor = 1.0 - 0.0026372 * cos_2lat + 0.0000059 * cos_2lat * cos_2lat
    height_ratio = 1.0 + altitude_m / EARTH_RADIUS_M
    return NORMAL_GRAVITY_G0_MPS2 * latitude_factor / (height_ratio * height_ratio)


@njit(cache=True, error_model='numpy')
def gravitation_mps2(radius_m):
    """Newtonian gravitation GM/r^2 (m/s^2) at a distance radius_m from the Earth's centre."""
    return EARTH_GM_M3PS2 / (radius_m * radius_m)
