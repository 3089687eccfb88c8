# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 12 (issue 12): planning through a weather field, and loading a global one.

(a) Zagreb-London, both models, through the synthetic jet stream (0.5 deg, 6 levels, two
times, GRIB2 with 16-bit packing, read once) against the same request in a constant wind
(-30 m/s, about the jet's mean headwind here): the plan time (validation, integration,
series, summaries) and the integration alone (``integrate_model``), interleaved, median of
repeats. Target: a plan through a field costs at most 2x the constant-wind plan.

(b) A 0.25 deg global field of 10 levels (100-850 hPa) and two times, written here as GRIB2
(16-bit packing, as GFS / ECMWF open data) and as NetCDF: the time to read and pack each
(``read_weather``) and the packed size; then 20 requests through a ``WeatherCache`` of that
folder (what the node does per request: look the field up, plan through it): the first
request reads the file, the others find it in the cache. Target: loaded once in 20 requests.
"""

import benchlib

REPEATS = 100
CACHE_REQUESTS = 20
GLOBAL_LEVELS_HPA = (100, 150, 200, 250, 300, 400, 500, 600, 700, 850)


def _global_arrays(resolution_deg=0.25):
    """Return a smooth global field (jets, waves, a temperature gradient), float32, 2 times."""
    import numpy as np
    from cruise_planner.weather.synthetic import isa_temperature_at_pressure_k
    from cruise_planner.weather.synthetic import JET_STREAM_FIRST_TIME_S
    lat = np.arange(90.0, -90.0 - 1e-9, -resolution_deg)
    lon = np.arange(0.0, 360.0 - 1e-9, resolution_deg)
    pressure = np.array(GLOBAL_LEVELS_HPA, dtype=float) * 100.0
    times = JET_STREAM_FIRST_TIME_S + np.array([0.0, 6 * 3600.0])
    phi = np.radians(lat)[None, None, :, None].astype(np.float32)
    lam = np.radians(lon)[None, None, None, :].astype(np.float32)
    level = np.log(pressure / 25000.0)[None, :, None, None].astype(np.float32)
    hours = ((times - times[0]) / 3600.0)[:, None, None, None].astype(np.float32)
    shape = (times.size, pressure.size, lat.size, lon.size)
    vertical = np.exp(-(level / 0.5) ** 2)
    u = np.broadcast_to(10.0 + 45.0 * vertical * np.sin(2.0 * phi) ** 2
                        + 8.0 * np.cos(3.0 * lam + 0.02 * hours), shape).astype(np.float32)
    v = np.broadcast_to(6.0 * np.sin(3.0 * lam + 0.02 * hours) * np.cos(phi), shape).astype(
        np.float32)
    t = np.broadcast_to(isa_temperature_at_pressure_k(pressure)[None, :, None, None]
                        + 10.0 * np.cos(phi) - 5.0 + 0.1 * hours, shape).astype(np.float32)
    return {'latitude_deg': lat, 'longitude_deg': lon, 'pressure_pa': pressure,
            'unix_time_s': times, 'wind_east_mps': u, 'wind_north_mps': v, 'temperature_k': t}


def _jet_stream_row(aircraft, settings, folder):
    import dataclasses
    import time

    from cruise_planner.physics import plan
    from cruise_planner.physics.planner import integrate_model
    from cruise_planner.weather.reader import read_weather
    from cruise_planner.weather.synthetic import write_jet_stream_file
    jet = read_weather(write_jet_stream_file(folder / 'jet.grib2'))
    through = benchlib.zagreb_london_request(weather_id='jet.grib2')
    constant = dataclasses.replace(through, weather_id='', wind_east_mps=-30.0)
    cases = {'constant_wind': (constant, None), 'weather_field': (through, jet)}
    for request, weather in cases.values():
        for _ in range(5):
            plan(request, aircraft, settings, weather=weather)
    plan_s = {name: [] for name in cases}
    integration_s = {name: [] for name in cases}
    for _ in range(REPEATS):
        for name, (request, weather) in cases.items():
            started = time.perf_counter()
            plan(request, aircraft, settings, weather=weather)
            middle = time.perf_counter()
            for model in request.earth_models:
                integrate_model(request, aircraft, model, settings, weather=weather)
            integration_s[name].append(time.perf_counter() - middle)
            plan_s[name].append(middle - started)
    plan_ms = {name: benchlib.scaled(benchlib.stats(d), 1e3) for name, d in plan_s.items()}
    integration_ms = {name: benchlib.scaled(benchlib.stats(d), 1e3)
                      for name, d in integration_s.items()}
    result = plan(through, aircraft, settings, weather=jet)
    return {
        'plan_ms': plan_ms, 'integration_ms': integration_ms,
        'plan_ratio': plan_ms['weather_field']['median'] / plan_ms['constant_wind']['median'],
        'integration_ratio': (integration_ms['weather_field']['median']
                              / integration_ms['constant_wind']['median']),
        'jet_field_mib': jet.nbytes / 2 ** 20,
        'mean_wind_component_mps': {m.earth_model: m.summary.mean_wind_component_mps
                                    for m in result.models},
        'profile_case': lambda: plan(through, aircraft, settings, weather=jet),
    }


def _global_row(aircraft, settings, folder):
    import os
    import time

    from cruise_planner.physics import plan
    from cruise_planner.weather.cache import WeatherCache
    from cruise_planner.weather.reader import read_weather
    from cruise_planner.weather.synthetic import write_weather_file
    arrays = _global_arrays()
    files = {}
    write_s = {}
    for kind, name in (('grib2', 'global.grib2'), ('netcdf', 'global.nc')):
        started = time.perf_counter()
        files[kind] = write_weather_file(folder / name, **arrays, file_format=kind,
                                         bits_per_value=16 if kind == 'grib2' else None)
        write_s[kind] = time.perf_counter() - started
    del arrays
    read_s = {}
    packed_mib = None
    for kind, path in files.items():
        durations = []
        for _ in range(2):
            started = time.perf_counter()
            field = read_weather(path)
            durations.append(time.perf_counter() - started)
            packed_mib = field.nbytes / 2 ** 20
            del field
        read_s[kind] = benchlib.stats(durations)
    cache = WeatherCache(str(folder), 2 ** 31)
    request = benchlib.zagreb_london_request(weather_id='global.grib2')
    request_s = []
    for _ in range(CACHE_REQUESTS):
        started = time.perf_counter()
        plan(request, aircraft, settings, weather=cache.field('global.grib2'))
        request_s.append(time.perf_counter() - started)
    return {
        'resolution_deg': 0.25, 'levels_hpa': list(GLOBAL_LEVELS_HPA), 'times': 2,
        'file_mb': {kind: os.path.getsize(path) / 1e6 for kind, path in files.items()},
        'write_s': write_s, 'read_s': read_s, 'packed_mib': packed_mib,
        'requests': CACHE_REQUESTS, 'loads': cache.loads,
        'first_request_s': request_s[0],
        'cached_request_ms': benchlib.scaled(benchlib.stats(request_s[1:]), 1e3),
    }


def run(profile=False):
    """Measure; return the results dict."""
    import pathlib
    import tempfile

    aircraft = benchlib.aircraft()
    settings = benchlib.settings()
    with tempfile.TemporaryDirectory(prefix='bench_weather_') as temporary:
        folder = pathlib.Path(temporary)
        jet = _jet_stream_row(aircraft, settings, folder)
        profile_case = jet.pop('profile_case')
        results = {'jet_stream': jet, 'global': _global_row(aircraft, settings, folder)}
    met = benchlib.target_met('10a', jet['plan_ratio'])
    if profile or not met:
        results['profile'] = benchlib.profile_text(profile_case, repeats=300)
    return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
