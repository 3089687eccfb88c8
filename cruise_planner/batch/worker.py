# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
What a batch worker runs: a chunk of flights planned in one compiled call, as result rows.

:func:`plan_chunk` takes rows of the flights file (``batch.flights``) and gives their result
rows (``batch.output.SCHEMA``). Each row goes the way of ``cruise-planner plan``: its
RequestInputs (``flights.request_of_row``) through the CLI's resolver (``resolve_inputs`` with
the planner's defaults, the fleet and the row's weather file), then the validation
(``physics.planner.validated_legs``). The chunk's valid model plans of direct routes flown with
rk4 are packed (``physics.batch.prepare``) and planned in one compiled call per weather field
(``physics.batch.run_plans``); a route through waypoints or another integrator, a complete
flight (``flight_profile`` ``complete``: climb, cruise, descent and the fuel plan, which
``physics.plan`` flies through ``physics.complete_flight``; its fuel plan fills the row's
``batch.fuel_columns``), and a flight that fails in the compiled call, are planned by
``physics.plan``, the single-plan path (for a failure, the message ``plan`` prints). A bad
row fails alone: every one of its model rows gets ``success`` false and that message.
Imports no Dask: the runner ships this function to the workers.
"""

from dataclasses import dataclass
from dataclasses import field
import os
import time
from typing import Dict, List, Optional, Tuple

from cruise_planner import fleet
from cruise_planner.batch import chunk_arrays
from cruise_planner.batch.flights import ID_COLUMN
from cruise_planner.batch.flights import parse_models
from cruise_planner.batch.flights import request_of_row
from cruise_planner.batch.flights import weather_path
from cruise_planner.batch.fuel_columns import FUEL_PLAN_COLUMNS
from cruise_planner.batch.fuel_columns import fuel_plan_values
from cruise_planner.batch.fuel_columns import PlannedModel
from cruise_planner.batch.output import SCHEMA
from cruise_planner.batch.output import SUMMARY_COLUMNS
from cruise_planner.config import load_planner_defaults
from cruise_planner.config import load_routes
from cruise_planner.physics import plan
from cruise_planner.physics import PlannerSettings
from cruise_planner.physics import PlanningError
from cruise_planner.physics.batch import BATCH_INTEGRATOR
from cruise_planner.physics.batch import prepare
from cruise_planner.physics.batch import run_plans
from cruise_planner.physics.forecast_field import WeatherField
from cruise_planner.physics.outputs import checked_series_mask
from cruise_planner.physics.outputs import PLANNED
from cruise_planner.physics.outputs import route_distances_m
from cruise_planner.physics.outputs import summary_of_figures
from cruise_planner.physics.planner import validated_legs
from cruise_planner.physics.request import SEARCH_OBJECTIVES
from cruise_planner.physics.whole_flight_request import COMPLETE_PROFILE
from cruise_planner.resolver import RequestDefaults
from cruise_planner.resolver import resolve_inputs
from cruise_planner.resolver import ResolvedRequest
import numpy as np
import pyarrow as pa

#: Weather fields a worker keeps loaded (a global 0.25 deg field takes hundreds of MB).
_WEATHER_FIELDS_KEPT = 2
_weather_fields: Dict[str, Tuple[tuple, object]] = {}


@dataclass(frozen=True)
class BatchContext:
    """
    What every chunk of a batch shares: the planner's defaults and settings.

    ``per_row``: every row resolved, packed and written one by one (the way before
    ``chunk_arrays``; the benchmark's comparison), not the plain rows with arrays.
    """

    defaults: RequestDefaults
    settings: PlannerSettings
    per_row: bool = False

    @classmethod
    def from_config(cls, per_row: bool = False) -> 'BatchContext':
        """Return the context of config/planner.yaml and config/routes.yaml (as ``plan``)."""
        parameters = load_planner_defaults()
        return cls(RequestDefaults.from_parameters(parameters, load_routes()[0]),
                   PlannerSettings.from_parameters(parameters), per_row)


@dataclass
class ChunkResult:
    """A chunk's result rows and counts: flights, failed flights, model plans, seconds."""

    table: pa.Table
    flights: int
    failed_flights: int
    plans: int
    seconds: float


@dataclass
class _Flight:
    flight_id: str
    models: Tuple[str, ...] = ()
    resolved: Optional[ResolvedRequest] = None
    error: Optional[str] = None
    # Per model: a PlannedModel (single-plan path) or (figures, steps, seconds) of the kernel.
    outcomes: List[object] = field(default_factory=list)
    failed_in_kernel: bool = False


def _weather_field(path, weather_id):
    """Return the WeatherField of a file (read once per version of the file)."""
    from cruise_planner.weather.reader import read_weather
    stat = os.stat(path)
    signature = (stat.st_size, stat.st_mtime_ns, stat.st_ino, weather_id)
    cached = _weather_fields.get(path)
    if cached is not None and cached[0] == signature:
        return cached[1]
    weather = read_weather(path, name=weather_id)
    while len(_weather_fields) >= _WEATHER_FIELDS_KEPT:
        _weather_fields.pop(next(iter(_weather_fields)))
    _weather_fields[path] = (signature, weather)
    return weather


def _weather_reader(path):
    def weather_named(weather_id: str) -> WeatherField:
        return _weather_field(path, weather_id)
    return weather_named


def _requested_models(row, defaults):
    """Return the models a row asks for, for its result rows ('' when unreadable)."""
    try:
        return parse_models('earth_models', row.get('earth_models')) or defaults.earth_models
    except PlanningError:
        return ('',)


def _message(error):
    return str(error) if isinstance(error, (PlanningError, OSError, ValueError)) else (
        f'internal error: {type(error).__name__}: {error}')


def _single_plan(resolved, settings):
    route_plan = plan(resolved.request, resolved.aircraft, settings, weather=resolved.weather,
                      replays=False)
    return [PlannedModel(result.summary, result.fuel_plan, result.profile)
            for result in route_plan.models]


def _resolve(flight, row, context, aircraft_named, groups):
    """Resolve and validate a row; pack its model plans into groups (by weather field)."""
    resolved = resolve_inputs(request_of_row(row), context.defaults, aircraft_named,
                              _weather_reader(weather_path(row)))
    flight.resolved = resolved
    request, aircraft = resolved.request, resolved.aircraft
    flight.models = tuple(request.earth_models)
    validated_legs(request, aircraft, context.settings, resolved.weather)
    if (request.integrator != BATCH_INTEGRATOR or request.waypoints
            or request.route_objective in SEARCH_OBJECTIVES
            or request.flight_profile == COMPLETE_PROFILE or request.vertical.auto):
        # The compiled batch flies direct cruises with rk4; a route through waypoints (its
        # legs, turns, levels and nav log), a route search (its track is such a route),
        # another integrator or a complete flight (its phases, top-of-descent shooting and
        # mass iteration: physics.complete_flight) or levels to choose (physics.vertical)
        # takes the single-plan path.
        flight.outcomes = _single_plan(resolved, context.settings)
        return
    checked = checked_series_mask(aircraft)
    flight.outcomes = [None] * len(flight.models)
    for index, model in enumerate(flight.models):
        prepared = prepare(request, aircraft, model, context.settings, resolved.weather,
                           checked)
        groups.setdefault(id(prepared.field_table), []).append((flight, index, prepared))


def plan_chunk(rows: pa.Table, context: BatchContext) -> ChunkResult:
    """Plan every row of a chunk; return its result rows (one per flight and model)."""
    started = time.perf_counter()
    # fleet.aircraft_named, with the default fleet found once per chunk, not per row.
    aircraft_named = fleet.fleet().aircraft_named
    if context.per_row or not chunk_arrays.defaults_allow_arrays(context.defaults,
                                                                 context.settings):
        flights = _plan_rows(rows.to_pylist(), context, aircraft_named)
        return _result(flights, time.perf_counter() - started)
    plain = chunk_arrays.plain_flights(rows, context.defaults, context.settings,
                                       aircraft_named)
    outcome = chunk_arrays.plan_plain(plain, context.settings)
    # A flight failing in the kernel takes the per-row path, which says why (plan's words).
    arrays, array_rows = chunk_arrays.result_table(plain, outcome, context.defaults.integrator)
    done = np.zeros(rows.num_rows, dtype=bool)
    done[array_rows] = True
    others = np.flatnonzero(~done)
    flights = _plan_rows(rows.take(pa.array(others)).to_pylist(), context, aircraft_named)
    result = _result(flights, 0.0)
    table = chunk_arrays.order_rows([arrays, result.table], [
        array_rows, np.repeat(others, [len(flight.models) for flight in flights])])
    plans = result.plans + arrays.num_rows
    return ChunkResult(table, rows.num_rows, result.failed_flights, plans,
                       time.perf_counter() - started)


def _plan_rows(rows, context, aircraft_named):
    """Plan rows (dicts of cells) one by one: resolved, validated, packed by model."""
    flights: List[_Flight] = []
    groups: Dict[int, list] = {}
    for row in rows:
        flight = _Flight(str(row[ID_COLUMN]))
        flights.append(flight)
        try:
            _resolve(flight, row, context, aircraft_named, groups)
        except Exception as error:   # a bad row never stops the batch
            flight.error = _message(error)
            flight.models = flight.models or _requested_models(row, context.defaults)
    for group in groups.values():
        outcome = run_plans([prepared for _, _, prepared in group], context.settings)
        share_s = outcome.seconds / len(group)
        for position, (flight, index, _) in enumerate(group):
            if outcome.status[position] == PLANNED:
                flight.outcomes[index] = (outcome.figures[position],
                                          int(outcome.steps[position]), share_s)
            else:
                flight.failed_in_kernel = True
    for flight in flights:
        if flight.failed_in_kernel and flight.error is None:
            # The single-plan path says why (and is the one reference if it does not fail).
            try:
                flight.outcomes = _single_plan(flight.resolved, context.settings)
            except Exception as error:
                flight.error = _message(error)
    return flights


def _result(flights, seconds):
    columns = {name: [] for name in SCHEMA.names}
    failed = plans = 0
    for flight in flights:
        failed += flight.error is not None
        for index, model in enumerate(flight.models):
            columns['flight_id'].append(flight.flight_id)
            columns['earth_model'].append(model)
            columns['success'].append(flight.error is None)
            columns['error'].append(flight.error)
            if flight.error is not None:
                for name in SUMMARY_COLUMNS + FUEL_PLAN_COLUMNS:
                    columns[name].append(None)
                continue
            plans += 1
            outcome = flight.outcomes[index]
            if isinstance(outcome, tuple):
                figures, steps, share_s = outcome
                request = flight.resolved.request
                summary = summary_of_figures(request, model, figures, steps, share_s,
                                             route_distances_m(request))
                fuel = fuel_plan_values()
            else:
                summary = outcome.summary
                fuel = fuel_plan_values(outcome.fuel_plan, outcome.profile)
            values = summary.as_dict()
            for name in SUMMARY_COLUMNS:
                columns[name].append(values[name])
            for name in FUEL_PLAN_COLUMNS:
                columns[name].append(fuel[name])
    return ChunkResult(pa.Table.from_pydict(columns, schema=SCHEMA), len(flights), failed,
                       plans, seconds)


def warm_up(context: BatchContext) -> float:
    """
    Plan one flight with every Earth model, as a cruise and complete; return seconds.

    That loads the compiled kernels of both paths (the chunk's and the complete flight's) and
    the airport table of the plain rows' codes.
    """
    from cruise_planner.physics.earth_models import MODEL_NAMES
    started = time.perf_counter()
    chunk_arrays.warm_up()
    origin, destination = context.defaults.origin_deg, context.defaults.destination_deg
    ends = (f'{origin[0]},{origin[1]}', f'{destination[0]},{destination[1]}')
    plan_chunk(pa.table({ID_COLUMN: ['warm-up', 'warm-up-complete'], 'origin': [ends[0]] * 2,
                         'destination': [ends[1]] * 2,
                         'earth_models': [','.join(MODEL_NAMES)] * 2,
                         'flight_profile': [None, COMPLETE_PROFILE]}), context)
    return time.perf_counter() - started
