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

``somigliana_gravity_mps2`` is WGS-84 normal gravity for the rotating ellipsoid: Somigliana's
closed formula on the ellipsoid, gamma = gamma_e (1 + k sin^2 phi) / sqrt(1 - e^2 sin^2 phi)
(NIMA TR8350.2, ch. 4), with the WGS-84 height correction
gamma_h = gamma [1 - 2/a (1 + f + m - 2 f sin^2 phi) h + 3 h^2 / a^2] (same chapter),
phi the geodetic latitude. It is normal gravity too (centrifugal part included) and acts
along the ellipsoid normal.

``gravitation_meridian_mps2`` is Newtonian attraction with the optional J2 term, as a vector
in the local north and down of a geodetic position (it is not along the ellipsoid normal:
the geocentric and geodetic verticals differ by up to 0.19 deg).
"""

import math

from cruise_planner.physics.earth import EARTH_GM_M3PS2
from cruise_planner.physics.earth import EARTH_RADIUS_M
from cruise_planner.physics.earth import NORMAL_GRAVITY_G0_MPS2
from cruise_planner.physics.earth import WGS84_ECCENTRICITY_SQUARED
from cruise_planner.physics.earth import WGS84_FLATTENING
from cruise_planner.physics.earth import WGS84_GAMMA_EQUATOR_MPS2
from cruise_planner.physics.earth import WGS84_GRAVITY_RATIO_M
from cruise_planner.physics.earth import WGS84_SEMI_MAJOR_AXIS_M
from cruise_planner.physics.earth import WGS84_SOMIGLIANA_K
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


@njit(cache=True, error_model='numpy')
def somigliana_gravity_mps2(latitude_rad, altitude_m):
    """Return WGS-84 normal gravity (m/s^2) at a geodetic latitude and ellipsoidal height."""
    s2 = math.sin(latitude_rad) ** 2
    surface = (WGS84_GAMMA_EQUATOR_MPS2 * (1.0 + WGS84_SOMIGLIANA_K * s2)
               / math.sqrt(1.0 - WGS84_ECCENTRICITY_SQUARED * s2))
    a = WGS84_SEMI_MAJOR_AXIS_M
    f = WGS84_FLATTENING
    return surface * (1.0 - 2.0 / a * (1.0 + f + WGS84_GRAVITY_RATIO_M - 2.0 * f * s2)
                      * altitude_m + 3.0 * altitude_m * altitude_m / (a * a))


@njit(cache=True, error_model='numpy')
def gravitation_meridian_mps2(latitude_rad, altitude_m, semi_major_m, flattening, j2):
    """
    Return Newtonian gravitation (g_north, g_down) in m/s^2 at a geodetic position.

    Point-mass GM plus, for j2 != 0, the J2 term of the zonal expansion in Cartesian form
    (e.g. Montenbruck & Gill, *Satellite Orbits*, 2000, ch. 3):
    g = -GM/r^3 [rho (1 + 1.5 J2 (a/r)^2 (1 - 5 z^2/r^2)), z (1 + 1.5 J2 (a/r)^2 (3 - 5 z^2/r^2))]
    in the meridian plane (rho from the axis, z along it), turned into local north and down.
    The east component is zero by symmetry.
    """
    e2 = flattening * (2.0 - flattening)
    sl, cl = math.sin(latitude_rad), math.cos(latitude_rad)
    prime_vertical = semi_major_m / math.sqrt(1.0 - e2 * sl * sl)
    rho = (prime_vertical + altitude_m) * cl
    z = (prime_vertical * (1.0 - e2) + altitude_m) * sl
    r2 = rho * rho + z * z
    r = math.sqrt(r2)
    scale = -EARTH_GM_M3PS2 / (r2 * r)
    j2_term = 1.5 * j2 * semi_major_m * semi_major_m / r2
    z2_ratio = z * z / r2
    g_rho = scale * rho * (1.0 + j2_term * (1.0 - 5.0 * z2_ratio))
    g_z = scale * z * (1.0 + j2_term * (3.0 - 5.0 * z2_ratio))
    # North = (-sin phi, cos phi), down = (-cos phi, -sin phi) in (rho, z).
    return -sl * g_rho + cl * g_z, -cl * g_rho - sl * g_z
