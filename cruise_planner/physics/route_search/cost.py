# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The cost of a stage through the air: the time and fuel of flying an edge or a track (numba).

The air is the equations of motion's own: the wind and temperature of the field interpolated
by ``weather.weather_at`` at the cruise level's pressure and at the time the aircraft gets
there, and the true airspeed is the Mach times the speed of sound of that temperature (the
ISA's plus the deviation where the field has none). Along a track the aircraft crabs into
the cross wind: ground speed = w_along + sqrt(TAS^2 - w_cross^2), and the time is the integral
of ds / ground speed (two-point Gauss per sub-interval, sub-intervals no longer than half the
field's cell), ds measured at the cruise height as the kinematics of the model do.

``time`` and ``fuel``: at a constant Mach and pressure level the dynamic pressure
0.7 p M^2 and so the drag, the thrust and the fuel flow do not depend on the temperature or
the wind, only on the mass and the lift, and the lift is the weight less the model's
centripetal and Coriolis (Eotvos) relief. Fuel is then nearly a fixed function of the time and
the two objectives give nearly the same track; ``fuel`` differs by the lift: normal gravity
grows by 0.5 % from the equator to the poles (a fuel track leans toward the equator) and, on
the rotating models, an eastward ground speed relieves the lift by 2 Omega V_east cos(lat)
(it favours fast eastbound legs and low latitudes). These are tenths of a percent of the
lift: the fuel track lies a few kilometres from the time track and saves grams to kilograms
(docs/design-notes.md).
"""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics.atmosphere import GAS_CONSTANT_JPKGK
from cruise_planner.physics.atmosphere import HEAT_CAPACITY_RATIO
from cruise_planner.physics.dynamics import model_accelerations
from cruise_planner.physics.field_interpolation import level_weather_at
from cruise_planner.physics.performance import drag_coefficient_at
from cruise_planner.physics.performance import fuel_flow_at
from cruise_planner.physics.route_search.geometry import edge_frame
from cruise_planner.physics.route_search.geometry import G_HEIGHT
from cruise_planner.physics.route_search.geometry import G_ISA_TEMPERATURE
from cruise_planner.physics.route_search.geometry import G_PRESSURE
from cruise_planner.physics.route_search.geometry import node
from cruise_planner.physics.route_search.geometry import point_on_edge
from numba import njit
import numpy as np

#: Points of the two-point Gauss rule on [0, 1].
_GAUSS_LOW = 0.5 - 0.5 / math.sqrt(3.0)
_GAUSS_HIGH = 0.5 + 0.5 / math.sqrt(3.0)
#: Lowest ground speed an edge may have, m/s (slower: the edge is not flyable).
_MIN_GROUND_SPEED_MPS = 1.0


def field_cell_m(params: np.ndarray, field: np.ndarray, radius_m: float) -> float:
    """Return the field's smaller cell side (m, at the equator); inf without a field."""
    if params[L.P_WEATHER] == 0.0:
        return math.inf
    offset = int(params[L.P_WEATHER_LATITUDE_OFFSET])
    count = int(params[L.P_WEATHER_LATITUDE_COUNT])
    lat_step = float(np.min(np.diff(field[offset:offset + count])))
    return radius_m * min(lat_step, params[L.P_WEATHER_LONGITUDE_STEP])


def edge_parts(stage_m: float, cell_m: float, cells_per_part: float) -> int:
    """Return the sub-intervals of an edge: one per ``cells_per_part`` cells of the field."""
    if not math.isfinite(cell_m):
        return 1
    return max(1, math.ceil(stage_m / (cells_per_part * cell_m) - 1e-9))


@njit(cache=True, error_model='numpy')
def level_air_at(latitude, longitude, time_s, geometry, p, field, level):
    """
    Return (wind_east_mps, wind_north_mps, temperature_k) at a point of the cruise level.

    ``level``: the field at the cruise pressure (``weather.level_table``), so the values are
    ``weather.weather_at``'s there.
    """
    if p[L.P_WEATHER] == 0.0:
        return p[L.P_WIND_EAST], p[L.P_WIND_NORTH], geometry[G_ISA_TEMPERATURE]
    wind_e, wind_n, temperature, _ = level_weather_at(
        latitude, longitude, time_s + p[L.P_WEATHER_TIME_SHIFT], p, field, level)
    if math.isnan(temperature):
        temperature = geometry[G_ISA_TEMPERATURE]
    return wind_e, wind_n, temperature


@njit(cache=True, error_model='numpy')
def _fuel_flow(latitude, longitude, sin_course, cos_course, ground_speed, airspeed,
               temperature, mass, geometry, p, y):
    """
    Return the fuel flow (kg/s) of steady level cruise at a point.

    The lift balances the weight less the Earth model's own vertical terms at this ground
    velocity (``dynamics.model_accelerations``: normal gravity, curvature, Coriolis); the
    thrust is the drag at that lift, plus the model's along-track gravity component.
    """
    y[L.SPEED] = ground_speed
    y[L.GAMMA] = 0.0
    y[L.COURSE] = math.atan2(sin_course, cos_course)
    y[L.LATITUDE] = latitude
    y[L.LONGITUDE] = longitude
    y[L.ALTITUDE] = geometry[G_HEIGHT]
    y[L.MASS] = mass
    a_t, a_n, a_l = model_accelerations(y, p)
    lift_per_mass = math.sqrt(a_n * a_n + a_l * a_l)
    density = geometry[G_PRESSURE] / (GAS_CONSTANT_JPKGK * temperature)
    q_area = 0.5 * density * airspeed * airspeed * p[L.P_AREA]
    mach = p[L.P_MACH]
    lift_coefficient = mass * lift_per_mass / q_area
    thrust = q_area * drag_coefficient_at(lift_coefficient, mach, p) - mass * a_t
    return fuel_flow_at(thrust, mach, geometry[G_HEIGHT], p)


@njit(cache=True, error_model='numpy')
def fly_edge(a, b, start_time_s, start_mass_kg, sub_intervals, with_fuel, geometry, p, field,
             level, y):
    """
    Return (duration_s, fuel_kg) of flying the edge a-b from a time and mass; inf if not flyable.

    ``sub_intervals`` equal parts of the edge, two Gauss points each; the air is taken at the
    time the aircraft reaches each point (the time flown so far within the edge).
    """
    duration = 0.0
    fuel = 0.0
    mach = p[L.P_MACH]
    tx, ty, tz, angle = edge_frame(a, b, geometry)
    for part in range(sub_intervals):
        for g in range(2):
            u = (part + (_GAUSS_LOW if g == 0 else _GAUSS_HIGH)) / sub_intervals
            latitude, longitude, sc, cc, ds_du = point_on_edge(a, tx, ty, tz, angle, u,
                                                               geometry)
            wind_e, wind_n, temperature = level_air_at(
                latitude, longitude, start_time_s + duration, geometry, p, field, level)
            airspeed = mach * math.sqrt(HEAT_CAPACITY_RATIO * GAS_CONSTANT_JPKGK * temperature)
            along = wind_e * sc + wind_n * cc
            across = wind_e * cc - wind_n * sc
            square = airspeed * airspeed - across * across
            if square <= 0.0:
                return math.inf, math.inf
            ground_speed = along + math.sqrt(square)
            if ground_speed < _MIN_GROUND_SPEED_MPS:
                return math.inf, math.inf
            dt = 0.5 * ds_du / (ground_speed * sub_intervals)
            if with_fuel:
                fuel += dt * _fuel_flow(latitude, longitude, sc, cc, ground_speed, airspeed,
                                        temperature, start_mass_kg - fuel, geometry, p, y)
            duration += dt
    return duration, fuel


@njit(cache=True, error_model='numpy')
def track_cost(bases, directions, scales, offsets, sub_intervals, with_fuel, start_mass_kg,
               geometry, p, field, level, times, masses):
    """
    Fly a track of one offset per station; return (time_s, fuel_kg) (inf if not flyable).

    Fills ``times`` and ``masses`` with the time since departure and the mass at each
    station.
    """
    stations = offsets.size
    a = np.empty(3)
    b = np.empty(3)
    y = np.zeros(L.STATE_SIZE)
    times[0] = 0.0
    masses[0] = start_mass_kg
    node(bases, directions, scales, 0, offsets[0], geometry, a)
    for k in range(stations - 1):
        node(bases, directions, scales, k + 1, offsets[k + 1], geometry, b)
        dt, df = fly_edge(a, b, times[k], masses[k], sub_intervals, with_fuel, geometry, p,
                          field, level, y)
        times[k + 1] = times[k] + dt
        masses[k + 1] = masses[k] - df
        a[:] = b
    return times[stations - 1], start_mass_kg - masses[stations - 1]


@njit(cache=True, error_model='numpy')
def edge_objective(bases, directions, scales, k, offset_a, offset_b, time_s, mass_kg,
                   sub_intervals, with_fuel, geometry, p, field, level, a, b, y):
    """Return the objective of edge k (stations k, k + 1) at two offsets, a time and a mass."""
    node(bases, directions, scales, k, offset_a, geometry, a)
    node(bases, directions, scales, k + 1, offset_b, geometry, b)
    dt, df = fly_edge(a, b, time_s, mass_kg, sub_intervals, with_fuel, geometry, p, field,
                      level, y)
    return df if with_fuel else dt
