# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
A gridded weather field (wind, and temperature, on pressure levels) and its interpolation.

:class:`WeatherField` takes the axes and the data as plain numpy arrays in SI units (files are
read at the edge, ``cruise_planner.weather``), checks them and packs them once into one float64
array, the kernel's ``tables[FIELD]``, which every plan through the field shares read-only.

:func:`weather_at` (numba) interpolates inside the equations of motion:
- bilinear in latitude and longitude; the longitude is taken modulo 360 deg from the field's
  first column, so 0..360 and -180..180 files are alike, a regional field may straddle the
  antimeridian, and a global field wraps from its last column to its first. Nothing divides
  by cos(latitude), so the poles are regular points (covered where the grid has them);
- linear in ln(pressure) between levels; linear in time (a field with one time is steady).

It never extrapolates: off the field it returns the nearest edge's values with
``inside=False`` (a Runge-Kutta stage may look a fraction of a step past an edge), and the
planner turns any sample outside into an error naming the point and the field's bounds
(:func:`first_uncovered_sample`, :meth:`WeatherField.uncovered_reason`).
"""

from datetime import datetime, timezone
import math
from typing import Optional

from cruise_planner.physics import layout as L
from cruise_planner.physics.errors import InvalidRequest
from numba import njit
import numpy as np

_TWO_PI = 2.0 * math.pi
#: Coverage tolerances: a point this close outside an edge counts as on it.
_ANGLE_TOLERANCE_RAD = 1e-9
_LOG_PRESSURE_TOLERANCE = 1e-9
_TIME_TOLERANCE_S = 1e-6
#: Two longitudes closer than this (deg) are the same column (GRIB stores micro-degrees).
_LONGITUDE_TOLERANCE_DEG = 1e-4
FIELD = 'weather_id'


def _reject(name, reason):
    raise InvalidRequest(FIELD, f'{name}: {reason}')


def format_time_utc(unix_time_s: float) -> str:
    """Return an ISO 8601 UTC time ('2017-10-18T12:00:00Z') of seconds since the Unix epoch."""
    moment = datetime.fromtimestamp(round(float(unix_time_s), 3), tz=timezone.utc)
    text = moment.strftime('%Y-%m-%dT%H:%M:%S')
    if moment.microsecond:
        text += f'.{moment.microsecond // 1000:03d}'
    return text + 'Z'


def _monotonic(name, what, values):
    """Return (ascending values, slice that orders the data axis ascending)."""
    axis = np.asarray(values, dtype=float).ravel()
    if axis.size == 0:
        _reject(name, f'has no {what}')
    if not np.all(np.isfinite(axis)):
        _reject(name, f'its {what} are not all finite')
    if axis.size == 1:
        return axis, slice(None)
    steps = np.diff(axis)
    if np.all(steps > 0):
        return axis, slice(None)
    if np.all(steps < 0):
        return axis[::-1].copy(), slice(None, None, -1)
    _reject(name, f'its {what} are neither increasing nor decreasing')


def _longitude_axis(name, longitude_deg):
    """
    Check a regular longitude axis; a last column repeating the first is dropped.

    Returns (ascending longitudes, slice ordering the data, columns, start_deg, step_deg,
    periodic).
    """
    longitude, order = _monotonic(name, 'longitudes', longitude_deg)
    if longitude.size < 2:
        _reject(name, f'needs at least 2 longitudes, got {longitude.size}')
    step_deg = (longitude[-1] - longitude[0]) / (longitude.size - 1)
    if np.max(np.abs(np.diff(longitude) - step_deg)) > _LONGITUDE_TOLERANCE_DEG:
        _reject(name, 'longitudes must be evenly spaced (a regular latitude/longitude grid)')
    columns = longitude.size
    if abs(longitude[-1] - longitude[0] - 360.0) <= _LONGITUDE_TOLERANCE_DEG * columns:
        columns -= 1           # the last column repeats the first (0 and 360 deg)
    span_deg = step_deg * columns
    if span_deg > 360.0 + _LONGITUDE_TOLERANCE_DEG * columns:
        _reject(name, f'longitudes span {span_deg:g} deg, more than the globe')
    periodic = abs(span_deg - 360.0) <= _LONGITUDE_TOLERANCE_DEG * columns
    start_deg = (longitude[0] + 180.0) % 360.0 - 180.0
    return longitude, order, columns, start_deg, step_deg, periodic


def longitude_extent(longitude_deg, name='weather'):
    """Return (west_deg, east_deg, periodic) of a longitude axis, in [-180, 180)."""
    _, _, columns, start_deg, step_deg, periodic = _longitude_axis(name, longitude_deg)
    east = start_deg + step_deg * (columns - 1)
    return start_deg, (east + 180.0) % 360.0 - 180.0, periodic


def _format_latitude(latitude_deg):
    return f'{abs(latitude_deg):.2f} {"N" if latitude_deg >= 0 else "S"}'


def _format_longitude(longitude_deg):
    wrapped = (longitude_deg + 180.0) % 360.0 - 180.0
    return f'{abs(wrapped):.2f} {"E" if wrapped >= 0 else "W"}'


class WeatherField:
    """
    Wind (and optionally temperature) on pressure levels, at one or more times.

    Axes: ``latitude_deg`` and ``longitude_deg`` (regularly spaced; 0..360 or -180..180, any
    span up to the whole globe), ``pressure_pa`` and ``unix_time_s`` (seconds since the Unix
    epoch, UTC), each in either order. Data arrays are indexed [time, level, latitude,
    longitude] in the order of the axes as given: ``wind_east_mps``, ``wind_north_mps``
    (toward east / north) and ``temperature_k`` (None: the ISA plus the request's deviation).
    Invalid input raises InvalidRequest naming ``weather_id`` and ``name``.
    """

    def __init__(self, latitude_deg, longitude_deg, pressure_pa, unix_time_s, wind_east_mps,
                 wind_north_mps, temperature_k=None, name: str = 'weather'):
        """Check the axes and data, orient them, and pack them into :attr:`tables`."""
        self.name = str(name)
        latitude, lat_order = _monotonic(name, 'latitudes', latitude_deg)
        pressure, level_order = _monotonic(name, 'pressure levels', pressure_pa)
        times, time_order = _monotonic(name, 'times', unix_time_s)
        longitude, lon_order, columns, start_deg, step_deg, self.periodic = _longitude_axis(
            name, longitude_deg)
        if latitude.size < 2:
            _reject(name, f'needs at least 2 latitudes, got {latitude.size}')
        if latitude[0] < -90.0 - 1e-9 or latitude[-1] > 90.0 + 1e-9:
            _reject(name, f'latitudes must be within [-90, 90] deg, got {latitude[0]:g} to '
                    f'{latitude[-1]:g}')
        if pressure.size < 2:
            _reject(name, f'needs at least 2 pressure levels to interpolate between, got '
                    f'{pressure[0] / 100:g} hPa only')
        if pressure[0] <= 0.0:
            _reject(name, f'pressure levels must be positive, got {pressure[0]:g} Pa')
        self._latitude_deg = latitude
        self._pressure_pa = pressure
        self._longitude_start_deg = start_deg
        self._longitude_step_deg = step_deg

        shape = (times.size, pressure.size, latitude.size, longitude.size)
        named = [('wind_east_mps', wind_east_mps), ('wind_north_mps', wind_north_mps)]
        if temperature_k is not None:
            named.append(('temperature_k', temperature_k))
        arrays = []
        for label, values in named:
            values = np.asarray(values)
            if values.shape != shape:
                _reject(name, f'{label} has shape {values.shape}; the axes (time, level, '
                        f'latitude, longitude) give {shape}')
            arrays.append(values[time_order, level_order, lat_order, lon_order][..., :columns])

        self.variables = len(arrays)
        self.has_temperature = temperature_k is not None
        self.first_unix_time_s = float(times[0])
        self._lat_offset = 0
        self._level_offset = latitude.size
        self._time_offset = self._level_offset + pressure.size
        self._data_offset = self._time_offset + times.size
        self.shape = (times.size, pressure.size, latitude.size, columns)
        tables = np.empty(self._data_offset + int(np.prod(self.shape)) * self.variables)
        tables[:latitude.size] = np.radians(latitude)
        tables[self._level_offset:self._time_offset] = np.log(pressure)
        tables[self._time_offset:self._data_offset] = times - times[0]
        data = tables[self._data_offset:].reshape(self.shape + (self.variables,))
        for index, values in enumerate(arrays):
            data[..., index] = values
        # One pass over the packed data, no temporaries (a global field is ~0.5 GB).
        max_speed_squared, min_temperature_k, bad = _scan(tables[self._data_offset:],
                                                          self.variables)
        if bad >= 0:
            _reject(name, f'{named[bad][0]} has missing (non-finite) values')
        if self.has_temperature and min_temperature_k <= 0.0:
            _reject(name, f'temperature_k must be positive (kelvin), got {min_temperature_k:g}')
        self.max_wind_speed_mps = math.sqrt(max_speed_squared)
        self.min_temperature_k = min_temperature_k if self.has_temperature else None
        tables.flags.writeable = False
        self.tables = tables

    # --- axes and data (views of the packed table) ----------------------------------------

    @property
    def latitude_deg(self) -> np.ndarray:
        """Return the latitudes, deg, ascending."""
        return self._latitude_deg.copy()

    @property
    def longitude_deg(self) -> np.ndarray:
        """Return the columns' longitudes, deg, ascending from the first (in [-180, 180))."""
        return self._longitude_start_deg + self._longitude_step_deg * np.arange(self.shape[3])

    @property
    def pressure_pa(self) -> np.ndarray:
        """Return the pressure levels, Pa, ascending."""
        return self._pressure_pa.copy()

    @property
    def unix_time_s(self) -> np.ndarray:
        """Return the times, s since the Unix epoch (UTC), ascending."""
        return self.first_unix_time_s + self.tables[self._time_offset:self._data_offset]

    def _variable(self, index):
        return self.tables[self._data_offset:].reshape(self.shape + (self.variables,))[
            ..., index]

    @property
    def wind_east_mps(self) -> np.ndarray:
        """Return the wind toward east, m/s, [time, level, latitude, longitude] (ascending)."""
        return self._variable(0)

    @property
    def wind_north_mps(self) -> np.ndarray:
        """Return the wind toward north, m/s, indexed as wind_east_mps."""
        return self._variable(1)

    @property
    def temperature_k(self) -> Optional[np.ndarray]:
        """Return the temperature, K, indexed as wind_east_mps; None when the field has none."""
        return self._variable(2) if self.has_temperature else None

    @property
    def nbytes(self) -> int:
        """Return the memory the packed field takes, bytes."""
        return int(self.tables.nbytes)

    @property
    def steady(self) -> bool:
        """Whether the field has one time only (then it is valid at any time)."""
        return self.shape[0] == 1

    def longitude_bounds_deg(self):
        """Return (west, east) of the columns, deg in [-180, 180); west > east across 180."""
        west = self._longitude_start_deg
        east = west + self._longitude_step_deg * (self.shape[3] - 1)
        return west, (east + 180.0) % 360.0 - 180.0

    def bounds_text(self) -> str:
        """Describe what the field covers, for error messages."""
        lat = self.latitude_deg
        if self.periodic:
            lon_text = 'all longitudes'
        else:
            west, east = self.longitude_bounds_deg()
            lon_text = f'longitudes {_format_longitude(west)} to {_format_longitude(east)}'
        pressure_hpa = self.pressure_pa / 100.0
        times = self.unix_time_s
        time_text = (f'steady (one time, {format_time_utc(times[0])})' if self.steady else
                     f'{format_time_utc(times[0])} to {format_time_utc(times[-1])}')
        return (f'latitudes {_format_latitude(lat[0])} to {_format_latitude(lat[-1])}, '
                f'{lon_text}, {pressure_hpa[0]:g} to {pressure_hpa[-1]:g} hPa, times '
                f'{time_text}')

    # --- coverage ---------------------------------------------------------------------------

    def covers_time(self, unix_time_s: float) -> bool:
        """Whether a time is within the field's times (always, for a steady field)."""
        times = self.unix_time_s
        return self.steady or (times[0] - _TIME_TOLERANCE_S <= unix_time_s
                               <= times[-1] + _TIME_TOLERANCE_S)

    def covers_position(self, latitude_deg: float, longitude_deg: float) -> bool:
        """Whether a position is within the field's area."""
        lat = math.radians(latitude_deg)
        lat_axis = self.tables[:self.shape[2]]
        if not lat_axis[0] - _ANGLE_TOLERANCE_RAD <= lat <= lat_axis[-1] + _ANGLE_TOLERANCE_RAD:
            return False
        if self.periodic:
            return True
        step = math.radians(self._longitude_step_deg)
        offset = (math.radians(longitude_deg - self._longitude_start_deg)) % _TWO_PI
        span = step * (self.shape[3] - 1)
        return offset <= span + _ANGLE_TOLERANCE_RAD or offset >= _TWO_PI - _ANGLE_TOLERANCE_RAD

    def covers_pressure(self, pressure_pa: float) -> bool:
        """Whether a pressure is within the field's levels."""
        levels = self.tables[self._level_offset:self._time_offset]
        x = math.log(pressure_pa)
        return levels[0] - _LOG_PRESSURE_TOLERANCE <= x <= levels[-1] + _LOG_PRESSURE_TOLERANCE

    def uncovered_reason(self, latitude_deg, longitude_deg, pressure_pa, unix_time_s):
        """Return why the field does not cover a point (which bound it is past), or None."""
        problems = []
        if not self.covers_position(latitude_deg, longitude_deg):
            problems.append('outside its area')
        if not self.covers_pressure(pressure_pa):
            problems.append('outside its levels')
        if not self.covers_time(unix_time_s):
            problems.append('outside its times')
        if not problems:
            return None
        return (f'{_format_latitude(latitude_deg)}, {_format_longitude(longitude_deg)}, '
                f'{pressure_pa / 100.0:.1f} hPa at {format_time_utc(unix_time_s)} is '
                f'{" and ".join(problems)}; {self.name} covers {self.bounds_text()}')

    # --- the kernel's parameters ------------------------------------------------------------

    def write_parameters(self, p, departure_unix_time_s: float) -> np.ndarray:
        """Fill the weather block of the parameter vector p; return the ``tables`` to pass."""
        p[L.P_WEATHER] = 1.0
        p[L.P_WEATHER_LATITUDE_OFFSET] = self._lat_offset
        p[L.P_WEATHER_LATITUDE_COUNT] = self.shape[2]
        p[L.P_WEATHER_LONGITUDE_START] = math.radians(self._longitude_start_deg)
        p[L.P_WEATHER_LONGITUDE_STEP] = math.radians(self._longitude_step_deg)
        p[L.P_WEATHER_LONGITUDE_COUNT] = self.shape[3]
        p[L.P_WEATHER_LONGITUDE_PERIODIC] = 1.0 if self.periodic else 0.0
        p[L.P_WEATHER_LEVEL_OFFSET] = self._level_offset
        p[L.P_WEATHER_LEVEL_COUNT] = self.shape[1]
        p[L.P_WEATHER_TIME_OFFSET] = self._time_offset
        p[L.P_WEATHER_TIME_COUNT] = self.shape[0]
        p[L.P_WEATHER_DATA_OFFSET] = self._data_offset
        p[L.P_WEATHER_VARIABLES] = self.variables
        p[L.P_WEATHER_TIME_SHIFT] = float(departure_unix_time_s) - self.first_unix_time_s
        return self.tables


# --- kernels ----------------------------------------------------------------------------------

@njit(cache=True, error_model='numpy')
def _scan(data, variables):
    """Return (largest u^2 + v^2, lowest t, variable with a non-finite value or -1)."""
    max_speed_squared = 0.0
    min_temperature = math.inf
    for k in range(0, data.size, variables):
        u, v = data[k], data[k + 1]
        if not (math.isfinite(u) and math.isfinite(v)):
            return max_speed_squared, min_temperature, 0 if not math.isfinite(u) else 1
        max_speed_squared = max(max_speed_squared, u * u + v * v)
        if variables > 2:
            t = data[k + 2]
            if not math.isfinite(t):
                return max_speed_squared, min_temperature, 2
            min_temperature = min(min_temperature, t)
    return max_speed_squared, min_temperature, -1


@njit(cache=True, error_model='numpy')
def _ascending_position(tables, offset, count, x, tolerance):
    """
    Return (index, fraction, inside) of x on the ascending axis tables[offset:offset+count].

    Off the axis the position is clamped to the nearest end (inside is then False, unless x
    is within tolerance of it). count >= 2.
    """
    first = tables[offset]
    last = tables[offset + count - 1]
    if x <= first:
        return 0, 0.0, x >= first - tolerance
    if x >= last:
        return count - 2, 1.0, x <= last + tolerance
    low, high = 0, count - 1
    while high - low > 1:
        middle = (low + high) // 2
        if tables[offset + middle] <= x:
            low = middle
        else:
            high = middle
    below = tables[offset + low]
    return low, (x - below) / (tables[offset + low + 1] - below), True


@njit(cache=True, error_model='numpy')
def _longitude_position(p, longitude_rad):
    """Return (west column, east column, fraction, inside) of a longitude on the field."""
    step = p[L.P_WEATHER_LONGITUDE_STEP]
    count = int(p[L.P_WEATHER_LONGITUDE_COUNT])
    offset = (longitude_rad - p[L.P_WEATHER_LONGITUDE_START]) % _TWO_PI
    x = offset / step
    if p[L.P_WEATHER_LONGITUDE_PERIODIC] != 0.0:
        west = int(x)
        fraction = x - west
        if west >= count:       # offset rounded up to the full circle
            west, fraction = 0, 0.0
        east = west + 1 if west + 1 < count else 0
        return west, east, fraction, True
    last = count - 1
    if x <= last:
        west = min(int(x), count - 2)
        return west, west + 1, x - west, True
    past_east = offset - last * step
    before_west = _TWO_PI - offset
    if past_east <= before_west:
        return count - 2, count - 1, 1.0, past_east <= _ANGLE_TOLERANCE_RAD
    return 0, 1, 0.0, before_west <= _ANGLE_TOLERANCE_RAD


@njit(cache=True, error_model='numpy')
def _time_position(p, tables, field_time_s):
    count = int(p[L.P_WEATHER_TIME_COUNT])
    if count == 1:
        return 0, 0.0, True
    return _ascending_position(tables, int(p[L.P_WEATHER_TIME_OFFSET]), count, field_time_s,
                               _TIME_TOLERANCE_S)


@njit(cache=True, error_model='numpy')
def weather_and_rates_at(latitude_rad, longitude_rad, pressure_pa, field_time_s,
                         latitude_rate, longitude_rate, log_pressure_rate, p, tables):
    """
    Interpolate the field of p/tables at a point, and how fast it changes along a motion.

    Returns (wind_east_mps, wind_north_mps, t_k, wind_east_rate, wind_north_rate, t_rate,
    inside): the values, and their rates of change (per s) for a point moving at the given
    rates of latitude and longitude (rad/s) and of ln(pressure) (1/s) as time goes on, that is
    d/dt + the motion's advection of the interpolated field. ``field_time_s`` is the time
    after the field's first time; ``t_k`` (and its rate) is NaN when the field has no
    temperature. Off the field the values are the nearest edge's, constant there (rate 0
    across that edge), and inside is False.
    """
    lat_offset = int(p[L.P_WEATHER_LATITUDE_OFFSET])
    lat_count = int(p[L.P_WEATHER_LATITUDE_COUNT])
    level_offset = int(p[L.P_WEATHER_LEVEL_OFFSET])
    level_count = int(p[L.P_WEATHER_LEVEL_COUNT])
    lon_count = int(p[L.P_WEATHER_LONGITUDE_COUNT])
    variables = int(p[L.P_WEATHER_VARIABLES])
    base = int(p[L.P_WEATHER_DATA_OFFSET])
    lat_i, lat_f, lat_in = _ascending_position(tables, lat_offset, lat_count, latitude_rad,
                                               _ANGLE_TOLERANCE_RAD)
    west, east, lon_f, lon_in = _longitude_position(p, longitude_rad)
    level_i, level_f, level_in = _ascending_position(
        tables, level_offset, level_count, math.log(pressure_pa), _LOG_PRESSURE_TOLERANCE)
    time_i, time_f, time_in = _time_position(p, tables, field_time_s)
    # Rates of the fractions within the cell (zero off the field: constant values there).
    lat_df = latitude_rate / (tables[lat_offset + lat_i + 1] - tables[lat_offset + lat_i]) \
        if lat_in else 0.0
    lon_df = longitude_rate / p[L.P_WEATHER_LONGITUDE_STEP] if lon_in else 0.0
    level_df = log_pressure_rate / (tables[level_offset + level_i + 1]
                                    - tables[level_offset + level_i]) if level_in else 0.0
    times = 2
    time_df = 0.0
    if int(p[L.P_WEATHER_TIME_COUNT]) == 1:
        times = 1
    elif time_in:
        time_offset = int(p[L.P_WEATHER_TIME_OFFSET])
        time_df = 1.0 / (tables[time_offset + time_i + 1] - tables[time_offset + time_i])
    wind_e = wind_n = temperature = 0.0
    wind_e_rate = wind_n_rate = temperature_rate = 0.0
    for a in range(times):
        w_time = 1.0 - time_f if a == 0 else time_f
        r_time = -time_df if a == 0 else time_df
        for b in range(2):
            w_level = 1.0 - level_f if b == 0 else level_f
            r_level = -level_df if b == 0 else level_df
            for c in range(2):
                w_lat = 1.0 - lat_f if c == 0 else lat_f
                r_lat = -lat_df if c == 0 else lat_df
                row = (((time_i + a) * level_count + level_i + b) * lat_count
                       + lat_i + c) * lon_count
                w_row = w_time * w_level * w_lat
                r_row = r_time * w_level * w_lat + w_time * r_level * w_lat \
                    + w_time * w_level * r_lat
                for d in range(2):
                    w_lon = 1.0 - lon_f if d == 0 else lon_f
                    r_lon = -lon_df if d == 0 else lon_df
                    k = base + (row + (west if d == 0 else east)) * variables
                    weight = w_row * w_lon
                    rate = r_row * w_lon + w_row * r_lon
                    wind_e += weight * tables[k]
                    wind_n += weight * tables[k + 1]
                    wind_e_rate += rate * tables[k]
                    wind_n_rate += rate * tables[k + 1]
                    if variables > 2:
                        temperature += weight * tables[k + 2]
                        temperature_rate += rate * tables[k + 2]
    if variables < 3:
        temperature = temperature_rate = math.nan
    return (wind_e, wind_n, temperature, wind_e_rate, wind_n_rate, temperature_rate,
            lat_in and lon_in and level_in and time_in)


@njit(cache=True, error_model='numpy')
def weather_at(latitude_rad, longitude_rad, pressure_pa, field_time_s, p, tables):
    """
    Interpolate the field of p/tables at a point: (wind_east_mps, wind_north_mps, t_k, inside).

    As :func:`weather_and_rates_at` for a point at rest.
    """
    wind_e, wind_n, temperature, _, _, _, inside = weather_and_rates_at(
        latitude_rad, longitude_rad, pressure_pa, field_time_s, 0.0, 0.0, 0.0, p, tables)
    return wind_e, wind_n, temperature, inside


@njit(cache=True, error_model='numpy')
def covers(latitude_rad, longitude_rad, pressure_pa, field_time_s, p, tables):
    """Whether the field of p/tables covers a point (the inside flag of weather_at)."""
    lat_in = _ascending_position(tables, int(p[L.P_WEATHER_LATITUDE_OFFSET]),
                                 int(p[L.P_WEATHER_LATITUDE_COUNT]), latitude_rad,
                                 _ANGLE_TOLERANCE_RAD)[2]
    lon_in = _longitude_position(p, longitude_rad)[3]
    level_in = _ascending_position(tables, int(p[L.P_WEATHER_LEVEL_OFFSET]),
                                   int(p[L.P_WEATHER_LEVEL_COUNT]), math.log(pressure_pa),
                                   _LOG_PRESSURE_TOLERANCE)[2]
    return lat_in and lon_in and level_in and _time_position(p, tables, field_time_s)[2]


@njit(cache=True, error_model='numpy')
def level_table(pressure_pa, p, tables, first_row=0, rows=0):
    """
    Return the field of p/tables at one pressure, for :func:`level_weather_at`.

    Linear in ln(pressure) between the two levels around ``pressure_pa`` exactly as
    :func:`weather_at` weighs them (the nearest level's values off the levels). Multilinear
    interpolation is separable, so interpolating this table in latitude, longitude and time
    gives weather_at's values at that pressure (to rounding), at half the corners: what a
    search that evaluates the air at one level many times uses. ``first_row`` and ``rows``
    (0: all) keep the latitude rows a search needs. A float64 array: the first row and the
    number of rows, then the data indexed [time, row, longitude, variable].
    """
    level_offset = int(p[L.P_WEATHER_LEVEL_OFFSET])
    level_count = int(p[L.P_WEATHER_LEVEL_COUNT])
    lat_count = int(p[L.P_WEATHER_LATITUDE_COUNT])
    lon_count = int(p[L.P_WEATHER_LONGITUDE_COUNT])
    time_count = int(p[L.P_WEATHER_TIME_COUNT])
    variables = int(p[L.P_WEATHER_VARIABLES])
    base = int(p[L.P_WEATHER_DATA_OFFSET])
    first_row = min(max(0, first_row), lat_count - 2)
    rows = lat_count - first_row if rows <= 0 else min(max(2, rows), lat_count - first_row)
    level_i, level_f, _ = _ascending_position(tables, level_offset, level_count,
                                              math.log(pressure_pa), _LOG_PRESSURE_TOLERANCE)
    row_size = lon_count * variables
    plane = lat_count * row_size
    kept = rows * row_size
    out = np.empty(2 + time_count * kept)
    out[0], out[1] = first_row, rows
    for a in range(time_count):
        below = base + (a * level_count + level_i) * plane + first_row * row_size
        above = below + plane
        start = 2 + a * kept
        for k in range(kept):
            out[start + k] = (1.0 - level_f) * tables[below + k] + level_f * tables[above + k]
    return out


@njit(cache=True, error_model='numpy')
def level_weather_at(latitude_rad, longitude_rad, field_time_s, p, tables, level):
    """
    Interpolate a :func:`level_table` ``level`` of the field of p/tables at a point.

    Returns (wind_east_mps, wind_north_mps, t_k, inside) as :func:`weather_at` at the table's
    pressure; inside is False off the field's area or times and off the table's rows (where
    the values are those of the table's nearest row).
    """
    lat_offset = int(p[L.P_WEATHER_LATITUDE_OFFSET])
    lat_count = int(p[L.P_WEATHER_LATITUDE_COUNT])
    lon_count = int(p[L.P_WEATHER_LONGITUDE_COUNT])
    variables = int(p[L.P_WEATHER_VARIABLES])
    first_row, rows = int(level[0]), int(level[1])
    lat_i, lat_f, lat_in = _ascending_position(tables, lat_offset, lat_count, latitude_rad,
                                               _ANGLE_TOLERANCE_RAD)
    if lat_i < first_row:
        lat_i, lat_f, lat_in = first_row, 0.0, False
    elif lat_i > first_row + rows - 2:
        lat_i, lat_f, lat_in = first_row + rows - 2, 1.0, False
    west, east, lon_f, lon_in = _longitude_position(p, longitude_rad)
    time_i, time_f, time_in = _time_position(p, tables, field_time_s)
    times = 1 if int(p[L.P_WEATHER_TIME_COUNT]) == 1 else 2
    wind_e = wind_n = temperature = 0.0
    for a in range(times):
        w_time = 1.0 - time_f if a == 0 else time_f
        for c in range(2):
            w_lat = 1.0 - lat_f if c == 0 else lat_f
            row = ((time_i + a) * rows + lat_i - first_row + c) * lon_count
            for d in range(2):
                weight = w_time * w_lat * (1.0 - lon_f if d == 0 else lon_f)
                k = 2 + (row + (west if d == 0 else east)) * variables
                wind_e += weight * level[k]
                wind_n += weight * level[k + 1]
                if variables > 2:
                    temperature += weight * level[k + 2]
    if variables < 3:
        temperature = math.nan
    return wind_e, wind_n, temperature, lat_in and lon_in and time_in
