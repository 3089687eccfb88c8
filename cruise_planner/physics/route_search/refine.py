# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The refinement of a searched track: Newton's method on its continuous offsets (numba).

The node offsets become continuous, the stations twice as dense (125 km apart), and Newton's
method on the total objective moves each candidate to the optimum between grid points (the
Hessian is tridiagonal: an edge couples two neighbours; nodes pressed against the corridor's
edge are held there). Every step is a descent step (backtracking), so a refined track is never
worse than its grid track; the best refined candidate is the track. The stationarity
conditions of this discrete problem are the discrete form of Zermelo's navigation law (the
heading turns with the wind's cross gradient along the track), which is what the closed-form
test checks.
"""

from typing import Tuple, TYPE_CHECKING

from cruise_planner.physics import layout as L
from cruise_planner.physics.route_search.cost import edge_objective
from cruise_planner.physics.route_search.cost import track_cost
from numba import njit
import numpy as np

if TYPE_CHECKING:  # the settings' module imports this one
    from cruise_planner.physics.route_search.search import SearchSettings

#: Step of the gradient's central differences, m.
_GRADIENT_STEP_M = 10.0


def refine(bases: np.ndarray, directions: np.ndarray, scales: np.ndarray, track: np.ndarray,
           bounds: np.ndarray, parts: int, with_fuel: bool, mass_kg: float, air: tuple,
           curvature_step_m: float,
           search: 'SearchSettings') -> Tuple[np.ndarray, float, int]:
    """
    Newton's method on the offsets with backtracking; return (track, objective, steps).

    ``air``: (geometry, params, field, level) of the kernels. A node at the corridor's edge
    whose gradient pushes it outward is held there (an active bound); a trial step is
    clipped to the corridor.
    """
    times = np.empty(len(track))
    masses = np.empty(len(track))

    def cost(offsets: np.ndarray) -> float:
        time_s, fuel_kg = track_cost(bases, directions, scales, offsets, parts, with_fuel,
                                     mass_kg, *air, times, masses)
        return fuel_kg if with_fuel else time_s

    best = cost(track)
    steps = 0
    inner = bounds > 0.0
    while steps < search.max_newton_iterations:
        steps += 1
        gradient, diagonal, off_diagonal = _newton_system(
            bases, directions, scales, track, times.copy(), masses.copy(), parts, with_fuel,
            _GRADIENT_STEP_M, curvature_step_m, *air)
        at_edge = (np.abs(track) >= bounds - search.step_tolerance_m) & (
            np.sign(track) == -np.sign(gradient))
        step = _newton_step(gradient, diagonal, off_diagonal, inner & ~at_edge)
        largest = float(np.max(np.abs(step)))
        fraction = 1.0
        gain = 0.0
        while fraction * largest >= search.step_tolerance_m:
            trial = np.clip(track + fraction * step, -bounds, bounds)
            value = cost(trial)
            if value < best:
                track, gain, best = trial, best - value, value
                break
            fraction *= 0.5
        cost(track)  # the times and masses of the track kept
        if gain <= search.gain_tolerance * best:
            break
    return track, best, steps


@njit(cache=True, error_model='numpy')
def _newton_system(bases, directions, scales, offsets, times, masses, sub_intervals,
                   with_fuel, gradient_step_m, curvature_step_m, geometry, p, field, level):
    """
    Return (gradient, diagonal, off_diagonal) of the objective in the offsets.

    Each edge's objective at the time and mass of its start (held: they change the air only
    through the field's change in time), by central differences: a short step for the
    gradient (exact to rounding between the field's cell edges), a longer one for the
    curvature (a secant across the kinks of bilinear interpolation).
    """
    stations = offsets.size
    gradient = np.zeros(stations)
    diagonal = np.zeros(stations)
    off_diagonal = np.zeros(stations - 1)
    a = np.empty(3)
    b = np.empty(3)
    y = np.zeros(L.STATE_SIZE)
    h, w = gradient_step_m, curvature_step_m
    for k in range(stations - 1):
        ca, cb, t, m = offsets[k], offsets[k + 1], times[k], masses[k]
        values = np.empty(11)
        shifts = ((0.0, 0.0), (h, 0.0), (-h, 0.0), (0.0, h), (0.0, -h), (w, 0.0), (-w, 0.0),
                  (0.0, w), (0.0, -w), (w, w), (-w, -w))
        for n in range(11):
            values[n] = edge_objective(bases, directions, scales, k, ca + shifts[n][0],
                                       cb + shifts[n][1], t, m, sub_intervals, with_fuel,
                                       geometry, p, field, level, a, b, y)
        centre = values[0]
        gradient[k] += (values[1] - values[2]) / (2.0 * h)
        gradient[k + 1] += (values[3] - values[4]) / (2.0 * h)
        diagonal[k] += (values[5] - 2.0 * centre + values[6]) / (w * w)
        diagonal[k + 1] += (values[7] - 2.0 * centre + values[8]) / (w * w)
        off_diagonal[k] += (values[9] - values[5] - values[7] + 2.0 * centre - values[6]
                            - values[8] + values[10]) / (2.0 * w * w)
    return gradient, diagonal, off_diagonal


@njit(cache=True, error_model='numpy')
def _newton_step(gradient, diagonal, off_diagonal, free):
    """
    Solve the tridiagonal Newton system for the free stations (the others stay put).

    The ends are never free, nor is a node held at the corridor's edge by a gradient that
    pushes it outward. Levenberg damping is raised until the matrix is positive definite
    (Thomas' pivots all positive), so that the step is a descent direction.
    """
    n = gradient.size
    step = np.zeros(n)
    scale = 0.0
    for k in range(n):
        if free[k]:
            scale = max(scale, abs(diagonal[k]))
    if scale == 0.0:
        return step
    damping = 0.0
    pivots = np.ones(n)
    rhs = np.zeros(n)
    for _ in range(60):
        positive = True
        for k in range(n):
            if not free[k]:
                pivots[k], rhs[k] = 1.0, 0.0
                continue
            pivot = diagonal[k] + damping
            value = -gradient[k]
            if k > 0 and free[k - 1]:
                factor = off_diagonal[k - 1] / pivots[k - 1]
                pivot -= factor * off_diagonal[k - 1]
                value -= factor * rhs[k - 1]
            if not pivot > 1e-9 * scale:
                positive = False
                break
            pivots[k] = pivot
            rhs[k] = value
        if positive:
            for k in range(n - 1, -1, -1):
                if not free[k]:
                    step[k] = 0.0
                    continue
                upper = off_diagonal[k] * step[k + 1] if k < n - 1 else 0.0
                step[k] = (rhs[k] - upper) / pivots[k]
            return step
        damping = max(4.0 * damping, 1e-6 * scale)
    return step
