# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The air at the aircraft: temperature, pressure, density, speed of sound and wind (numba).

One kernel, :func:`air_at`, gives the equations of motion everything they need of the air at
a state, so that the source of the air changes in one place. The parameter vector says which:

- no weather field (``p[P_WEATHER] == 0``): the ISA at the state's altitude with its
  temperature raised by ``p[P_ISA_DEVIATION]``, and the constant wind of p;
- a weather field in ``tables`` (:mod:`cruise_planner.physics.weather`): its wind, and its
  temperature (or, where it has none, the ISA's plus the deviation), at the state's position
  and at the time ``y[TIME]`` after departure.

Altitude is flown as pressure altitude (a flight level): the ISA pressure at the state's
altitude is the pressure the aircraft holds, and it picks the field's level. Density is
p / (R T) and the speed of sound sqrt(gamma R T) at the air's own temperature, so the true
airspeed at a Mach number is Mach x that speed of sound.
"""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics.atmosphere import GAS_CONSTANT_JPKGK
from cruise_planner.physics.atmosphere import HEAT_CAPACITY_RATIO
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.weather import covers
from cruise_planner.physics.weather import weather_at
from numba import njit
import numpy as np


@njit(cache=True, error_model='numpy')
def air_at(y, p, tables):
    """
    Return the air at state y.

    (temperature_k, pressure_pa, density_kgpm3, sound_speed_mps, wind_east_mps,
    wind_north_mps).
    """
    temperature_k, pressure_pa, density_kgpm3, sound_speed_mps = isa_state(y[L.ALTITUDE])
    if p[L.P_WEATHER] == 0.0:
        wind_e, wind_n = p[L.P_WIND_EAST], p[L.P_WIND_NORTH]
        deviation_k = p[L.P_ISA_DEVIATION]
        if deviation_k == 0.0:
            return temperature_k, pressure_pa, density_kgpm3, sound_speed_mps, wind_e, wind_n
        temperature_k += deviation_k
    else:
        wind_e, wind_n, field_temperature_k, _ = weather_at(
            y[L.LATITUDE], y[L.LONGITUDE], pressure_pa, y[L.TIME] + p[L.P_WEATHER_TIME_SHIFT],
            p, tables)
        if p[L.P_WEATHER_VARIABLES] > 2.0:
            temperature_k = field_temperature_k
        else:
            temperature_k += p[L.P_ISA_DEVIATION]
    density_kgpm3 = pressure_pa / (GAS_CONSTANT_JPKGK * temperature_k)
    sound_speed_mps = math.sqrt(HEAT_CAPACITY_RATIO * GAS_CONSTANT_JPKGK * temperature_k)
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
                      y[L.TIME] + p[L.P_WEATHER_TIME_SHIFT], p, tables):
            return row
    return -1


def departure_time_s(request, weather=None):
    """Return the departure (s since the Unix epoch): the request's, else the field's first."""
    if request.departure_unix_time_s is not None:
        return float(request.departure_unix_time_s)
    return weather.first_unix_time_s if weather is not None else None


def air_parameters(p, request, weather=None):
    """Fill the air block of p (constant wind, ISA deviation, weather); return the tables."""
    p[L.P_WIND_EAST] = request.wind_east_mps
    p[L.P_WIND_NORTH] = request.wind_north_mps
    p[L.P_ISA_DEVIATION] = request.isa_deviation_k
    if weather is None:
        p[L.P_WEATHER] = 0.0
        return L.NO_TABLES
    return weather.write_parameters(p, departure_time_s(request, weather))


def air_at_start(request, weather=None):
    """Return :func:`air_at` at the origin, the cruise altitude and the departure time."""
    p = np.zeros(L.PARAMETER_SIZE)
    tables = air_parameters(p, request, weather)
    y = np.zeros(L.STATE_SIZE)
    y[L.LATITUDE] = math.radians(request.origin_latitude_deg)
    y[L.LONGITUDE] = math.radians(request.origin_longitude_deg)
    y[L.ALTITUDE] = request.cruise_altitude_m
    return air_at(y, p, tables)
