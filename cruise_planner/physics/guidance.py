# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Guidance: hold altitude and Mach and follow the route's legs and turns (numba kernels).

The hold laws are model-based (inverse dynamics): the guidance asks for the accelerations
of a first-order approach to the references and removes the model's own gravity, curvature
and Coriolis terms (``dynamics.model_accelerations``), which gives the specific force the
wings and engines must produce. That force is split along and across the *air-relative*
velocity into thrust minus drag, lift and bank; the bank is limited; the forces that result
are fed to the equations of motion. Through a weather field the speed law also feeds forward
how fast its reference (the ground speed that gives the commanded Mach) changes as the
aircraft meets other wind and temperature, so the TAS is held rather than lagging. In steady
conditions the references are held exactly, so what the integration shows is what each Earth
model demands of the aircraft (for example the left bank of about 2 Omega V sin(phi) / g that
holds a great circle against Coriolis in the northern hemisphere).

Path geometry, in each model's own geometry:
- ``flat``: the great circle is projected into the origin's local frame with the azimuthal
  equidistant projection centred at the origin. In it the great circle through the origin is
  the straight line at the initial course and distances from the origin are true, so the
  flat model flies that straight line for the great-circle length. Flown on the real Earth
  (dead reckoning in ``dynamics``) that constant course is a rhumb line: the flat model's drift.
- ``sphere`` / ``rotating_sphere``: cross-track and along-track on the sphere from the
  great-circle plane's normal n: cross-track = -R asin(u.n), along = R atan2(u.t, u.o) for the
  position unit vector u; the path course is that of n x u.
- ``rotating_ellipsoid``: the WGS-84 geodesic, from a table of geographiclib's GeodesicLine
  (``geodesic_path``).

A route is a table of legs (``layout.LEG_*``), each on its own path of the kind above (the
flat model's legs are straight lines between the points projected into the origin's plane);
``y[LEG]`` is the active leg, advanced by the integrators where the next leg's fly-by turn
begins. The turn is an arc tangent to both legs (:func:`path_geometry`), which the same hold
laws follow with the arc's turn rate as feed-forward.

Level and speed changes (a leg with another altitude or Mach than the one before): constant
Mach (the leg's) at a vertical speed of at most ``P_CLIMB_RATE`` up or ``P_DESCENT_RATE``
down, approaching the new level as (h_ref - h) / tau_h. A climb or a speed increase is
limited by the thrust available: the thrust available less a reserve (``P_THRUST_RESERVE``,
for the loops' transients) minus the drag of level flight is spent on the speed change first
and on the climb after it, so the climb slows down (to nothing) where the thrust runs out.

Controls (``p[P_CONTROLS]``): the guidance above (closed loop), fixed specific forces (open
loop, tests), or a control history against time: thrust, lift coefficient and bank read at
y[TIME] (the replay of a plan in another Earth model). The history holds the lift
*coefficient*, i.e. the angle of attack, as a fixed stick does: an open-loop lift *force* is
statically unstable in height (less gravity higher up: e-folding in sqrt(R / 2g) = 9.5 min),
so that a gravity-model difference of 1e-4 alone would grow into kilometres on Zagreb-London,
while a fixed lift coefficient has the aircraft's own phugoid stability. In a replay the
flight ends at the history's end time (the event function is the time left).
"""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics.aerodynamics import dynamic_pressure_pa
from cruise_planner.physics.air import air_and_rates_at
from cruise_planner.physics.dynamics import model_accelerations
from cruise_planner.physics.dynamics import state_derivative
from cruise_planner.physics.geodesic_path import geodesic_leg_track
from cruise_planner.physics.geodesic_path import geodesic_track
from cruise_planner.physics.performance import drag_coefficient_at
from cruise_planner.physics.performance import fuel_flow_at
from cruise_planner.physics.performance import thrust_available_at
from cruise_planner.physics.performance import trim_at
from numba import njit

#: Commanded vertical speed (m/s) above which the altitude hold is a level change: the
#: climb law's limits apply (below it, the hold keeps a level within a few metres).
LEVEL_CHANGE_MPS = 0.1
#: Ground-speed shortfall (m/s) above which the speed hold is a speed change bounded by the
#: thrust available (a Mach increase at a waypoint).
SPEED_CHANGE_MPS = 0.5


@njit(cache=True, error_model='numpy')
def wrap_angle_rad(angle_rad):
    """Wrap an angle to [-pi, pi)."""
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi


@njit(cache=True, error_model='numpy', inline='always')
def leg_base(y, p):
    """Return the index of the active leg's row in ``tables[PLAN]``; -1: the row at P_LEG."""
    if p[L.P_LEG_COUNT] == 0.0:
        return -1
    return int(p[L.P_LEG_TABLE_OFFSET]) + int(math.floor(y[L.LEG])) * L.LEG_ROW


@njit(cache=True, error_model='numpy')
def leg_row(y, p, tables):
    """
    Return (data, base): the array and index of the active leg's row (layout.LEG_*).

    A plan's legs are rows of the leg table in ``tables[PLAN]`` (y[LEG] selects one); a hand-made
    ``p`` without a leg table (P_LEG_COUNT = 0) has its one leg at P_LEG.
    """
    if p[L.P_LEG_COUNT] == 0.0:
        return p, L.P_LEG
    return tables[L.PLAN], int(p[L.P_LEG_TABLE_OFFSET]) + int(math.floor(y[L.LEG])) * L.LEG_ROW


@njit(cache=True, error_model='numpy', inline='always')
def leg_value(y, p, tables, column):
    """Return one column (layout.LEG_*) of the active leg's row."""
    base = leg_base(y, p)
    return p[L.P_LEG + column] if base < 0 else tables[L.PLAN][base + column]


@njit(cache=True, error_model='numpy', inline='always')
def on_arc(y):
    """Whether the aircraft flies the fly-by arc at the start of its leg (y[LEG] phase)."""
    return y[L.LEG] - math.floor(y[L.LEG]) > 0.25 * L.ARC_PHASE


@njit(cache=True, error_model='numpy', inline='always')
def leg_references(y, p, tables):
    """Return the commanded (altitude_m, mach) of the active leg."""
    base = leg_base(y, p)
    if base < 0:
        return p[L.P_ALTITUDE], p[L.P_MACH]
    plan_table = tables[L.PLAN]
    return plan_table[base + L.LEG_ALTITUDE], plan_table[base + L.LEG_MACH]


@njit(cache=True, error_model='numpy')
def _line_geometry(y, p, tables, data, base):
    # The leg itself in the model's geometry: (cross, along, path course, path course rate).
    model = int(p[L.P_MODEL])
    if model == L.MODEL_ROTATING_ELLIPSOID:
        if p[L.P_LEG_COUNT] == 0.0:
            return geodesic_track(y, p, tables[L.PLAN])
        return geodesic_leg_track(y, p, tables[L.PLAN], int(data[base + L.LEG_GEODESIC_OFFSET]),
                                  int(data[base + L.LEG_GEODESIC_SEGMENTS]),
                                  data[base + L.LEG_GEODESIC_SPACING], data[base + L.LEG_START_M])
    if model == L.MODEL_FLAT:
        course0 = data[base + L.LEG_COURSE]
        east = y[L.FLAT_EAST] - data[base + L.LEG_FLAT_EAST]
        north = y[L.FLAT_NORTH] - data[base + L.LEG_FLAT_NORTH]
        along = east * math.sin(course0) + north * math.cos(course0)
        cross = east * math.cos(course0) - north * math.sin(course0)
        return cross, along, course0, 0.0
    lon, lat = y[L.LONGITUDE], y[L.LATITUDE]
    cl, sl = math.cos(lat), math.sin(lat)
    co, so = math.cos(lon), math.sin(lon)
    ux, uy, uz = cl * co, cl * so, sl
    normal, origin, tangent = base + L.LEG_NORMAL, base + L.LEG_ORIGIN, base + L.LEG_TANGENT
    nx, ny, nz = data[normal], data[normal + 1], data[normal + 2]
    radius = p[L.P_RADIUS]
    s_n = ux * nx + uy * ny + uz * nz
    s_n = min(1.0, max(-1.0, s_n))
    cross = -radius * math.asin(s_n)
    along = radius * math.atan2(
        ux * data[tangent] + uy * data[tangent + 1] + uz * data[tangent + 2],
        ux * data[origin] + uy * data[origin + 1] + uz * data[origin + 2])
    # Direction of travel parallel to the great circle: n x u, expressed east / north.
    dx, dy, dz = ny * uz - nz * uy, nz * ux - nx * uz, nx * uy - ny * ux
    d_east = -so * dx + co * dy
    d_north = -sl * co * dx - sl * so * dy + cl * dz
    path_course = math.atan2(d_east, d_north)
    speed, gamma, course = y[L.SPEED], y[L.GAMMA], y[L.COURSE]
    rate = (speed * math.cos(gamma) * math.sin(course) * math.tan(lat)
            / (radius + y[L.ALTITUDE]))
    return cross, along, path_course, rate


@njit(cache=True, error_model='numpy')
def path_geometry(y, p, tables):
    """
    Return (cross_track_m, along_track_m, path_course_rad, path_course_rate_radps).

    Cross-track is positive right of the path; the course rate is the feed-forward turn rate
    of the path itself (zero for the flat model's straight line). Along-track is the active
    leg's, from its start. While the aircraft flies the fly-by turn at the leg's start (the arc
    phase of y[LEG], set at the leg switch and cleared at the arc's end, so that every stage of
    an integration step sees the same path) the path is the turn's arc: a circle of the turn
    radius whose centre lies the turn's anticipation distance along the leg and the radius to
    the side of the turn, in the leg's own (along, cross) coordinates (on the sphere and the
    ellipsoid these are distances along and normal to the leg: over an arc of tens of km their
    metric differs from the plane's by parts in 1e6, so the circle is tangent to both legs to a
    fraction of a metre).
    """
    base = leg_base(y, p)
    if base < 0:
        return _path(y, p, tables, p, L.P_LEG)
    return _path(y, p, tables, tables[L.PLAN], base)


@njit(cache=True, error_model='numpy')
def _path(y, p, tables, data, base):
    # path_geometry of the leg row at data[base:].
    cross, along, path_course, rate = _line_geometry(y, p, tables, data, base)
    direction = data[base + L.LEG_TURN_DIRECTION]
    if direction == 0.0 or not on_arc(y):
        return cross, along, path_course, rate
    anticipation = data[base + L.LEG_TURN_ANTICIPATION]
    radius = data[base + L.LEG_TURN_RADIUS]
    offset_along = along - anticipation
    offset_cross = cross - direction * radius
    distance = math.sqrt(offset_along * offset_along + offset_cross * offset_cross)
    # Course offset from the leg of the direction of travel round the centre.
    turned = math.atan2(offset_cross, offset_along) + direction * 0.5 * math.pi
    ground = y[L.SPEED] * math.cos(y[L.GAMMA])
    if int(p[L.P_MODEL]) != L.MODEL_FLAT:
        ground *= p[L.P_RADIUS] / (p[L.P_RADIUS] + y[L.ALTITUDE])
    return (direction * (radius - distance), along, path_course + turned,
            rate + direction * ground / max(distance, 1.0))


@njit(cache=True, error_model='numpy')
def distance_to_go_m(y, p, tables):
    """
    Route length left along the legs (m), the arrival event function.

    The active leg's length minus its along-track, plus the later legs' lengths. Under a
    control history (a replay) it is the time left (s) instead: the flight ends where its
    history does.
    """
    if p[L.P_CONTROLS] == L.CONTROLS_HISTORY:
        return p[L.P_HISTORY_END_TIME] - y[L.TIME]
    return route_to_go_m(y, p, tables, path_geometry(y, p, tables)[1])


@njit(cache=True, error_model='numpy', inline='always')
def route_to_go_m(y, p, tables, along_m):
    """Route length left along the legs (m) at the active leg's along-track ``along_m``."""
    base = leg_base(y, p)
    if base < 0:
        return p[L.P_ROUTE_LENGTH] - along_m
    plan_table = tables[L.PLAN]
    return plan_table[base + L.LEG_LENGTH] - along_m + plan_table[base + L.LEG_REMAINING_M]


@njit(cache=True, error_model='numpy')
def distance_to_arc_end_m(y, p, tables):
    """
    Along-track left (m) to the end of the active leg's fly-by arc; negative past it.

    The arc end event: the path's turn rate stops there, so the integrators split a step at
    it and leave the arc phase. Off the arc it is -1.
    """
    if not on_arc(y):
        return -1.0
    data, base = leg_row(y, p, tables)
    return data[base + L.LEG_TURN_ANTICIPATION] - path_geometry(y, p, tables)[1]


@njit(cache=True, error_model='numpy')
def distance_to_switch_m(y, p, tables):
    """Along-track left (m) before the next leg begins: the leg switch event function."""
    data, base = leg_row(y, p, tables)
    return data[base + L.LEG_SWITCH_ALONG] - path_geometry(y, p, tables)[1]


@njit(cache=True, error_model='numpy')
def passage_rate_m(y, p, tables):
    """
    Return r . v / |v| for r the offset from the active leg's start point: the passage event.

    In the leg's own (along, cross) coordinates (distances along and normal to it, which near
    its start measure distances from the point to third order) with the velocity at the
    course offset from the leg: negative approaching the point, zero at the closest approach
    (for a fly-by turn, the middle of the arc), positive after it.
    """
    data, base = leg_row(y, p, tables)
    cross, along, path_course, _ = _line_geometry(y, p, tables, data, base)
    offset = y[L.COURSE] - path_course
    return along * math.cos(offset) + cross * math.sin(offset)


@njit(cache=True, error_model='numpy')
def passage_distance_m(y, p, tables):
    """Return the distance (m) from the active leg's start point (its own coordinates)."""
    data, base = leg_row(y, p, tables)
    cross, along, _, _ = _line_geometry(y, p, tables, data, base)
    return math.sqrt(along * along + cross * cross)


@njit(cache=True, error_model='numpy')
def record_passage(y, p, tables):
    """Write the state's time, mass, distance flown and passage distance into its leg row."""
    data, base = leg_row(y, p, tables)
    data[base + L.LEG_PASSED_TIME] = y[L.TIME]
    data[base + L.LEG_PASSED_MASS] = y[L.MASS]
    data[base + L.LEG_PASSED_DISTANCE] = y[L.DISTANCE]
    data[base + L.LEG_PASSED_M] = passage_distance_m(y, p, tables)


@njit(cache=True, error_model='numpy')
def passage_pending(y, p, tables):
    """Whether the active leg's start point is still to be passed (legs after the first)."""
    if p[L.P_LEG_COUNT] == 0.0 or y[L.LEG] < 1.0:
        return False
    return math.isnan(tables[L.PLAN][leg_base(y, p) + L.LEG_PASSED_TIME])


@njit(cache=True, error_model='numpy')
def next_leg_phase(y, p, tables):
    """Return y[LEG] of the next leg: its index, + ARC_PHASE when it begins with a turn."""
    leg = math.floor(y[L.LEG]) + 1.0
    row = int(p[L.P_LEG_TABLE_OFFSET]) + int(leg) * L.LEG_ROW
    return leg + (L.ARC_PHASE if tables[L.PLAN][row + L.LEG_TURN_DIRECTION] != 0.0 else 0.0)


@njit(cache=True, error_model='numpy')
def history_at(p, tables, time_s):
    """Return (thrust_n, lift_coefficient, bank_rad) of the control history at a time (linear)."""
    base = int(p[L.P_HISTORY_OFFSET])
    count = int(p[L.P_HISTORY_COUNT])
    times = base + L.HISTORY_TIME * count
    # Samples are evenly spaced but for the last (the arrival): guess, then step.
    index = min(count - 2, max(0, int(time_s / p[L.P_HISTORY_INTERVAL])))
    while index < count - 2 and tables[times + index + 1] <= time_s:
        index += 1
    while index > 0 and tables[times + index] > time_s:
        index -= 1
    t0 = tables[times + index]
    weight = (time_s - t0) / (tables[times + index + 1] - t0)
    thrust = base + L.HISTORY_THRUST * count + index
    lift = base + L.HISTORY_LIFT_COEFFICIENT * count + index
    bank = base + L.HISTORY_BANK * count + index
    return (tables[thrust] + weight * (tables[thrust + 1] - tables[thrust]),
            tables[lift] + weight * (tables[lift + 1] - tables[lift]),
            tables[bank] + weight * (tables[bank + 1] - tables[bank]))


@njit(cache=True, error_model='numpy')
def evaluate(y, p, tables, dydt, aux):
    """
    Guidance, aerodynamics, propulsion and equations of motion at one state.

    Fills dydt (the state derivative) and aux (the controls and coefficients, see layout).
    """
    speed, gamma, course = y[L.SPEED], y[L.GAMMA], y[L.COURSE]
    altitude, mass = y[L.ALTITUDE], y[L.MASS]
    cg, sg = math.cos(gamma), math.sin(gamma)
    cc, sc = math.cos(course), math.sin(course)
    (temperature, pressure, density, sound_speed, wind_e, wind_n, temperature_rate,
     wind_e_rate, wind_n_rate) = air_and_rates_at(y, p, tables)

    # Ground-velocity frame (east, north, up): along, normal-up, right.
    t_e, t_n, t_u = cg * sc, cg * cc, sg
    n_e, n_n, n_u = -sg * sc, -sg * cc, cg
    l_e, l_n, l_u = cc, -sc, 0.0
    # Air-relative velocity and its frame: along, up-normal, right.
    va_e, va_n, va_u = speed * t_e - wind_e, speed * t_n - wind_n, speed * t_u
    airspeed = math.sqrt(va_e * va_e + va_n * va_n + va_u * va_u)
    a_e, a_n, a_u = va_e / airspeed, va_n / airspeed, va_u / airspeed
    horizontal = math.sqrt(max(1e-300, 1.0 - a_u * a_u))
    an_e, an_n, an_u = -a_u * a_e / horizontal, -a_u * a_n / horizontal, horizontal
    ar_e = a_n * an_u - a_u * an_n
    ar_n = a_u * an_e - a_e * an_u
    ar_u = a_e * an_n - a_n * an_e

    cross, along, path_course, path_rate = path_geometry(y, p, tables)
    grav_t, grav_n, grav_l = model_accelerations(y, p)

    controls = int(p[L.P_CONTROLS])
    q = dynamic_pressure_pa(density, airspeed)
    mach = airspeed / sound_speed
    if controls == L.CONTROLS_GUIDANCE:
        # Desired accelerations (first-order approach to the references).
        altitude_ref, mach_ref = leg_references(y, p, tables)
        airspeed_ref = mach_ref * sound_speed
        wind_along = wind_e * sc + wind_n * cc
        wind_cross = wind_e * cc - wind_n * sc
        speed_ref = wind_along + math.sqrt(max(0.0, airspeed_ref * airspeed_ref
                                               - wind_cross * wind_cross))
        acc_t = (speed_ref - speed) / p[L.P_TAU_SPEED]
        course_cmd = path_course - math.atan(cross / p[L.P_TRACK_LENGTH])
        course_rate = path_rate + wrap_angle_rad(course_cmd - course) / p[L.P_TAU_COURSE]
        root = speed_ref - wind_along
        if root > 0.0:
            # Feed-forward of the change of the speed reference as the course turns in a
            # cross wind (d speed_ref / d course = wind_cross speed_ref / root): turning at
            # a constant TAS, the ground speed changes by the wind's projection, and without
            # this the speed law would ask the engines for it (a thrust spike in every fly-by
            # arc across a jet) instead of the banked lift, which provides it.
            acc_t += wind_cross * speed_ref / root * course_rate
        if p[L.P_WEATHER] != 0.0:
            # Feed-forward of the change of the speed reference as the air changes along
            # the flight, so that the TAS is held through the field (not lagging by tau).
            airspeed_ref_rate = 0.5 * airspeed_ref * temperature_rate / temperature
            acc_t += wind_e_rate * sc + wind_n_rate * cc
            if root > 0.0:
                acc_t += (airspeed_ref * airspeed_ref_rate
                          - wind_cross * (wind_e_rate * cc - wind_n_rate * sc)) / root
        # sin of the commanded flight-path angle: vertical speed (h_ref - h) / tau_h.
        climb = (altitude_ref - altitude) / (p[L.P_TAU_ALTITUDE] * speed)
        speeding_up = speed_ref - speed > SPEED_CHANGE_MPS
        climbing = climb * speed > LEVEL_CHANGE_MPS
        if speeding_up or climbing:
            # What the thrust available (less the reserve) leaves above the drag of level
            # flight: the speed is held first (constant Mach), the climb gets the rest.
            lift_estimate = mass * max(0.0, -grav_n)
            drag_estimate = q * p[L.P_AREA] * drag_coefficient_at(
                lift_estimate / (q * p[L.P_AREA]), mach, p)
            excess = ((1.0 - p[L.P_THRUST_RESERVE]) * thrust_available_at(
                pressure, density, mach, altitude, p) - drag_estimate) / mass
            if speeding_up:
                acc_t = min(acc_t, excess + grav_t)
            if climbing:
                gravity = math.sqrt(grav_t * grav_t + grav_n * grav_n)
                climb = min(climb, p[L.P_CLIMB_RATE] / speed,
                            max(0.0, (excess - acc_t) / gravity))
        elif climb * speed < -LEVEL_CHANGE_MPS:
            climb = max(climb, -p[L.P_DESCENT_RATE] / speed)
        limit = math.sin(p[L.P_GAMMA_LIMIT])
        gamma_cmd = math.asin(min(limit, max(-limit, climb)))
        acc_n = speed * (gamma_cmd - gamma) / p[L.P_TAU_GAMMA]
        acc_l = speed * cg * course_rate
        # Specific force the aircraft must produce (east, north, up).
        f_t, f_n, f_l = acc_t - grav_t, acc_n - grav_n, acc_l - grav_l
        fe = f_t * t_e + f_n * n_e + f_l * l_e
        fn = f_t * t_n + f_n * n_n + f_l * l_n
        fu = f_t * t_u + f_n * n_u + f_l * l_u
        tangential = fe * a_e + fn * a_n + fu * a_u
        pe, pn, pu = fe - tangential * a_e, fn - tangential * a_n, fu - tangential * a_u
        lift_up = pe * an_e + pn * an_n + pu * an_u
        lift_right = pe * ar_e + pn * ar_n + pu * ar_u
        bank = math.atan2(lift_right, lift_up)
        lift_per_mass = math.sqrt(lift_up * lift_up + lift_right * lift_right)
        bank_limit = p[L.P_BANK_LIMIT]
        if abs(bank) > bank_limit:
            bank = math.copysign(bank_limit, bank)
            lift_per_mass = lift_up / math.cos(bank_limit)
    elif controls == L.CONTROLS_FIXED:
        tangential = p[L.P_FIXED_TANGENTIAL]
        lift_per_mass = p[L.P_FIXED_LIFT]
        bank = p[L.P_FIXED_BANK]
    else:
        thrust, cl, bank = history_at(p, tables[L.PLAN], y[L.TIME])
        lift_per_mass = q * p[L.P_AREA] * cl / mass

    lift = mass * lift_per_mass
    cl = lift / (q * p[L.P_AREA])
    cd = drag_coefficient_at(cl, mach, p)
    drag = q * p[L.P_AREA] * cd
    if controls == L.CONTROLS_GUIDANCE:
        thrust = mass * tangential + drag
        fuel_flow = fuel_flow_at(thrust, mach, altitude, p)
    elif controls == L.CONTROLS_HISTORY:
        tangential = (thrust - drag) / mass
        fuel_flow = fuel_flow_at(thrust, mach, altitude, p)
    else:
        thrust = math.nan
        fuel_flow = 0.0
    alpha, elevator = trim_at(cl, mach, p)

    # Force actually produced, back in the ground-velocity frame.
    cb, sb = math.cos(bank), math.sin(bank)
    fe = tangential * a_e + lift_per_mass * (cb * an_e + sb * ar_e)
    fn = tangential * a_n + lift_per_mass * (cb * an_n + sb * ar_n)
    fu = tangential * a_u + lift_per_mass * (cb * an_u + sb * ar_u)
    f_t = fe * t_e + fn * t_n + fu * t_u
    f_n = fe * n_e + fn * n_n + fu * n_u
    f_l = fe * l_e + fn * l_n + fu * l_u
    state_derivative(y, p, f_t, f_n, f_l, fuel_flow, dydt)

    aux[L.AUX_AIRSPEED] = airspeed
    aux[L.AUX_MACH] = mach
    aux[L.AUX_HEADING] = math.atan2(a_e, a_n) % (2.0 * math.pi)
    aux[L.AUX_BANK] = bank
    aux[L.AUX_ALPHA] = alpha
    aux[L.AUX_ELEVATOR] = elevator
    aux[L.AUX_CL] = cl
    aux[L.AUX_CD] = cd
    aux[L.AUX_THRUST] = thrust
    aux[L.AUX_THRUST_AVAILABLE] = thrust_available_at(pressure, density, mach, altitude, p)
    aux[L.AUX_FUEL_FLOW] = fuel_flow
    aux[L.AUX_CROSS_TRACK] = cross
    aux[L.AUX_ALONG_TRACK] = along
    aux[L.AUX_TO_GO] = route_to_go_m(y, p, tables, along)
    aux[L.AUX_LIFT] = lift
    aux[L.AUX_DRAG] = drag
    aux[L.AUX_WIND_EAST] = wind_e
    aux[L.AUX_WIND_NORTH] = wind_n
    aux[L.AUX_TEMPERATURE] = temperature
