# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Batch rows without a cluster: the flights file, a row as the CLI's options, the result rows.

The reference of every result row is ``cruise-planner plan --json`` run (in this process) with
the options a person would type for that flight; the option names here are the CLI's, written
out independently of the batch's column table.
"""

from datetime import datetime, timezone
import json
import math
import os

from cruise_planner import cli
from cruise_planner.batch import flights as batch_flights
from cruise_planner.batch.flights import check_flights_file
from cruise_planner.batch.flights import FlightsFileError
from cruise_planner.batch.flights import read_chunks
from cruise_planner.batch.fuel_columns import FUEL_PLAN_COLUMNS
from cruise_planner.batch.output import SCHEMA
from cruise_planner.batch.worker import BatchContext
from cruise_planner.batch.worker import plan_chunk
from cruise_planner.testing.flights import write_flights
from cruise_planner.weather.synthetic import write_jet_stream_file
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

#: Column -> the `cruise-planner plan` option of the same meaning.
CLI_OPTIONS = {
    'origin': '--origin', 'destination': '--destination', 'aircraft': '--aircraft',
    'mass_kg': '--mass-kg', 'cruise_altitude_m': '--altitude-m', 'mach': '--mach',
    'earth_models': '--models', 'wind_east_mps': '--wind-east-mps',
    'wind_north_mps': '--wind-north-mps', 'isa_deviation_k': '--isa-deviation-k',
    'weather': '--weather', 'departure_time': '--departure-time',
    'route_objective': '--route-objective', 'route': '--route', 'cost_index': '--cost-index',
    'cruise_levels': '--levels', 'level_rule': '--level-rule',
    'min_step_interval_min': '--min-step-interval-min'}
ZAGREB = '45.743,16.069'
LONDON = '51.470,-0.454'
LAGOS = '6.577,3.321'
SINGAPORE = '1.364,103.991'
#: Summary keys that are not the same computation in both paths (a timing).
TIMING_KEYS = ('compute_time_s',)
RELATIVE = 1e-9


def cli_plan(capsys, row, options=CLI_OPTIONS):
    """Run `cruise-planner plan --json` for a row's options; (exit code, JSON or stderr)."""
    arguments = ['plan', '--json'] + [f'{options[name]}={value}'
                                      for name, value in row.items()
                                      if name in options and value != '']
    code = cli.main(arguments)
    out, err = capsys.readouterr()
    return code, (json.loads(out) if code == 0 else err.strip())


def table_of(rows):
    """Return rows (dicts of text) as a flights table, missing cells empty, as in a CSV."""
    columns = dict.fromkeys(name for row in rows for name in row)
    return pa.table({name: [row.get(name, '') for row in rows] for name in columns})


def rows_of(table):
    """Return {(flight_id, earth_model): row dict} of a result table."""
    return {(row['flight_id'], row['earth_model']): row for row in table.to_pylist()}


def assert_row_equals_summary(row, summary):
    """Assert a batch row and a plan --json summary agree on every key (1e-9 relative)."""
    assert row['success'] and row['error'] is None
    assert set(summary) == (set(SCHEMA.names) - {'flight_id', 'success', 'error'}
                            - set(FUEL_PLAN_COLUMNS))
    for key, expected in summary.items():
        if key in TIMING_KEYS:
            continue
        value = row[key]
        if isinstance(expected, float):
            assert value == pytest.approx(expected, rel=RELATIVE, abs=1e-12), key
        else:
            assert value == expected, key


@pytest.fixture(scope='module')
def context():
    return BatchContext.from_config()


@pytest.fixture(scope='module')
def jet(tmp_path_factory):
    return write_jet_stream_file(tmp_path_factory.mktemp('batch_weather') / 'jet.grib2')


def good_rows(jet):
    """Flights of every kind the batch plans: aircraft, models, wind, ISA, a weather file."""
    return [
        {'flight_id': 'seed', 'origin': ZAGREB, 'destination': LONDON},
        {'flight_id': 'a320_all', 'origin': ZAGREB, 'destination': LONDON, 'aircraft': 'A320',
         'mass_kg': '66000', 'mach': '0.78',
         'earth_models': 'flat,sphere,rotating_sphere,rotating_ellipsoid'},
        {'flight_id': 'windy', 'origin': ZAGREB, 'destination': LONDON, 'mass_kg': '300000',
         'cruise_altitude_m': '10500', 'wind_east_mps': '-25', 'wind_north_mps': '7.5',
         'isa_deviation_k': '8', 'earth_models': 'sphere,rotating_sphere'},
        {'flight_id': 'jet', 'origin': ZAGREB, 'destination': LONDON, 'weather': str(jet),
         'departure_time': '2017-10-18T13:30Z'},
        {'flight_id': 'lagos', 'origin': LONDON, 'destination': LAGOS, 'aircraft': 'b744',
         'earth_models': 'rotating_ellipsoid,rotating_sphere'},
        {'flight_id': 'econ', 'origin': ZAGREB, 'destination': LONDON, 'aircraft': 'a320',
         'mass_kg': '60000', 'cost_index': '5', 'earth_models': 'rotating_sphere'},
    ]


def bad_rows():
    """Flights that must fail alone, each with the option that makes it fail."""
    return [
        {'flight_id': 'code', 'origin': 'ZZZZ9', 'destination': LONDON},
        {'flight_id': 'aircraft', 'origin': ZAGREB, 'destination': LONDON,
         'aircraft': 'zz99'},
        {'flight_id': 'nan_mass', 'origin': ZAGREB, 'destination': LONDON, 'mass_kg': 'nan'},
        {'flight_id': 'mmo', 'origin': ZAGREB, 'destination': LONDON, 'mach': '0.99'},
        {'flight_id': 'cost_index', 'origin': ZAGREB, 'destination': LONDON,
         'cost_index': '1000'},
        {'flight_id': 'same_ends', 'origin': ZAGREB, 'destination': ZAGREB},
        {'flight_id': 'model', 'origin': ZAGREB, 'destination': LONDON,
         'earth_models': 'flat,bogus'},
        # Valid, but it burns more fuel than the B747 carries: found in the compiled call.
        {'flight_id': 'fuel', 'origin': ZAGREB, 'destination': SINGAPORE,
         'earth_models': 'rotating_sphere'},
    ]


def test_rows_equal_plan_json(context, jet, capsys):
    rows = good_rows(jet)
    result = plan_chunk(table_of(rows), context)
    assert (result.flights, result.failed_flights) == (len(rows), 0)
    planned = rows_of(result.table)
    for row in rows:
        code, data = cli_plan(capsys, row)
        assert code == 0, data
        assert set(data['models']) == {model for flight, model in planned
                                       if flight == row['flight_id']}
        for model, entry in data['models'].items():
            assert_row_equals_summary(planned[(row['flight_id'], model)], entry['summary'])
    assert result.plans == len(planned) == 13


def test_bad_rows_fail_alone_with_the_message_of_plan(context, jet, capsys):
    rows = bad_rows() + good_rows(jet)[:2]
    result = plan_chunk(table_of(rows), context)
    table = rows_of(result.table)
    assert result.failed_flights == len(bad_rows())
    for row in bad_rows():
        mine = [entry for (flight, _), entry in table.items() if flight == row['flight_id']]
        assert mine and all(not entry['success'] for entry in mine)
        errors = {entry['error'] for entry in mine}
        assert len(errors) == 1
        error = errors.pop()
        assert all(entry['flight_time_s'] is None for entry in mine)
        code, message = cli_plan(capsys, row)
        assert code == 2
        assert message == f'cruise-planner: error: {error}'
    assert [entry['earth_model'] for (flight, _), entry in table.items()
            if flight == 'model'] == ['flat', 'bogus']
    for row in good_rows(jet)[:2]:
        assert all(entry['success'] and math.isfinite(entry['fuel_burned_kg'])
                   for (flight, _), entry in table.items() if flight == row['flight_id'])


def test_airport_codes_and_waypoints_are_planned_as_plan_plans_them(context, capsys):
    # Codes for the ends, a waypoint and a step climb at another: the row's summaries are
    # those of `plan --origin LDZA --via LOWW --via EDDF:12000 --destination EGLL`.
    rows = [{'flight_id': 'route', 'origin': 'LDZA', 'destination': 'EGLL',
             'via': 'LOWW EDDF:12000', 'earth_models': 'flat,rotating_sphere'},
            {'flight_id': 'bad-via', 'origin': 'LDZA', 'destination': 'EGLL',
             'via': 'LOWW ZZZZ9'},
            {'flight_id': 'direct', 'origin': 'LDZA', 'destination': 'EGLL', 'via': ''}]
    table = rows_of(plan_chunk(table_of(rows), context).table)
    arguments = ['plan', '--json', '--origin=LDZA', '--destination=EGLL', '--via=LOWW',
                 '--via=EDDF:12000', '--models=flat,rotating_sphere']
    assert cli.main(arguments) == 0
    expected = json.loads(capsys.readouterr().out)
    for model, entry in expected['models'].items():
        assert_row_equals_summary(table[('route', model)], entry['summary'])
    assert cli.main(arguments[:4] + ['--via=LOWW', '--via=ZZZZ9']) == 2
    message = capsys.readouterr().err.strip()
    errors = {entry['error'] for (flight, _), entry in table.items() if flight == 'bad-via'}
    assert len(errors) == 1 and message == f'cruise-planner: error: {errors.pop()}'
    assert message.startswith('cruise-planner: error: via[1]')
    assert all(entry['success'] for (flight, _), entry in table.items() if flight == 'direct')


def test_a_route_objective_is_searched_and_flown_as_plan_does(context, jet, capsys):
    # The compiled batch flies great circles: a searched track takes plan's own path.
    rows = [{'flight_id': 'searched', 'origin': ZAGREB, 'destination': LONDON,
             'weather': str(jet), 'route_objective': 'time', 'earth_models': 'rotating_sphere'},
            {'flight_id': 'direct', 'origin': ZAGREB, 'destination': LONDON,
             'weather': str(jet), 'earth_models': 'rotating_sphere'},
            {'flight_id': 'unknown', 'origin': ZAGREB, 'destination': LONDON,
             'route_objective': 'shortest'}]
    table = rows_of(plan_chunk(table_of(rows), context).table)
    for row in rows[:2]:
        code, data = cli_plan(capsys, row)
        assert code == 0, data
        assert_row_equals_summary(table[(row['flight_id'], 'rotating_sphere')],
                                  data['models']['rotating_sphere']['summary'])
    assert (table[('searched', 'rotating_sphere')]['flight_time_s']
            < table[('direct', 'rotating_sphere')]['flight_time_s'])
    errors = {entry['error'] for (flight, _), entry in table.items() if flight == 'unknown'}
    assert len(errors) == 1 and errors.pop().startswith('route_objective: ')


def test_typed_parquet_and_text_csv_give_the_same_rows(context, tmp_path):
    rows = [{'flight_id': 'a', 'origin': ZAGREB, 'destination': LONDON, 'mass_kg': '290000',
             'mach': '0.88', 'departure_time': '2026-12-15T06:30Z'},
            {'flight_id': 'b', 'origin': LONDON, 'destination': ZAGREB, 'mass_kg': '',
             'mach': '', 'departure_time': ''}]
    csv_file = write_flights(tmp_path / 'f.csv', rows)
    typed = pa.table({
        'flight_id': ['a', 'b'], 'origin': [ZAGREB, LONDON], 'destination': [LONDON, ZAGREB],
        'mass_kg': pa.array([290000.0, None]), 'mach': pa.array([0.88, None]),
        'departure_time': pa.array([datetime(2026, 12, 15, 6, 30, tzinfo=timezone.utc), None],
                                   pa.timestamp('ms', tz='UTC'))})
    pq.write_table(typed, tmp_path / 'f.parquet')
    tables = []
    for path in (csv_file, tmp_path / 'f.parquet'):
        chunk = next(read_chunks(check_flights_file(str(path)), 10))
        tables.append(plan_chunk(chunk, context).table.drop_columns(list(TIMING_KEYS)))
    assert tables[0].equals(tables[1])
    assert all(tables[0].column('success').to_pylist())


@pytest.mark.parametrize('suffix', ['.csv', '.parquet'])
def test_the_file_check_finds_missing_unknown_and_repeated(tmp_path, suffix):
    def check(rows, columns=None):
        path = write_flights(tmp_path / f'flights{suffix}', rows, columns)
        with pytest.raises(FlightsFileError) as caught:
            check_flights_file(str(path))
        return str(caught.value)

    flight = {'flight_id': 'F1', 'origin': ZAGREB, 'destination': LONDON}
    assert "missing column 'destination'" in check([flight], ['flight_id', 'origin'])
    assert "unknown column 'mass'" in check([dict(flight, mass='1')])
    text = check([flight, dict(flight, flight_id='F2'), dict(flight)])
    assert "flight_id: 'F1' is on rows 1 and 3; ids must be unique" in text
    assert 'flight_id: row 2 is empty' in check([flight, dict(flight, flight_id='')])
    good = write_flights(tmp_path / f'good{suffix}', [flight, dict(flight, flight_id='F2')])
    assert check_flights_file(str(good)).row_count == 2


def test_a_bad_file_is_exit_2_before_any_work(tmp_path, capsys):
    path = write_flights(tmp_path / 'flights.csv',
                         [{'flight_id': 'F1', 'origin': ZAGREB, 'destination': LONDON}] * 2)
    out = tmp_path / 'results.parquet'
    assert cli.main(['batch', str(path), '--out', str(out)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and 'is on rows 1 and 2; ids must be unique' in err[0]
    assert not os.path.exists(out)
    assert cli.main(['batch', str(tmp_path / 'flights.txt'), '--out', str(out)]) == 2
    assert 'expected a .csv or .parquet flights file' in capsys.readouterr().err


def test_chunks_are_full_and_skip_the_done_ids(tmp_path):
    rows = [{'flight_id': f'F{index}', 'origin': ZAGREB, 'destination': LONDON}
            for index in range(25)]
    for suffix in ('.csv', '.parquet'):
        flights = check_flights_file(str(write_flights(tmp_path / f'f{suffix}', rows)))
        skip = {f'F{index}' for index in range(0, 25, 3)}
        chunks = list(read_chunks(flights, 5, skip_ids=skip))
        ids = [flight_id for chunk in chunks for flight_id in chunk.column('flight_id')
               .to_pylist()]
        assert ids == [row['flight_id'] for row in rows if row['flight_id'] not in skip]
        assert [len(chunk) for chunk in chunks] == [5, 5, 5, 1]


def test_every_optional_column_is_a_cli_option():
    # The batch's columns are the CLI's options: each has its `plan` option here.
    assert set(batch_flights.OPTION_COLUMNS) | {'origin', 'destination'} == set(CLI_OPTIONS)


def test_a_spreadsheet_csv_with_a_byte_order_mark_is_read(tmp_path):
    path = tmp_path / 'excel.csv'
    path.write_bytes(b'\xef\xbb\xbfflight_id,origin,destination\r\nA,"45.7,16.0","51.4,-0.4"\r\n')
    flights = check_flights_file(str(path))
    assert flights.columns == ('flight_id', 'origin', 'destination')
    assert next(read_chunks(flights, 10)).to_pylist() == [
        {'flight_id': 'A', 'origin': '45.7,16.0', 'destination': '51.4,-0.4'}]


def test_a_route_string_column_is_planned_as_plan_route_plans_it(context, capsys):
    # The route column is `plan --route`: its airways expanded, its errors the same.
    route = 'LDZA DCT TELSI UL608 TGO UM150 KOK UL607 KONAN DCT EGLL'
    rows = [{'flight_id': 'airways', 'origin': 'LDZA', 'destination': 'EGLL', 'route': route,
             'earth_models': 'rotating_sphere'},
            {'flight_id': 'bad', 'origin': 'LDZA', 'destination': 'EGLL',
             'route': 'LDZA DCT TELSI UL608 KONAN DCT EGLL'}]
    table = rows_of(plan_chunk(table_of(rows), context).table)
    code, data = cli_plan(capsys, rows[0])
    assert code == 0, data
    assert data['route']['route_string'] == 'M090S1100 ' + route
    assert_row_equals_summary(table[('airways', 'rotating_sphere')],
                              data['models']['rotating_sphere']['summary'])
    code, message = cli_plan(capsys, rows[1])
    errors = {entry['error'] for (flight, _), entry in table.items() if flight == 'bad'}
    assert code == 2 and message == f'cruise-planner: error: {errors.pop()}'
    assert "route_string: token 5 'KONAN'" in message
