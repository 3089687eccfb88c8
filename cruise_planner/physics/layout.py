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
by hand.

Every layout is declared, not numbered by hand: an array is a :class:`Layout`, split into
:class:`Block` s of a fixed first index and size (room to grow), and each name takes the next
free slot of its block (``block.slot('P_MACH')``), one or several indices wide. Declaring a
block that overlaps another or leaves the array, or filling a block past its size, raises
:class:`LayoutError` at import, so a new leg column or phase can never overwrite the slots
behind it. A name that is another name's slot (the first leg's row inside ``p``) is declared
as an alias of it and checked equal. The names stay plain module constants (numba compiles
them in as literals). ``describe(p)`` prints a parameter vector by name.
"""

from dataclasses import dataclass
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np


class LayoutError(ValueError):
    """A layout declaration that would let two names share an index or leave its array."""


@dataclass(frozen=True)
class Slot:
    """One name of a layout: its first index and how many indices it spans."""

    name: str
    index: int
    width: int = 1
    alias_of: str = ''


class Block:
    """A run of indices of a layout, [first, first + size), filled slot by slot in order."""

    def __init__(self, layout: 'Layout', name: str, first: int, size: int):
        """Declare the block (see :meth:`Layout.block`, which checks it)."""
        self.layout, self.name, self.first, self.size = layout, name, first, size
        self.next_index = first

    @property
    def end(self) -> int:
        """One past the block's last index."""
        return self.first + self.size

    def slot(self, name: str, width: int = 1) -> int:
        """Take the next ``width`` free indices for ``name``; return the first."""
        if width < 1:
            raise LayoutError(f'{self.layout.name}: {name} must span at least one index')
        index = self.next_index
        if index + width > self.end:
            raise LayoutError(
                f'{self.layout.name}: {name} (width {width}) does not fit block {self.name!r} '
                f'[{self.first}, {self.end}): {index - self.first} of its {self.size} '
                'indices are taken; make the block larger (and move the blocks after it)')
        self.layout.add(Slot(name, index, width))
        self.next_index = index + width
        return index


class Layout:
    """A flat float64 array's index layout: blocks, their slots, aliases; checked as declared."""

    def __init__(self, name: str, size: Optional[int] = None):
        """Start a layout; ``size`` None: a row whose size is its one block's (:meth:`row`)."""
        self.name, self.size = name, size
        self.blocks: List[Block] = []
        self.slots: Dict[str, Slot] = {}

    @classmethod
    def row(cls, name: str) -> Block:
        """Return the one block of a row layout that grows with its slots (size at close)."""
        layout = cls(name)
        return layout.block(name, 0, np.iinfo(np.int32).max)

    def block(self, name: str, first: int, size: int) -> Block:
        """Declare a block; LayoutError if it overlaps another or leaves the array."""
        if first < 0 or size < 1 or (self.size is not None and first + size > self.size):
            raise LayoutError(f'{self.name}: block {name!r} [{first}, {first + size}) is '
                              f'outside the array [0, {self.size})')
        for other in self.blocks:
            if first < other.end and other.first < first + size:
                raise LayoutError(f'{self.name}: block {name!r} [{first}, {first + size}) '
                                  f'overlaps block {other.name!r} [{other.first}, {other.end})')
        block = Block(self, name, first, size)
        self.blocks.append(block)
        return block

    def add(self, slot: Slot) -> None:
        """Record a slot; LayoutError for a name declared twice."""
        if slot.name in self.slots:
            raise LayoutError(f'{self.name}: {slot.name} is declared twice')
        self.slots[slot.name] = slot

    def alias(self, name: str, of: str, offset: int = 0, width: int = 1) -> int:
        """Declare ``name`` as indices ``offset``.. of slot ``of``; return its index."""
        target = self.slots[of]
        if offset < 0 or offset + width > target.width:
            raise LayoutError(f'{self.name}: alias {name} (+{offset}, width {width}) is '
                              f'outside {of} (width {target.width})')
        self.add(Slot(name, target.index + offset, width, alias_of=of))
        return target.index + offset

    def close(self) -> int:
        """Check the slots (no two share an index but aliases); return the array's size."""
        if self.size is None:
            self.size = self.blocks[0].next_index
        owner: Dict[int, str] = {}
        for slot in self.slots.values():
            if slot.alias_of:
                continue
            for index in range(slot.index, slot.index + slot.width):
                if index in owner:
                    raise LayoutError(f'{self.name}: index {index} of {slot.name} is taken '
                                      f'by {owner[index]}')
                if not 0 <= index < self.size:
                    raise LayoutError(f'{self.name}: index {index} of {slot.name} is outside '
                                      f'the array [0, {self.size})')
                owner[index] = slot.name
        return self.size

    def own_slots(self) -> List[Slot]:
        """Return the slots that are not aliases, by index."""
        return sorted((s for s in self.slots.values() if not s.alias_of), key=lambda s: s.index)

    def describe(self, vector: Sequence[float]) -> str:
        """Return the vector's values by name, one slot a line (aliases in brackets)."""
        if len(vector) != self.size:
            raise ValueError(f'{self.name}: expected {self.size} values, got {len(vector)}')
        aliases: Dict[str, List[str]] = {}
        for slot in self.slots.values():
            if slot.alias_of:
                aliases.setdefault(slot.alias_of, []).append(slot.name)
        lines = []
        for slot in self.own_slots():
            values = ', '.join(f'{float(value):.10g}'
                               for value in vector[slot.index:slot.index + slot.width])
            also = f' [{", ".join(aliases[slot.name])}]' if slot.name in aliases else ''
            lines.append(f'{slot.index:4d} {slot.name}{also} = {values}')
        return '\n'.join(lines)


# --- state vector y (all models share it) -------------------------------------------------
_state = Layout.row('state y')
SPEED = _state.slot('SPEED')              # ground (Earth-relative) speed V, m/s
GAMMA = _state.slot('GAMMA')              # flight-path angle of the ground velocity, rad, + up
COURSE = _state.slot('COURSE')            # course of the ground velocity, clockwise, rad
LONGITUDE = _state.slot('LONGITUDE')      # longitude, rad (flat model: dead-reckoned)
LATITUDE = _state.slot('LATITUDE')        # latitude, rad (geocentric sphere, geodetic ellipsoid)
ALTITUDE = _state.slot('ALTITUDE')        # altitude above the model's surface, m
DISTANCE = _state.slot('DISTANCE')        # ground distance flown, m
MASS = _state.slot('MASS')                # aircraft mass, kg
FLAT_EAST = _state.slot('FLAT_EAST')      # flat model: east in the origin's local frame, m
FLAT_NORTH = _state.slot('FLAT_NORTH')    # flat model: north in the origin's local frame, m
TIME = _state.slot('TIME')                # time since departure, s (weather, controls)
# The active leg of the route, + ARC_PHASE while on its fly-by arc (the integrators advance
# it at the leg switch and at the arc's end).
LEG = _state.slot('LEG')
# The flight phase (PHASE_*): cruise for a cruise profile; a complete flight starts in the
# climb, and the integrators change it at the top of climb and the top of descent (events).
PHASE = _state.slot('PHASE')
STATE_LAYOUT = _state.layout
STATE_SIZE = STATE_LAYOUT.close()
#: The states the integrators hold constant between their events (the leg, the phase); the
#: rest, y[:DISCRETE_FIRST], is what the equations of motion integrate.
DISCRETE_FIRST = LEG
#: Added to y[LEG] while the aircraft flies the fly-by arc at the start of its leg.
ARC_PHASE = 0.5

# --- flight phases (y[PHASE]) and profiles (P_PROFILE) -------------------------------------
PHASE_CRUISE = 0          # the hold laws: the legs' levels and Mach numbers
PHASE_CLIMB = 1           # maximum climb thrust, the climb speed schedule (to the first level)
PHASE_DESCENT = 2         # idle thrust, the descent speed schedule (to the destination)
PROFILE_CRUISE = 0        # the flight starts and ends at the cruise level (the seed's case)
PROFILE_COMPLETE = 1      # climb from the departure, cruise, descent to the destination

# --- Earth models -------------------------------------------------------------------------
MODEL_FLAT = 0
MODEL_SPHERE = 1
MODEL_ROTATING_SPHERE = 2
MODEL_ROTATING_ELLIPSOID = 3
# Their names, geometry and constants: physics.earth_models.EARTH_MODELS.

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

# --- columns of a leg row (the leg table; the same layout at P_LEG) --------------------------
# A leg runs from one point of the route to the next, on the model's own path: a great circle
# (sphere models), a straight line in the origin's azimuthal equidistant plane (flat), a
# WGS-84 geodesic of its own table (rotating_ellipsoid). A fly-by turn at its start is an arc
# of LEG_TURN_RADIUS tangent to the previous leg and to this one, flown from where the
# previous leg's along-track reaches its LEG_SWITCH_ALONG until this leg's along-track
# reaches LEG_TURN_ANTICIPATION.
_leg = Layout.row('leg row')
LEG_ORIGIN = _leg.slot('LEG_ORIGIN', 3)    # unit vector of the leg's start (sphere models)
LEG_NORMAL = _leg.slot('LEG_NORMAL', 3)    # unit normal of the leg's great-circle plane
LEG_TANGENT = _leg.slot('LEG_TANGENT', 3)  # normal x start
LEG_ANGLE = _leg.slot('LEG_ANGLE')        # central angle of the leg, rad (sphere models)
LEG_LENGTH = _leg.slot('LEG_LENGTH')      # m, length of the leg in the model's geometry
LEG_COURSE = _leg.slot('LEG_COURSE')      # rad, course at the leg's start (flat: plane course)
LEG_FLAT_EAST = _leg.slot('LEG_FLAT_EAST')    # m, flat: east of the leg's start
LEG_FLAT_NORTH = _leg.slot('LEG_FLAT_NORTH')  # m, flat: north of the leg's start
LEG_GEODESIC_OFFSET = _leg.slot('LEG_GEODESIC_OFFSET')  # ellipsoid: its geodesic table
LEG_GEODESIC_SEGMENTS = _leg.slot('LEG_GEODESIC_SEGMENTS')
LEG_GEODESIC_SPACING = _leg.slot('LEG_GEODESIC_SPACING')  # m
LEG_START_M = _leg.slot('LEG_START_M')    # m, route length before this leg
LEG_REMAINING_M = _leg.slot('LEG_REMAINING_M')  # m, route length after this leg
LEG_TURN_DIRECTION = _leg.slot('LEG_TURN_DIRECTION')  # +1 right, -1 left, 0 no turn
LEG_TURN_RADIUS = _leg.slot('LEG_TURN_RADIUS')  # m, radius of the fly-by arc
LEG_TURN_ANTICIPATION = _leg.slot('LEG_TURN_ANTICIPATION')  # m, the arc's end on this leg
LEG_SWITCH_ALONG = _leg.slot('LEG_SWITCH_ALONG')  # m, where the next leg begins (last: length)
LEG_ALTITUDE = _leg.slot('LEG_ALTITUDE')  # m, commanded altitude on the leg
LEG_MACH = _leg.slot('LEG_MACH')          # commanded Mach on the leg
# Written by the integrators (NaN until then): the closest approach to the leg's start point
# (the waypoint; the middle of a fly-by arc), the end of the leg before in the navigation log.
LEG_PASSED_TIME = _leg.slot('LEG_PASSED_TIME')  # s since departure
LEG_PASSED_MASS = _leg.slot('LEG_PASSED_MASS')  # kg
LEG_PASSED_DISTANCE = _leg.slot('LEG_PASSED_DISTANCE')  # m, distance flown
LEG_PASSED_M = _leg.slot('LEG_PASSED_M')  # m, the distance from the point there
LEG_LAYOUT = _leg.layout
LEG_ROW = LEG_LAYOUT.close()

# --- parameter vector p -------------------------------------------------------------------
PARAMETER_SIZE = 200
PARAMETER_LAYOUT = Layout('parameters p', PARAMETER_SIZE)
_earth = PARAMETER_LAYOUT.block('Earth model', 0, 20)
P_MODEL = _earth.slot('P_MODEL')
P_EARTH_RATE = _earth.slot('P_EARTH_RATE')        # rad/s
P_CENTRIPETAL = _earth.slot('P_CENTRIPETAL')      # 1.0 adds the Omega^2 r terms
P_GRAVITY_MODEL = _earth.slot('P_GRAVITY_MODEL')
P_CONSTANT_GRAVITY = _earth.slot('P_CONSTANT_GRAVITY')  # m/s^2, GRAVITY_CONSTANT only
P_RADIUS = _earth.slot('P_RADIUS')                # m; the semi-major axis a on the ellipsoid
P_FLATTENING = _earth.slot('P_FLATTENING')        # ellipsoid flattening f
P_J2 = _earth.slot('P_J2')                        # J2 of GRAVITY_GRAVITATION; 0 = point mass
_aircraft = PARAMETER_LAYOUT.block('aircraft', 20, 40)
P_AIRCRAFT_MODEL = _aircraft.slot('P_AIRCRAFT_MODEL')  # AIRCRAFT_*
P_AREA = _aircraft.slot('P_AREA')                 # m^2
P_CD_MIN = _aircraft.slot('P_CD_MIN')
P_INDUCED = _aircraft.slot('P_INDUCED')           # K
P_CL_MIN_DRAG = _aircraft.slot('P_CL_MIN_DRAG')
P_CL0 = _aircraft.slot('P_CL0')
P_CL_ALPHA = _aircraft.slot('P_CL_ALPHA')
P_CL_DELTA = _aircraft.slot('P_CL_DELTA')
P_CM0 = _aircraft.slot('P_CM0')
P_CM_ALPHA = _aircraft.slot('P_CM_ALPHA')
P_CM_DELTA = _aircraft.slot('P_CM_DELTA')
P_TSFC = _aircraft.slot('P_TSFC')                 # kg/(N s)
P_STATIC_THRUST = _aircraft.slot('P_STATIC_THRUST')  # N, all engines, sea level
P_LAPSE = _aircraft.slot('P_LAPSE')
# AIRCRAFT_OPENAP (performance.pack_aircraft writes them; OpenAP's formulas in performance.py).
P_OPENAP_CD0 = _aircraft.slot('P_OPENAP_CD0')     # zero-lift drag coefficient, clean polar
P_OPENAP_K = _aircraft.slot('P_OPENAP_K')         # induced drag factor: CD0 + dCDw + K CL^2
P_CRITICAL_MACH_BASE = _aircraft.slot('P_CRITICAL_MACH_BASE')  # Mcrit = base - slope CL
P_CRITICAL_MACH_SLOPE = _aircraft.slot('P_CRITICAL_MACH_SLOPE')  # (Gur et al. 2010, 17-18)
P_CRUISE_THRUST = _aircraft.slot('P_CRUISE_THRUST')  # N, OpenAP's reference cruise thrust
P_THRUST_REFERENCE_MACH = _aircraft.slot('P_THRUST_REFERENCE_MACH')
P_THRUST_REFERENCE_PRESSURE = _aircraft.slot('P_THRUST_REFERENCE_PRESSURE')  # Pa, ISA
P_THRUST_REFERENCE_CAS = _aircraft.slot('P_THRUST_REFERENCE_CAS')  # m/s, CAS there
P_THRUST_10KFT_PRESSURE = _aircraft.slot('P_THRUST_10KFT_PRESSURE')  # Pa, ISA at 10,000 ft
P_ENGINE_COUNT = _aircraft.slot('P_ENGINE_COUNT')
P_ENGINE_MAX_THRUST = _aircraft.slot('P_ENGINE_MAX_THRUST')  # N, one engine's rated thrust
P_FUEL_C1 = _aircraft.slot('P_FUEL_C1')  # fuel: scale (c1 - exp(-c2 (x e^(c3 x) - ln c1/c2)))
P_FUEL_C2 = _aircraft.slot('P_FUEL_C2')
P_FUEL_C3 = _aircraft.slot('P_FUEL_C3')
P_FUEL_SCALE = _aircraft.slot('P_FUEL_SCALE')
P_LIFT_SLOPE_ASPECT = _aircraft.slot('P_LIFT_SLOPE_ASPECT')  # aspect ratio b^2 / S
P_LIFT_SLOPE_TAN2_SWEEP = _aircraft.slot('P_LIFT_SLOPE_TAN2_SWEEP')  # tan^2 of the sweep
P_LIFT_SLOPE_EFFICIENCY = _aircraft.slot('P_LIFT_SLOPE_EFFICIENCY')  # DATCOM airfoil eta
P_MAXIMUM_OPERATING_MACH = _aircraft.slot('P_MAXIMUM_OPERATING_MACH')  # MMO (physics.econ)
_cruise = PARAMETER_LAYOUT.block('commanded cruise and the air', 60, 20)
P_MACH = _cruise.slot('P_MACH')                   # commanded Mach
P_ALTITUDE = _cruise.slot('P_ALTITUDE')           # commanded altitude, m
P_WIND_EAST = _cruise.slot('P_WIND_EAST')         # m/s, constant wind toward east
P_WIND_NORTH = _cruise.slot('P_WIND_NORTH')       # m/s, constant wind toward north
P_ISA_DEVIATION = _cruise.slot('P_ISA_DEVIATION')  # K, added to the ISA temperature
P_ECON = _cruise.slot('P_ECON')  # 1.0: cruise at ECON (physics.econ), not the legs' Mach
P_COST_INDEX = _cruise.slot('P_COST_INDEX')       # kg/s (the request's kg/min / 60)
# Geometry of the first leg (the whole route for a one-leg plan): one leg row (LEG_* above) at
# P_LEG. A plan's legs are read from the leg table (P_LEG_TABLE_OFFSET); this block is the leg
# of a hand-made ``p`` without one (P_LEG_COUNT = 0) and the start of every plan. Sphere models
# (great circle); the ellipsoid's geodesic is a table (P_GEODESIC_*). The P_ names of its
# columns are aliases into the row.
_first_leg = PARAMETER_LAYOUT.block('first leg', 80, 30)
P_LEG = _first_leg.slot('P_LEG', LEG_ROW)
P_ORIGIN = PARAMETER_LAYOUT.alias('P_ORIGIN', 'P_LEG', LEG_ORIGIN, 3)  # unit start vector
P_NORMAL = PARAMETER_LAYOUT.alias('P_NORMAL', 'P_LEG', LEG_NORMAL, 3)  # great-circle normal
P_TANGENT = PARAMETER_LAYOUT.alias('P_TANGENT', 'P_LEG', LEG_TANGENT, 3)  # normal x start
P_ROUTE_ANGLE = PARAMETER_LAYOUT.alias('P_ROUTE_ANGLE', 'P_LEG', LEG_ANGLE)  # rad
P_ROUTE_LENGTH = PARAMETER_LAYOUT.alias('P_ROUTE_LENGTH', 'P_LEG', LEG_LENGTH)  # m
P_INITIAL_COURSE = PARAMETER_LAYOUT.alias('P_INITIAL_COURSE', 'P_LEG', LEG_COURSE)  # rad
_guidance = PARAMETER_LAYOUT.block('guidance constants', 110, 20)
P_TAU_SPEED = _guidance.slot('P_TAU_SPEED')       # s, speed hold time constant
P_TAU_GAMMA = _guidance.slot('P_TAU_GAMMA')       # s, flight-path angle time constant
P_TAU_ALTITUDE = _guidance.slot('P_TAU_ALTITUDE')  # s, altitude hold time constant
P_TAU_COURSE = _guidance.slot('P_TAU_COURSE')     # s, course hold time constant
P_TRACK_LENGTH = _guidance.slot('P_TRACK_LENGTH')  # m, cross-track capture length
P_BANK_LIMIT = _guidance.slot('P_BANK_LIMIT')     # rad
P_GAMMA_LIMIT = _guidance.slot('P_GAMMA_LIMIT')   # rad, largest commanded flight-path angle
P_CLIMB_RATE = _guidance.slot('P_CLIMB_RATE')     # m/s, vertical speed of a climb (at most)
P_DESCENT_RATE = _guidance.slot('P_DESCENT_RATE')  # m/s, of a descent (at most)
P_THRUST_RESERVE = _guidance.slot('P_THRUST_RESERVE')  # thrust fraction a change leaves
_controls = PARAMETER_LAYOUT.block('open-loop controls', 130, 10)
P_CONTROLS = _controls.slot('P_CONTROLS')         # CONTROLS_*
P_FIXED_TANGENTIAL = _controls.slot('P_FIXED_TANGENTIAL')  # m/s^2, (T - D)/m, CONTROLS_FIXED
P_FIXED_LIFT = _controls.slot('P_FIXED_LIFT')     # m/s^2, L/m when CONTROLS_FIXED
P_FIXED_BANK = _controls.slot('P_FIXED_BANK')     # rad, bank when CONTROLS_FIXED
P_HISTORY_END_TIME = _controls.slot('P_HISTORY_END_TIME')  # s, CONTROLS_HISTORY: the end
# Offsets (into ``tables[PLAN]``, or ``tables[FIELD]`` for the weather) and sizes.
_tables = PARAMETER_LAYOUT.block('table offsets and sizes', 140, 30)
P_GEODESIC_OFFSET = _tables.slot('P_GEODESIC_OFFSET')  # geodesic table: GEODESIC_* rows
P_GEODESIC_SEGMENTS = _tables.slot('P_GEODESIC_SEGMENTS')  # rows of the geodesic table
P_GEODESIC_SPACING = _tables.slot('P_GEODESIC_SPACING')  # m, length of each segment
P_HISTORY_OFFSET = _tables.slot('P_HISTORY_OFFSET')  # control history: HISTORY_* columns
P_HISTORY_COUNT = _tables.slot('P_HISTORY_COUNT')  # samples of the control history
P_HISTORY_INTERVAL = _tables.slot('P_HISTORY_INTERVAL')  # s, interval of its samples
# The weather field is the shared table (``tables[FIELD]``): axes and data, latitude,
# log-pressure and time as ascending axes, longitude as a regular axis given by its start and
# step; data indexed [time, level, latitude, longitude, variable] with the variables u, v
# (and t when the field has it).
P_WEATHER = _tables.slot('P_WEATHER')  # 1.0: the air comes from the field; 0.0: ISA + wind
P_WEATHER_LATITUDE_OFFSET = _tables.slot('P_WEATHER_LATITUDE_OFFSET')  # rad, ascending
P_WEATHER_LATITUDE_COUNT = _tables.slot('P_WEATHER_LATITUDE_COUNT')
P_WEATHER_LONGITUDE_START = _tables.slot('P_WEATHER_LONGITUDE_START')  # rad, first column
P_WEATHER_LONGITUDE_STEP = _tables.slot('P_WEATHER_LONGITUDE_STEP')  # rad, > 0
P_WEATHER_LONGITUDE_COUNT = _tables.slot('P_WEATHER_LONGITUDE_COUNT')
P_WEATHER_LONGITUDE_PERIODIC = _tables.slot('P_WEATHER_LONGITUDE_PERIODIC')  # 1.0: round
P_WEATHER_LEVEL_OFFSET = _tables.slot('P_WEATHER_LEVEL_OFFSET')  # ln(pressure / Pa), asc.
P_WEATHER_LEVEL_COUNT = _tables.slot('P_WEATHER_LEVEL_COUNT')
P_WEATHER_TIME_OFFSET = _tables.slot('P_WEATHER_TIME_OFFSET')  # s after the first time
P_WEATHER_TIME_COUNT = _tables.slot('P_WEATHER_TIME_COUNT')  # 1: a steady field
P_WEATHER_DATA_OFFSET = _tables.slot('P_WEATHER_DATA_OFFSET')
P_WEATHER_VARIABLES = _tables.slot('P_WEATHER_VARIABLES')  # 2 (u, v) or 3 (u, v, t)
P_WEATHER_TIME_SHIFT = _tables.slot('P_WEATHER_TIME_SHIFT')  # s, departure - first time
P_LEG_TABLE_OFFSET = _tables.slot('P_LEG_TABLE_OFFSET')  # leg table: P_LEG_COUNT LEG_ROWs
P_LEG_COUNT = _tables.slot('P_LEG_COUNT')  # legs of the route; 0: the row at P_LEG is all
P_ROUTE_TOTAL_M = _tables.slot('P_ROUTE_TOTAL_M')  # m, the route's length along its legs
# A complete flight (P_PROFILE = PROFILE_COMPLETE): the speed schedules of the climb and the
# descent, the thrust ratings, the top of climb's level and the phase records
# (``physics.flight_phases``).
_profile = PARAMETER_LAYOUT.block('flight profile', 170, 30)
P_PROFILE = _profile.slot('P_PROFILE')            # PROFILE_*
P_CLIMB_CAS = _profile.slot('P_CLIMB_CAS')        # m/s CAS above the low-speed altitude
P_CLIMB_MACH = _profile.slot('P_CLIMB_MACH')      # above the crossover altitude
P_DESCENT_MACH = _profile.slot('P_DESCENT_MACH')  # above the crossover altitude
P_DESCENT_CAS = _profile.slot('P_DESCENT_CAS')    # m/s CAS below it
P_LOW_SPEED_CAS = _profile.slot('P_LOW_SPEED_CAS')  # m/s CAS below the low-speed altitude
P_LOW_SPEED_ALTITUDE = _profile.slot('P_LOW_SPEED_ALTITUDE')  # m (FL100 in the ISA)
P_TOP_OF_CLIMB_ALTITUDE = _profile.slot('P_TOP_OF_CLIMB_ALTITUDE')  # m, the first level
P_LEVEL_OFF_MARGIN = _profile.slot('P_LEVEL_OFF_MARGIN')  # m below it: the climb ends
P_TOP_OF_DESCENT_TO_GO = _profile.slot('P_TOP_OF_DESCENT_TO_GO')  # m of route left there
P_TAU_CAPTURE = _profile.slot('P_TAU_CAPTURE')    # s, the climb's capture of its level
P_PHASE_GAMMA_LIMIT = _profile.slot('P_PHASE_GAMMA_LIMIT')  # rad, climb and descent
P_CLIMB_THRUST_RATIO = _profile.slot('P_CLIMB_THRUST_RATIO')  # seed: x thrust available
P_IDLE_THRUST_RATIO = _profile.slot('P_IDLE_THRUST_RATIO')  # idle: x take-off thrust
P_ENGINE_BYPASS_RATIO = _profile.slot('P_ENGINE_BYPASS_RATIO')  # OpenAP take-off thrust
P_PHASE_RECORD_OFFSET = _profile.slot('P_PHASE_RECORD_OFFSET')  # PHASE_RECORD_* rows
PARAMETER_LAYOUT.close()

# --- rows of the geodesic table (one per segment between two nodes of the geodesic) -------
_geodesic = Layout.row('geodesic row')
GEODESIC_NODE = _geodesic.slot('GEODESIC_NODE', 3)  # n-vector of the segment's start node
GEODESIC_CHORD_NORMAL = _geodesic.slot('GEODESIC_CHORD_NORMAL', 3)  # normal of start x end
GEODESIC_CHORD_START = _geodesic.slot('GEODESIC_CHORD_START', 3)  # chord normal x node
GEODESIC_CHORD_ANGLE = _geodesic.slot('GEODESIC_CHORD_ANGLE')  # start to end n-vector, rad
GEODESIC_SLOPE_START = _geodesic.slot('GEODESIC_SLOPE_START')  # d(lateral)/d(along), start
GEODESIC_SLOPE_END = _geodesic.slot('GEODESIC_SLOPE_END')  # the same at the end node
GEODESIC_START_M = _geodesic.slot('GEODESIC_START_M')  # along-track of the start node, m
GEODESIC_LENGTH_M = _geodesic.slot('GEODESIC_LENGTH_M')  # length of the segment, m
GEODESIC_TANGENT_START = _geodesic.slot('GEODESIC_TANGENT_START')  # Hermite tangent, m
GEODESIC_TANGENT_END = _geodesic.slot('GEODESIC_TANGENT_END')  # the same at the end
GEODESIC_LAYOUT = _geodesic.layout
GEODESIC_ROW = GEODESIC_LAYOUT.close()

# --- columns of the control history (CONTROLS_HISTORY) -------------------------------------
_history = Layout.row('control history row')
HISTORY_TIME = _history.slot('HISTORY_TIME')      # s since departure
HISTORY_THRUST = _history.slot('HISTORY_THRUST')  # N
HISTORY_LIFT_COEFFICIENT = _history.slot('HISTORY_LIFT_COEFFICIENT')
HISTORY_BANK = _history.slot('HISTORY_BANK')      # rad
HISTORY_LAYOUT = _history.layout
HISTORY_COLUMNS = HISTORY_LAYOUT.close()

# --- the phase records of a complete flight (two rows: top of climb, top of descent) ------
# Written by the integrators at the phase events (NaN until then), in tables[PLAN].
_phase_record = Layout.row('phase record row')
RECORD_TIME = _phase_record.slot('RECORD_TIME')          # s since departure
RECORD_DISTANCE = _phase_record.slot('RECORD_DISTANCE')  # m flown
RECORD_MASS = _phase_record.slot('RECORD_MASS')          # kg
RECORD_ALTITUDE = _phase_record.slot('RECORD_ALTITUDE')  # m
RECORD_TO_GO = _phase_record.slot('RECORD_TO_GO')        # m, route length left
PHASE_RECORD_LAYOUT = _phase_record.layout
PHASE_RECORD_ROW = PHASE_RECORD_LAYOUT.close()
#: The rows of the phase records: the top of climb, the top of descent.
TOP_OF_CLIMB_RECORD = 0
TOP_OF_DESCENT_RECORD = 1
PHASE_RECORD_ROWS = 2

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


# The ``tables`` pair every kernel takes: the plan's own table and the shared weather field.
KernelTables = Tuple[np.ndarray, np.ndarray]


def kernel_tables(plan_table: Optional[np.ndarray] = None,
                  field_table: Optional[np.ndarray] = None) -> KernelTables:
    """Return the ``tables`` pair of a plan: its own table and the shared field (or none)."""
    return (EMPTY_PLAN_TABLE if plan_table is None else plan_table,
            EMPTY_FIELD_TABLE if field_table is None else field_table)


# --- auxiliary outputs (what the guidance chose and the aircraft gave) ---------------------
_aux = Layout.row('auxiliary outputs aux')
AUX_AIRSPEED = _aux.slot('AUX_AIRSPEED')          # m/s
AUX_MACH = _aux.slot('AUX_MACH')
AUX_HEADING = _aux.slot('AUX_HEADING')            # rad, of the air-relative velocity
AUX_BANK = _aux.slot('AUX_BANK')                  # rad, + right wing down
AUX_ALPHA = _aux.slot('AUX_ALPHA')                # rad
AUX_ELEVATOR = _aux.slot('AUX_ELEVATOR')          # rad
AUX_CL = _aux.slot('AUX_CL')
AUX_CD = _aux.slot('AUX_CD')
AUX_THRUST = _aux.slot('AUX_THRUST')              # N
AUX_THRUST_AVAILABLE = _aux.slot('AUX_THRUST_AVAILABLE')  # N
AUX_FUEL_FLOW = _aux.slot('AUX_FUEL_FLOW')        # kg/s
AUX_CROSS_TRACK = _aux.slot('AUX_CROSS_TRACK')    # m, + right of the path, model's geometry
AUX_ALONG_TRACK = _aux.slot('AUX_ALONG_TRACK')    # m, in the model's own geometry
AUX_TO_GO = _aux.slot('AUX_TO_GO')                # m, route length minus along-track
AUX_LIFT = _aux.slot('AUX_LIFT')                  # N
AUX_DRAG = _aux.slot('AUX_DRAG')                  # N
AUX_WIND_EAST = _aux.slot('AUX_WIND_EAST')        # m/s, wind toward east at the aircraft
AUX_WIND_NORTH = _aux.slot('AUX_WIND_NORTH')      # m/s, wind toward north at the aircraft
AUX_TEMPERATURE = _aux.slot('AUX_TEMPERATURE')    # K, air temperature at the aircraft
AUX_LAYOUT = _aux.layout
AUX_SIZE = AUX_LAYOUT.close()

# --- the route search's geometry vector (route_search.geometry.geometry_vector fills it) ---
_search = Layout.row('search geometry')
G_CURVED = _search.slot('G_CURVED')      # 1.0: n-vector arcs on the ellipsoid (sphere: f = 0)
G_SEMI_MAJOR = _search.slot('G_SEMI_MAJOR')  # m, the model's radius (ellipsoid: a)
G_FLATTENING = _search.slot('G_FLATTENING')  # the ellipsoid's flattening (0.0 otherwise)
G_HEIGHT = _search.slot('G_HEIGHT')      # m, cruise altitude
G_PRESSURE = _search.slot('G_PRESSURE')  # Pa, ISA pressure of the cruise altitude
G_ISA_TEMPERATURE = _search.slot('G_ISA_TEMPERATURE')  # K, ISA there plus the deviation
G_MAP_LATITUDE = _search.slot('G_MAP_LATITUDE')  # rad, plane only: the map's origin
G_MAP_LONGITUDE = _search.slot('G_MAP_LONGITUDE')  # rad, plane only: the map's origin
G_MAP_RADIUS = _search.slot('G_MAP_RADIUS')  # m, plane only: R + h
SEARCH_GEOMETRY_LAYOUT = _search.layout
G_SIZE = SEARCH_GEOMETRY_LAYOUT.close()

#: Every layout of the kernels' arrays, by name.
LAYOUTS = {layout.name: layout for layout in (
    STATE_LAYOUT, LEG_LAYOUT, PARAMETER_LAYOUT, GEODESIC_LAYOUT, HISTORY_LAYOUT, AUX_LAYOUT,
    SEARCH_GEOMETRY_LAYOUT, PHASE_RECORD_LAYOUT)}


def describe(p: Sequence[float]) -> str:
    """Return a parameter vector ``p`` by name, one slot a line (for debugging and tests)."""
    return PARAMETER_LAYOUT.describe(p)
