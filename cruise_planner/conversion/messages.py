# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Conversion between cruise_planner_msgs messages and the physics core's plain types.

No node and no I/O here. A PlanRoute request (service request or action goal: the same
fields) becomes :class:`~cruise_planner.resolver.RequestInputs` (zero or empty means "not
given"); a :class:`RoutePlan` becomes Trajectory / HeadingProfile / RouteSummary /
ModelComparison messages and one nav_msgs/Path per model; an Aircraft an AircraftType
(ListAircraft); a model's navigation log a NavLog; a route search's outcome an
OptimizedRoute; a weather directory's
:class:`~cruise_planner.weather.cache.WeatherInfo` list becomes a ListWeather response.

Two fast paths, each tested equal to the readable form: float64[] fields are filled from
``ndarray.tobytes()`` through ``array.array('d', ...)``, and nav_msgs/Path is written as CDR
bytes (:func:`path_cdr`, equal to serialising :func:`path_msg`) for ``publish(bytes)``; why
and what they save is in docs/design-notes.md.
"""

import array
import struct
from typing import Any, Iterable, Mapping, Optional, Sequence, TYPE_CHECKING, Union

from builtin_interfaces.msg import Duration, Time
from cruise_planner.conversion.plan_json import leg_airways
from cruise_planner.conversion.whole_flight_messages import add_whole_flight
from cruise_planner.conversion.whole_flight_messages import whole_flight_inputs
from cruise_planner.interface import ErrorCode
from cruise_planner.interface import NOTES_SEPARATOR
from cruise_planner.navdata.route_text import request_route_string
from cruise_planner.physics import TRAJECTORY_FIELDS
from cruise_planner.physics.request import GREAT_CIRCLE
from cruise_planner.resolver import RequestInputs
from cruise_planner.resolver import WaypointInput
from cruise_planner_msgs.msg import (
    AircraftType, GeoPoint, HeadingProfile, ModelComparison, NavLog, NavLogLeg, OptimizedRoute,
    RouteSummary, Trajectory, Waypoint, WeatherInfo)
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Path
import numpy as np
from std_msgs.msg import Header

if TYPE_CHECKING:  # only the physics' and weather's types (at run time: loaded on use)
    from cruise_planner.physics import Aircraft, Comparison, ModelResult, RoutePlan, Summary
    from cruise_planner.physics.navlog import NavLogEntry
    from cruise_planner.physics.results import OptimizedRoute as PlanOptimizedRoute
    from cruise_planner.physics.results import Trajectory as PlanTrajectory
    from cruise_planner.weather.cache import WeatherInfo as CacheWeatherInfo

#: The float64[] series of HeadingProfile.msg.
HEADING_FIELDS = ('time_s', 'distance_m', 'flight_path_angle_rad', 'course_rad', 'heading_rad',
                  'bank_angle_rad')

#: NavLogLeg.msg's float64 fields, copied one-to-one from physics NavLogEntry.
NAV_LOG_NUMBERS = tuple(name for name, kind in NavLogLeg.get_fields_and_field_types().items()
                        if kind == 'double')

#: RouteSummary.msg fields not copied one-to-one from physics.Summary.
_SUMMARY_SPECIAL = ('header', 'route_id', 'arrival', 'planning_time', 'flight_profile',
                    'fuel_plan', 'profile')


def float_array(values: Union[np.ndarray, Sequence[float]]) -> array.array:
    """Return a float64[] field value (array.array of type 'd') from an array or sequence."""
    return array.array('d', np.ascontiguousarray(values, dtype=np.float64).tobytes())


def _is_default_route(request):
    return (request.origin.latitude == 0.0 and request.origin.longitude == 0.0
            and request.destination.latitude == 0.0 and request.destination.longitude == 0.0)


def message_with(message_class: type, fields: Mapping[str, Any]) -> Any:
    """
    Return a new message of message_class with the given fields set.

    ``fields`` maps dotted field names (``wind_mps.x``, ``origin.latitude``) to values; the
    other fields keep the message's defaults (for a PlanRoute request: the node's defaults).
    """
    message = message_class()
    for name, value in fields.items():
        target = message
        *parents, leaf = name.split('.')
        for parent in parents:
            target = getattr(target, parent)
        setattr(target, leaf, value)
    return message


def time_to_unix_s(stamp: Time) -> Optional[float]:
    """Return a builtin_interfaces/Time as seconds since the Unix epoch; None for zero."""
    if stamp.sec == 0 and stamp.nanosec == 0:
        return None
    return stamp.sec + stamp.nanosec * 1e-9


def unix_s_to_time(seconds: float) -> Time:
    """Return a builtin_interfaces/Time of seconds since the Unix epoch (to the nanosecond)."""
    total_ns = int(round(float(seconds) * 1e9))
    return Time(sec=int(total_ns // 1_000_000_000), nanosec=int(total_ns % 1_000_000_000))


def to_inputs(request: Any) -> RequestInputs:
    """
    Return the RequestInputs of a PlanRoute request or goal message (they have the same fields).

    The interface's convention: a zero number or an empty string/list is "not given" (None);
    origin and destination both at (0, 0) are the default route; a departure_time of zero
    is the weather field's first time. ``origin_id`` / ``destination_id``, when given, are the
    ends (codes or coordinates, resolved by the resolver) in place of the GeoPoints (an end
    without an id and GeoPoints both at (0, 0) is the default route's); the waypoints become
    WaypointInputs (:func:`waypoint_input`); the whole flight's fields
    (``whole_flight_messages.whole_flight_inputs``) take a negative number as "not given"
    where 0 is a value. Anything else, NaN and negative values included, passes unchanged to
    the validation, which names the field.
    """
    def given(value: Any) -> Any:
        return None if value == 0.0 or value == '' else value

    own_route = not _is_default_route(request)
    origin_id, destination_id = given(request.origin_id), given(request.destination_id)
    return RequestInputs(
        route_id=given(request.route_id),
        origin_deg=((request.origin.latitude, request.origin.longitude) if own_route else None),
        destination_deg=((request.destination.latitude, request.destination.longitude)
                         if own_route else None),
        origin_point=origin_id, destination_point=destination_id,
        via=tuple(waypoint_input(waypoint) for waypoint in request.waypoints),
        cruise_altitude_m=given(request.cruise_altitude_m), mach=given(request.mach),
        mass_kg=given(request.mass_kg), aircraft=given(request.aircraft),
        earth_models=tuple(request.earth_models) if len(request.earth_models) else None,
        wind_east_mps=float(request.wind_mps.x), wind_north_mps=float(request.wind_mps.y),
        sample_interval_s=given(request.sample_interval_s),
        integrator=given(request.integrator), weather_id=given(request.weather_id),
        departure_unix_time_s=time_to_unix_s(request.departure_time),
        isa_deviation_k=float(request.isa_deviation_k),
        route_objective=given(request.route_objective),
        route_string=given(request.route_string),
        whole_flight=whole_flight_inputs(request),
        # Negative (the message default) is not given; NaN passes, named by the check.
        cost_index_kg_per_min=None if request.cost_index < 0.0 else float(request.cost_index),
        cruise_levels=given(request.cruise_levels), level_rule=given(request.level_rule),
        min_step_interval_min=(None if request.min_step_interval_min < 0.0
                               else float(request.min_step_interval_min)))


def duration_msg(seconds: float) -> Duration:
    """Return a builtin_interfaces/Duration of a non-negative time in seconds (to the ns)."""
    sec, nanosec = divmod(max(0, round(float(seconds) * 1e9)), 1_000_000_000)
    return Duration(sec=int(sec), nanosec=int(nanosec))


def duration_ns(duration: Duration) -> int:
    """Return a builtin_interfaces/Duration in nanoseconds (an int)."""
    return int(duration.sec) * 1_000_000_000 + int(duration.nanosec)


def waypoint_input(waypoint: Waypoint) -> WaypointInput:
    """
    Return the WaypointInput of a cruise_planner_msgs/Waypoint.

    A position at (0, 0) means the id is the point (an airport code or coordinates text);
    any other position is the point and the id its name. altitude_m / mach 0 keep the level.
    """
    position = waypoint.position
    at_zero = position.latitude == 0.0 and position.longitude == 0.0
    name = waypoint.id or None
    return WaypointInput(
        point=name if at_zero else None,
        position_deg=None if at_zero else (position.latitude, position.longitude),
        name=None if at_zero else name,
        altitude_m=None if waypoint.altitude_m == 0.0 else waypoint.altitude_m,
        mach=None if waypoint.mach == 0.0 else waypoint.mach)


def make_header(stamp: Optional[Time] = None, frame_id: str = '') -> Header:
    """Return a std_msgs/Header with the given builtin_interfaces/Time stamp and frame."""
    return Header(stamp=stamp if stamp is not None else Time(), frame_id=frame_id)


def _series_msg(msg: Any, fields: Sequence[str], trajectory: 'PlanTrajectory') -> Any:
    """Fill a message's float64[] fields from the trajectory's series of the same names."""
    for name in fields:
        setattr(msg, name, float_array(getattr(trajectory, name)))
    return msg


def trajectory_msg(trajectory: 'PlanTrajectory', route_id: str, earth_model: str,
                   header: Header) -> Trajectory:
    """Return a cruise_planner_msgs/Trajectory of a physics Trajectory."""
    return _series_msg(Trajectory(header=header, route_id=route_id, earth_model=earth_model),
                       TRAJECTORY_FIELDS, trajectory)


def heading_msg(trajectory: 'PlanTrajectory', route_id: str, earth_model: str,
                header: Header) -> HeadingProfile:
    """Return a cruise_planner_msgs/HeadingProfile of a physics Trajectory."""
    return _series_msg(HeadingProfile(header=header, route_id=route_id,
                                      earth_model=earth_model), HEADING_FIELDS, trajectory)


def summary_msg(summary: 'Summary', route_id: str, header: Header) -> RouteSummary:
    """Return a cruise_planner_msgs/RouteSummary of a physics Summary."""
    msg = RouteSummary(header=header, route_id=route_id)
    msg.arrival = GeoPoint(latitude=float(summary.arrival_latitude_deg),
                           longitude=float(summary.arrival_longitude_deg),
                           altitude=float(summary.arrival_altitude_m))
    msg.planning_time = duration_msg(summary.compute_time_s)
    for name, kind in RouteSummary.get_fields_and_field_types().items():
        if name in _SUMMARY_SPECIAL:
            continue
        value = getattr(summary, name)
        if kind == 'string':
            value = str(value)
        elif kind == 'double':
            value = float(value)
        else:
            value = int(value)
        setattr(msg, name, value)
    return msg


def comparison_msg(comparison: 'Comparison') -> ModelComparison:
    """Return a cruise_planner_msgs/ModelComparison of a physics Comparison."""
    msg = ModelComparison()
    for name, kind in ModelComparison.get_fields_and_field_types().items():
        value = getattr(comparison, name)
        setattr(msg, name, str(value) if kind == 'string' else float(value))
    return msg


def enu_yaw_rad(course_rad: Union[float, np.ndarray]) -> np.ndarray:
    """Return the ENU yaw (REP 103: from east, counter-clockwise) of a course (from north)."""
    return np.pi / 2.0 - np.asarray(course_rad, dtype=float)


def _add_seconds(stamp, seconds):
    total_ns = stamp.sec * 1_000_000_000 + stamp.nanosec + int(round(seconds * 1e9))
    return Time(sec=int(total_ns // 1_000_000_000), nanosec=int(total_ns % 1_000_000_000))


def path_indices(sample_count: int, max_poses: int) -> np.ndarray:
    """Return the indices of the samples kept in a Path: evenly spread, both ends kept."""
    if max_poses <= 0 or sample_count <= max_poses:
        return np.arange(sample_count)
    return np.unique(np.linspace(0, sample_count - 1, max(2, max_poses)).round().astype(int))


def path_msg(trajectory: 'PlanTrajectory', header: Header, max_poses: int = 0) -> Path:
    """
    Return the nav_msgs/Path of a trajectory in the local ENU frame of the route's origin.

    Position x = east_m, y = north_m, z = altitude_m; orientation a yaw of pi/2 - course
    about z (REP 103). Each pose is stamped departure (header.stamp) + time_s. With
    ``max_poses`` > 0 the path is thinned to at most that many poses (first and last kept),
    which is plenty for a display.
    """
    keep = path_indices(len(trajectory), int(max_poses))
    half_yaw = enu_yaw_rad(trajectory.course_rad[keep]) / 2.0
    qz, qw = np.sin(half_yaw).tolist(), np.cos(half_yaw).tolist()
    east = trajectory.east_m[keep].tolist()
    north = trajectory.north_m[keep].tolist()
    up = trajectory.altitude_m[keep].tolist()
    times = trajectory.time_s[keep].tolist()
    poses = []
    for i in range(len(keep)):
        pose = PoseStamped()
        pose.header.stamp = _add_seconds(header.stamp, times[i])
        pose.header.frame_id = header.frame_id
        position = pose.pose.position
        position.x, position.y, position.z = east[i], north[i], up[i]
        orientation = pose.pose.orientation
        orientation.z, orientation.w = qz[i], qw[i]
        poses.append(pose)
    return Path(header=header, poses=poses)


def _cdr_string(buffer, text):
    """Append a CDR string (4-aligned uint32 length with the NUL, bytes, NUL)."""
    data = text.encode('utf-8') + b'\0'
    _pad(buffer, 4)
    buffer += struct.pack('<I', len(data))
    buffer += data


def _pad(buffer, alignment):
    """Pad a CDR body (after the 4-byte encapsulation header) to the alignment."""
    buffer += b'\0' * (-(len(buffer) - 4) % alignment)


def path_cdr(trajectory: 'PlanTrajectory', header: Header, max_poses: int = 0) -> bytes:
    """Return the serialised (CDR, little endian) nav_msgs/Path of :func:`path_msg`."""
    keep = path_indices(len(trajectory), int(max_poses))
    half_yaw = enu_yaw_rad(trajectory.course_rad[keep]) / 2.0
    times_ns = (header.stamp.sec * 1_000_000_000 + header.stamp.nanosec
                + np.round(trajectory.time_s[keep] * 1e9).astype(np.int64))
    buffer = bytearray(b'\0\x01\0\0')
    buffer += struct.pack('<iI', header.stamp.sec, header.stamp.nanosec)
    _cdr_string(buffer, header.frame_id)
    _pad(buffer, 4)
    buffer += struct.pack('<I', len(keep))
    frame = header.frame_id.encode('utf-8') + b'\0'
    frame_part = struct.pack('<I', len(frame)) + frame
    values = np.column_stack([
        trajectory.east_m[keep], trajectory.north_m[keep], trajectory.altitude_m[keep],
        np.zeros(len(keep)), np.zeros(len(keep)), np.sin(half_yaw), np.cos(half_yaw)])
    values = np.ascontiguousarray(values, dtype='<f8')
    seconds, nanoseconds = np.divmod(times_ns, 1_000_000_000)
    for i in range(len(keep)):
        _pad(buffer, 4)
        buffer += struct.pack('<iI', int(seconds[i]), int(nanoseconds[i]))
        buffer += frame_part
        _pad(buffer, 8)
        buffer += values[i].tobytes()
    return bytes(buffer)


def nav_log_leg_msg(entry: 'NavLogEntry') -> NavLogLeg:
    """Return a cruise_planner_msgs/NavLogLeg of a physics NavLogEntry."""
    return NavLogLeg(
        from_id=entry.from_name, to_id=entry.to_name,
        from_position=GeoPoint(latitude=float(entry.from_latitude_deg),
                               longitude=float(entry.from_longitude_deg)),
        to_position=GeoPoint(latitude=float(entry.to_latitude_deg),
                             longitude=float(entry.to_longitude_deg)),
        **{name: float(getattr(entry, name)) for name in NAV_LOG_NUMBERS})


def nav_log_msg(result: 'ModelResult', route_id: str, header: Header,
                airways: Sequence[str] = ()) -> NavLog:
    """Return the cruise_planner_msgs/NavLog of a physics ModelResult (legs' airways)."""
    legs = [nav_log_leg_msg(entry) for entry in result.nav_log]
    for leg, airway in zip(legs, airways):
        leg.airway = airway
    return NavLog(header=header, route_id=route_id, earth_model=result.earth_model, legs=legs)


def optimized_msg(optimized: Optional['PlanOptimizedRoute']) -> OptimizedRoute:
    """
    Return the cruise_planner_msgs/OptimizedRoute of a plan's OptimizedRoute (or None).

    None (no route search asked) is route_objective ``great_circle`` with no waypoints and
    zero figures; the waypoints' altitude_m and mach are 0 (the cruise level).
    """
    if optimized is None:
        return OptimizedRoute(route_objective=GREAT_CIRCLE)
    return OptimizedRoute(
        route_objective=optimized.objective, earth_model=optimized.earth_model,
        waypoints=[Waypoint(id=name, position=GeoPoint(latitude=float(lat),
                                                       longitude=float(lon)))
                   for name, lat, lon in optimized.waypoints],
        great_circle_time_s=float(optimized.great_circle_time_s),
        great_circle_fuel_kg=float(optimized.great_circle_fuel_kg),
        saving_s=float(optimized.saving_s), saving_kg=float(optimized.saving_kg))


def fill_result(result: Any, route_plan: 'RoutePlan', header: Header) -> Any:
    """Fill a PlanRoute response or action result with a successful plan; returns it."""
    route_id = route_plan.request.route_id
    result.success = True
    result.error_code = int(ErrorCode.NONE)
    result.message = NOTES_SEPARATOR.join(route_plan.notes)
    result.error_field = ''
    result.trajectories = [trajectory_msg(m.trajectory, route_id, m.earth_model, header)
                           for m in route_plan.models]
    profile = route_plan.request.flight_profile
    result.summaries = [add_whole_flight(summary_msg(m.summary, route_id, header), m, profile)
                        for m in route_plan.models]
    result.comparisons = [comparison_msg(c) for c in route_plan.comparisons]
    airways = leg_airways(route_plan.request)
    result.nav_logs = [nav_log_msg(m, route_id, header, airways) for m in route_plan.models]
    result.optimized = optimized_msg(route_plan.optimized)
    result.route_string = request_route_string(route_plan.request)
    return result


def aircraft_type_msg(aircraft: 'Aircraft') -> AircraftType:
    """Return the cruise_planner_msgs/AircraftType of an Aircraft (ListAircraft)."""
    return AircraftType(
        id=aircraft.name, title=aircraft.title, source=aircraft.source,
        maximum_takeoff_mass_kg=float(aircraft.maximum_takeoff_mass_kg),
        operating_empty_mass_kg=float(aircraft.operating_empty_mass_kg),
        reference_mass_kg=float(aircraft.reference_mass_kg),
        maximum_operating_mach=float(aircraft.maximum_operating_mach),
        ceiling_m=float(aircraft.ceiling_m), reference_area_m2=float(aircraft.reference_area_m2),
        engine_count=int(aircraft.engine_count), engine=aircraft.engine_name,
        engine_options=list(aircraft.engine_options),
        typical_cruise_altitude_m=float(aircraft.typical_cruise_altitude_m),
        typical_cruise_mach=float(aircraft.typical_cruise_mach),
        unavailable_series=list(aircraft.unavailable_series), notes=list(aircraft.notes))


def fill_aircraft_list(response: Any, aircraft_list: Iterable['Aircraft'],
                       default_aircraft: str) -> Any:
    """Fill a ListAircraft response with Aircraft (in the given order); returns it."""
    response.aircraft = [aircraft_type_msg(aircraft) for aircraft in aircraft_list]
    response.default_aircraft = str(default_aircraft)
    return response


def weather_info_msg(info: 'CacheWeatherInfo') -> WeatherInfo:
    """Return a cruise_planner_msgs/WeatherInfo of a weather.cache.WeatherInfo."""
    return WeatherInfo(
        weather_id=info.weather_id, file_format=info.file_format,
        size_bytes=int(info.size_bytes), readable=bool(info.readable), problem=info.problem,
        south_latitude_deg=float(info.south_latitude_deg),
        north_latitude_deg=float(info.north_latitude_deg),
        west_longitude_deg=float(info.west_longitude_deg),
        east_longitude_deg=float(info.east_longitude_deg),
        global_longitude=bool(info.global_longitude),
        pressure_levels_pa=float_array(info.pressure_levels_pa),
        times=[unix_s_to_time(t) for t in info.unix_times_s],
        has_temperature=bool(info.has_temperature))


def fill_error(result: Any, code: int, message: str, field: str = '') -> Any:
    """Fill a PlanRoute response or action result with an error (field at fault); returns it."""
    result.success = False
    result.error_code = int(code)
    result.message = str(message)
    result.error_field = str(field)
    result.trajectories = []
    result.summaries = []
    result.comparisons = []
    result.nav_logs = []
    result.optimized = OptimizedRoute()
    return result
