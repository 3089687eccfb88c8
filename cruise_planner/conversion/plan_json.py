# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The JSON form of a plan (``cruise-planner plan --json``) and its reading back.

Shape: ``{"route": {...}, "models": {"<model>": {"summary": {...}, "nav_log": [{...}],
"trajectory": {"<series>": [...]}}}, "comparison": {"<other>_vs_<reference>": {...}},
"notes": [...], "unavailable_series": [...]}``; ``route.waypoints`` lists every point of the
route (:func:`route_to_dict`), ``nav_log`` one entry per leg (``physics.navlog``: ``from``,
``to``, ``distance_m``, ``initial_course_deg``, ...). A series the aircraft's model cannot
give (the elevator of an OpenAP type: NaN in the plan) is a list of nulls, since JSON has no
NaN; ``notes`` say why. ``route.route_string`` is the route as ICAO field-15 text, its airways
collapsed (``navdata.route_text``); each waypoint and nav-log leg has its ``airway`` ('': DCT).
When the plan has replays in the rotating-ellipsoid world (``rotating_ellipsoid`` was requested
with other models), ``comparison`` also holds ``"replay": {"<model>": {"miss_m",
"max_deviation_m", "end_cross_track_m", "end_along_track_to_go_m", "flight_time_s", "track":
{"time_s", "latitude_deg", "longitude_deg", "cross_track_m"}}}``.
A plan with a route objective has ``route.optimized`` (``OptimizedRoute.as_dict``:
``objective``, ``earth_model``, the track's ``waypoints``, ``great_circle_time_s`` and
``great_circle_fuel_kg`` of the great-circle plan through the same field, ``saving_s``,
``saving_kg``, the search's ``predicted_*`` figures, ``corridor_half_width_m``,
``search_time_s``); its ``route_objective`` is the objective asked, ``via`` and
``waypoints`` the track flown.
A plan whose levels the planner chose (``--levels auto``) has ``vertical_plan`` and, beside
it, ``fixed_level_plan`` (the request's own level and Mach flown; null if it cannot be):
``physics.vertical.plan.VerticalPlan.as_dict``, docs/vertical-plan.md.
A complete flight (``route.flight_profile`` ``complete``, with ``route.whole_flight``) has per
model ``fuel_plan`` (``FuelPlan.as_dict``: taxi, trip, contingency, alternate, final reserve,
extra and block fuel, the masses, ``limits`` {name: {value_kg, limit_kg, margin_kg}},
``iterations``) and ``profile`` (``FlightProfile.as_dict``: ``top_of_climb`` and
``top_of_descent`` {distance_m, time_s, altitude_m, fuel_kg}, fuel per phase, the speeds,
``holding_speed_mps``).
A plan with a cost index (``route.cost_index_kg_per_min``) has per model ``cost_index``
(``CostIndexSummary.as_dict``: the cost index, the cruise's ECON Mach mean/min/max, fuel,
time and ``cost_kg`` = fuel + CI x time).
"""

from dataclasses import asdict
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, TYPE_CHECKING

from cruise_planner.navdata.route_text import request_route_string
from cruise_planner.physics.cost_index_summary import cost_index_summary
from cruise_planner.physics.navlog import NavLogEntry
from cruise_planner.physics.navlog import TOP_OF_CLIMB
from cruise_planner.physics.navlog import TOP_OF_DESCENT
from cruise_planner.physics.results import Summary
from cruise_planner.physics.results import Trajectory
from cruise_planner.physics.route import route_points
from cruise_planner.physics.vertical.request import VerticalRequest

if TYPE_CHECKING:
    from cruise_planner.physics.request import RouteRequest
    from cruise_planner.physics.results import ModelResult
    from cruise_planner.physics.results import RoutePlan


def route_to_dict(request: 'RouteRequest') -> Dict[str, Any]:
    """
    Return the request as a JSON-ready mapping.

    ``waypoints`` is every point of the route in order, origin and destination included, each
    ``{"name", "latitude_deg", "longitude_deg"}``; ``via`` the request's waypoints with their
    level changes (``altitude_m``, ``mach``: null keeps the level).
    """
    data = asdict(request)
    if request.flight_profile == 'cruise':
        # A cruise's JSON stays what it was: the whole flight's fields do not apply.
        del data['flight_profile'], data['whole_flight']
    if request.cost_index_kg_per_min is None:
        del data['cost_index_kg_per_min']     # a fixed-Mach plan's JSON stays what it was
    if request.vertical == VerticalRequest():
        del data['vertical']          # nor does a plan of fixed levels by the defaults
    data['earth_models'] = list(request.earth_models)
    data['via'] = data.pop('waypoints')
    airways = leg_airways(request)
    data['waypoints'] = [{'name': point.name, 'latitude_deg': point.latitude_deg,
                          'longitude_deg': point.longitude_deg, 'airway': airway}
                         for point, airway in zip(route_points(request), [''] + airways)]
    data['route_string'] = request_route_string(request)
    return data


def leg_airways(request: 'RouteRequest') -> List[str]:
    """Return the airway of each leg ('': DCT): leg k ends at waypoint k, the last one DCT."""
    return [str(getattr(w, 'airway', '') if not isinstance(w, dict) else w.get('airway', ''))
            for w in request.waypoints] + ['']


#: Names of a complete flight's profile points in its nav log.
PROFILE_POINT_NAMES = (TOP_OF_CLIMB, TOP_OF_DESCENT)

#: Key of the replays in the JSON's ``comparison`` mapping (model pairs are "<a>_vs_<b>").
REPLAY_KEY = 'replay'


def _trajectory_dict(trajectory, unavailable_series):
    data = trajectory.as_dict()
    for name in unavailable_series:
        data[name] = [None] * len(trajectory)
    return data


def row_airways(nav_log: Sequence[NavLogEntry], airways: Sequence[str]) -> List[str]:
    """
    Return the airway of each nav-log row from the airway of each leg (:func:`leg_airways`).

    A complete flight's rows that end at its top of climb or of descent (and the rows after
    them) are parts of one leg, and fly its airway.
    """
    rows, leg = [], 0
    for entry in nav_log:
        rows.append(airways[min(leg, len(airways) - 1)] if airways else '')
        if entry.to_name not in PROFILE_POINT_NAMES:
            leg += 1
    return rows


def _model_dict(result: 'ModelResult', unavailable_series, airways: Sequence[str],
                cost_index: Optional[float] = None) -> Dict[str, Any]:
    # One model's entry; a complete flight's has its fuel plan and vertical profile too, a
    # plan with a cost index its ECON figures.
    data = {'summary': result.summary.as_dict(),
            'nav_log': [dict(entry.as_dict(), airway=airway) for entry, airway in zip(
                result.nav_log, row_airways(result.nav_log, airways))],
            'trajectory': _trajectory_dict(result.trajectory, unavailable_series)}
    if result.fuel_plan is not None:
        data['fuel_plan'] = result.fuel_plan.as_dict()
    if result.profile is not None:
        data['profile'] = result.profile.as_dict()
    if cost_index is not None:
        data['cost_index'] = cost_index_summary(result, cost_index).as_dict()
    return data


def plan_to_dict(route_plan: 'RoutePlan') -> Dict[str, Any]:
    """Return a RoutePlan as a JSON-ready mapping (no NaN: unavailable series are nulls)."""
    comparison = {f'{c.other_model}_vs_{c.reference_model}': c.as_dict()
                  for c in route_plan.comparisons}
    if route_plan.replays:
        comparison[REPLAY_KEY] = {replay.model: replay.as_dict()
                                  for replay in route_plan.replays}
    route = route_to_dict(route_plan.request)
    if route_plan.optimized is not None:
        route['route_objective'] = route_plan.optimized.objective
        route['optimized'] = route_plan.optimized.as_dict()
    data = {
        'route': route,
        'models': {result.earth_model: _model_dict(
            result, route_plan.unavailable_series, leg_airways(route_plan.request),
            route_plan.request.cost_index_kg_per_min) for result in route_plan.models},
        'comparison': comparison,
        'notes': list(route_plan.notes),
        'unavailable_series': list(route_plan.unavailable_series),
    }
    if route_plan.vertical is not None:
        # The chosen levels ('vertical_plan') and the request's own beside them.
        data.update(route_plan.vertical.as_dict())
    return data


def models_from_dict(data: Mapping[str, Any]) -> Dict[str, Tuple[Trajectory, Summary]]:
    """Return {model: (Trajectory, Summary)} from a mapping made by plan_to_dict (null: NaN)."""
    return {name: (Trajectory.from_dict(entry['trajectory']), Summary.from_dict(entry['summary']))
            for name, entry in data['models'].items()}


def nav_logs_from_dict(data: Mapping[str, Any]) -> Dict[str, List[NavLogEntry]]:
    """Return {model: [NavLogEntry]} from a mapping made by plan_to_dict (positions from route)."""
    points = [(p['latitude_deg'], p['longitude_deg'])
              for p in data.get('route', {}).get('waypoints', [])]
    logs = {}
    for name, entry in data['models'].items():
        legs = entry.get('nav_log', [])
        ends = (list(zip(points[:-1], points[1:])) if len(points) == len(legs) + 1
                else [None] * len(legs))
        logs[name] = [NavLogEntry.from_dict(leg, positions)
                      for leg, positions in zip(legs, ends)]
    return logs
