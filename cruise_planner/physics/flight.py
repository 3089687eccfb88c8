# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The complete flight of one model: climb, cruise and descent flown, the top of descent placed.

The kernel flies the phases (``guidance``: climb thrust or idle, the speed schedule, the
energy equation; ``route_events``: the phase changes at the top of climb and of descent);
this module packs what they read (:func:`pack_profile`), starts the flight 1,500 ft above
the departure at the low-speed CAS on the climb's own flight-path angle
(:func:`complete_initial_state`) and places the top of descent (:func:`fly_complete`).

The top of descent is found by shooting on the descent's end: the first guess is the idle
descent's estimated distance (``descent_estimate``: the energy equation without the loops),
or a previous flight's top of descent moved by the estimate's change with the mass (a mass
iteration's flights: :func:`predicted_top_of_descent_m`), then the second moves it by the altitude
error at the destination divided by the descent's gradient there (Newton's step: moving
the top of descent earlier by d lowers the whole descent's end by about d tan(gamma)), and
the later ones by the secant of the last two shots, kept within the bracket of the shots that
ended high and low. Each shot is flown again only from the
last sample before the earlier of the two tops of descent, so the climb and cruise are
flown once. The flight ends over the destination (the arrival event) at the final altitude
within ``FINAL_ALTITUDE_TOLERANCE_M``, and the along-track miss of the descent's end (that
error over the gradient, reported in the profile) within ``MAX_END_MISS_M``.
"""

from dataclasses import dataclass
import math
from typing import Callable, List, Optional, Tuple

from cruise_planner.physics import layout as L
from cruise_planner.physics.air import air_at
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.atmosphere import geometric_altitude_m
from cruise_planner.physics.cost_index_speeds import cost_index_schedule
from cruise_planner.physics.descent_estimate import descent_distance_m
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.flight_results import FlightProfile
from cruise_planner.physics.flight_results import ProfilePoint
from cruise_planner.physics.guidance import evaluate
from cruise_planner.physics.integrate import INTEGRATORS
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.settings import PlannerSettings
from cruise_planner.physics.speed_schedule import true_airspeed_of_cas_mps
from cruise_planner.physics.units import FOOT_M
from cruise_planner.physics.units import KNOT_MPS
import numpy as np

#: A complete flight begins and ends 1,500 ft above its airports (the fuel policy's points).
AIRPORT_HEIGHT_M = 1500.0 * FOOT_M
#: The speed limit below FL100 (ICAO Annex 11, airspace classes C-G; FAA 14 CFR 91.117).
LOW_SPEED_CAS_MPS = 250.0 * KNOT_MPS
LOW_SPEED_ALTITUDE_M = float(geometric_altitude_m(10000.0 * FOOT_M))
#: The climb ends this far below its level (the cruise's hold captures the rest), m.
LEVEL_OFF_MARGIN_M = 15.0
#: Time constant of the climb's capture of its level, s.
CAPTURE_TAU_S = 20.0
#: Largest flight-path angle the climb and descent laws command, rad.
PHASE_GAMMA_LIMIT_RAD = math.radians(15.0)
#: The least climb rate at climb thrust a level must leave (m/s): 300 ft/min.
MIN_CLIMB_RATE_MPS = 300.0 * FOOT_M / 60.0
#: The descent's end: within this of the final altitude over the destination (m), and the
#: point where it reaches that altitude within this of the destination along-track (m).
FINAL_ALTITUDE_TOLERANCE_M = 15.0
MAX_END_MISS_M = 200.0
MAX_SHOTS = 8
#: A mass iteration's first flight (a guessed mass, flown only to move the mass) keeps its
#: first shot when the shot misses by at most this along-track (m): its fuel corrected for
#: the miss (:func:`miss_fuel_kg`) is then within about 1 kg of the placed flight's.
FIRST_FLIGHT_MAX_MISS_M = 5000.0
TOP_OF_DESCENT_RECORD = L.TOP_OF_DESCENT_RECORD


@dataclass
class CompleteFlight:
    """A complete flight as flown: the integration's output and where its top of descent is."""

    times_s: np.ndarray
    states: np.ndarray
    params: np.ndarray
    tables: L.KernelTables
    steps: int
    shots: int
    top_of_descent_to_go_m: float
    final_altitude_m: float
    descent_rate: Optional[float] = None
    #: False for a first shot kept unplaced (``accept_miss_m``): its top of descent is then
    #: the next shot's (Newton's), and ``miss_fuel_kg`` the fuel a placed descent would
    #: have burned more.
    placed: bool = True
    miss_fuel_kg: float = 0.0


def schedule(request: RouteRequest, aircraft: Aircraft) -> Tuple[float, float, float, float]:
    """
    Return the (climb CAS, climb Mach, descent Mach, descent CAS) flown: m/s and Mach.

    The request's overrides, else the type's schedule, or with a cost index its speeds
    (``cost_index_speeds``).
    """
    data, whole = aircraft.whole_flight, request.whole_flight
    if data is None:
        raise Infeasible('flight_profile', f'aircraft {aircraft.name} has no climb and descent '
                         'data')
    speeds = (data.climb_cas_mps, data.climb_mach, data.descent_mach, data.descent_cas_mps)
    if request.cost_index_kg_per_min is not None:
        speeds = cost_index_schedule(data, aircraft.maximum_operating_mach,
                                     request.cost_index_kg_per_min)
    return (whole.climb_cas_mps or speeds[0], whole.climb_mach or speeds[1],
            whole.descent_mach or speeds[2], whole.descent_cas_mps or speeds[3])


def pack_profile(params: np.ndarray, tables: L.KernelTables, request: RouteRequest,
                 aircraft: Aircraft) -> L.KernelTables:
    """
    Write the flight-profile block of ``params`` for a complete flight; return its tables.

    The returned plan table is the given one with the phase records (NaN) appended.
    """
    climb_cas, climb_mach, descent_mach, descent_cas = schedule(request, aircraft)
    params[L.P_PROFILE] = L.PROFILE_COMPLETE
    params[L.P_CLIMB_CAS] = climb_cas
    params[L.P_CLIMB_MACH] = climb_mach
    params[L.P_DESCENT_MACH] = descent_mach
    params[L.P_DESCENT_CAS] = descent_cas
    params[L.P_LOW_SPEED_CAS] = min(LOW_SPEED_CAS_MPS, climb_cas)
    params[L.P_LOW_SPEED_ALTITUDE] = LOW_SPEED_ALTITUDE_M
    params[L.P_TOP_OF_CLIMB_ALTITUDE] = request.cruise_altitude_m
    params[L.P_LEVEL_OFF_MARGIN] = LEVEL_OFF_MARGIN_M
    params[L.P_TAU_CAPTURE] = CAPTURE_TAU_S
    params[L.P_PHASE_GAMMA_LIMIT] = PHASE_GAMMA_LIMIT_RAD
    plan_table = tables[L.PLAN]
    params[L.P_PHASE_RECORD_OFFSET] = plan_table.size
    records = np.full(L.PHASE_RECORD_ROWS * L.PHASE_RECORD_ROW, math.nan)
    return np.concatenate([plan_table, records]), tables[L.FIELD]


def complete_initial_state(request: RouteRequest, params: np.ndarray,
                           tables: L.KernelTables) -> np.ndarray:
    """
    Return the state 1,500 ft above the departure, climbing at the low-speed CAS.

    The course is the route's, the airspeed the low-speed CAS's TAS in the air there, and the
    flight-path angle the climb law's own (two evaluations of the law, so the climb starts
    steady rather than from level flight).
    """
    course = params[L.P_INITIAL_COURSE]
    y = np.zeros(L.STATE_SIZE)
    y[L.COURSE] = course
    y[L.LONGITUDE] = math.radians(request.origin_longitude_deg)
    y[L.LATITUDE] = math.radians(request.origin_latitude_deg)
    y[L.ALTITUDE] = request.whole_flight.origin_elevation_m + AIRPORT_HEIGHT_M
    y[L.MASS] = request.mass_kg
    y[L.PHASE] = L.PHASE_CLIMB
    _, pressure, _, sound_speed, wind_e, wind_n = air_at(y, params, tables)
    airspeed = true_airspeed_of_cas_mps(params[L.P_LOW_SPEED_CAS], pressure, sound_speed)
    wind_along = wind_e * math.sin(course) + wind_n * math.cos(course)
    wind_cross = wind_e * math.cos(course) - wind_n * math.sin(course)
    y[L.SPEED] = wind_along + math.sqrt(airspeed ** 2 - wind_cross ** 2)
    dydt, aux = np.empty(L.STATE_SIZE), np.empty(L.AUX_SIZE)
    for _ in range(2):
        evaluate(y, params, tables, dydt, aux)
        # The guidance asks dgamma/dt = (gamma_cmd - gamma) / tau: gamma_cmd from it.
        y[L.GAMMA] += dydt[L.GAMMA] * params[L.P_TAU_GAMMA]
    return y


def climb_rate_available_mps(params: np.ndarray, tables: L.KernelTables, state: np.ndarray,
                             altitude_m: float, mass_kg: float) -> float:
    """
    Return the climb rate (m/s) the climb thrust gives at an altitude and mass (energy law).

    The climb law at the state's speed, level at ``altitude_m``, without the capture of a
    level (the 300 ft/min a level must leave is measured here); 0 where it cannot climb.
    """
    p = params.copy()
    p[L.P_TOP_OF_CLIMB_ALTITUDE] = math.inf
    y = state.copy()
    y[L.ALTITUDE], y[L.MASS], y[L.GAMMA], y[L.PHASE] = altitude_m, mass_kg, 0.0, L.PHASE_CLIMB
    dydt, aux = np.empty(L.STATE_SIZE), np.empty(L.AUX_SIZE)
    evaluate(y, p, tables, dydt, aux)
    gamma_cmd = dydt[L.GAMMA] * p[L.P_TAU_GAMMA]
    return float(y[L.SPEED] * math.sin(gamma_cmd))


def first_top_of_descent_m(request: RouteRequest, params: np.ndarray,
                           mass_at_top_kg: Optional[float] = None) -> float:
    """
    Return the first guess of the route left at the top of descent (m).

    The idle descent's estimated distance (``descent_estimate``) from the first level, at
    ``mass_at_top_kg`` (None: the start mass less 5 % per 1,000 km of the route, a rough
    trip fuel), at most half the route.
    """
    if mass_at_top_kg is None:
        mass_at_top_kg = request.mass_kg * (1.0 - 0.05 * params[L.P_ROUTE_TOTAL_M] / 1.0e6)
    final_m = request.whole_flight.destination_elevation_m + AIRPORT_HEIGHT_M
    guess = descent_distance_m(params, mass_at_top_kg, request.cruise_altitude_m, final_m, 0.0)
    return min(guess, 0.5 * params[L.P_ROUTE_TOTAL_M])


def predicted_top_of_descent_m(previous: 'CompleteFlight', request: RouteRequest) -> float:
    """
    Return the top of descent of a flight like ``previous`` but starting at another mass.

    The previous top of descent moved by the estimated descent's change with the mass at the
    top (about 1.8 km per tonne for an A320): the mass iteration's flights differ in mass only.
    """
    record = _record(previous, TOP_OF_DESCENT_RECORD)
    before = float(record[L.RECORD_MASS])
    after = before + request.mass_kg - float(previous.states[0, L.MASS])
    final_m = previous.final_altitude_m
    top_m = float(record[L.RECORD_ALTITUDE])
    params = previous.params
    return previous.top_of_descent_to_go_m + (
        descent_distance_m(params, after, top_m, final_m, 0.0)
        - descent_distance_m(params, before, top_m, final_m, 0.0))


Integrate = Callable[[np.ndarray, float], Tuple[np.ndarray, np.ndarray, int]]


def fly_complete(request: RouteRequest, params: np.ndarray, tables: L.KernelTables,
                 settings: PlannerSettings, max_time_s: float,
                 top_of_descent_to_go_m: Optional[float] = None,
                 progress: Optional[Callable[[float, np.ndarray], bool]] = None,
                 descent_rate: Optional[float] = None,
                 accept_miss_m: float = 0.0) -> CompleteFlight:
    """
    Fly a packed complete flight (:func:`pack_profile`) and place its top of descent.

    ``top_of_descent_to_go_m`` is the first guess (None: :func:`first_top_of_descent_m`; a
    mass iteration passes the last flight's, and ``descent_rate``, how the end's altitude
    changed with the top of descent there, for the first step). ``progress`` hears the first
    flight only. ``accept_miss_m`` > 0 keeps a first shot that misses by at most that much,
    unplaced (``CompleteFlight.placed``), with its fuel correction.
    Raises Infeasible (``destination``) when the shots do not converge.
    """
    method = INTEGRATORS[request.integrator]
    final_m = request.whole_flight.destination_elevation_m + AIRPORT_HEIGHT_M
    total_m = params[L.P_ROUTE_TOTAL_M]
    to_go = (first_top_of_descent_m(request, params) if top_of_descent_to_go_m is None
             else top_of_descent_to_go_m)
    params[L.P_TOP_OF_DESCENT_TO_GO] = to_go
    plan_table = tables[L.PLAN]
    pristine = plan_table.copy()
    y0 = complete_initial_state(request, params, tables)
    times, states, steps = method(y0, params, tables, request.sample_interval_s, max_time_s,
                                  settings, progress)
    shots: List[Tuple[float, float]] = []
    for shot in range(1, MAX_SHOTS + 1):
        error_m = states[-1, L.ALTITUDE] - final_m
        slope = _descent_gradient(states, plan_table, params)
        if abs(error_m) <= FINAL_ALTITUDE_TOLERANCE_M and abs(error_m) / slope <= MAX_END_MISS_M:
            return CompleteFlight(times, states, params, tables, steps, shot, to_go, final_m,
                                  _measured_rate(shots + [(to_go, error_m)]) or descent_rate)
        shots.append((to_go, error_m))
        earlier = to_go
        to_go = min(max(_next_top_of_descent(shots, descent_rate or slope), 1000.0),
                    total_m - 1000.0)
        record = int(params[L.P_PHASE_RECORD_OFFSET]) + TOP_OF_DESCENT_RECORD * L.PHASE_RECORD_ROW
        if shot == 1 and abs(to_go - earlier) <= accept_miss_m and math.isfinite(
                plan_table[record + L.RECORD_TIME]):
            return CompleteFlight(times, states, params, tables, steps, shot, to_go, final_m,
                                  descent_rate, placed=False, miss_fuel_kg=miss_fuel_kg(
                                      times, states, plan_table, params, to_go - earlier))
        start = _restart_row(states, total_m, max(earlier, to_go))
        _forget_after(plan_table, pristine, params, times[start])
        params[L.P_TOP_OF_DESCENT_TO_GO] = to_go
        more_times, more_states, more_steps = method(
            states[start], params, tables, request.sample_interval_s,
            max_time_s - times[start], settings, None)
        times = np.concatenate([times[:start], more_times + times[start]])
        states = np.concatenate([states[:start], more_states])
        steps += more_steps
    raise Infeasible('destination', f'the top of descent was not placed in {MAX_SHOTS} shots: '
                     f'the descent ends {states[-1, L.ALTITUDE] - final_m:.0f} m from the '
                     f'final altitude {final_m:.0f} m over the destination')


def miss_fuel_kg(times: np.ndarray, states: np.ndarray, plan_table: np.ndarray,
                 params: np.ndarray, earlier_m: float) -> float:
    """
    Return the fuel (kg) a descent placed ``earlier_m`` earlier would burn more than this one.

    The placed flight flies ``earlier_m`` less at the level before the top of descent and
    ``earlier_m`` more of descent where this one ends (more level flight at the end when
    negative): the difference of the fuel per metre there and at the end, times the shift.
    Measured (Zagreb-London, -Lisbon; A320, B744, A359, E190, B747; shifts to 4 km): within
    1 kg of the placed flight's fuel (corrections up to 30 kg).
    """
    record = int(params[L.P_PHASE_RECORD_OFFSET]) + L.TOP_OF_DESCENT_RECORD * L.PHASE_RECORD_ROW
    row = max(int(np.searchsorted(times, plan_table[record + L.RECORD_TIME])) - 1, 2)

    def per_metre(first: int, last: int) -> float:
        flown_m = states[last, L.DISTANCE] - states[first, L.DISTANCE]
        return float((states[first, L.MASS] - states[last, L.MASS]) / flown_m)
    return earlier_m * (per_metre(-2, -1) - per_metre(row - 2, row))


def _measured_rate(shots):
    # d(end altitude error)/d(route left at the top of descent) of the last two shots.
    if len(shots) < 2 or shots[-1][0] == shots[-2][0]:
        return None
    rate = (shots[-2][1] - shots[-1][1]) / (shots[-1][0] - shots[-2][0])
    return rate if rate > 0.0 else None


def _next_top_of_descent(shots, slope):
    # The next shot: Newton's step with the descent's gradient at its end after the first
    # shot, then the secant of the last two (the end's altitude falls as the top of descent
    # moves earlier), kept inside the bracket of the shots that ended high and low (bisected
    # where the secant leaves it).
    to_go, error_m = shots[-1]
    guess = to_go + error_m / slope
    if len(shots) > 1:
        (before, error_before) = shots[-2]
        rate = (error_before - error_m) / (to_go - before) if to_go != before else 0.0
        if rate > 0.0:
            guess = to_go + error_m / rate
    high = [shot for shot, error in shots if error > 0.0]
    low = [shot for shot, error in shots if error < 0.0]
    if high and low:
        nearest_high, nearest_low = max(high), min(low)
        bottom, top = sorted((nearest_high, nearest_low))
        if not bottom < guess < top:
            guess = 0.5 * (nearest_high + nearest_low)
    return guess


def _descent_gradient(states, plan_table, params):
    # tan(gamma) of the descent at its end; the mean gradient since the top of descent where
    # the end is flat (the deceleration at FL100 flown level), at least 1 %.
    local = math.tan(-states[-1, L.GAMMA])
    record = int(params[L.P_PHASE_RECORD_OFFSET]) + L.TOP_OF_DESCENT_RECORD * L.PHASE_RECORD_ROW
    top_m = plan_table[record + L.RECORD_ALTITUDE]
    flown_m = states[-1, L.DISTANCE] - plan_table[record + L.RECORD_DISTANCE]
    mean = (top_m - states[-1, L.ALTITUDE]) / flown_m if flown_m > 0.0 else 0.0
    return max(local, 0.5 * mean, 0.01) if math.isfinite(mean) else max(local, 0.01)


def _restart_row(states, total_m, to_go_m):
    # The last sample before the phases change there: not yet descending, and its route left
    # (estimated from the distance flown, which runs ahead of the along-track) above to_go_m
    # by a margin of a sample's flight.
    margin_m = 2000.0 + 2.0 * float(np.max(np.diff(states[:, L.DISTANCE]), initial=0.0))
    before = (states[:, L.PHASE] != L.PHASE_DESCENT) & (
        total_m - states[:, L.DISTANCE] > to_go_m + margin_m)
    rows = np.nonzero(before)[0]
    return int(rows[-1]) if rows.size else 0


def _forget_after(plan_table, pristine, params, time_s):
    # Clear what the integrators recorded after time_s (the phase records, the passages):
    # the flight from there is flown again.
    offset = int(params[L.P_PHASE_RECORD_OFFSET])
    for row in range(L.PHASE_RECORD_ROWS):
        base = offset + row * L.PHASE_RECORD_ROW
        if not plan_table[base + L.RECORD_TIME] <= time_s:
            plan_table[base:base + L.PHASE_RECORD_ROW] = math.nan
    legs = int(params[L.P_LEG_COUNT])
    start = int(params[L.P_LEG_TABLE_OFFSET])
    for leg in range(legs):
        base = start + leg * L.LEG_ROW
        if not plan_table[base + L.LEG_PASSED_TIME] <= time_s:
            plan_table[base + L.LEG_PASSED_TIME:base + L.LEG_PASSED_M + 1] = \
                pristine[base + L.LEG_PASSED_TIME:base + L.LEG_PASSED_M + 1]


def _record(flight: CompleteFlight, row: int) -> np.ndarray:
    base = int(flight.params[L.P_PHASE_RECORD_OFFSET]) + row * L.PHASE_RECORD_ROW
    return flight.tables[L.PLAN][base:base + L.PHASE_RECORD_ROW]


def flight_profile(flight: CompleteFlight, request: RouteRequest, aircraft: Aircraft,
                   model: str, holding_speed_mps: float) -> FlightProfile:
    """
    Return the FlightProfile of a complete flight; Infeasible for a level it cannot reach.

    A first level whose climb thrust leaves less than 300 ft/min at the top of climb (or that
    the climb never reaches before its descent must begin, climbing at less than that) is
    Infeasible naming ``cruise_altitude_m`` and the level.
    """
    states, params, tables = flight.states, flight.params, flight.tables
    start_mass = states[0, L.MASS]
    climb = _record(flight, L.TOP_OF_CLIMB_RECORD)
    descent = _record(flight, L.TOP_OF_DESCENT_RECORD)
    level_m = request.cruise_altitude_m
    reached = bool(np.isfinite(climb[L.RECORD_TIME]))
    if reached:
        row = int(np.searchsorted(flight.times_s, climb[L.RECORD_TIME])) - 1
        rate = climb_rate_available_mps(params, tables, states[max(row, 0)], level_m,
                                        climb[L.RECORD_MASS])
    else:
        highest = int(np.argmax(states[:, L.ALTITUDE]))
        rate = float(states[highest, L.SPEED] * math.sin(states[max(highest - 1, 0), L.GAMMA]))
        climb = descent
    if rate < MIN_CLIMB_RATE_MPS:
        where = (f'at the top of climb ({climb[L.RECORD_MASS]:.0f} kg)' if reached else
                 f'at {np.max(states[:, L.ALTITUDE]):.0f} m, below the level, where the descent '
                 'had to begin')
        raise Infeasible('cruise_altitude_m', f'{model}: FL{round(level_m / FOOT_M / 100):03d} '
                         f'({level_m:g} m) is out of reach: the climb thrust leaves '
                         f'{rate / FOOT_M * 60.0:.0f} ft/min {where}, less than 300 ft/min')
    climb_cas, climb_mach, descent_mach, descent_cas = schedule(request, aircraft)
    error_m = float(states[-1, L.ALTITUDE] - flight.final_altitude_m)
    slope = max(math.tan(-states[-1, L.GAMMA]), 1e-3)
    end_mass = states[-1, L.MASS]

    def point(record: np.ndarray) -> ProfilePoint:
        return ProfilePoint(distance_m=float(record[L.RECORD_DISTANCE]),
                            time_s=float(record[L.RECORD_TIME]),
                            altitude_m=float(record[L.RECORD_ALTITUDE]),
                            fuel_kg=float(start_mass - record[L.RECORD_MASS]))
    return FlightProfile(
        top_of_climb=point(climb), top_of_descent=point(descent),
        climb_fuel_kg=float(start_mass - climb[L.RECORD_MASS]),
        cruise_fuel_kg=float(climb[L.RECORD_MASS] - descent[L.RECORD_MASS]),
        descent_fuel_kg=float(descent[L.RECORD_MASS] - end_mass),
        holding_speed_mps=holding_speed_mps, climb_cas_mps=climb_cas, climb_mach=climb_mach,
        descent_mach=descent_mach, descent_cas_mps=descent_cas,
        speed_source=aircraft.whole_flight.speed_source if aircraft.whole_flight else '',
        final_altitude_m=flight.final_altitude_m, final_altitude_error_m=error_m,
        descent_end_miss_m=-error_m / slope, shots=flight.shots, level_reached=reached)
