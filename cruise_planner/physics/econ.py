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
at every evaluation of the equations of motion): a fixed number of evaluations of c(M)
(17, each a drag coefficient and a fuel flow, and one thrust available) and no branch on
the data that could make the result jump, so that the Mach reference is a smooth enough
function of the state for the integrators:

1. c(M) on a grid of ``GRID_POINTS`` Machs evenly over [ECON_MACH_MIN, MMO - 0.02], and the
   thrust margin (thrust available less the reserve, minus the drag) at its top;
2. where the top lacks thrust, the margin on the grid and the thrust limit by
   ``LIMIT_ITERATIONS`` steps of regula falsi (Illinois) between the highest grid Mach with
   thrust and the next: a continuous function of the state, to ~1e-7 Mach; the grid Machs
   above it are out;
3. a parabola through the best grid Mach left and its neighbours (the upper one at most the
   limit), then ``REFINEMENTS`` parabolas on three Machs spaced ``REFINEMENT_RATIO`` times
   the spacing before (1/8, 1/64, 1/512 of the grid's) about the vertex before (shifted to
   stay within the bounds); each vertex is clipped to [ECON_MACH_MIN, limit], so at a bound
   the result is the bound. Where the best grid point changes from one to the next, the
   first vertex moves by up to ~0.01, the last by ~1e-6: a refinement's error shrinks with
   the square of its spacing. Measured against a 20,001-point scan of c(M) (a320, a359,
   b747, b77w at 9 and 11 km, the whole mass range): within 1.5e-5 Mach, and a sweep over
   the mass in 20,000 steps moves it by at most 2e-5 per step where level flight holds.

c(M) is smooth and unimodal on the range for the models here (induced drag below, wave drag
or the thrust limit above); where the thrust cannot hold level flight at any Mach of the
grid, the Mach of the greatest thrust margin on the grid is returned (the hold law's own
limits then apply; such a level is infeasible, and not continuous in the state).
"""

from dataclasses import dataclass
import math
from typing import Optional

from cruise_planner.physics import layout as L
from cruise_planner.physics.air import air_at
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.atmosphere import isa_state_deviated
from cruise_planner.physics.atmosphere import STANDARD_GRAVITY_MPS2
from cruise_planner.physics.dynamics import model_accelerations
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
#: The coarse grid, the regula-falsi steps of the thrust limit and the parabolic refinements.
GRID_POINTS = 7
LIMIT_ITERATIONS = 8
REFINEMENTS = 3
#: The spacing of each refinement's three Machs relative to the one before (the grid's first).
REFINEMENT_RATIO = 0.125
#: Lowest ground speed (m/s) in the cost's division (a cross wind above the TAS: no progress).
_MIN_GROUND_SPEED_MPS = 1.0


def cost_index_kg_s(cost_index_kg_per_min: float) -> float:
    """Return a cost index in the kernels' kg/s from the request's kg/min."""
    return cost_index_kg_per_min / 60.0


@njit(cache=True, error_model='numpy', inline='always')
def _level_drag_n(mach, mass_kg, density_kgm3, sound_speed_mps, gravity_mps2, p):
    # The drag (N) of level flight at a Mach: lift = weight.
    airspeed = mach * sound_speed_mps
    q_area = 0.5 * density_kgm3 * airspeed * airspeed * p[L.P_AREA]
    return q_area * drag_coefficient_at(mass_kg * gravity_mps2 / q_area, mach, p)


@njit(cache=True, error_model='numpy', inline='always')
def _ground_speed_mps(mach, sound_speed_mps, wind_along_mps, wind_cross_mps):
    # The wind triangle's ground speed at a Mach (a cross wind above the TAS: none).
    airspeed = mach * sound_speed_mps
    return wind_along_mps + math.sqrt(max(0.0, airspeed * airspeed
                                          - wind_cross_mps * wind_cross_mps))


@njit(cache=True, error_model='numpy', inline='always')
def _margin_n(drag_n, mach, altitude_m, pressure_pa, density_kgm3, p):
    # The thrust available less the reserve, minus the drag (N).
    return (1.0 - p[L.P_THRUST_RESERVE]) * thrust_available_at(
        pressure_pa, density_kgm3, mach, altitude_m, p) - drag_n


@njit(cache=True, error_model='numpy', inline='always')
def _cost_of_drag(drag_n, mach, altitude_m, sound_speed_mps, wind_along_mps, wind_cross_mps,
                  cost_index_kg_s, p):
    # c(M) (kg per ground metre) of level flight at a Mach whose drag is known.
    ground_speed = _ground_speed_mps(mach, sound_speed_mps, wind_along_mps, wind_cross_mps)
    return (fuel_flow_at(drag_n, mach, altitude_m, p) + cost_index_kg_s) / max(
        _MIN_GROUND_SPEED_MPS, ground_speed)


@njit(cache=True, error_model='numpy')
def level_flight_at(mach, mass_kg, altitude_m, pressure_pa, density_kgm3, sound_speed_mps,
                    gravity_mps2, wind_along_mps, wind_cross_mps, p):
    """
    Return (drag_n, fuel_flow_kg_s, ground_speed_mps, thrust_margin_n) of level flight at a Mach.

    Lift = weight, thrust = drag; the thrust margin is the thrust available less the reserve
    (``p[P_THRUST_RESERVE]``) minus the drag (negative: the aircraft cannot hold it).
    """
    drag = _level_drag_n(mach, mass_kg, density_kgm3, sound_speed_mps, gravity_mps2, p)
    return (drag, fuel_flow_at(drag, mach, altitude_m, p),
            _ground_speed_mps(mach, sound_speed_mps, wind_along_mps, wind_cross_mps),
            _margin_n(drag, mach, altitude_m, pressure_pa, density_kgm3, p))


@njit(cache=True, error_model='numpy')
def cruise_cost_at_mach(mach, mass_kg, altitude_m, pressure_pa, density_kgm3, sound_speed_mps,
                        gravity_mps2, wind_along_mps, wind_cross_mps, cost_index_kg_s, p):
    """Return c(M) = (fuel flow + CI) / ground speed (kg per ground metre) at a fixed Mach."""
    drag = _level_drag_n(mach, mass_kg, density_kgm3, sound_speed_mps, gravity_mps2, p)
    return _cost_of_drag(drag, mach, altitude_m, sound_speed_mps, wind_along_mps,
                         wind_cross_mps, cost_index_kg_s, p)


@njit(cache=True, error_model='numpy', inline='always')
def _grid_step(p):
    # The coarse grid's spacing over [ECON_MACH_MIN, MMO - 0.02].
    return (p[L.P_MAXIMUM_OPERATING_MACH] - MMO_MARGIN - ECON_MACH_MIN) / (GRID_POINTS - 1)


@njit(cache=True, error_model='numpy', inline='always')
def _thrust_limit(highest, best_margin_index, mass_kg, altitude_m, pressure_pa, density_kgm3,
                  sound_speed_mps, gravity_mps2, p):
    # The limit of econ_mach_limit_at from the grid's highest Mach with thrust (-1: none)
    # and the grid's Mach of the greatest margin.
    step = _grid_step(p)
    if highest == GRID_POINTS - 1:
        return ECON_MACH_MIN + step * highest
    if highest < 0:
        return ECON_MACH_MIN + step * best_margin_index
    low = ECON_MACH_MIN + step * highest
    high = low + step
    margin_low = _margin_n(_level_drag_n(low, mass_kg, density_kgm3, sound_speed_mps,
                                         gravity_mps2, p), low, altitude_m, pressure_pa,
                           density_kgm3, p)
    margin_high = _margin_n(_level_drag_n(high, mass_kg, density_kgm3, sound_speed_mps,
                                          gravity_mps2, p), high, altitude_m, pressure_pa,
                            density_kgm3, p)
    side = 0
    for _ in range(LIMIT_ITERATIONS):
        # Illinois: regula falsi that halves the weight of an end kept twice.
        middle = (low * margin_high - high * margin_low) / (margin_high - margin_low)
        margin = _margin_n(_level_drag_n(middle, mass_kg, density_kgm3, sound_speed_mps,
                                         gravity_mps2, p), middle, altitude_m, pressure_pa,
                           density_kgm3, p)
        if margin >= 0.0:
            low, margin_low = middle, margin
            if side == 1:
                margin_high *= 0.5
            side = 1
        else:
            high, margin_high = middle, margin
            if side == -1:
                margin_low *= 0.5
            side = -1
    return low


@njit(cache=True, error_model='numpy')
def econ_mach_limit_at(mass_kg, altitude_m, pressure_pa, density_kgm3, sound_speed_mps,
                       gravity_mps2, p):
    """
    Return the highest Mach ECON may fly: min(MMO - 0.02, the thrust limit of level flight).

    The thrust limit is found by regula falsi between grid Machs (see the module docstring);
    where no grid Mach has thrust, the grid Mach of the greatest thrust margin.
    """
    step = _grid_step(p)
    highest, best_index, best_margin = -1, 0, -math.inf
    for index in range(GRID_POINTS):
        mach = ECON_MACH_MIN + step * index
        margin = _margin_n(_level_drag_n(mach, mass_kg, density_kgm3, sound_speed_mps,
                                         gravity_mps2, p), mach, altitude_m, pressure_pa,
                           density_kgm3, p)
        if margin >= 0.0:
            highest = index
        if margin > best_margin:
            best_margin, best_index = margin, index
    return _thrust_limit(highest, best_index, mass_kg, altitude_m, pressure_pa, density_kgm3,
                         sound_speed_mps, gravity_mps2, p)


@njit(cache=True, error_model='numpy', inline='always')
def _parabola_vertex(x0, f0, x1, f1, x2, f2, low, high):
    # The vertex of the parabola through three points (x0 < x1 < x2), clipped to [low, high];
    # where the three are not convex, the best of them.
    d0, d2 = (f0 - f1) / (x0 - x1), (f2 - f1) / (x2 - x1)
    curvature = (d2 - d0) / (x2 - x0)
    if curvature > 0.0:
        # d0 is the slope at (x0 + x1) / 2, 2 curvature the second derivative.
        vertex = 0.5 * (x0 + x1) - d0 / (2.0 * curvature)
    elif f0 <= f1 and f0 <= f2:
        vertex = x0
    elif f2 <= f1:
        vertex = x2
    else:
        vertex = x1
    return min(high, max(low, vertex))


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
    step = _grid_step(p)
    costs = np.empty(GRID_POINTS)
    for index in range(GRID_POINTS):
        mach = ECON_MACH_MIN + step * index
        drag = _level_drag_n(mach, mass_kg, density_kgm3, sound_speed_mps, gravity_mps2, p)
        costs[index] = _cost_of_drag(drag, mach, altitude_m, sound_speed_mps, wind_along_mps,
                                     wind_cross_mps, cost_index_kg_s, p)
    # The thrust at the top of the grid (MMO - 0.02) first: where it holds level flight
    # there, that is the limit (the common case: no thrust evaluated on the grid).
    top = ECON_MACH_MIN + step * (GRID_POINTS - 1)
    top_drag = _level_drag_n(top, mass_kg, density_kgm3, sound_speed_mps, gravity_mps2, p)
    if _margin_n(top_drag, top, altitude_m, pressure_pa, density_kgm3, p) >= 0.0:
        limit = top
    else:
        limit = econ_mach_limit_at(mass_kg, altitude_m, pressure_pa, density_kgm3,
                                   sound_speed_mps, gravity_mps2, p)
        if _margin_n(_level_drag_n(limit, mass_kg, density_kgm3, sound_speed_mps,
                                   gravity_mps2, p), limit, altitude_m, pressure_pa,
                     density_kgm3, p) < 0.0:
            return limit            # no grid Mach holds level flight: the best margin's
    best = 0
    for index in range(GRID_POINTS):
        if ECON_MACH_MIN + step * index <= limit and costs[index] < costs[best]:
            best = index
    # The first parabola: the best grid Mach and its neighbours (the limit above it if nearer).
    centre = min(max(best, 1), GRID_POINTS - 2)
    x0, x1 = ECON_MACH_MIN + step * (centre - 1), ECON_MACH_MIN + step * centre
    f0, f1 = costs[centre - 1], costs[centre]
    x2 = min(limit, ECON_MACH_MIN + step * (centre + 1))
    if x2 <= x1:
        return limit
    f2 = cruise_cost_at_mach(x2, mass_kg, altitude_m, pressure_pa, density_kgm3,
                             sound_speed_mps, gravity_mps2, wind_along_mps, wind_cross_mps,
                             cost_index_kg_s, p)
    vertex = _parabola_vertex(x0, f0, x1, f1, x2, f2, ECON_MACH_MIN, limit)
    spacing = step
    for _ in range(REFINEMENTS):
        spacing *= REFINEMENT_RATIO
        # Three Machs about the vertex, shifted to stay within [ECON_MACH_MIN, limit].
        middle = min(limit - spacing, max(ECON_MACH_MIN + spacing, vertex))
        f0 = cruise_cost_at_mach(middle - spacing, mass_kg, altitude_m, pressure_pa,
                                 density_kgm3, sound_speed_mps, gravity_mps2, wind_along_mps,
                                 wind_cross_mps, cost_index_kg_s, p)
        f1 = cruise_cost_at_mach(middle, mass_kg, altitude_m, pressure_pa, density_kgm3,
                                 sound_speed_mps, gravity_mps2, wind_along_mps,
                                 wind_cross_mps, cost_index_kg_s, p)
        f2 = cruise_cost_at_mach(middle + spacing, mass_kg, altitude_m, pressure_pa,
                                 density_kgm3, sound_speed_mps, gravity_mps2, wind_along_mps,
                                 wind_cross_mps, cost_index_kg_s, p)
        vertex = _parabola_vertex(middle - spacing, f0, middle, f1, middle + spacing, f2,
                                  ECON_MACH_MIN, limit)
    return vertex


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


@njit(cache=True, error_model='numpy')
def econ_mach_of_state(y, p, tables):
    """
    Return the ECON Mach the cruise hold law asks for at a state (``p[P_COST_INDEX]``).

    The air of ``air_at``, the wind along and across the state's course and the weight of
    the model's own accelerations (its gravity, curvature and Coriolis terms), as the
    guidance gives them to :func:`econ_mach_at`.
    """
    _, pressure, density, sound_speed, wind_e, wind_n = air_at(y, p, tables)
    cc, sc = math.cos(y[L.COURSE]), math.sin(y[L.COURSE])
    _, grav_n, _ = model_accelerations(y, p)
    return econ_mach_at(y[L.MASS], y[L.ALTITUDE], pressure, density, sound_speed,
                        max(0.0, -grav_n), wind_e * sc + wind_n * cc, wind_e * cc - wind_n * sc,
                        p[L.P_COST_INDEX], p)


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
