# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
A gridded weather field (wind, and temperature, on pressure levels), checked and packed.

:class:`WeatherField` takes the axes and the data as plain numpy arrays in SI units (files are
read at the edge, ``cruise_planner.weather``), checks them and packs them once into one float64
array, the kernel's ``tables[FIELD]``, which every plan through the field shares read-only;
:mod:`cruise_planner.physics.field_interpolation` interpolates that table inside the kernels.

Off the field the kernels return the nearest edge's values with ``inside=False``, and the
planner turns any sample outside into an error naming the point and the field's bounds
(``air.first_uncovered_sample``, :meth:`WeatherField.uncovered_reason`).
"""

import math
from typing import Optional, Tuple

from cruise_planner.physics import layout as L
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.field_interpolation import ANGLE_TOLERANCE_RAD
from cruise_planner.physics.field_interpolation import LOG_PRESSURE_TOLERANCE
from cruise_planner.physics.field_interpolation import TIME_TOLERANCE_S
from cruise_planner.physics.utc_time import format_time_utc
from numba import njit
import numpy as np
from numpy.typing import ArrayLike

_TWO_PI = 2.0 * math.pi
#: Two longitudes closer than this (deg) are the same column (GRIB stores micro-degrees).
_LONGITUDE_TOLERANCE_DEG = 1e-4
FIELD = 'weather_id'


def _reject(name, reason):
    raise InvalidRequest(FIELD, f'{name}: {reason}')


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


def longitude_extent(longitude_deg: ArrayLike, name: str = 'weather') -> Tuple[float, float, bool]:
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

    def __init__(self, latitude_deg: ArrayLike, longitude_deg: ArrayLike, pressure_pa: ArrayLike,
                 unix_time_s: ArrayLike, wind_east_mps: ArrayLike, wind_north_mps: ArrayLike,
                 temperature_k: Optional[ArrayLike] = None, name: str = 'weather'):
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

    def longitude_bounds_deg(self) -> Tuple[float, float]:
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
        return self.steady or (times[0] - TIME_TOLERANCE_S <= unix_time_s
                               <= times[-1] + TIME_TOLERANCE_S)

    def covers_position(self, latitude_deg: float, longitude_deg: float) -> bool:
        """Whether a position is within the field's area."""
        lat = math.radians(latitude_deg)
        lat_axis = self.tables[:self.shape[2]]
        if not lat_axis[0] - ANGLE_TOLERANCE_RAD <= lat <= lat_axis[-1] + ANGLE_TOLERANCE_RAD:
            return False
        if self.periodic:
            return True
        step = math.radians(self._longitude_step_deg)
        offset = (math.radians(longitude_deg - self._longitude_start_deg)) % _TWO_PI
        span = step * (self.shape[3] - 1)
        return offset <= span + ANGLE_TOLERANCE_RAD or offset >= _TWO_PI - ANGLE_TOLERANCE_RAD

    def covers_pressure(self, pressure_pa: float) -> bool:
        """Whether a pressure is within the field's levels."""
        levels = self.tables[self._level_offset:self._time_offset]
        x = math.log(pressure_pa)
        return levels[0] - LOG_PRESSURE_TOLERANCE <= x <= levels[-1] + LOG_PRESSURE_TOLERANCE

    def uncovered_reason(self, latitude_deg: float, longitude_deg: float, pressure_pa: float,
                         unix_time_s: float) -> Optional[str]:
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

    def write_parameters(self, p: np.ndarray, departure_unix_time_s: float) -> np.ndarray:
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


# --- the packing's check (a kernel: one pass over up to ~0.5 GB) -----------------------------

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
