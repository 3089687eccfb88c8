# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The corridor's graph searched by dynamic programming, and its distinct best tracks (numba).

The graph is the corridor's nodes (built in ``search``), an edge between nodes of neighbouring
stations at most ``max_track_angle_deg`` off the reference.

1. Dynamic programming over that graph, stage by stage: forward, every node keeps the best
   objective over all edges into it; backward over the same edges, the best objective from
   it to the destination. The cost of a track is the sum of its edges' costs and each edge
   depends only on its two nodes and the time (and mass) at its start, so Bellman's
   principle holds and the search is exhaustive: it finds the best of *all* tracks through
   the grid, whatever the field, with no starting guess to be trapped by. (It needs two
   properties of the air, both true here: arriving earlier never makes one arrive later --
   the field changes over hours, an edge takes minutes -- and burning less fuel so far never
   costs more in all -- the extra fuel a heavier aircraft burns later is a small fraction of
   the mass difference.)
2. Candidates: forward plus backward is the best objective of a track through each node; at
   every station its local minima across the corridor are the best tracks of the distinct
   ways through the field (north or south of a vortex, in or out of a jet). The ``candidates``
   best distinct ones within ``candidate_margin`` of the best go on: the grid's coarse
   quadrature may rank two ways that differ by less than its error in the wrong order, so the
   choice among them is made after the refinement (``refine``), at full accuracy.
"""

import math
from typing import List, TYPE_CHECKING

from cruise_planner.physics import layout as L
from cruise_planner.physics.route_search.cost import fly_edge
from numba import njit
import numpy as np

if TYPE_CHECKING:  # the settings' module imports this one
    from cruise_planner.physics.route_search.search import SearchSettings


@njit(cache=True, error_model='numpy')
def corridor_search(nodes, allowed, reach, with_fuel, sub_intervals, start_mass_kg, geometry,
                    p, field, level):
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
                dt, df = fly_edge(nodes[k, i], nodes[k + 1, j], time[k, i], mass[k, i],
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


def distinct_candidates(through: np.ndarray, before: np.ndarray, after: np.ndarray,
                        search: 'SearchSettings') -> List[np.ndarray]:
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
    kept: list = []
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
