# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The vertical plan flown: the chosen levels as a route's step climbs, and the fixed level beside.

:func:`choose_levels` searches the levels along the route's track (the origin, the
waypoints -- the request's or the searched track's -- and the destination) and returns the
request to fly: its cruise altitude the first chosen level, a waypoint at every step climb's
station with the new level (the route's step-climb mechanism: ``route.leg_levels``), its
levels fixed. The equations of motion fly it (``planner.plan``), complete flight included
(the top of climb at the first chosen level). :func:`vertical_plan` measures the flown plan
and the request's own fixed level and Mach flown the same way: the :class:`VerticalPlan`.

The objective follows the route objective: ``time`` the flight time, ``fuel`` the fuel,
otherwise fuel + CI x time (the request's cost index, kg/min; 0 without one). With a cost
index the stages fly ECON Mach (``physics.econ``), else the request's Mach.
"""

from dataclasses import dataclass, replace
import math
from typing import Any, Callable, Dict, List, Optional, Sequence, Tuple

from cruise_planner.physics import layout as L
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.flight_levels import altitude_flight_level
from cruise_planner.physics.flight_levels import level_altitude_m
from cruise_planner.physics.packing import kernel_parameters
from cruise_planner.physics.request import COST_OBJECTIVE
from cruise_planner.physics.request import GREAT_CIRCLE
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.request import SEARCH_OBJECTIVES
from cruise_planner.physics.request import Waypoint
from cruise_planner.physics.route_search.naming import waypoint_name
from cruise_planner.physics.settings import PlannerSettings
from cruise_planner.physics.vertical.lateral import cost_track
from cruise_planner.physics.vertical.request import FIXED_LEVELS
from cruise_planner.physics.vertical.search import chain_corridor
from cruise_planner.physics.vertical.search import least_cost_levels
from cruise_planner.physics.vertical.search import LevelPlan
from cruise_planner.physics.vertical.search import Objective
from cruise_planner.physics.vertical.search import search_levels
from cruise_planner.physics.vertical.search import VerticalSettings
import numpy as np


def cost_index_of(request: RouteRequest) -> Optional[float]:
    """Return the request's cost index (kg/min), None when it gives none (a fixed Mach)."""
    value = request.cost_index_kg_per_min
    return None if value is None else float(value)


def objective_of(request: RouteRequest) -> Objective:
    """Return the search's objective of a request (module docstring)."""
    cost_index = cost_index_of(request)
    ci_kg_s = 0.0 if cost_index is None else cost_index / 60.0
    econ = cost_index is not None
    if request.route_objective == 'time':
        return Objective(0.0, 1.0, ci_kg_s, econ)
    if request.route_objective == 'fuel':
        return Objective(1.0, 0.0, ci_kg_s, econ)
    return Objective(1.0, ci_kg_s, ci_kg_s, econ)


def fixed_levels(request: RouteRequest) -> RouteRequest:
    """Return the request with its levels as given (no search of them)."""
    return replace(request, vertical=replace(request.vertical, cruise_levels=FIXED_LEVELS))


def _waypoints(request: RouteRequest) -> List[Waypoint]:
    return [w if isinstance(w, Waypoint) else Waypoint(**w) for w in request.waypoints]


def _initial_level(request: RouteRequest) -> Optional[int]:
    """Return the level the request fixes at the start: its altitude, if the caller gave it."""
    if not request.vertical.altitude_given:
        return None
    return int(round(altitude_flight_level(request.cruise_altitude_m) / 10.0)) * 10


def choose_levels(request: RouteRequest, aircraft: Aircraft, settings: PlannerSettings,
                  model: str, weather: Any = None, objective: Optional[Objective] = None,
                  vertical: VerticalSettings = VerticalSettings(),
                  start_mass_kg: Optional[float] = None, below_fl: Optional[int] = None,
                  extra_reserve: float = 0.0
                  ) -> Tuple[RouteRequest, LevelPlan]:
    """
    Search the request's levels along its track in ``model``; (the request to fly, the plan).

    A waypoint's own level wins from that waypoint on (until the next step); the caller's
    cruise altitude (``vertical.altitude_given``) wins as the initial level. ``objective``:
    the request's (``objective_of``) when None. ``start_mass_kg``: the mass the search
    starts with (None: the request's); ``below_fl``: the first level must be below it;
    ``extra_reserve``: a fraction of the thrust the search leaves unused besides the
    guidance's reserve.
    """
    params, tables = kernel_parameters(request, aircraft, model, settings, weather=weather)
    params[L.P_THRUST_RESERVE] += extra_reserve
    waypoints = _waypoints(request)
    points = ([(request.origin_latitude_deg, request.origin_longitude_deg)]
              + [(w.latitude_deg, w.longitude_deg) for w in waypoints]
              + [(request.destination_latitude_deg, request.destination_longitude_deg)])
    corridor, point_station = chain_corridor(params, tables[L.FIELD], points, vertical)
    initial_fl = _initial_level(request)
    given = {index: int(round(altitude_flight_level(w.altitude_m) / 10.0)) * 10
             for index, w in enumerate(waypoints) if w.altitude_m is not None}
    lowest = min([vertical.lowest_fl, *given.values()]
                 + ([] if initial_fl is None else [initial_fl]))
    levels = search_levels(params, aircraft.ceiling_m, request.vertical.level_rule, lowest,
                           weather)
    levels = sorted(set(levels) | set(given.values())
                    | (set() if initial_fl is None else {initial_fl}))
    forced = np.full(len(corridor.station_m), -1, dtype=np.int64)
    for index, level in given.items():
        forced[point_station[index + 1]] = levels.index(level)
    wind_mps = (weather.max_wind_speed_mps if weather is not None
                else math.hypot(request.wind_east_mps, request.wind_north_mps))
    plan = least_cost_levels(
        params, tables, corridor, levels, request.vertical.level_rule,
        request.mass_kg if start_mass_kg is None else start_mass_kg,
        objective or objective_of(request), request.vertical.min_step_interval_min,
        aircraft.maximum_operating_mach, wind_mps, points[0], initial_fl, forced, below_fl)
    return _flown_request(request, waypoints, plan, point_station), plan


def _flown_request(request, waypoints, plan, point_station):
    """Return the request flying a LevelPlan: steps as waypoints with their levels, fixed."""
    by_station = {station: index for index, station in enumerate(point_station[1:-1])}
    levels = plan.flight_level
    flown = []
    for k in range(1, len(plan.station_m) - 1):
        to_fl = int(levels[k + 1]) if levels[k + 1] != levels[k] else None
        if k in by_station:
            waypoint = waypoints[by_station[k]]
            if to_fl is not None and waypoint.altitude_m is None:
                waypoint = replace(waypoint, altitude_m=level_altitude_m(to_fl))
            flown.append(waypoint)
        elif to_fl is not None:
            lat, lon = plan.position_deg[k]
            flown.append(Waypoint(waypoint_name(lat, lon), float(lat), float(lon),
                                  altitude_m=level_altitude_m(to_fl)))
    altitude_m = (request.cruise_altitude_m if request.vertical.altitude_given
                  else level_altitude_m(int(levels[0])))
    return fixed_levels(replace(request, cruise_altitude_m=altitude_m, waypoints=tuple(flown)))


def plan_auto_levels(request: RouteRequest, aircraft: Aircraft, settings: PlannerSettings,
                     weather: Any, plan_fn: Callable[..., Any], models: Tuple[str, str],
                     progress: Any = None, replays: bool = True) -> Any:
    """
    Plan a request whose levels the planner chooses: the RoutePlan, with ``vertical`` set.

    ``plan_fn`` is ``planner.plan``; ``models`` (the model searched in, the model compared:
    ``planner.search_models``). The request's fixed level and Mach are flown first (with a
    route objective, that is the lateral search and its track: the levels are then chosen
    along that track), then the chosen levels.
    """
    searched_in, compared = models
    objective = objective_of(request)
    fixed = _fixed_mach(fixed_levels(request))
    if request.route_objective == COST_OBJECTIVE:
        return _plan_cost(request, aircraft, settings, weather, plan_fn, models, objective,
                          progress, replays)
    try:
        reference = plan_fn(fixed, aircraft, settings, weather, progress, replays=False)
    except Infeasible:
        # The request's own level cannot be flown (the thrust): nothing to compare with.
        reference = None
    base = request
    if request.route_objective in SEARCH_OBJECTIVES:
        if reference is None:
            # The track is searched at the first level chosen along the great circle.
            first = choose_levels(replace(request, route_objective=GREAT_CIRCLE), aircraft,
                                  settings, searched_in, weather, objective)[0]
            track = plan_fn(replace(fixed, cruise_altitude_m=first.cruise_altitude_m),
                            aircraft, settings, weather, progress, replays=False)
        base = replace(request, waypoints=(reference or track).request.waypoints,
                       route_objective=GREAT_CIRCLE)
    result, levels = _fly_chosen(base, aircraft, settings, weather, plan_fn, searched_in,
                                 objective, _takeoff_mass_kg(reference, compared), progress,
                                 replays)
    if request.route_objective in SEARCH_OBJECTIVES:
        result.optimized = (reference or track).optimized
    result.vertical = vertical_plan(request, levels, result.model(compared).summary,
                                    None if reference is None
                                    else reference.model(compared).summary)
    return result


def _plan_cost(request, aircraft, settings, weather, plan_fn, models, objective, progress,
               replays):
    """
    Plan the objective ``cost``: the 4-D track (``lateral.cost_track``), its levels, flown.

    Beside it the request's own level and Mach on the least-fuel lateral track (``fuel``),
    or the great circle without a field.
    """
    searched_in, compared = models
    fixed = _fixed_mach(fixed_levels(replace(
        request, route_objective='fuel' if weather is not None else GREAT_CIRCLE)))
    try:
        reference = plan_fn(fixed, aircraft, settings, weather, progress, replays=False)
    except Infeasible:
        reference = None
    mass_kg = _takeoff_mass_kg(reference, compared) or request.mass_kg
    base = replace(request, route_objective=GREAT_CIRCLE)
    if weather is not None:
        waypoints, _ = cost_track(request, aircraft, settings, searched_in, weather, objective,
                                  mass_kg)
        base = replace(base, waypoints=waypoints)
    result, levels = _fly_chosen(base, aircraft, settings, weather, plan_fn, searched_in,
                                 objective, mass_kg, progress, replays)
    result.vertical = vertical_plan(request, levels, result.model(compared).summary,
                                    None if reference is None
                                    else reference.model(compared).summary)
    return result


#: The chosen plan is searched again at most this many times when its flight finds it
#: infeasible: a complete flight's climb that cannot reach the first level (the search's
#: climb rate is the start mass's estimate), or a thrust required above the available (the
#: flight's accelerations in changing wind need more than level flight's drag): the first
#: level lowered, or the search's thrust reserve raised by ``_RESERVE_STEP``.
_RETRIES = 3
_RESERVE_STEP = 0.02


def _fly_chosen(base, aircraft, settings, weather, plan_fn, model, objective, mass_kg,
                progress, replays):
    """Return (the chosen levels' RoutePlan, their LevelPlan) as flown."""
    below_fl = None
    reserve = 0.0
    failure = None
    for attempt in range(_RETRIES + 1):
        try:
            flown_request, levels = choose_levels(base, aircraft, settings, model, weather,
                                                  objective, start_mass_kg=mass_kg,
                                                  below_fl=below_fl, extra_reserve=reserve)
        except Infeasible:
            # Nothing left to choose after a flight's failure: that failure is the answer.
            if failure is None:
                raise
            raise failure from None
        try:
            return plan_fn(flown_request, aircraft, settings, weather, progress,
                           replays), levels
        except Infeasible as error:
            failure = error
            if attempt == _RETRIES:
                raise
            if 'thrust required' in str(error):
                reserve += _RESERVE_STEP
            elif error.field == 'cruise_altitude_m' and not base.vertical.altitude_given:
                below_fl = int(levels.flight_level[0])
            else:
                raise
    raise AssertionError('unreachable')


def _takeoff_mass_kg(reference: Any, model: str) -> Optional[float]:
    """Return a complete flight's take-off mass (the fuel plan's), None for a cruise."""
    if reference is None:
        return None
    fuel_plan = reference.model(model).fuel_plan
    return None if fuel_plan is None else float(fuel_plan.takeoff_mass_kg)


def _fixed_mach(request: RouteRequest) -> RouteRequest:
    """Return the request at its own Mach: without its cost index (no ECON)."""
    if cost_index_of(request) is None:
        return request
    return replace(request, cost_index_kg_per_min=None)


@dataclass(frozen=True)
class FlownCost:
    """A flown plan's cost: fuel + CI x time (kg), its time and fuel, and its first level."""

    flight_level: float
    mach: float
    cost_kg_equivalent: float
    time_s: float
    fuel_kg: float


@dataclass(frozen=True)
class VerticalPlan:
    """
    The chosen vertical plan as flown, and the request's fixed level and Mach beside it.

    ``levels``: (from_m, to_m, flight_level, mach) of each stretch at one level (distances
    along the route; the Mach the search chose there, its first stage's);
    ``steps``: (at_distance_m, from_fl, to_fl) of each step climb; ``flown``: the chosen
    plan's cost as flown by the equations of motion; ``predicted_cost_kg``: the search's
    prediction of its cruise; ``fixed``: the request's own level and Mach flown.
    """

    cost_index: float
    objective: str
    level_rule: str
    levels: Tuple[Tuple[float, float, int, float], ...]
    steps: Tuple[Tuple[float, int, int], ...]
    flown: FlownCost
    predicted_cost_kg: float
    fixed: Optional[FlownCost]

    def as_dict(self) -> Dict[str, Any]:
        """Return the JSON form: ``vertical_plan`` and, beside it, ``fixed_level_plan``."""
        data = {
            'cost_index': self.cost_index, 'objective': self.objective,
            'level_rule': self.level_rule,
            'levels': [{'from_m': a, 'to_m': b, 'flight_level': fl, 'mach': mach}
                       for a, b, fl, mach in self.levels],
            'steps': [{'at_distance_m': at, 'from_fl': a, 'to_fl': b}
                      for at, a, b in self.steps],
            'cost_kg_equivalent': self.flown.cost_kg_equivalent, 'time_s': self.flown.time_s,
            'fuel_kg': self.flown.fuel_kg, 'predicted_cost_kg': self.predicted_cost_kg}
        fixed = None
        if self.fixed is not None:
            fixed = {'cost_index': self.cost_index,
                     'levels': [{'from_m': 0.0, 'to_m': self.levels[-1][1] if self.levels
                                 else 0.0, 'flight_level': self.fixed.flight_level,
                                 'mach': self.fixed.mach}],
                     'steps': [], 'cost_kg_equivalent': self.fixed.cost_kg_equivalent,
                     'time_s': self.fixed.time_s, 'fuel_kg': self.fixed.fuel_kg,
                     'saving_kg_equivalent': self.fixed.cost_kg_equivalent
                     - self.flown.cost_kg_equivalent}
        return {'vertical_plan': data, 'fixed_level_plan': fixed}


def level_stretches(plan: LevelPlan) -> Tuple[Tuple[float, float, int, float], ...]:
    """Return (from_m, to_m, flight_level, mach) of each stretch of a LevelPlan at one level."""
    out: List[Tuple[float, float, int, float]] = []
    start = 0
    for k in range(1, len(plan.flight_level)):
        last = k == len(plan.flight_level) - 1
        if last or plan.flight_level[k + 1] != plan.flight_level[k]:
            out.append((float(plan.station_m[start]), float(plan.station_m[k]),
                        int(plan.flight_level[k]), float(plan.mach[start + 1])))
            start = k
    return tuple(out)


def flown_cost(summary: Any, cost_index: float, objective: Objective, altitude_m: float,
               mach: float) -> FlownCost:
    """Return the FlownCost of a flown plan's summary at a cost index (kg/min)."""
    time_s, fuel_kg = float(summary.flight_time_s), float(summary.fuel_burned_kg)
    cost = objective.w_fuel * fuel_kg + objective.w_time * time_s
    return FlownCost(altitude_flight_level(altitude_m), mach, cost, time_s, fuel_kg)


def vertical_plan(request: RouteRequest, plan: LevelPlan, flown_summary: Any,
                  fixed_summary: Optional[Any]) -> VerticalPlan:
    """Return the VerticalPlan of a chosen plan's flight and the request's fixed one."""
    objective = objective_of(request)
    cost_index = cost_index_of(request) or 0.0
    fixed = None
    if fixed_summary is not None:
        fixed = flown_cost(fixed_summary, cost_index, objective, request.cruise_altitude_m,
                           request.mach)
    stretches = level_stretches(plan)
    flown = flown_cost(flown_summary, cost_index, objective,
                       level_altitude_m(int(plan.flight_level[0])), stretches[0][3])
    return VerticalPlan(cost_index=cost_index, objective=request.route_objective,
                        level_rule=request.vertical.level_rule, levels=stretches,
                        steps=tuple(plan.steps()), flown=flown,
                        predicted_cost_kg=plan.cost_kg, fixed=fixed)


def step_points(steps: Sequence[Tuple[float, int, int]]) -> List[float]:
    """Return the distances (m) of a plan's step climbs (the figure marks them)."""
    return [at_m for at_m, _, _ in steps]
