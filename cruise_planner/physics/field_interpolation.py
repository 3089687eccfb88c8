# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Interpolate a packed weather field (``tables[FIELD]``) inside the kernels (numba).

The table is a :class:`~cruise_planner.physics.forecast_field.WeatherField`'s packing, its
axes and offsets in the weather block of p (``layout.P_WEATHER_*``). :func:`weather_at`
interpolates inside the equations of motion:
- bilinear in latitude and longitude; the longitude is taken modulo 360 deg from the field's
  first column, so 0..360 and -180..180 files are alike, a regional field may straddle the
  antimeridian, and a global field wraps from its last column to its first. Nothing divides
  by cos(latitude), so the poles are regular points (covered where the grid has them);
- linear in ln(pressure) between levels; linear in time (a field with one time is steady).

It never extrapolates: off the field it returns the nearest edge's values with
``inside=False`` (a Runge-Kutta stage may look a fraction of a step past an edge), and the
planner turns any sample outside into an error naming the point and the field's bounds
(``air.first_uncovered_sample``, ``WeatherField.uncovered_reason``).
"""

import math

from cruise_planner.physics import layout as L
from numba import njit
import numpy as np

_TWO_PI = 2.0 * math.pi
#: Coverage tolerances: a point this close outside an edge counts as on it.
ANGLE_TOLERANCE_RAD = 1e-9
LOG_PRESSURE_TOLERANCE = 1e-9
TIME_TOLERANCE_S = 1e-6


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
        return count - 2, count - 1, 1.0, past_east <= ANGLE_TOLERANCE_RAD
    return 0, 1, 0.0, before_west <= ANGLE_TOLERANCE_RAD


@njit(cache=True, error_model='numpy')
def _time_position(p, tables, field_time_s):
    count = int(p[L.P_WEATHER_TIME_COUNT])
    if count == 1:
        return 0, 0.0, True
    return _ascending_position(tables, int(p[L.P_WEATHER_TIME_OFFSET]), count, field_time_s,
                               TIME_TOLERANCE_S)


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
                                               ANGLE_TOLERANCE_RAD)
    west, east, lon_f, lon_in = _longitude_position(p, longitude_rad)
    level_i, level_f, level_in = _ascending_position(
        tables, level_offset, level_count, math.log(pressure_pa), LOG_PRESSURE_TOLERANCE)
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
                                 ANGLE_TOLERANCE_RAD)[2]
    lon_in = _longitude_position(p, longitude_rad)[3]
    level_in = _ascending_position(tables, int(p[L.P_WEATHER_LEVEL_OFFSET]),
                                   int(p[L.P_WEATHER_LEVEL_COUNT]), math.log(pressure_pa),
                                   LOG_PRESSURE_TOLERANCE)[2]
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
                                              math.log(pressure_pa), LOG_PRESSURE_TOLERANCE)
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
                                               ANGLE_TOLERANCE_RAD)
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
