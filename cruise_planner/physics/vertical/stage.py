# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
A stage of the vertical search: its Mach, its cost at a level, and a step climb's cost (numba).

A stage (an edge of the corridor between two stations) is flown at one level by the corridor
search's own quadrature (``route_search.cost.fly_edge``: the field's wind and temperature at
the level's pressure, interpolated by the kernels the corridor search uses, the lift relieved
by the model's centripetal and Coriolis terms), at the stage's Mach: the request's fixed Mach,
or ECON for the cost index at the stage's start (``physics.econ.econ_mach_at`` at the mass,
air and wind there). Its cost is ``w_fuel`` x fuel + ``w_time`` x time (kg: fuel + CI x time
with w_time = CI in kg/s; ``fuel``: 1, 0; ``time``: 0, 1).

A step climb from level a to level b at a node, as the cruise's level-change law flies it
(``guidance``: the thrust available less the reserve ``P_THRUST_RESERVE``, T), the Mach
held: the climb rate at b is
``ROC = (T - D) V / (m g (1 + V dV/dh / g))`` (the energy equation at constant Mach:
below the tropopause the TAS falls with the temperature); a step is allowed
only where ROC >= 300 ft/min (``MIN_STEP_CLIMB_RATE_MPS``), and its extra fuel over cruising
the same distance level is ``(ff(T) - ff(D)) x (h_b - h_a) / ROC`` (the climb flies the
same airspeed, so it takes no extra time). Both are evaluated at the upper level, where the
rate is least: a conservative estimate of a few tens of kilograms that the flown plan
measures exactly.
"""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics.atmosphere import GAS_CONSTANT_JPKGK
from cruise_planner.physics.atmosphere import geopotential_altitude_m
from cruise_planner.physics.atmosphere import HEAT_CAPACITY_RATIO
from cruise_planner.physics.atmosphere import TROPOPAUSE_GEOPOTENTIAL_M
from cruise_planner.physics.atmosphere import TROPOSPHERE_LAPSE_KPM
from cruise_planner.physics.econ import econ_mach_at
from cruise_planner.physics.gravity import normal_gravity_mps2
from cruise_planner.physics.layout import G_HEIGHT
from cruise_planner.physics.layout import G_PRESSURE
from cruise_planner.physics.performance import drag_coefficient_at
from cruise_planner.physics.performance import fuel_flow_at
from cruise_planner.physics.performance import thrust_available_at
from cruise_planner.physics.route_search.cost import fly_edge
from cruise_planner.physics.route_search.cost import level_air_at as air_at_node
from cruise_planner.physics.route_search.geometry import edge_frame
from cruise_planner.physics.route_search.geometry import latitudes_longitudes
from cruise_planner.physics.route_search.geometry import point_on_edge
from cruise_planner.physics.units import FOOT_M
from numba import njit
import numpy as np

#: The least climb rate a step climb must have (m/s): 300 ft/min.
MIN_STEP_CLIMB_RATE_MPS = 300.0 * FOOT_M / 60.0


@njit(cache=True, error_model='numpy')
def edge_heading(a, b, geometry, u=0.0):
    """Return (latitude, longitude, sin_course, cos_course) at u of the edge a-b (0: start)."""
    tx, ty, tz, angle = edge_frame(a, b, geometry)
    latitude, longitude, sc, cc, _ = point_on_edge(a, tx, ty, tz, angle, u, geometry)
    return latitude, longitude, sc, cc


@njit(cache=True, error_model='numpy')
def edge_eastbound(a, b, geometry):
    """Whether the edge a-b's true track at its middle is within 000-179 deg."""
    tx, ty, tz, angle = edge_frame(a, b, geometry)
    _, _, sc, cc, _ = point_on_edge(a, tx, ty, tz, angle, 0.5, geometry)
    course = math.atan2(sc, cc) % (2.0 * math.pi)
    return course < math.pi


@njit(cache=True, error_model='numpy')
def stage_mach(a, b, time_s, mass_kg, cost_index_kg_s, econ, geometry, p, field, level):
    """Return the stage's Mach: the request's (``p[P_MACH]``), or ECON at the stage's start."""
    if not econ:
        return p[L.P_MACH]
    return econ_mach_at_node(a, b, time_s, mass_kg, cost_index_kg_s, geometry, p, field, level)


@njit(cache=True, error_model='numpy')
def econ_mach_at_node(a, b, time_s, mass_kg, cost_index_kg_s, geometry, p, field, level):
    """
    Return the ECON Mach at the start of the edge a-b (``econ.econ_mach_at``).

    At the mass, in the air of the level there (pressure, the temperature's density and
    speed of sound, normal gravity) and the wind's components along and across the edge.
    """
    latitude, longitude, sc, cc = edge_heading(a, b, geometry)
    wind_e, wind_n, temperature = air_at_node(latitude, longitude, time_s, geometry, p, field,
                                              level)
    pressure = geometry[G_PRESSURE]
    return econ_mach_at(mass_kg, geometry[G_HEIGHT], pressure,
                        pressure / (GAS_CONSTANT_JPKGK * temperature),
                        math.sqrt(HEAT_CAPACITY_RATIO * GAS_CONSTANT_JPKGK * temperature),
                        normal_gravity_mps2(latitude, geometry[G_HEIGHT]),
                        wind_e * sc + wind_n * cc, wind_e * cc - wind_n * sc,
                        cost_index_kg_s, p)


@njit(cache=True, error_model='numpy')
def _drag_and_air(a, b, time_s, mass_kg, mach, geometry, p, field, level, u=0.0):
    """Return (drag_n, airspeed_mps, density_kgpm3, weight_n) of level flight at u of a-b."""
    latitude, longitude, _, _ = edge_heading(a, b, geometry, u)
    _, _, temperature = air_at_node(latitude, longitude, time_s, geometry, p, field, level)
    density = geometry[G_PRESSURE] / (GAS_CONSTANT_JPKGK * temperature)
    airspeed = mach * math.sqrt(HEAT_CAPACITY_RATIO * GAS_CONSTANT_JPKGK * temperature)
    weight = mass_kg * normal_gravity_mps2(latitude, geometry[G_HEIGHT])
    q_area = 0.5 * density * airspeed * airspeed * p[L.P_AREA]
    drag = q_area * drag_coefficient_at(weight / q_area, mach, p)
    return drag, airspeed, density, weight


@njit(cache=True, error_model='numpy')
def level_flight_margin_n(a, b, time_s, mass_kg, mach, geometry, p, field, level, u=0.0):
    """
    Return the thrust margin (N) of level flight at u of a-b (0: start): available less drag.

    The thrust available less the guidance's reserve (``p[P_THRUST_RESERVE]``), as the
    cruise hold law can use it; negative: the level cannot be held at this mass and Mach.
    """
    drag, _, density, _ = _drag_and_air(a, b, time_s, mass_kg, mach, geometry, p, field,
                                        level, u)
    available = thrust_available_at(geometry[G_PRESSURE], density, mach, geometry[G_HEIGHT], p)
    return (1.0 - p[L.P_THRUST_RESERVE]) * available - drag


@njit(cache=True, error_model='numpy')
def stage_cost(a, b, time_s, mass_kg, sub_intervals, w_fuel, w_time, cost_index_kg_s, econ,
               geometry, p, field, level, y):
    """
    Return (cost, duration_s, fuel_kg, mach) of flying the edge a-b at a level; inf if not.

    ``p`` is a work copy of the plan's parameters: its ``P_MACH`` is set to the stage's Mach.
    """
    mach = stage_mach(a, b, time_s, mass_kg, cost_index_kg_s, econ, geometry, p, field, level)
    # A fixed Mach at both ends: the air (a warmer stretch lowers the thrust) changes along
    # the stage. ECON is bounded by the thrust where it is evaluated, and the kernel's ECON
    # is evaluated all along (``econ``): its limit follows the air.
    if not econ and min(
            level_flight_margin_n(a, b, time_s, mass_kg, mach, geometry, p, field, level),
            level_flight_margin_n(a, b, time_s, mass_kg, mach, geometry, p, field, level,
                                  1.0)) < 0.0:
        return math.inf, math.inf, math.inf, mach
    p[L.P_MACH] = mach
    dt, df = fly_edge(a, b, time_s, mass_kg, sub_intervals, True, geometry, p, field, level, y)
    return w_fuel * df + w_time * dt, dt, df, mach


@njit(cache=True, error_model='numpy')
def step_climb(a, b, time_s, mass_kg, lower, upper, cost_index_kg_s, econ, geometries, p,
               field, levels):
    """
    Return (climb_rate_mps, extra_fuel_kg) of a step from level ``lower`` to ``upper`` at a.

    At the upper level (its geometry and field table), the stage a-b's Mach there; the climb
    rate is 0 where the thrust (less the reserve) cannot exceed the drag.
    """
    geometry = geometries[upper]
    level = levels[upper]
    mach = stage_mach(a, b, time_s, mass_kg, cost_index_kg_s, econ, geometry, p, field, level)
    drag, airspeed, density, weight = _drag_and_air(a, b, time_s, mass_kg, mach, geometry, p,
                                                    field, level)
    height = geometry[G_HEIGHT]
    pressure = geometry[G_PRESSURE]
    # The cruise's level-change law (``guidance``): the thrust available less the reserve.
    available = thrust_available_at(pressure, density, mach, height, p)
    thrust = (1.0 - p[L.P_THRUST_RESERVE]) * available
    # The energy equation at constant Mach: in the troposphere the TAS falls as the air
    # cools, (V / g) dV/dh = V^2 dT/dh / (2 g T), and that kinetic energy helps the climb.
    lapse = TROPOSPHERE_LAPSE_KPM if geopotential_altitude_m(height) < (
        TROPOPAUSE_GEOPOTENTIAL_M) else 0.0
    temperature = airspeed * airspeed / (mach * mach * HEAT_CAPACITY_RATIO * GAS_CONSTANT_JPKGK)
    share = 1.0 + airspeed * airspeed * lapse / (2.0 * weight / mass_kg * temperature)
    rate = (thrust - drag) * airspeed / (weight * share)
    if rate <= 0.0:
        return 0.0, math.inf
    rise = height - geometries[lower][G_HEIGHT]
    extra = (fuel_flow_at(thrust, mach, height, p) - fuel_flow_at(drag, mach, height, p)) * (
        rise / rate)
    return rate, max(0.0, extra)


def node_positions_deg(nodes: np.ndarray, geometry: np.ndarray) -> np.ndarray:
    """Return (..., 2) latitude and longitude (deg) of position vectors (..., 3)."""
    latitude, longitude = latitudes_longitudes(nodes, geometry)
    out = np.stack([np.degrees(latitude), np.degrees(
        (longitude + math.pi) % (2 * math.pi) - math.pi)], axis=-1)
    return out.reshape(nodes.shape[:-1] + (2,))
