# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The route request as plain values (SI units, degrees for positions) and its validation.

Every range check of the project lives in :func:`validate_request` (the named checks of
``CHECKS``, run in order), but for the fly-by turns, checked where the legs are made
(``route.request_legs``); the ROS node and the command line only convert their inputs into a
RouteRequest. Field names in messages are the ROS request's (``origin.latitude``, ...).
"""

from dataclasses import dataclass
import functools
import math
from typing import Callable, List, Optional, Sequence, Tuple

from cruise_planner.physics import geodesy
from cruise_planner.physics.air import air_at_start
from cruise_planner.physics.air import departure_time_s
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.aircraft_checks import check_aircraft_limits
from cruise_planner.physics.aircraft_checks import check_start_thrust
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.atmosphere import MAX_ALTITUDE_M
from cruise_planner.physics.atmosphere import MIN_ALTITUDE_M
from cruise_planner.physics.cost_index_request import check_cost_index
from cruise_planner.physics.earth import EARTH_RADIUS_M
from cruise_planner.physics.earth_models import earth_model
from cruise_planner.physics.earth_models import MODEL_NAMES
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.forecast_field import WeatherField
from cruise_planner.physics.integrate import INTEGRATORS
from cruise_planner.physics.utc_time import format_time_utc
from cruise_planner.physics.vertical.request import check_vertical
from cruise_planner.physics.vertical.request import VerticalRequest
from cruise_planner.physics.whole_flight_request import check_whole_flight
from cruise_planner.physics.whole_flight_request import CRUISE_PROFILE
from cruise_planner.physics.whole_flight_request import WholeFlightRequest
import numpy as np

#: The route objectives: the great circle (no search), least time, least fuel, the airways,
#: least fuel + CI x time over the track, the levels and the speeds (``physics.vertical``).
GREAT_CIRCLE = 'great_circle'
COST_OBJECTIVE = 'cost'
OBJECTIVES = (GREAT_CIRCLE, 'time', 'fuel', 'airways', 'airways_time', COST_OBJECTIVE)
#: The objectives the route search minimises (``physics.route_search``); the airway ones are
#: resolved into waypoints before the plan (``cruise_planner.navdata``).
SEARCH_OBJECTIVES = OBJECTIVES[1:3]

MAX_ROUTE_ID_LENGTH = 256
MIN_ROUTE_LENGTH_M = 1000.0
MIN_ANTIPODE_CLEARANCE_M = 10000.0
MAX_ROUTE_LATITUDE_DEG = 89.5
MIN_SAMPLE_INTERVAL_S = 0.1
MAX_SAMPLE_INTERVAL_S = 3600.0
#: The aircraft models are subsonic (the seed's data and OpenAP's polars).
MAX_MACH = 1.0
#: Largest ISA temperature deviation accepted, K (either sign).
MAX_ISA_DEVIATION_K = 60.0
MAX_WEATHER_ID_LENGTH = 255


@dataclass(frozen=True)
class Waypoint:
    """
    A point the route passes between origin and destination (degrees), flown in order.

    ``altitude_m`` / ``mach``: the level from this waypoint on (a step climb or descent, a
    speed change), None keeping the leg before's; ``airway``: the leg's to it ('': direct).
    """

    name: str
    latitude_deg: float
    longitude_deg: float
    altitude_m: Optional[float] = None
    mach: Optional[float] = None
    airway: str = ''


@dataclass(frozen=True)
class RouteRequest:
    """
    One planning request, fully specified: ``cruise_planner.resolver`` fills the defaults.

    Only what is absent by nature has a value here: no wind, no waypoints (a direct route),
    the generic route id and the generic names of the ends, no weather field, no departure
    time, the ISA itself and no route search (``route_objective`` ``great_circle``: the route
    flies its great circle or its waypoints; ``time`` / ``fuel``: the planner searches the
    track of least time or fuel through the weather field and flies it, see
    ``route_search``). ``weather_id`` names the weather field the plan is given (for the
    record; ``physics.plan`` takes the field itself); ``departure_unix_time_s`` is in seconds
    since the Unix epoch (UTC), None meaning the field's first time; ``isa_deviation_k`` is
    added to the ISA temperature where no field gives the temperature. ``flight_profile``
    ``complete`` flies the whole flight with ``whole_flight``'s fields (``physics.flight``).
    ``cost_index_kg_per_min`` (0-999, None: the fixed Mach) flies ECON (``physics.econ``);
    ``vertical``: fixed levels, or levels the planner chooses (``physics.vertical``).
    """

    origin_latitude_deg: float
    origin_longitude_deg: float
    destination_latitude_deg: float
    destination_longitude_deg: float
    cruise_altitude_m: float
    mach: float
    mass_kg: float
    aircraft: str
    earth_models: Tuple[str, ...]
    sample_interval_s: float
    integrator: str
    wind_east_mps: float = 0.0
    wind_north_mps: float = 0.0
    route_id: str = 'route'
    waypoints: Tuple[Waypoint, ...] = ()
    origin_name: str = 'origin'
    destination_name: str = 'destination'
    weather_id: str = ''
    departure_unix_time_s: Optional[float] = None
    isa_deviation_k: float = 0.0
    route_objective: str = GREAT_CIRCLE
    flight_profile: str = CRUISE_PROFILE
    whole_flight: WholeFlightRequest = WholeFlightRequest()
    cost_index_kg_per_min: Optional[float] = None
    vertical: VerticalRequest = VerticalRequest()


def _finite(name, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise InvalidRequest(name, f'must be a number, got {type(value).__name__}')
    if not math.isfinite(value):
        raise InvalidRequest(name, f'must be finite, got {value!r}')
    return float(value)


def _within(name, value, low, high, unit):
    if not low <= value <= high:
        raise InvalidRequest(name, f'must be within [{low:g}, {high:g}] {unit}, got {value:g}')


def _shorten(text, limit=40):
    return text if len(text) <= limit else text[:limit] + f'... ({len(text)} characters)'


@dataclass
class _Checked:
    """The request under check and what the checks derive from it, each computed once."""

    # A check reads only what those before it vouch for: ``number`` once the numbers are
    # known finite, ``waypoints`` and what derives from them after the waypoints' check.
    request: RouteRequest
    aircraft: Aircraft
    max_samples: int
    weather: Optional[WeatherField]

    def number(self, attribute: str) -> float:
        """Return a numeric field of the request as a float."""
        return float(getattr(self.request, attribute))

    @functools.cached_property
    def waypoints(self) -> List[Waypoint]:
        """Return the waypoints as Waypoint objects (a mapping is one written out)."""
        return [w if isinstance(w, Waypoint) else Waypoint(**w) for w in self.request.waypoints]

    @functools.cached_property
    def points(self) -> List[Tuple[float, float, str]]:
        """Return (latitude, longitude, field) of the origin, the waypoints, the destination."""
        n = self.number
        return [(n('origin_latitude_deg'), n('origin_longitude_deg'), 'origin')] + [
            (w.latitude_deg, w.longitude_deg, f'via[{i}]') for i, w in enumerate(self.waypoints)
        ] + [(n('destination_latitude_deg'), n('destination_longitude_deg'), 'destination')]

    @functools.cached_property
    def levels(self) -> List[Tuple[float, float]]:
        """Return (altitude_m, mach) of every leg: the cruise level, changed at waypoints."""
        levels = [(self.number('cruise_altitude_m'), self.number('mach'))]
        for w in self.waypoints:
            levels.append((levels[-1][0] if w.altitude_m is None else w.altitude_m,
                           levels[-1][1] if w.mach is None else w.mach))
        return levels

    @functools.cached_property
    def start_air(self) -> Tuple[float, ...]:
        """Return the air at the start as the equations of motion see it (``air_at_start``)."""
        return air_at_start(self.request, self.weather)

    @functools.cached_property
    def wind_mps(self) -> float:
        """Return the wind speed at the start, m/s."""
        return math.hypot(self.start_air[4], self.start_air[5])

    @functools.cached_property
    def level_airspeeds_mps(self) -> List[float]:
        """Return each level's true airspeed: at the start, then in the ISA with the deviation."""
        deviation_k = self.number('isa_deviation_k')
        speeds = [self.number('mach') * self.start_air[3]]
        for altitude_m, mach in self.levels[1:]:
            temperature_k = isa_state(altitude_m)[0]
            speeds.append(mach * isa_state(altitude_m)[3]
                          * math.sqrt((temperature_k + deviation_k) / temperature_k))
        return speeds


def _check_route_id(c: _Checked) -> None:
    route_id = c.request.route_id
    if not isinstance(route_id, str) or len(route_id) > MAX_ROUTE_ID_LENGTH:
        raise InvalidRequest('route_id', f'must be a string of at most {MAX_ROUTE_ID_LENGTH} '
                             f'characters, got {len(str(route_id))}')
    if not route_id.isprintable():
        raise InvalidRequest('route_id', 'must contain printable characters only')


#: (request field in messages, RouteRequest attribute) of every number, in the order checked.
_NUMBER_FIELDS = (
    ('origin.latitude', 'origin_latitude_deg'), ('origin.longitude', 'origin_longitude_deg'),
    ('destination.latitude', 'destination_latitude_deg'),
    ('destination.longitude', 'destination_longitude_deg'),
    ('cruise_altitude_m', 'cruise_altitude_m'), ('mach', 'mach'), ('mass_kg', 'mass_kg'),
    ('wind_mps.x', 'wind_east_mps'), ('wind_mps.y', 'wind_north_mps'),
    ('sample_interval_s', 'sample_interval_s'), ('isa_deviation_k', 'isa_deviation_k'))


def _check_numbers_finite(c: _Checked) -> None:
    for field, attribute in _NUMBER_FIELDS:
        _finite(field, getattr(c.request, attribute))


def _check_isa_deviation(c: _Checked) -> None:
    _within('isa_deviation_k', c.number('isa_deviation_k'), -MAX_ISA_DEVIATION_K,
            MAX_ISA_DEVIATION_K, 'K')


def _check_departure_time(c: _Checked) -> None:
    if c.request.departure_unix_time_s is not None:
        _finite('departure_time', c.request.departure_unix_time_s)


def _check_weather_id(c: _Checked) -> None:
    weather_id = c.request.weather_id
    if not isinstance(weather_id, str) or len(weather_id) > MAX_WEATHER_ID_LENGTH:
        raise InvalidRequest('weather_id', f'must be a string of at most '
                             f'{MAX_WEATHER_ID_LENGTH} characters')


def _check_route_objective(c: _Checked) -> None:
    objective = c.request.route_objective
    if objective not in OBJECTIVES:
        raise InvalidRequest('route_objective', f'unknown objective '
                             f'{_shorten(str(objective))!r}; known: {", ".join(OBJECTIVES)}')
    if objective in (*SEARCH_OBJECTIVES, COST_OBJECTIVE) and c.request.waypoints:
        raise InvalidRequest('route_objective', f'{objective}: the search places the '
                             'waypoints itself; give no via waypoints (or great_circle)')


def _check_ends(c: _Checked) -> None:
    for end in ('origin', 'destination'):
        _within(f'{end}.latitude', c.number(f'{end}_latitude_deg'), -90.0, 90.0, 'deg')
        _within(f'{end}.longitude', c.number(f'{end}_longitude_deg'), -180.0, 180.0, 'deg')


def _check_earth_models(c: _Checked) -> None:
    models = tuple(c.request.earth_models)
    if not models:
        raise InvalidRequest('earth_models', f'must name at least one of {", ".join(MODEL_NAMES)}')
    for name in models:
        if name not in MODEL_NAMES:
            raise InvalidRequest('earth_models', f'unknown model {_shorten(str(name))!r}; '
                                 f'known: {", ".join(MODEL_NAMES)}')
    if len(set(models)) != len(models):
        raise InvalidRequest('earth_models', f'each model at most once, got {", ".join(models)}')


def _check_integrator(c: _Checked) -> None:
    if c.request.integrator not in INTEGRATORS:
        raise InvalidRequest('integrator', f'unknown integrator '
                             f'{_shorten(str(c.request.integrator))!r}; known: '
                             f'{", ".join(INTEGRATORS)}')


def _check_ranges(c: _Checked) -> None:
    # Outside the modelled ranges the request is malformed; inside them but beyond this
    # aircraft's limits it is well formed but not flyable by it (check_aircraft_limits).
    _within('cruise_altitude_m', c.number('cruise_altitude_m'), MIN_ALTITUDE_M, MAX_ALTITUDE_M,
            'm (ISA range)')
    mach, aircraft = c.number('mach'), c.aircraft
    if not 0.0 < mach <= MAX_MACH:
        raise InvalidRequest('mach', f'must be within (0, {MAX_MACH:g}] (subsonic cruise), '
                             f'got {mach:g}')
    _within('mass_kg', c.number('mass_kg'), aircraft.operating_empty_mass_kg,
            aircraft.maximum_takeoff_mass_kg,
            f'kg (operating empty to maximum take-off mass of {aircraft.name})')
    _within('sample_interval_s', c.number('sample_interval_s'), MIN_SAMPLE_INTERVAL_S,
            MAX_SAMPLE_INTERVAL_S, 's')


#: Waypoints a request may give.
MAX_WAYPOINTS = 100


def _check_waypoints(c: _Checked) -> None:
    """Check each waypoint's fields (via[i]...)."""
    waypoints = c.waypoints
    if len(waypoints) > MAX_WAYPOINTS:
        raise InvalidRequest('via', f'at most {MAX_WAYPOINTS} waypoints, got {len(waypoints)}')
    for index, waypoint in enumerate(waypoints):
        field = f'via[{index}]'
        if not isinstance(waypoint.name, str) or len(waypoint.name) > MAX_ROUTE_ID_LENGTH or (
                not waypoint.name.isprintable()):
            raise InvalidRequest(field, f'its name must be printable, at most '
                                 f'{MAX_ROUTE_ID_LENGTH} characters')
        _within(f'{field}.latitude', _finite(f'{field}.latitude', waypoint.latitude_deg),
                -90.0, 90.0, 'deg')
        _within(f'{field}.longitude', _finite(f'{field}.longitude', waypoint.longitude_deg),
                -180.0, 180.0, 'deg')
        if waypoint.altitude_m is not None:
            _within(f'{field}.altitude_m', _finite(f'{field}.altitude_m', waypoint.altitude_m),
                    MIN_ALTITUDE_M, MAX_ALTITUDE_M, 'm (ISA range)')
        if waypoint.mach is not None:
            value = _finite(f'{field}.mach', waypoint.mach)
            if not 0.0 < value <= MAX_MACH:
                raise InvalidRequest(f'{field}.mach', f'must be within (0, {MAX_MACH:g}] '
                                     f'(subsonic cruise), got {value:g}')


def _great_circle_m(lat_a, lon_a, lat_b, lon_b):
    phi_a, lam_a, phi_b, lam_b = map(math.radians, (lat_a, lon_a, lat_b, lon_b))
    return EARTH_RADIUS_M * float(geodesy.central_angle_rad(phi_a, lam_a, phi_b, lam_b))


def _check_leg(lat_a, lon_a, lat_b, lon_b, field, start_field):
    """Check one leg's ends (field names it): apart, not antipodal, away from the poles."""
    length_m = _great_circle_m(lat_a, lon_a, lat_b, lon_b)
    if length_m < MIN_ROUTE_LENGTH_M:
        if field == 'destination':
            raise InvalidRequest('destination', f'must be at least {MIN_ROUTE_LENGTH_M:g} m from '
                                 f'the origin, got {length_m:.1f} m')
        other = 'destination' if field == start_field else start_field
        raise InvalidRequest(field, f'is {length_m:.1f} m from the {other} next to it: the same '
                             f'point twice; consecutive points must be at least '
                             f'{MIN_ROUTE_LENGTH_M:g} m apart')
    if math.pi * EARTH_RADIUS_M - length_m < MIN_ANTIPODE_CLEARANCE_M:
        raise InvalidRequest(field, f'must not be (nearly) antipodal to the {start_field}: no '
                             'unique great circle; keep it more than '
                             f'{MIN_ANTIPODE_CLEARANCE_M / 1000:g} km from the antipode')
    phi_a, lam_a, phi_b, lam_b = map(math.radians, (lat_a, lon_a, lat_b, lon_b))
    top_deg = math.degrees(geodesy.highest_latitude_rad(phi_a, lam_a, phi_b, lam_b))
    if top_deg > MAX_ROUTE_LATITUDE_DEG:
        raise InvalidRequest(field, f'the great circle reaches latitude {top_deg:.2f} deg;'
                             f' routes must stay within +/-{MAX_ROUTE_LATITUDE_DEG:g} deg, where '
                             'geocentric longitude/latitude are regular')


def _check_legs(c: _Checked) -> None:
    for (lat_a, lon_a, field_a), (lat_b, lon_b, field_b) in zip(c.points[:-1], c.points[1:]):
        # A leg is named by its waypoint: the one it ends at, or the last one.
        field = field_a if field_b == 'destination' and c.waypoints else field_b
        _check_leg(lat_a, lon_a, lat_b, lon_b, field, field_a)


def _check_flat_latitude(c: _Checked) -> None:
    # The flat plan flown on the sphere is dead reckoning of its plane path: latitude
    # phi = phi1 + north / r, with north the plane coordinate (for one leg the rhumb line
    # at the initial course, phi1 + s cos(psi0) / r). It must not reach the pole region
    # where dead reckoning in longitude is singular. The legs are straight in the plane,
    # so the extremes are at the points.
    if not any(earth_model(model).plane for model in c.request.earth_models):
        return
    points = c.points
    lat1 = c.number('origin_latitude_deg')
    phi1, lam1 = math.radians(lat1), math.radians(c.number('origin_longitude_deg'))
    lowest_m = min(level[0] for level in c.levels)
    _, north = geodesy.azimuthal_equidistant_m(
        np.radians([p[0] for p in points]), np.radians([p[1] for p in points]), phi1, lam1)
    end_deg = max(abs(lat1 + math.degrees(n / (EARTH_RADIUS_M + lowest_m))) for n in north)
    if end_deg > MAX_ROUTE_LATITUDE_DEG:
        course = float(geodesy.initial_course_rad(phi1, lam1, *np.radians(points[1][:2])))
        raise Infeasible(
            'earth_models', 'flat: its plan (a rhumb line at a constant course of '
            f'{math.degrees(course):.1f} deg) flown on the sphere would reach latitude '
            f'{end_deg:.1f} deg, beyond +/-{MAX_ROUTE_LATITUDE_DEG:g}; plan this route '
            'without the flat model')


def _check_weather(c: _Checked) -> None:
    """Check that a weather field can serve the request: coverage of its start and ends."""
    request, weather = c.request, c.weather
    if weather is None:
        return
    if (c.number('wind_east_mps'), c.number('wind_north_mps')) != (0.0, 0.0):
        raise InvalidRequest('wind_mps', 'must be zero with a weather field (weather_id '
                             f'{_shorten(request.weather_id)!r}): the field gives the wind')
    if weather.has_temperature and c.number('isa_deviation_k') != 0.0:
        raise InvalidRequest('isa_deviation_k', 'must be 0 with a weather field that has its '
                             f'own temperature ({weather.name}); the deviation applies to '
                             'the ISA only')
    departure_s = departure_time_s(request, weather)
    if not weather.covers_time(departure_s):
        raise InvalidRequest('departure_time', f'{format_time_utc(departure_s)} is outside the '
                             f'times of {weather.name}: {weather.bounds_text()}')
    for name, lat, lon in (
            ('origin', request.origin_latitude_deg, request.origin_longitude_deg),
            ('destination', request.destination_latitude_deg,
             request.destination_longitude_deg)):
        if not weather.covers_position(lat, lon):
            raise InvalidRequest(name, f'({lat:g}, {lon:g}) is outside the area of '
                                 f'{weather.name}: {weather.bounds_text()}')
    pressure_pa = isa_state(request.cruise_altitude_m)[1]
    if not weather.covers_pressure(pressure_pa):
        raise InvalidRequest('cruise_altitude_m', f'{request.cruise_altitude_m:g} m (pressure '
                             f'altitude, {pressure_pa / 100:.1f} hPa) is outside the levels of '
                             f'{weather.name}: {weather.bounds_text()}')


def _check_wind(c: _Checked) -> None:
    # The air at the start, as the equations of motion will see it; the other levels in
    # the ISA with its deviation (a field's wind is checked at the start, where it is known).
    where = 'wind_mps' if c.weather is None else 'weather_id'
    for (altitude_m, mach), airspeed_mps in zip(c.levels, c.level_airspeeds_mps):
        if c.wind_mps >= airspeed_mps:
            raise InvalidRequest(where, f'wind speed must be below the airspeed '
                                 f'{airspeed_mps:.1f} m/s (Mach {mach:g} at '
                                 f'{altitude_m:g} m), got {c.wind_mps:.1f} m/s')


def _check_sample_count(c: _Checked) -> None:
    interval_s, max_samples = c.number('sample_interval_s'), c.max_samples
    length_m = 0.0
    for (lat_a, lon_a, _), (lat_b, lon_b, _) in zip(c.points[:-1], c.points[1:]):
        length_m += _great_circle_m(lat_a, lon_a, lat_b, lon_b)
    ground_mps = min(c.level_airspeeds_mps) - c.wind_mps
    expected_samples = int(length_m / ground_mps * 1.05 / interval_s) + 2
    if expected_samples > max_samples:
        shortest = length_m / ground_mps * 1.05 / (max_samples - 2)
        raise InvalidRequest('sample_interval_s', f'gives about {expected_samples} samples, more '
                             f'than the cap of {max_samples}; must be at least {shortest:.3g} s '
                             'for this route')


#: The checks of a request, run in this order: each raises InvalidRequest or Infeasible
#: naming the field at fault; the first to fail is the answer.
CHECKS = (
    _check_route_id, _check_numbers_finite, _check_isa_deviation, _check_departure_time,
    _check_weather_id, _check_route_objective, _check_ends, _check_earth_models,
    _check_integrator, _check_ranges, _check_waypoints, _check_legs, _check_flat_latitude,
    _check_weather, _check_wind, _check_sample_count, check_aircraft_limits, check_whole_flight,
    check_cost_index, check_vertical)
#: The checks after the route's fly-by turns, checked where its legs are made (``route.
#: request_legs``): the order clients have seen errors in (``planner.validated_legs``).
AFTER_LEGS_CHECKS = (check_start_thrust,)


def validate_request(request: RouteRequest, aircraft: Aircraft, max_samples: int,
                     weather: Optional[WeatherField] = None,
                     checks: Sequence[Callable[[_Checked], None]] = CHECKS,
                     checked: Optional[_Checked] = None) -> _Checked:
    """
    Check every field of a RouteRequest; raise InvalidRequest or Infeasible naming the culprit.

    ``aircraft`` is the Aircraft the request names (the caller looks it up and reports an
    unknown name); ``max_samples`` the cap on samples per trajectory. ``weather`` is the
    WeatherField the plan flies through (None: the ISA and the constant wind), which must
    cover the departure, both ends and the cruise level. ``checks`` are the checks to run
    (``AFTER_LEGS_CHECKS`` after the legs, whose fly-by turns ``route.request_legs`` checks).
    Returns what the checks derived; passed back as ``checked``, later checks reuse it.
    """
    checked = checked or _Checked(request, aircraft, max_samples, weather)
    for check in checks:
        check(checked)
    return checked
