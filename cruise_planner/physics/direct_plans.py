# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Many direct cruises checked and packed with arrays: the batch's way around per-plan Python.

A :class:`DirectFlights` holds a chunk's direct cruises (no waypoints, no weather field, no
route search, ``rk4``) as arrays, one entry per flight. :func:`surely_valid` says which of
them ``request.validate_request`` (all its checks, and the thrust check after the legs)
certainly accepts: the same checks on arrays, each with a margin, so that a flight it
accepts is one the single plan accepts; a flight it does not accept is left to the caller's
single-plan path, which names the error. :func:`pack_direct` packs model plans of accepted
flights as ``packing.kernel_arrays`` and ``packing.initial_state`` do, one array operation
per quantity for the whole chunk: the aircraft's, the model's and the settings' part of the
parameter vector from a template packed once per (aircraft, model, settings), the route's
great circle with numpy (``route._sphere_legs``' formulas; the ellipsoid's geodesic table
still through geographiclib, per plan, as the single plan's), the start's speed compiled.
The packed plans run through ``batch.plan_many``. :func:`route_distances_m` gives the
summaries' great-circle and WGS-84 geodesic lengths, the latter through PROJ's geodesic
routines (``pyproj.Geod``: Karney's algorithm, as geographiclib's, in C and on arrays; equal
to geographiclib's to 1e-15).
"""

from dataclasses import dataclass
import functools
import math
from typing import Dict, List, Sequence, Tuple

from cruise_planner.physics import layout as L
from cruise_planner.physics.aerodynamics import dynamic_pressure_pa
from cruise_planner.physics.air import air_at
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.atmosphere import MAX_ALTITUDE_M
from cruise_planner.physics.atmosphere import MIN_ALTITUDE_M
from cruise_planner.physics.earth import EARTH_RADIUS_M
from cruise_planner.physics.earth_models import earth_model
from cruise_planner.physics.geodesic_path import course_at_height_rad
from cruise_planner.physics.geodesic_path import geodesic_table
from cruise_planner.physics.geodesy import central_angle_rad
from cruise_planner.physics.geodesy import initial_course_rad
from cruise_planner.physics.gravity import normal_gravity_mps2
from cruise_planner.physics.packing import kernel_parameters
from cruise_planner.physics.performance import drag_coefficient_at
from cruise_planner.physics.performance import thrust_available_at
from cruise_planner.physics.request import MAX_ISA_DEVIATION_K
from cruise_planner.physics.request import MAX_MACH
from cruise_planner.physics.request import MAX_ROUTE_LATITUDE_DEG
from cruise_planner.physics.request import MIN_ANTIPODE_CLEARANCE_M
from cruise_planner.physics.request import MIN_ROUTE_LENGTH_M
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.settings import PlannerSettings
from cruise_planner.physics.whole_flight_request import ELEVATION_RANGE_M
from numba import njit
import numpy as np

#: Relative margin of every check: a flight this close to a limit is left to the single plan.
MARGIN = 1e-6
#: Margin of the latitude limits, deg.
LATITUDE_MARGIN_DEG = 1e-4


@dataclass
class DirectFlights:
    """
    Direct cruises, one entry per flight: ends (deg), level, mass, air, aircraft, elevations.

    ``origin_elevation_m`` / ``destination_elevation_m``: the ends' (an airport's, 0 for
    coordinates), which the whole flight's check reads even for a cruise.
    """

    origin_deg: np.ndarray        # (n, 2) latitude, longitude
    destination_deg: np.ndarray   # (n, 2)
    altitude_m: np.ndarray
    mach: np.ndarray
    mass_kg: np.ndarray
    wind_east_mps: np.ndarray
    wind_north_mps: np.ndarray
    isa_deviation_k: np.ndarray
    origin_elevation_m: np.ndarray
    destination_elevation_m: np.ndarray
    aircraft: List[Aircraft]
    sample_interval_s: float

    def request(self, index: int, model: str) -> RouteRequest:
        """Return flight index as a one-model RouteRequest (a template's, and the tests')."""
        return RouteRequest(
            float(self.origin_deg[index, 0]), float(self.origin_deg[index, 1]),
            float(self.destination_deg[index, 0]), float(self.destination_deg[index, 1]),
            cruise_altitude_m=float(self.altitude_m[index]), mach=float(self.mach[index]),
            mass_kg=float(self.mass_kg[index]), aircraft=self.aircraft[index].name,
            earth_models=(model,), sample_interval_s=self.sample_interval_s,
            integrator='rk4', wind_east_mps=float(self.wind_east_mps[index]),
            wind_north_mps=float(self.wind_north_mps[index]),
            isa_deviation_k=float(self.isa_deviation_k[index]))


def _aircraft_array(flights, attribute):
    return np.array([getattr(aircraft, attribute) for aircraft in flights.aircraft], float)


def _top_latitude_deg(lat1, lon1, lat2, lon2):
    # request.highest_latitude_rad on arrays: the segment's vertex where the course turns.
    course1 = initial_course_rad(lat1, lon1, lat2, lon2)
    course2 = initial_course_rad(lat2, lon2, lat1, lon1) + math.pi
    ends = np.maximum(np.abs(lat1), np.abs(lat2))
    vertex = np.arccos(np.minimum(1.0, np.abs(np.sin(course1) * np.cos(lat1))))
    top = np.where(np.cos(course1) * np.cos(course2) < 0.0, np.maximum(ends, vertex), ends)
    return np.degrees(top)


def _route_checks(flights, has_flat):
    # request._check_legs and _check_flat_latitude, with margins.
    lat1, lon1 = np.radians(flights.origin_deg[:, 0]), np.radians(flights.origin_deg[:, 1])
    lat2 = np.radians(flights.destination_deg[:, 0])
    lon2 = np.radians(flights.destination_deg[:, 1])
    length_m = EARTH_RADIUS_M * central_angle_rad(lat1, lon1, lat2, lon2)
    ok = length_m >= MIN_ROUTE_LENGTH_M * (1.0 + MARGIN)
    ok &= math.pi * EARTH_RADIUS_M - length_m >= MIN_ANTIPODE_CLEARANCE_M * (1.0 + MARGIN)
    ok &= _top_latitude_deg(lat1, lon1, lat2, lon2) <= MAX_ROUTE_LATITUDE_DEG - (
        LATITUDE_MARGIN_DEG)
    north_m = length_m * np.cos(initial_course_rad(lat1, lon1, lat2, lon2))
    end_deg = np.maximum(np.abs(flights.origin_deg[:, 0]), np.abs(
        flights.origin_deg[:, 0] + np.degrees(north_m / (EARTH_RADIUS_M + flights.altitude_m))))
    ok &= ~has_flat | (end_deg <= MAX_ROUTE_LATITUDE_DEG - LATITUDE_MARGIN_DEG)
    return ok, length_m


@njit(cache=True, error_model='numpy')
def _start_air(params, states, plan_table, field_table, out):
    # air.air_at at each start state: temperature, pressure, density, sound speed, wind.
    tables = (plan_table, field_table)
    for i in range(states.shape[0]):
        out[i, :] = air_at(states[i], params[i], tables)


@njit(cache=True, error_model='numpy')
def _start_thrust(params, start_air, airspeed_mps, mass_kg, latitude_rad, altitude_m,
                  mach, out):
    # aircraft_checks.check_start_thrust: (required, available) N at the start of each.
    for i in range(params.shape[0]):
        p = params[i]
        weight_n = mass_kg[i] * normal_gravity_mps2(latitude_rad[i], altitude_m[i])
        q = dynamic_pressure_pa(start_air[i, 2], airspeed_mps[i])
        cl = weight_n / (q * p[L.P_AREA])
        out[i, 0] = q * p[L.P_AREA] * drag_coefficient_at(cl, mach[i], p)
        out[i, 1] = thrust_available_at(start_air[i, 1], start_air[i, 2], mach[i],
                                        altitude_m[i], p)


def _air_checks(flights, settings, length_m):
    # request._check_wind, _check_sample_count and the start thrust, with margins. The air
    # at the start as air.air_at_start sees it: a parameter vector of the air block only.
    count = len(flights.aircraft)
    air_params = np.zeros((count, L.PARAMETER_SIZE))
    air_params[:, L.P_WIND_EAST] = flights.wind_east_mps
    air_params[:, L.P_WIND_NORTH] = flights.wind_north_mps
    air_params[:, L.P_ISA_DEVIATION] = flights.isa_deviation_k
    states = np.zeros((count, L.STATE_SIZE))
    states[:, L.LATITUDE] = np.radians(flights.origin_deg[:, 0])
    states[:, L.LONGITUDE] = np.radians(flights.origin_deg[:, 1])
    states[:, L.ALTITUDE] = flights.altitude_m
    air = np.empty((count, 6))
    _start_air(air_params, states, L.EMPTY_PLAN_TABLE, L.EMPTY_FIELD_TABLE, air)
    airspeed = flights.mach * air[:, 3]
    wind = np.hypot(air[:, 4], air[:, 5])
    ok = wind < airspeed * (1.0 - MARGIN)
    ground = np.where(ok, airspeed - wind, 1.0)
    samples = length_m / ground * 1.05 / flights.sample_interval_s + 2.0
    ok &= samples <= settings.max_samples - 1.0
    thrust = np.empty((count, 2))
    # The aircraft block of a template is performance.pack_aircraft's.
    _start_thrust(templates(flights.aircraft, 'sphere', settings), air, airspeed,
                  flights.mass_kg, states[:, L.LATITUDE], flights.altitude_m, flights.mach,
                  thrust)
    return ok & (thrust[:, 0] <= thrust[:, 1] * (1.0 - MARGIN))


def surely_valid(flights: DirectFlights, has_flat: np.ndarray,
                 settings: PlannerSettings) -> np.ndarray:
    """
    Return which flights ``validate_request`` certainly accepts (as direct cruises).

    ``has_flat``: whether each flight's models include ``flat`` (its rhumb-line check). The
    models, the integrator, the sample interval and the defaults of the whole flight are the
    caller's to check (the same for every flight, or one text per flight).
    """
    numbers = np.column_stack([flights.origin_deg, flights.destination_deg, flights.altitude_m,
                               flights.mach, flights.mass_kg, flights.wind_east_mps,
                               flights.wind_north_mps, flights.isa_deviation_k])
    ok = np.all(np.isfinite(numbers), axis=1)
    numbers = np.where(np.isfinite(numbers), numbers, 0.0)
    altitude, mach, mass, east, north, deviation = numbers[:, 4:].T
    flights = DirectFlights(numbers[:, 0:2], numbers[:, 2:4], altitude, mach, mass, east, north,
                            deviation, flights.origin_elevation_m,
                            flights.destination_elevation_m, flights.aircraft,
                            flights.sample_interval_s)
    ok &= np.abs(flights.isa_deviation_k) <= MAX_ISA_DEVIATION_K
    for ends in (flights.origin_deg, flights.destination_deg):
        ok &= (np.abs(ends[:, 0]) <= 90.0) & (np.abs(ends[:, 1]) <= 180.0)
    ok &= (flights.altitude_m >= MIN_ALTITUDE_M) & (flights.altitude_m <= MAX_ALTITUDE_M)
    ok &= (flights.mach > 0.0) & (flights.mach <= MAX_MACH)
    ok &= flights.mass_kg >= _aircraft_array(flights, 'operating_empty_mass_kg')
    ok &= flights.mass_kg <= _aircraft_array(flights, 'maximum_takeoff_mass_kg')
    ok &= flights.altitude_m <= _aircraft_array(flights, 'ceiling_m')
    ok &= flights.mach <= _aircraft_array(flights, 'maximum_operating_mach')
    for elevation in (flights.origin_elevation_m, flights.destination_elevation_m):
        ok &= (elevation >= ELEVATION_RANGE_M[0]) & (elevation <= ELEVATION_RANGE_M[1])
    route_ok, length_m = _route_checks(flights, has_flat)
    ok &= route_ok
    if ok.any():
        ok[ok] &= _air_checks(subset(flights, ok), settings, length_m[ok])
    return ok


def subset(flights: DirectFlights, mask: np.ndarray) -> DirectFlights:
    """Return the flights where mask is true."""
    return DirectFlights(
        flights.origin_deg[mask], flights.destination_deg[mask], flights.altitude_m[mask],
        flights.mach[mask], flights.mass_kg[mask], flights.wind_east_mps[mask],
        flights.wind_north_mps[mask], flights.isa_deviation_k[mask],
        flights.origin_elevation_m[mask], flights.destination_elevation_m[mask],
        [aircraft for aircraft, keep in zip(flights.aircraft, mask) if keep],
        flights.sample_interval_s)


#: Templates by (id of the aircraft, model, id of the settings): (aircraft, settings, p),
#: the objects kept so that their ids stay theirs.
_TEMPLATES: Dict[Tuple[int, str, int], Tuple[Aircraft, PlannerSettings, np.ndarray]] = {}


def _template(aircraft: Aircraft, model: str, settings: PlannerSettings) -> np.ndarray:
    # The parameter vector of a direct Zagreb-London plan of this aircraft and model: every
    # entry but the route's, the level's and the air's (written per plan by pack_direct).
    key = (id(aircraft), model, id(settings))
    entry = _TEMPLATES.get(key)
    if entry is not None and entry[0] is aircraft and entry[1] is settings:
        return entry[2]
    request = RouteRequest(45.743, 16.069, 51.47, -0.454, cruise_altitude_m=10000.0,
                           mach=0.8, mass_kg=aircraft.reference_mass_kg,
                           aircraft=aircraft.name, earth_models=(model,),
                           sample_interval_s=30.0, integrator='rk4')
    params, _ = kernel_parameters(request, aircraft, model, settings)
    params.flags.writeable = False
    if len(_TEMPLATES) > 1024:
        _TEMPLATES.clear()
    _TEMPLATES[key] = (aircraft, settings, params)
    return params


def templates(aircraft: Sequence[Aircraft], model: str,
              settings: PlannerSettings) -> np.ndarray:
    """Return the template parameter vectors of a model for each aircraft, (n, size)."""
    first: Dict[int, int] = {}
    for index, one in enumerate(aircraft):
        first.setdefault(id(one), index)
    unique = np.array([_template(aircraft[index], model, settings) for index in first.values()])
    position = {key: row for row, key in enumerate(first)}
    return unique[[position[id(one)] for one in aircraft]].reshape(len(aircraft), -1)


@njit(cache=True, error_model='numpy')
def _constant_gravity(latitude_rad, altitude_m, out):
    # The flat model's gravity (packing.kernel_arrays) of each plan.
    for i in range(latitude_rad.size):
        out[i] = normal_gravity_mps2(latitude_rad[i], altitude_m[i])


@dataclass
class PackedPlans:
    """Model plans packed for ``batch.plan_many`` (its arguments, in its order)."""

    initial_states: np.ndarray
    params: np.ndarray
    plan_tables: np.ndarray
    table_bounds: np.ndarray
    ends_rad: np.ndarray
    checked_series: np.ndarray
    empty_mass_kg: np.ndarray
    sample_interval_s: np.ndarray


def _leg_rows(lat1, lon1, lat2, lon2, radius_m):
    # route._sphere_legs for one leg per plan.
    rows = np.zeros((lat1.size, L.LEG_ROW))
    cl1, cl2 = np.cos(lat1), np.cos(lat2)
    origin = np.column_stack([cl1 * np.cos(lon1), cl1 * np.sin(lon1), np.sin(lat1)])
    destination = np.column_stack([cl2 * np.cos(lon2), cl2 * np.sin(lon2), np.sin(lat2)])
    normal = _cross(origin, destination)
    normal /= np.sqrt(np.sum(normal * normal, axis=1))[:, np.newaxis]
    rows[:, L.LEG_ORIGIN:L.LEG_ORIGIN + 3] = origin
    rows[:, L.LEG_NORMAL:L.LEG_NORMAL + 3] = normal
    rows[:, L.LEG_TANGENT:L.LEG_TANGENT + 3] = _cross(normal, origin)
    angle = central_angle_rad(lat1, lon1, lat2, lon2)
    rows[:, L.LEG_ANGLE] = angle
    rows[:, L.LEG_LENGTH] = radius_m * angle
    rows[:, L.LEG_COURSE] = initial_course_rad(lat1, lon1, lat2, lon2)
    return rows


def _cross(a, b):
    return np.column_stack([a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1],
                            a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                            a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]])


@functools.lru_cache(maxsize=4)
def _geod(semi_major_m: float, flattening: float):
    import pyproj
    return pyproj.Geod(a=semi_major_m, f=flattening)


def _geodesic_tables(rows, ends_deg, altitude_m, semi_major_m, flattening):
    # The ellipsoid's geodesic tables, one per plan, with geographiclib as the single plan
    # packs them (geodesic_path.geodesic_table): PROJ's nodes differ from them in the last
    # bits, and the reported arrival miss (millimetres) by nanometres.
    tables = []
    for row, (lat1, lon1, lat2, lon2), height_m in zip(rows, ends_deg, altitude_m):
        table, spacing_m, length_m, azimuth_rad = geodesic_table(
            lat1, lon1, lat2, lon2, semi_major_m, flattening)
        row[L.LEG_LENGTH] = length_m
        row[L.LEG_COURSE] = course_at_height_rad(azimuth_rad, math.radians(lat1), height_m,
                                                 semi_major_m, flattening)
        row[L.LEG_GEODESIC_SEGMENTS] = table.size // L.GEODESIC_ROW
        row[L.LEG_GEODESIC_SPACING] = spacing_m
        row[L.LEG_GEODESIC_OFFSET] = L.LEG_ROW
        tables.append(table)
    return tables


@njit(cache=True, error_model='numpy')
def _initial_states(states, params, plan_tables, table_bounds, field_table, mach):
    # packing.initial_state: the speed of the commanded Mach in the air at the start.
    for i in range(states.shape[0]):
        y, p = states[i], params[i]
        tables = (plan_tables[table_bounds[i]:table_bounds[i + 1]], field_table)
        course = y[L.COURSE]
        _, _, _, sound_speed, wind_e, wind_n = air_at(y, p, tables)
        airspeed = mach[i] * sound_speed
        wind_along = wind_e * math.sin(course) + wind_n * math.cos(course)
        wind_cross = wind_e * math.cos(course) - wind_n * math.sin(course)
        y[L.SPEED] = wind_along + math.sqrt(airspeed ** 2 - wind_cross ** 2)


def _group_parameters(flights, index, model, settings):
    # The parameter vectors and leg rows of the plans of one model, flights ``index``.
    earth = earth_model(model)
    params = templates([flights.aircraft[flight] for flight in index], model, settings)
    lat1, lon1 = np.radians(flights.origin_deg[index]).T
    lat2, lon2 = np.radians(flights.destination_deg[index]).T
    altitude_m, mach = flights.altitude_m[index], flights.mach[index]
    _constant_gravity(lat1, altitude_m, params[:, L.P_CONSTANT_GRAVITY])
    params[:, L.P_MACH] = mach
    params[:, L.P_ALTITUDE] = altitude_m
    params[:, L.P_WIND_EAST] = flights.wind_east_mps[index]
    params[:, L.P_WIND_NORTH] = flights.wind_north_mps[index]
    params[:, L.P_ISA_DEVIATION] = flights.isa_deviation_k[index]
    params[:, L.P_WEATHER] = 0.0
    rows = _leg_rows(lat1, lon1, lat2, lon2, earth.radius_m)
    geodesics = None
    if earth.ellipsoidal:
        ends = np.column_stack([flights.origin_deg[index], flights.destination_deg[index]])
        geodesics = _geodesic_tables(rows, ends, altitude_m, earth.radius_m, earth.flattening)
    rows[:, L.LEG_SWITCH_ALONG] = rows[:, L.LEG_LENGTH]
    rows[:, L.LEG_ALTITUDE] = altitude_m
    rows[:, L.LEG_MACH] = mach
    rows[:, L.LEG_PASSED_TIME:L.LEG_PASSED_M + 1] = math.nan
    params[:, L.P_LEG:L.P_LEG + L.LEG_ROW] = rows
    params[:, L.P_LEG_TABLE_OFFSET] = 0.0
    params[:, L.P_LEG_COUNT] = 1.0
    params[:, L.P_ROUTE_TOTAL_M] = rows[:, L.LEG_LENGTH]
    if earth.ellipsoidal:
        params[:, L.P_GEODESIC_OFFSET] = rows[:, L.LEG_GEODESIC_OFFSET]
        params[:, L.P_GEODESIC_SEGMENTS] = rows[:, L.LEG_GEODESIC_SEGMENTS]
        params[:, L.P_GEODESIC_SPACING] = rows[:, L.LEG_GEODESIC_SPACING]
    return params, rows, geodesics


def pack_direct(flights: DirectFlights, plans: Sequence[Tuple[int, str]],
                settings: PlannerSettings, checked: Dict[str, np.ndarray]) -> PackedPlans:
    """
    Pack model plans (flight index, model) of accepted flights for ``batch.plan_many``.

    ``checked``: ``outputs.checked_series_mask`` of each aircraft, by name.
    """
    count = len(plans)
    flight_of = np.array([flight for flight, _ in plans], dtype=np.int64)
    params = np.empty((count, L.PARAMETER_SIZE))
    tables: List[np.ndarray] = [L.EMPTY_PLAN_TABLE] * count
    by_model: Dict[str, List[int]] = {}
    for position, (_, model) in enumerate(plans):
        by_model.setdefault(model, []).append(position)
    for model, positions in by_model.items():
        where = np.array(positions, dtype=np.int64)
        group, rows, geodesics = _group_parameters(flights, flight_of[where], model, settings)
        params[where] = group
        for row, position in enumerate(positions):
            tables[position] = (rows[row] if geodesics is None
                                else np.concatenate([rows[row], geodesics[row]]))
    bounds = np.zeros(count + 1, dtype=np.int64)
    np.cumsum([table.size for table in tables], out=bounds[1:])
    states = np.zeros((count, L.STATE_SIZE))
    states[:, L.COURSE] = params[:, L.P_INITIAL_COURSE]
    states[:, L.LONGITUDE] = np.radians(flights.origin_deg[flight_of, 1])
    states[:, L.LATITUDE] = np.radians(flights.origin_deg[flight_of, 0])
    states[:, L.ALTITUDE] = flights.altitude_m[flight_of]
    states[:, L.MASS] = flights.mass_kg[flight_of]
    plan_tables = np.concatenate(tables) if tables else np.zeros(0)
    _initial_states(states, params, plan_tables, bounds, L.EMPTY_FIELD_TABLE,
                    flights.mach[flight_of])
    aircraft = [flights.aircraft[flight] for flight in flight_of]
    return PackedPlans(
        states, params, plan_tables, bounds,
        np.radians(np.column_stack([flights.origin_deg[flight_of],
                                    flights.destination_deg[flight_of]])),
        np.array([checked[a.name] for a in aircraft]).reshape(count, -1),
        np.array([a.operating_empty_mass_kg for a in aircraft]),
        np.full(count, flights.sample_interval_s))


def route_distances_m(origin_deg: np.ndarray,
                      destination_deg: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """Return the great-circle (6371 km sphere) and WGS-84 geodesic lengths (m) of routes."""
    great_circle_m = EARTH_RADIUS_M * central_angle_rad(
        np.radians(origin_deg[:, 0]), np.radians(origin_deg[:, 1]),
        np.radians(destination_deg[:, 0]), np.radians(destination_deg[:, 1]))
    wgs84 = earth_model('rotating_ellipsoid')
    _, _, geodesic_m = _geod(wgs84.radius_m, wgs84.flattening).inv(
        origin_deg[:, 1], origin_deg[:, 0], destination_deg[:, 1], destination_deg[:, 0])
    return np.asarray(great_circle_m, float), np.asarray(geodesic_m, float)
