# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The compiled batch path (physics.batch) against the single plan, and the summary's kernel.

``plan_many`` must give exactly the figures and step counts of ``planner.plan`` (the same
integrator loop, series and summary compiled into one call), and flag the plans that
``planner.plan`` refuses after integrating. ``series.summary_figures`` is checked against
closed forms on a hand-made series.
"""

import dataclasses
import math

from cruise_planner import fleet
from cruise_planner.physics import batch
from cruise_planner.physics import Infeasible
from cruise_planner.physics import plan
from cruise_planner.physics import series
from cruise_planner.physics import TRAJECTORY_FIELDS
from cruise_planner.physics import WeatherField
from cruise_planner.physics.results import Summary
from cruise_planner.weather.synthetic import jet_stream_arrays
from cruise_planner.weather.synthetic import JET_STREAM_FIRST_TIME_S
import numpy as np
import pytest

#: Series row constant -> the Trajectory field it must be (written out independently).
SERIES_ROWS = {
    'S_TIME': 'time_s', 'S_LATITUDE': 'latitude_deg', 'S_LONGITUDE': 'longitude_deg',
    'S_ALTITUDE': 'altitude_m', 'S_EAST': 'east_m', 'S_NORTH': 'north_m',
    'S_AIRSPEED': 'airspeed_mps', 'S_GROUND_SPEED': 'ground_speed_mps', 'S_MACH': 'mach',
    'S_GAMMA': 'flight_path_angle_rad', 'S_COURSE': 'course_rad', 'S_HEADING': 'heading_rad',
    'S_BANK': 'bank_angle_rad', 'S_ALPHA': 'angle_of_attack_rad', 'S_ELEVATOR': 'elevator_rad',
    'S_CL': 'lift_coefficient', 'S_CD': 'drag_coefficient', 'S_THRUST': 'thrust_n',
    'S_THRUST_AVAILABLE': 'thrust_available_n', 'S_FUEL_FLOW': 'fuel_flow_kgps',
    'S_MASS': 'mass_kg', 'S_DISTANCE': 'distance_m', 'S_CROSS_TRACK': 'cross_track_m',
    'S_TO_GO': 'distance_to_go_m', 'S_WIND_EAST': 'wind_east_mps',
    'S_WIND_NORTH': 'wind_north_mps', 'S_TEMPERATURE': 'temperature_k',
    'S_TRUE_AIRSPEED': 'true_airspeed_mps'}
SINGAPORE = (1.364, 103.991)
LAGOS = (6.577, 3.321)


def test_series_rows_are_the_trajectory_fields():
    assert len(SERIES_ROWS) == series.SERIES_SIZE == len(TRAJECTORY_FIELDS)
    for constant, name in SERIES_ROWS.items():
        assert getattr(series, constant) == TRAJECTORY_FIELDS.index(name), constant
    summary_fields = {f.name for f in dataclasses.fields(Summary)}
    assert set(series.SUMMARY_FIGURES) <= summary_fields
    for index, name in enumerate(series.SUMMARY_FIGURES):
        constant = [key for key, value in vars(series).items()
                    if key.startswith('F_') and value == index]
        assert len(constant) == 1, name


def test_summary_figures_against_closed_forms():
    times = np.array([0.0, 10.0, 30.0, 60.0])          # uneven steps
    rows = np.zeros((series.SERIES_SIZE, times.size))
    rows[series.S_TIME] = times
    rows[series.S_BANK] = 0.001 * times - 0.02          # linear: its time mean is exact
    rows[series.S_CL] = 0.5
    rows[series.S_CD] = 0.02 + 0.0001 * times
    rows[series.S_AIRSPEED] = 250.0
    rows[series.S_GROUND_SPEED] = [240.0, 240.0, 260.0, 260.0]
    rows[series.S_WIND_EAST] = 10.0                     # a westerly on an eastbound course
    rows[series.S_COURSE] = math.pi / 2
    rows[series.S_THRUST] = [100.0, 80.0, 90.0, 50.0]
    rows[series.S_THRUST_AVAILABLE] = 100.0 * np.array([1.0, 1.0, 0.5, 1.0])
    rows[series.S_MASS] = [300.0, 290.0, 280.0, 270.0]
    rows[series.S_DISTANCE] = [0.0, 1.0, 2.0, 3.5]
    rows[series.S_CROSS_TRACK] = [0.0, -5.0, 3.0, 1.0]
    rows[series.S_TO_GO] = [3.5, 2.5, 1.5, 0.25]
    out = np.empty(series.FIGURE_COUNT)
    series.summary_figures(rows, out)
    figures = dict(zip(series.SUMMARY_FIGURES, out))
    assert figures['flight_time_s'] == 60.0
    assert figures['fuel_burned_kg'] == 30.0
    assert figures['ground_distance_m'] == 3.5
    assert figures['arrival_miss_m'] == 0.25
    assert figures['max_abs_cross_track_m'] == 5.0
    assert figures['mean_bank_angle_rad'] == pytest.approx(0.001 * 30.0 - 0.02, abs=1e-15)
    assert figures['max_abs_bank_angle_rad'] == pytest.approx(0.04)
    assert figures['mean_lift_coefficient'] == pytest.approx(0.5)
    assert figures['mean_drag_coefficient'] == pytest.approx(0.02 + 0.0001 * 30.0)
    # Trapezoids of the ground speed: (240*10 + 250*20 + 260*30) / 60.
    assert figures['mean_ground_speed_mps'] == pytest.approx((2400 + 5000 + 7800) / 60.0)
    assert figures['mean_wind_component_mps'] == pytest.approx(10.0)
    assert figures['max_thrust_fraction'] == 1.8
    rows[series.S_THRUST, 1] = math.nan                 # as numpy's max: NaN spreads
    series.summary_figures(rows, out)
    assert math.isnan(out[series.F_MAX_THRUST_FRACTION])


@pytest.fixture(scope='module')
def jet_field():
    return WeatherField(**jet_stream_arrays(1.0), name='jet')


def cases(zagreb_london, jet_field):
    """(request, aircraft, weather) of several kinds of plan."""
    b747, a320 = fleet.aircraft_named('b747'), fleet.aircraft_named('a320')
    four = ('flat', 'sphere', 'rotating_sphere', 'rotating_ellipsoid')
    return [
        (zagreb_london, b747, None),
        (dataclasses.replace(zagreb_london, aircraft='a320', mass_kg=64000.0, mach=0.78,
                             earth_models=four), a320, None),
        (dataclasses.replace(zagreb_london, wind_east_mps=-30.0, wind_north_mps=12.0,
                             isa_deviation_k=-7.0, sample_interval_s=17.0), b747, None),
        (dataclasses.replace(zagreb_london, weather_id='jet',
                             departure_unix_time_s=JET_STREAM_FIRST_TIME_S + 3600.0),
         b747, jet_field),
    ]


def test_plan_many_gives_the_figures_of_plan(zagreb_london, settings, jet_field):
    for request, aircraft, weather in cases(zagreb_london, jet_field):
        prepared = [batch.prepare(request, aircraft, model, settings, weather)
                    for model in request.earth_models]
        outcome = batch.run_plans(prepared, settings)
        assert list(outcome.status) == [batch.PLANNED] * len(prepared)
        route_plan = plan(request, aircraft, settings, weather=weather, replays=False)
        for index, result in enumerate(route_plan.models):
            expected = [getattr(result.summary, name) for name in series.SUMMARY_FIGURES]
            assert outcome.figures[index].tolist() == expected, result.earth_model
            assert outcome.steps[index] == result.summary.step_count


def test_plans_of_different_weather_are_refused(zagreb_london, settings, jet_field):
    b747 = fleet.aircraft_named('b747')
    calm = batch.prepare(zagreb_london, b747, 'flat', settings)
    windy = batch.prepare(dataclasses.replace(zagreb_london, weather_id='jet'), b747, 'flat',
                          settings, jet_field)
    with pytest.raises(ValueError, match='different weather fields'):
        batch.run_plans([calm, windy], settings)


def test_plan_many_flags_what_plan_refuses(zagreb_london, settings):
    b747 = fleet.aircraft_named('b747')
    far = dataclasses.replace(zagreb_london, destination_latitude_deg=SINGAPORE[0],
                              destination_longitude_deg=SINGAPORE[1],
                              earth_models=('rotating_sphere',))
    with pytest.raises(Infeasible) as refused:
        plan(far, b747, settings)
    assert refused.value.field == 'mass_kg'
    lagos = dataclasses.replace(zagreb_london, destination_latitude_deg=LAGOS[0],
                                destination_longitude_deg=LAGOS[1])
    few = dataclasses.replace(settings, max_samples=40)
    plans = [batch.prepare(far, b747, 'rotating_sphere', settings)] + [
        batch.prepare(request, b747, 'flat', settings) for request in (zagreb_london, lagos)]
    outcome = batch.run_plans(plans, few)
    # Zagreb-London needs 170 samples, Lagos more: both beyond a cap of 40.
    assert list(outcome.status) == [batch.FAILED_SAMPLES] * 3
    outcome = batch.run_plans(plans, settings)
    assert list(outcome.status) == [batch.FAILED_FUEL, batch.PLANNED, batch.PLANNED]
    assert np.isnan(outcome.figures[0]).all()
