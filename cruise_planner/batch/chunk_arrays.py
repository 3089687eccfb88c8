# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
A chunk's plain direct cruises resolved, planned and written as rows with arrays, not per row.

A row is *plain* when it gives only :data:`PLAIN_COLUMNS` (the others empty): a direct
cruise in the ISA (with its deviation) and a constant wind, which the compiled batch flies.
:func:`plain_flights` reads those rows' cells as the CLI's resolver does (``flights``'
converters; an end's airport code through a code -> position table made once per process
from airportsdata, or ``points.resolve_point`` for coordinates; the planner's defaults for
what a row leaves out) and keeps the rows that ``physics.direct_plans.surely_valid`` accepts.
Every other row, and any row whose cell is unreadable, an unknown code (close matches are
looked for only then), or a request the checks leave in doubt, is left to the per-row path
(``worker``), which gives the same error ``cruise-planner plan`` gives. :func:`plan_plain`
packs and plans the kept rows' model plans in one compiled call; :func:`result_table` makes
their result rows from the arrays.
"""

from dataclasses import dataclass
import functools
import time
from typing import Callable, Dict, List, Optional, Sequence, Tuple

from cruise_planner.airports import IATA_CODE
from cruise_planner.airports import ICAO_CODE
from cruise_planner.batch.flights import ID_COLUMN
from cruise_planner.batch.flights import OPTION_COLUMNS
from cruise_planner.batch.flights import parse_models
from cruise_planner.batch.fuel_columns import FUEL_PLAN_FIELDS
from cruise_planner.batch.fuel_columns import PROFILE_COLUMN
from cruise_planner.batch.output import SCHEMA
from cruise_planner.navdata import AIRWAY_OBJECTIVES
from cruise_planner.physics import layout as L
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.batch import BATCH_INTEGRATOR
from cruise_planner.physics.batch import plan_many
from cruise_planner.physics.direct_plans import DirectFlights
from cruise_planner.physics.direct_plans import pack_direct
from cruise_planner.physics.direct_plans import route_distances_m
from cruise_planner.physics.direct_plans import subset
from cruise_planner.physics.direct_plans import surely_valid
from cruise_planner.physics.earth_models import earth_model
from cruise_planner.physics.earth_models import MODEL_NAMES
from cruise_planner.physics.errors import PlanningError
from cruise_planner.physics.outputs import checked_series_mask
from cruise_planner.physics.outputs import PLANNED
from cruise_planner.physics.request import MAX_SAMPLE_INTERVAL_S
from cruise_planner.physics.request import MIN_SAMPLE_INTERVAL_S
from cruise_planner.physics.request import SEARCH_OBJECTIVES
from cruise_planner.physics.series import FIGURE_COUNT
from cruise_planner.physics.series import SUMMARY_FIGURES
from cruise_planner.physics.settings import PlannerSettings
from cruise_planner.physics.units import FOOT_M
from cruise_planner.physics.whole_flight_request import CRUISE_PROFILE
from cruise_planner.points import resolve_point
from cruise_planner.resolver import RequestDefaults
import numpy as np
import pyarrow as pa

#: Numeric columns of a plain row: column -> its default (None: the aircraft's).
_NUMBERS = {'mass_kg': None, 'cruise_altitude_m': None, 'mach': None, 'wind_east_mps': 0.0,
            'wind_north_mps': 0.0, 'isa_deviation_k': 0.0}
#: The columns a plain row may give.
PLAIN_COLUMNS = (ID_COLUMN, 'origin', 'destination', 'aircraft', 'earth_models', *_NUMBERS)

Position = Tuple[float, float, float]


@functools.lru_cache(maxsize=1)
def airport_positions() -> Dict[str, Position]:
    """Return {code: (lat deg, lon deg, elevation m)} of airportsdata's ICAO and IATA codes."""
    import airportsdata
    table: Dict[str, Position] = {}
    for codes, form in ((airportsdata.load('ICAO'), ICAO_CODE),
                        (airportsdata.load('IATA'), IATA_CODE)):
        for code, entry in codes.items():
            if form.match(code):
                # airportsdata gives the elevation in feet (as airports.airport reads it).
                table[code] = (float(entry['lat']), float(entry['lon']),
                               float(entry.get('elevation') or 0.0) * FOOT_M)
    return table


def warm_up() -> None:
    """Load what the plain rows need once per process: the airport table and PROJ."""
    airport_positions()
    route_distances_m(np.array([[45.7, 16.1]]), np.array([[51.5, -0.5]]))


def _end(text: object, field: str) -> Optional[Position]:
    # An end as points.resolve_point resolves it; None when it cannot (the per-row path says
    # why: an unknown code's close matches, bad coordinates).
    if not isinstance(text, str):
        return None
    stripped = text.strip()
    found = airport_positions().get(stripped.upper()) if len(stripped) in (3, 4) else None
    if found is not None:
        return found
    try:
        point = resolve_point(stripped, field)
    except PlanningError:
        return None
    return point.latitude_deg, point.longitude_deg, point.elevation_m or 0.0


@dataclass
class PlainFlights:
    """The plain rows of a chunk kept for the arrays: their rows, ids, models and flights."""

    rows: np.ndarray               # index of each in the chunk
    ids: List[str]
    models: List[Tuple[str, ...]]
    flights: DirectFlights


def defaults_allow_arrays(defaults: RequestDefaults, settings: PlannerSettings) -> bool:
    """Whether the planner's defaults make a plain row a direct rk4 cruise (else: per row)."""
    return (defaults.integrator == BATCH_INTEGRATOR
            and defaults.route_objective not in SEARCH_OBJECTIVES
            and defaults.route_objective not in AIRWAY_OBJECTIVES
            and MIN_SAMPLE_INTERVAL_S <= defaults.sample_interval_s <= MAX_SAMPLE_INTERVAL_S
            and settings.max_samples > 2)


def _plain_mask(table: pa.Table) -> np.ndarray:
    # Rows whose columns beyond PLAIN_COLUMNS are all empty.
    mask = np.ones(table.num_rows, dtype=bool)
    for name in table.column_names:
        if name in PLAIN_COLUMNS:
            continue
        values = table.column(name).to_pylist()
        mask &= np.array([value is None or (isinstance(value, str) and not value.strip())
                          for value in values], dtype=bool)
    return mask


def _models(cell, default, known):
    # The row's models as the resolver and the validation see them; None when in doubt.
    if cell in known:
        return known[cell]
    try:
        models = parse_models('earth_models', cell) or tuple(default)
    except PlanningError:
        models = None
    if models is not None and (not models or len(set(models)) != len(models)
                               or any(name not in MODEL_NAMES for name in models)):
        models = None
    if isinstance(cell, (str, type(None))):
        known[cell] = models
    return models


def _numbers(table, rows):
    # {column: values of the rows} with None for an empty cell; NaN marks an unreadable one.
    converted = {}
    for column, default in _NUMBERS.items():
        if column not in table.column_names:
            converted[column] = [default] * len(rows)
            continue
        convert = OPTION_COLUMNS[column][1]
        values = table.column(column).take(rows).to_pylist()
        out: List[Optional[float]] = []
        for value in values:
            try:
                number = convert(column, value)
            except PlanningError:
                number = float('nan')
            out.append(default if number is None else number)
        converted[column] = out
    return converted


def plain_flights(table: pa.Table, defaults: RequestDefaults, settings: PlannerSettings,
                  aircraft_named: Callable[[str], Aircraft]) -> PlainFlights:
    """Return the plain rows of a chunk that the arrays plan (every other: per row)."""
    candidates = np.flatnonzero(_plain_mask(table))
    cells = {name: (table.column(name).take(candidates).to_pylist()
                    if name in table.column_names else [None] * candidates.size)
             for name in ('origin', 'destination', 'aircraft', 'earth_models', ID_COLUMN)}
    numbers = _numbers(table, candidates)
    known_models: Dict[object, Optional[Tuple[str, ...]]] = {}
    known_aircraft: Dict[object, Optional[Aircraft]] = {}
    kept, ends, models, fleet, values = [], [], [], [], []
    for k in range(candidates.size):
        origin = _end(cells['origin'][k], 'origin')
        destination = _end(cells['destination'][k], 'destination')
        row_models = _models(cells['earth_models'][k], defaults.earth_models, known_models)
        name = cells['aircraft'][k]
        name = name.strip() if isinstance(name, str) and name.strip() else defaults.aircraft
        if name not in known_aircraft:
            try:
                known_aircraft[name] = aircraft_named(name)
            except PlanningError:
                known_aircraft[name] = None
        aircraft = known_aircraft[name]
        if origin is None or destination is None or row_models is None or aircraft is None:
            continue
        # resolver.resolve_inputs: the planner's level for its aircraft, the type's otherwise.
        if aircraft.name == str(defaults.aircraft).lower():
            level = (defaults.cruise_altitude_m, defaults.mach)
        else:
            level = (aircraft.typical_cruise_altitude_m, aircraft.typical_cruise_mach)
        row = [numbers[column][k] for column in _NUMBERS]
        mass, altitude, mach = row[0], row[1], row[2]
        values.append((aircraft.reference_mass_kg if mass is None else mass,
                       level[0] if altitude is None else altitude,
                       level[1] if mach is None else mach, *row[3:]))
        kept.append(k)
        ends.append(origin + destination)
        models.append(row_models)
        fleet.append(aircraft)
    ends_array = np.array(ends, dtype=float).reshape(-1, 6)
    numbers_array = np.array(values, dtype=float).reshape(-1, 6)
    flights = DirectFlights(
        ends_array[:, 0:2], ends_array[:, 3:5], numbers_array[:, 1], numbers_array[:, 2],
        numbers_array[:, 0], numbers_array[:, 3], numbers_array[:, 4], numbers_array[:, 5],
        ends_array[:, 2], ends_array[:, 5], fleet, defaults.sample_interval_s)
    has_flat = np.array([any(earth_model(name).plane for name in row_models)
                         for row_models in models], dtype=bool)
    valid = surely_valid(flights, has_flat, settings) if kept else np.zeros(0, dtype=bool)
    chosen = np.flatnonzero(valid)
    ids = [str(cells[ID_COLUMN][kept[k]]) for k in chosen]
    return PlainFlights(candidates[np.array(kept, dtype=np.int64)[chosen]], ids,
                        [models[k] for k in chosen], subset(flights, valid))


@dataclass
class PlainOutcome:
    """Per model plan of the plain flights: its flight (position), model, status, figures."""

    flight: np.ndarray
    models: List[str]
    status: np.ndarray
    figures: np.ndarray
    steps: np.ndarray
    seconds: float


def plan_plain(plain: PlainFlights, settings: PlannerSettings) -> PlainOutcome:
    """Pack and plan every model plan of the plain flights in one compiled call."""
    plans = [(flight, model) for flight, row_models in enumerate(plain.models)
             for model in row_models]
    count = len(plans)
    status = np.zeros(count, dtype=np.int64)
    figures = np.full((count, FIGURE_COUNT), np.nan)
    steps = np.zeros(count, dtype=np.int64)
    flight = np.array([index for index, _ in plans], dtype=np.int64)
    models = [model for _, model in plans]
    if not count:
        return PlainOutcome(flight, models, status, figures, steps, 0.0)
    checked = {aircraft.name: checked_series_mask(aircraft)
               for aircraft in {id(a): a for a in plain.flights.aircraft}.values()}
    packed = pack_direct(plain.flights, plans, settings, checked)
    started = time.perf_counter()
    plan_many(packed.initial_states, packed.params, packed.plan_tables, packed.table_bounds,
              L.EMPTY_FIELD_TABLE, packed.ends_rad, packed.checked_series,
              packed.empty_mass_kg, packed.sample_interval_s, settings.rk4_max_step_s,
              settings.max_samples, status, figures, steps)
    return PlainOutcome(flight, models, status, figures, steps,
                        time.perf_counter() - started)


def failed_rows(plain: PlainFlights, outcome: PlainOutcome) -> np.ndarray:
    """Return the chunk rows of the flights a model plan of which failed in the kernel."""
    return np.unique(plain.rows[outcome.flight[outcome.status != PLANNED]])


def result_table(plain: PlainFlights, outcome: PlainOutcome,
                 integrator: str) -> Tuple[pa.Table, np.ndarray]:
    """
    Return the result rows of the plain flights all of whose plans succeeded, and their rows.

    The second array is each result row's chunk row (for the chunk's order).
    """
    failed = np.zeros(len(plain.ids), dtype=bool)
    failed[outcome.flight[outcome.status != PLANNED]] = True
    keep = ~failed[outcome.flight]
    flight = outcome.flight[keep]
    flights = plain.flights
    figures = outcome.figures[keep]
    count = int(flight.size)
    great_circle_m, geodesic_m = route_distances_m(flights.origin_deg[flight],
                                                   flights.destination_deg[flight])
    figure = {name: figures[:, index] for index, name in enumerate(SUMMARY_FIGURES)}
    share_s = outcome.seconds / max(1, outcome.flight.size)
    columns: Dict[str, object] = {
        'flight_id': [plain.ids[index] for index in flight],
        'earth_model': [model for model, kept in zip(outcome.models, keep) if kept],
        'success': np.ones(count, dtype=bool), 'error': pa.nulls(count, pa.string()),
        'aircraft': [flights.aircraft[index].name for index in flight],
        'cruise_altitude_m': flights.altitude_m[flight], 'mach': flights.mach[flight],
        'initial_mass_kg': flights.mass_kg[flight], 'great_circle_distance_m': great_circle_m,
        'geodesic_distance_m': geodesic_m,
        'mean_true_airspeed_mps': figure['mean_airspeed_mps'],
        'integrator': [integrator] * count, 'step_count': outcome.steps[keep],
        'compute_time_s': np.full(count, share_s),
        'mean_bank_deg': np.degrees(figure['mean_bank_angle_rad']),
        'max_abs_bank_deg': np.degrees(figure['max_abs_bank_angle_rad'])}
    columns.update(figure)
    for name, kind in FUEL_PLAN_FIELDS:
        columns[name] = ([CRUISE_PROFILE] * count if name == PROFILE_COLUMN
                         else pa.nulls(count, kind))
    arrays = [pa.array(columns[name], type=SCHEMA.field(name).type)
              if not isinstance(columns[name], pa.Array) else columns[name]
              for name in SCHEMA.names]
    return pa.Table.from_arrays(arrays, schema=SCHEMA), plain.rows[flight]


def order_rows(tables: Sequence[pa.Table], rows: Sequence[np.ndarray]) -> pa.Table:
    """Return the tables as one, its rows in chunk order (a flight's models in their order)."""
    table = pa.concat_tables(tables)
    order = np.argsort(np.concatenate(rows), kind='stable')
    return table.take(pa.array(order))
