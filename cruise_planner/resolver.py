# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The one way from what a caller asked for to a physics request.

The command line, the planner node (service and action) and a batch row each turn their input
into :class:`RequestInputs`, in which ``None`` means "not given". :func:`resolve_inputs` fills
every gap from :class:`RequestDefaults` (the planner parameters of ``config/planner.yaml``, or
the node's current values of them) and looks the aircraft up, giving a fully specified
:class:`~cruise_planner.physics.request.RouteRequest`. Airport codes and point texts of the
route's ends and waypoints are resolved here, once (:mod:`cruise_planner.points`,
:mod:`cruise_planner.airports`), into plain named coordinates; so is the weather field a
request names, through a callable as for the aircraft (the CLI reads a path, the node a file
of its weather directory through its cache); a route string or an airway objective is routed
through the navigation database (:mod:`cruise_planner.navdata.routing`). Nothing is
range-checked here: values are passed through unchanged, so that ``physics.validate_request``,
the one place for range checks, names the field.
"""

from dataclasses import dataclass
from dataclasses import replace
from typing import Callable, Mapping, Optional, Tuple, TYPE_CHECKING

from cruise_planner.navdata import AIRWAY_OBJECTIVES, DEFAULT_JOIN_RADIUS_NM
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.forecast_field import WeatherField
from cruise_planner.physics.request import GREAT_CIRCLE
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.request import Waypoint
from cruise_planner.physics.vertical.request import VerticalRequest
from cruise_planner.physics.whole_flight_request import Alternate
from cruise_planner.physics.whole_flight_request import CRUISE_PROFILE
from cruise_planner.physics.whole_flight_request import KNOT_MPS
from cruise_planner.physics.whole_flight_request import WholeFlightRequest
from cruise_planner.points import NamedPoint
from cruise_planner.points import parse_via
from cruise_planner.points import position_name
from cruise_planner.points import resolve_point

if TYPE_CHECKING:
    from cruise_planner.navdata.database import NavDatabase

#: route_id of a request that names its own ends but no id.
CUSTOM_ROUTE_ID = 'route'

Position = Tuple[float, float]


@dataclass(frozen=True)
class WaypointInput:
    """
    A waypoint as a caller gave it: the command line's text or a message's fields.

    ``text``: ``POINT[:ALTITUDE_M[:MACH]]`` (``--via``); else ``point`` (an airport code,
    ``LAT,LON`` or field-15 coordinates: ``points``) or ``position_deg`` with an optional
    ``name``; ``altitude_m`` / ``mach`` None keep the level.
    """

    text: Optional[str] = None
    point: Optional[str] = None
    position_deg: Optional[Position] = None
    name: Optional[str] = None
    altitude_m: Optional[float] = None
    mach: Optional[float] = None


@dataclass(frozen=True)
class WholeFlightInputs:
    """
    What a caller asked of the whole flight (``flight_profile`` complete); None: the default.

    Speeds in the caller's units (kt CAS, Mach; 0 or None: the type's); the alternate an
    airport code or point text; an airport's elevation comes from airportsdata unless given
    (a ``LAT,LON`` end: 0 m).
    """

    flight_profile: Optional[str] = None
    origin_elevation_m: Optional[float] = None
    destination_elevation_m: Optional[float] = None
    payload_kg: Optional[float] = None
    zero_fuel_mass_kg: Optional[float] = None
    extra_fuel_kg: Optional[float] = None
    alternate: Optional[str] = None
    climb_cas_kt: Optional[float] = None
    climb_mach: Optional[float] = None
    descent_mach: Optional[float] = None
    descent_cas_kt: Optional[float] = None
    taxi_out_min: Optional[float] = None
    contingency_percent: Optional[float] = None


@dataclass(frozen=True)
class RequestInputs:
    """
    What a caller asked for, in SI units and degrees; None for what it leaves to defaults.

    An end is ``origin_point`` / ``destination_point`` (an airport code, ``LAT,LON`` or
    field-15 text, resolved here) or else ``origin_deg`` / ``destination_deg``; ``via`` the
    waypoints in order; ``cost_index_kg_per_min`` None flies the fixed Mach.
    """

    route_id: Optional[str] = None
    origin_deg: Optional[Position] = None
    destination_deg: Optional[Position] = None
    origin_point: Optional[str] = None
    destination_point: Optional[str] = None
    via: Tuple[WaypointInput, ...] = ()
    cruise_altitude_m: Optional[float] = None
    mach: Optional[float] = None
    mass_kg: Optional[float] = None
    aircraft: Optional[str] = None
    earth_models: Optional[Tuple[str, ...]] = None
    wind_east_mps: float = 0.0
    wind_north_mps: float = 0.0
    sample_interval_s: Optional[float] = None
    integrator: Optional[str] = None
    weather_id: Optional[str] = None
    departure_unix_time_s: Optional[float] = None
    isa_deviation_k: float = 0.0
    route_objective: Optional[str] = None
    route_string: Optional[str] = None
    whole_flight: WholeFlightInputs = WholeFlightInputs()
    cost_index_kg_per_min: Optional[float] = None
    #: The cruise levels (physics.vertical.request): fixed or auto, the rule, the steps' gap.
    cruise_levels: Optional[str] = None
    level_rule: Optional[str] = None
    min_step_interval_min: Optional[float] = None


@dataclass(frozen=True)
class RequestDefaults:
    """The values a request's gaps take: the planner parameters and the default route's ends."""

    aircraft: str
    cruise_altitude_m: float
    mach: float
    earth_models: Tuple[str, ...]
    integrator: str
    sample_interval_s: float
    route_id: str
    origin_deg: Position
    destination_deg: Position
    origin_name: str = 'origin'
    destination_name: str = 'destination'
    route_objective: str = GREAT_CIRCLE
    airway_join_radius_nm: float = DEFAULT_JOIN_RADIUS_NM

    @classmethod
    def from_parameters(cls, parameters: Mapping, routes: Mapping) -> 'RequestDefaults':
        """
        Build the defaults from planner parameters (the ``default_*`` keys of planner.yaml).

        ``routes`` maps route names to routes with ``origin`` and ``destination`` places
        (``config.load_routes``); the one named by ``default_route`` gives the default ends and
        its name the default route id.
        """
        route = routes[parameters['default_route']]
        return cls(aircraft=str(parameters['default_aircraft']),
                   cruise_altitude_m=float(parameters['default_cruise_altitude_m']),
                   mach=float(parameters['default_mach']),
                   earth_models=tuple(parameters['default_earth_models']),
                   integrator=str(parameters['default_integrator']),
                   sample_interval_s=float(parameters['default_sample_interval_s']),
                   route_id=str(parameters['default_route']),
                   origin_deg=tuple(route.origin.position_deg),
                   destination_deg=tuple(route.destination.position_deg),
                   origin_name=route.origin.name, destination_name=route.destination.name,
                   route_objective=str(parameters['default_route_objective']),
                   airway_join_radius_nm=float(parameters.get('airway_join_radius_nm',
                                                              DEFAULT_JOIN_RADIUS_NM)))


def _given(value, default):
    return default if value is None else value


@dataclass(frozen=True)
class ResolvedRequest:
    """A fully specified request with what it names: its aircraft and its weather field."""

    request: RouteRequest
    aircraft: Aircraft
    weather: Optional[WeatherField] = None


def resolve_inputs(inputs: RequestInputs, defaults: RequestDefaults,
                   aircraft_named: Callable[[str], Aircraft],
                   weather_named: Optional[Callable[[str], WeatherField]] = None,
                   navdata: Optional[Callable[[], 'NavDatabase']] = None) -> ResolvedRequest:
    """
    Fill the gaps of ``inputs`` from ``defaults``; return the request, aircraft and weather.

    A missing end of the route is the default route's end; a request that gives neither
    flies the default route and takes its name as route id. ``aircraft_named(name)`` returns
    the Aircraft of a name (any case) or raises InvalidRequest naming ``aircraft``; the mass
    defaults to that aircraft's reference mass. The default altitude and Mach are the
    planner's for its default aircraft (the seed's case for the B747) and, for any other
    aircraft, that aircraft's typical cruise (OpenAP's cruise altitude and Mach of a type):
    the planner's Mach 0.9 is above most airliners' maximum operating Mach.
    ``weather_named(weather_id)`` returns the WeatherField of an id or raises InvalidRequest
    naming ``weather_id`` (None: this caller has no weather fields); the departure time
    defaults to the field's first time. ``navdata()`` returns the navigation database of a route
    string or airway search (None: bluesky-navdata's, loaded at the first such request).
    """
    aircraft = aircraft_named(_given(inputs.aircraft, defaults.aircraft))
    if aircraft.name == str(defaults.aircraft).lower():
        altitude_m, mach = defaults.cruise_altitude_m, defaults.mach
    else:
        altitude_m, mach = aircraft.typical_cruise_altitude_m, aircraft.typical_cruise_mach
    weather = None
    if inputs.weather_id is not None:
        if weather_named is None:
            raise InvalidRequest('weather_id', 'weather fields are not available here')
        weather = weather_named(inputs.weather_id)
    departure_s = inputs.departure_unix_time_s
    if departure_s is None and weather is not None:
        departure_s = weather.first_unix_time_s
    origin = _end('origin', inputs.origin_point, inputs.origin_deg, defaults.origin_deg,
                  defaults.origin_name)
    destination = _end('destination', inputs.destination_point, inputs.destination_deg,
                       defaults.destination_deg, defaults.destination_name)
    waypoints = tuple(resolve_waypoint(index, item) for index, item in enumerate(inputs.via))
    own_route = any(value is not None for value in (
        inputs.origin_deg, inputs.destination_deg, inputs.origin_point,
        inputs.destination_point, inputs.route_string)) or bool(waypoints)
    route_id = _given(inputs.route_id, CUSTOM_ROUTE_ID if own_route else defaults.route_id)
    request = RouteRequest(
        origin_latitude_deg=origin.latitude_deg, origin_longitude_deg=origin.longitude_deg,
        destination_latitude_deg=destination.latitude_deg,
        destination_longitude_deg=destination.longitude_deg,
        cruise_altitude_m=_given(inputs.cruise_altitude_m, altitude_m),
        mach=_given(inputs.mach, mach),
        mass_kg=_given(inputs.mass_kg, aircraft.reference_mass_kg),
        aircraft=aircraft.name,
        earth_models=tuple(_given(inputs.earth_models, defaults.earth_models)),
        sample_interval_s=_given(inputs.sample_interval_s, defaults.sample_interval_s),
        integrator=_given(inputs.integrator, defaults.integrator),
        wind_east_mps=inputs.wind_east_mps, wind_north_mps=inputs.wind_north_mps,
        route_id=route_id, waypoints=waypoints, origin_name=origin.name,
        destination_name=destination.name, weather_id=_given(inputs.weather_id, ''),
        departure_unix_time_s=departure_s, isa_deviation_k=inputs.isa_deviation_k,
        route_objective=_given(inputs.route_objective, defaults.route_objective),
        flight_profile=_given(inputs.whole_flight.flight_profile, CRUISE_PROFILE),
        whole_flight=_whole_flight(inputs.whole_flight, origin, destination),
        cost_index_kg_per_min=inputs.cost_index_kg_per_min,
        vertical=VerticalRequest.from_inputs(inputs.cruise_levels, inputs.level_rule,
                                             inputs.min_step_interval_min,
                                             inputs.cruise_altitude_m is not None))
    if inputs.route_string is not None or request.route_objective in AIRWAY_OBJECTIVES:
        from cruise_planner.navdata.database import load_database
        from cruise_planner.navdata.routing import routed_request
        routed = routed_request(request, inputs.route_string, inputs, aircraft, weather,
                                navdata or load_database, defaults.airway_join_radius_nm)
        if (routed.origin_name, routed.destination_name) != (origin.name, destination.name):
            # A route string names its own airports: their elevations, unless given.
            routed = replace(routed, whole_flight=_whole_flight(
                inputs.whole_flight, _named_end(routed.origin_name, 'origin'),
                _named_end(routed.destination_name, 'destination')))
        request = routed
    return ResolvedRequest(request, aircraft, weather)


def _named_end(name: str, field: str) -> NamedPoint:
    # An end named by a route string: its airport (with its elevation) where it is one.
    try:
        return resolve_point(name, field)
    except InvalidRequest:
        return NamedPoint(name, 0.0, 0.0)


def _whole_flight(inputs: WholeFlightInputs, origin: NamedPoint,
                  destination: NamedPoint) -> WholeFlightRequest:
    # The whole flight's fields in SI units; the airports' elevations unless given.
    defaults = WholeFlightRequest()
    alternate = None
    if inputs.alternate:
        point = resolve_point(inputs.alternate, 'alternate_id')
        alternate = Alternate(point.name, point.latitude_deg, point.longitude_deg,
                              point.elevation_m or 0.0)

    def speed(value, scale=1.0):
        return 0.0 if value is None else value * scale
    return WholeFlightRequest(
        origin_elevation_m=_given(inputs.origin_elevation_m, origin.elevation_m or 0.0),
        destination_elevation_m=_given(inputs.destination_elevation_m,
                                       destination.elevation_m or 0.0),
        payload_kg=inputs.payload_kg, zero_fuel_mass_kg=inputs.zero_fuel_mass_kg,
        extra_fuel_kg=_given(inputs.extra_fuel_kg, defaults.extra_fuel_kg), alternate=alternate,
        climb_cas_mps=speed(inputs.climb_cas_kt, KNOT_MPS), climb_mach=speed(inputs.climb_mach),
        descent_mach=speed(inputs.descent_mach),
        descent_cas_mps=speed(inputs.descent_cas_kt, KNOT_MPS),
        taxi_out_min=_given(inputs.taxi_out_min, defaults.taxi_out_min),
        contingency_percent=_given(inputs.contingency_percent, defaults.contingency_percent))


def _end(field, point, position_deg, default_deg, default_name):
    # An end of the route: a point's text, else its coordinates, else the default route's.
    if point is not None:
        return resolve_point(point, field)
    if position_deg is not None:
        return NamedPoint(position_name(*position_deg), *position_deg)
    return NamedPoint(default_name, *default_deg)


def resolve_waypoint(index: int, item: WaypointInput) -> Waypoint:
    """
    Return the physics Waypoint of one input waypoint (``via[index]``).

    Codes and coordinates are resolved (:mod:`cruise_planner.points`); InvalidRequest names
    ``via[index]`` (or its altitude or Mach) for what cannot be read. Values are not range
    checked here (``physics.validate_request`` does).
    """
    field = f'via[{index}]'
    altitude_m, mach = item.altitude_m, item.mach
    if item.text is not None:
        parsed = parse_via(item.text, field)
        found = resolve_point(parsed.point, field)
        altitude_m, mach = parsed.altitude_m, parsed.mach
    elif item.point is not None:
        found = resolve_point(item.point, field)
        if item.name:
            found = NamedPoint(item.name, found.latitude_deg, found.longitude_deg)
    elif item.position_deg is not None:
        found = NamedPoint(item.name or position_name(*item.position_deg), *item.position_deg)
    else:
        raise InvalidRequest(field, 'needs a point: an id (airport code or coordinates) or a '
                             'position')
    return Waypoint(found.name, found.latitude_deg, found.longitude_deg, altitude_m, mach)
