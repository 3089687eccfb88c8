# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The air at the aircraft: temperature, pressure, density, speed of sound and wind (numba).

One kernel, :func:`air_at`, gives the equations of motion everything they need of the air at
a state, so that the source of the air (the ISA with a constant wind today; a gridded forecast
field in ``tables``) changes in one place. Altitude is flown as pressure altitude: the ISA
pressure at the state's altitude is the pressure the aircraft holds.
"""

from cruise_planner.physics import layout as L
from cruise_planner.physics.atmosphere import isa_state
from numba import njit


@njit(cache=True, error_model='numpy')
def air_at(y, p, tables):
    """
    Return the air at state y: the ISA at its altitude and the constant wind of p.

    (temperature_k, pressure_pa, density_kgpm3, sound_speed_mps, wind_east_mps,
    wind_north_mps).
    """
    temperature_k, pressure_pa, density_kgpm3, sound_speed_mps = isa_state(y[L.ALTITUDE])
    return (temperature_k, pressure_pa, density_kgpm3, sound_speed_mps, p[L.P_WIND_EAST],
            p[L.P_WIND_NORTH])
