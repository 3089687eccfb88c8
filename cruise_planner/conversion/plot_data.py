# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Plot data: a recorded bag, a ``plan --json`` file or plan messages turned into plot sets.

A :class:`PlotSet` is one plan to draw: ``models`` ``{earth_model: (Trajectory, Summary or
None)}`` (the physics core's types), the route's ends (:class:`RouteEnds`), a file prefix and
a title; :mod:`cruise_planner.plots` draws it. Messages decoded from a bag (rosbags
dataclasses) and rclpy messages convert alike (same field names); which message is which
comes from its message type in the bag (``interface.RECORDABLE_TOPICS``). No ROS import here.
"""

from dataclasses import dataclass, field, replace
import json
import math
import os
from typing import (Any, Callable, Dict, Iterable, Mapping, Sequence, TYPE_CHECKING,
                    Union)

from cruise_planner import interface
from cruise_planner.conversion.track_geometry import MODEL_COLORS  # noqa: F401 - its name here too
from cruise_planner.physics import geodesy
from cruise_planner.physics.earth import EARTH_RADIUS_M
from cruise_planner.physics.flight_results import FlightProfile, ProfilePoint
from cruise_planner.physics.results import ModelResult, Summary, Trajectory
from cruise_planner.physics.results import TRAJECTORY_FIELDS
import numpy as np

if TYPE_CHECKING:
    from cruise_planner.physics.navlog import NavLogEntry
    from cruise_planner.physics.request import RouteRequest
    from cruise_planner.physics.results import Replay, RoutePlan

TRAJECTORY_TYPE = interface.RECORDABLE_TOPICS[interface.TRAJECTORY_TOPIC]
SUMMARY_TYPE = interface.RECORDABLE_TOPICS[interface.SUMMARY_TOPIC]
NAV_LOG_TYPE = interface.RECORDABLE_TOPICS[interface.NAV_LOG_TOPIC]


@dataclass(frozen=True)
class RouteEnds:
    """
    Origin and destination of a route (degrees); optional names of the route and ends.

    ``waypoints``: the points between them, in order, as (name, latitude_deg, longitude_deg);
    ``airways``: the airway of each leg ('' direct), or empty when not known.
    """

    origin_latitude_deg: float
    origin_longitude_deg: float
    destination_latitude_deg: float
    destination_longitude_deg: float
    name: str = ''
    origin_name: str = ''
    destination_name: str = ''
    waypoints: tuple = ()
    airways: tuple = ()

    def points(self) -> list:
        """Return every point of the route in order: (name, latitude_deg, longitude_deg)."""
        return ([(self.origin_name, self.origin_latitude_deg, self.origin_longitude_deg)]
                + list(self.waypoints)
                + [(self.destination_name, self.destination_latitude_deg,
                    self.destination_longitude_deg)])


@dataclass
class PlotSet:
    """
    One plan to draw: models {name: (Trajectory, Summary or None)}, route, file prefix.

    ``replays``: the plan JSON's ``comparison.replay`` mapping when it has one; ``optimized``
    its ``route.optimized`` (a ``results.OptimizedRoute``) when the track was searched (the
    route is then its ends alone, the track's waypoints being drawn by the optimal map);
    ``profiles`` ``{earth_model: FlightProfile}`` of its complete flights (a plan JSON's
    ``models.<m>.profile``); ``steps`` (at_distance_m, from_fl, to_fl) of the step climbs
    the planner chose (a plan JSON's ``vertical_plan.steps``).
    """

    prefix: str
    models: dict
    route: RouteEnds
    title: str = ''
    replays: object = None
    optimized: object = None
    profiles: dict = field(default_factory=dict)
    steps: tuple = ()


@dataclass(frozen=True)
class ReplayTrack:
    """What the replay figure needs of one replayed plan (a Replay or its JSON form)."""

    model: str
    time_s: np.ndarray
    latitude_deg: np.ndarray
    longitude_deg: np.ndarray
    cross_track_m: np.ndarray
    miss_m: float
    max_deviation_m: float


def replay_tracks(source: Union['RoutePlan', Sequence['Replay'], Dict[str, Any]]) -> list:
    """
    Return the ReplayTracks of a RoutePlan, of a list of Replays or of a JSON mapping.

    The mapping is ``comparison.replay`` of ``cruise-planner plan --json``:
    ``{model: {"miss_m", "max_deviation_m", "track": {series}}}``.
    """
    if hasattr(source, 'replays'):
        source = source.replays
    if isinstance(source, dict):
        # The four series unpacked from a generator: mypy cannot count them.
        return [ReplayTrack(model, *(  # type: ignore[call-arg, arg-type]
            np.asarray(entry['track'][name], dtype=float) for name in (
                'time_s', 'latitude_deg', 'longitude_deg', 'cross_track_m')),
            float(entry['miss_m']), float(entry['max_deviation_m']))
            for model, entry in source.items()]
    return [ReplayTrack(r.model, r.trajectory.time_s, r.trajectory.latitude_deg,
                        r.trajectory.longitude_deg, r.trajectory.cross_track_m, float(r.miss_m),
                        float(r.max_deviation_m)) for r in source]


def split_models(models: Mapping[str, Any]) -> tuple:
    """
    Return ({name: Trajectory}, {name: Summary or None}) of a plan's models.

    ``models`` maps an Earth model to a Trajectory, to a (Trajectory, Summary) pair (as
    :func:`cruise_planner.conversion.plan_json.models_from_dict` returns) or to a
    ModelResult. ValueError for no models or a trajectory of fewer than 2 samples.
    """
    trajectories, summaries = {}, {}
    for name, value in models.items():
        if isinstance(value, (tuple, list)):
            trajectories[name], summaries[name] = value[0], value[1]
        elif isinstance(value, ModelResult):
            trajectories[name], summaries[name] = value.trajectory, value.summary
        else:
            trajectories[name], summaries[name] = value, None
    if not trajectories:
        raise ValueError('no models to draw')
    for name, trajectory in trajectories.items():
        if len(trajectory) < 2:
            raise ValueError(f'model {name!r}: trajectory has {len(trajectory)} samples, '
                             'need at least 2')
    return trajectories, summaries


# --- messages -> physics types ---------------------------------------------------------------

def trajectory_from_message(message: Any) -> Trajectory:
    """Convert a cruise_planner_msgs/Trajectory (rclpy or decoded from a bag) to a Trajectory."""
    return Trajectory(**{name: np.asarray(getattr(message, name), dtype=float).copy()
                         for name in TRAJECTORY_FIELDS})


def summary_from_message(message: Any) -> Summary:
    """Convert a cruise_planner_msgs/RouteSummary (rclpy or from a bag) to a Summary."""
    arrival = message.arrival
    return Summary(
        earth_model=str(message.earth_model), aircraft=str(message.aircraft),
        cruise_altitude_m=float(message.cruise_altitude_m), mach=float(message.mach),
        initial_mass_kg=float(message.initial_mass_kg),
        flight_time_s=float(message.flight_time_s),
        fuel_burned_kg=float(message.fuel_burned_kg),
        ground_distance_m=float(message.ground_distance_m),
        great_circle_distance_m=float(message.great_circle_distance_m),
        geodesic_distance_m=float(message.geodesic_distance_m),
        arrival_latitude_deg=float(arrival.latitude),
        arrival_longitude_deg=float(arrival.longitude),
        arrival_altitude_m=float(arrival.altitude),
        arrival_miss_m=float(message.arrival_miss_m),
        max_abs_cross_track_m=float(message.max_abs_cross_track_m),
        mean_bank_angle_rad=float(message.mean_bank_angle_rad),
        max_abs_bank_angle_rad=float(message.max_abs_bank_angle_rad),
        mean_lift_coefficient=float(message.mean_lift_coefficient),
        mean_drag_coefficient=float(message.mean_drag_coefficient),
        mean_airspeed_mps=float(message.mean_airspeed_mps),
        mean_ground_speed_mps=float(message.mean_ground_speed_mps),
        mean_true_airspeed_mps=float(message.mean_true_airspeed_mps),
        mean_wind_component_mps=float(message.mean_wind_component_mps),
        max_thrust_fraction=float(message.max_thrust_fraction),
        integrator=str(message.integrator), step_count=int(message.step_count),
        compute_time_s=float(message.compute_time_s))


# --- the route's ends -------------------------------------------------------------------------

def route_from_request(request: Union['RouteRequest', Dict[str, Any]],
                       name: str = '') -> RouteEnds:
    """
    Return the route of a RouteRequest or of its JSON mapping (plan_json.route_to_dict).

    The ends' names are the request's unless they are the generic ``origin`` /
    ``destination``; the waypoints are the request's (the JSON's ``waypoints`` less its ends).
    """
    if isinstance(request, dict):
        get: Callable[[str], Any] = request.get
        points = [(str(p['name']), float(p['latitude_deg']), float(p['longitude_deg']))
                  for p in request.get('waypoints') or []][1:-1]
        airways = [str(p.get('airway', '')) for p in request.get('waypoints') or []][1:]
    else:
        def get(key: str) -> Any:
            return getattr(request, key, '')
        points = [(w.name, float(w.latitude_deg), float(w.longitude_deg))
                  for w in request.waypoints]
        airways = [getattr(w, 'airway', '') for w in request.waypoints] + ['']
    origin_name, destination_name = str(get('origin_name') or ''), str(
        get('destination_name') or '')
    return RouteEnds(float(get('origin_latitude_deg')), float(get('origin_longitude_deg')),
                     float(get('destination_latitude_deg')),
                     float(get('destination_longitude_deg')),
                     name or str(get('route_id') or ''),
                     '' if origin_name == 'origin' else origin_name,
                     '' if destination_name == 'destination' else destination_name,
                     tuple(points), tuple(airways) if any(airways) else ())


def route_from_trajectories(models: Mapping[str, Any], name: str = '') -> RouteEnds:
    """
    Reconstruct the route's ends from the trajectories alone (e.g. from a bag).

    The origin is the first sample; every model starts on the great-circle course, so the
    destination lies along that initial course at the route's length (the distance to go
    at departure, or the summary's great-circle distance), on the sphere.
    """
    trajectories, summaries = split_models(models)
    model = next(iter(trajectories))
    trajectory = trajectories[model]
    lat0 = math.radians(float(trajectory.latitude_deg[0]))
    lon0 = math.radians(float(trajectory.longitude_deg[0]))
    summary = summaries[model]
    length_m = (summary.great_circle_distance_m if summary is not None
                else float(trajectory.distance_to_go_m[0]))
    course = float(trajectory.course_rad[0])
    angle = length_m / EARTH_RADIUS_M
    east = np.array([-math.sin(lon0), math.cos(lon0), 0.0])
    north = np.array([-math.sin(lat0) * math.cos(lon0), -math.sin(lat0) * math.sin(lon0),
                      math.cos(lat0)])
    direction = math.sin(course) * east + math.cos(course) * north
    point = math.cos(angle) * geodesy.unit_vector(lat0, lon0) + math.sin(angle) * direction
    return RouteEnds(math.degrees(lat0), math.degrees(lon0),
                     math.degrees(math.asin(max(-1.0, min(1.0, point[2])))),
                     math.degrees(math.atan2(point[1], point[0])), name)


def with_place_names(route: RouteEnds, tolerance_m: float = 1000.0) -> RouteEnds:
    """
    Return route with the names of its ends from config/routes.yaml, where they match.

    A configured route whose origin and destination both lie within tolerance_m of route's
    gives the names (e.g. Zagreb, London). Names already set, or no match: route unchanged.
    """
    if route.origin_name or route.destination_name:
        return route
    try:
        from cruise_planner import config
        routes, _ = config.load_routes()
    except (OSError, KeyError, TypeError, ValueError, ImportError):
        return route
    for name, known in routes.items():
        apart = [geodesy.great_circle_distance_m(*place.position_deg, lat, lon)
                 for place, lat, lon in (
                     (known.origin, route.origin_latitude_deg, route.origin_longitude_deg),
                     (known.destination, route.destination_latitude_deg,
                      route.destination_longitude_deg))]
        if max(apart) <= tolerance_m:
            return replace(route, name=route.name or name, origin_name=known.origin.name,
                           destination_name=known.destination.name)
    return route


# --- sources: JSON, messages, bags -----------------------------------------------------------

def _wind_text(east, north):
    if not east and not north:
        return 'no wind'
    return f'wind {math.hypot(east, north):.0f} m/s toward ({east:+.0f} E, {north:+.0f} N)'


def load_plan_json(path: Union[str, 'os.PathLike[str]']) -> list:
    """Read the plot set of a ``cruise-planner plan --json`` file (one set, no prefix)."""
    from cruise_planner.conversion.plan_json import models_from_dict
    with open(path, encoding='utf-8') as stream:
        data = json.load(stream)
    if not isinstance(data, dict) or 'models' not in data:
        raise ValueError(f'{path}: not the JSON form of a plan (no "models" key)')
    models = models_from_dict(data)
    request = data.get('route')
    optimized = None
    if request and request.get('optimized'):
        from cruise_planner.physics.results import OptimizedRoute
        optimized = OptimizedRoute.from_dict(request['optimized'])
        if optimized.waypoints:
            request = dict(request, waypoints=[request['waypoints'][0],
                                               request['waypoints'][-1]])
    if request:
        route = route_from_request(request)
        wind = _wind_text(request.get('wind_east_mps', 0.0), request.get('wind_north_mps', 0.0))
        title = f'{route.name} ({wind})' if route.name else wind
    else:
        route = route_from_trajectories(models)
        title = ''
    replays = data.get('comparison', {}).get('replay') or None
    profiles = {name: profile_from_dict(entry['profile'])
                for name, entry in data['models'].items() if entry.get('profile')}
    steps = tuple((step['at_distance_m'], step['from_fl'], step['to_fl'])
                  for step in (data.get('vertical_plan') or {}).get('steps', ()))
    return [PlotSet('', models, route, title, replays, optimized, profiles, steps)]


def profile_from_dict(data: Mapping[str, Any]) -> FlightProfile:
    """Return the FlightProfile of a plan JSON's ``models.<m>.profile`` (its as_dict)."""
    return FlightProfile(**{**data, 'top_of_climb': ProfilePoint(**data['top_of_climb']),
                            'top_of_descent': ProfilePoint(**data['top_of_descent'])})


def plan_sets_from_messages(trajectories: Iterable[Any], summaries: Iterable[Any] = (),
                            nav_logs: Iterable[Any] = ()) -> list:
    """
    Group Trajectory, RouteSummary and NavLog messages into plot sets, one per route_id.

    Messages are taken in order; a later plan of the same route_id and model replaces an
    earlier one. Each set's prefix is '<route_id>_'. A route's nav log gives its points and
    their names (else the ends are reconstructed from the trajectories).
    """
    routes = {}
    for message in nav_logs:
        if len(message.legs):
            routes[str(message.route_id)] = route_from_nav_log(
                nav_log_from_message(message), str(message.route_id))
    groups: dict = {}
    for message in trajectories:
        groups.setdefault(str(message.route_id), {})[str(message.earth_model)] = [
            trajectory_from_message(message), None]
    for message in summaries:
        entry = groups.get(str(message.route_id), {}).get(str(message.earth_model))
        if entry is not None:
            entry[1] = summary_from_message(message)
    sets = []
    for route_id, models in groups.items():
        models = {name: tuple(value) for name, value in models.items()}
        title = route_id
        summary = next((value[1] for value in models.values() if value[1] is not None), None)
        if summary is not None:
            title += (f', {summary.aircraft.upper()}, {summary.cruise_altitude_m:g} m, '
                      f'Mach {summary.mach:g}')
        route = routes.get(route_id) or route_from_trajectories(models, route_id)
        sets.append(PlotSet(f'{route_id}_', models, route, title))
    return sets


def load_bag(path: Union[str, 'os.PathLike[str]']) -> list:
    """Read the plot sets of a bag recorded by the logger node (one set per route_id)."""
    from cruise_planner.recording.bag_reader import read_recorded
    by_type: Dict[str, list] = {TRAJECTORY_TYPE: [], SUMMARY_TYPE: [], NAV_LOG_TYPE: []}
    for _, msgtype, _, message in read_recorded(path):
        if msgtype in by_type:
            by_type[msgtype].append(message)
    if not by_type[TRAJECTORY_TYPE]:
        raise ValueError(f'{path}: the bag holds no Trajectory messages')
    return plan_sets_from_messages(by_type[TRAJECTORY_TYPE], by_type[SUMMARY_TYPE],
                                   by_type[NAV_LOG_TYPE])


def load_source(path: Union[str, 'os.PathLike[str]']) -> list:
    """Read the plot sets of a plan JSON file or of a recorded bag (directory or .mcap)."""
    if not os.path.exists(path):
        raise FileNotFoundError(f'{path}: no such file or directory')
    if os.path.isfile(path) and not str(path).endswith('.mcap'):
        return load_plan_json(path)
    return load_bag(path)


def nav_log_from_message(message: Any) -> list:
    """Convert a cruise_planner_msgs/NavLog (rclpy or from a bag) to physics NavLogEntry."""
    from cruise_planner.physics.navlog import NAV_LOG_NUMBERS, NavLogEntry
    return [NavLogEntry(from_name=str(leg.from_id), to_name=str(leg.to_id),
                        from_latitude_deg=float(leg.from_position.latitude),
                        from_longitude_deg=float(leg.from_position.longitude),
                        to_latitude_deg=float(leg.to_position.latitude),
                        to_longitude_deg=float(leg.to_position.longitude),
                        **{name: float(getattr(leg, name)) for name in NAV_LOG_NUMBERS})
            for leg in message.legs]


def route_from_nav_log(entries: Sequence['NavLogEntry'], name: str = '') -> RouteEnds:
    """Return the route of a navigation log (NavLogEntry list): its points and their names."""
    first, last = entries[0], entries[-1]
    return RouteEnds(first.from_latitude_deg, first.from_longitude_deg, last.to_latitude_deg,
                     last.to_longitude_deg, name, first.from_name, last.to_name,
                     tuple((e.to_name, e.to_latitude_deg, e.to_longitude_deg)
                           for e in entries[:-1]))
