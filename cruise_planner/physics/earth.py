# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Earth constants shared by every model (SI units).

The seed thesis prints Earth's rate as 7.2710e-5 1/s; that is a typo for the sidereal
rate 7.2921159e-5 rad/s (IERS), used here.

The WGS-84 constants are those of NIMA TR8350.2, *Department of Defense World Geodetic System
1984*, 3rd edition (2000), ch. 3: the defining a, f, GM and omega, the derived normal-gravity
constants of Somigliana's formula, and the second zonal harmonic of the normal field
(J2 = -sqrt(5) C20).
"""

import math

#: Mean Earth radius of the seed's spherical Earth (section 2), metres.
EARTH_RADIUS_M = 6371000.0
#: Sidereal rotation rate of the Earth, rad/s (IERS conventions; the seed's 7.2710e-5 is a typo).
EARTH_RATE_RADPS = 7.2921159e-5
#: Geocentric gravitational constant GM of WGS-84, m^3/s^2 (pure gravitation option).
EARTH_GM_M3PS2 = 3.986004418e14
#: Normal gravity at the equator's sea level of the seed's eq. 3.8, m/s^2.
NORMAL_GRAVITY_G0_MPS2 = 9.80616
#: Radius used by ISO 2533 to convert geometric to geopotential altitude, metres.
ISA_EARTH_RADIUS_M = 6356766.0

#: WGS-84 semi-major axis a, metres.
WGS84_SEMI_MAJOR_AXIS_M = 6378137.0
#: WGS-84 flattening f.
WGS84_FLATTENING = 1.0 / 298.257223563
#: WGS-84 first eccentricity squared e^2 = f (2 - f).
WGS84_ECCENTRICITY_SQUARED = WGS84_FLATTENING * (2.0 - WGS84_FLATTENING)
#: WGS-84 angular velocity of the Earth, rad/s (the defining value, not IERS's 7.2921159e-5).
WGS84_EARTH_RATE_RADPS = 7.292115e-5
#: WGS-84 normal gravity at the equator, m/s^2.
WGS84_GAMMA_EQUATOR_MPS2 = 9.7803253359
#: WGS-84 normal gravity at the poles, m/s^2.
WGS84_GAMMA_POLE_MPS2 = 9.8321849378
#: Somigliana's constant k = b gamma_p / (a gamma_e) - 1.
WGS84_SOMIGLIANA_K = 0.00193185265241
#: m = omega^2 a^2 b / GM, in the height correction of normal gravity.
WGS84_GRAVITY_RATIO_M = 0.00344978650684
#: Second zonal harmonic J2 of the WGS-84 normal field: -sqrt(5) x C20 = 0.484166774985e-3.
WGS84_J2 = math.sqrt(5.0) * 0.484166774985e-3
