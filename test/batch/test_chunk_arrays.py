# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The plain rows of a chunk planned with arrays against the per-row path and the single plan.

The reference is the per-row path (``BatchContext.per_row``: every row through the CLI's
resolver, ``validate_request`` and ``batch.prepare``, as before the arrays) and, for the
packing, ``batch.prepare`` itself; the airports against ``airports.airport``. The schedule is
``testing.schedule``'s unique city pairs (codes of both kinds and coordinates, every Earth
model mix) with bad rows of every kind mixed in.
"""

from cruise_planner import airports
from cruise_planner import fleet
from cruise_planner.batch import chunk_arrays
from cruise_planner.batch.worker import BatchContext
from cruise_planner.batch.worker import plan_chunk
from cruise_planner.physics.batch import prepare
from cruise_planner.physics.direct_plans import pack_direct
from cruise_planner.physics.direct_plans import route_distances_m
from cruise_planner.physics.outputs import checked_series_mask
from cruise_planner.testing.schedule import unique_city_pairs
from geographiclib.geodesic import Geodesic
import numpy as np
import pyarrow as pa
import pytest

ZAGREB = '45.743,16.069'
LONDON = '51.470,-0.454'


def bad_rows():
    """Rows the per-row path refuses (or the kernel fails), each for another reason."""
    rows = [
        ('code', {'origin': 'ZZZZ'}), ('iata', {'destination': 'QQX'}),
        ('text', {'origin': 'not a point'}), ('empty_end', {'destination': ''}),
        ('coords', {'origin': '95.0,10.0'}), ('nan_mass', {'mass_kg': 'nan'}),
        ('word_mach', {'mach': 'fast'}), ('mmo', {'mach': '0.99'}),
        ('heavy', {'mass_kg': '1e7'}), ('light', {'mass_kg': '1000'}),
        ('ceiling', {'cruise_altitude_m': '16000'}), ('isa', {'isa_deviation_k': '80'}),
        ('gale', {'wind_east_mps': '400'}), ('type', {'aircraft': 'zz99'}),
        ('models', {'earth_models': 'flat,bogus'}), ('twice', {'earth_models': 'flat,flat'}),
        ('same_ends', {'destination': ZAGREB}),
        ('near', {'destination': '45.7431,16.0691'}),
        ('antipode', {'origin': '10,20', 'destination': '-10,-160'}),
        ('pole', {'origin': '80,0', 'destination': '80,179'}),
        ('flat_pole', {'origin': '75,0', 'destination': '70,120', 'earth_models': 'flat'}),
        ('thrust', {'aircraft': 'a388', 'cruise_altitude_m': '13000', 'mass_kg': '560000'}),
        # Valid, but it burns more fuel than the B747 carries: found in the compiled call.
        ('fuel', {'destination': '1.364,103.991', 'earth_models': 'rotating_sphere'}),
    ]
    return [{'flight_id': f'bad-{name}', 'origin': ZAGREB, 'destination': LONDON, **changes}
            for name, changes in rows]


def table_of(rows):
    """Return rows as a flights table, missing cells empty (as in a CSV)."""
    columns = dict.fromkeys(name for row in rows for name in row)
    return pa.table({name: [row.get(name, '') for row in rows] for name in columns})


def assert_rows_equal(table, expected):
    """
    Assert two result tables agree row by row.

    Exactly, but for the geodesic length (PROJ's against geographiclib's: the last bit) and
    the timing.
    """
    rows, expected_rows = table.to_pylist(), expected.to_pylist()
    assert len(rows) == len(expected_rows)
    for row, expected_row in zip(rows, expected_rows):
        assert (row.pop('compute_time_s') is None) == (
            expected_row.pop('compute_time_s') is None)
        length, expected_length = row.pop('geodesic_distance_m'), expected_row.pop(
            'geodesic_distance_m')
        assert row == expected_row
        if expected_length is None:
            assert length is None
        else:
            assert length == pytest.approx(expected_length, rel=1e-14, abs=0.0)


@pytest.fixture(scope='module')
def schedule():
    good = unique_city_pairs(42, 5)
    # Defaults too: a row without a type, mass or models; one in a wind, ISA +12 K.
    good += [{'flight_id': 'defaults', 'origin': 'ldza', 'destination': ' egll '},
             {'flight_id': 'windy', 'origin': 'LHR', 'destination': 'JFK', 'aircraft': 'B744',
              'wind_east_mps': '-30', 'wind_north_mps': '12.5', 'isa_deviation_k': '12',
              'earth_models': 'sphere,rotating_ellipsoid'}]
    rows = good + bad_rows()
    order = np.random.default_rng(3).permutation(len(rows))
    return [rows[index] for index in order], {row['flight_id'] for row in good}


@pytest.fixture(scope='module')
def context():
    return BatchContext.from_config()


def test_array_rows_equal_the_per_row_rows_with_the_same_errors(schedule, context):
    rows, good = schedule
    table = table_of(rows)
    arrays = plan_chunk(table, context)
    per_row = plan_chunk(table, BatchContext(context.defaults, context.settings, per_row=True))
    assert_rows_equal(arrays.table, per_row.table)
    assert (arrays.flights, arrays.failed_flights, arrays.plans) == (
        per_row.flights, per_row.failed_flights, per_row.plans)
    failed = {row['flight_id'] for row in arrays.table.to_pylist() if not row['success']}
    assert failed == {row['flight_id'] for row in bad_rows()}
    # The good rows took the arrays (not the per-row path behind them).
    plain = chunk_arrays.plain_flights(table, context.defaults, context.settings,
                                       fleet.fleet().aircraft_named)
    assert set(plain.ids) == good | {'bad-fuel'}


def test_packing_equals_prepare_for_every_model(schedule, context):
    rows, good = schedule
    plain = chunk_arrays.plain_flights(table_of(rows), context.defaults, context.settings,
                                       fleet.fleet().aircraft_named)
    plans = [(flight, model) for flight, models in enumerate(plain.models)
             for model in models]
    assert {model for _, model in plans} == {'flat', 'sphere', 'rotating_sphere',
                                             'rotating_ellipsoid'}
    checked = {a.name: checked_series_mask(a) for a in plain.flights.aircraft}
    packed = pack_direct(plain.flights, plans, context.settings, checked)
    for position, (flight, model) in enumerate(plans):
        aircraft = plain.flights.aircraft[flight]
        expected = prepare(plain.flights.request(flight, model), aircraft, model,
                           context.settings)
        table = packed.plan_tables[packed.table_bounds[position]:
                                   packed.table_bounds[position + 1]]
        np.testing.assert_array_equal(packed.params[position], expected.params)
        np.testing.assert_array_equal(table, expected.plan_table)
        np.testing.assert_array_equal(packed.initial_states[position], expected.initial_state)
        np.testing.assert_array_equal(packed.ends_rad[position], expected.ends_rad)
        np.testing.assert_array_equal(packed.checked_series[position],
                                      expected.checked_series)
        assert packed.empty_mass_kg[position] == expected.empty_mass_kg


@pytest.mark.parametrize('code', ['LDZA', 'EGLL', 'LHR', 'JFK', 'YSSY', 'SCL', 'KATL'])
def test_airport_table_equals_the_airport_look_up(code):
    found = airports.airport(code, 'origin')
    assert chunk_arrays.airport_positions()[code] == (found.latitude_deg, found.longitude_deg,
                                                      found.elevation_m)


def test_route_distances_equal_geographiclib():
    rng = np.random.default_rng(9)
    origin = np.column_stack([rng.uniform(-70, 70, 50), rng.uniform(-180, 180, 50)])
    destination = np.column_stack([rng.uniform(-70, 70, 50), rng.uniform(-180, 180, 50)])
    _, geodesic_m = route_distances_m(origin, destination)
    expected = [Geodesic.WGS84.Inverse(*a, *b, Geodesic.DISTANCE)['s12']
                for a, b in zip(origin, destination)]
    np.testing.assert_allclose(geodesic_m, expected, rtol=1e-13)
