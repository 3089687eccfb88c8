# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The fuel policy's parts that are not flown: taxi, holding, allowances, contingency, reserve.

EASA's basic fuel scheme (Regulation (EU) No 965/2012, CAT.OP.MPA.150(b) and its AMC1):

- taxi: ``taxi_out_min`` (12) at the engines' ground idle fuel flow (the ICAO databank's
  idle, 7 % thrust);
- trip: from take-off to the destination, here the flown flight (1,500 ft above the
  departure to 1,500 ft above the destination) plus two allowances: take-off and climb to
  1,500 ft, ``TAKEOFF_ALLOWANCE_S`` at take-off thrust (OpenAP's ``Thrust.takeoff`` at
  ``TAKEOFF_SPEED_MPS``; the seed's sea-level static thrust lapsed to the field), and the
  approach and landing from 1,500 ft, ``APPROACH_ALLOWANCE_S`` at the fuel flow of level
  flight at the holding speed there (clean: gear and flaps would burn more; a stated
  allowance, as flight planning systems carry one);
- contingency: the larger of ``contingency_percent`` (5) % of the trip and 5 min holding at
  1,500 ft above the destination (at the landing mass);
- final reserve: 30 min holding at 1,500 ft above the alternate (else the destination) at
  the holding speed, at the estimated mass there (zero-fuel mass + contingency + final
  reserve + extra: the trip and the alternate flown, the contingency not used), fuel flow
  from the same aircraft model.

Holding is flown at the lower of the minimum-drag speed (the best endurance of a jet: CL =
sqrt(CD0 / K) of the clean polar) and 230 kt CAS (ICAO PANS-OPS Doc 8168, the holding speed
limit up to 14,000 ft), level, with the fuel flow of the thrust equal to the drag, the mass
falling as fuel burns (a midpoint step per 6 min).
"""

import math
from typing import Tuple

from cruise_planner.physics import layout as L
from cruise_planner.physics import openap_model
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.atmosphere import isa_state_deviated
from cruise_planner.physics.atmosphere import STANDARD_GRAVITY_MPS2
from cruise_planner.physics.performance import drag_coefficient_at
from cruise_planner.physics.performance import fuel_flow_at
from cruise_planner.physics.propulsion import thrust_available_n
from cruise_planner.physics.speed_schedule import true_airspeed_of_cas_mps
from cruise_planner.physics.units import KNOT_MPS
from numba import njit
import numpy as np

HOLDING_CAS_LIMIT_MPS = 230.0 * KNOT_MPS
FINAL_RESERVE_S = 30.0 * 60.0
CONTINGENCY_HOLDING_S = 5.0 * 60.0
TAKEOFF_ALLOWANCE_S = 60.0
TAKEOFF_SPEED_MPS = 80.0
APPROACH_ALLOWANCE_S = 4.0 * 60.0
#: Steps of a holding's integration: one per 6 min (the fuel flow falls about linearly with
#: the mass, which the midpoint rule integrates exactly), at least two.
_HOLDING_STEP_S = 360.0


# The holding's functions are compiled (numba): a mass iteration calls them a few dozen times
# per plan, and from the interpreter each call of a kernel below costs more than its work.
@njit(cache=True, error_model='numpy')
def _air(altitude_m, params):
    # (pressure, density, speed of sound) of the ISA plus the plan's deviation.
    _, pressure, density, sound_speed = isa_state_deviated(altitude_m,
                                                           params[L.P_ISA_DEVIATION])
    return pressure, density, sound_speed


@njit(cache=True, error_model='numpy')
def holding_speed_mps(params: np.ndarray, mass_kg: float, altitude_m: float) -> float:
    """Return the holding TAS (m/s): the minimum-drag speed, at most 230 kt CAS."""
    pressure, density, sound_speed = _air(altitude_m, params)
    if params[L.P_AIRCRAFT_MODEL] == L.AIRCRAFT_OPENAP:
        cd0, induced = params[L.P_OPENAP_CD0], params[L.P_OPENAP_K]
    else:
        cd0, induced = params[L.P_CD_MIN], params[L.P_INDUCED]
    lift_coefficient = math.sqrt(cd0 / induced)
    minimum_drag = math.sqrt(2.0 * mass_kg * STANDARD_GRAVITY_MPS2
                             / (density * params[L.P_AREA] * lift_coefficient))
    return min(minimum_drag, true_airspeed_of_cas_mps(HOLDING_CAS_LIMIT_MPS, pressure,
                                                      sound_speed))


@njit(cache=True, error_model='numpy')
def level_fuel_flow_kgps(params: np.ndarray, mass_kg: float, altitude_m: float,
                         airspeed_mps: float) -> float:
    """Return the fuel flow (kg/s) of level flight at a mass, altitude and TAS (thrust = drag)."""
    pressure, density, sound_speed = _air(altitude_m, params)
    mach = airspeed_mps / sound_speed
    q = 0.5 * density * airspeed_mps ** 2
    lift_coefficient = mass_kg * STANDARD_GRAVITY_MPS2 / (q * params[L.P_AREA])
    drag_n = q * params[L.P_AREA] * drag_coefficient_at(lift_coefficient, mach, params)
    return fuel_flow_at(drag_n, mach, altitude_m, params)


@njit(cache=True, error_model='numpy')
def holding_fuel_kg(params: np.ndarray, mass_kg: float, altitude_m: float,
                    duration_s: float) -> Tuple[float, float]:
    """Return (fuel_kg, holding TAS m/s) of a holding from ``mass_kg`` at an altitude."""
    speed = holding_speed_mps(params, mass_kg, altitude_m)
    steps = max(2, math.ceil(duration_s / _HOLDING_STEP_S))
    step_s = duration_s / steps
    burned = 0.0
    for _ in range(steps):
        half = level_fuel_flow_kgps(params, mass_kg - burned, altitude_m, speed) * 0.5 * step_s
        burned += level_fuel_flow_kgps(params, mass_kg - burned - half, altitude_m,
                                       speed) * step_s
    return burned, speed


def taxi_fuel_kg(aircraft: Aircraft, taxi_min: float) -> float:
    """Return the taxi fuel (kg): the minutes at the engines' ground idle fuel flow."""
    data = aircraft.whole_flight
    return 0.0 if data is None else data.idle_fuel_flow_kgps * taxi_min * 60.0


def takeoff_allowance_kg(params: np.ndarray, elevation_m: float) -> float:
    """Return the take-off and climb to 1,500 ft allowance (kg) at take-off thrust."""
    pressure, density, _ = _air(elevation_m, params)
    if params[L.P_AIRCRAFT_MODEL] == L.AIRCRAFT_OPENAP:
        thrust = openap_model.takeoff_thrust_n(
            TAKEOFF_SPEED_MPS, pressure, params[L.P_ENGINE_BYPASS_RATIO],
            params[L.P_ENGINE_COUNT], params[L.P_ENGINE_MAX_THRUST])
    else:
        thrust = thrust_available_n(density, params[L.P_STATIC_THRUST], params[L.P_LAPSE])
    return float(fuel_flow_at(thrust, 0.0, elevation_m, params)) * TAKEOFF_ALLOWANCE_S


def approach_allowance_kg(params: np.ndarray, mass_kg: float, altitude_m: float) -> float:
    """Return the approach and landing allowance (kg) from 1,500 ft above the field."""
    speed = holding_speed_mps(params, mass_kg, altitude_m)
    return level_fuel_flow_kgps(params, mass_kg, altitude_m, speed) * APPROACH_ALLOWANCE_S


def contingency_kg(params: np.ndarray, trip_kg: float, percent: float, landing_mass_kg: float,
                   altitude_m: float) -> Tuple[float, str]:
    """Return (contingency kg, the rule that set it): percent of trip or 5 min holding."""
    share = trip_kg * percent / 100.0
    holding, _ = holding_fuel_kg(params, landing_mass_kg, altitude_m, CONTINGENCY_HOLDING_S)
    if holding > share:
        return holding, '5 min holding at 1,500 ft above the destination'
    return share, f'{percent:g} % of the trip fuel'


def final_reserve_kg(params: np.ndarray, holding_mass_kg: float,
                     altitude_m: float) -> Tuple[float, float]:
    """Return (final reserve kg, holding TAS m/s): 30 min holding from ``holding_mass_kg``."""
    return holding_fuel_kg(params, holding_mass_kg, altitude_m, FINAL_RESERVE_S)
