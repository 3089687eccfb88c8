# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The dp54 integrator (physics.embedded_rk) against tight references it shares no code with.

The references: scipy's DOP853 (``adaptive``) at rtol 1e-11 for the direct routes and the
weather field, and the fixed-step RK4 at a step of 1 s (its error, h^4, is below 1e-7 of the
default's 30 s) where the events matter (the waypoint route, whose passages RK4 locates by
its own secant on true steps). The figures the planner states: the arrival point within 1 m,
the fuel within 1e-5 of it, the flight time within 1e-4 s, the event times within 1e-3 s.
"""

import dataclasses

from cruise_planner.physics import Canceled
from cruise_planner.physics import embedded_rk
from cruise_planner.physics import layout as L
from cruise_planner.physics import plan
from cruise_planner.physics import RouteRequest
from cruise_planner.physics.forecast_field import WeatherField
from cruise_planner.physics.guidance import derivative
from cruise_planner.physics.guidance import evaluate
from cruise_planner.physics.packing import initial_state
from cruise_planner.physics.packing import kernel_parameters
from cruise_planner.physics.request import Waypoint
from cruise_planner.physics.whole_flight_request import WholeFlightRequest
from cruise_planner.testing.reference import haversine_m
import numpy as np
import pytest

ARRIVAL_M, FUEL_RELATIVE, TIME_S, EVENT_S = 1.0, 1e-5, 1e-4, 1e-3
LDZA, LOWW, EDDF, EGLL = (45.7429, 16.0688), (48.1103, 16.5697), (50.0333, 8.5706), (
    51.4706, -0.46194)
#: bench/benchlib.SCALING_ROUTES without the seed's (which is the zagreb_london fixture).
SCALING = {'rome_milan': ((41.8003, 12.2389), (45.6306, 8.7281)),
           'london_lagos': ((51.4700, -0.4543), (6.5774, 3.3212)),
           'frankfurt_singapore': ((50.0379, 8.5622), (1.3644, 103.9915)),
           'athens_sydney': ((37.9364, 23.9445), (-33.9461, 151.1772))}


def arrival_m(a, b):
    """Distance (m) between two summaries' arrival points (horizontal and vertical)."""
    horizontal = haversine_m(a.arrival_latitude_deg, a.arrival_longitude_deg,
                             b.arrival_latitude_deg, b.arrival_longitude_deg)
    return float(np.hypot(horizontal, a.arrival_altitude_m - b.arrival_altitude_m))


def assert_within(result, reference, what=''):
    """Assert the planner's stated accuracy: arrival 1 m, fuel 1e-5, time 1e-4 s."""
    s, r = result.summary, reference.summary
    assert arrival_m(s, r) <= ARRIVAL_M, (what, result.earth_model, arrival_m(s, r))
    assert abs(s.fuel_burned_kg - r.fuel_burned_kg) <= FUEL_RELATIVE * r.fuel_burned_kg, (
        what, result.earth_model, s.fuel_burned_kg - r.fuel_burned_kg)
    assert abs(s.flight_time_s - r.flight_time_s) <= TIME_S, (
        what, result.earth_model, s.flight_time_s - r.flight_time_s)


def dop853(request, aircraft, settings, **planned):
    return plan(dataclasses.replace(request, integrator='adaptive'), aircraft,
                dataclasses.replace(settings, adaptive_rtol=1e-11), replays=False, **planned)


def dp54(request, aircraft, settings, **planned):
    return plan(dataclasses.replace(request, integrator='dp54'), aircraft, settings,
                replays=False, **planned)


def test_the_seed_case_in_both_models_is_within_the_stated_accuracy(zagreb_london, b747,
                                                                    settings):
    reference = dop853(zagreb_london, b747, settings)
    result = dp54(zagreb_london, b747, settings)
    for ours, theirs in zip(result.models, reference.models):
        assert_within(ours, theirs, 'zagreb_london')


@pytest.mark.parametrize('name', sorted(SCALING))
def test_routes_of_every_length_are_within_the_stated_accuracy(name, zagreb_london, b747,
                                                               settings):
    (lat1, lon1), (lat2, lon2) = SCALING[name]
    request = dataclasses.replace(
        zagreb_london, origin_latitude_deg=lat1, origin_longitude_deg=lon1,
        destination_latitude_deg=lat2, destination_longitude_deg=lon2, route_id=name,
        cruise_altitude_m=13000.0, mass_kg=b747.maximum_takeoff_mass_kg)
    reference = dop853(request, b747, settings)
    result = dp54(request, b747, settings)
    for ours, theirs in zip(result.models, reference.models):
        assert_within(ours, theirs, name)


def test_a_route_with_turns_and_a_step_climb_keeps_its_event_times(zagreb_london, b747,
                                                                   settings):
    request = dataclasses.replace(
        zagreb_london, waypoints=(Waypoint('LOWW', *LOWW), Waypoint('EDDF', *EDDF, 12000.0)),
        origin_latitude_deg=LDZA[0], origin_longitude_deg=LDZA[1],
        destination_latitude_deg=EGLL[0], destination_longitude_deg=EGLL[1],
        earth_models=('flat', 'sphere', 'rotating_sphere', 'rotating_ellipsoid'), mach=0.85,
        wind_east_mps=20.0)
    fine = plan(request, b747, dataclasses.replace(settings, rk4_max_step_s=1.0), replays=False)
    result = dp54(request, b747, settings)
    for ours, theirs in zip(result.models, fine.models):
        assert_within(ours, theirs, 'waypoints')
        assert len(ours.nav_log) == len(theirs.nav_log) == 3
        for a, b in zip(ours.nav_log, theirs.nav_log):
            assert abs(a.elapsed_s - b.elapsed_s) <= EVENT_S, (ours.earth_model, a.to_name)
            assert abs(a.passed_within_m - b.passed_within_m) <= 0.01
        # The step climb is flown: above 11,900 m after EDDF.
        assert ours.trajectory.altitude_m.max() > 11900.0


def test_a_weather_field_plan_is_within_what_its_references_agree_to(zagreb_london, b747,
                                                                     settings):
    # Through a field the right-hand side is discontinuous at the grid's cell faces (the
    # trilinear wind's rates, which the speed law feeds forward, jump there): no integrator
    # here converges fast there, and the references spread: DOP853 at rtol 1e-11 and 1e-12
    # and RK4 at 1 s lie 1e-4 to 5e-4 s from RK4 at 0.25 s, RK4 at its default 30 s 1.7e-3 s.
    # The arrival and the fuel keep the stated accuracy; the flight time is held to 5e-3 s,
    # three times RK4's default.
    from cruise_planner.weather.synthetic import jet_stream_arrays
    jet = WeatherField(**jet_stream_arrays(), name='jet')
    request = dataclasses.replace(zagreb_london, weather_id='jet')
    reference = plan(request, b747, dataclasses.replace(settings, rk4_max_step_s=0.25),
                     weather=jet, replays=False)
    result = dp54(request, b747, settings, weather=jet)
    for ours, theirs in zip(result.models, reference.models):
        s, r = ours.summary, theirs.summary
        assert arrival_m(s, r) <= ARRIVAL_M
        assert abs(s.fuel_burned_kg - r.fuel_burned_kg) <= FUEL_RELATIVE * r.fuel_burned_kg
        assert abs(s.flight_time_s - r.flight_time_s) <= 5e-3, ours.earth_model
        assert s.mean_wind_component_mps < -10.0   # the jet is a headwind here


def test_a_complete_flight_is_within_what_its_top_of_descent_placement_allows(settings):
    # The complete flight's figures also depend on where the shots place the top of descent
    # (they stop when the descent ends within flight.MAX_END_MISS_M of the destination):
    # integrators that place it a few metres apart differ by ms in the flight time. Against
    # RK4 at 1 s: the fuel within 1e-5, the flight time within 0.01 s (RK4 at its default
    # 30 s: 1.2 s), the top of descent within 0.05 s and 5 m.
    from cruise_planner import fleet
    a320 = fleet.aircraft_named('a320')
    request = RouteRequest(*LDZA, *EGLL, a320.typical_cruise_altitude_m,
                           a320.typical_cruise_mach, a320.reference_mass_kg, 'a320',
                           ('sphere', 'rotating_sphere'), 30.0, 'rk4',
                           flight_profile='complete', whole_flight=WholeFlightRequest(
                               origin_elevation_m=108.0, destination_elevation_m=25.0))
    fine = plan(request, a320, dataclasses.replace(settings, rk4_max_step_s=1.0),
                replays=False)
    result = dp54(request, a320, settings)
    for ours, theirs in zip(result.models, fine.models):
        s, r = ours.summary, theirs.summary
        assert abs(s.fuel_burned_kg - r.fuel_burned_kg) <= FUEL_RELATIVE * r.fuel_burned_kg
        assert abs(s.flight_time_s - r.flight_time_s) <= 0.01, ours.earth_model
        a, b = ours.profile.top_of_descent, theirs.profile.top_of_descent
        assert abs(a.time_s - b.time_s) <= 0.05 and abs(a.distance_m - b.distance_m) <= 5.0
        assert ours.profile.level_reached and abs(ours.profile.descent_end_miss_m) < 200.0


def test_halving_the_tolerance_moves_the_arrival_less_than_the_stated_error(
        zagreb_london, b747, settings):
    for name in ('athens_sydney',):
        (lat1, lon1), (lat2, lon2) = SCALING[name]
        request = dataclasses.replace(
            zagreb_london, origin_latitude_deg=lat1, origin_longitude_deg=lon1,
            destination_latitude_deg=lat2, destination_longitude_deg=lon2,
            cruise_altitude_m=13000.0, mass_kg=b747.maximum_takeoff_mass_kg)
        default = dp54(request, b747, settings)
        halved = dp54(request, b747, dataclasses.replace(
            settings, embedded_tolerance=0.5 * settings.embedded_tolerance))
        for a, b in zip(default.models, halved.models):
            assert_within(a, b, 'halved')
            # The step control is active: the tighter tolerance takes more steps.
            assert b.summary.step_count > a.summary.step_count


def test_the_samples_are_the_dense_output_at_the_sample_times(zagreb_london, b747, settings):
    reference = dop853(zagreb_london, b747, settings)
    result = dp54(zagreb_london, b747, settings)
    for ours, theirs in zip(result.models, reference.models):
        a, b = ours.trajectory, theirs.trajectory
        assert np.array_equal(a.time_s[:-1], 30.0 * np.arange(a.time_s.size - 1))
        assert a.time_s.size == b.time_s.size
        error_m = [haversine_m(*point) for point in zip(
            a.latitude_deg, a.longitude_deg, b.latitude_deg, b.longitude_deg)]
        assert max(error_m) < ARRIVAL_M
        assert np.max(np.abs(a.mass_kg - b.mass_kg)) < FUEL_RELATIVE * 1000.0
        assert np.max(np.abs(a.bank_angle_rad - b.bank_angle_rad)) < 1e-4


def _integrate(request, aircraft, settings, progress=None, model='rotating_sphere'):
    params, tables = kernel_parameters(request, aircraft, model, settings)
    statistics: dict = {}
    times, states, steps = embedded_rk.integrate_embedded(
        initial_state(request, params, tables), params, tables, request.sample_interval_s,
        settings.max_samples, progress=progress, statistics=statistics)
    return times, states, statistics


def test_chunks_for_progress_do_not_change_the_result_and_cancel_stops(zagreb_london, b747,
                                                                       settings):
    times, states, statistics = _integrate(zagreb_london, b747, settings)
    heard = []

    def progress(sim_time_s, state):
        heard.append(sim_time_s)
        return True
    chunked_times, chunked_states, chunked = _integrate(zagreb_london, b747, settings, progress)
    assert np.array_equal(times, chunked_times) and np.array_equal(states, chunked_states)
    assert chunked == statistics
    assert len(heard) >= statistics['accepted'] // embedded_rk.CHUNK_STEPS - 1
    assert heard == sorted(heard)
    with pytest.raises(Canceled):
        _integrate(zagreb_london, b747, settings, lambda sim_time_s, state: False)


def test_the_flat_model_takes_five_times_fewer_right_hand_sides_than_rk4(zagreb_london, b747,
                                                                         settings):
    # RK4 evaluates four per step (its located steps counted in its steps). The sphere models
    # take about as many as RK4 (the module's docstring says why): asserted for flat only.
    rk4 = plan(dataclasses.replace(zagreb_london, earth_models=('flat',)), b747, settings,
               replays=False).models[0].summary.step_count * 4
    _, _, statistics = _integrate(zagreb_london, b747, settings, model='flat')
    assert rk4 >= 5 * statistics['evaluations'], (rk4, statistics)


def test_the_derivative_is_evaluates_right_hand_side_to_the_last_bit(zagreb_london, b747,
                                                                     settings):
    for model in ('flat', 'rotating_sphere', 'rotating_ellipsoid'):
        params, tables = kernel_parameters(zagreb_london, b747, model, settings)
        y = initial_state(zagreb_london, params, tables)
        y[L.GAMMA], y[L.COURSE], y[L.ALTITUDE] = 0.01, y[L.COURSE] + 0.1, 10500.0
        full, alone, aux = np.empty(L.STATE_SIZE), np.empty(L.STATE_SIZE), np.empty(L.AUX_SIZE)
        evaluate(y, params, tables, full, aux)
        derivative(y, params, tables, alone)
        assert np.array_equal(full, alone), model
