# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Reading a weather file (GRIB or NetCDF) with xarray into a physics WeatherField.

The edge where weather files are read: GRIB through cfgrib/eccodes (every hypercube of the
file, ``cfgrib.open_datasets``, so that variables on different level sets are all seen; no
index file is written beside the GRIB), NetCDF through netCDF4. The format is told by the
file's first bytes, not its name.

What is taken from the file:
- wind ``u``, ``v`` (m/s) and temperature ``t`` (K, optional) on pressure levels, found by
  name, GRIB short name or CF standard name (``eastward_wind``, ``northward_wind``,
  ``air_temperature``); variables not on pressure levels (10 m wind, ...) are left out;
- the levels (``isobaricInhPa``, ``pressure_level``, ``level``, ``plev``, ... or any
  coordinate whose standard name is ``air_pressure``), in hPa, mbar or Pa by their units;
- latitude and longitude as 1-D coordinates (a regular grid; 0..360 or -180..180, either
  order); the valid time (GRIB: ``valid_time`` = ``time`` + ``step``; NetCDF: ``valid_time``
  or ``time``), one or more.

u, v and t may have different levels or times (a real file often does): the field takes the
levels and times they share. Anything missing or malformed is InvalidRequest naming
``weather_id``, the file and what is wrong (missing variable, wrong units, ...).
"""

import os
from typing import NoReturn, Optional, Tuple
import warnings

from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.forecast_field import WeatherField
import numpy as np

FIELD = 'weather_id'
FORMAT_GRIB = 'grib'
FORMAT_NETCDF = 'netcdf'
_MAGIC = ((b'GRIB', FORMAT_GRIB), (b'CDF\x01', FORMAT_NETCDF), (b'CDF\x02', FORMAT_NETCDF),
          (b'CDF\x05', FORMAT_NETCDF), (b'\x89HDF\r\n\x1a\n', FORMAT_NETCDF))

#: role -> (variable names and GRIB short names, CF standard name).
_VARIABLES = {
    'wind_east_mps': (('u', 'uwnd', 'U'), 'eastward_wind'),
    'wind_north_mps': (('v', 'vwnd', 'V'), 'northward_wind'),
    'temperature_k': (('t', 'air', 'T', 'temp'), 'air_temperature'),
}
_SPEED_UNITS = {'m s**-1', 'm s-1', 'm/s', 'm s^-1', 'm.s-1', 'm s^(-1)', 'meter second-1',
                'metre second-1', 'meters/second', 'metres/second', 'meter/second',
                'metre/second', 'm sec-1', 'meters second-1', 'metres second-1'}
_TEMPERATURE_UNITS = {'k', 'kelvin', 'degk', 'deg_k', 'degrees_k', 'degreek', 'kelvins'}
_UNITS = {'wind_east_mps': (_SPEED_UNITS, 'm s-1'), 'wind_north_mps': (_SPEED_UNITS, 'm s-1'),
          'temperature_k': (_TEMPERATURE_UNITS, 'K')}
_PRESSURE_UNITS_PA = {'pa': 1.0, 'pascal': 1.0, 'pascals': 1.0, 'hpa': 100.0, 'mbar': 100.0,
                      'millibar': 100.0, 'millibars': 100.0, 'mb': 100.0, 'kpa': 1000.0}
_LEVEL_NAMES = ('isobaricInhPa', 'isobaricInPa', 'pressure_level', 'level', 'plev', 'lev',
                'pressure', 'isobaric', 'air_pressure', 'pres')
_LATITUDE_NAMES = ('latitude', 'lat', 'y')
_LONGITUDE_NAMES = ('longitude', 'lon', 'x')


def _reject(name: str, reason: str) -> NoReturn:
    raise InvalidRequest(FIELD, f'{name}: {reason}')


def file_format(path: str, name: Optional[str] = None) -> str:
    """Return 'grib' or 'netcdf' by the file's first bytes; InvalidRequest for anything else."""
    name = name or os.path.basename(path)
    try:
        with open(path, 'rb') as stream:
            head = stream.read(8)
    except OSError as error:
        _reject(name, f'cannot be read: {error.strerror or error}')
    for magic, kind in _MAGIC:
        if head.startswith(magic):
            return kind
    _reject(name, 'is neither a GRIB nor a NetCDF file (its first bytes are '
            f'{head[:4]!r})')


def _open(path, kind):
    """Return the file's datasets (xarray, lazily loaded)."""
    import xarray as xr
    with warnings.catch_warnings():
        warnings.simplefilter('ignore')
        if kind == FORMAT_GRIB:
            import cfgrib
            return cfgrib.open_datasets(path, backend_kwargs={'indexpath': '', 'errors': 'raise'},
                                        decode_timedelta=True, cache=False)
        return [xr.open_dataset(path, engine='netcdf4', decode_timedelta=True, cache=False)]


def _units(variable):
    return str(variable.attrs.get('units', variable.attrs.get('GRIB_units', ''))).strip()


def _find_coordinate(array, names, standard_name):
    for key in array.coords:
        coordinate = array.coords[key]
        if key in names or coordinate.attrs.get('standard_name') == standard_name:
            return key
    return None


def _level_coordinate(array):
    for key in array.coords:
        coordinate = array.coords[key]
        if (key in _LEVEL_NAMES or coordinate.attrs.get('standard_name') == 'air_pressure'
                or coordinate.attrs.get('GRIB_typeOfLevel') == 'isobaricInhPa'):
            return key
    return None


def _time_coordinate(array):
    for key in ('valid_time', 'time'):
        if key in array.coords and np.issubdtype(array.coords[key].dtype, np.datetime64):
            if key == 'time' and 'valid_time' in array.coords:
                continue
            return key
    for key in array.coords:
        coordinate = array.coords[key]
        if (coordinate.attrs.get('standard_name') == 'time'
                and np.issubdtype(coordinate.dtype, np.datetime64)):
            return key
    return None


def _pressure_pa(name, array, level_key):
    coordinate = array.coords[level_key]
    units = _units(coordinate).lower()
    if level_key == 'isobaricInhPa' and not units:
        units = 'hpa'
    if level_key == 'isobaricInPa' and not units:
        units = 'pa'
    if units not in _PRESSURE_UNITS_PA:
        _reject(name, f'the pressure levels {level_key!r} have units {units or "(none)"!r}; '
                'expected hPa, mbar or Pa')
    return np.atleast_1d(np.asarray(coordinate.values, dtype=float)) * _PRESSURE_UNITS_PA[units]


def _candidate(name, key, array):
    """
    Describe a pressure-level variable: (grid array with dims time/level/lat/lon, axes).

    Returns None for a variable that is not on pressure levels.
    """
    level_key = _level_coordinate(array)
    if level_key is None:
        return None
    lat_key = _find_coordinate(array, _LATITUDE_NAMES, 'latitude')
    lon_key = _find_coordinate(array, _LONGITUDE_NAMES, 'longitude')
    if lat_key is None or lon_key is None:
        _reject(name, f'variable {key!r} has no latitude/longitude coordinates')
    if array.coords[lat_key].ndim != 1 or array.coords[lon_key].ndim != 1:
        _reject(name, f'variable {key!r} is not on a regular latitude/longitude grid '
                '(its latitude and longitude are not 1-D)')
    time_key = _time_coordinate(array)
    if time_key is None:
        _reject(name, f'variable {key!r} has no time (valid_time or time) coordinate')
    time_dims = array.coords[time_key].dims
    if len(time_dims) > 1:       # GRIB analyses x steps: one axis of valid times
        array = array.stack(valid_axis=time_dims)
        time_dims = ('valid_axis',)
    for coordinate in (level_key, time_key):
        if array.coords[coordinate].ndim == 0:
            array = array.expand_dims(coordinate)
    level_dim = array.coords[level_key].dims[0]
    time_dim = time_dims[0] if time_dims else time_key
    lat_dim, lon_dim = array.coords[lat_key].dims[0], array.coords[lon_key].dims[0]
    grid_dims = (time_dim, level_dim, lat_dim, lon_dim)
    for dim in array.dims:
        if dim not in grid_dims:
            if array.sizes[dim] != 1:
                _reject(name, f'variable {key!r} has an extra dimension {dim!r} of size '
                        f'{array.sizes[dim]} (only time, level, latitude, longitude)')
            array = array.isel({dim: 0})
    array = array.transpose(*grid_dims)
    times = np.atleast_1d(array.coords[time_key].values).astype('datetime64[ns]')
    if np.isnat(times).any():
        _reject(name, f'variable {key!r} has missing times')
    return array, {
        'pressure_pa': _pressure_pa(name, array, level_key),
        'unix_time_s': times.astype(np.int64) / 1e9,
        'latitude_deg': np.asarray(array.coords[lat_key].values, dtype=float),
        'longitude_deg': np.asarray(array.coords[lon_key].values, dtype=float),
    }


def _matches(role, key, array):
    names, standard_name = _VARIABLES[role]
    short = array.attrs.get('GRIB_shortName')
    return (key in names or short in names or array.attrs.get('standard_name') == standard_name
            or array.attrs.get('GRIB_cfName') == standard_name)


def _select(name, datasets):
    """Return {role: (array, axes)} of the pressure-level u, v (and t) in the datasets."""
    found = {}
    for dataset in datasets:
        for key in dataset.data_vars:
            array = dataset[key]
            for role in _VARIABLES:
                if not _matches(role, key, array):
                    continue
                candidate = _candidate(name, key, array)
                if candidate is None:
                    continue
                size = candidate[0].size
                if role not in found or size > found[role][0].size:
                    found[role] = candidate
    for role, label in (('wind_east_mps', 'u (eastward_wind)'),
                        ('wind_north_mps', 'v (northward_wind)')):
        if role not in found:
            _reject(name, f'has no {label} on pressure levels')
    for role, (array, _) in found.items():
        accepted, expected = _UNITS[role]
        units = _units(array)
        if units.lower() not in {u.lower() for u in accepted}:
            _reject(name, f'variable {array.name!r} has units {units or "(none)"!r}; '
                    f'expected {expected}')
    return found


def _common(name, found, axis, what):
    """Return the ascending values of an axis all variables share, and each one's indices."""
    keys = {role: np.round(axes[axis], 6) for role, (_, axes) in found.items()}
    shared = np.sort(keys['wind_east_mps'])
    for values in keys.values():
        shared = shared[np.isin(shared, values)]
    if shared.size == 0:
        _reject(name, f'u, v and t share no {what}')
    indices = {role: np.array([np.flatnonzero(values == value)[0] for value in shared])
               for role, values in keys.items()}
    return shared, indices


def _as_slice(indices):
    """Return a slice for consecutive ascending indices (no copy), else the indices."""
    if np.array_equal(indices, np.arange(indices[0], indices[0] + indices.size)):
        return slice(int(indices[0]), int(indices[0]) + indices.size)
    if np.array_equal(indices, np.arange(indices[0], indices[0] - indices.size, -1)):
        stop = int(indices[0]) - indices.size
        return slice(int(indices[0]), None if stop < 0 else stop, -1)
    return indices


def _grids_agree(name, found):
    reference = found['wind_east_mps'][1]
    for role, (_, axes) in found.items():
        for axis in ('latitude_deg', 'longitude_deg'):
            if (axes[axis].shape != reference[axis].shape
                    or not np.allclose(axes[axis], reference[axis], atol=1e-6)):
                _reject(name, f'{role} is on another latitude/longitude grid than u')


def _read(path, name, load):
    kind = file_format(path, name)
    try:
        datasets = _open(path, kind)
    except InvalidRequest:
        raise
    except Exception as error:  # noqa: B902 - any failure of the decoders is a bad file
        _reject(name, f'cannot be read as {kind.upper()}: {type(error).__name__}: {error}')
    if not datasets:
        _reject(name, f'holds no {kind.upper()} data')
    try:
        found = _select(name, datasets)
        _grids_agree(name, found)
        pressure, level_index = _common(name, found, 'pressure_pa', 'pressure levels')
        times, time_index = _common(name, found, 'unix_time_s', 'times')
        axes = found['wind_east_mps'][1]
        if not load:
            return kind, axes, pressure, times, 'temperature_k' in found
        data = {}
        for role, (array, _) in found.items():
            try:
                values = array.isel({array.dims[0]: _as_slice(time_index[role]),
                                     array.dims[1]: _as_slice(level_index[role])}).values
            except Exception as error:  # noqa: B902 - a decoder failing on the data
                _reject(name, f'cannot decode {array.name!r}: {type(error).__name__}: {error}')
            data[role] = values
        return WeatherField(axes['latitude_deg'], axes['longitude_deg'], pressure, times,
                            data['wind_east_mps'], data['wind_north_mps'],
                            data.get('temperature_k'), name=name)
    finally:
        for dataset in datasets:
            dataset.close()


def read_weather(path: str, name: Optional[str] = None) -> WeatherField:
    """
    Read a GRIB or NetCDF weather file into a WeatherField named ``name`` (default: its name).

    Raises InvalidRequest (field ``weather_id``) naming the file and what is wrong with it.
    """
    return _read(str(path), name or os.path.basename(str(path)), load=True)


def read_weather_axes(path: str, name: Optional[str] = None
                      ) -> Tuple[str, dict, np.ndarray, np.ndarray, bool]:
    """
    Return what a weather file covers without decoding its data.

    (format, {'latitude_deg', 'longitude_deg': the axes as stored}, pressure_pa, unix_time_s,
    has_temperature); errors as :func:`read_weather`.
    """
    return _read(str(path), name or os.path.basename(str(path)), load=False)
