# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Earth constants shared by every model (SI units).

The seed thesis prints Earth's rate as 7.2710e-5 1/s; that is a typo for the sidereal
rate 7.2921159e-5 rad/s (IERS), used here.
"""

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
