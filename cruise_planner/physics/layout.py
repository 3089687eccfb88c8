# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Index layout of the flat float64 arrays the numba kernels exchange.

The kernels work on plain arrays so that they compile with numba and batch well; these
names are the only place where a position in an array gets its meaning. Four arrays:

- the state ``y`` (``STATE_SIZE``) and its derivative;
- the parameter vector ``p`` (``PARAMETER_SIZE``), in blocks: Earth model, aircraft, the
  commanded cruise and the air, the active leg's geometry, guidance constants, open-loop
  controls, and the offsets of the tables;
- ``tables``: one float64 array holding every variable-length table a plan needs (route legs,
  a weather field, control histories, ...), each found through an offset and sizes in ``p``;
  a plan without tables passes ``NO_TABLES``;
- the auxiliary outputs ``aux`` (``AUX_SIZE``): what the guidance chose and the aircraft gave.

Build ``p`` and ``tables`` with :func:`cruise_planner.physics.planner.kernel_parameters`, never
by hand. Each block keeps room to grow; a new entry takes the next free index of its block.
"""

import numpy as np

# --- state vector y (all models share it) -------------------------------------------------
SPEED = 0            # ground (Earth-relative) speed V, m/s
GAMMA = 1            # flight-path angle of the ground velocity, rad, + climbing
COURSE = 2           # course of the ground velocity from true north, clockwise, rad
LONGITUDE = 3        # longitude, rad (flat model: dead-reckoned, see dynamics)
LATITUDE = 4         # latitude, rad (geocentric on the sphere)
ALTITUDE = 5         # altitude above the model's surface, m
DISTANCE = 6         # ground distance flown, m
MASS = 7             # aircraft mass, kg
FLAT_EAST = 8        # flat model: east coordinate in the origin's local frame, m
FLAT_NORTH = 9       # flat model: north coordinate in the origin's local frame, m
TIME = 10            # time since departure, s (time-dependent tables: weather, controls)
STATE_SIZE = 11

# --- Earth models -------------------------------------------------------------------------
MODEL_FLAT = 0
MODEL_SPHERE = 1
MODEL_ROTATING_SPHERE = 2
MODEL_NAMES = ('flat', 'sphere', 'rotating_sphere')

GRAVITY_NORMAL = 0        # eq. 3.8 normal gravity (centrifugal part included)
GRAVITY_GRAVITATION = 1   # GM / r^2 only (use with the centripetal terms on)
GRAVITY_CONSTANT = 2      # one value for the whole flight (flat model)

# --- aircraft performance models ----------------------------------------------------------
AIRCRAFT_SEED = 0         # the seed's B747: parabolic polar, density-lapse thrust, TSFC

# --- parameter vector p -------------------------------------------------------------------
# Earth model, 0-19.
P_MODEL = 0
P_EARTH_RATE = 1          # rad/s
P_CENTRIPETAL = 2         # 1.0 adds the Omega^2 r terms, 0.0 leaves them to normal gravity
P_GRAVITY_MODEL = 3
P_CONSTANT_GRAVITY = 4    # m/s^2, GRAVITY_CONSTANT only
P_RADIUS = 5              # m
# Aircraft, 20-59.
P_AIRCRAFT_MODEL = 20     # AIRCRAFT_*
P_AREA = 21               # m^2
P_CD_MIN = 22
P_INDUCED = 23            # K
P_CL_MIN_DRAG = 24
P_CL0 = 25
P_CL_ALPHA = 26
P_CL_DELTA = 27
P_CM0 = 28
P_CM_ALPHA = 29
P_CM_DELTA = 30
P_TSFC = 31               # kg/(N s)
P_STATIC_THRUST = 32      # N, all engines, sea level
P_LAPSE = 33
# Commanded cruise and the air, 60-79.
P_MACH = 60               # commanded Mach
P_ALTITUDE = 61           # commanded altitude, m
P_WIND_EAST = 62          # m/s, constant wind toward east
P_WIND_NORTH = 63         # m/s, constant wind toward north
P_ISA_DEVIATION = 64      # K, added to the ISA temperature (where no field gives it)
# Geometry of the active leg (the whole route for a one-leg plan), 80-109.
P_ORIGIN = 80             # 3 components: unit vector of the leg's start, Earth-fixed
P_NORMAL = 83             # 3 components: unit normal of the great-circle plane (start x end)
P_TANGENT = 86            # 3 components: normal x start (direction of travel at the start)
P_ROUTE_ANGLE = 89        # central angle start -> end, rad
P_ROUTE_LENGTH = 90       # great-circle length on the sphere of radius R, m
P_INITIAL_COURSE = 91     # great-circle course at the start, rad
# Guidance constants, 110-129.
P_TAU_SPEED = 110         # s, speed hold time constant
P_TAU_GAMMA = 111         # s, flight-path angle time constant
P_TAU_ALTITUDE = 112      # s, altitude hold time constant
P_TAU_COURSE = 113        # s, course hold time constant
P_TRACK_LENGTH = 114      # m, cross-track capture length
P_BANK_LIMIT = 115        # rad
P_GAMMA_LIMIT = 116       # rad, largest commanded flight-path angle
# Open-loop controls (tests, replay), 130-139.
P_CONTROLS = 130          # 0: guidance; 1: fixed thrust/lift/bank below (open loop, tests)
P_FIXED_TANGENTIAL = 131  # m/s^2, (T - D)/m when open loop
P_FIXED_LIFT = 132        # m/s^2, L/m when open loop
P_FIXED_BANK = 133        # rad, bank when open loop
# Offsets (into ``tables``) and sizes of the tables, 140-169.
# The weather field (physics/weather.py packs it): axes and data in ``tables``, latitude,
# log-pressure and time as ascending axes, longitude as a regular axis given by its start
# and step; data indexed [time, level, latitude, longitude, variable] with the variables
# u, v (and t when the field has it).
P_WEATHER = 140                   # 1.0: the air comes from the field; 0.0: ISA + constant wind
P_WEATHER_LATITUDE_OFFSET = 141   # latitudes, rad, ascending
P_WEATHER_LATITUDE_COUNT = 142
P_WEATHER_LONGITUDE_START = 143   # rad, the first column's longitude
P_WEATHER_LONGITUDE_STEP = 144    # rad, > 0
P_WEATHER_LONGITUDE_COUNT = 145
P_WEATHER_LONGITUDE_PERIODIC = 146  # 1.0: the columns go round the globe (last -> first)
P_WEATHER_LEVEL_OFFSET = 147      # ln(pressure / Pa), ascending
P_WEATHER_LEVEL_COUNT = 148
P_WEATHER_TIME_OFFSET = 149       # s after the field's first time, ascending
P_WEATHER_TIME_COUNT = 150        # 1: a steady field (valid at any time)
P_WEATHER_DATA_OFFSET = 151
P_WEATHER_VARIABLES = 152         # 2 (u, v: temperature from the ISA) or 3 (u, v, t)
P_WEATHER_TIME_SHIFT = 153        # s, departure time minus the field's first time
PARAMETER_SIZE = 170

#: The ``tables`` argument of a plan that needs none (kernels never read it then).
NO_TABLES = np.zeros(1)

# --- auxiliary outputs (what the guidance chose and the aircraft gave) ---------------------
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
AUX_WIND_EAST = 16        # m/s, wind toward east at the aircraft
AUX_WIND_NORTH = 17       # m/s, wind toward north at the aircraft
AUX_TEMPERATURE = 18      # K, air temperature at the aircraft
AUX_SIZE = 19
