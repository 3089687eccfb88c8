# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
A plan with a route objective (physics.plan): the searched track, flown, against the field.

- the flown plan's time is the integral of ds / ground speed along the returned track, computed
  here from the field's arrays (scipy's interpolation, this file's sphere), within 0.5 %;
- the flown optimal plan is never slower than the great-circle plan of the same request flown
  on its own (jet streams in several phases, both directions, and fields of vortices), and
  the reported great-circle figures are that plan's;
- calm air: the flown track saves nothing within the integration's tolerance; no field: the
  great circle itself, saving exactly 0;
- the nav log and trajectory are the flown track's; rotating_ellipsoid works; the progress
  hears the search, the models, then the comparison; bad objectives and fields too small for
  the corridor are InvalidRequest naming the field.
"""

from dataclasses import replace
import math

from cruise_planner.physics import plan
from cruise_planner.physics import RouteRequest
from cruise_planner.physics import WeatherField
from cruise_planner.physics.errors import Canceled
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.planner import COMPARISON_STAGE
from cruise_planner.physics.planner import SEARCH_STAGE
from cruise_planner.physics.request import Waypoint
from cruise_planner.weather.synthetic import jet_stream_arrays
from geographiclib.geodesic import Geodesic
import numpy as np
import pytest
from scipy.interpolate import RegularGridInterpolator

T0 = 1508328000.0            # 2017-10-18T12:00:00Z, the synthetic jet's first time
R = 6371000.0
ALTITUDE_M = 11000.0
MACH = 0.85
JFK = (40.6413, -73.7781)
LHR = (51.4700, -0.4543)
AREA_DEG = (20.0, 75.0, -90.0, 30.0)


def steady_field(latitude_deg, longitude_deg, u, v, temperature, name='steady'):
    """Return a field steady in time with the same values [lat, lon] at 200 and 300 hPa."""
    def stack(values):
        return np.broadcast_to(values, (1, 2) + values.shape).astype(float)
    return WeatherField(latitude_deg, longitude_deg, np.array([20000.0, 30000.0]), [T0],
                        stack(u), stack(v), stack(temperature), name=name)


def jet_at(hours):
    """Return the synthetic jet at 250 hPa, ``hours`` after its first time, held steady."""
    arrays = jet_stream_arrays(0.5, AREA_DEG, (0.0, float(hours)))
    level = list(arrays['pressure_pa']).index(25000.0)
    return steady_field(arrays['latitude_deg'], arrays['longitude_deg'],
                        *(arrays[name][-1, level] for name in
                          ('wind_east_mps', 'wind_north_mps', 'temperature_k')),
                        name=f'jet_{hours}h')


def vortex_field(seed):
    """Return a steady field of Gaussian vortices (u = -d psi/dy, v = d psi/dx)."""
    rng = np.random.default_rng(seed)
    lat, lon = np.arange(20.0, 75.01, 0.5), np.arange(-90.0, 30.01, 0.5)
    y = R * np.radians(lat)[:, None]
    x = R * np.cos(np.radians(47.0)) * np.radians(lon)[None, :]
    psi = np.zeros((lat.size, lon.size))
    for _ in range(8):
        x0 = R * np.cos(np.radians(47.0)) * np.radians(rng.uniform(-70.0, 0.0))
        y0 = R * np.radians(rng.uniform(40.0, 55.0))
        radius = rng.uniform(300e3, 700e3)
        strength = rng.choice([-1, 1]) * rng.uniform(30.0, 60.0) * radius * math.sqrt(math.e)
        psi += strength * np.exp(-((x - x0) ** 2 + (y - y0) ** 2) / (2 * radius ** 2))
    temperature = np.full_like(psi, 217.0) + 3.0 * np.sin(np.radians(4 * lon))[None, :]
    return steady_field(lat, lon, -np.gradient(psi, y[:, 0], axis=0),
                        np.gradient(psi, x[0], axis=1), temperature, name=f'vortices_{seed}')


def calm_field():
    lat, lon = np.arange(20.0, 75.01, 1.0), np.arange(-90.0, 30.01, 1.0)
    zero = np.zeros((lat.size, lon.size))
    return steady_field(lat, lon, zero, zero, zero + 216.65, name='calm')


def request_for(origin, destination, b747, objective='time', models=('rotating_sphere',),
                weather_id='field'):
    return RouteRequest(*origin, *destination, ALTITUDE_M, MACH, b747.reference_mass_kg,
                        'b747', models, 30.0, 'rk4', weather_id=weather_id,
                        route_objective=objective)


def unit(lat_deg, lon_deg):
    lat, lon = np.radians(lat_deg), np.radians(lon_deg)
    return np.stack([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)], -1)


def integrated_time_s(field, latitude_deg, longitude_deg, samples=40):
    """
    Return the integral of ds / ground speed along great-circle legs through the points.

    On a sphere of radius R + h; the wind and temperature interpolated bilinearly (scipy) in
    the field's arrays at its first time and level; the aircraft crabs into the cross wind at
    the TAS of the Mach and the local speed of sound: gs = w_along + sqrt(TAS^2 - w_cross^2).
    """
    grid = (field.latitude_deg, field.longitude_deg)
    u, v, temperature = (RegularGridInterpolator(grid, values[0, 0]) for values in
                         (field.wind_east_mps, field.wind_north_mps, field.temperature_k))
    points = unit(np.asarray(latitude_deg), np.asarray(longitude_deg))
    total_s = 0.0
    for a, b in zip(points[:-1], points[1:]):
        angle = math.acos(min(1.0, float(a @ b)))
        tangent = (b - (a @ b) * a) / math.sin(angle)
        theta = angle * (np.arange(samples) + 0.5) / samples
        point = np.cos(theta)[:, None] * a + np.sin(theta)[:, None] * tangent
        travel = -np.sin(theta)[:, None] * a + np.cos(theta)[:, None] * tangent
        p_lat = np.arcsin(point[:, 2])
        p_lon = np.arctan2(point[:, 1], point[:, 0])
        east = np.stack([-np.sin(p_lon), np.cos(p_lon), 0 * p_lon], -1)
        north = np.stack([-np.sin(p_lat) * np.cos(p_lon), -np.sin(p_lat) * np.sin(p_lon),
                          np.cos(p_lat)], -1)
        sin_c, cos_c = np.sum(travel * east, -1), np.sum(travel * north, -1)
        where = np.stack([np.degrees(p_lat), np.degrees(p_lon)], -1)
        w_e, w_n = u(where), v(where)
        airspeed = MACH * np.sqrt(1.4 * 287.05287 * temperature(where))
        along = w_e * sin_c + w_n * cos_c
        cross = w_e * cos_c - w_n * sin_c
        total_s += float(np.sum((R + ALTITUDE_M) * angle / samples
                                / (along + np.sqrt(airspeed ** 2 - cross ** 2))))
    return total_s


def track_of(route_plan, request):
    """Return the flown track's points (latitudes, longitudes) from the origin to the end."""
    points = [(request.origin_latitude_deg, request.origin_longitude_deg)] + [
        (w['latitude_deg'], w['longitude_deg'])
        for w in route_plan.optimized.as_dict()['waypoints']] + [
        (request.destination_latitude_deg, request.destination_longitude_deg)]
    return np.array(points).T


def test_the_flown_time_is_the_integral_of_ds_over_ground_speed_on_the_track(b747, settings):
    field = jet_at(0)
    for origin, destination in ((JFK, LHR), (LHR, JFK)):
        request = request_for(origin, destination, b747)
        route_plan = plan(request, b747, settings, field)
        latitude_deg, longitude_deg = track_of(route_plan, request)
        assert len(latitude_deg) > 10
        flown_s = route_plan.models[0].summary.flight_time_s
        assert flown_s == pytest.approx(
            integrated_time_s(field, latitude_deg, longitude_deg), rel=0.005)
        # And the great circle's reported time is that integral along the great circle.
        line = Geodesic(R, 0.0).InverseLine(*origin, *destination)
        s = np.linspace(0.0, line.s13, 41)
        positions = [line.Position(d) for d in s]
        assert route_plan.optimized.great_circle_time_s == pytest.approx(integrated_time_s(
            field, [p['lat2'] for p in positions], [p['lon2'] for p in positions]), rel=0.005)


@pytest.mark.parametrize('field', [jet_at(0), jet_at(30), vortex_field(3), vortex_field(8)],
                         ids=lambda field: field.name)
def test_the_flown_optimal_plan_is_never_slower_than_the_great_circle(b747, settings, field):
    for origin, destination in ((JFK, LHR), (LHR, JFK)):
        request = request_for(origin, destination, b747, weather_id=field.name)
        optimal = plan(request, b747, settings, field)
        great = plan(replace(request, route_objective='great_circle'), b747, settings, field)
        great_s = great.models[0].summary.flight_time_s
        # The comparison the plan reports is the great-circle plan flown on its own.
        assert optimal.optimized.great_circle_time_s == pytest.approx(great_s, rel=1e-9)
        assert optimal.optimized.great_circle_fuel_kg == pytest.approx(
            great.models[0].summary.fuel_burned_kg, rel=1e-9)
        flown_s = optimal.models[0].summary.flight_time_s
        assert flown_s <= great_s * (1 + 1e-4)
        assert optimal.optimized.saving_s == pytest.approx(great_s - flown_s, abs=1e-6)


def test_the_jet_eastbound_saves_time_and_westbound_too_by_leaving_it(b747, settings):
    field = jet_at(0)
    east = plan(request_for(JFK, LHR, b747), b747, settings, field).optimized
    west = plan(request_for(LHR, JFK, b747), b747, settings, field).optimized
    # Both by more than a minute: eastbound the jet's core carries, westbound it is avoided.
    assert east.saving_s > 60.0 and west.saving_s > 60.0
    assert east.saving_kg > 0.0 and west.saving_kg > 0.0


def test_in_calm_air_the_flown_track_saves_nothing(b747, settings):
    request = request_for(JFK, LHR, b747, weather_id='calm')
    route_plan = plan(request, b747, settings, calm_field())
    optimized = route_plan.optimized
    assert optimized.waypoints
    # Within the integration's own tolerance (the waypoints on the circle make no turns).
    assert abs(optimized.saving_s) <= 1e-5 * optimized.great_circle_time_s
    assert abs(optimized.saving_kg) <= 1e-5 * optimized.great_circle_fuel_kg
    # The waypoints lie on the great circle.
    line = Geodesic(R, 0.0).Inverse(*JFK, *LHR)
    for _, lat, lon in optimized.waypoints:
        first = Geodesic(R, 0.0).Inverse(*JFK, lat, lon)
        rest = Geodesic(R, 0.0).Inverse(lat, lon, *LHR)
        assert first['s12'] + rest['s12'] - line['s12'] < 50.0


def test_without_a_field_the_answer_is_the_great_circle_with_saving_zero(b747, settings):
    request = request_for(JFK, LHR, b747, weather_id='')
    route_plan = plan(request, b747, settings, None)
    direct = plan(replace(request, route_objective='great_circle'), b747, settings, None)
    optimized = route_plan.optimized
    assert optimized.waypoints == () and optimized.objective == 'time'
    assert optimized.saving_s == 0.0 and optimized.saving_kg == 0.0
    assert optimized.great_circle_time_s == direct.models[0].summary.flight_time_s
    assert route_plan.models[0].summary.flight_time_s == direct.models[0].summary.flight_time_s


def test_the_nav_log_and_trajectory_are_the_flown_tracks(b747, settings):
    field = jet_at(0)
    route_plan = plan(request_for(JFK, LHR, b747), b747, settings, field)
    result = route_plan.models[0]
    names = [name for name, _, _ in route_plan.optimized.waypoints]
    assert [entry.to_name for entry in result.nav_log][:-1] == names
    assert [w.name for w in route_plan.request.waypoints] == names
    for entry in result.nav_log:
        assert entry.passed_within_m < 5000.0   # fly-by: the turn cuts the corner
    # The trajectory passes by each waypoint (within the fly-by's cut), not along the circle.
    trajectory = result.trajectory
    for _, lat, lon in route_plan.optimized.waypoints:
        nearest = min(Geodesic(R, 0.0).Inverse(lat, lon, a, b)['s12'] for a, b in
                      zip(trajectory.latitude_deg, trajectory.longitude_deg))
        assert nearest < 10000.0
    # And it leaves the great circle by as much as the track does (the jet is ~300 km off).
    normal = np.cross(unit(*JFK), unit(*LHR))
    normal /= np.linalg.norm(normal)
    flown_off_m = R * np.max(np.abs(np.arcsin(unit(trajectory.latitude_deg,
                                                   trajectory.longitude_deg) @ normal)))
    track_off_m = R * max(abs(math.asin(float(unit(lat, lon) @ normal)))
                          for _, lat, lon in route_plan.optimized.waypoints)
    assert track_off_m > 100e3
    assert flown_off_m == pytest.approx(track_off_m, rel=0.05)


def test_the_rotating_ellipsoid_flies_its_own_search(b747, settings):
    field = jet_at(0)
    request = request_for(JFK, LHR, b747, models=('rotating_sphere', 'rotating_ellipsoid'))
    route_plan = plan(request, b747, settings, field)
    optimized = route_plan.optimized
    assert optimized.earth_model == 'rotating_ellipsoid'
    assert [m.earth_model for m in route_plan.models] == list(request.earth_models)
    ellipsoid = route_plan.model('rotating_ellipsoid').summary
    assert ellipsoid.arrival_miss_m < 1000.0
    assert optimized.saving_s > 60.0
    assert ellipsoid.flight_time_s == pytest.approx(optimized.predicted_time_s, rel=0.005)
    # The replay of the sphere's plan in the ellipsoid's world is there, as for any route.
    assert [replay.model for replay in route_plan.replays] == ['rotating_sphere']


def test_progress_hears_the_search_then_the_models_then_the_comparison(b747, settings):
    field = jet_at(0)
    request = request_for(JFK, LHR, b747, models=('sphere', 'rotating_sphere'))
    heard = []
    plan(request, b747, settings, field,
         progress=lambda stage, fraction, *_: heard.append((stage, fraction)) or True)
    stages = [stage for stage, _ in heard]
    order = [stage for index, stage in enumerate(stages) if stage not in stages[:index]]
    assert order == [SEARCH_STAGE, 'sphere', 'rotating_sphere', COMPARISON_STAGE]
    for stage in order:
        fractions = [fraction for name, fraction in heard if name == stage]
        assert fractions == sorted(fractions) and 0.0 <= fractions[0] <= fractions[-1] <= 1.0
    assert [f for s, f in heard if s == SEARCH_STAGE][-1] == 1.0
    for stop in (SEARCH_STAGE, COMPARISON_STAGE):
        with pytest.raises(Canceled):
            plan(request, b747, settings, field,
                 progress=lambda stage, *_, stop=stop: stage != stop)


def test_bad_objectives_and_small_fields_are_invalid_requests(b747, settings):
    field = jet_at(0)
    with pytest.raises(InvalidRequest) as caught:
        plan(request_for(JFK, LHR, b747, objective='shortest'), b747, settings, field)
    assert caught.value.field == 'route_objective'
    assert all(name in caught.value.reason for name in ('great_circle', 'time', 'fuel'))
    via = replace(request_for(JFK, LHR, b747), waypoints=(Waypoint('MID', 50.0, -40.0),))
    with pytest.raises(InvalidRequest, match='waypoints') as caught:
        plan(via, b747, settings, field)
    assert caught.value.field == 'route_objective'
    lat, lon = np.arange(38.0, 56.01, 0.5), np.arange(-80.0, 5.01, 0.5)
    zero = np.zeros((lat.size, lon.size))
    narrow = steady_field(lat, lon, zero, zero, zero + 216.65, name='narrow')
    with pytest.raises(InvalidRequest) as caught:
        plan(request_for(JFK, LHR, b747, weather_id='narrow'), b747, settings, narrow)
    assert caught.value.field == 'weather_id'
    assert 'corridor' in caught.value.reason and narrow.bounds_text() in caught.value.reason
