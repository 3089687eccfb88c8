# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The vertical search's entry point: a plan's levels (and track) of least cost, found globally.

:func:`least_cost_levels` takes the kernel's arrays of one plan (``packing.
kernel_parameters``: the Earth model, the aircraft, the air; ``tables[FIELD]`` the weather
field), the route's ends and the start mass, and returns the :class:`LevelPlan`: the levels
flown stage by stage, the step climbs, their Machs and what the search predicts they cost.

Along a fixed track (the great circle or geodesic of the route) the stations are at most
``VerticalSettings.stage_m`` apart with one node each; over the lateral corridor of the
route search they are the corridor's (``route_search.search._corridor``) and the search is
one dynamic programming over (station, lateral node, level) (``graph.vertical_search``).
The levels are those of the rule (``flight_levels``) from ``VerticalSettings.lowest_fl`` (or
the request's level, if lower) to the aircraft's ceiling, within the weather field's levels.
A step needs ``min_step_interval_min`` since the last one: ``gap`` stages of the search,
measured at the fastest ground speed the flight can have (the fastest airspeed of the levels
at MMO plus the strongest wind), so that any two steps it allows are at least that far
apart in time.
"""

from dataclasses import dataclass
import math
from typing import List, Optional, Sequence, Tuple, TYPE_CHECKING

from cruise_planner.physics import layout as L
from cruise_planner.physics.atmosphere import GAS_CONSTANT_JPKGK
from cruise_planner.physics.atmosphere import HEAT_CAPACITY_RATIO
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.field_interpolation import level_table
from cruise_planner.physics.flight_levels import level_altitude_m
from cruise_planner.physics.flight_levels import NO_RULE
from cruise_planner.physics.flight_levels import rule_levels
from cruise_planner.physics.flight_levels import step_targets
from cruise_planner.physics.layout import G_PRESSURE
from cruise_planner.physics.route_search.cost import edge_parts
from cruise_planner.physics.route_search.cost import field_cell_m
from cruise_planner.physics.route_search.coverage import corridor_rows
from cruise_planner.physics.route_search.geometry import geometry_vector
from cruise_planner.physics.route_search.geometry import latitudes_longitudes
from cruise_planner.physics.vertical.graph import best_path
from cruise_planner.physics.vertical.graph import vertical_search
from cruise_planner.physics.vertical.stage import MIN_STEP_CLIMB_RATE_MPS
from cruise_planner.physics.vertical.stage import node_positions_deg
from cruise_planner.physics.vertical.stage import step_climb
import numpy as np

if TYPE_CHECKING:
    from cruise_planner.physics.forecast_field import WeatherField


@dataclass(frozen=True)
class VerticalSettings:
    """
    The vertical search's grid (design constants; see the module docstring).

    ``stage_m``: the longest stage along a fixed track; ``lowest_fl``: the lowest cruise
    level searched (a request's lower level is searched too); the corridor's 4-D search
    starts at ``corridor_lowest_fl`` (its levels are then placed along its track from
    ``lowest_fl`` up).
    """

    stage_m: float = 100000.0
    lowest_fl: int = 200
    #: The 4-D search over the corridor (``lateral``) searches from this level up.
    corridor_lowest_fl: int = 290


@dataclass(frozen=True)
class Objective:
    """What a stage costs: w_fuel x fuel + w_time x time; ECON Mach or the request's."""

    w_fuel: float
    w_time: float
    cost_index_kg_s: float
    econ: bool


@dataclass(frozen=True)
class Corridor:
    """The stations of a search: nodes (stations, count, 3), allowed, reach, station_m."""

    nodes: np.ndarray
    allowed: np.ndarray
    reach: int
    station_m: np.ndarray
    sub_intervals: int


@dataclass(frozen=True)
class LevelPlan:
    """
    The search's answer: per station its node, position and level; the stages' Machs.

    ``flight_level[k]``: the level flown on the stage into station k (station 0: the
    initial level); ``mach[k]``: that stage's Mach (station 0: the first stage's);
    ``station_m``: the stations' distance along the reference; ``nodes``: the lateral node
    of each station; ``position_deg``: (latitude, longitude) of each; the predicted cost
    (kg equivalent), time and fuel of the cruise.
    """

    flight_level: np.ndarray
    mach: np.ndarray
    station_m: np.ndarray
    nodes: np.ndarray
    position_deg: np.ndarray
    cost_kg: float
    time_s: float
    fuel_kg: float

    def steps(self) -> List[Tuple[float, int, int]]:
        """Return (at_distance_m, from_fl, to_fl) of every level change, in order."""
        out = []
        for k in range(1, len(self.flight_level) - 1):
            if self.flight_level[k + 1] != self.flight_level[k]:
                out.append((float(self.station_m[k]), int(self.flight_level[k]),
                            int(self.flight_level[k + 1])))
        return out


def search_levels(params: np.ndarray, ceiling_m: float, rule: str, lowest_fl: int,
                  weather: Optional['WeatherField']) -> List[int]:
    """Return the levels the search may fly, lowest first: both semicircles', in the field."""
    levels = sorted(set(rule_levels(rule, 90.0)) | set(rule_levels(rule, 270.0)))
    chosen = []
    for level in levels:
        altitude_m = level_altitude_m(level)
        if level < lowest_fl or altitude_m > ceiling_m + 1e-6:
            continue
        if weather is not None and not weather.covers_pressure(isa_state(altitude_m)[1]):
            continue
        chosen.append(level)
    if not chosen:
        raise Infeasible('cruise_levels', f'no level of the {rule} rule from FL{lowest_fl} to '
                         f'the ceiling ({ceiling_m:g} m) is within the weather field')
    return chosen


def level_tables(levels: Sequence[int], rule: str
                 ) -> Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """
    Return (level_east, level_west, step_east, step_west, adjacent) of the search's levels.

    ``step_*[l, l2]``: l2 is a step target of l in that semicircle (``step_targets``);
    ``adjacent[l, l2]``: 1,000 ft apart (a change of semicircle).
    """
    count = len(levels)
    index = {level: k for k, level in enumerate(levels)}
    east_set, west_set = set(rule_levels(rule, 90.0)), set(rule_levels(rule, 270.0))
    level_east = np.array([level in east_set for level in levels])
    level_west = np.array([level in west_set for level in levels])
    step_east = np.zeros((count, count), dtype=np.bool_)
    step_west = np.zeros((count, count), dtype=np.bool_)
    adjacent = np.zeros((count, count), dtype=np.bool_)
    for k, level in enumerate(levels):
        for track, table in ((90.0, step_east), (270.0, step_west)):
            for target in step_targets(rule, track, level, math.inf):
                if target in index:
                    table[k, index[target]] = True
        for other in (level - 10, level + 10):
            if other in index and rule != NO_RULE:
                adjacent[k, index[other]] = True
    return level_east, level_west, step_east, step_west, adjacent


def level_geometries(params: np.ndarray, field: np.ndarray, levels: Sequence[int],
                     origin_deg: Sequence[float], nodes: np.ndarray
                     ) -> Tuple[np.ndarray, np.ndarray]:
    """Return each level's search geometry (levels, G_SIZE) and field table (levels, n)."""
    rows = []
    for level in levels:
        at_level = params.copy()
        at_level[L.P_ALTITUDE] = level_altitude_m(level)
        rows.append(geometry_vector(at_level, origin_deg))
    geometries = np.array(rows)
    if params[L.P_WEATHER] == 0.0:
        return geometries, np.zeros((len(levels), 1))
    latitude, _ = latitudes_longitudes(nodes.reshape(-1, 3), geometries[0])
    first_row, row_count = corridor_rows(params, field, latitude.min(), latitude.max())
    tables = np.array([level_table(geometry[G_PRESSURE], params, field, first_row, row_count)
                       for geometry in geometries])
    return geometries, tables


def chain_corridor(params: np.ndarray, field: np.ndarray, points_deg: Sequence[Sequence[float]],
                   settings: VerticalSettings) -> Tuple[Corridor, List[int]]:
    """
    Return the stations of a fixed track through points (deg), and each point's station.

    Each leg between two points is the n-vector arc the route search's tracks are (the great
    circle; on the ellipsoid within metres of the geodesic), cut into equal stages of at most
    ``stage_m``; the stations' distances are along those arcs at the cruise height.
    """
    geometry = geometry_vector(params, points_deg[0])
    radius_m = geometry[L.G_SEMI_MAJOR] + geometry[L.G_HEIGHT]
    vectors = [np.array([math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon),
                         math.sin(lat)]) for lat, lon in np.radians(np.asarray(points_deg))]
    nodes = [vectors[0]]
    station_m = [0.0]
    point_station = [0]
    for a, b in zip(vectors[:-1], vectors[1:]):
        angle = math.atan2(float(np.linalg.norm(np.cross(a, b))), float(a @ b))
        parts = max(1, math.ceil(angle * radius_m / settings.stage_m - 1e-9))
        for part in range(1, parts + 1):
            u = part / parts
            # Spherical linear interpolation along the arc a-b.
            point = (math.sin((1.0 - u) * angle) * a + math.sin(u * angle) * b) / math.sin(
                angle)
            nodes.append(point / np.linalg.norm(point))
            station_m.append(station_m[-1] + angle * radius_m / parts)
        point_station.append(len(nodes) - 1)
    stations = np.array(nodes)[:, None, :]
    stage_m = float(np.min(np.diff(station_m)))
    cell_m = field_cell_m(params, field, geometry[L.G_SEMI_MAJOR])
    corridor = Corridor(nodes=np.ascontiguousarray(stations),
                        allowed=np.ones((len(nodes), 1), dtype=np.bool_), reach=0,
                        station_m=np.array(station_m),
                        sub_intervals=edge_parts(stage_m, cell_m, 2.0))
    return corridor, point_station


def step_gap(station_m: np.ndarray, levels: Sequence[int], params: np.ndarray,
             min_step_interval_min: float, max_mach: float, max_wind_mps: float) -> int:
    """
    Return the stages a step needs since the last: the interval at the fastest ground speed.

    The fastest airspeed: ``max_mach`` in the warmest air of the levels (the ISA at the
    lowest, its deviation and 15 K more for a field's warm spots), plus the strongest wind.
    """
    temperature_k = isa_state(level_altitude_m(min(levels)))[0] + abs(
        params[L.P_ISA_DEVIATION]) + 15.0
    fastest_mps = max_mach * math.sqrt(HEAT_CAPACITY_RATIO * GAS_CONSTANT_JPKGK
                                       * temperature_k) + max_wind_mps
    shortest_stage_m = float(np.min(np.diff(station_m)))
    return max(1, math.ceil(min_step_interval_min * 60.0 * fastest_mps / shortest_stage_m
                            - 1e-9))


def start_levels_mask(levels: Sequence[int], corridor: Corridor, mass_kg: float,
                      objective: Objective, geometries: np.ndarray, params: np.ndarray,
                      field: np.ndarray, tables: np.ndarray,
                      initial_fl: Optional[int], below_fl: Optional[int] = None) -> np.ndarray:
    """
    Return the levels the flight may start at: a climb of 300 ft/min left at the start mass.

    ``initial_fl``: the one level the request fixes (it wins, checked by the flight itself);
    ``below_fl``: the start must be below it (a complete flight's climb could not reach it).
    """
    if initial_fl is not None:
        return np.array([level == initial_fl for level in levels])
    centre = corridor.nodes.shape[1] // 2
    a, b = corridor.nodes[0, centre], corridor.nodes[1, centre]
    mask = np.zeros(len(levels), dtype=np.bool_)
    work = params.copy()
    for k in range(len(levels)):
        rate, _ = step_climb(a, b, 0.0, mass_kg, k, k, objective.cost_index_kg_s,
                             objective.econ, geometries, work, field, tables)
        mask[k] = rate >= MIN_STEP_CLIMB_RATE_MPS and (below_fl is None
                                                       or levels[k] < below_fl)
    return mask


def least_cost_levels(params: np.ndarray, tables: L.KernelTables, corridor: Corridor,
                      levels: Sequence[int], rule: str, mass_kg: float, objective: Objective,
                      min_step_interval_min: float, max_mach: float,
                      max_wind_mps: float, origin_deg: Sequence[float],
                      initial_fl: Optional[int] = None,
                      forced: Optional[np.ndarray] = None,
                      below_fl: Optional[int] = None) -> LevelPlan:
    """
    Search the least-cost levels (and node per station) through a corridor; its LevelPlan.

    ``initial_fl``: the level the flight must start at (None: any the search allows);
    ``forced[k]``: the index in ``levels`` the stage out of station k must fly, or -1;
    ``below_fl``: the first level must be below it.

    Infeasible (``cruise_levels``) if no level sequence of the rule reaches the destination
    (every level too high for the thrust, or the wind faster than the airspeed).
    """
    field = tables[L.FIELD]
    geometries, field_tables = level_geometries(params, field, levels, origin_deg,
                                                corridor.nodes)
    flags = level_tables(levels, rule)
    gap = step_gap(corridor.station_m, levels, params, min_step_interval_min, max_mach,
                   max_wind_mps)
    start = start_levels_mask(levels, corridor, mass_kg, objective, geometries, params, field,
                              field_tables, initial_fl, below_fl)
    if not start.any():
        raise Infeasible('cruise_levels', f'no level from FL{levels[0]} to FL{levels[-1]} '
                         f'leaves a climb of 300 ft/min at {mass_kg:g} kg')
    if forced is None:
        forced = np.full(len(corridor.station_m), -1, dtype=np.int64)
    cost, time, mass, mach, before = vertical_search(
        corridor.nodes, corridor.allowed, corridor.reach, start, forced, *flags, gap,
        corridor.sub_intervals, objective.w_fuel, objective.w_time, objective.cost_index_kg_s,
        objective.econ, mass_kg, geometries, params, field, field_tables)
    try:
        nodes, level_index, counter = best_path(cost, before)
    except ValueError:
        raise Infeasible('cruise_levels', 'no sequence of levels reaches the destination: '
                         'the thrust cannot hold any level, or the wind is faster than the '
                         'airspeed') from None
    k = np.arange(len(nodes))
    machs = mach[k, nodes, level_index, counter]
    machs[0] = machs[1]
    end = (len(nodes) - 1, nodes[-1], level_index[-1], counter[-1])
    flight_level = np.array([levels[i] for i in level_index])
    position = node_positions_deg(corridor.nodes[k, nodes], geometries[0])
    return LevelPlan(flight_level=flight_level, mach=machs, station_m=corridor.station_m,
                     nodes=nodes, position_deg=position, cost_kg=float(cost[end]),
                     time_s=float(time[end]), fuel_kg=float(mass_kg - mass[end]))
