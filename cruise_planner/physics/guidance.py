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

The path, its course and its turn rate are the active leg's (``legs.path_geometry``): its
great circle, geodesic or straight line in each model, or the fly-by arc at its start.

With a cost index (``p[P_ECON]``, ``physics.econ``) the cruise's Mach reference is the ECON
Mach at the level, air and wind, in place of the leg's (a waypoint's Mach included), at the
mass ``P_TAU_SPEED`` ahead: the speed law's first-order lag then holds the ECON Mach of the
current mass as it slowly falls with the fuel burnt.

Level and speed changes (a leg with another altitude or Mach than the one before): constant
Mach (the leg's) at a vertical speed of at most ``P_CLIMB_RATE`` up or ``P_DESCENT_RATE``
down, approaching the new level as (h_ref - h) / tau_h. A climb or a speed increase is
limited by the thrust available: the thrust available less a reserve (``P_THRUST_RESERVE``,
for the loops' transients) minus the drag of level flight is spent on the speed change first
and on the climb after it, so the climb slows down (to nothing) where the thrust runs out.

Climb and descent of a complete flight (``y[PHASE]``, changed by the integrators' events at
the top of climb and the top of descent): the thrust is set, maximum climb thrust or idle
(``physics.performance``), and the speed is held by the flight-path angle, as a pilot or an
autothrottle in THR CLB / IDLE does: the speed schedule (``physics.speed_schedule``: 250 kt
below FL100, the phase's CAS, its Mach above the crossover) gives the speed reference and its
change with altitude, and the energy equation gives the flight-path angle that spends the
excess thrust on the climb with the energy-share factor of the active speed law:
sin(gamma) = ((T - D)/m - feedback) / (g (1 + V/g dV_ref/dh)). The climb is at least level
(the acceleration at FL100 is flown level) and captures the first level (first order, tau
``P_TAU_CAPTURE``, with the thrust then set by the speed law); the descent is at most level
(the deceleration at FL100) and runs to the destination, where its top was placed so that it
arrives at the final altitude (``physics.flight_phases``).

Controls (``p[P_CONTROLS]``): the guidance above (closed loop), fixed specific forces (open
loop, tests), or a control history against time: thrust, lift coefficient and bank read at
y[TIME] (the replay of a plan in another Earth model). The history holds the lift
*coefficient*, i.e. the angle of attack, as a fixed stick does: an open-loop lift *force* is
statically unstable in height (less gravity higher up: e-folding in sqrt(R / 2g) = 9.5 min),
so that a gravity-model difference of 1e-4 alone would grow into kilometres on Zagreb-London,
while a fixed lift coefficient has the aircraft's own phugoid stability. In a replay the
flight ends at the history's end time (the event function is the time left).

:func:`evaluate` computes what the three controls share (the air, the frames, the path, the
model's accelerations, the force produced and the state derivative) and calls one kernel per
control mode for its forces, each inlined.
"""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics.aerodynamics import dynamic_pressure_pa
from cruise_planner.physics.air import air_and_rates_at
from cruise_planner.physics.dynamics import model_accelerations
from cruise_planner.physics.dynamics import state_derivative
from cruise_planner.physics.econ import econ_mach_at
from cruise_planner.physics.legs import leg_references
from cruise_planner.physics.legs import path_geometry
from cruise_planner.physics.legs import route_to_go_m
from cruise_planner.physics.performance import climb_thrust_at
from cruise_planner.physics.performance import drag_coefficient_at
from cruise_planner.physics.performance import fuel_flow_at
from cruise_planner.physics.performance import idle_thrust_at
from cruise_planner.physics.performance import thrust_available_at
from cruise_planner.physics.performance import trim_at
from cruise_planner.physics.speed_schedule import schedule_speeds
from cruise_planner.physics.speed_schedule import scheduled_airspeed_gradient_ps
from cruise_planner.physics.speed_schedule import scheduled_airspeed_mps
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


@njit(cache=True, error_model='numpy', inline='always')
def _lift_and_drag(mass, lift_per_mass, q, mach, p):
    # (lift_n, lift_coefficient, drag_coefficient, drag_n) of a lift per unit mass.
    lift = mass * lift_per_mass
    cl = lift / (q * p[L.P_AREA])
    cd = drag_coefficient_at(cl, mach, p)
    drag = q * p[L.P_AREA] * cd
    return lift, cl, cd, drag


@njit(cache=True, error_model='numpy', inline='always')
def _hold_accelerations(y, p, tables, cg, cc, sc, air, path, gravity, q, mach):
    # The hold laws: the accelerations (along, normal-up, right) of a first-order approach
    # to the active leg's altitude and Mach and to its path, within the climb law's limits.
    speed, gamma, course = y[L.SPEED], y[L.GAMMA], y[L.COURSE]
    altitude, mass = y[L.ALTITUDE], y[L.MASS]
    (temperature, pressure, density, sound_speed, wind_e, wind_n, temperature_rate,
     wind_e_rate, wind_n_rate) = air
    cross, _, path_course, path_rate = path
    grav_t, grav_n, _ = gravity
    # Desired accelerations (first-order approach to the references).
    altitude_ref, mach_ref = leg_references(y, p, tables)
    wind_along = wind_e * sc + wind_n * cc
    wind_cross = wind_e * cc - wind_n * sc
    if p[L.P_ECON] != 0.0:
        # A cost index: the ECON Mach at this level, air and wind replaces the leg's, taken
        # at the mass tau_speed ahead (the fuel flow of level flight now): the first-order
        # speed law lags its reference by tau_speed, so the Mach flown is the ECON Mach of
        # the current mass rather than of the mass a minute ago.
        weight_per_mass = max(0.0, -grav_n)
        level_drag = q * p[L.P_AREA] * drag_coefficient_at(
            mass * weight_per_mass / (q * p[L.P_AREA]), mach, p)
        mass_ahead = mass - fuel_flow_at(level_drag, mach, altitude, p) * p[L.P_TAU_SPEED]
        mach_ref = econ_mach_at(mass_ahead, altitude, pressure, density, sound_speed,
                                weight_per_mass, wind_along, wind_cross, p[L.P_COST_INDEX], p)
    airspeed_ref = mach_ref * sound_speed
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
            gravity_mps2 = math.sqrt(grav_t * grav_t + grav_n * grav_n)
            climb = min(climb, p[L.P_CLIMB_RATE] / speed,
                        max(0.0, (excess - acc_t) / gravity_mps2))
    elif climb * speed < -LEVEL_CHANGE_MPS:
        climb = max(climb, -p[L.P_DESCENT_RATE] / speed)
    limit = math.sin(p[L.P_GAMMA_LIMIT])
    gamma_cmd = math.asin(min(limit, max(-limit, climb)))
    acc_n = speed * (gamma_cmd - gamma) / p[L.P_TAU_GAMMA]
    acc_l = speed * cg * course_rate
    return acc_t, acc_n, acc_l


@njit(cache=True, error_model='numpy', inline='always')
def _phase_accelerations(y, p, cg, cc, sc, air, path, gravity, q, mach, phase):
    # The climb and descent laws of a complete flight: the accelerations (along, normal-up,
    # right) and the thrust set (NaN: the speed law sets it, as in the hold laws).
    speed, gamma, course = y[L.SPEED], y[L.GAMMA], y[L.COURSE]
    altitude, mass = y[L.ALTITUDE], y[L.MASS]
    _, pressure, density, sound_speed, wind_e, wind_n, _, wind_e_rate, wind_n_rate = air
    cross, _, path_course, path_rate = path
    grav_t, grav_n, _ = gravity
    cas, mach_ref = schedule_speeds(phase, altitude, p)
    airspeed_ref = scheduled_airspeed_mps(cas, mach_ref, pressure, sound_speed)
    wind_along = wind_e * sc + wind_n * cc
    wind_cross = wind_e * cc - wind_n * sc
    root = math.sqrt(max(1.0, airspeed_ref * airspeed_ref - wind_cross * wind_cross))
    speed_ref = wind_along + root
    course_cmd = path_course - math.atan(cross / p[L.P_TRACK_LENGTH])
    course_rate = path_rate + wrap_angle_rad(course_cmd - course) / p[L.P_TAU_COURSE]
    # What the speed law asks of the along-track acceleration besides the schedule's change
    # with altitude: its feedback, the cross-wind turn and the wind met along the flight.
    feedback = (speed_ref - speed) / p[L.P_TAU_SPEED]
    feed_forward = wind_cross * speed_ref / root * course_rate
    if p[L.P_WEATHER] != 0.0:
        feed_forward += wind_e_rate * sc + wind_n_rate * cc
    # d(speed_ref)/dh of the active law: constant CAS (TAS rises with height) or Mach.
    gradient = airspeed_ref / root * scheduled_airspeed_gradient_ps(phase, altitude, p)
    if phase == L.PHASE_CLIMB:
        thrust = climb_thrust_at(pressure, density, mach, altitude, speed * math.sin(gamma), p)
    else:
        thrust = idle_thrust_at(pressure, density, mach * sound_speed, p)
    lift_estimate = mass * max(0.0, -grav_n)
    drag_estimate = q * p[L.P_AREA] * drag_coefficient_at(
        lift_estimate / (q * p[L.P_AREA]), mach, p)
    gravity_mps2 = math.sqrt(grav_t * grav_t + grav_n * grav_n)
    # The energy equation along the velocity: dV/dt = (T - D)/m + a_t (a_t = -g sin(gamma)
    # plus the model's own terms), and the schedule wants dV/dt = dV_ref/dh V sin(gamma) +
    # feedback + feed-forward: solved for sin(gamma), g sin(gamma) (1 + V/g dV/dh) is the
    # excess power's share for the climb (the energy-share factor).
    own_terms = grav_t + gravity_mps2 * math.sin(gamma)
    climb = ((thrust - drag_estimate) / mass + own_terms - feedback - feed_forward) / (
        gravity_mps2 + gradient * speed)
    thrust_set = thrust
    limit = math.sin(p[L.P_PHASE_GAMMA_LIMIT])
    rate_feed_forward = 0.0
    if phase == L.PHASE_CLIMB:
        # At most the capture of the first level (first order in tau_capture); at least
        # level flight (the acceleration at FL100 is flown level at climb thrust).
        climb = min(limit, max(0.0, climb))
        capture = (p[L.P_TOP_OF_CLIMB_ALTITUDE] - altitude) / (p[L.P_TAU_CAPTURE] * speed)
        if capture < climb:
            climb = max(0.0, capture)
            thrust_set = math.nan
            rate_feed_forward = -math.sin(gamma) / p[L.P_TAU_CAPTURE]
    else:
        # Idle: at most level (the deceleration at FL100 is flown level), at least -limit.
        climb = max(-limit, min(0.0, climb))
    gamma_cmd = math.asin(climb)
    acc_t = (thrust - drag_estimate) / mass + grav_t
    if math.isnan(thrust_set):
        acc_t = gradient * speed * math.sin(gamma) + feedback + feed_forward
    acc_n = speed * ((gamma_cmd - gamma) / p[L.P_TAU_GAMMA] + rate_feed_forward)
    acc_l = speed * cg * course_rate
    return acc_t, acc_n, acc_l, thrust_set


@njit(cache=True, error_model='numpy', inline='always')
def _guidance_controls(y, p, tables, cg, cc, sc, air, path, gravity, ground, airframe, q,
                       mach):
    # CONTROLS_GUIDANCE: the specific force the hold laws ask for, split along and across
    # the air-relative velocity into thrust minus drag, lift and a limited bank.
    phase = int(y[L.PHASE])
    if phase == L.PHASE_CRUISE:
        acc_t, acc_n, acc_l = _hold_accelerations(y, p, tables, cg, cc, sc, air, path,
                                                  gravity, q, mach)
        thrust_set = math.nan
    else:
        acc_t, acc_n, acc_l, thrust_set = _phase_accelerations(y, p, cg, cc, sc, air, path,
                                                               gravity, q, mach, phase)
    grav_t, grav_n, grav_l = gravity
    t_e, t_n, t_u, n_e, n_n, n_u, l_e, l_n, l_u = ground
    a_e, a_n, a_u, an_e, an_n, an_u, ar_e, ar_n, ar_u = airframe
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
    mass = y[L.MASS]
    lift, cl, cd, drag = _lift_and_drag(mass, lift_per_mass, q, mach, p)
    if math.isnan(thrust_set):
        thrust = mass * tangential + drag
    else:
        # Climb or idle thrust: the speed is the flight-path angle's to hold (the energy law).
        thrust = thrust_set
        tangential = (thrust - drag) / mass
    fuel_flow = fuel_flow_at(thrust, mach, y[L.ALTITUDE], p)
    return tangential, lift_per_mass, bank, lift, cl, cd, drag, thrust, fuel_flow


@njit(cache=True, error_model='numpy', inline='always')
def _fixed_controls(y, p, q, mach):
    # CONTROLS_FIXED: the specific forces of p (open loop, tests); no thrust, no fuel flow.
    tangential = p[L.P_FIXED_TANGENTIAL]
    lift_per_mass = p[L.P_FIXED_LIFT]
    bank = p[L.P_FIXED_BANK]
    lift, cl, cd, drag = _lift_and_drag(y[L.MASS], lift_per_mass, q, mach, p)
    return tangential, lift_per_mass, bank, lift, cl, cd, drag, math.nan, 0.0


@njit(cache=True, error_model='numpy', inline='always')
def _history_controls(y, p, tables, q, mach):
    # CONTROLS_HISTORY: thrust, lift coefficient and bank of the control history at y[TIME].
    mass = y[L.MASS]
    thrust, history_cl, bank = history_at(p, tables[L.PLAN], y[L.TIME])
    lift_per_mass = q * p[L.P_AREA] * history_cl / mass
    lift, cl, cd, drag = _lift_and_drag(mass, lift_per_mass, q, mach, p)
    tangential = (thrust - drag) / mass
    fuel_flow = fuel_flow_at(thrust, mach, y[L.ALTITUDE], p)
    return tangential, lift_per_mass, bank, lift, cl, cd, drag, thrust, fuel_flow


@njit(cache=True, error_model='numpy', inline='always')
def _state_rates(y, p, tables, dydt):
    # What evaluate and derivative share: dydt, and what the aux outputs need of it.
    speed, gamma, course = y[L.SPEED], y[L.GAMMA], y[L.COURSE]
    cg, sg = math.cos(gamma), math.sin(gamma)
    cc, sc = math.cos(course), math.sin(course)
    air = air_and_rates_at(y, p, tables)
    _, _, density, sound_speed, wind_e, wind_n, _, _, _ = air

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

    path = path_geometry(y, p, tables)
    gravity = model_accelerations(y, p)

    controls = int(p[L.P_CONTROLS])
    q = dynamic_pressure_pa(density, airspeed)
    mach = airspeed / sound_speed
    if controls == L.CONTROLS_GUIDANCE:
        forces = _guidance_controls(
            y, p, tables, cg, cc, sc, air, path, gravity,
            (t_e, t_n, t_u, n_e, n_n, n_u, l_e, l_n, l_u),
            (a_e, a_n, a_u, an_e, an_n, an_u, ar_e, ar_n, ar_u), q, mach)
    elif controls == L.CONTROLS_FIXED:
        forces = _fixed_controls(y, p, q, mach)
    else:
        forces = _history_controls(y, p, tables, q, mach)
    tangential, lift_per_mass, bank, lift, cl, cd, drag, thrust, fuel_flow = forces

    # Force actually produced, back in the ground-velocity frame.
    cb, sb = math.cos(bank), math.sin(bank)
    fe = tangential * a_e + lift_per_mass * (cb * an_e + sb * ar_e)
    fn = tangential * a_n + lift_per_mass * (cb * an_n + sb * ar_n)
    fu = tangential * a_u + lift_per_mass * (cb * an_u + sb * ar_u)
    f_t = fe * t_e + fn * t_n + fu * t_u
    f_n = fe * n_e + fn * n_n + fu * n_u
    f_l = fe * l_e + fn * l_n + fu * l_u
    state_derivative(y, p, f_t, f_n, f_l, fuel_flow, dydt, gravity)
    return (air, path, airspeed, mach, a_e, a_n, bank, cl, cd, thrust, fuel_flow, lift, drag)


@njit(cache=True, error_model='numpy')
def derivative(y, p, tables, dydt):
    """
    Fill dydt, the state derivative, alone: the integrators' right-hand side.

    The same arithmetic as :func:`evaluate` (dydt is identical to the last bit) without the
    outputs only the published samples need (the trim, the thrust available, the heading,
    the route left).
    """
    _state_rates(y, p, tables, dydt)


@njit(cache=True, error_model='numpy')
def evaluate(y, p, tables, dydt, aux):
    """
    Guidance, aerodynamics, propulsion and equations of motion at one state.

    Fills dydt (the state derivative) and aux (the controls and coefficients, see layout).
    """
    (air, path, airspeed, mach, a_e, a_n, bank, cl, cd, thrust, fuel_flow, lift,
     drag) = _state_rates(y, p, tables, dydt)
    temperature, pressure, density, _, wind_e, wind_n, _, _, _ = air
    cross, along, _, _ = path
    speed, sg, altitude = y[L.SPEED], math.sin(y[L.GAMMA]), y[L.ALTITUDE]
    alpha, elevator = trim_at(cl, mach, p)
    aux[L.AUX_AIRSPEED] = airspeed
    aux[L.AUX_MACH] = mach
    aux[L.AUX_HEADING] = math.atan2(a_e, a_n) % (2.0 * math.pi)
    aux[L.AUX_BANK] = bank
    aux[L.AUX_ALPHA] = alpha
    aux[L.AUX_ELEVATOR] = elevator
    aux[L.AUX_CL] = cl
    aux[L.AUX_CD] = cd
    aux[L.AUX_THRUST] = thrust
    if y[L.PHASE] == L.PHASE_CLIMB:
        # The climb's thrust available is the maximum climb thrust at its climb rate.
        aux[L.AUX_THRUST_AVAILABLE] = climb_thrust_at(pressure, density, mach, altitude,
                                                      speed * sg, p)
    else:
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
