# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The 4-D least-cost track (``route_objective`` cost): the lateral track and the levels at once.

One dynamic programming over (station, lateral node, level) of the route search's corridor
(``route_search.search.search_corridor``: its stations, nodes and edges, the field checked
over it; ``graph.vertical_search``), every stage at ECON Mach for the cost index (or the
request's Mach without one), cost fuel + CI x time. Its track (the chosen node of each
station) becomes the route's waypoints; the levels are then placed along that track at the
fixed-track search's finer stations (``plan.choose_levels``), and the equations of motion fly
it. The corridor's grid is the search's (about 60 km across on a 6,000 km route); the track
is not refined by Newton's method as the ``time`` and ``fuel`` tracks are.
"""

import math
from typing import Any, Tuple

from cruise_planner.physics import layout as L
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.packing import kernel_parameters
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.request import Waypoint
from cruise_planner.physics.route_search.naming import waypoint_name
from cruise_planner.physics.route_search.search import search_corridor
from cruise_planner.physics.settings import PlannerSettings
from cruise_planner.physics.vertical.search import Corridor
from cruise_planner.physics.vertical.search import least_cost_levels
from cruise_planner.physics.vertical.search import LevelPlan
from cruise_planner.physics.vertical.search import Objective
from cruise_planner.physics.vertical.search import search_levels
from cruise_planner.physics.vertical.search import VerticalSettings


def cost_track(request: RouteRequest, aircraft: Aircraft, settings: PlannerSettings,
               model: str, weather: Any, objective: Objective, mass_kg: float,
               vertical: VerticalSettings = VerticalSettings()
               ) -> Tuple[Tuple[Waypoint, ...], LevelPlan]:
    """Return (the 4-D track's waypoints, its LevelPlan over the corridor) of a request."""
    params, tables = kernel_parameters(request, aircraft, model, settings, weather=weather)
    ends = ((request.origin_latitude_deg, request.origin_longitude_deg),
            (request.destination_latitude_deg, request.destination_longitude_deg))
    found = search_corridor(params, tables[L.FIELD], *ends, weather=weather)
    corridor = Corridor(nodes=found.nodes, allowed=found.allowed, reach=found.reach,
                        station_m=found.search_station_m, sub_intervals=found.search_parts)
    wind_mps = (weather.max_wind_speed_mps if weather is not None
                else math.hypot(request.wind_east_mps, request.wind_north_mps))
    for lowest_fl in (vertical.corridor_lowest_fl, vertical.lowest_fl):
        # From the corridor's floor; lower if no level above it can be climbed to.
        levels = search_levels(params, aircraft.ceiling_m, request.vertical.level_rule,
                               lowest_fl, weather)
        try:
            plan = least_cost_levels(params, tables, corridor, levels,
                                     request.vertical.level_rule, mass_kg, objective,
                                     request.vertical.min_step_interval_min,
                                     aircraft.maximum_operating_mach, wind_mps, ends[0])
            break
        except Infeasible:
            if lowest_fl == vertical.lowest_fl:
                raise
    waypoints = tuple(Waypoint(waypoint_name(lat, lon), float(lat), float(lon))
                      for lat, lon in plan.position_deg[1:-1])
    return waypoints, plan
