# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The flights file of a batch: one flight a row, the options of ``cruise-planner plan`` as columns.

Columns: ``flight_id`` (required, unique), ``origin`` and ``destination`` (required, as
``plan --origin``: an airport code, ``LAT,LON`` in decimal degrees or field-15 coordinates);
optional ``via`` (the waypoints, separated by spaces, each as ``plan --via``:
``POINT[:ALTITUDE_M[:MACH]]``), ``aircraft``, ``mass_kg``, ``cruise_altitude_m``, ``mach``,
``earth_models`` (comma-separated), ``wind_east_mps``, ``wind_north_mps``, ``isa_deviation_k``,
``weather`` (a GRIB2 or NetCDF file, as ``plan --weather``), ``departure_time`` (UTC, e.g.
``2017-10-18T12:00Z``), ``route_objective`` (as ``plan --route-objective``), ``route`` (a
field-15 route string, as ``plan --route``, through bluesky-navdata's airways),
``cost_index`` (kg/min, as ``plan --cost-index``), ``cruise_levels``, ``level_rule`` and
``min_step_interval_min`` (as ``plan --levels``, ``--level-rule``,
``--min-step-interval-min``); the whole
flight's (:data:`WHOLE_FLIGHT_COLUMNS`, as ``plan --profile complete`` and its options):
``flight_profile`` (``cruise`` or ``complete``), ``payload_kg`` or ``zero_fuel_mass_kg``,
``alternate`` (an airport code or point, as ``plan --alternate``; its errors name the request
field ``alternate_id``, as the CLI's do), ``extra_fuel_kg``, ``climb_cas_kt``, ``climb_mach``,
``descent_mach``, ``descent_cas_kt``, ``taxi_out_min``, ``contingency_percent``,
``origin_elevation_m`` and ``destination_elevation_m``. An empty CSV
cell or a Parquet null is an option not given: the CLI's default. CSV cells are read as text,
so that ``nan`` is a NaN (which the validation rejects, naming the field) and an empty cell a
default.

- :func:`check_flights_file` checks the whole file before any work is done: its format, its
  columns (a required one missing, an unknown one) and its flight ids (empty, repeated);
  FlightsFileError (the CLI's exit code 2) otherwise.
- :func:`read_chunks` yields the rows in chunks (pyarrow tables, ``flight_id`` as text).
- :func:`request_of_row` turns one row into RequestInputs for ``resolver.resolve_inputs`` (the
  CLI's resolver), raising InvalidRequest naming the column at fault; :data:`OPTION_COLUMNS`
  maps each optional column to its RequestInputs field, one line per column, and
  :data:`WHOLE_FLIGHT_COLUMNS` the whole flight's to its WholeFlightInputs field.
"""

import csv
from dataclasses import dataclass
from datetime import datetime, timezone
import os
from typing import Callable, Dict, Iterator, Mapping, Optional, Set, Tuple

from cruise_planner.physics.earth_models import MODEL_NAMES
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.resolver import RequestInputs
from cruise_planner.resolver import WaypointInput
from cruise_planner.resolver import WholeFlightInputs
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.csv as pa_csv
import pyarrow.parquet as pq

ID_COLUMN = 'flight_id'
#: Columns every flights file has.
REQUIRED_COLUMNS = (ID_COLUMN, 'origin', 'destination')
#: Waypoints between origin and destination, separated by spaces (``plan --via`` each).
VIA_COLUMN = 'via'
WEATHER_COLUMN = 'weather'
FORMAT_CSV = 'csv'
FORMAT_PARQUET = 'parquet'
_SUFFIXES = {'.csv': FORMAT_CSV, '.parquet': FORMAT_PARQUET, '.pq': FORMAT_PARQUET}
#: Bytes of CSV text pyarrow parses at a time.
_CSV_BLOCK_BYTES = 1 << 20
_SHOWN = 40


class FlightsFileError(ValueError):
    """The flights file cannot be planned at all (format, columns, ids): one line."""


def _shown(value):
    text = str(value)
    return repr(text if len(text) <= _SHOWN else text[:_SHOWN] + '...')


def _cell_text(value):
    """Return a cell as stripped text, '' for an empty or null cell."""
    if value is None:
        return ''
    return str(value).strip()


def _number(column, value):
    if value is None or (isinstance(value, str) and not value.strip()):
        return None
    if isinstance(value, bool):
        raise InvalidRequest(column, f'must be a number, got {value!r}')
    if isinstance(value, (int, float)):
        return float(value)
    try:
        return float(str(value).strip())
    except ValueError:
        raise InvalidRequest(column, f'must be a number, got {_shown(value)}') from None


def _text(column, value):
    return _cell_text(value) or None


def _point(column, value):
    # The resolver reads the text (airport code, LAT,LON, field 15) and names the column.
    text = _cell_text(value)
    if not text:
        raise InvalidRequest(column, 'must be given: an airport code, LAT,LON in decimal '
                             'degrees or field-15 coordinates such as 4630N01030E')
    return text


def _waypoints(value):
    return tuple(WaypointInput(text=text) for text in _cell_text(value).split())


def parse_models(column: str, value: object) -> Optional[Tuple[str, ...]]:
    """Return the Earth models of a comma-separated cell (None when empty)."""
    text = _cell_text(value)
    if not text:
        return None
    names = tuple(name.strip() for name in text.split(',') if name.strip())
    if not names:
        raise InvalidRequest(column, f'expected a comma-separated list of '
                             f'{", ".join(MODEL_NAMES)}, got {_shown(text)}')
    return names


def _utc_time_s(column, value):
    if value is None or (isinstance(value, str) and not value.strip()):
        return None
    if isinstance(value, datetime):
        moment = value
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        return float(value)
    else:
        text = str(value).strip()
        if text[-1:] in ('Z', 'z'):
            text = text[:-1] + '+00:00'
        try:
            moment = datetime.fromisoformat(text)
        except ValueError:
            raise InvalidRequest(column, 'expected a UTC time such as 2017-10-18T12:00Z, got '
                                 f'{_shown(value)}') from None
    if moment.tzinfo is None:
        moment = moment.replace(tzinfo=timezone.utc)
    return moment.timestamp()


def _weather_id(column, value):
    # As `plan --weather FILE`: the field is named after the file.
    text = _cell_text(value)
    return os.path.basename(text) if text else None


#: Optional columns: column -> (RequestInputs field, converter(column, cell) -> value or None).
OPTION_COLUMNS: Dict[str, Tuple[str, Callable]] = {
    'aircraft': ('aircraft', _text),
    'mass_kg': ('mass_kg', _number),
    'cruise_altitude_m': ('cruise_altitude_m', _number),
    'mach': ('mach', _number),
    'earth_models': ('earth_models', parse_models),
    'wind_east_mps': ('wind_east_mps', _number),
    'wind_north_mps': ('wind_north_mps', _number),
    'isa_deviation_k': ('isa_deviation_k', _number),
    'departure_time': ('departure_unix_time_s', _utc_time_s),
    WEATHER_COLUMN: ('weather_id', _weather_id),
    'route_objective': ('route_objective', _text),
    'route': ('route_string', _text),
    'cost_index': ('cost_index_kg_per_min', _number),
    'cruise_levels': ('cruise_levels', _text),
    'level_rule': ('level_rule', _text),
    'min_step_interval_min': ('min_step_interval_min', _number),
}
#: The whole flight's columns: column -> (WholeFlightInputs field, converter), as OPTION_COLUMNS.
WHOLE_FLIGHT_COLUMNS: Dict[str, Tuple[str, Callable]] = {
    'flight_profile': ('flight_profile', _text),
    'payload_kg': ('payload_kg', _number),
    'zero_fuel_mass_kg': ('zero_fuel_mass_kg', _number),
    'alternate': ('alternate', _text),
    'extra_fuel_kg': ('extra_fuel_kg', _number),
    'climb_cas_kt': ('climb_cas_kt', _number),
    'climb_mach': ('climb_mach', _number),
    'descent_mach': ('descent_mach', _number),
    'descent_cas_kt': ('descent_cas_kt', _number),
    'taxi_out_min': ('taxi_out_min', _number),
    'contingency_percent': ('contingency_percent', _number),
    'origin_elevation_m': ('origin_elevation_m', _number),
    'destination_elevation_m': ('destination_elevation_m', _number),
}
#: Every column a flights file may have.
COLUMNS = (*REQUIRED_COLUMNS, VIA_COLUMN, *OPTION_COLUMNS, *WHOLE_FLIGHT_COLUMNS)


def request_of_row(row: Mapping[str, object]) -> RequestInputs:
    """
    Return the RequestInputs of one row (a mapping of column to cell).

    Raises InvalidRequest naming the column whose cell cannot be read (the resolver and the
    validation check the values themselves).
    """
    given = {'origin_point': _point('origin', row.get('origin')),
             'destination_point': _point('destination', row.get('destination')),
             'via': _waypoints(row.get(VIA_COLUMN))}
    for column, (field, convert) in OPTION_COLUMNS.items():
        value = convert(column, row.get(column))
        if value is not None:
            given[field] = value
    whole_flight = {}
    for column, (field, convert) in WHOLE_FLIGHT_COLUMNS.items():
        value = convert(column, row.get(column))
        if value is not None:
            whole_flight[field] = value
    if whole_flight:
        given['whole_flight'] = WholeFlightInputs(**whole_flight)
    return RequestInputs(**given)


def weather_path(row: Mapping[str, object]) -> Optional[str]:
    """Return the weather file a row names, as an absolute path (None when it names none)."""
    text = _cell_text(row.get(WEATHER_COLUMN))
    return os.path.abspath(text) if text else None


@dataclass(frozen=True)
class FlightsFile:
    """A checked flights file: where it is, its format and columns, how many rows."""

    path: str
    file_format: str
    columns: Tuple[str, ...]
    row_count: int


def _format_of(path):
    suffix = os.path.splitext(path)[1].lower()
    if suffix not in _SUFFIXES:
        raise FlightsFileError(f'{path}: expected a .csv or .parquet flights file')
    return _SUFFIXES[suffix]


def _csv_header(path):
    # utf-8-sig: a spreadsheet's CSV may start with a byte-order mark (pyarrow skips it too).
    with open(path, newline='', encoding='utf-8-sig') as stream:
        try:
            return tuple(next(csv.reader(stream)))
        except StopIteration:
            raise FlightsFileError(f'{path}: empty file, expected a header line with '
                                   f'{", ".join(REQUIRED_COLUMNS)}') from None


def _open_csv(path, columns, include=None):
    return pa_csv.open_csv(
        path, read_options=pa_csv.ReadOptions(block_size=_CSV_BLOCK_BYTES),
        convert_options=pa_csv.ConvertOptions(
            column_types={name: pa.string() for name in columns},
            include_columns=list(include or columns), strings_can_be_null=False))


def _ids_as_text(array, path):
    if pa.types.is_string(array.type) or pa.types.is_large_string(array.type):
        return array
    if pa.types.is_integer(array.type):
        return pc.cast(array, pa.string())
    raise FlightsFileError(f'{path}: {ID_COLUMN}: must be text or integers, got {array.type}')


def _check_columns(path, columns):
    repeated = sorted({name for name in columns if columns.count(name) > 1})
    if repeated:
        raise FlightsFileError(f'{path}: column {repeated[0]!r} appears more than once')
    missing = [name for name in REQUIRED_COLUMNS if name not in columns]
    if missing:
        raise FlightsFileError(f'{path}: missing column {missing[0]!r}; a flights file has '
                               f'{", ".join(REQUIRED_COLUMNS)} and optionally '
                               f'{", ".join(COLUMNS[len(REQUIRED_COLUMNS):])}')
    unknown = [name for name in columns if name not in COLUMNS]
    if unknown:
        raise FlightsFileError(f'{path}: unknown column {_shown(unknown[0])}; known: '
                               f'{", ".join(COLUMNS)}')


def _check_ids(path, ids):
    if ids.null_count:
        row = ids.is_null().to_pylist().index(True) + 1
        raise FlightsFileError(f'{path}: {ID_COLUMN}: row {row} has none; every flight needs '
                               'an id')
    blank = pc.equal(pc.utf8_trim_whitespace(ids), '')
    if pc.any(blank).as_py():
        row = blank.to_pylist().index(True) + 1
        raise FlightsFileError(f'{path}: {ID_COLUMN}: row {row} is empty; every flight needs '
                               'an id')
    if len(pc.unique(ids)) == len(ids):
        return
    first_row = {}
    for row, flight_id in enumerate(ids.to_pylist(), start=1):
        if flight_id in first_row:
            raise FlightsFileError(f'{path}: {ID_COLUMN}: {_shown(flight_id)} is on rows '
                                   f'{first_row[flight_id]} and {row}; ids must be unique')
        first_row[flight_id] = row


def check_flights_file(path: str) -> FlightsFile:
    """Check a flights file as a whole (format, columns, ids); FlightsFileError otherwise."""
    file_format = _format_of(path)
    if not os.path.isfile(path):
        raise FlightsFileError(f'{path}: no such file')
    try:
        if file_format == FORMAT_CSV:
            columns = _csv_header(path)
            _check_columns(path, columns)
            ids = _open_csv(path, columns, [ID_COLUMN]).read_all().column(ID_COLUMN)
        else:
            columns = tuple(pq.ParquetFile(path).schema_arrow.names)
            _check_columns(path, columns)
            ids = pq.read_table(path, columns=[ID_COLUMN]).column(ID_COLUMN)
    except (pa.ArrowException, UnicodeDecodeError, csv.Error) as error:
        raise FlightsFileError(f'{path}: cannot read it as {file_format}: '
                               f'{str(error).splitlines()[0]}') from None
    ids = _ids_as_text(ids.combine_chunks(), path)
    _check_ids(path, ids)
    return FlightsFile(path, file_format, columns, len(ids))


def _with_text_ids(table, path):
    position = table.schema.get_field_index(ID_COLUMN)
    return table.set_column(position, ID_COLUMN,
                            _ids_as_text(table.column(ID_COLUMN).combine_chunks(), path))


def read_chunks(flights: FlightsFile, chunk_rows: int,
                skip_ids: Optional[Set[str]] = None) -> Iterator[pa.Table]:
    """
    Yield the file's rows in tables of chunk_rows rows (the last may be shorter).

    Rows whose flight id is in ``skip_ids`` are left out (the chunks stay full).
    """
    if flights.file_format == FORMAT_CSV:
        batches = _open_csv(flights.path, flights.columns)
    else:
        batches = pq.ParquetFile(flights.path).iter_batches(batch_size=chunk_rows)
    skipped = pa.array(sorted(skip_ids), pa.string()) if skip_ids else None
    pending, pending_rows = [], 0
    for batch in batches:
        table = _with_text_ids(pa.Table.from_batches([batch]), flights.path)
        if skipped is not None:
            table = table.filter(pc.invert(pc.is_in(table.column(ID_COLUMN),
                                                    value_set=skipped)))
        pending.extend(table.to_batches())
        pending_rows += table.num_rows
        while pending_rows >= chunk_rows:
            table = pa.Table.from_batches(pending)
            yield table.slice(0, chunk_rows)
            rest = table.slice(chunk_rows)
            pending, pending_rows = rest.to_batches(), rest.num_rows
    if pending_rows:
        yield pa.Table.from_batches(pending)
