# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The wind-optimal track search (physics/route_search/) against independent results.

- calm air: the track is the WGS-84 geodesic (geographiclib), the saving 0, the time the
  geodesic's length at the cruise height over the TAS;
- Zermelo's problem on a flat Earth with a linear shear u = k y: the closed-form track and
  time (Bryson and Ho, Applied Optimal Control, 1975, sec. 2.7);
- fields with several vortices: the track is never slower than the great circle, nor than the
  best track of a brute-force search written here over the same corridor on a lateral grid
  three times finer, both timed here by an integration of ds / ground speed with this file's
  own geometry and scipy's interpolation of the field's arrays; the track's predicted time is
  that integral;
- the synthetic jet stream: eastbound the track moves into the jet, westbound out of it;
  through the jet as it drifts, the predicted time is that of an integration here that takes
  the air at the time the aircraft gets there, and the track beats the one searched in the
  jet frozen at departure;
- the fuel objective leans toward the equator (lower normal gravity, more Eotvos relief).
"""

import math

from cruise_planner.physics import WeatherField
from cruise_planner.physics.errors import Canceled
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.packing import kernel_parameters
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.route_search import optimal_track
from cruise_planner.physics.route_search import SearchSettings
from cruise_planner.weather.synthetic import jet_stream_arrays
from geographiclib.geodesic import Geodesic
import numpy as np
import pytest
from scipy.interpolate import RegularGridInterpolator
from scipy.optimize import brentq

T0 = 1508328000.0            # 2017-10-18T12:00:00Z
R = 6371000.0
ALTITUDE_M = 11000.0
MACH = 0.85
#: The ISA at 11000 m written out here (ISO 2533).
T_ISA = 288.15 - 0.0065 * 6356766.0 * ALTITUDE_M / (6356766.0 + ALTITUDE_M)
LEVELS_PA = np.array([200.0, 300.0]) * 100.0


def sound_speed(temperature_k):
    return np.sqrt(1.4 * 287.05287 * temperature_k)


def level_field(latitude_deg, longitude_deg, u, v, temperature=None, name='test'):
    """Return a steady field with the same values [lat, lon] on two levels around 11000 m."""
    def stack(values):
        return None if values is None else np.broadcast_to(
            values, (1, 2) + values.shape).astype(float)
    return WeatherField(latitude_deg, longitude_deg, LEVELS_PA, [T0], stack(u), stack(v),
                        stack(temperature), name=name)


def search(field, origin, destination, b747, settings, model='rotating_sphere',
           objective='time', mach=MACH, **corridor):
    request = RouteRequest(*origin, *destination, ALTITUDE_M, mach, b747.reference_mass_kg,
                           'b747', (model,), 30.0, 'rk4', weather_id=field.name)
    params, tables = kernel_parameters(request, b747, model, settings, weather=field)
    return optimal_track(params, tables, origin, destination, request.mass_kg, objective,
                         SearchSettings(**corridor), weather=field)


# --- an integration of ds / ground speed of this file's own (sphere of radius R) ------------

def unit(lat_deg, lon_deg):
    lat, lon = np.radians(lat_deg), np.radians(lon_deg)
    return np.stack([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)], -1)


class SphereTimer:
    """Time great-circle legs on the sphere at R + h through a field's arrays (scipy)."""

    def __init__(self, latitude_deg, longitude_deg, u, v, temperature=None, samples=24):
        def interpolator(values):
            # Off the field: NaN, which makes a leg there unflyable (inf).
            return RegularGridInterpolator((latitude_deg, longitude_deg), values,
                                           bounds_error=False, fill_value=np.nan)
        self.u, self.v = interpolator(u), interpolator(v)
        self.t = None if temperature is None else interpolator(temperature)
        self.samples = samples

    def legs_s(self, a, b):
        """Return the times (s) of the legs a[..] -> b[..] (unit vectors), midpoint rule."""
        dot = np.clip(np.sum(a * b, -1), -1.0, 1.0)
        angle = np.arccos(dot)
        tangent = b - dot[..., None] * a
        tangent /= np.linalg.norm(tangent, axis=-1, keepdims=True)
        u = (np.arange(self.samples) + 0.5) / self.samples
        theta = angle[..., None] * u
        point = (np.cos(theta)[..., None] * a[..., None, :]
                 + np.sin(theta)[..., None] * tangent[..., None, :])
        travel = (-np.sin(theta)[..., None] * a[..., None, :]
                  + np.cos(theta)[..., None] * tangent[..., None, :])
        lat = np.arcsin(np.clip(point[..., 2], -1.0, 1.0))
        lon = np.arctan2(point[..., 1], point[..., 0])
        east = np.stack([-np.sin(lon), np.cos(lon), np.zeros_like(lon)], -1)
        north = np.stack([-np.sin(lat) * np.cos(lon), -np.sin(lat) * np.sin(lon), np.cos(lat)],
                         -1)
        sin_c, cos_c = np.sum(travel * east, -1), np.sum(travel * north, -1)
        where = np.stack([np.degrees(lat), np.degrees(lon)], -1)
        w_e, w_n = self.u(where), self.v(where)
        temperature = T_ISA if self.t is None else self.t(where)
        airspeed = MACH * sound_speed(temperature)
        along = w_e * sin_c + w_n * cos_c
        cross = w_e * cos_c - w_n * sin_c
        ground_speed = along + np.sqrt(airspeed ** 2 - cross ** 2)
        ds = (R + ALTITUDE_M) * angle / self.samples
        times = np.sum(ds[..., None] / ground_speed, -1)
        return np.where(np.isnan(times), np.inf, times)

    def track_s(self, latitude_deg, longitude_deg):
        points = unit(np.asarray(latitude_deg), np.asarray(longitude_deg))
        return float(np.sum(self.legs_s(points[:-1], points[1:])))


def corridor_nodes(origin, destination, stations, offsets_m):
    """Return the unit vectors of nodes at offsets (+ right) of even great-circle stations."""
    o, d = unit(*origin), unit(*destination)
    normal = np.cross(o, d)
    normal /= np.linalg.norm(normal)
    angle = math.acos(float(o @ d))
    along = np.cross(normal, o)
    theta = np.linspace(0.0, angle, stations)[:, None, None]
    base = np.cos(theta) * o + np.sin(theta) * along
    side = np.asarray(offsets_m)[None, :, None] / R
    return np.cos(side) * base - np.sin(side) * normal       # right of travel is -normal


def brute_force_s(timer, origin, destination, stations, half_width_m, lateral, max_angle_deg):
    """Return the best time over every track through the corridor's grid (all edges)."""
    offsets = np.linspace(-half_width_m, half_width_m, lateral)
    nodes = corridor_nodes(origin, destination, stations, offsets)
    length = R * math.acos(float(unit(*origin) @ unit(*destination)))
    station_m = np.linspace(0.0, length, stations)
    tan_max = math.tan(math.radians(max_angle_deg))
    bound = np.minimum(half_width_m, tan_max * np.minimum(station_m, length - station_m))
    allowed = np.abs(offsets)[None, :] <= bound[:, None] + 1.0
    stage = station_m[1]
    best = np.where(np.arange(lateral) == lateral // 2, 0.0, np.inf)
    jump = np.abs(offsets[:, None] - offsets[None, :]) <= tan_max * stage + 1.0
    for k in range(stations - 1):
        legs = timer.legs_s(np.broadcast_to(nodes[k][:, None, :], (lateral, lateral, 3)),
                            np.broadcast_to(nodes[k + 1][None, :, :], (lateral, lateral, 3)))
        legs = np.where(jump & allowed[k][:, None] & allowed[k + 1][None, :], legs, np.inf)
        best = np.min(best[:, None] + legs, axis=0)
    return float(best[lateral // 2])


def vortex_field(seed):
    """Return a field of Gaussian vortices (u = -d psi/dy, v = d psi/dx) and warm spots."""
    rng = np.random.default_rng(seed)
    lat = np.arange(34.0, 62.01, 0.5)
    lon = np.arange(-26.0, 26.01, 0.5)
    y = R * np.radians(lat)[:, None]
    x = R * np.cos(np.radians(48.0)) * np.radians(lon)[None, :]
    psi = np.zeros((lat.size, lon.size))
    temperature = np.full_like(psi, T_ISA)
    for _ in range(6):
        x0 = R * np.cos(np.radians(48.0)) * np.radians(rng.uniform(-18, 18))
        y0 = R * np.radians(rng.uniform(40, 56))
        radius = rng.uniform(250e3, 500e3)
        strength = rng.choice([-1, 1]) * rng.uniform(30.0, 60.0) * radius * math.sqrt(math.e)
        psi += strength * np.exp(-((x - x0) ** 2 + (y - y0) ** 2) / (2 * radius ** 2))
        temperature += rng.uniform(-4, 4) * np.exp(-((x - x0) ** 2 + (y - y0 + radius) ** 2)
                                                   / (2 * radius ** 2))
    u = -np.gradient(psi, y[:, 0], axis=0)
    v = np.gradient(psi, x[0], axis=1)
    return lat, lon, u, v, temperature


# --- calm air -------------------------------------------------------------------------------

def test_in_calm_air_the_track_is_the_geodesic(b747, settings):
    lat, lon = np.arange(30.0, 66.01, 1.0), np.arange(-80.0, 10.01, 1.0)
    calm = level_field(lat, lon, np.zeros((lat.size, lon.size)), np.zeros((lat.size, lon.size)))
    origin, destination = (40.64, -73.78), (51.47, -0.45)       # JFK - LHR, 5,555 km
    track = search(calm, origin, destination, b747, settings, model='rotating_ellipsoid')
    wgs84 = Geodesic.WGS84
    length_m = wgs84.Inverse(*origin, *destination)['s12']
    for lat_w, lon_w in zip(track.latitude_deg[1:-1], track.longitude_deg[1:-1]):
        first = wgs84.Inverse(*origin, lat_w, lon_w)['s12']
        second = wgs84.Inverse(lat_w, lon_w, *destination)['s12']
        # A point d off the geodesic lengthens it by d^2 / 2 (1 / first + 1 / second).
        excess = max(0.0, first + second - length_m)
        assert math.sqrt(2.0 * excess / (1.0 / first + 1.0 / second)) < 100.0
    assert track.great_circle_time_s - track.time_s == pytest.approx(0.0, abs=1e-6)
    assert track.great_circle_time_s - track.time_s >= -1e-9
    # The geodesic flown at the cruise height (ds grows by h / R) at the ISA's TAS.
    expected_s = length_m * (1.0 + ALTITUDE_M / R) / (MACH * sound_speed(T_ISA))
    assert track.time_s == pytest.approx(expected_s, rel=2e-5)


# --- Zermelo's closed form ----------------------------------------------------------------

def test_a_linear_shear_on_a_flat_earth_gives_zermelos_track_and_time(b747, settings):
    # u = k y, v = 0 on Zermelo's plane (x east, y north in the field's equirectangular map
    # at R + h about the origin), from (0, 0) to (X, 0). Heading theta from east: Zermelo's
    # law d theta / dt = -k cos^2 theta, so tan(theta) = tan(theta0) - k t, and with
    # y(X) = 0 the heading ends at -theta0: T = 2 tan(theta0) / k,
    # y = (V/k) (sec theta0 - sec theta), x = -(V/k) (G(theta) - G(theta0)),
    # G = ln(sec + tan) / 2 + sec(theta0) tan - sec tan / 2, where X fixes theta0.
    k, x_end = 2e-4, 2.0e6
    radius = R + ALTITUDE_M
    lat, lon = np.arange(-10.0, 10.01, 1.0), np.arange(-5.0, 25.01, 1.0)
    u = k * radius * np.radians(lat)[:, None] * np.ones(lon.size)
    shear = level_field(lat, lon, u, np.zeros_like(u), name='shear')
    destination = (0.0, math.degrees(x_end / radius))
    track = search(shear, (0.0, 0.0), destination, b747, settings, model='flat', mach=0.9)
    speed = 0.9 * sound_speed(T_ISA)
    scale = speed / k
    theta0 = brentq(lambda th: math.log(1 / math.cos(th) + math.tan(th))
                    + math.tan(th) / math.cos(th) - x_end / scale, 1e-6, 1.5)

    def g(th):
        return (0.5 * math.log(1 / math.cos(th) + math.tan(th))
                + math.tan(th) / math.cos(theta0) - 0.5 * math.tan(th) / math.cos(th))

    def y_at(x):
        th = brentq(lambda th: -scale * (g(th) - g(theta0)) - x, -theta0, theta0)
        return scale * (1 / math.cos(theta0) - 1 / math.cos(th))

    expected_y = np.array([y_at(x) for x in track.station_m[1:-1]])
    top = scale * (1 / math.cos(theta0) - 1)
    assert top > 250e3                        # the shear moves the track far from the line
    got_y = -track.offset_m[1:-1]             # + right of eastbound travel is south
    assert np.max(np.abs(got_y - expected_y)) <= 1e-3 * top
    # And the map: a node's latitude is its y over R + h.
    np.testing.assert_allclose(np.radians(track.latitude_deg[1:-1]) * radius, got_y, rtol=1e-9)
    expected_t = 2 * math.tan(theta0) / k
    assert track.time_s == pytest.approx(expected_t, rel=1e-3)
    assert track.time_s >= expected_t * (1 - 1e-9)          # nothing beats the optimum
    assert track.great_circle_time_s == pytest.approx(x_end / speed, rel=1e-9)


# --- any field: never slower than the great circle or a finer brute force -------------------

@pytest.mark.parametrize('seed', [1, 4])
def test_never_slower_than_the_great_circle_or_a_finer_brute_force(b747, settings, seed):
    lat, lon, u, v, temperature = vortex_field(seed)
    field = level_field(lat, lon, u, v, temperature, name=f'vortices{seed}')
    timer = SphereTimer(lat, lon, u, v, temperature)
    origin, destination = (44.0, -19.0), (52.0, 17.0)
    search_corridor = SearchSettings()
    track = search(field, origin, destination, b747, settings)
    mine_s = timer.track_s(track.latitude_deg, track.longitude_deg)
    stations = len(track.latitude_deg)
    gc_s = timer.track_s(*np.degrees(np.array(
        [[math.asin(p[2]), math.atan2(p[1], p[0])]
         for p in corridor_nodes(origin, destination, stations, [0.0])[:, 0]])).T)
    brute_s = brute_force_s(timer, origin, destination, stations, track.half_width_m,
                            3 * (search_corridor.lateral_nodes - 1) + 1,
                            search_corridor.max_track_angle_deg)
    assert mine_s <= gc_s
    assert mine_s <= brute_s * (1 + 1e-5)
    # The search's own figures are this integral's.
    assert track.time_s == pytest.approx(mine_s, rel=1e-4)
    assert track.great_circle_time_s == pytest.approx(gc_s, rel=1e-4)


# --- the jet stream ---------------------------------------------------------------------------

def test_eastbound_rides_the_jet_westbound_leaves_it(b747, settings):
    arrays = jet_stream_arrays(0.5)
    jet = WeatherField(arrays['latitude_deg'], arrays['longitude_deg'], arrays['pressure_pa'],
                       arrays['unix_time_s'][:1], arrays['wind_east_mps'][:1],
                       arrays['wind_north_mps'][:1], arrays['temperature_k'][:1], name='jet')
    west, east = (44.0, -32.0), (47.0, 32.0)

    def distance_from_axis_deg(latitude_deg, longitude_deg):
        # The jet's axis at the start (synthetic.jet_stream_arrays): 50 + 6 sin(k (lon + 10)).
        axis = 50.0 + 6.0 * np.sin(2 * math.pi / 60.0 * (longitude_deg + 10.0))
        return float(np.mean(np.abs(latitude_deg - axis)))

    for origin, destination, toward in ((west, east, True), (east, west, False)):
        track = search(jet, origin, destination, b747, settings)
        line = corridor_nodes(origin, destination, len(track.latitude_deg), [0.0])[1:-1, 0]
        on_track = distance_from_axis_deg(track.latitude_deg[1:-1], track.longitude_deg[1:-1])
        on_line = distance_from_axis_deg(np.degrees(np.arcsin(line[:, 2])),
                                         np.degrees(np.arctan2(line[:, 1], line[:, 0])))
        assert (on_track < on_line - 0.5) if toward else (on_track > on_line + 1.0)
        assert track.time_s < track.great_circle_time_s * (0.99 if toward else 0.97)


def timed_track_s(arrays, latitude_deg, longitude_deg, samples=24):
    """
    Return the time (s) along great-circle legs through a field that changes in time.

    The air at each point is the field's at the time the aircraft gets there (the sum of
    ds / ground speed so far), interpolated by scipy in time, ln(pressure), latitude and
    longitude; the TAS is the Mach times the speed of sound of its temperature.
    """
    grid = ((arrays['unix_time_s'] - arrays['unix_time_s'][0]),
            np.log(arrays['pressure_pa']), arrays['latitude_deg'], arrays['longitude_deg'])
    u, v, t = (RegularGridInterpolator(grid, arrays[name]) for name in
               ('wind_east_mps', 'wind_north_mps', 'temperature_k'))
    level = math.log(101325.0 * (T_ISA / 288.15) ** (9.80665 / (0.0065 * 287.05287)))
    points = unit(np.asarray(latitude_deg), np.asarray(longitude_deg))
    elapsed = 0.0
    for a, b in zip(points[:-1], points[1:]):
        angle = math.acos(min(1.0, float(a @ b)))
        tangent = (b - (a @ b) * a) / math.sin(angle)
        for theta in (np.arange(samples) + 0.5) / samples * angle:
            point = math.cos(theta) * a + math.sin(theta) * tangent
            travel = -math.sin(theta) * a + math.cos(theta) * tangent
            lat, lon = math.asin(point[2]), math.atan2(point[1], point[0])
            sin_c = travel @ np.array([-math.sin(lon), math.cos(lon), 0.0])
            cos_c = travel @ np.array([-math.sin(lat) * math.cos(lon),
                                       -math.sin(lat) * math.sin(lon), math.cos(lat)])
            where = (elapsed, level, math.degrees(lat), math.degrees(lon))
            w_e, w_n, temperature = (float(f(where)) for f in (u, v, t))
            airspeed = MACH * sound_speed(temperature)
            along, cross = w_e * sin_c + w_n * cos_c, w_e * cos_c - w_n * sin_c
            elapsed += (R + ALTITUDE_M) * angle / samples / (
                along + math.sqrt(airspeed ** 2 - cross ** 2))
    return elapsed


def test_through_a_moving_jet_the_air_is_taken_when_the_aircraft_gets_there(b747, settings):
    arrays = jet_stream_arrays(0.5, hours=(0.0, 6.0, 12.0))
    moving = WeatherField(**arrays, name='moving')
    steady = WeatherField(**{**arrays, 'unix_time_s': arrays['unix_time_s'][:1],
                             **{name: arrays[name][:1] for name in
                                ('wind_east_mps', 'wind_north_mps', 'temperature_k')}},
                          name='steady')
    for origin, destination in (((44.0, -32.0), (47.0, 32.0)), ((47.0, 32.0), (44.0, -32.0))):
        track = search(moving, origin, destination, b747, settings)
        assert track.time_s == pytest.approx(
            timed_track_s(arrays, track.latitude_deg, track.longitude_deg), rel=1e-4)
        frozen = search(steady, origin, destination, b747, settings)
        # The jet drifts east 0.5 deg/h: flown through the moving field, the track searched
        # in the frozen one is slower than the one searched in the moving field.
        assert timed_track_s(arrays, frozen.latitude_deg, frozen.longitude_deg) > \
            track.time_s + 10.0


def test_the_fuel_track_leans_toward_the_equator(b747, settings):
    # Calm air, uniform temperature: the least-time track is the great circle, but the lift
    # (and so the drag and the fuel) is lower where normal gravity is lower and the Eotvos
    # relief of an eastbound flight higher: toward the equator.
    lat, lon = np.arange(20.0, 70.01, 1.0), np.arange(-40.0, 40.01, 1.0)
    calm = level_field(lat, lon, np.zeros((lat.size, lon.size)), np.zeros((lat.size, lon.size)))
    origin, destination = (45.0, -30.0), (45.0, 30.0)
    fastest = search(calm, origin, destination, b747, settings, objective='time')
    thriftiest = search(calm, origin, destination, b747, settings, objective='fuel')
    assert np.max(np.abs(fastest.offset_m)) < 100.0
    assert np.all(thriftiest.offset_m[1:-1] > 0.0)          # right of eastbound: south
    assert np.max(thriftiest.offset_m) > 1000.0
    assert thriftiest.fuel_kg < fastest.fuel_kg
    assert thriftiest.time_s > fastest.time_s


# --- errors ---------------------------------------------------------------------------------

def test_a_field_that_does_not_cover_the_corridor_is_an_error_naming_its_bounds(b747, settings):
    lat, lon = np.arange(44.0, 53.01, 0.5), np.arange(-25.0, 25.01, 0.5)
    narrow = level_field(lat, lon, np.zeros((lat.size, lon.size)),
                         np.zeros((lat.size, lon.size)), name='narrow')
    with pytest.raises(InvalidRequest) as caught:
        search(narrow, (46.0, -20.0), (50.0, 20.0), b747, settings)
    assert caught.value.field == 'weather_id'
    assert 'corridor' in caught.value.reason
    assert narrow.bounds_text() in caught.value.reason
    # A corridor narrow enough for the field is searched.
    track = search(narrow, (46.0, -20.0), (50.0, 20.0), b747, settings, corridor_fraction=0.05)
    assert track.half_width_m == pytest.approx(0.05 * track.station_m[-1])


def test_the_search_reports_its_phases_and_can_be_canceled(b747, settings):
    lat, lon = np.arange(40.0, 56.01, 1.0), np.arange(-10.0, 30.01, 1.0)
    calm = level_field(lat, lon, np.zeros((lat.size, lon.size)), np.zeros((lat.size, lon.size)))
    request = RouteRequest(45.8, 16.0, 51.5, -0.1, ALTITUDE_M, MACH, b747.reference_mass_kg,
                           'b747', ('rotating_sphere',), 30.0, 'rk4', weather_id=calm.name)
    params, tables = kernel_parameters(request, b747, 'rotating_sphere', settings, weather=calm)
    told = []
    optimal_track(params, tables, (45.8, 16.0), (51.5, -0.1), request.mass_kg,
                  progress=lambda phase, fraction: told.append((phase, fraction)))
    assert told[:2] == [('search', 0.0), ('search', 1.0)]
    assert [phase for phase, _ in told[2:]] == ['refine'] * (len(told) - 2)
    assert told[-1] == ('refine', 1.0) and len(told) > 2
    for stop_at in ('search', 'refine'):
        with pytest.raises(Canceled):
            optimal_track(params, tables, (45.8, 16.0), (51.5, -0.1), request.mass_kg,
                          progress=lambda phase, fraction: phase != stop_at)


def test_the_search_refuses_other_objectives(b747, settings):
    lat, lon = np.arange(40.0, 56.01, 1.0), np.arange(-10.0, 30.01, 1.0)
    calm = level_field(lat, lon, np.zeros((lat.size, lon.size)), np.zeros((lat.size, lon.size)))
    with pytest.raises(InvalidRequest, match='route_objective'):
        search(calm, (45.8, 16.0), (51.5, -0.1), b747, settings, objective='great_circle')
