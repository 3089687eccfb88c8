# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The wind-optimal track at a fixed level and Mach: a global search, then a refinement (numba).

:func:`optimal_track` returns the track of least time or fuel through the weather field
between a route's ends, at the cruise level and Mach of the plan, with what it and the great
circle are predicted to cost in the same air. Method (global within the corridor, then
continuous): a corridor of nodes across the reference path, dynamic programming over its
graph (exhaustive: the best of all tracks through the grid), the distinct best ways through
the field as candidates, and Newton's method on each candidate's continuous offsets (the
discrete form of Zermelo's navigation law); the best refined candidate is the track.

- :mod:`~cruise_planner.physics.route_search.search`: the entry point, :func:`optimal_track`,
  its settings and its result; the corridor built, searched and refined;
- :mod:`~cruise_planner.physics.route_search.geometry`: the reference path, the corridor's
  nodes, points on edges, and the kernels' geometry vector (``G_*``);
- :mod:`~cruise_planner.physics.route_search.cost`: the time and fuel of an edge or a track
  through the air;
- :mod:`~cruise_planner.physics.route_search.graph`: the dynamic programming over the
  corridor's graph and its distinct best tracks;
- :mod:`~cruise_planner.physics.route_search.refine`: Newton's method with backtracking;
- :mod:`~cruise_planner.physics.route_search.coverage`: the weather field over the corridor;
- :mod:`~cruise_planner.physics.route_search.naming`: the field-15 names of the waypoints.

The route objectives' names (``GREAT_CIRCLE``, ``OBJECTIVES``) are the request's
(``physics.request``).
"""

from cruise_planner.physics.route_search.naming import waypoint_name
from cruise_planner.physics.route_search.search import optimal_track
from cruise_planner.physics.route_search.search import OptimalTrack
from cruise_planner.physics.route_search.search import SearchSettings

__all__ = ['optimal_track', 'OptimalTrack', 'SearchSettings', 'waypoint_name']
