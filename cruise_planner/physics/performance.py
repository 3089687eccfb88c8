# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The aircraft's performance model as the equations of motion see it (numba kernels).

Four kernels, each dispatching on ``p[P_AIRCRAFT_MODEL]``, so that an aircraft model is added
in one place: drag coefficient, thrust available, fuel flow and trim. ``AIRCRAFT_SEED`` is the
seed's B747 (``aerodynamics``, ``propulsion``): the parabolic polar, thrust available by the
density-ratio lapse and a constant thrust-specific fuel consumption.
"""

from cruise_planner.physics import layout as L
from cruise_planner.physics.aerodynamics import drag_coefficient
from cruise_planner.physics.aerodynamics import trim_alpha_elevator
from cruise_planner.physics.propulsion import fuel_flow_kgps
from cruise_planner.physics.propulsion import thrust_available_n
from numba import njit


@njit(cache=True, error_model='numpy')
def drag_coefficient_at(lift_coefficient, mach, p):
    """Return the drag coefficient at a lift coefficient and Mach number."""
    return drag_coefficient(lift_coefficient, p[L.P_CD_MIN], p[L.P_INDUCED],
                            p[L.P_CL_MIN_DRAG])


@njit(cache=True, error_model='numpy')
def thrust_available_at(density_kgpm3, mach, altitude_m, p):
    """Return the thrust available of all engines (N) at a flight condition."""
    return thrust_available_n(density_kgpm3, p[L.P_STATIC_THRUST], p[L.P_LAPSE])


@njit(cache=True, error_model='numpy')
def fuel_flow_at(thrust_n, mach, altitude_m, p):
    """Return the fuel flow (kg/s) at a thrust (N) and flight condition."""
    return fuel_flow_kgps(thrust_n, p[L.P_TSFC])


@njit(cache=True, error_model='numpy')
def trim_at(lift_coefficient, p):
    """Return the trim angle of attack and elevator deflection (rad) at a lift coefficient."""
    return trim_alpha_elevator(lift_coefficient, p[L.P_CL0], p[L.P_CL_ALPHA], p[L.P_CL_DELTA],
                               p[L.P_CM0], p[L.P_CM_ALPHA], p[L.P_CM_DELTA])
