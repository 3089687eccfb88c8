# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The route request as plain values (SI units, degrees for positions) and its validation.

Every range check of the project lives in :func:`validate_request`; the ROS node and the
command line only convert their inputs into a RouteRequest. Field names in messages are the
ROS request's (``origin.latitude``, ``wind_mps``, ...), so a client can find the culprit.
"""

from dataclasses import dataclass
import math
from typing import Optional, Tuple

from cruise_planner.physics import geodesy
from cruise_planner.physics.aerodynamics import dynamic_pressure_pa
from cruise_planner.physics.air import air_at_start
from cruise_planner.physics.air import departure_time_s
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.atmosphere import MAX_ALTITUDE_M
from cruise_planner.physics.atmosphere import MIN_ALTITUDE_M
from cruise_planner.physics.earth import EARTH_RADIUS_M
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.gravity import normal_gravity_mps2
from cruise_planner.physics.integrate import INTEGRATORS
from cruise_planner.physics.layout import MODEL_NAMES
from cruise_planner.physics.layout import PARAMETER_SIZE
from cruise_planner.physics.performance import drag_coefficient_at
from cruise_planner.physics.performance import pack_aircraft
from cruise_planner.physics.performance import thrust_available_at
from cruise_planner.physics.weather import format_time_utc
import numpy as np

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
class RouteRequest:
    """
    One planning request, fully specified: ``cruise_planner.resolver`` fills the defaults.

    Only what is absent by nature has a value here: no wind, the generic route id, no weather
    field, no departure time and the ISA itself. ``weather_id`` names the weather field the
    plan is given (for the record; ``physics.plan`` takes the field itself);
    ``departure_unix_time_s`` is in seconds since the Unix epoch (UTC), None meaning the
    field's first time; ``isa_deviation_k`` is added to the ISA temperature where no field
    gives the temperature.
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
    weather_id: str = ''
    departure_unix_time_s: Optional[float] = None
    isa_deviation_k: float = 0.0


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


def validate_request(request, aircraft, max_samples, weather=None):
    """
    Check every field of a RouteRequest; raise InvalidRequest or Infeasible naming the culprit.

    ``aircraft`` is the Aircraft the request names (the caller looks it up and reports an
    unknown name); ``max_samples`` the cap on samples per trajectory; ``weather`` the
    WeatherField the plan flies through (None: the ISA and the constant wind), which must
    cover the departure, both ends and the cruise level.
    """
    if not isinstance(request.route_id, str) or len(request.route_id) > MAX_ROUTE_ID_LENGTH:
        raise InvalidRequest('route_id', f'must be a string of at most {MAX_ROUTE_ID_LENGTH} '
                             f'characters, got {len(str(request.route_id))}')
    if not request.route_id.isprintable():
        raise InvalidRequest('route_id', 'must contain printable characters only')
    lat1 = _finite('origin.latitude', request.origin_latitude_deg)
    lon1 = _finite('origin.longitude', request.origin_longitude_deg)
    lat2 = _finite('destination.latitude', request.destination_latitude_deg)
    lon2 = _finite('destination.longitude', request.destination_longitude_deg)
    altitude_m = _finite('cruise_altitude_m', request.cruise_altitude_m)
    mach = _finite('mach', request.mach)
    mass_kg = _finite('mass_kg', request.mass_kg)
    wind_e = _finite('wind_mps.x', request.wind_east_mps)
    wind_n = _finite('wind_mps.y', request.wind_north_mps)
    interval_s = _finite('sample_interval_s', request.sample_interval_s)
    deviation_k = _finite('isa_deviation_k', request.isa_deviation_k)
    _within('isa_deviation_k', deviation_k, -MAX_ISA_DEVIATION_K, MAX_ISA_DEVIATION_K, 'K')
    if request.departure_unix_time_s is not None:
        _finite('departure_time', request.departure_unix_time_s)
    if (not isinstance(request.weather_id, str)
            or len(request.weather_id) > MAX_WEATHER_ID_LENGTH):
        raise InvalidRequest('weather_id', f'must be a string of at most '
                             f'{MAX_WEATHER_ID_LENGTH} characters')
    _within('origin.latitude', lat1, -90.0, 90.0, 'deg')
    _within('origin.longitude', lon1, -180.0, 180.0, 'deg')
    _within('destination.latitude', lat2, -90.0, 90.0, 'deg')
    _within('destination.longitude', lon2, -180.0, 180.0, 'deg')

    models = tuple(request.earth_models)
    if not models:
        raise InvalidRequest('earth_models', f'must name at least one of {", ".join(MODEL_NAMES)}')
    for name in models:
        if name not in MODEL_NAMES:
            raise InvalidRequest('earth_models', f'unknown model {_shorten(str(name))!r}; '
                                 f'known: {", ".join(MODEL_NAMES)}')
    if len(set(models)) != len(models):
        raise InvalidRequest('earth_models', f'each model at most once, got {", ".join(models)}')
    if request.integrator not in INTEGRATORS:
        raise InvalidRequest('integrator', f'unknown integrator '
                             f'{_shorten(str(request.integrator))!r}; known: '
                             f'{", ".join(INTEGRATORS)}')

    # Outside the modelled ranges the request is malformed; inside them but beyond this
    # aircraft's limits it is well formed but not flyable by it (Infeasible, checked below).
    _within('cruise_altitude_m', altitude_m, MIN_ALTITUDE_M, MAX_ALTITUDE_M, 'm (ISA range)')
    if not 0.0 < mach <= MAX_MACH:
        raise InvalidRequest('mach', f'must be within (0, {MAX_MACH:g}] (subsonic cruise), '
                             f'got {mach:g}')
    _within('mass_kg', mass_kg, aircraft.operating_empty_mass_kg,
            aircraft.maximum_takeoff_mass_kg,
            f'kg (operating empty to maximum take-off mass of {aircraft.name})')
    _within('sample_interval_s', interval_s, MIN_SAMPLE_INTERVAL_S, MAX_SAMPLE_INTERVAL_S, 's')

    phi1, lam1, phi2, lam2 = map(math.radians, (lat1, lon1, lat2, lon2))
    length_m = EARTH_RADIUS_M * float(geodesy.central_angle_rad(phi1, lam1, phi2, lam2))
    if length_m < MIN_ROUTE_LENGTH_M:
        raise InvalidRequest('destination', f'must be at least {MIN_ROUTE_LENGTH_M:g} m from the '
                             f'origin, got {length_m:.1f} m')
    if math.pi * EARTH_RADIUS_M - length_m < MIN_ANTIPODE_CLEARANCE_M:
        raise InvalidRequest('destination', 'must not be (nearly) antipodal to the origin: no '
                             'unique great circle; keep it more than '
                             f'{MIN_ANTIPODE_CLEARANCE_M / 1000:g} km from the antipode')
    top_deg = math.degrees(geodesy.highest_latitude_rad(phi1, lam1, phi2, lam2))
    if top_deg > MAX_ROUTE_LATITUDE_DEG:
        raise InvalidRequest('destination', f'the great circle reaches latitude {top_deg:.2f} deg;'
                             f' routes must stay within +/-{MAX_ROUTE_LATITUDE_DEG:g} deg, where '
                             'geocentric longitude/latitude are regular')

    if 'flat' in models:
        # The flat plan flown on the sphere is a rhumb line at the initial course; its
        # latitude grows linearly with distance, phi = phi1 + s cos(psi0) / r, and it must
        # not reach the pole region where dead reckoning in longitude is singular.
        course = float(geodesy.initial_course_rad(phi1, lam1, phi2, lam2))
        rise_rad = length_m * math.cos(course) / (EARTH_RADIUS_M + altitude_m)
        end_deg = lat1 + math.degrees(rise_rad)
        if abs(end_deg) > MAX_ROUTE_LATITUDE_DEG:
            raise Infeasible(
                'earth_models', 'flat: its plan (a rhumb line at a constant course of '
                f'{math.degrees(course):.1f} deg) flown on the sphere would reach latitude '
                f'{end_deg:.1f} deg, beyond +/-{MAX_ROUTE_LATITUDE_DEG:g}; plan this route '
                'without the flat model')

    if weather is not None:
        _check_weather(request, weather, (wind_e, wind_n), deviation_k)
    # The air at the start, as the equations of motion will see it.
    _, pressure, density, sound_speed, start_wind_e, start_wind_n = air_at_start(request,
                                                                                 weather)
    airspeed = mach * sound_speed
    wind = math.hypot(start_wind_e, start_wind_n)
    if wind >= airspeed:
        where = 'wind_mps' if weather is None else 'weather_id'
        raise InvalidRequest(where, f'wind speed must be below the airspeed '
                             f'{airspeed:.1f} m/s (Mach {mach:g} at {altitude_m:g} m), '
                             f'got {wind:.1f} m/s at the origin')
    expected_samples = int(length_m / (airspeed - wind) * 1.05 / interval_s) + 2
    if expected_samples > max_samples:
        shortest = length_m / (airspeed - wind) * 1.05 / (max_samples - 2)
        raise InvalidRequest('sample_interval_s', f'gives about {expected_samples} samples, more '
                             f'than the cap of {max_samples}; must be at least {shortest:.3g} s '
                             'for this route')

    if altitude_m > aircraft.ceiling_m:
        raise Infeasible('cruise_altitude_m', f'{altitude_m:g} m is above the ceiling of '
                         f'{aircraft.name}, {aircraft.ceiling_m:g} m; must be within '
                         f'[0, {aircraft.ceiling_m:g}] m')
    if mach > aircraft.maximum_operating_mach:
        raise Infeasible('mach', f'{mach:g} is above the maximum operating Mach of '
                         f'{aircraft.name}; must be within (0, '
                         f'{aircraft.maximum_operating_mach:g}]')

    # Level-flight thrust required at the start against thrust available, both from the
    # aircraft's own performance model (the kernels the integration uses).
    params = pack_aircraft(np.zeros(PARAMETER_SIZE), aircraft)
    weight_n = mass_kg * normal_gravity_mps2(phi1, altitude_m)
    q = dynamic_pressure_pa(density, airspeed)
    cl = weight_n / (q * aircraft.reference_area_m2)
    required_n = q * aircraft.reference_area_m2 * drag_coefficient_at(cl, mach, params)
    available_n = thrust_available_at(pressure, density, mach, altitude_m, params)
    if required_n > available_n:
        raise Infeasible('cruise_altitude_m, mach, mass_kg',
                         f'thrust required {required_n / 1000:.1f} kN exceeds thrust '
                         f'available {available_n / 1000:.1f} kN ({aircraft.engine_count} x '
                         f'{aircraft.engine_name or "engine"}) at {altitude_m:g} m, '
                         f'Mach {mach:g}, {mass_kg:g} kg')


def _check_weather(request, weather, constant_wind, deviation_k):
    """Check that a weather field can serve the request: coverage of its start and ends."""
    if constant_wind != (0.0, 0.0):
        raise InvalidRequest('wind_mps', 'must be zero with a weather field (weather_id '
                             f'{_shorten(request.weather_id)!r}): the field gives the wind')
    if weather.has_temperature and deviation_k != 0.0:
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
