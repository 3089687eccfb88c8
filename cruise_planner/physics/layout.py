# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Index layout of the flat float64 arrays the numba kernels exchange.

The kernels work on plain arrays so that they compile with numba; these names are the only
place where a position in an array gets its meaning. Build the parameter array with
:func:`cruise_planner.physics.planner.kernel_parameters`, never by hand.
"""

# --- state vector y (all models share it) -------------------------------------------------
SPEED = 0            # ground (Earth-relative) speed V, m/s
GAMMA = 1            # flight-path angle of the ground velocity, rad, + climbing
COURSE = 2           # course of the ground velocity from true north, clockwise, rad
LONGITUDE = 3        # geocentric longitude, rad (flat model: dead-reckoned, see dynamics)
LATITUDE = 4         # geocentric latitude, rad
ALTITUDE = 5         # altitude above the sphere of radius R, m
DISTANCE = 6         # ground distance flown, m
MASS = 7             # aircraft mass, kg
FLAT_EAST = 8        # flat model: east coordinate in the origin's local frame, m
FLAT_NORTH = 9       # flat model: north coordinate in the origin's local frame, m
STATE_SIZE = 10

# --- Earth models -------------------------------------------------------------------------
MODEL_FLAT = 0
MODEL_SPHERE = 1
MODEL_ROTATING_SPHERE = 2
MODEL_NAMES = ('flat', 'sphere', 'rotating_sphere')

GRAVITY_NORMAL = 0        # eq. 3.8 normal gravity (centrifugal part included)
GRAVITY_GRAVITATION = 1   # GM / r^2 only (use with the centripetal terms on)
GRAVITY_CONSTANT = 2      # one value for the whole flight (flat model)

# --- parameter vector p -------------------------------------------------------------------
P_MODEL = 0
P_EARTH_RATE = 1          # rad/s
P_CENTRIPETAL = 2         # 1.0 adds the Omega^2 r terms, 0.0 leaves them to normal gravity
P_GRAVITY_MODEL = 3
P_CONSTANT_GRAVITY = 4    # m/s^2, GRAVITY_CONSTANT only
P_RADIUS = 5              # m
P_AREA = 6                # m^2
P_CD_MIN = 7
P_INDUCED = 8             # K
P_CL_MIN_DRAG = 9
P_CL0 = 10
P_CL_ALPHA = 11
P_CL_DELTA = 12
P_CM0 = 13
P_CM_ALPHA = 14
P_CM_DELTA = 15
P_TSFC = 16               # kg/(N s)
P_STATIC_THRUST = 17      # N, all engines, sea level
P_LAPSE = 18
P_MACH = 19               # commanded Mach
P_ALTITUDE = 20           # commanded altitude, m
P_WIND_EAST = 21          # m/s, wind toward east
P_WIND_NORTH = 22         # m/s, wind toward north
P_ORIGIN = 23             # 3 components: unit vector of the origin, Earth-fixed
P_NORMAL = 26             # 3 components: unit normal of the great-circle plane (origin x dest)
P_TANGENT = 29            # 3 components: normal x origin (direction of travel at the origin)
P_ROUTE_ANGLE = 32        # central angle origin -> destination, rad
P_ROUTE_LENGTH = 33       # great-circle length on the sphere of radius R, m
P_INITIAL_COURSE = 34     # great-circle course at the origin, rad
P_TAU_SPEED = 35          # s, speed hold time constant
P_TAU_GAMMA = 36          # s, flight-path angle time constant
P_TAU_ALTITUDE = 37       # s, altitude hold time constant
P_TAU_COURSE = 38         # s, course hold time constant
P_TRACK_LENGTH = 39       # m, cross-track capture length
P_BANK_LIMIT = 40         # rad
P_GAMMA_LIMIT = 41        # rad, largest commanded flight-path angle
P_CONTROLS = 42           # 0: guidance; 1: fixed thrust/lift/bank below (open loop, tests)
P_FIXED_TANGENTIAL = 43   # m/s^2, (T - D)/m when open loop
P_FIXED_LIFT = 44         # m/s^2, L/m when open loop
P_FIXED_BANK = 45         # rad, bank when open loop
PARAMETER_SIZE = 46

# --- auxiliary outputs (what the guidance chose and the aerodynamics gave) ------------------
AUX_AIRSPEED = 0          # m/s
AUX_MACH = 1
AUX_HEADING = 2           # rad, direction of the air-relative velocity from true north
AUX_BANK = 3              # rad, + right wing down
AUX_ALPHA = 4             # rad
AUX_ELEVATOR = 5          # rad
AUX_CL = 6
AUX_CD = 7
AUX_THRUST = 8            # N
AUX_THRUST_AVAILABLE = 9  # N
AUX_FUEL_FLOW = 10        # kg/s
AUX_CROSS_TRACK = 11      # m, + right of the path, in the model's own geometry
AUX_ALONG_TRACK = 12      # m, in the model's own geometry
AUX_TO_GO = 13            # m, route length minus along-track distance
AUX_LIFT = 14             # N
AUX_DRAG = 15             # N
AUX_SIZE = 16
