# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Weather files: GRIB2 (eccodes) and NetCDF (xarray) written here with known answers, read back.

Every file is made by the test: a field whose values are a closed form of latitude,
longitude, level and time, written as GRIB2 (IEEE float32, so no packing error) and as
NetCDF; both copies must read to the same numbers and give the same plan. Files as real ones
come: longitudes 0..360 or -180..180, latitudes north to south or south to north, forecast
steps (valid time = time + step), variables on different level sets, CF standard names.
Broken files (truncated, garbage, missing variables, wrong units) are clear errors.
"""

import dataclasses
import os
import threading

from cruise_planner.physics import InvalidRequest
from cruise_planner.physics import plan
from cruise_planner.physics import TRAJECTORY_FIELDS
from cruise_planner.weather.cache import weather_path
from cruise_planner.weather.cache import WeatherCache
from cruise_planner.weather.reader import read_weather
from cruise_planner.weather.synthetic import isa_temperature_at_pressure_k
from cruise_planner.weather.synthetic import write_weather_file
import numpy as np
import pytest
import xarray as xr

T0 = 1508328000.0            # 2017-10-18T12:00:00Z
LEVELS_PA = np.array([150.0, 200.0, 250.0, 300.0, 400.0]) * 100.0
TIMES = np.array([T0, T0 + 3 * 3600.0, T0 + 6 * 3600.0])


def closed_form(t, p, lat, lon):
    """Return (u, v, t) of the known field, as float32 numbers (what both formats hold)."""
    u = 15.0 + 0.7 * (lat - 50.0) + 0.4 * np.cos(np.radians(lon)) * 10.0 \
        + 6.0 * np.log(p / 25000.0) + 3.0 * (t - T0) / 3600.0
    v = -6.0 + 0.9 * np.sin(np.radians(lon)) * 10.0 - 0.2 * (lat - 50.0) \
        - 2.0 * (t - T0) / 3600.0
    temperature = isa_temperature_at_pressure_k(p) + 4.0 * np.tanh((lat - 50.0) / 8.0) \
        + 0.2 * (t - T0) / 3600.0
    return tuple(np.asarray(x, dtype=np.float32) for x in (u, v, temperature))


def field_arrays(latitude_deg, longitude_deg, levels_pa=LEVELS_PA, times=TIMES):
    t, p, lat, lon = np.meshgrid(times, levels_pa, latitude_deg, longitude_deg, indexing='ij')
    u, v, temperature = closed_form(t, p, lat, lon)
    return {'latitude_deg': latitude_deg, 'longitude_deg': longitude_deg,
            'pressure_pa': levels_pa, 'unix_time_s': times, 'wind_east_mps': u,
            'wind_north_mps': v, 'temperature_k': temperature}


#: Europe, north to south (as GRIB is usually scanned) and 1-deg steps.
EUROPE = field_arrays(np.arange(62.0, 37.99, -1.0), np.arange(-12.0, 28.01, 1.0))


@pytest.fixture(scope='module')
def files(tmp_path_factory):
    """Write the Europe field as GRIB2 and NetCDF; return {'grib2': path, 'netcdf': path}."""
    folder = tmp_path_factory.mktemp('weather')
    return {kind: write_weather_file(folder / f'europe.{suffix}', **EUROPE, file_format=kind)
            for kind, suffix in (('grib2', 'grib2'), ('netcdf', 'nc'))}


def test_grib2_and_netcdf_copies_read_to_the_closed_form(files):
    for kind, path in files.items():
        field = read_weather(path)
        assert field.name == os.path.basename(path)
        np.testing.assert_allclose(field.latitude_deg, np.arange(38.0, 62.01, 1.0), atol=1e-9)
        np.testing.assert_allclose(field.longitude_deg, np.arange(-12.0, 28.01, 1.0),
                                   atol=1e-9)
        np.testing.assert_allclose(field.pressure_pa, LEVELS_PA)
        np.testing.assert_array_equal(field.unix_time_s, TIMES)
        assert field.has_temperature and not field.periodic
        # Latitudes came north to south: the field holds them south to north.
        np.testing.assert_array_equal(field.wind_east_mps,
                                      EUROPE['wind_east_mps'][:, :, ::-1, :])
        np.testing.assert_array_equal(field.temperature_k,
                                      EUROPE['temperature_k'][:, :, ::-1, :])
    assert not [name for name in os.listdir(os.path.dirname(files['grib2']))
                if name.endswith('.idx')]                   # no cfgrib index beside it


def test_grib2_and_netcdf_copies_give_the_same_plan(files, zagreb_london, b747, settings):
    request = dataclasses.replace(zagreb_london, earth_models=('flat', 'rotating_sphere'),
                                  weather_id='europe', departure_unix_time_s=T0 + 1800.0)
    plans = [plan(request, b747, settings, weather=read_weather(path))
             for path in files.values()]
    for grib, netcdf in zip(plans[0].models, plans[1].models):
        for name in TRAJECTORY_FIELDS:
            np.testing.assert_array_equal(getattr(grib.trajectory, name),
                                          getattr(netcdf.trajectory, name), err_msg=name)
    calm = plan(zagreb_london, b747, settings)
    assert plans[0].models[0].summary.flight_time_s != calm.models[0].summary.flight_time_s


def test_longitude_conventions_and_latitude_orders_give_the_same_field(tmp_path):
    # A global field on 0..360 from north to south (GRIB), and on -180..180 from south to
    # north (NetCDF): the same air everywhere, the same interpolated values.
    grib = field_arrays(np.arange(90.0, -90.01, -3.0), np.arange(0.0, 359.99, 3.0),
                        times=TIMES[:2])
    netcdf = field_arrays(np.arange(-90.0, 90.01, 3.0), np.arange(-180.0, 179.99, 3.0),
                          times=TIMES[:2])
    fields = [read_weather(write_weather_file(tmp_path / 'g.grib2', **grib)),
              read_weather(write_weather_file(tmp_path / 'n.nc', **netcdf,
                                              file_format='netcdf'))]
    assert all(f.periodic for f in fields)
    from cruise_planner.physics import layout as L
    from cruise_planner.physics.field_interpolation import weather_at
    rng = np.random.default_rng(5)
    for _ in range(200):
        lat, lon = np.radians(rng.uniform(-90, 90)), np.radians(rng.uniform(-360, 360))
        pressure, seconds = rng.uniform(15000.0, 40000.0), rng.uniform(0.0, 3 * 3600.0)
        values = []
        for field in fields:
            p = np.zeros(L.PARAMETER_SIZE)
            tables = field.write_parameters(p, T0)
            values.append(weather_at(lat, lon, pressure, seconds, p, tables))
        assert values[0] == pytest.approx(values[1], rel=1e-12, abs=1e-12)


def test_forecast_steps_are_valid_times(tmp_path):
    # GRIB: time (the analysis) + step; steps of 90 minutes are written in minutes.
    times = T0 + np.array([0.0, 5400.0, 10800.0])
    arrays = field_arrays(np.arange(40.0, 44.01, 1.0), np.arange(0.0, 4.01, 1.0), times=times)
    field = read_weather(write_weather_file(tmp_path / 'steps.grib2', **arrays))
    np.testing.assert_array_equal(field.unix_time_s, times)
    np.testing.assert_array_equal(field.wind_north_mps[2], arrays['wind_north_mps'][2])
    # One time only: a steady field.
    single = field_arrays(np.arange(40.0, 44.01, 1.0), np.arange(0.0, 4.01, 1.0),
                          times=times[:1])
    for kind, name in (('grib2', 'one.grib2'), ('netcdf', 'one.nc')):
        steady = read_weather(write_weather_file(tmp_path / name, **single, file_format=kind))
        assert steady.steady and steady.unix_time_s.tolist() == [T0]


def test_variables_on_different_levels_share_their_common_levels(tmp_path):
    # Real files often hold u and v on more levels than t: cfgrib then opens several
    # hypercubes (cfgrib.open_datasets); the field takes the levels all three have.
    lat, lon = np.arange(40.0, 50.01, 1.0), np.arange(0.0, 10.01, 1.0)
    many = field_arrays(lat, lon, levels_pa=np.array([150.0, 200.0, 250.0, 300.0, 400.0]) * 100)
    few = field_arrays(lat, lon, levels_pa=np.array([200.0, 250.0, 300.0]) * 100)
    winds = write_weather_file(tmp_path / 'winds.grib2', **{
        **many, 'temperature_k': None})
    temperature_only = tmp_path / 't.grib2'
    write_weather_file(temperature_only, **few)
    mixed = tmp_path / 'mixed.grib2'
    # GRIB files are sequences of messages: concatenating them is a valid GRIB file. Take
    # only the t messages of the second file (every third message, u v t per level).
    import eccodes
    with open(temperature_only, 'rb') as stream, open(mixed, 'wb') as out:
        out.write(open(winds, 'rb').read())
        while True:
            handle = eccodes.codes_grib_new_from_file(stream)
            if handle is None:
                break
            if eccodes.codes_get(handle, 'shortName') == 't':
                eccodes.codes_write(handle, out)
            eccodes.codes_release(handle)
    field = read_weather(mixed)
    np.testing.assert_allclose(field.pressure_pa, [20000.0, 25000.0, 30000.0])
    np.testing.assert_array_equal(field.wind_east_mps, many['wind_east_mps'][:, 1:4])
    np.testing.assert_array_equal(field.temperature_k, few['temperature_k'])


@pytest.mark.parametrize('packing_type', ['grid_simple', 'grid_ccsds',
                                          'grid_complex_spatial_differencing'])
def test_packed_grib2_as_ecmwf_and_gfs_write_it(tmp_path, packing_type):
    # ECMWF open data packs with CCSDS, GFS with complex packing and spatial differencing;
    # 16 bits over a variable's range r round each value by at most r / 2^17. A surface
    # wind in the same file (10u, not on pressure levels) is left out.
    path = tmp_path / f'{packing_type}.grib2'
    write_weather_file(path, **EUROPE, bits_per_value=16, packing_type=packing_type)
    import eccodes
    with open(path, 'ab') as stream:
        handle = eccodes.codes_grib_new_from_samples('regular_ll_sfc_grib2')
        eccodes.codes_set(handle, 'shortName', '10u')
        eccodes.codes_set_values(handle, np.full(eccodes.codes_get(handle, 'numberOfValues'),
                                                 3.0))
        eccodes.codes_write(handle, stream)
        eccodes.codes_release(handle)
    field = read_weather(path)
    for name in ('wind_east_mps', 'wind_north_mps', 'temperature_k'):
        expected = EUROPE[name][:, :, ::-1, :].astype(float)
        got = getattr(field, name)
        ranges = (expected.max(axis=(2, 3)) - expected.min(axis=(2, 3)))[..., None, None]
        assert np.all(np.abs(got - expected) <= ranges / 2 ** 16), name


def test_cf_standard_names_and_other_level_units(tmp_path, files):
    with xr.open_dataset(files['netcdf']) as source:
        dataset = source.load()
    renamed = dataset.rename({'u': 'ua', 'v': 'va', 't': 'ta', 'pressure_level': 'plev'})
    renamed['plev'] = renamed['plev'] * 100.0
    renamed['plev'].attrs.update(units='Pa', standard_name='air_pressure')
    path = tmp_path / 'cf.nc'
    renamed.to_netcdf(path)
    field = read_weather(path)
    np.testing.assert_allclose(field.pressure_pa, LEVELS_PA)
    np.testing.assert_array_equal(field.wind_north_mps, EUROPE['wind_north_mps'][:, :, ::-1])


def _broken_netcdf(tmp_path, files, name, change):
    with xr.open_dataset(files['netcdf']) as source:
        dataset = source.load()
    dataset = change(dataset)
    path = tmp_path / name
    dataset.to_netcdf(path)
    return path


def _set_attr(variable, key, value):
    def change(dataset):
        if value is None:
            dataset[variable].attrs.pop(key, None)
        else:
            dataset[variable].attrs[key] = value
        return dataset
    return change


@pytest.mark.parametrize('name, change, expected', [
    ('no_v.nc', lambda d: d.drop_vars('v'), 'has no v (northward_wind) on pressure levels'),
    ('knots.nc', _set_attr('u', 'units', 'knots'), "variable 'u' has units 'knots'; "
                                                   'expected m s-1'),
    ('celsius.nc', _set_attr('t', 'units', 'degC'), "variable 't' has units 'degC'; "
                                                    'expected K'),
    ('no_units.nc', _set_attr('v', 'units', None), "variable 'v' has units '(none)'"),
    ('levels.nc', _set_attr('pressure_level', 'units', 'feet'), "units 'feet'; expected hPa"),
    ('no_time.nc', lambda d: d.isel(valid_time=0).drop_vars('valid_time'), 'has no time'),
    ('not_levels.nc', lambda d: d.isel(pressure_level=0).drop_vars('pressure_level'),
     'has no u (eastward_wind) on pressure levels'),
    ('gap.nc', lambda d: d.assign(u=d.u.where(d.latitude != 50.0)), 'missing'),
])
def test_malformed_files_are_clear_errors(tmp_path, files, name, change, expected):
    path = _broken_netcdf(tmp_path, files, name, change)
    with pytest.raises(InvalidRequest) as caught:
        read_weather(path)
    assert caught.value.field == 'weather_id'
    assert str(caught.value).startswith(f'weather_id: {name}: ')
    assert expected in str(caught.value)


def test_corrupted_files_are_clear_errors(tmp_path, files):
    data = {kind: open(path, 'rb').read() for kind, path in files.items()}
    cases = {
        'cut.grib2': data['grib2'][:len(data['grib2']) // 2 + 7],
        'cut.nc': data['netcdf'][:len(data['netcdf']) // 2],
        'garbage.grib2': b'GRIB' + bytes(range(256)) * 40,
        'text.grib2': b'this is not a forecast\n',
        'empty.nc': b'',
    }
    for name, content in cases.items():
        (tmp_path / name).write_bytes(content)
        with pytest.raises(InvalidRequest) as caught:
            read_weather(tmp_path / name)
        message = str(caught.value)
        assert caught.value.field == 'weather_id' and message.startswith(f'weather_id: {name}')
        assert ('cannot be read' in message or 'neither a GRIB nor a NetCDF' in message
                or 'missing' in message), message


# --- the directory of weather files: ids, the cache, the listing ------------------------

@pytest.fixture
def weather_dir(tmp_path, files):
    folder = tmp_path / 'weather'
    folder.mkdir()
    for path in files.values():
        (folder / os.path.basename(path)).write_bytes(open(path, 'rb').read())
    (tmp_path / 'secret.grib2').write_bytes(open(files['grib2'], 'rb').read())
    os.symlink(tmp_path / 'secret.grib2', folder / 'out.grib2')
    os.symlink(folder / 'europe.nc', folder / 'alias.nc')
    (folder / 'sub').mkdir()
    (folder / 'notes.txt').write_text('not a weather file\n')
    (folder / 'cut.grib2').write_bytes(open(files['grib2'], 'rb').read()[:5000])
    return folder


@pytest.mark.parametrize('weather_id, reason', [
    ('../secret.grib2', 'not a plain file name'),
    ('..', 'not a plain file name'),
    ('.', 'not a plain file name'),
    ('sub/../europe.nc', 'not a plain file name'),
    ('/etc/passwd', 'not a plain file name'),
    ('out.grib2', 'leads out of the weather directory'),
    ('sub', 'no weather file'),
    ('missing.grib2', 'no weather file'),
    ('euro\x00pe.nc', 'not a plain file name'),
    ('', 'must be a file name'),
    ('x' * 300, 'not a plain file name'),
])
def test_weather_ids_are_file_names_inside_the_directory(weather_dir, weather_id, reason):
    with pytest.raises(InvalidRequest, match=reason) as caught:
        weather_path(str(weather_dir), weather_id)
    assert caught.value.field == 'weather_id'
    assert weather_path(str(weather_dir), 'alias.nc') == str(weather_dir / 'europe.nc')


def test_a_field_is_loaded_once_and_reloaded_when_its_file_changes(weather_dir):
    cache = WeatherCache(str(weather_dir), 2 ** 30)
    first = cache.field('europe.grib2')
    assert all(cache.field('europe.grib2') is first for _ in range(5))
    assert cache.loads == 1
    # A new version of the file: other values.
    changed = dict(EUROPE, wind_east_mps=EUROPE['wind_east_mps'] + np.float32(10.0))
    staging = weather_dir / '.staging.grib2'
    write_weather_file(staging, **changed)
    os.replace(staging, weather_dir / 'europe.grib2')
    second = cache.field('europe.grib2')
    assert second is not first and cache.loads == 2
    np.testing.assert_array_equal(second.wind_east_mps,
                                  changed['wind_east_mps'][:, :, ::-1, :])


def test_the_cache_keeps_within_its_budget(weather_dir):
    one = read_weather(weather_dir / 'europe.grib2').nbytes
    cache = WeatherCache(str(weather_dir), int(1.5 * one))
    cache.field('europe.grib2')
    cache.field('europe.nc')                 # evicts the GRIB2 field
    assert cache.cached_bytes <= 1.5 * one and cache.loads == 2
    cache.field('europe.nc')
    assert cache.loads == 2
    cache.field('europe.grib2')
    assert cache.loads == 3
    small = WeatherCache(str(weather_dir), one // 2)
    with pytest.raises(InvalidRequest, match='more than the weather cache may hold'):
        small.field('europe.nc')
    assert small.cached_bytes == 0


def test_concurrent_requests_read_a_file_once(weather_dir):
    cache = WeatherCache(str(weather_dir), 2 ** 30)
    got = []
    threads = [threading.Thread(target=lambda: got.append(cache.field('europe.nc')))
               for _ in range(6)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert cache.loads == 1 and len(got) == 6 and all(f is got[0] for f in got)


def test_the_listing_says_what_each_file_covers(weather_dir):
    cache = WeatherCache(str(weather_dir), 2 ** 30)
    cache.field('europe.nc')                         # one loaded, one read for its axes
    infos = {info.weather_id: info for info in cache.infos()}
    assert set(infos) == {'alias.nc', 'cut.grib2', 'europe.grib2', 'europe.nc'}
    assert not infos['cut.grib2'].readable and 'cannot be read' in infos['cut.grib2'].problem
    for name in ('alias.nc', 'europe.grib2', 'europe.nc'):
        info = infos[name]
        assert info.readable and info.has_temperature and not info.global_longitude
        assert (info.south_latitude_deg, info.north_latitude_deg) == (38.0, 62.0)
        assert info.west_longitude_deg == pytest.approx(-12.0)
        assert info.east_longitude_deg == pytest.approx(28.0)
        assert info.pressure_levels_pa == pytest.approx(tuple(LEVELS_PA))
        assert info.unix_times_s == tuple(TIMES)
    assert infos['europe.grib2'].file_format == 'grib'
    assert infos['europe.nc'].file_format == 'netcdf'
    assert cache.loads == 1                          # listing decodes no data
