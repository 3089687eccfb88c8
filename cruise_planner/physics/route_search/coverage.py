# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The weather field over the corridor: the check that it covers every node, the rows it needs.

The search reads the field at the cruise level only (``weather.level_table`` of the rows
:func:`corridor_rows` names); a corridor node outside the field's area or level is the
request's error (InvalidRequest naming ``weather_id``), told with the field's bounds.
"""

import math
from typing import Optional, Tuple, TYPE_CHECKING

from cruise_planner.physics import layout as L
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.field_interpolation import covers
from cruise_planner.physics.layout import G_PRESSURE
from numba import njit
import numpy as np

if TYPE_CHECKING:
    from cruise_planner.physics.forecast_field import WeatherField


def corridor_rows(params: np.ndarray, field: np.ndarray, south_rad: float,
                  north_rad: float) -> Tuple[int, int]:
    """
    Return (first row, rows) of the field's latitudes a corridor needs.

    Its nodes' latitudes and two rows more either side (an arc between two nodes bulges
    poleward by less than a kilometre).
    """
    offset = int(params[L.P_WEATHER_LATITUDE_OFFSET])
    latitudes = field[offset:offset + int(params[L.P_WEATHER_LATITUDE_COUNT])]
    first = max(0, int(np.searchsorted(latitudes, south_rad, side='right')) - 3)
    last = min(latitudes.size - 1, int(np.searchsorted(latitudes, north_rad)) + 2)
    return first, last - first + 1


def check_coverage(latitude: np.ndarray, longitude: np.ndarray, geometry: np.ndarray,
                   params: np.ndarray, field: np.ndarray, weather: Optional['WeatherField'],
                   half_width_m: float) -> None:
    """Raise InvalidRequest (weather_id) at the first corridor node the field does not cover."""
    index = _first_uncovered(latitude, longitude, geometry[G_PRESSURE], params, field)
    if index < 0:
        return
    lat, lon = math.degrees(latitude[index]), math.degrees(
        (longitude[index] + math.pi) % (2 * math.pi) - math.pi)
    south, north = np.degrees([latitude.min(), latitude.max()])
    covered = f'; {weather.name} covers {weather.bounds_text()}' if weather is not None else ''
    raise InvalidRequest(
        'weather_id', f'the route search needs the field over its corridor '
        f'({half_width_m / 1000:.0f} km either side of the great circle, latitudes '
        f'{south:.2f} to {north:.2f} deg), but {abs(lat):.2f} {"N" if lat >= 0 else "S"}, '
        f'{abs(lon):.2f} {"E" if lon >= 0 else "W"} is outside it{covered}')


@njit(cache=True, error_model='numpy')
def _first_uncovered(latitude_rad, longitude_rad, pressure_pa, p, field):
    """Return the index of the first point outside the field's area or level; -1 if none."""
    for k in range(latitude_rad.size):
        if not covers(latitude_rad[k], longitude_rad[k], pressure_pa,
                      p[L.P_WEATHER_TIME_SHIFT], p, field):
            return k
    return -1
