# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The aircraft's performance model as the equations of motion see it (numba kernels).

Six kernels, each dispatching on ``p[P_AIRCRAFT_MODEL]``, so that an aircraft model is added
in one place: drag coefficient, thrust available (maximum cruise), maximum climb thrust,
idle thrust, fuel flow and trim. :func:`pack_aircraft`
writes an Aircraft into the aircraft block of ``p``; it is the only writer of that block.

- ``AIRCRAFT_SEED``: the seed's B747 (``aerodynamics``, ``propulsion``): the parabolic polar,
  thrust available by the density-ratio lapse, a constant thrust-specific fuel consumption and
  the eq. 4.2/4.3 trim.
- ``AIRCRAFT_OPENAP``: an OpenAP type (``openap_model``): its clean polar with wave drag, its
  maximum cruise thrust, its fuel flow at the thrust. OpenAP has no pitching-moment data: the
  angle of attack is CL / CLa with the DATCOM lift-slope estimate at the flight Mach, measured
  from the zero-lift line, and the elevator is NaN.
"""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics import openap_model
from cruise_planner.physics.aerodynamics import drag_coefficient
from cruise_planner.physics.aerodynamics import trim_alpha_elevator
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.aircraft import OpenapPerformance
from cruise_planner.physics.atmosphere import geometric_altitude_m
from cruise_planner.physics.atmosphere import geopotential_altitude_m
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.propulsion import fuel_flow_kgps
from cruise_planner.physics.propulsion import thrust_available_n
from numba import njit
import numpy as np


@njit(cache=True, error_model='numpy')
def drag_coefficient_at(lift_coefficient, mach, p):
    """Return the drag coefficient at a lift coefficient and Mach number."""
    if p[L.P_AIRCRAFT_MODEL] == L.AIRCRAFT_OPENAP:
        return openap_model.drag_coefficient(
            lift_coefficient, mach, p[L.P_OPENAP_CD0], p[L.P_OPENAP_K],
            p[L.P_CRITICAL_MACH_BASE], p[L.P_CRITICAL_MACH_SLOPE])
    return drag_coefficient(lift_coefficient, p[L.P_CD_MIN], p[L.P_INDUCED],
                            p[L.P_CL_MIN_DRAG])


@njit(cache=True, error_model='numpy')
def thrust_available_at(pressure_pa, density_kgpm3, mach, altitude_m, p):
    """Return the thrust available of all engines (N) at a flight condition."""
    if p[L.P_AIRCRAFT_MODEL] == L.AIRCRAFT_OPENAP:
        return openap_model.thrust_available_n(
            pressure_pa, mach, geopotential_altitude_m(altitude_m), p[L.P_CRUISE_THRUST],
            p[L.P_THRUST_REFERENCE_MACH], p[L.P_THRUST_REFERENCE_PRESSURE],
            p[L.P_THRUST_REFERENCE_CAS], p[L.P_THRUST_10KFT_PRESSURE])
    return thrust_available_n(density_kgpm3, p[L.P_STATIC_THRUST], p[L.P_LAPSE])


@njit(cache=True, error_model='numpy')
def climb_thrust_at(pressure_pa, density_kgpm3, mach, altitude_m, climb_rate_mps, p):
    """
    Return the maximum climb thrust (N, all engines) at a flight condition and climb rate.

    OpenAP: ``Thrust.climb`` at the climb rate (ft/min). Seed: its thrust available times the
    climb rating ``P_CLIMB_THRUST_RATIO`` (config/aircraft/b747.yaml says which and why).
    """
    if p[L.P_AIRCRAFT_MODEL] == L.AIRCRAFT_OPENAP:
        return openap_model.climb_thrust_n(
            pressure_pa, mach, geopotential_altitude_m(altitude_m),
            climb_rate_mps * 60.0 / openap_model.FOOT_M, p[L.P_CRUISE_THRUST],
            p[L.P_THRUST_REFERENCE_MACH], p[L.P_THRUST_REFERENCE_PRESSURE],
            p[L.P_THRUST_REFERENCE_CAS], p[L.P_THRUST_10KFT_PRESSURE])
    return p[L.P_CLIMB_THRUST_RATIO] * thrust_available_n(density_kgpm3, p[L.P_STATIC_THRUST],
                                                          p[L.P_LAPSE])


@njit(cache=True, error_model='numpy')
def idle_thrust_at(pressure_pa, density_kgpm3, airspeed_mps, p):
    """
    Return the idle thrust (N, all engines): ``P_IDLE_THRUST_RATIO`` of the take-off thrust.

    OpenAP: ``Thrust.descent_idle`` (7 % of ``Thrust.takeoff`` at the TAS and the altitude's
    pressure). Seed: the ratio of its thrust available (its take-off thrust at sea level).
    """
    if p[L.P_AIRCRAFT_MODEL] == L.AIRCRAFT_OPENAP:
        return p[L.P_IDLE_THRUST_RATIO] * openap_model.takeoff_thrust_n(
            airspeed_mps, pressure_pa, p[L.P_ENGINE_BYPASS_RATIO], p[L.P_ENGINE_COUNT],
            p[L.P_ENGINE_MAX_THRUST])
    return p[L.P_IDLE_THRUST_RATIO] * thrust_available_n(density_kgpm3, p[L.P_STATIC_THRUST],
                                                         p[L.P_LAPSE])


@njit(cache=True, error_model='numpy')
def fuel_flow_at(thrust_n, mach, altitude_m, p):
    """Return the fuel flow (kg/s) at a thrust (N) and flight condition."""
    if p[L.P_AIRCRAFT_MODEL] == L.AIRCRAFT_OPENAP:
        return openap_model.fuel_flow_kgps(
            thrust_n, p[L.P_ENGINE_COUNT], p[L.P_ENGINE_MAX_THRUST], p[L.P_FUEL_C1],
            p[L.P_FUEL_C2], p[L.P_FUEL_C3], p[L.P_FUEL_SCALE])
    return fuel_flow_kgps(thrust_n, p[L.P_TSFC])


@njit(cache=True, error_model='numpy')
def trim_at(lift_coefficient, mach, p):
    """Return the trim angle of attack and elevator deflection (rad); NaN where not modelled."""
    if p[L.P_AIRCRAFT_MODEL] == L.AIRCRAFT_OPENAP:
        slope = openap_model.lift_slope_per_rad(
            mach, p[L.P_LIFT_SLOPE_ASPECT], p[L.P_LIFT_SLOPE_TAN2_SWEEP],
            p[L.P_LIFT_SLOPE_EFFICIENCY])
        return lift_coefficient / slope, math.nan
    return trim_alpha_elevator(lift_coefficient, p[L.P_CL0], p[L.P_CL_ALPHA], p[L.P_CL_DELTA],
                               p[L.P_CM0], p[L.P_CM_ALPHA], p[L.P_CM_DELTA])


def _pressure_at_pressure_altitude_pa(pressure_altitude_m):
    # OpenAP's altitudes are pressure (geopotential) altitudes; the ISA here takes geometric.
    return isa_state(geometric_altitude_m(pressure_altitude_m))[1]


def pack_aircraft(p: np.ndarray, aircraft: Aircraft) -> np.ndarray:
    """
    Write the aircraft block of a parameter vector ``p`` for an Aircraft; return p.

    Also its thrust ratings of the flight-profile block (climb, idle, bypass ratio).
    """
    p[L.P_AREA] = aircraft.reference_area_m2
    p[L.P_MAXIMUM_OPERATING_MACH] = aircraft.maximum_operating_mach
    phases = aircraft.whole_flight
    if phases is not None:
        p[L.P_CLIMB_THRUST_RATIO] = phases.climb_thrust_ratio
        p[L.P_IDLE_THRUST_RATIO] = phases.idle_thrust_ratio
        p[L.P_ENGINE_BYPASS_RATIO] = phases.bypass_ratio
    data = aircraft.performance
    if isinstance(data, OpenapPerformance):
        p[L.P_AIRCRAFT_MODEL] = L.AIRCRAFT_OPENAP
        p[L.P_OPENAP_CD0] = data.cd0
        p[L.P_OPENAP_K] = data.induced_drag_factor
        p[L.P_CRITICAL_MACH_BASE], p[L.P_CRITICAL_MACH_SLOPE] = (
            openap_model.critical_mach_terms(data.wing_sweep_rad, data.thickness_to_chord,
                                             data.wave_drag_kappa))
        reference_pressure = _pressure_at_pressure_altitude_pa(data.thrust_reference_altitude_m)
        p[L.P_CRUISE_THRUST] = data.engine_cruise_thrust_n * aircraft.engine_count
        p[L.P_THRUST_REFERENCE_MACH] = data.thrust_reference_mach
        p[L.P_THRUST_REFERENCE_PRESSURE] = reference_pressure
        p[L.P_THRUST_REFERENCE_CAS] = openap_model.calibrated_airspeed_mps(
            data.thrust_reference_mach, reference_pressure)
        p[L.P_THRUST_10KFT_PRESSURE] = _pressure_at_pressure_altitude_pa(
            openap_model.THRUST_LOW_SEGMENT_FT * openap_model.FOOT_M)
        p[L.P_ENGINE_COUNT] = aircraft.engine_count
        p[L.P_ENGINE_MAX_THRUST] = data.engine_max_thrust_n
        p[L.P_FUEL_C1] = data.fuel_c1
        p[L.P_FUEL_C2] = data.fuel_c2
        p[L.P_FUEL_C3] = data.fuel_c3
        p[L.P_FUEL_SCALE] = data.fuel_scale
        p[L.P_LIFT_SLOPE_ASPECT] = data.aspect_ratio
        p[L.P_LIFT_SLOPE_TAN2_SWEEP] = math.tan(data.wing_sweep_rad) ** 2
        p[L.P_LIFT_SLOPE_EFFICIENCY] = data.lift_slope_efficiency
        return p
    p[L.P_AIRCRAFT_MODEL] = L.AIRCRAFT_SEED
    p[L.P_CD_MIN] = data.cd_min
    p[L.P_INDUCED] = data.induced_drag_factor
    p[L.P_CL_MIN_DRAG] = data.cl_min_drag
    p[L.P_CL0] = data.cl0
    p[L.P_CL_ALPHA] = data.cl_alpha_per_rad
    p[L.P_CL_DELTA] = data.cl_delta_per_rad
    p[L.P_CM0] = data.cm0
    p[L.P_CM_ALPHA] = data.cm_alpha_per_rad
    p[L.P_CM_DELTA] = data.cm_delta_per_rad
    p[L.P_TSFC] = data.tsfc_kgpns
    p[L.P_STATIC_THRUST] = aircraft.engine_count * data.static_thrust_per_engine_n
    p[L.P_LAPSE] = data.thrust_lapse_density_exponent
    return p
