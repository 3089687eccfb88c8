# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Index layout of the flat float64 arrays the numba kernels exchange.

The kernels work on plain arrays so that they compile with numba and batch well; these
names are the only place where a position in an array gets its meaning. Four arrays:

- the state ``y`` (``STATE_SIZE``) and its derivative;
- the parameter vector ``p`` (``PARAMETER_SIZE``), in blocks: Earth model, aircraft, the
  commanded cruise and the air, the first leg's geometry, guidance constants, open-loop
  controls, and the offsets of the tables;
- ``tables``: a pair of float64 arrays, ``tables[PLAN]`` holding every variable-length table
  of this plan (the route's legs, their geodesics, control histories, ...) and
  ``tables[FIELD]`` a large table shared read-only by many plans (a weather field, packed once
  when it is read); each table is found through an offset and sizes in ``p``. A plan without
  tables passes ``NO_TABLES``;
- the auxiliary outputs ``aux`` (``AUX_SIZE``): what the guidance chose and the aircraft gave.

Build ``p`` and ``tables`` with :func:`cruise_planner.physics.packing.kernel_parameters`, never
by hand. Each block keeps room to grow; a new entry takes the next free index of its block.
"""

import numpy as np

# --- state vector y (all models share it) -------------------------------------------------
SPEED = 0            # ground (Earth-relative) speed V, m/s
GAMMA = 1            # flight-path angle of the ground velocity, rad, + climbing
COURSE = 2           # course of the ground velocity from true north, clockwise, rad
LONGITUDE = 3        # longitude, rad (flat model: dead-reckoned, see dynamics)
LATITUDE = 4         # latitude, rad (geocentric on the sphere, geodetic on the ellipsoid)
ALTITUDE = 5         # altitude above the model's surface, m (ellipsoidal height)
DISTANCE = 6         # ground distance flown, m
MASS = 7             # aircraft mass, kg
FLAT_EAST = 8        # flat model: east coordinate in the origin's local frame, m
FLAT_NORTH = 9       # flat model: north coordinate in the origin's local frame, m
TIME = 10            # time since departure, s (time-dependent tables: weather, controls)
# The active leg of the route, + ARC_PHASE while on its fly-by arc (the integrators advance
# it at the leg switch and at the arc's end).
LEG = 11
STATE_SIZE = 12
#: Added to y[LEG] while the aircraft flies the fly-by arc at the start of its leg.
ARC_PHASE = 0.5

# --- Earth models -------------------------------------------------------------------------
MODEL_FLAT = 0
MODEL_SPHERE = 1
MODEL_ROTATING_SPHERE = 2
MODEL_ROTATING_ELLIPSOID = 3
MODEL_NAMES = ('flat', 'sphere', 'rotating_sphere', 'rotating_ellipsoid')

GRAVITY_NORMAL = 0        # eq. 3.8 normal gravity (centrifugal part included)
GRAVITY_GRAVITATION = 1   # GM / r^2 only (use with the centripetal terms on); + J2 (P_J2)
GRAVITY_CONSTANT = 2      # one value for the whole flight (flat model)
GRAVITY_SOMIGLIANA = 3    # WGS-84 normal gravity (centrifugal part included), ellipsoid

# --- controls (P_CONTROLS) ----------------------------------------------------------------
CONTROLS_GUIDANCE = 0     # closed loop: the guidance holds altitude, Mach and the path
CONTROLS_FIXED = 1        # open loop: fixed (T - D)/m, L/m and bank (tests)
CONTROLS_HISTORY = 2      # open loop: thrust, lift coefficient and bank against time (replay)

# --- aircraft performance models ----------------------------------------------------------
AIRCRAFT_SEED = 0         # the seed's B747: parabolic polar, density-lapse thrust, TSFC
AIRCRAFT_OPENAP = 1       # an OpenAP type: its polar with wave drag, thrust and fuel models

# --- parameter vector p -------------------------------------------------------------------
# Earth model, 0-19.
P_MODEL = 0
P_EARTH_RATE = 1          # rad/s
P_CENTRIPETAL = 2         # 1.0 adds the Omega^2 r terms, 0.0 leaves them to normal gravity
P_GRAVITY_MODEL = 3
P_CONSTANT_GRAVITY = 4    # m/s^2, GRAVITY_CONSTANT only
P_RADIUS = 5              # m; the semi-major axis a on the ellipsoid
P_FLATTENING = 6          # ellipsoid flattening f (rotating_ellipsoid only)
P_J2 = 7                  # J2 of GRAVITY_GRAVITATION on the ellipsoid; 0 = point mass GM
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
# AIRCRAFT_OPENAP (performance.pack_aircraft writes them; OpenAP's formulas in performance.py).
P_OPENAP_CD0 = 34                # zero-lift drag coefficient of the clean polar
P_OPENAP_K = 35                  # induced drag factor: CD = CD0 + dCDw + K CL^2
P_CRITICAL_MACH_BASE = 36        # Mcrit = base - slope CL (Gur et al. 2010, eq. 17-18)
P_CRITICAL_MACH_SLOPE = 37
P_CRUISE_THRUST = 38             # N, all engines: OpenAP's reference cruise thrust Fcr
P_THRUST_REFERENCE_MACH = 39     # Mach of the reference cruise thrust
P_THRUST_REFERENCE_PRESSURE = 40  # Pa, ISA pressure at OpenAP's reference cruise altitude
P_THRUST_REFERENCE_CAS = 41      # m/s, calibrated airspeed at that Mach and pressure
P_THRUST_10KFT_PRESSURE = 42     # Pa, ISA pressure at 10,000 ft
P_ENGINE_COUNT = 43
P_ENGINE_MAX_THRUST = 44         # N, one engine's rated (take-off) thrust
P_FUEL_C1 = 45                   # fuel model: scale (c1 - exp(-c2 (x e^(c3 x) - ln c1 / c2)))
P_FUEL_C2 = 46
P_FUEL_C3 = 47
P_FUEL_SCALE = 48
P_LIFT_SLOPE_ASPECT = 49         # aspect ratio b^2 / S of the lift-slope estimate
P_LIFT_SLOPE_TAN2_SWEEP = 50     # tan^2 of the wing sweep
P_LIFT_SLOPE_EFFICIENCY = 51     # airfoil efficiency eta of the DATCOM lift slope
# Commanded cruise and the air, 60-79.
P_MACH = 60               # commanded Mach
P_ALTITUDE = 61           # commanded altitude, m
P_WIND_EAST = 62          # m/s, constant wind toward east
P_WIND_NORTH = 63         # m/s, constant wind toward north
P_ISA_DEVIATION = 64      # K, added to the ISA temperature (where no field gives it)
# Geometry of the first leg (the whole route for a one-leg plan), 80-109: one leg row (LEG_*
# below) at P_LEG. A plan's legs are read from the leg table (P_LEG_TABLE_OFFSET); this block
# is the leg of a hand-made ``p`` without one (P_LEG_COUNT = 0) and the start of every plan.
# Sphere models (great circle); the ellipsoid's geodesic is a table (P_GEODESIC_*).
P_LEG = 80                # the leg row
P_ORIGIN = 80             # 3 components: unit vector of the leg's start, Earth-fixed
P_NORMAL = 83             # 3 components: unit normal of the great-circle plane (start x end)
P_TANGENT = 86            # 3 components: normal x start (direction of travel at the start)
P_ROUTE_ANGLE = 89        # central angle start -> end, rad
P_ROUTE_LENGTH = 90       # great-circle length on the sphere of radius R (geodesic length), m
P_INITIAL_COURSE = 91     # course at the start of the path, rad (at the cruise altitude)
# Guidance constants, 110-129.
P_TAU_SPEED = 110         # s, speed hold time constant
P_TAU_GAMMA = 111         # s, flight-path angle time constant
P_TAU_ALTITUDE = 112      # s, altitude hold time constant
P_TAU_COURSE = 113        # s, course hold time constant
P_TRACK_LENGTH = 114      # m, cross-track capture length
P_BANK_LIMIT = 115        # rad
P_GAMMA_LIMIT = 116       # rad, largest commanded flight-path angle
P_CLIMB_RATE = 117        # m/s, vertical speed of a climb to a new level (at most)
P_DESCENT_RATE = 118      # m/s, vertical speed of a descent to a new level (at most)
P_THRUST_RESERVE = 119    # fraction of the thrust available a level or speed change leaves
# Open-loop controls (tests, replay), 130-139.
P_CONTROLS = 130          # CONTROLS_*
P_FIXED_TANGENTIAL = 131  # m/s^2, (T - D)/m when CONTROLS_FIXED
P_FIXED_LIFT = 132        # m/s^2, L/m when CONTROLS_FIXED
P_FIXED_BANK = 133        # rad, bank when CONTROLS_FIXED
P_HISTORY_END_TIME = 134  # s, CONTROLS_HISTORY: the flight ends here (not at the destination)
# Offsets (into ``tables[PLAN]``, or ``tables[FIELD]`` for the weather) and sizes, 140-169.
P_GEODESIC_OFFSET = 140   # start of the geodesic table (rotating_ellipsoid): GEODESIC_* rows
P_GEODESIC_SEGMENTS = 141  # number of segments (rows) of the geodesic table
P_GEODESIC_SPACING = 142  # m, length of each segment (all equal)
P_HISTORY_OFFSET = 143    # start of the control history: HISTORY_* columns of P_HISTORY_COUNT
P_HISTORY_COUNT = 144     # number of samples of the control history
P_HISTORY_INTERVAL = 145  # s, interval of its samples (the last one may be closer)
# The weather field (physics/weather.py packs it) is the shared table (``tables[FIELD]``):
# axes and data, latitude, log-pressure and time as ascending axes, longitude as a regular
# axis given by its start and step; data indexed [time, level, latitude, longitude, variable]
# with the variables u, v (and t when the field has it).
P_WEATHER = 146                   # 1.0: the air comes from the field; 0.0: ISA + constant wind
P_WEATHER_LATITUDE_OFFSET = 147   # latitudes, rad, ascending
P_WEATHER_LATITUDE_COUNT = 148
P_WEATHER_LONGITUDE_START = 149   # rad, the first column's longitude
P_WEATHER_LONGITUDE_STEP = 150    # rad, > 0
P_WEATHER_LONGITUDE_COUNT = 151
P_WEATHER_LONGITUDE_PERIODIC = 152  # 1.0: the columns go round the globe (last -> first)
P_WEATHER_LEVEL_OFFSET = 153      # ln(pressure / Pa), ascending
P_WEATHER_LEVEL_COUNT = 154
P_WEATHER_TIME_OFFSET = 155       # s after the field's first time, ascending
P_WEATHER_TIME_COUNT = 156        # 1: a steady field (valid at any time)
P_WEATHER_DATA_OFFSET = 157
P_WEATHER_VARIABLES = 158         # 2 (u, v: temperature from the ISA) or 3 (u, v, t)
P_WEATHER_TIME_SHIFT = 159        # s, departure time minus the field's first time
P_LEG_TABLE_OFFSET = 160  # start of the leg table: P_LEG_COUNT rows of LEG_ROW (LEG_*)
P_LEG_COUNT = 161         # legs of the route; 0: no leg table, the leg row at P_LEG is all
P_ROUTE_TOTAL_M = 162     # m, the route's length along its legs (sum of LEG_LENGTH)
PARAMETER_SIZE = 170

# --- columns of a leg row (the leg table; the same layout at P_LEG) --------------------------
# A leg runs from one point of the route to the next, on the model's own path: a great circle
# (sphere models), a straight line in the origin's azimuthal equidistant plane (flat), a
# WGS-84 geodesic of its own table (rotating_ellipsoid). A fly-by turn at its start is an arc
# of LEG_TURN_RADIUS tangent to the previous leg and to this one, flown from where the
# previous leg's along-track reaches its LEG_SWITCH_ALONG until this leg's along-track
# reaches LEG_TURN_ANTICIPATION.
LEG_ORIGIN = 0            # 3: unit vector of the leg's start (sphere models)
LEG_NORMAL = 3            # 3: unit normal of the leg's great-circle plane (start x end)
LEG_TANGENT = 6           # 3: normal x start
LEG_ANGLE = 9             # central angle of the leg, rad (sphere models)
LEG_LENGTH = 10           # m, length of the leg in the model's geometry
LEG_COURSE = 11           # rad, course at the leg's start (flat: the plane course)
LEG_FLAT_EAST = 12        # m, flat: east of the leg's start in the origin's plane
LEG_FLAT_NORTH = 13       # m, flat: north of the leg's start
LEG_GEODESIC_OFFSET = 14  # rotating_ellipsoid: start of the leg's geodesic table (GEODESIC_*)
LEG_GEODESIC_SEGMENTS = 15
LEG_GEODESIC_SPACING = 16  # m
LEG_START_M = 17          # m, route length before this leg (sum of the earlier LEG_LENGTH)
LEG_REMAINING_M = 18      # m, route length after this leg (sum of the later LEG_LENGTH)
LEG_TURN_DIRECTION = 19   # +1 right, -1 left, 0 no turn at the leg's start
LEG_TURN_RADIUS = 20      # m, radius of the fly-by arc
LEG_TURN_ANTICIPATION = 21  # m, along-track of the arc's end on this leg
LEG_SWITCH_ALONG = 22     # m, along-track where the next leg (its turn) begins; the last: length
LEG_ALTITUDE = 23         # m, commanded altitude on the leg
LEG_MACH = 24             # commanded Mach on the leg
# Written by the integrators (NaN until then): the closest approach to the leg's start point
# (the waypoint; the middle of a fly-by arc), the end of the leg before in the navigation log.
LEG_PASSED_TIME = 25      # s since departure
LEG_PASSED_MASS = 26      # kg
LEG_PASSED_DISTANCE = 27  # m, distance flown
LEG_PASSED_M = 28         # m, the distance from the point there (model's own geometry)
LEG_ROW = 29

# --- rows of the geodesic table (one per segment between two nodes of the geodesic) -------
GEODESIC_NODE = 0         # 3: n-vector (unit ellipsoid normal) of the segment's start node
GEODESIC_CHORD_NORMAL = 3  # 3: unit normal of the plane of the start and end n-vectors (left)
GEODESIC_CHORD_START = 6  # 3: direction of the chord at the start node (chord normal x node)
GEODESIC_CHORD_ANGLE = 9  # angle between the start and end n-vectors, rad
GEODESIC_SLOPE_START = 10  # d(lateral)/d(along) of the geodesic's n-image against the chord
GEODESIC_SLOPE_END = 11   # the same at the end node
GEODESIC_START_M = 12     # along-track distance of the start node, m
GEODESIC_LENGTH_M = 13    # length of the segment, m
GEODESIC_TANGENT_START = 14  # d(along m)/d(chord fraction) at the start (Hermite tangent), m
GEODESIC_TANGENT_END = 15  # the same at the end
GEODESIC_ROW = 16

# --- columns of the control history (CONTROLS_HISTORY) -------------------------------------
HISTORY_TIME = 0          # s since departure
HISTORY_THRUST = 1        # N
HISTORY_LIFT_COEFFICIENT = 2
HISTORY_BANK = 3          # rad
HISTORY_COLUMNS = 4

#: Positions in the ``tables`` pair: this plan's own tables, the shared field.
PLAN = 0
FIELD = 1
#: No table of either kind (the kernels never read them then). A plan's own tables are
#: writeable arrays, a field is read-only (shared): keeping each position's kind fixed keeps
#: the compiled kernels to one specialisation.
EMPTY_PLAN_TABLE = np.zeros(1)
EMPTY_FIELD_TABLE = np.zeros(1)
EMPTY_FIELD_TABLE.flags.writeable = False
NO_TABLES = (EMPTY_PLAN_TABLE, EMPTY_FIELD_TABLE)


def kernel_tables(plan_table=None, field_table=None):
    """Return the ``tables`` pair of a plan: its own table and the shared field (or none)."""
    return (EMPTY_PLAN_TABLE if plan_table is None else plan_table,
            EMPTY_FIELD_TABLE if field_table is None else field_table)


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
