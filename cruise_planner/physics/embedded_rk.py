# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The compiled embedded Runge-Kutta integrator ``dp54``: Dormand-Prince 5(4) with step control.

Why this pair: a cruise is a smooth, mildly damped ODE (the guidance's loops are first order
in 30-120 s) whose published figures need about nine digits (1e-4 s of flight time in 15,000
km is 2.5 cm along the track). The Dormand-Prince pair is FSAL (six new evaluations per step),
its error estimate comes free, and it has a free continuous extension of order 4 (Hairer,
Norsett and Wanner, "Solving ODEs I", II.6, DOPRI5's dense output), which gives the published
samples and locates the events. DOP853 (scipy's, the ``adaptive`` reference) takes about as
many evaluations per plan on the sphere models (measured: Zagreb-London, rotating sphere, at
the same accuracy, 37-50 steps of 12 stages against dp54's 116 of 6).

What limits the step: in the flat model nothing but the loops' stability (steps of 4-6 min,
12-14 steps for Zagreb-London); on the sphere and the ellipsoid the coordinates. The state
holds latitude and longitude, in which a great circle is curved: an RK stage, a straight
combination of the slopes, lies off the path by about (V h)^2 / 2R (50 m in 100 s), which the
cross-track loop (60 km capture length) answers with a course change; the local error in the
course and hence in the position then grows as h^6 with a scale set by the loops (60 s), not
by the path (R / V = 7 h), and the step settles at 40-60 s. The integration is then not much
cheaper than RK4's 30 s steps there (see docs/integrators.md for the figures).

Error estimate: the difference of the 5th- and the embedded 4th-order solutions, weighed per
state by ``tolerance * EMBEDDED_ATOL[i]`` (``PlannerSettings.embedded_tolerance``, default 1)
in the RMS norm over the continuous states (the leg and the phase are constant between
events); the step is accepted when the norm is at most 1 (local extrapolation: the 5th-order
solution is kept) and the next step is chosen by DOPRI5's PI controller (exponents 0.17 and
0.04). Absolute tolerances only: the reported figures' accuracy is absolute (metres, seconds,
kilograms), and a relative one on latitude and longitude would depend on where on Earth the
flight is. What the tolerances control is what the plan reports: the position (latitude and
longitude to 3e-10 rad, 2 mm, per step; the altitude and the flat model's east and north), the
distance flown and the mass (1 cm, 10 g), the time; the speed, flight-path angle and course
(1e-5 m/s, 1e-7 rad, 1e-4 rad) only loosely, because the closed loops correct their errors
within a minute, so they do not integrate into the position (the course's error would
otherwise set the step). The global error of the reported figures then stays within the
planner's stated accuracy with a margin of about ten on every route from 500 to 15,000 km
(test_embedded_rk: the arrival within 1 m, the fuel within 1e-5, the flight time within 1e-4
s of DOP853 at rtol 1e-11; halving the tolerance moves them by less than that). Through a
weather field the right-hand side is discontinuous at the grid's cell faces (the trilinear
wind's rates), which no integrator here steps over at high order: there the flight time is
good to a few ms (the references themselves spread by 0.5 ms).

Steps are decoupled from the samples: the samples at multiples of the sample interval are the
dense output of the step that contains them (the aux and controls of a sample are evaluated at
that interpolated state afterwards, as for every integrator). Every event of
``integrate.rk4_advance`` is detected at the end of an accepted step and located in the dense
output (Illinois regula falsi on the interpolated state): the passage of a waypoint is
recorded there (not split at); a phase change of a complete flight, a fly-by arc's end, a leg
switch and the arrival end the step there: the step from its start is taken again with the
length that reaches the event (Newton on the true step's event value, its slope from the dense
output, to ``EVENT_TOLERANCE_M``, or ``ARRIVAL_TOLERANCE_M`` for the arrival), the discrete
state changes and the next step starts from there with a fresh first stage, so no
discontinuity of the path or of the controls is ever stepped over.

It runs in chunks of accepted steps so that a caller can report progress and cancel; a chunk
boundary does not change the result (the step size, the controller's memory and the first
stage carry over).
"""

import math
from typing import Callable, Optional

from cruise_planner.physics import layout as L
from cruise_planner.physics.errors import Canceled
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.guidance import derivative
from cruise_planner.physics.integrate import ARRIVAL_TOLERANCE_M
from cruise_planner.physics.integrate import EVENT_ARC_END
from cruise_planner.physics.integrate import EVENT_ARRIVAL
from cruise_planner.physics.integrate import EVENT_PASSAGE
from cruise_planner.physics.integrate import EVENT_PHASE_CHANGE
from cruise_planner.physics.integrate import EVENT_SWITCH
from cruise_planner.physics.integrate import EVENT_TOLERANCE_M
from cruise_planner.physics.integrate import event_value
from cruise_planner.physics.integrate import route_event_crossed
from cruise_planner.physics.legs import on_arc
from cruise_planner.physics.route_events import change_phase
from cruise_planner.physics.route_events import passage_pending
from cruise_planner.physics.route_events import passage_rate_m
from cruise_planner.physics.route_events import record_passage
from cruise_planner.physics.route_events import switch_leg
from numba import njit
import numpy as np

#: Absolute tolerances of the error estimate by state (the leg and the phase are not
#: integrated): m/s, rad, rad, rad, rad, m, m, kg, m, m, s.
_ATOL_BY_STATE = {L.SPEED: 1e-5, L.GAMMA: 1e-7, L.COURSE: 1e-4, L.LONGITUDE: 3e-10,
                  L.LATITUDE: 3e-10, L.ALTITUDE: 1e-2, L.DISTANCE: 1e-2, L.MASS: 1e-2,
                  L.FLAT_EAST: 1e-3, L.FLAT_NORTH: 1e-3, L.TIME: 1e-6}
EMBEDDED_ATOL = np.array([_ATOL_BY_STATE[index] for index in range(L.DISCRETE_FIRST)])
#: Default tolerance: the multiple of EMBEDDED_ATOL (``PlannerSettings.embedded_tolerance``).
EMBEDDED_TOLERANCE = 1.0
#: Longest step (s): the events are found from the ends of a step, so a step must not span
#: an event function's return (none does within minutes).
MAX_STEP_S = 600.0
#: First step (s); the controller grows it to the stability bound within a few steps.
FIRST_STEP_S = 30.0
#: Accepted steps per chunk when a caller reports progress.
CHUNK_STEPS = 16

# Dormand-Prince 5(4) (Dormand & Prince 1980; Hairer, Norsett & Wanner table II.5.2).
_C2, _C3, _C4, _C5 = 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0
_A21 = 1.0 / 5.0
_A31, _A32 = 3.0 / 40.0, 9.0 / 40.0
_A41, _A42, _A43 = 44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0
_A51, _A52, _A53, _A54 = 19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0
_A61, _A62, _A63, _A64, _A65 = (9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0,
                                -5103.0 / 18656.0)
_B1, _B3, _B4, _B5, _B6 = (35.0 / 384.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0,
                           11.0 / 84.0)
# 5th- minus 4th-order weights: the error estimate.
_E1, _E3, _E4, _E5, _E6, _E7 = (71.0 / 57600.0, -71.0 / 16695.0, 71.0 / 1920.0,
                                -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0)
# The continuous extension of order 4 (Hairer's DOPRI5, CONTD5).
_D1, _D3, _D4, _D5, _D6, _D7 = (-12715105075.0 / 11282082432.0, 87487479700.0 / 32700410799.0,
                                -10690763975.0 / 1880347072.0,
                                701980252875.0 / 199316789632.0, -1453857185.0 / 822651844.0,
                                69997945.0 / 29380423.0)
# The PI step controller of DOPRI5: exponents, safety factor, bounds of the step ratio.
_BETA = 0.04
_ALPHA = 0.2 - 0.75 * _BETA
_SAFETY = 0.9
_GROW_MAX, _SHRINK_MAX = 10.0, 0.2

# counters[]: the integration's own time, the next step, the controller's last error, the
# right-hand-side evaluations, accepted and rejected steps, whether k[0] holds f(y), the
# index of the next sample.
C_TIME, C_STEP, C_ERROR, C_EVALUATIONS, C_ACCEPTED, C_REJECTED, C_FRESH, C_SAMPLE = range(8)
COUNTERS = 8
# Outcomes of embedded_advance.
RUNNING, ARRIVED, OUT_OF_ROOM, STEP_UNDERFLOW = 0, 1, 2, 3


@njit(cache=True, error_model='numpy')
def _stages(y, p, tables, h, k, kt, stage, out, with_last):
    # One Dormand-Prince step of h from y, whose derivative is k[0]: the stages into kt[1:6],
    # the 5th-order solution into out and, with_last, its derivative into kt[6] (FSAL).
    n = y.shape[0]
    for i in range(n):
        stage[i] = y[i] + h * _A21 * k[0, i]
    derivative(stage, p, tables, kt[1])
    for i in range(n):
        stage[i] = y[i] + h * (_A31 * k[0, i] + _A32 * kt[1, i])
    derivative(stage, p, tables, kt[2])
    for i in range(n):
        stage[i] = y[i] + h * (_A41 * k[0, i] + _A42 * kt[1, i] + _A43 * kt[2, i])
    derivative(stage, p, tables, kt[3])
    for i in range(n):
        stage[i] = y[i] + h * (_A51 * k[0, i] + _A52 * kt[1, i] + _A53 * kt[2, i]
                               + _A54 * kt[3, i])
    derivative(stage, p, tables, kt[4])
    for i in range(n):
        stage[i] = y[i] + h * (_A61 * k[0, i] + _A62 * kt[1, i] + _A63 * kt[2, i]
                               + _A64 * kt[3, i] + _A65 * kt[4, i])
    derivative(stage, p, tables, kt[5])
    for i in range(n):
        out[i] = y[i] + h * (_B1 * k[0, i] + _B3 * kt[2, i] + _B4 * kt[3, i] + _B5 * kt[4, i]
                             + _B6 * kt[5, i])
    if with_last:
        derivative(out, p, tables, kt[6])
        return 6
    return 5


@njit(cache=True, error_model='numpy')
def _error_norm(k, h, tolerance, atol):
    # The RMS of the local error estimate over the continuous states, in tolerances.
    total = 0.0
    for i in range(L.DISCRETE_FIRST):
        error = h * (_E1 * k[0, i] + _E3 * k[2, i] + _E4 * k[3, i] + _E5 * k[4, i]
                     + _E6 * k[5, i] + _E7 * k[6, i])
        total += (error / (tolerance * atol[i])) ** 2
    return math.sqrt(total / L.DISCRETE_FIRST)


@njit(cache=True, error_model='numpy')
def _dense(y, y5, k, h, theta, out):
    # The continuous extension at y's time + theta h (0 <= theta <= 1): order 4.
    back = 1.0 - theta
    for i in range(y.shape[0]):
        change = y5[i] - y[i]
        slope_gap = h * k[0, i] - change
        curve = change - h * k[6, i] - slope_gap
        fifth = h * (_D1 * k[0, i] + _D3 * k[2, i] + _D4 * k[3, i] + _D5 * k[4, i]
                     + _D6 * k[5, i] + _D7 * k[6, i])
        out[i] = y[i] + theta * (change + back * (slope_gap + theta * (curve + back * fifth)))


@njit(cache=True, error_model='numpy')
def _dense_root(kind, y, y5, k, h, f_before, f_after, p, tables, trial):
    # The zero of an event in (0, 1] of the step (theta), on the dense output: Illinois.
    lo, hi, f_lo, f_hi = 0.0, 1.0, f_before, f_after
    theta = f_lo / (f_lo - f_hi)
    side = 0
    for _ in range(60):
        _dense(y, y5, k, h, theta, trial)
        f = event_value(kind, trial, p, tables)
        if abs(f) < 0.01 * ARRIVAL_TOLERANCE_M or hi - lo < 1e-14:
            break
        if f > 0.0:
            lo, f_lo = theta, f
            if side > 0:
                f_hi *= 0.5
            side = 1
        else:
            hi, f_hi = theta, f
            if side < 0:
                f_lo *= 0.5
            side = -1
        theta = lo + (hi - lo) * f_lo / (f_lo - f_hi)
    return theta


@njit(cache=True, error_model='numpy')
def _event_step(kind, y, y5, k, h, theta, p, tables, kt, stage, trial, out):
    # Take the step from y again to the event at theta of the step (the dense output's
    # root), refined by Newton on the true step's event value; out holds the state there.
    # Returns (the step's length, the right-hand-side evaluations).
    tolerance = ARRIVAL_TOLERANCE_M if kind == EVENT_ARRIVAL else EVENT_TOLERANCE_M
    h_event = theta * h
    evaluations = 0
    for _ in range(8):
        evaluations += _stages(y, p, tables, h_event, k, kt, stage, out, False)
        f = event_value(kind, out, p, tables)
        if abs(f) < tolerance:
            break
        delta = 1e-6
        at = h_event / h
        _dense(y, y5, k, h, min(1.0, at + delta), trial)
        f_up = event_value(kind, trial, p, tables)
        _dense(y, y5, k, h, max(0.0, at - delta), trial)
        rate = (f_up - event_value(kind, trial, p, tables)) / (
            (min(1.0, at + delta) - max(0.0, at - delta)) * h)
        if rate == 0.0 or not math.isfinite(rate):
            break
        h_event -= f / rate
    return h_event, evaluations


@njit(cache=True, error_model='numpy')
def _emit(y, y5, k, h, t_s, end_s, inclusive, interval_s, counters, times, samples, written):
    # Write the samples at multiples of interval_s in (t_s, end_s] (end_s excluded unless
    # inclusive) from the step's dense output; return the new count written.
    index = counters[C_SAMPLE]
    while True:
        sample_s = index * interval_s
        if sample_s > end_s or (not inclusive and sample_s >= end_s - 1e-9):
            break
        if written >= samples.shape[0]:
            return -1
        _dense(y, y5, k, h, (sample_s - t_s) / h, samples[written])
        times[written] = sample_s
        written += 1
        index += 1
    counters[C_SAMPLE] = index
    return written


@njit(cache=True, nogil=True, error_model='numpy')
def embedded_advance(y, p, tables, tolerance, atol, interval_s, max_steps, k, counters, times,
                     samples):
    """
    Advance y (in place) by up to max_steps accepted steps, writing the samples they contain.

    ``k`` (7 x STATE_SIZE) and ``counters`` (``COUNTERS``) carry the step, the controller and
    the first stage from one call to the next. Returns (outcome, written): ``ARRIVED`` (the
    arrival state is the last sample written, its time the last of times), ``RUNNING`` (the
    chunk's steps are done), ``OUT_OF_ROOM`` (more samples than the buffer holds) or
    ``STEP_UNDERFLOW`` (the step control failed: a non-finite state).
    """
    n = L.STATE_SIZE
    kt = np.empty((7, n))
    y5 = np.empty(n)
    stage = np.empty(n)
    trial = np.empty(n)
    event_state = np.empty(n)
    last_leg = max(0.0, p[L.P_LEG_COUNT] - 1.0)
    complete = p[L.P_PROFILE] == L.PROFILE_COMPLETE
    written = 0
    accepted = 0
    t_s, h = counters[C_TIME], counters[C_STEP]
    if counters[C_FRESH] == 0.0:
        derivative(y, p, tables, k[0])
        counters[C_EVALUATIONS] += 1
        counters[C_FRESH] = 1.0
    rejected_last = False
    while accepted < max_steps:
        h = min(h, MAX_STEP_S)
        counters[C_EVALUATIONS] += _stages(y, p, tables, h, k, k, stage, y5, True)
        error = _error_norm(k, h, tolerance, atol)
        if not error <= 1.0:
            counters[C_REJECTED] += 1
            shrink = _SHRINK_MAX if not math.isfinite(error) else max(
                _SHRINK_MAX, _SAFETY * error ** -0.2)
            h *= shrink
            rejected_last = True
            if h < 1e-6:
                counters[C_TIME], counters[C_STEP] = t_s, h
                return STEP_UNDERFLOW, written
            continue
        accepted += 1
        counters[C_ACCEPTED] += 1
        factor = min(_GROW_MAX, max(_SHRINK_MAX, _SAFETY * error ** -_ALPHA
                                    * counters[C_ERROR] ** _BETA)) if error > 0.0 else _GROW_MAX
        h_next = h * factor
        if rejected_last:
            h_next = min(h_next, h)
        rejected_last = False
        counters[C_ERROR] = max(error, 1e-4)

        # The events in this step, the first that ends it (theta, its kind), as rk4_advance.
        split, split_theta = -1, 2.0
        if complete:
            before = event_value(EVENT_PHASE_CHANGE, y, p, tables)
            after = event_value(EVENT_PHASE_CHANGE, y5, p, tables)
            if after <= 0.0 < before:
                theta = _dense_root(EVENT_PHASE_CHANGE, y, y5, k, h, before, after, p,
                                    tables, trial)
                if not route_event_crossed(trial, p, tables, last_leg):
                    split, split_theta = EVENT_PHASE_CHANGE, theta
        if split < 0 and last_leg > 0.0 and on_arc(y5):
            after = event_value(EVENT_ARC_END, y5, p, tables)
            before = event_value(EVENT_ARC_END, y, p, tables)
            if after <= 0.0 and before > -1.0:
                split = EVENT_ARC_END
        if split < 0 and math.floor(y[L.LEG]) < last_leg:
            after = event_value(EVENT_SWITCH, y5, p, tables)
            if after <= 0.0:
                before = event_value(EVENT_SWITCH, y, p, tables)
                split = EVENT_SWITCH
        if split < 0:
            after = event_value(EVENT_ARRIVAL, y5, p, tables)
            if after <= 0.0:
                before = event_value(EVENT_ARRIVAL, y, p, tables)
                split = EVENT_ARRIVAL
        if split >= 0 and split != EVENT_PHASE_CHANGE:
            split_theta = _dense_root(split, y, y5, k, h, before, after, p, tables, trial)

        if last_leg > 0.0 and passage_pending(y, p, tables):
            # The closest approach to the leg's start point: recorded, not split at (a
            # passage after the step's split point is found by a later step).
            rate_after = passage_rate_m(y5, p, tables)
            if rate_after >= 0.0:
                theta = _dense_root(EVENT_PASSAGE, y, y5, k, h,
                                    event_value(EVENT_PASSAGE, y, p, tables), -rate_after, p,
                                    tables, trial)
                if theta <= split_theta:
                    record_passage(trial, p, tables)

        if split < 0:
            written = _emit(y, y5, k, h, t_s, t_s + h, True, interval_s, counters, times,
                            samples, written)
            if written < 0:
                return OUT_OF_ROOM, 0
            t_s += h
            y[:] = y5
            k[0, :] = k[6]
            h = h_next
            continue
        h_event, evaluations = _event_step(split, y, y5, k, h, split_theta, p, tables, kt,
                                           stage, trial, event_state)
        counters[C_EVALUATIONS] += evaluations
        arrival = split == EVENT_ARRIVAL
        written = _emit(y, y5, k, h, t_s, t_s + h_event, not arrival, interval_s, counters,
                        times, samples, written)
        if written < 0 or (arrival and written >= samples.shape[0]):
            return OUT_OF_ROOM, 0
        t_s += h_event
        y[:] = event_state
        if arrival:
            samples[written, :] = y
            times[written] = t_s
            counters[C_TIME] = t_s
            return ARRIVED, written + 1
        if split == EVENT_PHASE_CHANGE:
            change_phase(y, p, tables)
        elif split == EVENT_ARC_END:
            y[L.LEG] = math.floor(y[L.LEG])
        else:
            switch_leg(y, p, tables)
        # The right-hand side changes at the event: a fresh first stage, and a step no longer
        # than the controller's.
        derivative(y, p, tables, k[0])
        counters[C_EVALUATIONS] += 1
        h = max(h_next, 1e-3)
    counters[C_TIME], counters[C_STEP] = t_s, h
    return RUNNING, written


# ``progress(sim_time_s, state)``: False cancels the integration.
Progress = Callable[[float, np.ndarray], bool]


def integrate_embedded(y0: np.ndarray, params: np.ndarray, tables: L.KernelTables,
                       sample_interval_s: float, max_samples: int,
                       tolerance: float = EMBEDDED_TOLERANCE, progress: Optional[Progress] = None,
                       statistics: Optional[dict] = None
                       ) -> tuple[np.ndarray, np.ndarray, int]:
    """
    Integrate with Dormand-Prince 5(4) to the arrival event; samples from the dense output.

    Returns (times_s, states, accepted steps), the arrival last. ``progress(sim_time_s,
    state)`` is called after every chunk of ``CHUNK_STEPS`` steps; False stops with
    Canceled. More than ``max_samples`` samples raise Infeasible. ``statistics``, when given,
    receives the right-hand-side evaluations and the accepted and rejected steps.
    """
    y = np.array(y0, dtype=float)
    k = np.empty((7, L.STATE_SIZE))
    counters = np.zeros(COUNTERS)
    counters[C_STEP] = FIRST_STEP_S
    counters[C_ERROR] = 1e-4
    counters[C_SAMPLE] = 1.0
    per_step = int(math.ceil(MAX_STEP_S / sample_interval_s)) + 2
    time_chunks = [np.zeros(1)]
    chunks = [y[np.newaxis, :].copy()]
    total = 1
    while True:
        room = max_samples - total
        if progress is None:
            steps = 1 << 40
        else:
            steps = CHUNK_STEPS
            room = min(room, CHUNK_STEPS * per_step + 2)
        if room <= 0:
            outcome, written = OUT_OF_ROOM, 0
        else:
            times = np.empty(room)
            buffer = np.empty((room, L.STATE_SIZE))
            outcome, written = embedded_advance(y, params, tables, tolerance, EMBEDDED_ATOL,
                                                sample_interval_s, steps, k, counters, times,
                                                buffer)
        if outcome == OUT_OF_ROOM and (progress is None or room < CHUNK_STEPS * per_step + 2):
            raise Infeasible('sample_interval_s',
                             f'the flight needs more than the cap of {max_samples} samples'
                             ' before reaching the destination')
        if outcome == STEP_UNDERFLOW:
            raise Infeasible('destination', 'the integration stopped: the step size fell '
                             f'below 1 us at {counters[C_TIME]:.0f} s (a non-finite state)')
        time_chunks.append(times[:written])
        chunks.append(buffer[:written])
        total += written
        if outcome == ARRIVED:
            break
        if progress is not None and not progress(float(counters[C_TIME]), y):
            raise Canceled()
    if statistics is not None:
        statistics.update(evaluations=int(counters[C_EVALUATIONS]),
                          accepted=int(counters[C_ACCEPTED]),
                          rejected=int(counters[C_REJECTED]))
    return np.concatenate(time_chunks), np.concatenate(chunks), int(counters[C_ACCEPTED])
