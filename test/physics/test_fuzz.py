# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Property-based fuzzing of the physics ``plan()`` with hypothesis.

Whatever the request (floats including NaN, +/-inf, huge and subnormal values, values of the
wrong type, arbitrary strings and Earth model lists): ``plan`` either raises PlanningError or
returns a plan whose every series and summary figure is finite and whose rotating_sphere
flight arrives within 1 km of the destination. The aircraft name goes through
fleet.load_aircraft, as the node and the CLI do.

Derandomized (the same examples in every run, no example database) and without deadlines, so
CI is reproducible; the sample cap of the settings bounds the work of every example.
"""

import dataclasses
import math
import time

from cruise_planner.config import load_planner_defaults
from cruise_planner.fleet import load_aircraft
from cruise_planner.physics import MODEL_NAMES
from cruise_planner.physics import plan
from cruise_planner.physics import PlannerSettings
from cruise_planner.physics import PlanningError
from cruise_planner.physics import RouteRequest
from cruise_planner.physics import TRAJECTORY_FIELDS
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.request import INTEGRATORS
from hypothesis import example
from hypothesis import given
from hypothesis import HealthCheck
from hypothesis import settings
from hypothesis import strategies as st
import numpy as np
import pytest

#: Cap on samples per trajectory in the fuzzed plans: bounds the time of any one example.
MAX_SAMPLES = 20000
SETTINGS = dataclasses.replace(PlannerSettings.from_parameters(load_planner_defaults()),
                               max_samples=MAX_SAMPLES)
ARRIVAL_TOLERANCE_M = 1000.0
FUZZ = settings(max_examples=400, derandomize=True, database=None, deadline=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
                print_blob=True)

FLOAT_FIELDS = ('origin_latitude_deg', 'origin_longitude_deg', 'destination_latitude_deg',
                'destination_longitude_deg', 'cruise_altitude_m', 'mach', 'mass_kg',
                'wind_east_mps', 'wind_north_mps', 'sample_interval_s')
TEXT_FIELDS = ('aircraft', 'earth_models', 'integrator', 'route_id')

#: Values a well-meaning client might send, per field.
SENSIBLE = {
    'origin_latitude_deg': st.floats(-70.0, 70.0),
    'origin_longitude_deg': st.floats(-180.0, 180.0),
    'destination_latitude_deg': st.floats(-70.0, 70.0),
    'destination_longitude_deg': st.floats(-180.0, 180.0),
    # Airliner cruise: low and slow over 10,000 km needs more fuel than a 747 carries, which
    # the planner refuses (INFEASIBLE); the wild values below still cover the whole range.
    'cruise_altitude_m': st.floats(8000.0, 12500.0),
    'mach': st.floats(0.7, 0.9),
    'mass_kg': st.floats(178756.0, 396893.0),
    'wind_east_mps': st.floats(-80.0, 80.0),
    'wind_north_mps': st.floats(-80.0, 80.0),
    'sample_interval_s': st.floats(2.0, 900.0),
    'aircraft': st.just('b747'),
    'earth_models': st.lists(st.sampled_from(MODEL_NAMES), min_size=1, max_size=3,
                             unique=True).map(tuple),
    'integrator': st.sampled_from(tuple(INTEGRATORS)),
    'route_id': st.text(st.characters(min_codepoint=32, max_codepoint=126), max_size=40),
}

SPECIAL_FLOATS = (math.nan, -math.nan, math.inf, -math.inf, 0.0, -0.0, 5e-324, -5e-324,
                  1e308, -1e308, 1.7976931348623157e308, 1e-300, 90.0000001, -180.0000001,
                  0.1, 0.09999999, 3600.0, 3600.0001, 13747.0, 13747.001, 0.92, 0.9200001)
WILD_FLOAT = st.one_of(st.floats(), st.sampled_from(SPECIAL_FLOATS),
                       st.floats(-1e6, 1e6), st.integers(-10 ** 30, 10 ** 30),
                       st.sampled_from([None, '1.0', True, False, [1.0], complex(1, 1)]))
WILD_TEXT = st.one_of(st.text(max_size=300), st.sampled_from(
    ['', ' ', 'b747 ', 'B747', '../b747', 'b747\n', '\x00', 'x' * 10240, 'ü' * 5000,
     'flat', 'rk4\x00', 'sphere']))
WILD = {name: WILD_FLOAT for name in FLOAT_FIELDS}
WILD.update({name: WILD_TEXT for name in ('aircraft', 'integrator', 'route_id')})
WILD['earth_models'] = st.one_of(
    st.lists(st.one_of(st.sampled_from(MODEL_NAMES), WILD_TEXT), max_size=5).map(tuple),
    st.lists(st.sampled_from(MODEL_NAMES), min_size=2, max_size=6).map(tuple))


#: Requests the B747 can fly (always run, whatever hypothesis draws): every model, wind, both
#: integrators, both hemispheres.
FLYABLE = (
    RouteRequest(45.814, 15.978, 51.510, -0.118, 11000.0, 0.9, 283175.7, 'b747',
                 ('flat', 'sphere', 'rotating_sphere'), 30.0, 'rk4', route_id='zagreb_london'),
    RouteRequest(-33.94, 151.17, -37.67, 144.84, 10000.0, 0.8, 300000.0, 'b747',
                 ('rotating_sphere',), 30.0, 'rk4', wind_east_mps=-30.0, wind_north_mps=12.0),
    RouteRequest(40.64, -73.78, 51.47, -0.45, 12000.0, 0.85, 380000.0, 'b747',
                 ('sphere', 'flat'), integrator='adaptive', sample_interval_s=120.0),
    RouteRequest(1.36, 103.99, 25.25, 55.36, 11500.0, 0.86, 390000.0, 'b747',
                 ('flat', 'rotating_sphere'), 7.5, 'rk4', wind_east_mps=25.0),
)


@st.composite
def requests(draw):
    """Draw a RouteRequest: sensible values except for a few (possibly no) wild fields."""
    wild = draw(st.sets(st.sampled_from(FLOAT_FIELDS + TEXT_FIELDS), max_size=4))
    values = {name: draw(WILD[name] if name in wild else SENSIBLE[name])
              for name in FLOAT_FIELDS + TEXT_FIELDS}
    return RouteRequest(**values)


@st.composite
def anything_requests(draw):
    """Draw a RouteRequest with every field wild (the aircraft known in half the cases)."""
    values = {name: draw(WILD[name]) for name in FLOAT_FIELDS + TEXT_FIELDS}
    if draw(st.booleans()):
        values['aircraft'] = 'b747'
    return RouteRequest(**values)


class Tally:
    """Counts the outcomes of a fuzz run (printed with -s; nothing asserted on it)."""

    def __init__(self):
        """Start with no outcomes."""
        self.counts = {}
        self.slowest_s = 0.0

    def add(self, outcome, seconds):
        """Count one outcome and remember the slowest example."""
        self.counts[outcome] = self.counts.get(outcome, 0) + 1
        self.slowest_s = max(self.slowest_s, seconds)

    def report(self, name):
        """Print the counts."""
        print(f'\n{name}: {dict(sorted(self.counts.items()))}, slowest example '
              f'{self.slowest_s:.2f} s')


def check_one(request, tally):
    """Plan one fuzzed request and check the properties; returns the outcome."""
    started = time.perf_counter()
    try:
        aircraft = load_aircraft(request.aircraft)
        result = plan(request, aircraft, SETTINGS)
    except PlanningError as error:
        assert type(error) in (InvalidRequest, Infeasible), type(error)
        assert isinstance(error.field, str) and error.field, error
        assert str(error).startswith(error.field + ': ')
        assert len(str(error)) < 600, len(str(error))
        tally.add(f'{error.code}:{error.field}', time.perf_counter() - started)
        return
    check_plan(request, result)
    tally.add('success', time.perf_counter() - started)


def check_plan(request, result):
    """Check a successful plan: finite everywhere, one result per model, arrival."""
    assert [m.earth_model for m in result.models] == list(request.earth_models)
    for model in result.models:
        trajectory = model.trajectory
        assert 2 <= len(trajectory) <= MAX_SAMPLES
        for name in TRAJECTORY_FIELDS:
            series = getattr(trajectory, name)
            assert series.shape == (len(trajectory),), name
            assert np.all(np.isfinite(series)), f'{model.earth_model} {name} not finite'
        for name, value in dataclasses.asdict(model.summary).items():
            if isinstance(value, float):
                assert math.isfinite(value), f'{model.earth_model} summary {name} = {value}'
        if model.earth_model == 'rotating_sphere':
            assert model.summary.arrival_miss_m < ARRIVAL_TOLERANCE_M, model.summary
            assert trajectory.distance_to_go_m[-1] < ARRIVAL_TOLERANCE_M
    for comparison in result.comparisons:
        for name, value in comparison.as_dict().items():
            if isinstance(value, float):
                assert math.isfinite(value), f'comparison {name} = {value}'


@pytest.fixture(scope='module')
def warm():
    """Compile the kernels once before the timed fuzzing."""
    aircraft = load_aircraft('b747')
    plan(RouteRequest(45.8, 16.0, 51.5, -0.1, 11000.0, 0.9, 283175.7, 'b747',
                      ('flat', 'rotating_sphere'), 30.0, 'rk4'), aircraft, SETTINGS)


@pytest.mark.timeout(150)
def test_plan_fuzz_mostly_sensible_requests(warm):
    """Raise only PlanningError; succeed only with finite values and an arrival."""
    tally = Tally()

    @FUZZ
    @given(requests())
    @example(FLYABLE[0])
    @example(FLYABLE[1])
    @example(FLYABLE[2])
    @example(FLYABLE[3])
    def run(request):
        check_one(request, tally)
    run()
    tally.report('mostly sensible')
    # Hypothesis adapts its search to timing, so the random mix varies from run to run (random
    # city pairs are often longer than a 747's fuel allows: INFEASIBLE, mass_kg). The explicit
    # flyable examples make sure the success side of the property is always exercised.
    assert tally.counts.get('success', 0) >= len(FLYABLE), tally.counts
    assert sum(tally.counts.values()) - tally.counts.get('success', 0) >= 20, tally.counts


@pytest.mark.timeout(90)
def test_plan_fuzz_anything(warm):
    """Every field wild at once: only PlanningError, never a hang."""
    tally = Tally()

    @settings(FUZZ, max_examples=300)
    @given(anything_requests())
    def run(request):
        check_one(request, tally)
    run()
    tally.report('anything')


def test_a_plan_never_burns_more_fuel_than_the_aircraft_carries(warm):
    """Refuse (INFEASIBLE) a flight that would end below the operating empty mass."""
    aircraft = load_aircraft('b747')
    # Found by test_plan_fuzz_mostly_sensible_requests: 1 m altitude, Mach 0.5, 12 400 km.
    request = RouteRequest(1.4, -155.28, 67.33, -31.91, 1.0, 0.5, 377139.2, 'b747',
                           ('rotating_sphere',), wind_east_mps=-79.08, wind_north_mps=-53.41,
                           sample_interval_s=440.9, integrator='rk4')
    try:
        result = plan(request, aircraft, SETTINGS)
    except PlanningError as error:
        assert isinstance(error, Infeasible)
        return
    final_mass_kg = result.models[0].trajectory.mass_kg[-1]
    assert final_mass_kg >= aircraft.operating_empty_mass_kg, final_mass_kg
