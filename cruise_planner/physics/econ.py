# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The ECON Mach of a cost index: the cruise Mach of least fuel + CI x time per ground metre.

The cost index CI is the cost of a unit of time over the cost of a unit of fuel. A request
gives it in kg/min (0-999, the dispatchers' unit); the kernels take it in kg/s
(:func:`cost_index_kg_s`). The cost of cruising one ground metre at Mach M is

    c(M) = (fuel_flow(M) + CI) / ground_speed(M)        (kg per ground metre)

with, at the state's mass, altitude, air and wind:

- fuel_flow(M) the aircraft model's own (``physics.performance.fuel_flow_at``) at the thrust
  of steady level flight, thrust = drag, drag = q S CD(CL, M) with lift = weight
  (CL = m g / (q S), q = rho (M a)^2 / 2, CD the model's ``drag_coefficient_at``: the seed's
  parabolic polar or OpenAP's polar with wave drag);
- ground_speed(M) = wind_along + sqrt((M a)^2 - wind_cross^2) (the wind triangle);

and the ECON Mach is its argmin over [``ECON_MACH_MIN``, mach_max], where mach_max is the
lower of MMO - ``MMO_MARGIN`` (``p[P_MAXIMUM_OPERATING_MACH]``, written by
``performance.pack_aircraft``) and the Mach at which the drag of level flight reaches the
thrust available less the guidance's reserve ((1 - ``p[P_THRUST_RESERVE]``) x
``thrust_available_at``). CI = 0 is maximum-range cruise (the Mach of the greatest specific
range, ground metres per kg).

How the kernel evaluates it (:func:`econ_mach_at`, compiled, called by the cruise hold law
at every evaluation of the equations of motion): a fixed number of evaluations of c(M) and
no branch on the data that could make the result jump, so that the Mach reference is a
smooth enough function of the state for the integrators:

1. c(M) and the thrust margin on a grid of ``GRID_POINTS`` Machs evenly over
   [ECON_MACH_MIN, MMO - 0.02];
2. if the top of the grid lacks thrust, the thrust limit by ``LIMIT_ITERATIONS`` bisections
   between the highest grid Mach with thrust and the next (a continuous function of the
   state); the grid Machs above it are out;
3. around the best grid Mach left, a golden-section search of ``GOLDEN_ITERATIONS`` steps on
   [its neighbour below, its neighbour above or the limit]: the bracket shrinks to
   ~1e-5 Mach, so where the best grid point changes from one to the next (both brackets hold
   the true minimum) the result moves by less than that. The midpoint of the last bracket
   is the ECON Mach; at the limit it is the limit less ~5e-6.

c(M) is unimodal on the range for the models here (induced drag below, wave drag or the
thrust limit above); where the thrust cannot hold level flight at any Mach of the grid, the
Mach of the greatest thrust margin is returned (the hold law's own limits then apply).
About 32 evaluations of the drag, thrust and fuel flow (a few microseconds).
"""

from dataclasses import dataclass
import math
from typing import Optional

from cruise_planner.physics import layout as L
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.atmosphere import isa_state_deviated
from cruise_planner.physics.atmosphere import STANDARD_GRAVITY_MPS2
from cruise_planner.physics.performance import drag_coefficient_at
from cruise_planner.physics.performance import fuel_flow_at
from cruise_planner.physics.performance import pack_aircraft
from cruise_planner.physics.performance import thrust_available_at
from cruise_planner.physics.settings import PlannerSettings
from numba import njit
import numpy as np

#: The request's unit of the cost index (kg/min) and its range.
COST_INDEX_MIN_KG_PER_MIN = 0.0
COST_INDEX_MAX_KG_PER_MIN = 999.0
#: The margin below MMO that bounds ECON (as the whole-flight schedule's Machs).
MMO_MARGIN = 0.02
#: The lowest Mach ECON considers (far below any jet's maximum-range Mach at a cruise level).
ECON_MACH_MIN = 0.3
#: The coarse grid, the bisections of the thrust limit and the golden-section steps.
GRID_POINTS = 13
LIMIT_ITERATIONS = 20
GOLDEN_ITERATIONS = 18
_GOLDEN = 0.5 * (math.sqrt(5.0) - 1.0)
#: Lowest ground speed (m/s) in the cost's division (a cross wind above the TAS: no progress).
_MIN_GROUND_SPEED_MPS = 1.0


def cost_index_kg_s(cost_index_kg_per_min: float) -> float:
    """Return a cost index in the kernels' kg/s from the request's kg/min."""
    return cost_index_kg_per_min / 60.0


@njit(cache=True, error_model='numpy')
def level_flight_at(mach, mass_kg, altitude_m, pressure_pa, density_kgm3, sound_speed_mps,
                    gravity_mps2, wind_along_mps, wind_cross_mps, p):
    """
    Return (drag_n, fuel_flow_kg_s, ground_speed_mps, thrust_margin_n) of level flight at a Mach.

    Lift = weight, thrust = drag; the thrust margin is the thrust available less the reserve
    (``p[P_THRUST_RESERVE]``) minus the drag (negative: the aircraft cannot hold it).
    """
    airspeed = mach * sound_speed_mps
    q_area = 0.5 * density_kgm3 * airspeed * airspeed * p[L.P_AREA]
    drag = q_area * drag_coefficient_at(mass_kg * gravity_mps2 / q_area, mach, p)
    fuel_flow = fuel_flow_at(drag, mach, altitude_m, p)
    ground_speed = wind_along_mps + math.sqrt(max(0.0, airspeed * airspeed
                                                  - wind_cross_mps * wind_cross_mps))
    margin = (1.0 - p[L.P_THRUST_RESERVE]) * thrust_available_at(
        pressure_pa, density_kgm3, mach, altitude_m, p) - drag
    return drag, fuel_flow, ground_speed, margin


@njit(cache=True, error_model='numpy')
def cruise_cost_at_mach(mach, mass_kg, altitude_m, pressure_pa, density_kgm3, sound_speed_mps,
                        gravity_mps2, wind_along_mps, wind_cross_mps, cost_index_kg_s, p):
    """Return c(M) = (fuel flow + CI) / ground speed (kg per ground metre) at a fixed Mach."""
    _, fuel_flow, ground_speed, _ = level_flight_at(
        mach, mass_kg, altitude_m, pressure_pa, density_kgm3, sound_speed_mps, gravity_mps2,
        wind_along_mps, wind_cross_mps, p)
    return (fuel_flow + cost_index_kg_s) / max(_MIN_GROUND_SPEED_MPS, ground_speed)


@njit(cache=True, error_model='numpy')
def econ_mach_limit_at(mass_kg, altitude_m, pressure_pa, density_kgm3, sound_speed_mps,
                       gravity_mps2, p):
    """
    Return the highest Mach ECON may fly: min(MMO - 0.02, the thrust limit of level flight).

    The thrust limit is found by bisection between grid Machs (see the module docstring);
    where no grid Mach has thrust, the grid Mach of the greatest thrust margin.
    """
    top = p[L.P_MAXIMUM_OPERATING_MACH] - MMO_MARGIN
    step = (top - ECON_MACH_MIN) / (GRID_POINTS - 1)
    highest = -1
    best_margin = -math.inf
    best_index = 0
    for index in range(GRID_POINTS):
        mach = ECON_MACH_MIN + step * index
        margin = level_flight_at(mach, mass_kg, altitude_m, pressure_pa, density_kgm3,
                                 sound_speed_mps, gravity_mps2, 0.0, 0.0, p)[3]
        if margin >= 0.0:
            highest = index
        if margin > best_margin:
            best_margin, best_index = margin, index
    if highest == GRID_POINTS - 1:
        return top
    if highest < 0:
        return ECON_MACH_MIN + step * best_index
    low = ECON_MACH_MIN + step * highest
    high = low + step
    for _ in range(LIMIT_ITERATIONS):
        middle = 0.5 * (low + high)
        margin = level_flight_at(middle, mass_kg, altitude_m, pressure_pa, density_kgm3,
                                 sound_speed_mps, gravity_mps2, 0.0, 0.0, p)[3]
        if margin >= 0.0:
            low = middle
        else:
            high = middle
    return low


@njit(cache=True, error_model='numpy')
def econ_mach_at(mass_kg, altitude_m, pressure_pa, density_kgm3, sound_speed_mps,
                 gravity_mps2, wind_along_mps, wind_cross_mps, cost_index_kg_s, p):
    """
    Return the ECON Mach: the argmin of (fuel flow + CI) / ground speed (module docstring).

    ``cost_index_kg_s`` in kg/s; the wind's components along and across the track (m/s,
    along + with the track, cross + from the left: only its square counts); the air as the
    kernel's ``air_and_rates_at`` gives it; ``p`` a packed parameter vector (its aircraft
    block, MMO and thrust reserve).
    """
    limit = econ_mach_limit_at(mass_kg, altitude_m, pressure_pa, density_kgm3,
                               sound_speed_mps, gravity_mps2, p)
    top = p[L.P_MAXIMUM_OPERATING_MACH] - MMO_MARGIN
    step = (top - ECON_MACH_MIN) / (GRID_POINTS - 1)
    best_cost = math.inf
    best_index = 0
    for index in range(GRID_POINTS):
        mach = ECON_MACH_MIN + step * index
        if mach > limit:
            break
        cost = cruise_cost_at_mach(mach, mass_kg, altitude_m, pressure_pa, density_kgm3,
                                   sound_speed_mps, gravity_mps2, wind_along_mps,
                                   wind_cross_mps, cost_index_kg_s, p)
        if cost < best_cost:
            best_cost, best_index = cost, index
    low = max(ECON_MACH_MIN, ECON_MACH_MIN + step * (best_index - 1))
    high = min(limit, ECON_MACH_MIN + step * (best_index + 1))
    if high <= low:
        return limit
    # Golden-section search on [low, high]: a fixed number of steps.
    inner_low = high - _GOLDEN * (high - low)
    inner_high = low + _GOLDEN * (high - low)
    cost_low = cruise_cost_at_mach(inner_low, mass_kg, altitude_m, pressure_pa, density_kgm3,
                                   sound_speed_mps, gravity_mps2, wind_along_mps,
                                   wind_cross_mps, cost_index_kg_s, p)
    cost_high = cruise_cost_at_mach(inner_high, mass_kg, altitude_m, pressure_pa,
                                    density_kgm3, sound_speed_mps, gravity_mps2,
                                    wind_along_mps, wind_cross_mps, cost_index_kg_s, p)
    for _ in range(GOLDEN_ITERATIONS):
        if cost_low < cost_high:
            high, inner_high, cost_high = inner_high, inner_low, cost_low
            inner_low = high - _GOLDEN * (high - low)
            cost_low = cruise_cost_at_mach(inner_low, mass_kg, altitude_m, pressure_pa,
                                           density_kgm3, sound_speed_mps, gravity_mps2,
                                           wind_along_mps, wind_cross_mps, cost_index_kg_s, p)
        else:
            low, inner_low, cost_low = inner_low, inner_high, cost_high
            inner_high = low + _GOLDEN * (high - low)
            cost_high = cruise_cost_at_mach(inner_high, mass_kg, altitude_m, pressure_pa,
                                            density_kgm3, sound_speed_mps, gravity_mps2,
                                            wind_along_mps, wind_cross_mps, cost_index_kg_s,
                                            p)
    return 0.5 * (low + high)


@njit(cache=True, error_model='numpy')
def cruise_cost_rate_at(mass_kg, altitude_m, pressure_pa, density_kgm3, sound_speed_mps,
                        gravity_mps2, wind_along_mps, wind_cross_mps, cost_index_kg_s, p):
    """
    Return (cost_kg_per_m, fuel_flow_kg_s, mach, ground_speed_mps) of cruise at ECON.

    The arguments of :func:`econ_mach_at`; the cost is (fuel flow + CI) / ground speed at
    the ECON Mach (the vertical search's stage cost per ground metre).
    """
    mach = econ_mach_at(mass_kg, altitude_m, pressure_pa, density_kgm3, sound_speed_mps,
                        gravity_mps2, wind_along_mps, wind_cross_mps, cost_index_kg_s, p)
    _, fuel_flow, ground_speed, _ = level_flight_at(
        mach, mass_kg, altitude_m, pressure_pa, density_kgm3, sound_speed_mps, gravity_mps2,
        wind_along_mps, wind_cross_mps, p)
    cost = (fuel_flow + cost_index_kg_s) / max(_MIN_GROUND_SPEED_MPS, ground_speed)
    return cost, fuel_flow, mach, ground_speed


@dataclass(frozen=True)
class EconPoint:
    """ECON cruise at one condition (:func:`econ_cruise`): its Mach, speeds, fuel and cost."""

    mach: float
    true_airspeed_mps: float
    ground_speed_mps: float
    fuel_flow_kg_s: float
    cost_kg_per_m: float
    mach_limit: float


def aircraft_parameters(aircraft: Aircraft,
                        thrust_reserve_fraction: Optional[float] = None) -> np.ndarray:
    """
    Return a parameter vector with only what ECON reads: the aircraft block and the reserve.

    The reserve defaults to the planner's (``PlannerSettings.thrust_reserve_fraction``).
    """
    p = np.zeros(L.PARAMETER_SIZE)
    pack_aircraft(p, aircraft)
    if thrust_reserve_fraction is None:
        thrust_reserve_fraction = PlannerSettings.thrust_reserve_fraction
    p[L.P_THRUST_RESERVE] = thrust_reserve_fraction
    return p


def econ_cruise(aircraft: Aircraft, mass_kg: float, altitude_m: float,
                cost_index_kg_per_min: float, isa_deviation_k: float = 0.0,
                wind_along_mps: float = 0.0, wind_cross_mps: float = 0.0,
                gravity_mps2: float = STANDARD_GRAVITY_MPS2,
                thrust_reserve_fraction: Optional[float] = None) -> EconPoint:
    """
    Return ECON cruise of an aircraft at a mass, altitude, ISA deviation and wind (no plan).

    The plain-Python way to :func:`cruise_cost_rate_at`: the air is the ISA at the (pressure)
    altitude with the temperature raised by ``isa_deviation_k``; the cost index in kg/min as
    a request gives it; the gravity defaults to the standard 9.80665 m/s^2.
    """
    p = aircraft_parameters(aircraft, thrust_reserve_fraction)
    _, pressure, density, sound_speed = isa_state_deviated(float(altitude_m),
                                                           float(isa_deviation_k))
    args = (float(mass_kg), float(altitude_m), pressure, density, sound_speed,
            float(gravity_mps2), float(wind_along_mps), float(wind_cross_mps))
    cost, fuel_flow, mach, ground_speed = cruise_cost_rate_at(
        *args, cost_index_kg_s(float(cost_index_kg_per_min)), p)
    limit = econ_mach_limit_at(*args[:6], p)
    return EconPoint(mach=mach, true_airspeed_mps=mach * sound_speed,
                     ground_speed_mps=ground_speed, fuel_flow_kg_s=fuel_flow,
                     cost_kg_per_m=cost, mach_limit=limit)
