# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Integrators with the arrival event: the seed's fixed-step RK4 and scipy's adaptive DOP853.

Both integrate the same right-hand side (``guidance.derivative``, RK4's compiled; the third,
``dp54``, is ``physics.embedded_rk``'s compiled Dormand-Prince pair) and stop where the distance
to go along the model's own path crosses zero (an event, not a fixed end time; the route's
events are ``route_events``).

- ``integrate_rk4``: classical 4th-order Runge-Kutta, as in the seed's ``rk.m``, compiled with
  numba. The step divides the sample interval, so samples are step points; the last step
  is shortened to land on the arrival event (secant iteration to 1e-6 m in distance to go).
  It runs in chunks of samples so that a caller can report progress and cancel.
- ``integrate_adaptive``: ``scipy.integrate.solve_ivp(method='DOP853')`` with a terminal
  event and dense output resampled at the sample interval. Tolerances: rtol (default
  1e-10) and per-component absolute tolerances of 1e-6 m/s, 1e-9 rad, 1e-3 m, 1e-3 kg;
  the reference path of the tests and the converged run of the benchmarks.

Each returns (times_s, states) with the arrival state last, and the number of steps taken.
Both advance the route's leg index (``layout.LEG``) where the next leg's fly-by turn begins
(the leg switch event, located like the arrival, then ``route_events.switch_leg``); a one-leg
plan never switches.

The compiled RK4 inlines ``guidance.derivative`` and everything it calls. numba's on-disk cache
checks only the source file of the function it compiled: after a change to a kernel in
another file (air, field_interpolation, guidance, legs, route_events, dynamics, ...), clear
the cache (``make clean``) or a stale ``rk4_advance`` keeps running the old right-hand side.
"""

import math
from typing import Callable, Optional, Union

from cruise_planner.physics import layout as L
from cruise_planner.physics.errors import Canceled
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.guidance import derivative
from cruise_planner.physics.guidance import evaluate
from cruise_planner.physics.legs import leg_value
from cruise_planner.physics.legs import on_arc
from cruise_planner.physics.legs import path_geometry
from cruise_planner.physics.legs import route_to_go_m
from cruise_planner.physics.route_events import change_phase
from cruise_planner.physics.route_events import distance_to_arc_end_m
from cruise_planner.physics.route_events import distance_to_go_m
from cruise_planner.physics.route_events import distance_to_phase_change_m
from cruise_planner.physics.route_events import distance_to_switch_m
from cruise_planner.physics.route_events import passage_pending
from cruise_planner.physics.route_events import passage_rate_m
from cruise_planner.physics.route_events import record_passage
from cruise_planner.physics.route_events import switch_leg
from numba import njit
import numpy as np

#: Absolute tolerances of the states DOP853 integrates (all but the leg index), by state.
_ATOL_BY_STATE = {L.SPEED: 1e-6, L.GAMMA: 1e-9, L.COURSE: 1e-9, L.LONGITUDE: 1e-9,
                  L.LATITUDE: 1e-9, L.ALTITUDE: 1e-3, L.DISTANCE: 1e-3, L.MASS: 1e-3,
                  L.FLAT_EAST: 1e-3, L.FLAT_NORTH: 1e-3, L.TIME: 1e-6}
if sorted(_ATOL_BY_STATE) != list(range(L.DISCRETE_FIRST)) or \
        (L.LEG, L.PHASE) != (L.DISCRETE_FIRST, L.STATE_SIZE - 1):
    raise ValueError('ADAPTIVE_ATOL needs a tolerance for every state before the discrete '
                     'ones (the leg, the phase), which come last')
ADAPTIVE_ATOL = np.array([_ATOL_BY_STATE[index] for index in range(L.DISCRETE_FIRST)])
ARRIVAL_TOLERANCE_M = 1e-6
#: Tolerance of the route's events (leg switch, arc end, passage), m: 1 mm is 4 us of flight.
EVENT_TOLERANCE_M = 1e-3


@njit(cache=True, error_model='numpy')
def _rk4_step(y, p, tables, h, k1, k2, k3, k4, stage, aux, out):
    derivative(y, p, tables, k1)
    for i in range(L.STATE_SIZE):
        stage[i] = y[i] + 0.5 * h * k1[i]
    derivative(stage, p, tables, k2)
    for i in range(L.STATE_SIZE):
        stage[i] = y[i] + 0.5 * h * k2[i]
    derivative(stage, p, tables, k3)
    for i in range(L.STATE_SIZE):
        stage[i] = y[i] + h * k3[i]
    derivative(stage, p, tables, k4)
    for i in range(L.STATE_SIZE):
        out[i] = y[i] + h * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]) / 6.0


#: The events' kinds (``event_value``).
EVENT_ARRIVAL, EVENT_SWITCH, EVENT_ARC_END, EVENT_PASSAGE, EVENT_PHASE_CHANGE = 0, 1, 2, 3, 4


@njit(cache=True, error_model='numpy')
def event_value(kind, y, p, tables):
    """Return the event function of a kind (EVENT_*) at y: its zero is the event."""
    if kind == EVENT_SWITCH:
        return distance_to_switch_m(y, p, tables)
    if kind == EVENT_ARC_END:
        return distance_to_arc_end_m(y, p, tables)
    if kind == EVENT_PASSAGE:
        return -passage_rate_m(y, p, tables)
    if kind == EVENT_PHASE_CHANGE:
        return distance_to_phase_change_m(y, p, tables)
    return distance_to_go_m(y, p, tables)


@njit(cache=True, error_model='numpy')
def route_event_crossed(y, p, tables, last_leg):
    """
    Whether a route event (arc end, leg switch, arrival) lies between a step's start and y.

    A phase change located in the step is taken only when it comes before them.
    """
    along = path_geometry(y, p, tables)[1]
    if last_leg > 0.0 and on_arc(y) and leg_value(y, p, tables,
                                                  L.LEG_TURN_ANTICIPATION) - along <= 0.0:
        return True
    if math.floor(y[L.LEG]) < last_leg and leg_value(y, p, tables,
                                                     L.LEG_SWITCH_ALONG) - along <= 0.0:
        return True
    return route_to_go_m(y, p, tables, along) <= 0.0


@njit(cache=True, error_model='numpy')
def _locate(y, p, tables, h_full, f_before, f_after, kind, k1, k2, k3, k4, stage, aux,
            trial):
    # Secant (regula falsi) on the step length for the zero of an event (EVENT_ARRIVAL,
    # EVENT_SWITCH, EVENT_ARC_END) within a step of h_full; trial holds the state there.
    # The route's events use the Illinois variant (an end kept twice has its value halved),
    # which converges where plain regula falsi crawls on a curved event function (the arc);
    # the arrival keeps the plain one (a direct plan's figures stay what they were).
    illinois = kind != EVENT_ARRIVAL
    lo, hi = 0.0, h_full
    f_lo, f_hi = f_before, f_after
    h = h_full * f_lo / (f_lo - f_hi)
    steps = 0
    side = 0
    for _ in range(30):
        _rk4_step(y, p, tables, h, k1, k2, k3, k4, stage, aux, trial)
        steps += 1
        f_h = event_value(kind, trial, p, tables)
        if abs(f_h) < (EVENT_TOLERANCE_M if illinois else ARRIVAL_TOLERANCE_M):
            break
        if f_h > 0.0:
            lo, f_lo = h, f_h
            if illinois and side > 0:
                f_hi *= 0.5
            side = 1
        else:
            hi, f_hi = h, f_h
            if illinois and side < 0:
                f_lo *= 0.5
            side = -1
        h = lo + (hi - lo) * f_lo / (f_lo - f_hi)
    return h, steps


@njit(cache=True, nogil=True, error_model='numpy')
def rk4_advance(y, p, tables, step_s, steps_per_sample, sample_count, samples):
    """
    Advance y (in place) by up to sample_count samples, writing each into samples.

    Returns (written, arrived, steps, arrival_offset_s). When the arrival event falls inside
    a step, that step is shortened to reach it; the arrival state is then the last written
    sample and arrival_offset_s its time after the sample before it. When a leg switch (the
    next leg's turn begins) falls inside a step, the step is split there: the part up to the
    switch, y[LEG] advanced, the rest of the step; samples stay on the step grid.
    """
    k1 = np.empty(L.STATE_SIZE)
    k2 = np.empty(L.STATE_SIZE)
    k3 = np.empty(L.STATE_SIZE)
    k4 = np.empty(L.STATE_SIZE)
    stage = np.empty(L.STATE_SIZE)
    aux = np.empty(L.AUX_SIZE)
    trial = np.empty(L.STATE_SIZE)
    last_leg = max(0.0, p[L.P_LEG_COUNT] - 1.0)
    steps = 0
    to_go_before = distance_to_go_m(y, p, tables)
    for written in range(sample_count):
        for whole_steps in range(steps_per_sample):
            done_s = 0.0
            while True:
                h_rest = step_s - done_s
                _rk4_step(y, p, tables, h_rest, k1, k2, k3, k4, stage, aux, trial)
                steps += 1
                if last_leg > 0.0 and passage_pending(y, p, tables):
                    # The closest approach to the leg's start point: recorded, not split at.
                    passage_after = passage_rate_m(trial, p, tables)
                    if passage_after >= 0.0:
                        _, located = _locate(y, p, tables, h_rest, -passage_rate_m(y, p, tables),
                                             -passage_after, EVENT_PASSAGE, k1, k2, k3, k4,
                                             stage, aux, trial)
                        steps += located + 1
                        record_passage(trial, p, tables)
                        _rk4_step(y, p, tables, h_rest, k1, k2, k3, k4, stage, aux, trial)
                if p[L.P_PROFILE] == L.PROFILE_COMPLETE:
                    # The top of climb or of descent: split the step there (the laws change).
                    phase_after = distance_to_phase_change_m(trial, p, tables)
                    phase_before = distance_to_phase_change_m(y, p, tables)
                    if phase_after <= 0.0 < phase_before:
                        h, located = _locate(y, p, tables, h_rest, phase_before, phase_after,
                                             EVENT_PHASE_CHANGE, k1, k2, k3, k4, stage, aux,
                                             trial)
                        steps += located
                        if not route_event_crossed(trial, p, tables, last_leg):
                            y[:] = trial
                            change_phase(y, p, tables)
                            done_s += h
                            to_go_before = distance_to_go_m(y, p, tables)
                            continue
                        _rk4_step(y, p, tables, h_rest, k1, k2, k3, k4, stage, aux, trial)
                # The active leg's along-track after the step, for every event below.
                along_after = path_geometry(trial, p, tables)[1]
                if last_leg > 0.0 and on_arc(trial):
                    # The end of a fly-by arc: split the step there (the turn rate stops).
                    arc_after = leg_value(trial, p, tables, L.LEG_TURN_ANTICIPATION) - along_after
                    if arc_after <= 0.0:
                        arc_before = distance_to_arc_end_m(y, p, tables)
                        if arc_before > -1.0:
                            h, located = _locate(y, p, tables, h_rest, arc_before, arc_after,
                                                 EVENT_ARC_END, k1, k2, k3, k4, stage, aux,
                                                 trial)
                            steps += located
                            y[:] = trial
                            y[L.LEG] = math.floor(y[L.LEG])
                            done_s += h
                            to_go_before = distance_to_go_m(y, p, tables)
                            continue
                if math.floor(y[L.LEG]) < last_leg:
                    switch_after = leg_value(trial, p, tables, L.LEG_SWITCH_ALONG) - along_after
                    if switch_after <= 0.0:
                        h, located = _locate(y, p, tables, h_rest,
                                             distance_to_switch_m(y, p, tables), switch_after,
                                             EVENT_SWITCH, k1, k2, k3, k4, stage, aux, trial)
                        steps += located
                        y[:] = trial
                        switch_leg(y, p, tables)
                        done_s += h
                        to_go_before = distance_to_go_m(y, p, tables)
                        continue
                if p[L.P_CONTROLS] == L.CONTROLS_HISTORY:
                    to_go_after = distance_to_go_m(trial, p, tables)
                else:
                    to_go_after = route_to_go_m(trial, p, tables, along_after)
                if to_go_after > 0.0:
                    y[:] = trial
                    to_go_before = to_go_after
                    break
                # Arrival inside this step: shorten it to land on the event.
                h, located = _locate(y, p, tables, h_rest, to_go_before, to_go_after,
                                     EVENT_ARRIVAL, k1, k2, k3, k4, stage, aux, trial)
                steps += located
                y[:] = trial
                samples[written, :] = y
                return written + 1, True, steps, whole_steps * step_s + done_s + h
        samples[written, :] = y
    return sample_count, False, steps, 0.0


def _steps_per_sample(sample_interval_s, max_step_s):
    return max(1, int(np.ceil(sample_interval_s / max_step_s - 1e-9)))


# ``progress(sim_time_s, state)``: False cancels the integration.
Progress = Callable[[float, np.ndarray], bool]


def integrate_rk4(y0: np.ndarray, params: np.ndarray, tables: L.KernelTables,
                  sample_interval_s: float, max_step_s: float, max_samples: int,
                  progress: Optional[Progress] = None, chunk_samples: Optional[int] = None
                  ) -> tuple[np.ndarray, np.ndarray, int]:
    """
    Integrate with fixed-step RK4 (step = sample interval / ceil(interval / max_step)).

    ``progress(sim_time_s, state)`` is called after every chunk of samples; when it
    returns False the integration stops with Canceled. More than ``max_samples``
    samples (the arrival never reached) raise Infeasible.
    """
    steps_per_sample = _steps_per_sample(sample_interval_s, max_step_s)
    step_s = sample_interval_s / steps_per_sample
    y = np.array(y0, dtype=float)
    if chunk_samples is None:
        chunk_samples = max_samples if progress is None else 200
    chunks = [y[np.newaxis, :].copy()]
    total = 1
    steps = 0
    while True:
        count = min(chunk_samples, max_samples - total)
        if count <= 0:
            raise Infeasible('sample_interval_s',
                             f'the flight needs more than the cap of {max_samples} samples'
                             ' before reaching the destination')
        buffer = np.empty((count, L.STATE_SIZE))
        written, arrived, chunk_steps, arrival_offset_s = rk4_advance(
            y, params, tables, step_s, steps_per_sample, count, buffer)
        steps += chunk_steps
        chunks.append(buffer[:written])
        total += written
        if arrived:
            break
        if progress is not None and not progress((total - 1) * sample_interval_s, y):
            raise Canceled()
    states = np.concatenate(chunks)
    times = np.arange(states.shape[0], dtype=float) * sample_interval_s
    times[-1] = times[-2] + arrival_offset_s
    return times, states, steps


def _rhs(t, y, params, tables):
    dydt = np.empty(L.STATE_SIZE)
    aux = np.empty(L.AUX_SIZE)
    evaluate(y, params, tables, dydt, aux)
    return dydt


def _with_discrete(y, discrete):
    # The full state of y (what DOP853 integrates) and the discrete states (leg, phase).
    full = np.empty(L.STATE_SIZE)
    full[:L.DISCRETE_FIRST] = y
    full[L.DISCRETE_FIRST:] = discrete
    return full


def _leg_rhs(t, y, params, tables, discrete):
    # y without the leg index and the phase (constant between events): what solve_ivp
    # integrates.
    dydt = np.empty(L.STATE_SIZE)
    aux = np.empty(L.AUX_SIZE)
    evaluate(_with_discrete(y, discrete), params, tables, dydt, aux)
    return dydt[:L.DISCRETE_FIRST]


def _solver_event(distance: Callable[..., float], terminal: bool,
                  direction: float) -> Callable[..., float]:
    """Return a solve_ivp event function of a route distance kernel (leg and phase fixed)."""
    def event(t: float, y: np.ndarray, p: np.ndarray, tables: L.KernelTables,
              discrete: np.ndarray) -> float:
        return distance(_with_discrete(y, discrete), p, tables)
    event.terminal = terminal  # type: ignore[attr-defined]
    event.direction = direction  # type: ignore[attr-defined]
    return event


def integrate_adaptive(y0: np.ndarray, params: np.ndarray, tables: L.KernelTables,
                       sample_interval_s: float, max_time_s: float, max_samples: int,
                       rtol: float = 1e-10, atol: Union[float, np.ndarray] = ADAPTIVE_ATOL,
                       progress: Optional[Progress] = None
                       ) -> tuple[np.ndarray, np.ndarray, int]:
    """
    Integrate with scipy's DOP853 to the arrival event; resample at the sample interval.

    A route is integrated leg by leg, each leg to its switch event (the next leg's turn
    begins; the last to the arrival), the next leg starting from the state there, and a leg
    that begins with a fly-by turn first to the arc's end; a complete flight's phase changes
    (top of climb, top of descent) end a piece too. The leg index and the phase are constant
    within a piece and not part of what DOP853 integrates.
    """
    # Imported here: scipy.integrate costs a planner process ~23 MB and 0.16 s at start, for
    # an integrator most requests never use (numba itself loads the scipy core).
    from scipy.integrate import solve_ivp

    last_leg = max(0, int(params[L.P_LEG_COUNT]) - 1)
    complete = params[L.P_PROFILE] == L.PROFILE_COMPLETE

    # solve_ivp's events: the route's distances to go, crossing zero downwards (terminal),
    # and the passage rate, crossing zero upwards at the closest approach (recorded only).
    arrival = _solver_event(distance_to_go_m, terminal=True, direction=-1.0)
    switch = _solver_event(distance_to_switch_m, terminal=True, direction=-1.0)
    arc_end = _solver_event(distance_to_arc_end_m, terminal=True, direction=-1.0)
    phase_change = _solver_event(distance_to_phase_change_m, terminal=True, direction=-1.0)
    passage = _solver_event(passage_rate_m, terminal=False, direction=1.0)

    calls = [0]

    def rhs(t: float, y: np.ndarray, p: np.ndarray, tables: L.KernelTables,
            discrete: np.ndarray) -> np.ndarray:
        calls[0] += 1
        if progress is not None and calls[0] % 500 == 0 and not progress(
                t, _with_discrete(y, discrete)):
            raise Canceled()
        return _leg_rhs(t, y, p, tables, discrete)

    pieces = []
    y = np.asarray(y0, dtype=float)
    start_s, steps = 0.0, 0
    while True:
        discrete = y[L.DISCRETE_FIRST:].copy()
        phase = float(y[L.LEG])
        on_arc = phase != math.floor(phase)
        final = math.floor(phase) >= last_leg
        # A leg with a fly-by turn is integrated to the arc's end first (the turn rate stops).
        event = arc_end if on_arc else arrival if final else switch
        events = [event]
        changing = complete and int(y[L.PHASE]) != L.PHASE_DESCENT
        if changing:
            events.append(phase_change)
        pending = passage_pending(y, params, tables)
        if pending:
            events.append(passage)
        solution = solve_ivp(rhs, (start_s, max_time_s), y[:L.DISCRETE_FIRST].copy(),
                             method='DOP853', rtol=rtol, atol=atol, events=events,
                             dense_output=True, args=(params, tables, discrete))
        fired = [len(times) > 0 for times in solution.t_events]
        changed = changing and fired[1]
        if solution.status != 1 or not (fired[0] or changed):
            raise Infeasible('destination', 'not reached within the time limit of '
                             f'{max_time_s:.0f} s ({solution.message})')
        if pending and fired[-1]:
            record_passage(_with_discrete(solution.y_events[-1][0], discrete), params, tables)
        steps += int(solution.t.size - 1)
        which = 1 if changed else 0
        end_s = float(solution.t_events[which][0])
        pieces.append((end_s, solution.sol, discrete))
        y = _with_discrete(solution.y_events[which][0], discrete)
        start_s = end_s
        if changed:
            change_phase(y, params, tables)
        elif on_arc:
            y[L.LEG] = math.floor(phase)
        elif final:
            break
        else:
            switch_leg(y, params, tables)
    arrival_s = end_s
    count = int(np.floor(arrival_s / sample_interval_s + 1e-9)) + 1
    if count + 1 > max_samples:
        raise Infeasible('sample_interval_s', f'the flight needs {count + 1} samples, more'
                         f' than the cap of {max_samples}')
    times = np.arange(count, dtype=float) * sample_interval_s
    if arrival_s - times[-1] > 1e-9:
        times = np.append(times, arrival_s)
    else:
        times[-1] = arrival_s
    states = np.empty((times.size, L.STATE_SIZE))
    first = 0
    for end_s, dense, discrete in pieces:
        last = times.size if end_s == arrival_s else int(np.searchsorted(times, end_s,
                                                                         side='right'))
        if last > first:
            states[first:last, :L.DISCRETE_FIRST] = dense(times[first:last]).T
            states[first:last, L.DISCRETE_FIRST:] = discrete
        first = last
    states[-1] = y
    return times, states, steps


def _rk4_method(y0, params, tables, sample_interval_s, max_time_s, settings, progress):
    return integrate_rk4(y0, params, tables, sample_interval_s, settings.rk4_max_step_s,
                         settings.max_samples, progress=progress)


def _adaptive_method(y0, params, tables, sample_interval_s, max_time_s, settings, progress):
    return integrate_adaptive(y0, params, tables, sample_interval_s, max_time_s,
                              settings.max_samples, rtol=settings.adaptive_rtol,
                              progress=progress)


def _embedded_method(y0, params, tables, sample_interval_s, max_time_s, settings, progress):
    # Imported here: embedded_rk imports this module's event kernels.
    from cruise_planner.physics.embedded_rk import integrate_embedded
    return integrate_embedded(y0, params, tables, sample_interval_s, settings.max_samples,
                              tolerance=settings.embedded_tolerance, progress=progress)


#: The integrators by request name, each called as (y0, params, tables, sample_interval_s,
#: max_time_s, settings, progress) -> (times_s, states, step_count); the validation checks a
#: request's name against these keys once.
INTEGRATORS = {'rk4': _rk4_method, 'adaptive': _adaptive_method, 'dp54': _embedded_method}
