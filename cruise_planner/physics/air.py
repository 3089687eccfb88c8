# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The air at the aircraft: temperature, pressure, density, speed of sound and wind (numba).

One kernel, :func:`air_at`, gives the equations of motion everything they need of the air at
a state, so that the source of the air changes in one place. The parameter vector says which:

- no weather field (``p[P_WEATHER] == 0``): the ISA at the state's altitude with its
  temperature raised by ``p[P_ISA_DEVIATION]``, and the constant wind of p;
- a weather field in ``tables[FIELD]`` (interpolated by ``physics.field_interpolation``): its
  wind, and its temperature (or, where it has none, the ISA's plus the deviation), at the
  state's position and at the time ``y[TIME]`` after departure.

Altitude is flown as pressure altitude (a flight level): the ISA pressure at the state's
altitude is the pressure the aircraft holds, and it picks the field's level. Density is
p / (R T) and the speed of sound sqrt(gamma R T) at the air's own temperature, so the true
airspeed at a Mach number is Mach x that speed of sound. :func:`air_and_rates_at` also gives
how fast the air changes along the flight through a field, for the guidance's feed-forward.
"""

import math
from typing import Optional, overload, TYPE_CHECKING

from cruise_planner.physics import layout as L
from cruise_planner.physics.atmosphere import GAS_CONSTANT_JPKGK
from cruise_planner.physics.atmosphere import geopotential_altitude_m
from cruise_planner.physics.atmosphere import HEAT_CAPACITY_RATIO
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.atmosphere import STANDARD_GRAVITY_MPS2
from cruise_planner.physics.atmosphere import TROPOPAUSE_GEOPOTENTIAL_M
from cruise_planner.physics.atmosphere import TROPOSPHERE_LAPSE_KPM
from cruise_planner.physics.dynamics import ellipsoid_radii_m
from cruise_planner.physics.earth import ISA_EARTH_RADIUS_M
from cruise_planner.physics.field_interpolation import covers
from cruise_planner.physics.field_interpolation import weather_and_rates_at
from numba import njit
import numpy as np

if TYPE_CHECKING:
    from cruise_planner.physics.forecast_field import WeatherField
    from cruise_planner.physics.request import RouteRequest


@njit(cache=True, error_model='numpy')
def air_and_rates_at(y, p, tables):
    """
    Return the air at state y and how fast it changes along the flight.

    (temperature_k, pressure_pa, density_kgpm3, sound_speed_mps, wind_east_mps,
    wind_north_mps, temperature_rate_kps, wind_east_rate_mps2, wind_north_rate_mps2): the
    rates are those the aircraft meets moving at its ground velocity through the weather
    field (its change in time and its advection); zero without a field.
    """
    temperature_k, pressure_pa, density_kgpm3, sound_speed_mps = isa_state(y[L.ALTITUDE])
    if p[L.P_WEATHER] == 0.0:
        wind_e, wind_n = p[L.P_WIND_EAST], p[L.P_WIND_NORTH]
        deviation_k = p[L.P_ISA_DEVIATION]
        if deviation_k == 0.0:
            return (temperature_k, pressure_pa, density_kgpm3, sound_speed_mps, wind_e, wind_n,
                    0.0, 0.0, 0.0)
        temperature_k += deviation_k
        temperature_rate = wind_e_rate = wind_n_rate = 0.0
    else:
        speed, gamma, course = y[L.SPEED], y[L.GAMMA], y[L.COURSE]
        altitude = y[L.ALTITUDE]
        # The model's own radii turn the ground velocity into latitude and longitude rates.
        if int(p[L.P_MODEL]) == L.MODEL_ROTATING_ELLIPSOID:
            meridian_m, prime_vertical_m = ellipsoid_radii_m(y[L.LATITUDE], p)
            north_radius, east_radius = meridian_m + altitude, prime_vertical_m + altitude
        else:
            north_radius = east_radius = p[L.P_RADIUS] + altitude
        ground_speed = speed * math.cos(gamma)
        climb_rate = speed * math.sin(gamma)
        # ISA hydrostatics: d ln p / dh = -g0 / (R T) dH/dh, H the geopotential altitude.
        h_factor = ISA_EARTH_RADIUS_M / (ISA_EARTH_RADIUS_M + altitude)
        geopotential_rate = climb_rate * h_factor * h_factor
        (wind_e, wind_n, field_temperature_k, wind_e_rate, wind_n_rate, field_temperature_rate,
         _) = weather_and_rates_at(
            y[L.LATITUDE], y[L.LONGITUDE], pressure_pa, y[L.TIME] + p[L.P_WEATHER_TIME_SHIFT],
            ground_speed * math.cos(course) / north_radius,
            ground_speed * math.sin(course) / (east_radius * math.cos(y[L.LATITUDE])),
            -STANDARD_GRAVITY_MPS2 * geopotential_rate / (GAS_CONSTANT_JPKGK * temperature_k),
            p, tables[L.FIELD])
        if p[L.P_WEATHER_VARIABLES] > 2.0:
            temperature_k = field_temperature_k
            temperature_rate = field_temperature_rate
        else:
            below_tropopause = geopotential_altitude_m(altitude) < TROPOPAUSE_GEOPOTENTIAL_M
            temperature_k += p[L.P_ISA_DEVIATION]
            temperature_rate = TROPOSPHERE_LAPSE_KPM * geopotential_rate if below_tropopause \
                else 0.0
    density_kgpm3 = pressure_pa / (GAS_CONSTANT_JPKGK * temperature_k)
    sound_speed_mps = math.sqrt(HEAT_CAPACITY_RATIO * GAS_CONSTANT_JPKGK * temperature_k)
    return (temperature_k, pressure_pa, density_kgpm3, sound_speed_mps, wind_e, wind_n,
            temperature_rate, wind_e_rate, wind_n_rate)


@njit(cache=True, error_model='numpy')
def air_at(y, p, tables):
    """
    Return the air at state y.

    (temperature_k, pressure_pa, density_kgpm3, sound_speed_mps, wind_east_mps,
    wind_north_mps).
    """
    temperature_k, pressure_pa, density_kgpm3, sound_speed_mps, wind_e, wind_n, _, _, _ = \
        air_and_rates_at(y, p, tables)
    return temperature_k, pressure_pa, density_kgpm3, sound_speed_mps, wind_e, wind_n


@njit(cache=True, error_model='numpy')
def first_uncovered_sample(states, p, tables):
    """Return the index of the first state row outside the weather field; -1 if none."""
    if p[L.P_WEATHER] == 0.0:
        return -1
    for row in range(states.shape[0]):
        y = states[row]
        pressure_pa = isa_state(y[L.ALTITUDE])[1]
        if not covers(y[L.LATITUDE], y[L.LONGITUDE], pressure_pa,
                      y[L.TIME] + p[L.P_WEATHER_TIME_SHIFT], p, tables[L.FIELD]):
            return row
    return -1


@overload
def departure_time_s(request: 'RouteRequest', weather: 'WeatherField') -> float: ...


@overload
def departure_time_s(request: 'RouteRequest',
                     weather: Optional['WeatherField'] = None) -> Optional[float]: ...


def departure_time_s(request: 'RouteRequest',
                     weather: Optional['WeatherField'] = None) -> Optional[float]:
    """Return the departure (s since the Unix epoch): the request's, else the field's first."""
    if request.departure_unix_time_s is not None:
        return float(request.departure_unix_time_s)
    return weather.first_unix_time_s if weather is not None else None


def air_parameters(p: np.ndarray, request: 'RouteRequest',
                   weather: Optional['WeatherField'] = None) -> np.ndarray:
    """Fill the air block of p (constant wind, ISA deviation, weather); the field's table."""
    p[L.P_WIND_EAST] = request.wind_east_mps
    p[L.P_WIND_NORTH] = request.wind_north_mps
    p[L.P_ISA_DEVIATION] = request.isa_deviation_k
    if weather is None:
        p[L.P_WEATHER] = 0.0
        return L.EMPTY_FIELD_TABLE
    return weather.write_parameters(p, departure_time_s(request, weather))


def air_at_start(request: 'RouteRequest', weather: Optional['WeatherField'] = None
                 ) -> tuple[float, float, float, float, float, float]:
    """Return :func:`air_at` at the origin, the cruise altitude and the departure time."""
    p = np.zeros(L.PARAMETER_SIZE)
    tables = L.kernel_tables(field_table=air_parameters(p, request, weather))
    y = np.zeros(L.STATE_SIZE)
    y[L.LATITUDE] = math.radians(request.origin_latitude_deg)
    y[L.LONGITUDE] = math.radians(request.origin_longitude_deg)
    y[L.ALTITUDE] = request.cruise_altitude_m
    return air_at(y, p, tables)
