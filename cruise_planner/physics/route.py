# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
A route's legs and fly-by turns in each Earth model's own geometry, packed for the kernel.

A route is the origin, the request's waypoints in order and the destination; leg k runs from
point k to point k + 1 at the level (altitude and Mach) in force from point k on (the cruise
level of the request, changed by a waypoint that gives another). Each model flies each leg on
its own path: the great circle of its sphere (sphere models), the WGS-84 geodesic
(rotating_ellipsoid, one geographiclib table per leg) or the straight line between the points
projected into the origin's azimuthal equidistant plane (flat).

Fly-by turns, as an FMS flies them (ARINC 424 fly-by): at waypoint k the course changes by
``turn`` (from the course at the end of leg k - 1 to the course at the start of leg k, in the
model's geometry). The turn is an arc of radius

    R = Vg^2 / (g0 tan(bank)),   Vg = max(TAS before, TAS after) + |wind|,

the largest ground speed the turn can see (so the bank it needs stays within ``bank``), with
``bank`` the guidance's bank limit less a margin (``PlannerSettings.turn_bank_margin_deg``) for
the loops' corrections and g0 the standard gravity. It begins ``d = R tan(|turn| / 2)`` (the
turn anticipation) before the waypoint and ends as far after it; it passes the waypoint at
``R (1 / cos(turn / 2) - 1)`` and saves ``2 d - R |turn|`` of distance against flying through
it. Course changes above ``MAX_COURSE_CHANGE_DEG`` are refused, and so is a leg shorter than
the turns at its two ends need.
"""

from dataclasses import dataclass
import math
from typing import Dict, List, Optional, Tuple, TYPE_CHECKING

from cruise_planner.physics import geodesy
from cruise_planner.physics import layout as L
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.earth_models import earth_model
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.geodesic_path import course_at_height_rad
from cruise_planner.physics.geodesic_path import geodesic_table
from geographiclib.geodesic import Geodesic
import numpy as np

if TYPE_CHECKING:    # for the type hints only: the planner imports this module
    from cruise_planner.physics import PlannerSettings, RouteRequest

#: The largest course change at a waypoint, deg.
MAX_COURSE_CHANGE_DEG = 120.0
#: Standard gravity, m/s^2 (the turn radius).
STANDARD_GRAVITY_MPS2 = 9.80665
#: Course changes below this (rad) are no turn (points on one great circle).
NO_TURN_RAD = 1e-9


@dataclass(frozen=True)
class RoutePoint:
    """A point of the route (degrees): origin, waypoint or destination."""

    name: str
    latitude_deg: float
    longitude_deg: float
    #: The request field that gave it: ``origin``, ``via[i]`` or ``destination``.
    field: str


@dataclass(frozen=True)
class Turn:
    """The fly-by turn at the start of a leg (none at the first)."""

    course_change_rad: float      # + right
    radius_m: float
    anticipation_m: float

    @property
    def direction(self) -> float:
        """Return +1 for a right turn, -1 for a left one, 0 for none."""
        if abs(self.course_change_rad) < NO_TURN_RAD:
            return 0.0
        return math.copysign(1.0, self.course_change_rad)


NO_TURN = Turn(0.0, 0.0, 0.0)


@dataclass(frozen=True)
class ModelLeg:
    """One leg in one model's geometry, with its level and the turn at its start."""

    start: RoutePoint
    end: RoutePoint
    altitude_m: float
    mach: float
    length_m: float
    initial_course_rad: float     # at the start, on the model's surface (true course)
    final_course_rad: float       # at the end
    turn: Turn
    row: np.ndarray               # the leg row (layout.LEG_*), offsets of its own tables 0
    geodesic: Optional[np.ndarray] = None   # rotating_ellipsoid: the leg's geodesic table


def route_points(request: 'RouteRequest') -> List[RoutePoint]:
    """Return the origin, the waypoints and the destination of a RouteRequest, in order."""
    points = [RoutePoint(request.origin_name, request.origin_latitude_deg,
                         request.origin_longitude_deg, 'origin')]
    points += [RoutePoint(w.name, w.latitude_deg, w.longitude_deg, f'via[{index}]')
               for index, w in enumerate(_waypoints(request))]
    points.append(RoutePoint(request.destination_name, request.destination_latitude_deg,
                             request.destination_longitude_deg, 'destination'))
    return points


class _Fields:
    # A waypoint given as a mapping (a request rebuilt from its JSON form) read by attribute.
    def __init__(self, mapping):
        self.__dict__.update(mapping)


def _waypoints(request):
    return [_Fields(w) if isinstance(w, dict) else w for w in request.waypoints]


def leg_levels(request: 'RouteRequest') -> List[Tuple[float, float]]:
    """Return (altitude_m, mach) of every leg: the cruise level, changed at waypoints."""
    levels = [(request.cruise_altitude_m, request.mach)]
    for waypoint in _waypoints(request):
        altitude, mach = levels[-1]
        levels.append((altitude if waypoint.altitude_m is None else waypoint.altitude_m,
                       mach if waypoint.mach is None else waypoint.mach))
    return levels


def true_airspeed_mps(altitude_m: float, mach: float) -> float:
    """Return the ISA true airspeed (m/s) of a Mach number at an altitude."""
    return mach * isa_state(altitude_m)[3]


def turn_radius_m(ground_speed_mps: float, bank_rad: float) -> float:
    """Return the radius (m) of a level turn at a ground speed and bank: Vg^2 / (g0 tan)."""
    return ground_speed_mps ** 2 / (STANDARD_GRAVITY_MPS2 * math.tan(bank_rad))


def turn_bank_rad(settings: 'PlannerSettings') -> float:
    """Return the bank (rad) the fly-by turns are laid out for: the limit less the margin."""
    return math.radians(settings.bank_limit_deg - settings.turn_bank_margin_deg)


def wrap_rad(angle_rad: float) -> float:
    """Wrap an angle to (-pi, pi]."""
    wrapped = math.remainder(angle_rad, 2.0 * math.pi)
    return math.pi if wrapped == -math.pi else wrapped


def _cross(a, b):
    # Row-wise cross products, written as geodesy.cross3 writes them (numpy's cross costs
    # 20 us of axis handling per call).
    return np.column_stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
                            a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                            a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]])


def _sphere_legs(points, radius_m):
    """Return (rows, initial courses, final courses) of the great circles between points."""
    lat = np.radians([p.latitude_deg for p in points])
    lon = np.radians([p.longitude_deg for p in points])
    unit = geodesy.unit_vector(lat, lon)
    origin, destination = unit[:-1], unit[1:]
    normal = _cross(origin, destination)
    # Row by row: numpy's norm of one vector (BLAS) rounds unlike its norm along an axis.
    normal /= np.array([[np.linalg.norm(vector)] for vector in normal])
    rows = np.zeros((len(points) - 1, L.LEG_ROW))
    rows[:, L.LEG_ORIGIN:L.LEG_ORIGIN + 3] = origin
    rows[:, L.LEG_NORMAL:L.LEG_NORMAL + 3] = normal
    rows[:, L.LEG_TANGENT:L.LEG_TANGENT + 3] = _cross(normal, origin)
    angle = geodesy.central_angle_rad(lat[:-1], lon[:-1], lat[1:], lon[1:])
    rows[:, L.LEG_ANGLE] = angle
    rows[:, L.LEG_LENGTH] = radius_m * angle
    initial = geodesy.initial_course_rad(lat[:-1], lon[:-1], lat[1:], lon[1:])
    final = (geodesy.initial_course_rad(lat[1:], lon[1:], lat[:-1], lon[:-1]) + math.pi) % (
        2.0 * math.pi)
    rows[:, L.LEG_COURSE] = initial
    return rows, initial, final


def _model_geometry(points, model, radius_m, flattening, altitude_m):
    """Yield (row, length, initial course, final course, geodesic table) per leg."""
    origin = points[0]
    lat0, lon0 = math.radians(origin.latitude_deg), math.radians(origin.longitude_deg)
    plane = None
    if earth_model(model).plane:
        lat = np.radians([p.latitude_deg for p in points])
        lon = np.radians([p.longitude_deg for p in points])
        plane = np.column_stack(geodesy.azimuthal_equidistant_m(lat, lon, lat0, lon0, radius_m))
    geodesic = Geodesic(radius_m, flattening) if earth_model(model).ellipsoidal else None
    rows, initials, finals = _sphere_legs(points, radius_m)
    for index, (start, end) in enumerate(zip(points[:-1], points[1:])):
        row, initial, final = rows[index], float(initials[index]), float(finals[index])
        table = None
        if plane is not None and index > 0:
            # The straight line between the points' projections (the first leg is the great
            # circle's own image: the initial course, the great-circle length).
            east, north = plane[index + 1] - plane[index]
            initial = final = math.atan2(east, north) % (2.0 * math.pi)
            row[L.LEG_COURSE] = initial
            row[L.LEG_LENGTH] = math.hypot(east, north)
            row[L.LEG_FLAT_EAST], row[L.LEG_FLAT_NORTH] = plane[index]
        elif plane is not None:
            final = initial
        if geodesic is not None:
            table, spacing_m, length_m, azimuth_rad = geodesic_table(
                start.latitude_deg, start.longitude_deg, end.latitude_deg, end.longitude_deg,
                radius_m, flattening)
            row[L.LEG_LENGTH] = length_m
            row[L.LEG_COURSE] = course_at_height_rad(
                azimuth_rad, math.radians(start.latitude_deg), altitude_m[index], radius_m,
                flattening)
            row[L.LEG_GEODESIC_SEGMENTS] = table.size // L.GEODESIC_ROW
            row[L.LEG_GEODESIC_SPACING] = spacing_m
            initial = azimuth_rad % (2.0 * math.pi)
            final = math.radians(geodesic.Inverse(
                start.latitude_deg, start.longitude_deg, end.latitude_deg, end.longitude_deg,
                Geodesic.AZIMUTH)['azi2']) % (2.0 * math.pi)
        yield row, float(row[L.LEG_LENGTH]), initial, final, table


def model_legs(request: 'RouteRequest', model: str, settings: 'PlannerSettings', radius_m: float,
               flattening: float = 0.0) -> List[ModelLeg]:
    """
    Return the legs of a request in one Earth model's geometry, with their fly-by turns.

    ``radius_m`` is the model's sphere radius (the ellipsoid's semi-major axis), ``flattening``
    the ellipsoid's. Raises InvalidRequest naming ``via[i]`` for a course change above
    MAX_COURSE_CHANGE_DEG and for a leg too short for the turns at its ends.
    """
    points = route_points(request)
    levels = leg_levels(request)
    wind_mps = math.hypot(request.wind_east_mps, request.wind_north_mps)
    bank = turn_bank_rad(settings)
    geometry = list(_model_geometry(points, model, radius_m, flattening,
                                    [level[0] for level in levels]))
    legs: List[ModelLeg] = []
    for index, (row, length, initial, final, table) in enumerate(geometry):
        turn = NO_TURN
        if index > 0:
            change = wrap_rad(initial - legs[-1].final_course_rad)
            field = points[index].field
            if abs(change) > math.radians(MAX_COURSE_CHANGE_DEG):
                raise InvalidRequest(field, f'the course changes by {math.degrees(change):+.1f} '
                                     f'deg at {points[index].name} ({model}); a fly-by turn '
                                     f'takes at most {MAX_COURSE_CHANGE_DEG:g} deg')
            ground = max(true_airspeed_mps(*levels[index - 1]),
                         true_airspeed_mps(*levels[index])) + wind_mps
            radius = turn_radius_m(ground, bank)
            turn = Turn(change, radius, radius * math.tan(0.5 * abs(change)))
        altitude, mach = levels[index]
        legs.append(ModelLeg(points[index], points[index + 1], altitude, mach, length, initial,
                             final, turn, row, table))
    for index, leg in enumerate(legs):
        after = legs[index + 1].turn.anticipation_m if index + 1 < len(legs) else 0.0
        if leg.turn.anticipation_m + after > leg.length_m:
            field = leg.end.field if index + 1 < len(legs) else leg.start.field
            raise InvalidRequest(field, f'the leg {leg.start.name} - {leg.end.name} is '
                                 f'{leg.length_m / 1000:.1f} km long ({model}), shorter than '
                                 'the fly-by turns at its ends need '
                                 f'({(leg.turn.anticipation_m + after) / 1000:.1f} km)')
    return legs


def request_legs(request: 'RouteRequest',
                 settings: 'PlannerSettings') -> Dict[str, List[ModelLeg]]:
    """
    Return the legs of a route through waypoints in every requested model's geometry.

    ``{model: [ModelLeg]}`` (:func:`model_legs` on the model's sphere or the WGS-84
    ellipsoid), empty for a direct route (each model makes its one leg when packed). Checks
    the fly-by turns: raises InvalidRequest naming ``via[i]`` as :func:`model_legs` does.
    The request must be valid otherwise (``request.validate_request``).
    """
    legs = {}
    if request.waypoints:
        for model in request.earth_models:
            earth = earth_model(model)
            legs[model] = model_legs(request, model, settings, earth.radius_m, earth.flattening)
    return legs


def pack_legs(p: np.ndarray, legs: List[ModelLeg]) -> np.ndarray:
    """
    Write the leg table and the legs' geodesic tables; return ``tables`` and fill ``p``.

    ``tables`` holds the leg rows first (P_LEG_TABLE_OFFSET = 0), then each leg's geodesic
    table; the block at P_LEG of ``p`` is the first leg's row.
    """
    count = len(legs)
    rows = np.array([leg.row for leg in legs])
    lengths = np.array([leg.length_m for leg in legs])
    offset = count * L.LEG_ROW
    extra = []
    start = 0.0
    for index, (row, leg) in enumerate(zip(rows, legs)):
        row[L.LEG_START_M] = start
        start += leg.length_m
        row[L.LEG_REMAINING_M] = float(np.sum(lengths[index + 1:])) if index + 1 < count else 0.0
        row[L.LEG_TURN_DIRECTION] = leg.turn.direction
        row[L.LEG_TURN_RADIUS] = leg.turn.radius_m
        row[L.LEG_TURN_ANTICIPATION] = leg.turn.anticipation_m
        row[L.LEG_SWITCH_ALONG] = leg.length_m - (
            legs[index + 1].turn.anticipation_m if index + 1 < count else 0.0)
        row[L.LEG_ALTITUDE] = leg.altitude_m
        row[L.LEG_MACH] = leg.mach
        row[L.LEG_PASSED_TIME:L.LEG_PASSED_M + 1] = math.nan
        if leg.geodesic is not None:
            row[L.LEG_GEODESIC_OFFSET] = offset
            offset += leg.geodesic.size
            extra.append(leg.geodesic)
    p[L.P_LEG:L.P_LEG + L.LEG_ROW] = rows[0]
    p[L.P_LEG_TABLE_OFFSET] = 0.0
    p[L.P_LEG_COUNT] = count
    p[L.P_ROUTE_TOTAL_M] = start
    if legs[0].geodesic is not None:
        p[L.P_GEODESIC_OFFSET] = rows[0][L.LEG_GEODESIC_OFFSET]
        p[L.P_GEODESIC_SEGMENTS] = rows[0][L.LEG_GEODESIC_SEGMENTS]
        p[L.P_GEODESIC_SPACING] = rows[0][L.LEG_GEODESIC_SPACING]
    return np.concatenate([rows.ravel()] + extra)
