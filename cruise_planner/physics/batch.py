# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Many plans in one compiled call: the batch path of the physics core.

A batch is a list of model plans (one request, aircraft and Earth model each) that fly
through the same air: one weather field, or none. :func:`prepare` packs one model plan with
the planner's own functions (``packing.kernel_parameters``, ``packing.initial_state``);
:func:`run_plans` stacks them and calls :func:`plan_many`, which for every plan runs the
planner's integrator loop (``integrate.rk4_advance``), its series
(``series.trajectory_series``) and the single plan's own checks after an integration and
summary figures (``outputs.post_flight_status``), without returning to Python between plans.
Its outcome per plan is the summary's figures and step count, or a status
(``outputs.PLANNED``, ``outputs.FAILED_*``) saying that the plan fails; the failure's message
is the single plan's (``planner.plan`` knows it): a caller asks it for the few plans that
fail.

Only the fixed-step RK4 integrator (``rk4``) runs here; requests for another are planned one
by one with ``planner.plan``. Validation (``request.validate_request``) stays the caller's,
before :func:`prepare`.
"""

from dataclasses import dataclass
import time
from typing import List, Optional, Sequence

from cruise_planner.physics import layout as L
from cruise_planner.physics.air import first_uncovered_sample
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.forecast_field import WeatherField
from cruise_planner.physics.integrate import rk4_advance
from cruise_planner.physics.outputs import checked_series_mask
from cruise_planner.physics.outputs import FAILED_COVERAGE
from cruise_planner.physics.outputs import FAILED_FUEL
from cruise_planner.physics.outputs import FAILED_SAMPLES
from cruise_planner.physics.outputs import FAILED_STATE
from cruise_planner.physics.outputs import FAILED_THRUST
from cruise_planner.physics.outputs import PLANNED
from cruise_planner.physics.outputs import post_flight_status
from cruise_planner.physics.packing import initial_state
from cruise_planner.physics.packing import kernel_parameters
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.series import FIGURE_COUNT
from cruise_planner.physics.series import route_ends_rad
from cruise_planner.physics.series import SERIES_SIZE
from cruise_planner.physics.series import trajectory_series
from cruise_planner.physics.settings import PlannerSettings
from numba import njit
import numpy as np

# A BatchOutcome's statuses are the outputs' (PLANNED, FAILED_*): the batch's API names them.
__all__ = ['BATCH_INTEGRATOR', 'BatchOutcome', 'FAILED_COVERAGE', 'FAILED_FUEL',
           'FAILED_SAMPLES', 'FAILED_STATE', 'FAILED_THRUST', 'PLANNED', 'PreparedPlan',
           'plan_many', 'prepare', 'run_plans']

#: The integrator the compiled batch path runs.
BATCH_INTEGRATOR = 'rk4'


@dataclass(frozen=True)
class PreparedPlan:
    """One model plan packed for :func:`plan_many`: the planner's kernel arrays and checks."""

    model: str
    params: np.ndarray
    plan_table: np.ndarray
    field_table: np.ndarray
    initial_state: np.ndarray
    ends_rad: np.ndarray
    checked_series: np.ndarray
    empty_mass_kg: float
    sample_interval_s: float


def prepare(request: RouteRequest, aircraft: Aircraft, model: str, settings: PlannerSettings,
            weather: Optional[WeatherField] = None, checked: Optional[np.ndarray] = None
            ) -> PreparedPlan:
    """
    Pack one model of a validated request for the batch (``packing.kernel_parameters``).

    ``checked`` is ``outputs.checked_series_mask`` of the aircraft (made here when not given).
    """
    params, tables = kernel_parameters(request, aircraft, model, settings, weather=weather)
    return PreparedPlan(
        model=model, params=params, plan_table=tables[L.PLAN], field_table=tables[L.FIELD],
        initial_state=initial_state(request, params, tables),
        ends_rad=route_ends_rad(request),
        checked_series=checked_series_mask(aircraft) if checked is None else checked,
        empty_mass_kg=aircraft.operating_empty_mass_kg,
        sample_interval_s=request.sample_interval_s)


@njit(cache=True, nogil=True, error_model='numpy')
def plan_many(initial_states, params, plan_tables, table_bounds, field_table, ends_rad,
              checked_series, empty_mass_kg, sample_interval_s, max_step_s, max_samples,
              status, figures, steps):
    """
    Integrate, summarise and check every plan; fill status, figures and steps per plan.

    Plan i has the state initial_states[i], the parameters params[i], its own tables
    plan_tables[table_bounds[i]:table_bounds[i + 1]] and the shared field_table; its route
    ends ends_rad[i]; the series that must be finite checked_series[i]. Each runs as
    ``planner.plan`` runs one model with ``rk4``: the integration to the arrival event within
    max_samples samples, then the checks of its series (``outputs.post_flight_status``).
    """
    states = np.empty((max_samples, L.STATE_SIZE))
    times = np.empty(max_samples)
    out = np.empty(FIGURE_COUNT)
    for i in range(initial_states.shape[0]):
        p = params[i]
        tables = (plan_tables[table_bounds[i]:table_bounds[i + 1]], field_table)
        interval = sample_interval_s[i]
        steps_per_sample = max(1, int(np.ceil(interval / max_step_s - 1e-9)))
        step_s = interval / steps_per_sample
        y = initial_states[i].copy()
        states[0, :] = y
        written, arrived, step_count, arrival_offset_s = rk4_advance(
            y, p, tables, step_s, steps_per_sample, max_samples - 1, states[1:])
        steps[i] = step_count
        if not arrived:
            status[i] = FAILED_SAMPLES
            continue
        count = written + 1
        for row in range(count):
            times[row] = row * interval
        times[count - 1] = times[count - 2] + arrival_offset_s
        flown = states[:count]
        if first_uncovered_sample(flown, p, tables) >= 0:
            status[i] = FAILED_COVERAGE
            continue
        series = np.empty((SERIES_SIZE, count))
        trajectory_series(times[:count], flown, p, tables, ends_rad[i], series)
        status[i] = post_flight_status(series, checked_series[i], empty_mass_kg[i], out)
        if status[i] == PLANNED:
            figures[i, :] = out


@dataclass
class BatchOutcome:
    """What :func:`run_plans` gives: per plan a status, the figures and steps; the run time."""

    status: np.ndarray
    figures: np.ndarray
    steps: np.ndarray
    seconds: float


def run_plans(plans: Sequence[PreparedPlan], settings: PlannerSettings) -> BatchOutcome:
    """
    Plan every prepared plan in one compiled call (:func:`plan_many`).

    All of them must fly through the same air: prepared with the same weather field, or all
    without one (ValueError otherwise). The figures of a plan whose status is not PLANNED
    are NaN.
    """
    count = len(plans)
    status = np.zeros(count, dtype=np.int64)
    figures = np.full((count, FIGURE_COUNT), np.nan)
    steps = np.zeros(count, dtype=np.int64)
    if not count:
        return BatchOutcome(status, figures, steps, 0.0)
    tables: List[np.ndarray] = [plan.plan_table for plan in plans]
    bounds = np.zeros(count + 1, dtype=np.int64)
    np.cumsum([table.size for table in tables], out=bounds[1:])
    field_table = plans[0].field_table
    if any(plan.field_table is not field_table for plan in plans):
        raise ValueError('run_plans: the plans fly through different weather fields')
    started = time.perf_counter()
    plan_many(np.stack([plan.initial_state for plan in plans]),
              np.stack([plan.params for plan in plans]), np.concatenate(tables), bounds,
              field_table, np.stack([plan.ends_rad for plan in plans]),
              np.stack([plan.checked_series for plan in plans]),
              np.array([plan.empty_mass_kg for plan in plans]),
              np.array([plan.sample_interval_s for plan in plans]), settings.rk4_max_step_s,
              settings.max_samples, status, figures, steps)
    return BatchOutcome(status, figures, steps, time.perf_counter() - started)
