# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Propulsion: thrust available and fuel flow, as plain numba functions.

Thrust available follows the density-ratio lapse commonly used for high-bypass turbofans in
cruise performance work, T_avail = n T_static sigma^x with sigma = rho / rho_SL (e.g. Ruijgrok,
*Elements of Airplane Performance*, ch. 7; the exponent x is a property in the aircraft YAML).
It neglects the Mach lapse; the aircraft YAML says where its numbers come from.
Fuel flow is TSFC x thrust with a constant thrust-specific fuel consumption (the seed's c_t).
"""

from cruise_planner.physics.atmosphere import SEA_LEVEL_DENSITY_KGPM3
from numba import njit


@njit(cache=True, error_model='numpy')
def thrust_available_n(density_kgpm3, sea_level_static_thrust_n, lapse_exponent):
    """Maximum thrust (N) of all engines at a density: T_SL (rho/rho_SL)^x."""
    return sea_level_static_thrust_n * (density_kgpm3 / SEA_LEVEL_DENSITY_KGPM3) ** lapse_exponent


@njit(cache=True, error_model='numpy')
def fuel_flow_kgps(thrust_n, tsfc_kgpns):
    """Fuel mass flow (kg/s) = TSFC (kg/(N s)) x thrust (N)."""
    return tsfc_kgpns * thrust_n
