# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Planning through a gridded weather field, against closed forms and independent integrations.

Fields with known answers are built here as arrays (the file readers have their own tests in
test/weather/): a field constant in space and time must give the constant-wind plan; a field
linear in latitude, longitude, ln(pressure) and time must be interpolated to its closed form,
and the flight time through it must equal the integral of ds / ground speed along the great
circle, computed here with the crab-corrected ground speed; a temperature deviation must
scale the TAS by sqrt(T / T_ISA); global fields must work across the antimeridian and near
the pole; leaving the field is an error naming the point and the field's bounds.
"""

import dataclasses
import json
import math

from cruise_planner.physics import InvalidRequest
from cruise_planner.physics import layout as L
from cruise_planner.physics import plan
from cruise_planner.physics import TRAJECTORY_FIELDS
from cruise_planner.physics.air import air_at
from cruise_planner.physics.field_interpolation import covers
from cruise_planner.physics.field_interpolation import level_table
from cruise_planner.physics.field_interpolation import level_weather_at
from cruise_planner.physics.field_interpolation import weather_at
from cruise_planner.physics.forecast_field import WeatherField
from cruise_planner.testing.interpreted import compiled_and_interpreted
from cruise_planner.testing.interpreted import KERNEL_SCRIPT
import numpy as np
import pytest

T0 = 1508328000.0            # 2017-10-18T12:00:00Z
R = 6371000.0
ALTITUDE_M = 11000.0
#: The ISA at 11000 m written out here (ISO 2533): geopotential height, temperature, pressure.
H_GEOPOTENTIAL = 6356766.0 * ALTITUDE_M / (6356766.0 + ALTITUDE_M)
T_ISA = 288.15 - 0.0065 * H_GEOPOTENTIAL
P_ISA = 101325.0 * (T_ISA / 288.15) ** (9.80665 / (0.0065 * 287.05287))
TAS = 0.9 * math.sqrt(1.4 * 287.05287 * T_ISA)
ZAGREB = (45.814167, 15.977778)
LONDON = (51.509722, -0.118056)
NADI = (-17.7553, 177.4431)
APIA = (-13.8297, -171.9981)


def grid_field(functions, latitude_deg, longitude_deg, levels_hpa, times_s, name='test'):
    """Return a WeatherField whose u, v (and t) are functions(t_s, p_pa, lat, lon) on a grid."""
    pressure_pa = np.asarray(levels_hpa, dtype=float) * 100.0
    t, p, lat, lon = np.meshgrid(np.asarray(times_s, dtype=float), pressure_pa,
                                 np.asarray(latitude_deg, dtype=float),
                                 np.asarray(longitude_deg, dtype=float), indexing='ij')
    arrays = [np.broadcast_to(f(t, p, lat, lon), t.shape).astype(float) for f in functions]
    return WeatherField(latitude_deg, longitude_deg, pressure_pa, times_s, *arrays, name=name)


def europe_field(functions, times_s=(T0, T0 + 6 * 3600.0), name='europe'):
    """Return a field over Europe covering Zagreb-London (and the flat model's rhumb line)."""
    return grid_field(functions, np.arange(38.0, 62.01, 1.0), np.arange(-12.0, 28.01, 1.0),
                      [150, 200, 250, 300, 400], times_s, name)


def constant(value):
    return lambda t, p, lat, lon: np.full_like(t, value)


def kernel_point(field, latitude_deg, longitude_deg, pressure_pa, time_after_first_s):
    p = np.zeros(L.PARAMETER_SIZE)
    tables = field.write_parameters(p, field.first_unix_time_s)
    return weather_at(math.radians(latitude_deg), math.radians(longitude_deg), pressure_pa,
                      time_after_first_s, p, tables)


def assert_same_plan(a, b, rel=1e-9):
    assert [m.earth_model for m in a.models] == [m.earth_model for m in b.models]
    for ma, mb in zip(a.models, b.models):
        assert len(ma.trajectory) == len(mb.trajectory), ma.earth_model
        for name in TRAJECTORY_FIELDS:
            x, y = getattr(ma.trajectory, name), getattr(mb.trajectory, name)
            scale = max(1.0, float(np.max(np.abs(x))))
            assert np.max(np.abs(x - y)) <= rel * scale, (ma.earth_model, name)


@pytest.fixture(scope='module')
def three_models(zagreb_london):
    return dataclasses.replace(zagreb_london,
                               earth_models=('flat', 'sphere', 'rotating_sphere'))


def test_a_constant_field_gives_the_constant_wind_plan(three_models, b747, settings):
    expected = plan(dataclasses.replace(three_models, wind_east_mps=25.0, wind_north_mps=-12.0),
                    b747, settings)
    without_t = europe_field([constant(25.0), constant(-12.0)])
    with_t = europe_field([constant(25.0), constant(-12.0), constant(T_ISA)])
    for field in (without_t, with_t):
        got = plan(dataclasses.replace(three_models, weather_id=field.name), b747, settings,
                   weather=field)
        assert_same_plan(got, expected, rel=1e-9)
        for model in got.models:
            np.testing.assert_allclose(model.trajectory.wind_east_mps, 25.0, rtol=1e-12)
            np.testing.assert_allclose(model.trajectory.temperature_k, T_ISA, rtol=1e-9)


# A field linear in latitude, longitude, ln(pressure) and time (t_s: s after T0).
def linear_u(t, p, lat, lon):
    return 12.0 + 0.8 * (lat - 50.0) - 0.6 * (lon - 5.0) + 9.0 * np.log(p / 25000.0) \
        + 4.0 * (t - T0) / 3600.0


def linear_v(t, p, lat, lon):
    return -4.0 + 0.5 * (lon - 5.0) - 1.1 * (lat - 50.0) - 3.0 * np.log(p / 25000.0) \
        - 2.5 * (t - T0) / 3600.0


def linear_t(t, p, lat, lon):
    return 220.0 + 0.3 * (lat - 50.0) + 0.05 * lon + 14.0 * np.log(p / 25000.0) \
        + 0.4 * (t - T0) / 3600.0


def test_a_linear_field_is_interpolated_to_its_closed_form():
    # Uneven latitudes and levels, given in descending order, on the 0..360 convention
    # with the area straddling the prime meridian written as -12..28.
    latitudes = np.array([62.0, 58.5, 55.0, 52.0, 49.5, 45.0, 41.0, 38.0])
    field = grid_field([linear_u, linear_v, linear_t], latitudes, np.arange(-12.0, 28.01, 2.0),
                       [400, 300, 250, 200, 150, 100], [T0, T0 + 3 * 3600.0, T0 + 9 * 3600.0])
    rng = np.random.default_rng(12)
    for _ in range(300):
        lat, lon = rng.uniform(38.0, 62.0), rng.uniform(-12.0, 28.0)
        p = math.exp(rng.uniform(math.log(10000.0), math.log(40000.0)))
        t = rng.uniform(0.0, 9 * 3600.0)
        u, v, temperature, inside = kernel_point(field, lat, lon, p, t)
        assert inside
        assert u == pytest.approx(linear_u(T0 + t, p, lat, lon), rel=1e-9, abs=1e-9)
        assert v == pytest.approx(linear_v(T0 + t, p, lat, lon), rel=1e-9, abs=1e-9)
        assert temperature == pytest.approx(linear_t(T0 + t, p, lat, lon), rel=1e-12)
    # The same through air_at, where the state's altitude gives the pressure altitude.
    p = np.zeros(L.PARAMETER_SIZE)
    tables = L.kernel_tables(field_table=field.write_parameters(p, T0 + 1800.0))
    y = np.zeros(L.STATE_SIZE)
    y[L.LATITUDE], y[L.LONGITUDE] = math.radians(47.3), math.radians(8.1)
    y[L.ALTITUDE], y[L.TIME] = ALTITUDE_M, 1200.0
    temperature, pressure, density, sound, wind_e, wind_n = air_at(y, p, tables)
    assert pressure == pytest.approx(P_ISA, rel=1e-12)
    assert temperature == pytest.approx(linear_t(T0 + 3000.0, P_ISA, 47.3, 8.1), rel=1e-12)
    assert wind_e == pytest.approx(linear_u(T0 + 3000.0, P_ISA, 47.3, 8.1), rel=1e-9)
    assert wind_n == pytest.approx(linear_v(T0 + 3000.0, P_ISA, 47.3, 8.1), rel=1e-9)
    assert density == pytest.approx(P_ISA / (287.05287 * temperature), rel=1e-12)
    assert sound == pytest.approx(math.sqrt(1.4 * 287.05287 * temperature), rel=1e-12)


def test_a_level_table_interpolates_as_weather_at_at_its_pressure():
    # Uneven levels and three times; pressures between levels, on a level and off the levels;
    # all rows, and rows 3..8 (44-54 N) only.
    field = grid_field([linear_u, linear_v, linear_t], np.arange(38.0, 62.01, 2.0),
                       np.arange(-12.0, 28.01, 2.0), [400, 300, 250, 200, 150],
                       [T0, T0 + 3 * 3600.0, T0 + 9 * 3600.0])
    p = np.zeros(L.PARAMETER_SIZE)
    tables = field.write_parameters(p, T0)
    rng = np.random.default_rng(3)
    for pressure_pa, rows, south, north in ((P_ISA, (0, 0), 38.0, 62.0),
                                            (25000.0, (3, 6), 44.0, 54.0),
                                            (12000.0, (0, 0), 38.0, 62.0),
                                            (45000.0, (3, 6), 44.0, 54.0)):
        level = level_table(pressure_pa, p, tables, *rows)
        for _ in range(100):
            lat, lon = rng.uniform(south - 1.0, north + 1.0), rng.uniform(-13.0, 29.0)
            t = rng.uniform(-600.0, 9.5 * 3600.0)
            args = (math.radians(lat), math.radians(lon))
            got = level_weather_at(*args, t, p, tables, level)
            inside = covers(*args, 25000.0, t, p, tables) and south <= lat <= north
            assert got[3] == inside
            if inside or rows == (0, 0):
                expected = weather_at(*args, pressure_pa, t, p, tables)
                np.testing.assert_allclose(got[:3], expected[:3], rtol=1e-12, atol=1e-12)


def _unit(lat_deg, lon_deg):
    lat, lon = math.radians(lat_deg), math.radians(lon_deg)
    return np.array([math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon),
                     math.sin(lat)])


def great_circle_flight_time_s(origin, destination, wind, tas_mps=TAS, steps=4000):
    """
    Integrate dt = ds / ground speed along the great circle at radius R + h (RK4 in angle).

    wind(lat_deg, lon_deg, t_s) -> (east, north) m/s; the ground speed is crab-corrected:
    along + sqrt(TAS^2 - cross^2). Independent of the planner: its own geometry and RK4.
    """
    o, d = _unit(*origin), _unit(*destination)
    angle = math.acos(min(1.0, float(o @ d)))
    t_dir = d - (o @ d) * o
    t_dir /= np.linalg.norm(t_dir)
    radius = R + ALTITUDE_M

    def rate(theta, t_s):
        u = math.cos(theta) * o + math.sin(theta) * t_dir
        travel = -math.sin(theta) * o + math.cos(theta) * t_dir
        lat, lon = math.asin(u[2]), math.atan2(u[1], u[0])
        east = np.array([-math.sin(lon), math.cos(lon), 0.0])
        north = np.array([-math.sin(lat) * math.cos(lon), -math.sin(lat) * math.sin(lon),
                          math.cos(lat)])
        course = math.atan2(travel @ east, travel @ north)
        w_e, w_n = wind(math.degrees(lat), math.degrees(lon), t_s)
        along = w_e * math.sin(course) + w_n * math.cos(course)
        cross = w_e * math.cos(course) - w_n * math.sin(course)
        return radius / (along + math.sqrt(tas_mps ** 2 - cross ** 2))

    h = angle / steps
    t_s = 0.0
    for i in range(steps):
        theta = i * h
        k1 = rate(theta, t_s)
        k2 = rate(theta + h / 2, t_s + h / 2 * k1)
        k3 = rate(theta + h / 2, t_s + h / 2 * k2)
        k4 = rate(theta + h, t_s + h * k3)
        t_s += h * (k1 + 2 * k2 + 2 * k3 + k4) / 6
    return t_s


def test_flight_time_through_a_linear_field_is_the_integral_of_ds_over_ground_speed(
        zagreb_london, b747, settings):
    field = europe_field([linear_u, linear_v])
    request = dataclasses.replace(zagreb_london, earth_models=('sphere', 'rotating_sphere'),
                                  weather_id=field.name)
    result = plan(request, b747, settings, weather=field)

    def wind(lat, lon, t_s):
        return (linear_u(T0 + t_s, P_ISA, lat, lon), linear_v(T0 + t_s, P_ISA, lat, lon))
    expected_s = great_circle_flight_time_s(ZAGREB, LONDON, wind)
    calm_s = great_circle_flight_time_s(ZAGREB, LONDON, lambda lat, lon, t: (0.0, 0.0))
    assert abs(expected_s - calm_s) > 60.0          # the wind matters
    for model in result.models:
        assert model.summary.flight_time_s == pytest.approx(expected_s, rel=1e-3)
        # The speed law feeds the field's change forward, not the great circle's turn (as
        # with a constant wind): the TAS stays within 5e-5 of Mach x a.
        np.testing.assert_allclose(model.trajectory.true_airspeed_mps, TAS, rtol=1e-4)


def test_an_isa_deviation_scales_the_true_airspeed_and_the_flight_time(
        zagreb_london, b747, settings):
    deviation_k = 15.0
    request = dataclasses.replace(zagreb_london,
                                  earth_models=('flat', 'sphere', 'rotating_sphere'))
    standard = plan(request, b747, settings)
    warm = plan(dataclasses.replace(request, isa_deviation_k=deviation_k), b747, settings)
    ratio = math.sqrt((T_ISA + deviation_k) / T_ISA)
    for s, w in zip(standard.models, warm.models):
        np.testing.assert_allclose(w.trajectory.temperature_k, T_ISA + deviation_k, rtol=1e-9)
        np.testing.assert_allclose(w.trajectory.true_airspeed_mps, TAS * ratio, rtol=1e-6)
        assert w.summary.flight_time_s == pytest.approx(s.summary.flight_time_s / ratio,
                                                        rel=1e-6)
        if w.earth_model == 'flat':
            # At a given Mach and pressure q = gamma p M^2 / 2 does not depend on the
            # temperature, so with density p / (R T) the lift coefficient (and thrust, fuel
            # flow, mass) is the same at each time. (On the sphere the faster aircraft gets
            # more centrifugal relief, V^2 / r, and needs 7e-5 less lift.)
            n = len(w.trajectory) - 1
            np.testing.assert_allclose(w.trajectory.lift_coefficient[:n],
                                       s.trajectory.lift_coefficient[:n], rtol=1e-9)
            np.testing.assert_allclose(w.trajectory.mass_kg[:n], s.trajectory.mass_kg[:n],
                                       rtol=1e-9)
    # The same deviation from a field: one without t (ISA + deviation), one with t = T_ISA + dT.
    no_t = europe_field([constant(0.0), constant(0.0)])
    warm_t = europe_field([constant(0.0), constant(0.0), constant(T_ISA + deviation_k)])
    assert_same_plan(plan(dataclasses.replace(request, isa_deviation_k=deviation_k), b747,
                          settings, weather=no_t), warm)
    assert_same_plan(plan(request, b747, settings, weather=warm_t), warm)


# Global fields: separable in latitude, longitude and time, so that the bilinear interpolation
# has a closed form: piecewise-linear in each (np.interp, longitude extended periodically).
def zonal(lat):
    return 25.0 + 30.0 * np.cos(np.radians(lat)) ** 2


def waves_east(lon):
    return 8.0 * np.cos(np.radians(lon)) + 5.0 * np.sin(np.radians(3.0 * lon))


def meridional(lat):
    return -3.0 * np.sin(np.radians(2.0 * lat))


def waves_north(lon):
    return 6.0 * np.sin(np.radians(2.0 * lon))


def global_u(t, p, lat, lon):
    return zonal(lat) + waves_east(lon) + 2.0 * (t - T0) / 3600.0


def global_v(t, p, lat, lon):
    return meridional(lat) + waves_north(lon) - 1.0 * (t - T0) / 3600.0


def global_field(convention, step_deg=2.0):
    """Return a global field on a 2-deg grid with the poles, longitudes 0..360 or -180..180."""
    start = 0.0 if convention == '0..360' else -180.0
    longitudes = start + np.arange(0.0, 360.0, step_deg)
    return grid_field([global_u, global_v], np.arange(-90.0, 90.01, step_deg), longitudes,
                      [150, 200, 250, 300], [T0, T0 + 12 * 3600.0], name=f'global {convention}')


def global_closed_form(lat, lon, t_s, step_deg=2.0):
    lats = np.arange(-90.0, 90.01, step_deg)
    lons = np.arange(-360.0, 360.01, step_deg)
    lon = (lon + 180.0) % 360.0 - 180.0
    return (float(np.interp(lat, lats, zonal(lats)) + np.interp(lon, lons, waves_east(lons))
                  + 2.0 * t_s / 3600.0),
            float(np.interp(lat, lats, meridional(lats)) + np.interp(lon, lons,
                                                                     waves_north(lons))
                  - 1.0 * t_s / 3600.0))


@pytest.mark.parametrize('convention', ['0..360', '-180..180'])
def test_global_interpolation_wraps_at_the_antimeridian_and_the_prime_meridian(convention):
    field = global_field(convention)
    assert field.periodic
    rng = np.random.default_rng(3)
    points = [(10.0, 179.3), (-20.0, -179.9), (33.0, 180.0), (5.0, 359.1), (5.0, -0.7),
              (0.0, 0.0), (89.7, 37.0), (-89.9, -123.0), (90.0, 10.0)]
    points += [(rng.uniform(-90, 90), rng.uniform(-540, 540)) for _ in range(200)]
    for lat, lon in points:
        u, v, _, inside = kernel_point(field, lat, lon, 22000.0, 3600.0)
        assert inside, (lat, lon)
        expected_u, expected_v = global_closed_form(lat, lon, 3600.0)
        assert (u, v) == pytest.approx((expected_u, expected_v), rel=1e-9, abs=1e-9), (lat, lon)


def test_an_antimeridian_route_in_a_global_field(b747, settings):
    request = dataclasses.replace(
        _route(NADI, APIA), weather_id='global')
    plans = [plan(request, b747, settings, weather=global_field(c))
             for c in ('0..360', '-180..180')]
    assert_same_plan(plans[0], plans[1], rel=1e-9)
    expected_s = great_circle_flight_time_s(
        NADI, APIA, lambda lat, lon, t: global_closed_form(lat, lon, t))
    for model in plans[0].models:
        assert model.summary.flight_time_s == pytest.approx(expected_s, rel=1e-3)
        lon = model.trajectory.longitude_deg
        assert lon.max() > 179.0 and lon.min() < -179.0      # it crossed


def test_regional_fields_across_the_antimeridian_and_repeated_columns(b747, settings):
    # The same 2-deg grid as global_field, cut to 150..210 E (written past 180) or given
    # with a last column repeating the first (-180..180 inclusive): the same air.
    request = _route(NADI, APIA)
    reference = plan(request, b747, settings, weather=global_field('0..360'))
    regional = grid_field([global_u, global_v], np.arange(-40.0, 10.01, 2.0),
                          np.arange(150.0, 210.01, 2.0), [150, 200, 250, 300],
                          [T0, T0 + 12 * 3600.0], name='pacific')
    assert not regional.periodic
    assert regional.longitude_bounds_deg() == pytest.approx((150.0, -150.0))
    repeated = grid_field([global_u, global_v], np.arange(-90.0, 90.01, 2.0),
                          np.arange(-180.0, 180.01, 2.0), [150, 200, 250, 300],
                          [T0, T0 + 12 * 3600.0], name='repeated')
    assert repeated.periodic and repeated.shape[3] == 180
    for field in (regional, repeated):
        assert_same_plan(plan(request, b747, settings, weather=field), reference, rel=1e-9)


def test_a_route_near_the_pole_in_a_global_field(b747, settings):
    origin, destination = (80.0, -100.0), (80.0, 60.0)
    request = _route(origin, destination)
    result = plan(request, b747, settings, weather=global_field('-180..180'))
    expected_s = great_circle_flight_time_s(
        origin, destination, lambda lat, lon, t: global_closed_form(lat, lon, t))
    for model in result.models:
        assert model.trajectory.latitude_deg.max() > 88.0
        assert model.summary.flight_time_s == pytest.approx(expected_s, rel=1e-3)


def _route(origin, destination, **changes):
    from cruise_planner.physics import RouteRequest
    fields = {'cruise_altitude_m': ALTITUDE_M, 'mach': 0.9, 'mass_kg': 283175.7,
              'aircraft': 'b747', 'earth_models': ('sphere', 'rotating_sphere'),
              'sample_interval_s': 30.0, 'integrator': 'rk4', 'weather_id': 'field'}
    fields.update(changes)
    return RouteRequest(origin[0], origin[1], destination[0], destination[1], **fields)


def test_leaving_the_area_is_an_error_naming_the_point_and_the_bounds(b747, settings):
    # Both ends inside; the great circle bulges north of 50 N between them (to 50.8 N).
    field = grid_field([constant(10.0), constant(0.0)], np.arange(40.0, 50.01, 1.0),
                       np.arange(-30.0, 30.01, 1.0), [200, 250, 300], [T0, T0 + 6 * 3600.0],
                       name='box.grib2')
    with pytest.raises(InvalidRequest) as caught:
        plan(_route((48.0, -25.0), (48.0, 25.0)), b747, settings, weather=field)
    error = caught.value
    assert error.field == 'weather_id'
    message = str(error)
    assert 'outside its area' in message
    assert 'box.grib2 covers latitudes 40.00 N to 50.00 N' in message
    assert 'longitudes 30.00 W to 30.00 E' in message and '200 to 300 hPa' in message
    reported_lat = float(message.split('after departure: ')[1].split(' N,')[0])
    assert 50.0 < reported_lat < 50.2           # where it leaves, not somewhere else
    assert 'at 2017-10-18T1' in message         # the time of the point


def test_leaving_the_times_levels_or_area_at_the_start_is_an_error(
        zagreb_london, b747, settings):
    short = europe_field([constant(0.0), constant(0.0)], times_s=(T0, T0 + 1800.0),
                         name='short')
    request = dataclasses.replace(zagreb_london, weather_id='short')
    with pytest.raises(InvalidRequest, match='outside its times') as caught:
        plan(request, b747, settings, weather=short)
    assert caught.value.field == 'weather_id'
    assert '2017-10-18T12:00:00Z to 2017-10-18T12:30:00Z' in str(caught.value)
    cases = [
        ({'departure_unix_time_s': T0 - 60.0}, 'departure_time'),
        ({'cruise_altitude_m': 5000.0}, 'cruise_altitude_m'),
        ({'origin_latitude_deg': 30.0}, 'origin'),
        ({'destination_longitude_deg': -40.0}, 'destination'),
        ({'wind_east_mps': 5.0}, 'wind_mps'),
    ]
    for changes, field_name in cases:
        with pytest.raises(InvalidRequest) as caught:
            plan(dataclasses.replace(request, **changes), b747, settings, weather=short)
        assert caught.value.field == field_name, changes
    with_t = europe_field([constant(0.0), constant(0.0), constant(T_ISA)])
    with pytest.raises(InvalidRequest) as caught:
        plan(dataclasses.replace(request, isa_deviation_k=3.0), b747, settings, weather=with_t)
    assert caught.value.field == 'isa_deviation_k'


def test_a_field_with_one_time_is_steady(zagreb_london, b747, settings):
    steady = europe_field([constant(-20.0), constant(5.0)], times_s=(T0,))
    request = dataclasses.replace(zagreb_london, weather_id='steady',
                                  departure_unix_time_s=T0 + 86400.0 * 30)
    got = plan(request, b747, settings, weather=steady)
    expected = plan(dataclasses.replace(zagreb_london, wind_east_mps=-20.0, wind_north_mps=5.0),
                    b747, settings)
    assert_same_plan(got, expected)


@pytest.mark.parametrize('change, reason', [
    ({'longitude_deg': np.array([0.0, 1.0, 2.5, 3.0])}, 'evenly spaced'),
    ({'latitude_deg': np.array([40.0, 42.0, 41.0])}, 'neither increasing nor decreasing'),
    ({'pressure_pa': np.array([25000.0])}, 'at least 2 pressure levels'),
    ({'latitude_deg': np.array([80.0, 95.0, 100.0])}, r'within \[-90, 90\]'),
    ({'longitude_deg': np.arange(0.0, 400.0, 10.0)}, 'more than the globe'),
    ({'nan': True}, 'missing'),
    ({'shape': True}, 'shape'),
])
def test_malformed_fields_are_refused(change, reason):
    arrays = {'latitude_deg': np.array([40.0, 41.0, 42.0]),
              'longitude_deg': np.array([0.0, 1.0, 2.0, 3.0]),
              'pressure_pa': np.array([20000.0, 25000.0]), 'unix_time_s': np.array([T0])}
    nan, bad_shape = change.pop('nan', False), change.pop('shape', False)
    arrays.update(change)
    shape = (1, arrays['pressure_pa'].size, arrays['latitude_deg'].size,
             arrays['longitude_deg'].size)
    u = np.zeros(shape)
    if nan:
        u[0, 0, 1, 1] = np.nan
    v = np.zeros(shape[:-1] + (shape[-1] + 1,)) if bad_shape else np.zeros(shape)
    with pytest.raises(InvalidRequest, match=reason) as caught:
        WeatherField(**arrays, wind_east_mps=u, wind_north_mps=v, name='bad')
    assert caught.value.field == 'weather_id' and 'bad' in str(caught.value)


def test_rk4_equals_dop853_through_a_jet_stream(zagreb_london, b747, settings):
    from cruise_planner.weather.synthetic import jet_stream_arrays
    jet = WeatherField(**jet_stream_arrays(), name='jet')
    request = dataclasses.replace(zagreb_london, earth_models=('flat', 'rotating_sphere'),
                                  weather_id='jet')
    fast = plan(request, b747, settings, weather=jet)
    reference = plan(dataclasses.replace(request, integrator='adaptive'), b747,
                     dataclasses.replace(settings, adaptive_rtol=1e-12), weather=jet)
    for f, r in zip(fast.models, reference.models):
        ft, rt = f.trajectory, r.trajectory
        assert ft.time_s[-1] == pytest.approx(rt.time_s[-1], abs=1e-2)
        position_error = R * np.radians(np.hypot(
            ft.latitude_deg - rt.latitude_deg,
            (ft.longitude_deg - rt.longitude_deg) * np.cos(np.radians(rt.latitude_deg))))
        assert np.max(position_error) < 5.0, f.earth_model
        assert abs(ft.mass_kg[-1] - rt.mass_kg[-1]) < 0.05
        assert f.summary.mean_wind_component_mps < -10.0     # the jet is a headwind here


_INTERPRETED = KERNEL_SCRIPT + r"""
from cruise_planner.physics.forecast_field import WeatherField
from cruise_planner.weather.synthetic import jet_stream_arrays
jet = WeatherField(**jet_stream_arrays(), name='jet')
for model in request.earth_models:
    p, tables = kernel_parameters(request, load_aircraft('b747'), model, settings, weather=jet)
    y = initial_state(request, p, tables)
    y[L.LATITUDE] += 0.01; y[L.COURSE] += 0.02; y[L.GAMMA] = 0.001; y[L.ALTITUDE] += 30
    y[L.TIME] = 4000.0
    dydt, aux = np.empty(L.STATE_SIZE), np.empty(L.AUX_SIZE)
    evaluate(y, p, tables, dydt, aux)
    out.append(np.concatenate([y, dydt, aux]).tolist())
print(json.dumps(out))
"""


def test_compiled_weather_kernel_equals_interpreted_python(zagreb_london):
    request = dataclasses.replace(
        zagreb_london, earth_models=('flat', 'sphere', 'rotating_sphere'), weather_id='jet',
        departure_unix_time_s=T0 + 600.0)
    argument = json.dumps(dataclasses.asdict(request))
    compiled, interpreted = compiled_and_interpreted(_INTERPRETED, argument)
    assert np.isfinite(compiled).all()
    assert compiled == pytest.approx(interpreted, rel=1e-12, abs=1e-15)
