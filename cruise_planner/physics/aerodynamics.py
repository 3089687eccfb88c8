# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Aerodynamics of the point-mass aircraft (seed chapter 4), as plain numba functions.

- lift coefficient required: CL = L / (q S), q = rho V^2 / 2 (eq. 4.1 with L = W in level flight);
- drag polar: CD = CDmin + K (CL - CL_minD)^2 with K = 1 / (pi A e). The seed prints
  CD = CDmin + K (CL - CL_minD^2), a slip: the square belongs to the whole bracket;
- trim angle of attack and elevator from the 2x2 system of eq. 4.2/4.3:
  [CLa CLd; Cma Cmd] [alpha; delta] = [CL - CL0; -Cm0] (total pitching moment zero).
"""

import math

from numba import njit


@njit(cache=True, error_model='numpy')
def dynamic_pressure_pa(density_kgpm3, airspeed_mps):
    """Dynamic pressure q = rho V^2 / 2 (Pa)."""
    return 0.5 * density_kgpm3 * airspeed_mps * airspeed_mps


@njit(cache=True, error_model='numpy')
def induced_drag_factor(aspect_ratio, oswald_efficiency):
    """K = 1 / (pi A e) of the parabolic polar (dimensionless)."""
    return 1.0 / (math.pi * aspect_ratio * oswald_efficiency)


@njit(cache=True, error_model='numpy')
def lift_coefficient(lift_n, dynamic_pressure, reference_area_m2):
    """Lift coefficient CL = L / (q S)."""
    return lift_n / (dynamic_pressure * reference_area_m2)


@njit(cache=True, error_model='numpy')
def drag_coefficient(lift_coeff, cd_min, induced_factor, cl_min_drag):
    """Drag polar CD = CDmin + K (CL - CL_minD)^2 (eq. 4.1, corrected)."""
    excess = lift_coeff - cl_min_drag
    return cd_min + induced_factor * excess * excess


@njit(cache=True, error_model='numpy')
def trim_alpha_elevator(lift_coeff, cl0, cl_alpha, cl_delta, cm0, cm_alpha, cm_delta):
    """Trim angle of attack and elevator (rad) from eq. 4.3 (Cramer's rule on the 2x2 system)."""
    determinant = cl_alpha * cm_delta - cl_delta * cm_alpha
    lift_excess = lift_coeff - cl0
    moment_needed = -cm0
    alpha_rad = (lift_excess * cm_delta - cl_delta * moment_needed) / determinant
    elevator_rad = (cl_alpha * moment_needed - cm_alpha * lift_excess) / determinant
    return alpha_rad, elevator_rad
