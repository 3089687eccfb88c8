# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The wind-optimal track at a fixed level and Mach: a global search, then a refinement (numba).

:func:`optimal_track` takes the kernel's arrays of one plan (``planner.kernel_parameters``:
the Earth model, the aircraft, the cruise level and Mach, the weather field in
``tables[FIELD]``), the route's ends and the start mass, and returns the track that minimises
the flight time (``time``) or the fuel burned (``fuel``), with the time and fuel it predicts
along it and along the great circle (the reference path) in the same air.

The air is the equations of motion's own: the wind and temperature of the field interpolated
by ``weather.weather_at`` at the cruise level's pressure and at the time the aircraft gets
there, and the true airspeed is the Mach times the speed of sound of that temperature (the
ISA's plus the deviation where the field has none). Along a track the aircraft crabs into
the cross wind: ground speed = w_along + sqrt(TAS^2 - w_cross^2), and the time is the integral
of ds / ground speed (two-point Gauss per sub-interval, sub-intervals no longer than half the
field's cell), ds measured at the cruise height as the kinematics of the model do.

Geometry (from ``p[P_MODEL]``): the reference is the geodesic of the model's ellipsoid
(``rotating_ellipsoid``, WGS-84) or the great circle of its sphere (the sphere models; both
from geographiclib, the sphere as an ellipsoid of flattening 0); a track is the chain of
n-vector great-circle arcs between its nodes (on the sphere exactly the great-circle legs a
route flies; on the ellipsoid within metres of the geodesic legs). ``flat`` is Zermelo's
plane: x east and y north in the origin's equirectangular map of the field, lat = lat0 +
y / (R + h), lon = lon0 + x / ((R + h) cos lat0), tracks straight between nodes.

Method (global within the corridor, then continuous):

1. The corridor: stations evenly spaced along the reference (at most ``search_stage_m``
   apart) and at each of them ``lateral_nodes`` nodes evenly spaced across it (offset + right
   of the direction of travel), at most ``corridor_fraction`` of the route's length either
   side of the reference (between ``min_half_width_m`` and ``max_half_width_m``) and inside
   the lens that ``max_track_angle_deg`` leaves from both ends. For a 6,000 km route: 1,200
   km either side, 41 nodes 60 km apart at 25 stations 250 km apart (about 1,000 nodes, 8,000
   edges of at most 45 deg off the reference); for Zagreb-London (1,337 km), 267 km either
   side, 41 nodes 13 km apart at 7 stations.
2. Dynamic programming over that graph, stage by stage: forward, every node keeps the best
   objective over all edges into it; backward over the same edges, the best objective from
   it to the destination. The cost of a track is the sum of its edges' costs and each edge
   depends only on its two nodes and the time (and mass) at its start, so Bellman's
   principle holds and the search is exhaustive: it finds the best of *all* tracks through
   the grid, whatever the field, with no starting guess to be trapped by. (It needs two
   properties of the air, both true here: arriving earlier never makes one arrive later --
   the field changes over hours, an edge takes minutes -- and burning less fuel so far never
   costs more in all -- the extra fuel a heavier aircraft burns later is a small fraction of
   the mass difference.)
3. Candidates: forward plus backward is the best objective of a track through each node; at
   every station its local minima across the corridor are the best tracks of the distinct
   ways through the field (north or south of a vortex, in or out of a jet). The ``candidates``
   best distinct ones within ``candidate_margin`` of the best go on: the grid's coarse
   quadrature may rank two ways that differ by less than its error in the wrong order, so the
   choice among them is made after the refinement, at full accuracy.
4. Refinement: the node offsets become continuous, the stations twice as dense (125 km
   apart), and Newton's method on the total objective moves each candidate to
   the optimum between grid points (the Hessian is tridiagonal: an edge couples two
   neighbours; nodes pressed against the corridor's edge are held there). Every step is a
   descent step (backtracking), so a refined track is never worse than its grid track; the
   best refined candidate is the track. The stationarity conditions of this discrete problem
   are the discrete form of Zermelo's navigation law (the heading turns with the wind's cross
   gradient along the track), which is what the closed-form test checks.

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

from dataclasses import dataclass
import math
from typing import Callable, Optional

from cruise_planner.physics import layout as L
from cruise_planner.physics.atmosphere import GAS_CONSTANT_JPKGK
from cruise_planner.physics.atmosphere import HEAT_CAPACITY_RATIO
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.dynamics import model_accelerations
from cruise_planner.physics.errors import Canceled
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.field_interpolation import covers
from cruise_planner.physics.field_interpolation import level_table
from cruise_planner.physics.field_interpolation import level_weather_at
from cruise_planner.physics.performance import drag_coefficient_at
from cruise_planner.physics.performance import fuel_flow_at
from geographiclib.geodesic import Geodesic
from numba import njit
import numpy as np

#: The route objectives: the great circle (no search), least time, least fuel.
GREAT_CIRCLE = 'great_circle'
OBJECTIVES = (GREAT_CIRCLE, 'time', 'fuel')
_TIME = 0
_FUEL = 1

# Geometry vector of the kernels.
_G_CURVED = 0          # 1.0: n-vector arcs on the ellipsoid (sphere: flattening 0); 0.0: plane
_G_SEMI_MAJOR = 1      # m
_G_FLATTENING = 2
_G_HEIGHT = 3          # m, cruise altitude
_G_PRESSURE = 4        # Pa, ISA pressure of the cruise altitude (the field's level)
_G_ISA_TEMPERATURE = 5  # K, ISA temperature there plus the request's deviation
_G_MAP_LATITUDE = 6    # rad, plane only: the map's origin
_G_MAP_LONGITUDE = 7
_G_MAP_RADIUS = 8      # m, plane only: R + h
_G_SIZE = 9

#: Points of the two-point Gauss rule on [0, 1].
_GAUSS_LOW = 0.5 - 0.5 / math.sqrt(3.0)
_GAUSS_HIGH = 0.5 + 0.5 / math.sqrt(3.0)
#: Lowest ground speed an edge may have, m/s (slower: the edge is not flyable).
_MIN_GROUND_SPEED_MPS = 1.0
#: Step of the gradient's central differences, m.
_GRADIENT_STEP_M = 10.0


@dataclass(frozen=True)
class SearchSettings:
    """
    The corridor and the grid of the search (design constants; see the module docstring).

    The corridor's half-width is ``corridor_fraction`` of the route's length, bounded by
    ``min_half_width_m`` and ``max_half_width_m``; ``lateral_nodes`` (odd) span it; the search
    stations are at most ``search_stage_m`` apart (at least ``min_stages`` stages, at most
    half of ``max_waypoints`` + 1), the track's are them and their middles; no edge of the
    search is more than ``max_track_angle_deg`` off the reference.
    """

    corridor_fraction: float = 0.2
    min_half_width_m: float = 100000.0
    max_half_width_m: float = 1500000.0
    lateral_nodes: int = 41
    search_stage_m: float = 250000.0
    min_stages: int = 6
    #: At most this many waypoints (the track's stations between the ends).
    max_waypoints: int = 99
    max_track_angle_deg: float = 45.0
    max_newton_iterations: int = 20
    #: The search's distinct best tracks refined (see _candidates), within this fraction of
    #: the best one's objective.
    candidates: int = 3
    candidate_margin: float = 0.01
    #: Newton stops when a step gains less than this fraction of the objective, or when the
    #: step that would gain is shorter than step_tolerance_m (m) at every node.
    gain_tolerance: float = 1e-7
    step_tolerance_m: float = 1.0


@dataclass(frozen=True)
class OptimalTrack:
    """
    A track from the origin to the destination and what it is predicted to cost.

    ``latitude_deg`` / ``longitude_deg``: its nodes, origin and destination included (the
    waypoints are the ones in between); ``offset_m``: each node's lateral offset from the
    reference (+ right of the direction of travel), at ``station_m`` along it. ``time_s``
    and ``fuel_kg`` are predicted along the track, ``great_circle_time_s`` and
    ``great_circle_fuel_kg`` along the reference (the great circle, or the ellipsoid's
    geodesic), in the same air and with the same quadrature. ``half_width_m`` is the
    corridor's; ``iterations`` the refinement's Newton steps.
    """

    objective: str
    latitude_deg: np.ndarray
    longitude_deg: np.ndarray
    offset_m: np.ndarray
    station_m: np.ndarray
    time_s: float
    fuel_kg: float
    great_circle_time_s: float
    great_circle_fuel_kg: float
    half_width_m: float
    search_stations: int
    iterations: int

    @property
    def waypoint_count(self) -> int:
        """Return the number of waypoints (the nodes between the ends)."""
        return len(self.latitude_deg) - 2


# --- geometry ----------------------------------------------------------------------------

@njit(cache=True, error_model='numpy')
def _node(bases, directions, scales, k, offset_m, geometry, out):
    """Write the position vector of station k's node at a lateral offset into out (3)."""
    if geometry[_G_CURVED] != 0.0:
        angle = offset_m * scales[k]
        c, s = math.cos(angle), math.sin(angle)
        for i in range(3):
            out[i] = c * bases[k, i] + s * directions[k, i]
    else:
        for i in range(3):
            out[i] = bases[k, i] + offset_m * directions[k, i]


@njit(cache=True, error_model='numpy')
def _edge_frame(a, b, geometry):
    """
    Return (tangent x, y, z, angle) of the edge a-b.

    Its path is n(u) = a + u (b - a) in the plane (the tangent is b - a), and
    cos(u angle) a + sin(u angle) tangent on the n-vector sphere, u in [0, 1].
    """
    if geometry[_G_CURVED] == 0.0:
        return b[0] - a[0], b[1] - a[1], 0.0, 1.0
    dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    cx = a[1] * b[2] - a[2] * b[1]
    cy = a[2] * b[0] - a[0] * b[2]
    cz = a[0] * b[1] - a[1] * b[0]
    sine = math.sqrt(cx * cx + cy * cy + cz * cz)
    if sine == 0.0:
        return 0.0, 0.0, 0.0, 0.0
    return ((b[0] - dot * a[0]) / sine, (b[1] - dot * a[1]) / sine,
            (b[2] - dot * a[2]) / sine, math.atan2(sine, dot))


@njit(cache=True, error_model='numpy')
def _point_on_edge(a, tx, ty, tz, angle, u, geometry):
    """
    Return (latitude_rad, longitude_rad, sin_course, cos_course, ds_du_m) at u of an edge.

    The edge starts at a with the frame of :func:`_edge_frame`; ds_du_m is the length its
    path covers per unit of u at the cruise height (the kinematics' radii M + h, N + h).
    """
    if geometry[_G_CURVED] == 0.0:
        radius = geometry[_G_MAP_RADIUS]
        latitude = geometry[_G_MAP_LATITUDE] + (a[1] + u * ty) / radius
        longitude = geometry[_G_MAP_LONGITUDE] + (a[0] + u * tx) / (radius * math.cos(
            geometry[_G_MAP_LATITUDE]))
        length = math.sqrt(tx * tx + ty * ty)
        if length == 0.0:
            return latitude, longitude, 0.0, 1.0, 0.0
        return latitude, longitude, tx / length, ty / length, length
    c, s = math.cos(u * angle), math.sin(u * angle)
    nx, ny, nz = c * a[0] + s * tx, c * a[1] + s * ty, c * a[2] + s * tz
    dnx, dny, dnz = angle * (c * tx - s * a[0]), angle * (c * ty - s * a[1]), \
        angle * (c * tz - s * a[2])
    horizontal = math.sqrt(nx * nx + ny * ny)
    latitude = math.atan2(nz, horizontal)
    longitude = math.atan2(ny, nx)
    norm = math.sqrt(horizontal * horizontal + nz * nz)
    cl, sl = horizontal / norm, nz / norm
    if horizontal > 0.0:
        co, so = nx / horizontal, ny / horizontal
    else:
        co, so = 1.0, 0.0
    # dn . north is dlat/du, dn . east is cos(lat) dlon/du (n-vector calculus).
    rate_north = -sl * co * dnx - sl * so * dny + cl * dnz
    rate_east = -so * dnx + co * dny
    f = geometry[_G_FLATTENING]
    e2 = f * (2.0 - f)
    w2 = 1.0 - e2 * sl * sl
    prime_vertical = geometry[_G_SEMI_MAJOR] / math.sqrt(w2)
    meridian = prime_vertical * (1.0 - e2) / w2
    height = geometry[_G_HEIGHT]
    north_m = (meridian + height) * rate_north
    east_m = (prime_vertical + height) * rate_east
    length = math.sqrt(north_m * north_m + east_m * east_m)
    if length == 0.0:
        return latitude, longitude, 0.0, 1.0, 0.0
    return latitude, longitude, east_m / length, north_m / length, length


# --- the air and the aircraft at a point ---------------------------------------------------

@njit(cache=True, error_model='numpy')
def _air(latitude, longitude, time_s, geometry, p, field, level):
    """
    Return (wind_east_mps, wind_north_mps, temperature_k) at a point of the cruise level.

    ``level``: the field at the cruise pressure (``weather.level_table``), so the values are
    ``weather.weather_at``'s there.
    """
    if p[L.P_WEATHER] == 0.0:
        return p[L.P_WIND_EAST], p[L.P_WIND_NORTH], geometry[_G_ISA_TEMPERATURE]
    wind_e, wind_n, temperature, _ = level_weather_at(
        latitude, longitude, time_s + p[L.P_WEATHER_TIME_SHIFT], p, field, level)
    if math.isnan(temperature):
        temperature = geometry[_G_ISA_TEMPERATURE]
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
    y[L.ALTITUDE] = geometry[_G_HEIGHT]
    y[L.MASS] = mass
    a_t, a_n, a_l = model_accelerations(y, p)
    lift_per_mass = math.sqrt(a_n * a_n + a_l * a_l)
    density = geometry[_G_PRESSURE] / (GAS_CONSTANT_JPKGK * temperature)
    q_area = 0.5 * density * airspeed * airspeed * p[L.P_AREA]
    mach = p[L.P_MACH]
    lift_coefficient = mass * lift_per_mass / q_area
    thrust = q_area * drag_coefficient_at(lift_coefficient, mach, p) - mass * a_t
    return fuel_flow_at(thrust, mach, geometry[_G_HEIGHT], p)


@njit(cache=True, error_model='numpy')
def _edge(a, b, start_time_s, start_mass_kg, sub_intervals, with_fuel, geometry, p, field,
          level, y):
    """
    Return (duration_s, fuel_kg) of flying the edge a-b from a time and mass; inf if not flyable.

    ``sub_intervals`` equal parts of the edge, two Gauss points each; the air is taken at the
    time the aircraft reaches each point (the time flown so far within the edge).
    """
    duration = 0.0
    fuel = 0.0
    mach = p[L.P_MACH]
    tx, ty, tz, angle = _edge_frame(a, b, geometry)
    for part in range(sub_intervals):
        for g in range(2):
            u = (part + (_GAUSS_LOW if g == 0 else _GAUSS_HIGH)) / sub_intervals
            latitude, longitude, sc, cc, ds_du = _point_on_edge(a, tx, ty, tz, angle, u,
                                                                geometry)
            wind_e, wind_n, temperature = _air(latitude, longitude, start_time_s + duration,
                                               geometry, p, field, level)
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


# --- the search and the refinement ---------------------------------------------------------

@njit(cache=True, error_model='numpy')
def _nodes(bases, directions, scales, offsets, geometry):
    """Return the position vectors of every station's nodes, (stations, offsets, 3)."""
    stations = bases.shape[0]
    nodes = np.empty((stations, offsets.size, 3))
    for k in range(stations):
        for i in range(offsets.size):
            _node(bases, directions, scales, k, offsets[i], geometry, nodes[k, i])
    return nodes


@njit(cache=True, error_model='numpy')
def _latitudes_longitudes(nodes, geometry):
    """Return (latitude_rad, longitude_rad) arrays of position vectors (..., 3)."""
    flat = nodes.reshape(-1, 3)
    latitude = np.empty(flat.shape[0])
    longitude = np.empty(flat.shape[0])
    for k in range(flat.shape[0]):
        x, y, z = flat[k, 0], flat[k, 1], flat[k, 2]
        if geometry[_G_CURVED] == 0.0:
            radius = geometry[_G_MAP_RADIUS]
            latitude[k] = geometry[_G_MAP_LATITUDE] + y / radius
            longitude[k] = geometry[_G_MAP_LONGITUDE] + x / (
                radius * math.cos(geometry[_G_MAP_LATITUDE]))
        else:
            latitude[k] = math.atan2(z, math.sqrt(x * x + y * y))
            longitude[k] = math.atan2(y, x)
    return latitude, longitude


@njit(cache=True, error_model='numpy')
def _search(nodes, allowed, reach, with_fuel, sub_intervals, start_mass_kg, geometry, p,
            field, level):
    """
    Dynamic programming over the corridor's graph, forward and backward.

    ``nodes[k, i]``: the position of node i of station k; ``allowed[k, i]``: it is in the
    corridor (the ends: the centre node only); an edge joins nodes at most ``reach`` apart.
    Forward, every node keeps the best objective over all edges into it (``to_here``, with
    the arrival time and mass of that best, which set the air and the fuel flow of the edges
    out of it; ``before``: the node it came from). Backward over the same edge costs,
    ``from_here`` is the best objective from the node to the destination (``after``: the
    next node), so that to_here + from_here is the best objective of a track through the
    node. Unreachable nodes have inf.
    """
    stations, count = allowed.shape
    to_here = np.full((stations, count), math.inf)
    time = np.zeros((stations, count))
    mass = np.zeros((stations, count))
    before = np.full((stations, count), -1, dtype=np.int64)
    edge_cost = np.full((stations, count, 2 * reach + 1), math.inf)
    centre = count // 2
    to_here[0, centre] = 0.0
    mass[0, centre] = start_mass_kg
    y = np.zeros(L.STATE_SIZE)
    for k in range(stations - 1):
        for i in range(count):
            if not allowed[k, i] or to_here[k, i] == math.inf:
                continue
            for j in range(max(0, i - reach), min(count, i + reach + 1)):
                if not allowed[k + 1, j]:
                    continue
                dt, df = _edge(nodes[k, i], nodes[k + 1, j], time[k, i], mass[k, i],
                               sub_intervals, with_fuel, geometry, p, field, level, y)
                cost = df if with_fuel else dt
                edge_cost[k, i, j - i + reach] = cost
                if to_here[k, i] + cost < to_here[k + 1, j]:
                    to_here[k + 1, j] = to_here[k, i] + cost
                    time[k + 1, j] = time[k, i] + dt
                    mass[k + 1, j] = mass[k, i] - df
                    before[k + 1, j] = i
    from_here = np.full((stations, count), math.inf)
    after = np.full((stations, count), -1, dtype=np.int64)
    from_here[stations - 1, centre] = 0.0
    for k in range(stations - 2, -1, -1):
        for i in range(count):
            for j in range(max(0, i - reach), min(count, i + reach + 1)):
                value = edge_cost[k, i, j - i + reach] + from_here[k + 1, j]
                if value < from_here[k, i]:
                    from_here[k, i] = value
                    after[k, i] = j
    return to_here, from_here, before, after


@njit(cache=True, error_model='numpy')
def _track_cost(bases, directions, scales, offsets, sub_intervals, with_fuel, start_mass_kg,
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
    _node(bases, directions, scales, 0, offsets[0], geometry, a)
    for k in range(stations - 1):
        _node(bases, directions, scales, k + 1, offsets[k + 1], geometry, b)
        dt, df = _edge(a, b, times[k], masses[k], sub_intervals, with_fuel, geometry, p,
                       field, level, y)
        times[k + 1] = times[k] + dt
        masses[k + 1] = masses[k] - df
        a[:] = b
    return times[stations - 1], start_mass_kg - masses[stations - 1]


@njit(cache=True, error_model='numpy')
def _edge_cost(bases, directions, scales, k, offset_a, offset_b, time_s, mass_kg,
               sub_intervals, with_fuel, geometry, p, field, level, a, b, y):
    """Return the objective of edge k (stations k, k + 1) at two offsets, a time and a mass."""
    _node(bases, directions, scales, k, offset_a, geometry, a)
    _node(bases, directions, scales, k + 1, offset_b, geometry, b)
    dt, df = _edge(a, b, time_s, mass_kg, sub_intervals, with_fuel, geometry, p, field, level,
                   y)
    return df if with_fuel else dt


@njit(cache=True, error_model='numpy')
def _newton_system(bases, directions, scales, offsets, times, masses, sub_intervals,
                   with_fuel, gradient_step_m, curvature_step_m, geometry, p, field, level):
    """
    Return (gradient, diagonal, off_diagonal) of the objective in the offsets.

    Each edge's objective at the time and mass of its start (held: they change the air only
    through the field's change in time), by central differences: a short step for the
    gradient (exact to rounding between the field's cell edges), a longer one for the
    curvature (a secant across the kinks of bilinear interpolation).
    """
    stations = offsets.size
    gradient = np.zeros(stations)
    diagonal = np.zeros(stations)
    off_diagonal = np.zeros(stations - 1)
    a = np.empty(3)
    b = np.empty(3)
    y = np.zeros(L.STATE_SIZE)
    h, w = gradient_step_m, curvature_step_m
    for k in range(stations - 1):
        ca, cb, t, m = offsets[k], offsets[k + 1], times[k], masses[k]
        values = np.empty(11)
        shifts = ((0.0, 0.0), (h, 0.0), (-h, 0.0), (0.0, h), (0.0, -h), (w, 0.0), (-w, 0.0),
                  (0.0, w), (0.0, -w), (w, w), (-w, -w))
        for n in range(11):
            values[n] = _edge_cost(bases, directions, scales, k, ca + shifts[n][0],
                                   cb + shifts[n][1], t, m, sub_intervals, with_fuel,
                                   geometry, p, field, level, a, b, y)
        centre = values[0]
        gradient[k] += (values[1] - values[2]) / (2.0 * h)
        gradient[k + 1] += (values[3] - values[4]) / (2.0 * h)
        diagonal[k] += (values[5] - 2.0 * centre + values[6]) / (w * w)
        diagonal[k + 1] += (values[7] - 2.0 * centre + values[8]) / (w * w)
        off_diagonal[k] += (values[9] - values[5] - values[7] + 2.0 * centre - values[6]
                            - values[8] + values[10]) / (2.0 * w * w)
    return gradient, diagonal, off_diagonal


@njit(cache=True, error_model='numpy')
def _newton_step(gradient, diagonal, off_diagonal, free):
    """
    Solve the tridiagonal Newton system for the free stations (the others stay put).

    The ends are never free, nor is a node held at the corridor's edge by a gradient that
    pushes it outward. Levenberg damping is raised until the matrix is positive definite
    (Thomas' pivots all positive), so that the step is a descent direction.
    """
    n = gradient.size
    step = np.zeros(n)
    scale = 0.0
    for k in range(n):
        if free[k]:
            scale = max(scale, abs(diagonal[k]))
    if scale == 0.0:
        return step
    damping = 0.0
    pivots = np.ones(n)
    rhs = np.zeros(n)
    for _ in range(60):
        positive = True
        for k in range(n):
            if not free[k]:
                pivots[k], rhs[k] = 1.0, 0.0
                continue
            pivot = diagonal[k] + damping
            value = -gradient[k]
            if k > 0 and free[k - 1]:
                factor = off_diagonal[k - 1] / pivots[k - 1]
                pivot -= factor * off_diagonal[k - 1]
                value -= factor * rhs[k - 1]
            if not pivot > 1e-9 * scale:
                positive = False
                break
            pivots[k] = pivot
            rhs[k] = value
        if positive:
            for k in range(n - 1, -1, -1):
                if not free[k]:
                    step[k] = 0.0
                    continue
                upper = off_diagonal[k] * step[k + 1] if k < n - 1 else 0.0
                step[k] = (rhs[k] - upper) / pivots[k]
            return step
        damping = max(4.0 * damping, 1e-6 * scale)
    return step


@njit(cache=True, error_model='numpy')
def _first_uncovered(latitude_rad, longitude_rad, pressure_pa, p, field):
    """Return the index of the first point outside the field's area or level; -1 if none."""
    for k in range(latitude_rad.size):
        if not covers(latitude_rad[k], longitude_rad[k], pressure_pa,
                      p[L.P_WEATHER_TIME_SHIFT], p, field):
            return k
    return -1


# --- the public entry point -----------------------------------------------------------------

def _geometry_vector(params, origin_deg):
    model = int(params[L.P_MODEL])
    geometry = np.zeros(_G_SIZE)
    height_m = params[L.P_ALTITUDE]
    temperature_k, pressure_pa, _, _ = isa_state(height_m)
    geometry[_G_HEIGHT] = height_m
    geometry[_G_PRESSURE] = pressure_pa
    geometry[_G_ISA_TEMPERATURE] = temperature_k + params[L.P_ISA_DEVIATION]
    geometry[_G_SEMI_MAJOR] = params[L.P_RADIUS]
    if model == L.MODEL_FLAT:
        geometry[_G_MAP_LATITUDE] = math.radians(origin_deg[0])
        geometry[_G_MAP_LONGITUDE] = math.radians(origin_deg[1])
        geometry[_G_MAP_RADIUS] = params[L.P_RADIUS] + height_m
    else:
        geometry[_G_CURVED] = 1.0
        geometry[_G_FLATTENING] = (params[L.P_FLATTENING]
                                   if model == L.MODEL_ROTATING_ELLIPSOID else 0.0)
    return geometry


class _Reference:
    """The reference path (geodesic, great circle or plane line) and frames at its stations."""

    def __init__(self, geometry, origin_deg, destination_deg):
        self.geometry = geometry
        if geometry[_G_CURVED] == 0.0:
            radius = geometry[_G_MAP_RADIUS]
            dlon = (math.radians(destination_deg[1] - origin_deg[1]) + math.pi) % (
                2 * math.pi) - math.pi
            self.end_m = np.array([radius * math.cos(geometry[_G_MAP_LATITUDE]) * dlon,
                                   radius * math.radians(destination_deg[0] - origin_deg[0])])
            self.length_m = float(np.hypot(*self.end_m))
        else:
            self.line = Geodesic(geometry[_G_SEMI_MAJOR], geometry[_G_FLATTENING]).InverseLine(
                *origin_deg, *destination_deg,
                Geodesic.LATITUDE | Geodesic.LONGITUDE | Geodesic.AZIMUTH
                | Geodesic.DISTANCE_IN)
            self.length_m = self.line.s13
            self.ends = np.radians([origin_deg, destination_deg])

    def frames(self, stations):
        """
        Return (station_m, bases, directions, scales) at ``stations`` even stations.

        A node at lateral offset c of station k is cos(c s) base + sin(c s) direction on the
        n-vector sphere (base: the station's n-vector; direction: the n-image of a step to the
        right, the azimuth + 90 deg; s = its n-angle per metre), base + c direction in the
        plane. On the sphere the great circle's frames are written out (the right-hand
        direction is minus the plane's normal); on the ellipsoid the stations are
        geographiclib's.
        """
        station_m = np.linspace(0.0, self.length_m, stations)
        bases = np.zeros((stations, 3))
        directions = np.zeros((stations, 3))
        scales = np.ones(stations)
        if self.geometry[_G_CURVED] == 0.0:
            along = self.end_m / self.length_m
            bases[:, :2] = station_m[:, None] * along
            directions[:, 0], directions[:, 1] = along[1], -along[0]
            return station_m, bases, directions, scales
        f = self.geometry[_G_FLATTENING]
        if f == 0.0:
            (lat1, lon1), (lat2, lon2) = self.ends
            origin = np.array([math.cos(lat1) * math.cos(lon1), math.cos(lat1) * math.sin(lon1),
                               math.sin(lat1)])
            destination = np.array([math.cos(lat2) * math.cos(lon2),
                                    math.cos(lat2) * math.sin(lon2), math.sin(lat2)])
            normal = np.cross(origin, destination)
            normal /= np.linalg.norm(normal)
            along = np.cross(normal, origin)
            angle = station_m / self.length_m * math.atan2(
                float(np.linalg.norm(np.cross(origin, destination))), float(origin @ destination))
            bases[:] = np.cos(angle)[:, None] * origin + np.sin(angle)[:, None] * along
            directions[:] = -normal
            scales[:] = 1.0 / self.geometry[_G_SEMI_MAJOR]
            return station_m, bases, directions, scales
        e2 = f * (2.0 - f)
        mask = Geodesic.LATITUDE | Geodesic.LONGITUDE | Geodesic.AZIMUTH
        for k, s in enumerate(station_m):
            point = self.line.Position(s, mask)
            lat, lon = math.radians(point['lat2']), math.radians(point['lon2'])
            right = math.radians(point['azi2'] + 90.0)
            cl, sl, co, so = math.cos(lat), math.sin(lat), math.cos(lon), math.sin(lon)
            w2 = 1.0 - e2 * sl * sl
            prime_vertical = self.geometry[_G_SEMI_MAJOR] / math.sqrt(w2)
            meridian = prime_vertical * (1.0 - e2) / w2
            rate_north, rate_east = math.cos(right) / meridian, math.sin(right) / prime_vertical
            image = (rate_north * np.array([-sl * co, -sl * so, cl])
                     + rate_east * np.array([-so, co, 0.0]))
            scales[k] = math.hypot(rate_north, rate_east)
            bases[k] = (cl * co, cl * so, sl)
            directions[k] = image / scales[k]
        return station_m, bases, directions, scales


def _cell_m(params, field, radius_m):
    """Return the field's smaller cell side (m, at the equator); inf without a field."""
    if params[L.P_WEATHER] == 0.0:
        return math.inf
    offset = int(params[L.P_WEATHER_LATITUDE_OFFSET])
    count = int(params[L.P_WEATHER_LATITUDE_COUNT])
    lat_step = float(np.min(np.diff(field[offset:offset + count])))
    return radius_m * min(lat_step, params[L.P_WEATHER_LONGITUDE_STEP])


def _bounds_m(station_m, length_m, half_width_m, max_angle_rad):
    """Return the largest offset (m) the corridor allows at each station (its lens)."""
    reach = math.tan(max_angle_rad) * np.minimum(station_m, length_m - station_m)
    return np.minimum(half_width_m, reach)


def _parts(stage_m, cell_m, cells_per_part):
    """Return the sub-intervals of an edge: one per ``cells_per_part`` cells of the field."""
    if not math.isfinite(cell_m):
        return 1
    return max(1, math.ceil(stage_m / (cells_per_part * cell_m) - 1e-9))


def optimal_track(params, tables, origin_deg, destination_deg, mass_kg: float,
                  objective: str = 'time', search: SearchSettings = SearchSettings(),
                  weather=None,
                  progress: Optional[Callable[[str, float], bool]] = None) -> OptimalTrack:
    """
    Search the track that minimises ``objective`` ('time' or 'fuel'); see the module docstring.

    ``params`` / ``tables``: the kernel's arrays of the plan (``planner.kernel_parameters``:
    Earth model, aircraft, cruise altitude and Mach, the air; ``tables[FIELD]`` the weather
    field, or none: the ISA and the constant wind); ``origin_deg`` / ``destination_deg``
    (latitude, longitude); ``mass_kg`` the mass at the origin. ``weather`` is the WeatherField
    of ``tables[FIELD]``, to name its bounds when the corridor leaves it (InvalidRequest naming
    ``weather_id``). ``progress(phase, fraction)`` is told 'search' (0, then 1 when the
    graph is searched) and 'refine' (the fraction of the candidates refined); returning False
    cancels (Canceled).
    """
    if objective not in ('time', 'fuel'):
        raise InvalidRequest('route_objective', f'the search minimises time or fuel, got '
                             f'{objective!r}')
    with_fuel = objective == 'fuel'
    field = tables[L.FIELD]
    geometry = _geometry_vector(params, origin_deg)
    weathered = params[L.P_WEATHER] != 0.0
    reference = _Reference(geometry, origin_deg, destination_deg)
    length_m = reference.length_m
    half_width_m = min(search.max_half_width_m,
                       max(search.min_half_width_m, search.corridor_fraction * length_m))
    max_angle = math.radians(search.max_track_angle_deg)
    cell_m = _cell_m(params, field, geometry[_G_SEMI_MAJOR])

    # 1. The corridor's graph: the search stations, and the track's (them and their middles).
    stages = max(search.min_stages, math.ceil(length_m / search.search_stage_m))
    stages = min(stages, (search.max_waypoints + 1) // 2)
    track_frames = reference.frames(2 * stages + 1)
    station_m, bases, directions, scales = (array[::2] for array in track_frames)
    search_stations = stages + 1
    offsets = np.linspace(-half_width_m, half_width_m, search.lateral_nodes | 1)
    spacing_m = offsets[1] - offsets[0]
    bounds = _bounds_m(station_m, length_m, half_width_m, max_angle)
    allowed = np.abs(offsets)[None, :] <= bounds[:, None] + 1e-6 * spacing_m
    reach = max(1, int(math.tan(max_angle) * station_m[1] / spacing_m + 1e-9))
    nodes = _nodes(bases, directions, scales, offsets, geometry)
    level = np.zeros(1)
    if weathered:
        latitude, longitude = _latitudes_longitudes(nodes[allowed], geometry)
        _check_coverage(latitude, longitude, geometry, params, field, weather, half_width_m)
        level = level_table(geometry[_G_PRESSURE], params, field,
                            *_rows(params, field, latitude.min(), latitude.max()))

    # 2. The search (a quadrature coarse enough to rank tracks; the refinement measures).
    _report(progress, 'search', 0.0)
    to_here, from_here, before, after = _search(
        nodes, allowed, reach, with_fuel, _parts(station_m[1], cell_m, 4.0), mass_kg,
        geometry, params, field, level)
    if not math.isfinite(to_here[-1, len(offsets) // 2]):
        raise InvalidRequest('weather_id', 'no track through the corridor is flyable: the '
                             'wind is faster than the airspeed somewhere across every one')
    candidates = _candidates(to_here + from_here, before, after, search)
    _report(progress, 'search', 1.0)

    # 3. The refinement of each candidate at the track's stations; the best is the track.
    search_station_m = station_m
    station_m, bases, directions, scales = track_frames
    parts = _parts(station_m[1], cell_m, 1.0)
    bounds = _bounds_m(station_m, length_m, half_width_m, max_angle)
    curvature_step_m = max(1000.0, min(0.25 * cell_m, 0.1 * spacing_m))
    air = (geometry, params, field, level)
    best = None
    iterations = 0
    for number, indices in enumerate(candidates):
        start = np.interp(station_m, search_station_m, offsets[indices])
        refined, value, steps = _refine(bases, directions, scales, start, bounds, parts,
                                        with_fuel, mass_kg, air, curvature_step_m, search)
        iterations += steps
        if best is None or value < best[1]:
            best = (refined, value)
        _report(progress, 'refine', (number + 1) / len(candidates))
    track = best[0]
    times = np.empty(len(track))
    masses = np.empty(len(track))
    time_s, fuel_kg = _track_cost(bases, directions, scales, track, parts, True, mass_kg,
                                  *air, times, masses)
    gc_time_s, gc_fuel_kg = _track_cost(bases, directions, scales, np.zeros(len(track)), parts,
                                        True, mass_kg, *air, times, masses)
    latitude, longitude = _latitudes_longitudes(
        _track_nodes(bases, directions, scales, track, geometry), geometry)
    latitude_deg = np.degrees(latitude)
    longitude_deg = np.degrees((longitude + math.pi) % (2 * math.pi) - math.pi)
    latitude_deg[0], longitude_deg[0] = origin_deg
    latitude_deg[-1], longitude_deg[-1] = destination_deg
    return OptimalTrack(objective=objective, latitude_deg=latitude_deg,
                        longitude_deg=longitude_deg, offset_m=track, station_m=station_m,
                        time_s=float(time_s), fuel_kg=float(fuel_kg),
                        great_circle_time_s=float(gc_time_s),
                        great_circle_fuel_kg=float(gc_fuel_kg), half_width_m=half_width_m,
                        search_stations=search_stations, iterations=iterations)


def waypoint_name(latitude_deg: float, longitude_deg: float) -> str:
    """Return a position's name in ICAO field-15 degrees and minutes: ``4738N04512W``."""
    lat_min = round(abs(latitude_deg) * 60.0)
    lon_min = round(abs(longitude_deg) * 60.0) % (360 * 60)
    return (f'{lat_min // 60:02d}{lat_min % 60:02d}{"N" if latitude_deg >= 0 else "S"}'
            f'{lon_min // 60:03d}{lon_min % 60:02d}{"E" if longitude_deg >= 0 else "W"}')


def _report(progress, phase, fraction):
    """Tell progress (if any) the phase and its fraction done; Canceled if it returns False."""
    if progress is not None and progress(phase, fraction) is False:
        raise Canceled()


def _track_nodes(bases, directions, scales, track, geometry):
    nodes = np.empty((len(track), 3))
    for k, offset in enumerate(track):
        _node(bases, directions, scales, k, float(offset), geometry, nodes[k])
    return nodes


def _candidates(through, before, after, search):
    """
    Return the search's distinct best tracks (node indices per station), best first.

    ``through[k, i]`` is the best objective of a track through node i of station k. Each
    local minimum across a station is the best track of its own way through the field (left
    or right of a vortex, in or out of a jet); the ones within ``candidate_margin`` of the
    best that differ from every better one by more than two lateral nodes somewhere are kept,
    at most ``candidates`` of them.
    """
    stations, count = through.shape
    best = through[0, count // 2]
    found = []
    for k in range(1, stations - 1):
        row = through[k]
        for i in range(count):
            value = row[i]
            if not value <= best * (1.0 + search.candidate_margin):
                continue
            if (i > 0 and row[i - 1] < value) or (i < count - 1 and row[i + 1] < value):
                continue
            found.append((value, k, i))
    found.sort()
    kept = []
    for value, k, i in found:
        indices = np.empty(stations, dtype=np.int64)
        indices[k] = i
        for j in range(k, 0, -1):
            indices[j - 1] = before[j, indices[j]]
        for j in range(k, stations - 1):
            indices[j + 1] = after[j, indices[j]]
        if all(np.max(np.abs(indices - other)) > 2 for other in kept):
            kept.append(indices)
            if len(kept) == search.candidates:
                break
    return kept


def _refine(bases, directions, scales, track, bounds, parts, with_fuel, mass_kg, air,
            curvature_step_m, search):
    """
    Newton's method on the offsets with backtracking; return (track, objective, steps).

    A node at the corridor's edge whose gradient pushes it outward is held there (an active
    bound); a trial step is clipped to the corridor.
    """
    times = np.empty(len(track))
    masses = np.empty(len(track))

    def cost(offsets):
        time_s, fuel_kg = _track_cost(bases, directions, scales, offsets, parts, with_fuel,
                                      mass_kg, *air, times, masses)
        return fuel_kg if with_fuel else time_s

    best = cost(track)
    steps = 0
    inner = bounds > 0.0
    while steps < search.max_newton_iterations:
        steps += 1
        gradient, diagonal, off_diagonal = _newton_system(
            bases, directions, scales, track, times.copy(), masses.copy(), parts, with_fuel,
            _GRADIENT_STEP_M, curvature_step_m, *air)
        at_edge = (np.abs(track) >= bounds - search.step_tolerance_m) & (
            np.sign(track) == -np.sign(gradient))
        step = _newton_step(gradient, diagonal, off_diagonal, inner & ~at_edge)
        largest = float(np.max(np.abs(step)))
        fraction = 1.0
        gain = 0.0
        while fraction * largest >= search.step_tolerance_m:
            trial = np.clip(track + fraction * step, -bounds, bounds)
            value = cost(trial)
            if value < best:
                track, gain, best = trial, best - value, value
                break
            fraction *= 0.5
        cost(track)  # the times and masses of the track kept
        if gain <= search.gain_tolerance * best:
            break
    return track, best, steps


def _rows(params, field, south_rad, north_rad):
    """
    Return (first row, rows) of the field's latitudes a corridor needs.

    Its nodes' latitudes and two rows more either side (an arc between two nodes bulges
    poleward by less than a kilometre).
    """
    offset = int(params[L.P_WEATHER_LATITUDE_OFFSET])
    latitudes = field[offset:offset + int(params[L.P_WEATHER_LATITUDE_COUNT])]
    first = max(0, int(np.searchsorted(latitudes, south_rad, side='right')) - 3)
    last = min(latitudes.size - 1, int(np.searchsorted(latitudes, north_rad)) + 2)
    return first, last - first + 1


def _check_coverage(latitude, longitude, geometry, params, field, weather, half_width_m):
    """Raise InvalidRequest (weather_id) at the first corridor node the field does not cover."""
    index = _first_uncovered(latitude, longitude, geometry[_G_PRESSURE], params, field)
    if index < 0:
        return
    lat, lon = math.degrees(latitude[index]), math.degrees(
        (longitude[index] + math.pi) % (2 * math.pi) - math.pi)
    south, north = np.degrees([latitude.min(), latitude.max()])
    covered = f'; {weather.name} covers {weather.bounds_text()}' if weather is not None else ''
    raise InvalidRequest(
        'weather_id', f'the route search needs the field over its corridor '
        f'({half_width_m / 1000:.0f} km either side of the great circle, latitudes '
        f'{south:.2f} to {north:.2f} deg), but {abs(lat):.2f} {"N" if lat >= 0 else "S"}, '
        f'{abs(lon):.2f} {"E" if lon >= 0 else "W"} is outside it{covered}')
