# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The vertical search's dynamic programming over (station, lateral node, level, steps' gap).

A state is a node i of station k (the corridor's, ``route_search``; a single node per
station when only the levels are searched along a fixed track), a level lv and c, the stages
flown since the last step climb (capped at ``gap``, the stages that ``min_step_interval_min``
needs at the fastest ground speed). Forward, stage by stage, every state keeps the least cost
over all ways into it, with the time and mass of that best (they set the air, the Mach and
the fuel flow of the stages out of it) and the state it came from. Out of a state, over each
edge to a node of the next station whose track (its middle's true track: the semicircle)
allows the level:

- cruise on at lv (c + 1);
- a step climb to a step target of lv (``step_*[lv, lv2]``: the rule's next level above or
  2,000 ft above), only where c = gap, the station is not the first, and the climb rate at
  thrust available at lv2 is at least 300 ft/min (``stage.step_climb``, its extra fuel counted);
  c becomes 0;
- a change of semicircle (the edge's track no longer allows lv): to an adjacent level
  (1,000 ft above or below, ``adjacent[lv, lv2]``) the new semicircle allows, c kept;
- at a station whose level the request gives (a waypoint's ``altitude_m``), to that level
  only, whatever the rule.

The cost of a track is the sum of its stages' costs and climbs' costs, each depending on its
two states and the time and mass at its start, so Bellman's principle holds as in the
corridor search (``route_search.graph``): the search is exhaustive over every track of the
grid, every level sequence of the rule and every placement of the steps at the stations.
The labels of one (station, node, level) differ only in their counter and by the fuel of a
step (a few hundred kg of hundreds of tonnes): a stage without a climb out of them is
evaluated once, at the first label's time and mass, and shared (the fuel flow's change with
such a mass difference is ~0.03 % of the stage's fuel).
"""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics.vertical.stage import edge_eastbound
from cruise_planner.physics.vertical.stage import MIN_STEP_CLIMB_RATE_MPS
from cruise_planner.physics.vertical.stage import stage_cost
from cruise_planner.physics.vertical.stage import step_climb
from numba import njit
import numpy as np


@njit(cache=True, error_model='numpy')
def vertical_search(nodes, allowed, reach, start_levels, forced, level_east, level_west,
                    step_east, step_west, adjacent, gap, sub_intervals, w_fuel, w_time,
                    cost_index_kg_s, econ, start_mass_kg, geometries, p, field, levels):
    """
    Return (cost, time, mass, mach, before) of every state (stations, count, levels, gap + 1).

    ``nodes[k, i]``, ``allowed[k, i]`` and ``reach`` as ``route_search.graph.corridor_search``
    (the ends: the centre node); ``start_levels[l]`` the levels the flight may start at;
    ``forced[k]``: the level the stage out of station k must fly (a waypoint's), or -1;
    ``geometries[l]`` / ``levels[l]``: each level's search geometry and field table. ``mach``
    is the Mach of the stage into a state; ``before`` the state it came from, flattened as
    ((i * levels) + lv) * (gap + 1) + c. Unreachable states have inf.
    """
    stations, count = allowed.shape
    nl = start_levels.size
    g = gap + 1
    cost = np.full((stations, count, nl, g), math.inf)
    time = np.zeros((stations, count, nl, g))
    mass = np.zeros((stations, count, nl, g))
    mach = np.zeros((stations, count, nl, g))
    before = np.full((stations, count, nl, g), -1, dtype=np.int64)
    centre = count // 2
    for lv in range(nl):
        if start_levels[lv]:
            cost[0, centre, lv, gap] = 0.0
            mass[0, centre, lv, gap] = start_mass_kg
    work = p.copy()
    y = np.zeros(L.STATE_SIZE)
    cached = np.zeros(nl, dtype=np.bool_)
    cached_value = np.zeros(nl)
    cached_dt = np.zeros(nl)
    cached_df = np.zeros(nl)
    cached_mach = np.zeros(nl)
    for k in range(stations - 1):
        for i in range(count):
            if not allowed[k, i]:
                continue
            for j in range(max(0, i - reach), min(count, i + reach + 1)):
                if not allowed[k + 1, j]:
                    continue
                a = nodes[k, i]
                b = nodes[k + 1, j]
                east = edge_eastbound(a, b, geometries[0])
                for lv in range(nl):
                    here_ok = level_east[lv] if east else level_west[lv]
                    cached[:] = False
                    for c in range(g):
                        here = cost[k, i, lv, c]
                        if here == math.inf:
                            continue
                        t0 = time[k, i, lv, c]
                        m0 = mass[k, i, lv, c]
                        for lv2 in range(nl):
                            extra = 0.0
                            if forced[k] >= 0:
                                # A level the request gives at this station wins.
                                if lv2 != forced[k]:
                                    continue
                                c2 = min(c + 1, gap) if lv2 == lv else 0
                                if lv2 > lv:
                                    extra = step_climb(a, b, t0, m0, lv, lv2, cost_index_kg_s,
                                                       econ, geometries, work, field,
                                                       levels)[1]
                            elif not (level_east[lv2] if east else level_west[lv2]):
                                continue
                            elif lv2 == lv:
                                c2 = min(c + 1, gap)
                            elif k > 0 and c == gap and (step_east[lv, lv2] if east
                                                         else step_west[lv, lv2]):
                                c2 = 0
                                rate, extra = step_climb(a, b, t0, m0, lv, lv2, cost_index_kg_s,
                                                         econ, geometries, work, field, levels)
                                if rate < MIN_STEP_CLIMB_RATE_MPS:
                                    continue
                            elif k > 0 and not here_ok and adjacent[lv, lv2]:
                                c2 = c
                                if lv2 > lv:
                                    rate, extra = step_climb(a, b, t0, m0, lv, lv2,
                                                             cost_index_kg_s, econ, geometries,
                                                             work, field, levels)
                                    if rate < MIN_STEP_CLIMB_RATE_MPS:
                                        continue
                            else:
                                continue
                            if extra == 0.0 and cached[lv2]:
                                # The labels of one state differ by a step's few hundred kg
                                # at most: their stage without a climb is the first's.
                                value, dt, df, m = (cached_value[lv2], cached_dt[lv2],
                                                    cached_df[lv2], cached_mach[lv2])
                            else:
                                value, dt, df, m = stage_cost(
                                    a, b, t0, m0 - extra, sub_intervals, w_fuel, w_time,
                                    cost_index_kg_s, econ, geometries[lv2], work, field,
                                    levels[lv2], y)
                                if extra == 0.0:
                                    cached[lv2] = True
                                    cached_value[lv2], cached_dt[lv2] = value, dt
                                    cached_df[lv2], cached_mach[lv2] = df, m
                            total = here + value + w_fuel * extra
                            if total < cost[k + 1, j, lv2, c2]:
                                cost[k + 1, j, lv2, c2] = total
                                time[k + 1, j, lv2, c2] = t0 + dt
                                mass[k + 1, j, lv2, c2] = m0 - extra - df
                                mach[k + 1, j, lv2, c2] = m
                                before[k + 1, j, lv2, c2] = (i * nl + lv) * g + c
    return cost, time, mass, mach, before


def best_path(cost: np.ndarray, before: np.ndarray) -> tuple:
    """
    Return (nodes, levels, counters) per station of the least-cost state at the destination.

    The destination is the last station's centre node; each array has one entry per station
    (the level of station k > 0 is the one flown on the stage into it; station 0's is the
    initial level). Raises ValueError if no state there is reachable.
    """
    stations, count, nl, g = cost.shape
    end = cost[stations - 1, count // 2]
    flat = int(np.argmin(end))
    if not math.isfinite(end.flat[flat]):
        raise ValueError('no level sequence reaches the destination')
    lv, c = divmod(flat, g)
    nodes = np.empty(stations, dtype=np.int64)
    level = np.empty(stations, dtype=np.int64)
    counter = np.empty(stations, dtype=np.int64)
    i = count // 2
    for k in range(stations - 1, -1, -1):
        nodes[k], level[k], counter[k] = i, lv, c
        if k > 0:
            i, rest = divmod(int(before[k, i, lv, c]), nl * g)
            lv, c = divmod(rest, g)
    return nodes, level, counter
