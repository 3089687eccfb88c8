# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The one public entry point of the physics core: a RouteRequest in, a RoutePlan out.

``plan`` validates the request, integrates each requested Earth model from the origin to
the arrival event, turns the state history into the published time series and summary, and
compares the models. When ``rotating_ellipsoid`` is among them, each other model's plan is
also replayed in the rotating-ellipsoid world (:func:`replay_in_ellipsoid`): its time
histories of thrust, lift coefficient and bank flown open loop from its own start, which
says where that plan really ends. A weather field (physics.weather.WeatherField) is an
argument beside the aircraft: packed once when it is made, its table is shared by every plan
through it (``tables[FIELD]``). Nothing here reads files or knows about ROS.
"""

from dataclasses import dataclass
from dataclasses import replace
import functools
import math
import time
from typing import Callable, Mapping, Optional

from cruise_planner.physics import geodesy
from cruise_planner.physics import layout as L
from cruise_planner.physics.air import air_at
from cruise_planner.physics.air import air_parameters
from cruise_planner.physics.air import departure_time_s
from cruise_planner.physics.air import first_uncovered_sample
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.earth import EARTH_RADIUS_M
from cruise_planner.physics.earth import EARTH_RATE_RADPS
from cruise_planner.physics.earth import WGS84_EARTH_RATE_RADPS
from cruise_planner.physics.earth import WGS84_FLATTENING
from cruise_planner.physics.earth import WGS84_SEMI_MAJOR_AXIS_M
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.gravity import normal_gravity_mps2
from cruise_planner.physics.guidance import evaluate
from cruise_planner.physics.guidance import path_geometry
from cruise_planner.physics.integrate import INTEGRATORS
from cruise_planner.physics.navlog import navigation_log
from cruise_planner.physics.performance import pack_aircraft
from cruise_planner.physics.request import MAX_ROUTE_LATITUDE_DEG
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.request import validate_request
from cruise_planner.physics.request import Waypoint
from cruise_planner.physics.results import Comparison
from cruise_planner.physics.results import ModelResult
from cruise_planner.physics.results import OptimizedRoute
from cruise_planner.physics.results import Replay
from cruise_planner.physics.results import RoutePlan
from cruise_planner.physics.results import Summary
from cruise_planner.physics.results import Trajectory
from cruise_planner.physics.results import TRAJECTORY_FIELDS
from cruise_planner.physics.route import leg_levels
from cruise_planner.physics.route import model_legs
from cruise_planner.physics.route import pack_legs
from cruise_planner.physics.route import request_legs
from cruise_planner.physics.route import route_points
from cruise_planner.physics.route import true_airspeed_mps
from cruise_planner.physics.route_search import GREAT_CIRCLE
from cruise_planner.physics.route_search import optimal_track
from cruise_planner.physics.route_search import waypoint_name
from cruise_planner.physics.series import FIGURE_COUNT
from cruise_planner.physics.series import route_ends_rad
from cruise_planner.physics.series import S_CROSS_TRACK
from cruise_planner.physics.series import S_TO_GO
from cruise_planner.physics.series import SERIES_SIZE
from cruise_planner.physics.series import SUMMARY_FIGURES
from cruise_planner.physics.series import summary_figures
from cruise_planner.physics.series import trajectory_series
from cruise_planner.physics.weather import WeatherField
from numba import njit
import numpy as np


@dataclass(frozen=True)
class PlannerSettings:
    """
    Numerical and guidance settings of a plan.

    The first four are planner parameters (config/planner.yaml): build them with
    :meth:`from_parameters`. The rest are the guidance's design constants: among them the
    bank margin of the fly-by turns (they are laid out for the bank limit less it, so that
    the loops keep some bank to correct with) and the thrust a climb or a speed increase
    leaves in reserve for the loops' transients (``physics.guidance``).
    """

    max_samples: int
    rk4_max_step_s: float
    bank_limit_deg: float
    level_change_vertical_speed_mps: float
    adaptive_rtol: float = 1e-10
    turn_bank_margin_deg: float = 2.5
    thrust_reserve_fraction: float = 0.03
    # Soft on purpose: the feed-forward of the hold laws holds the references exactly, the
    # feedback only removes integration error; soft loops leave less of it for RK4 to chase
    # (Zagreb-London at 30 s steps: 11 mm from DOP853 at rtol 1e-12, bank within 2e-7 rad).
    tau_speed_s: float = 60.0
    tau_gamma_s: float = 30.0
    tau_altitude_s: float = 120.0
    tau_course_s: float = 60.0
    track_capture_length_m: float = 60000.0
    gamma_limit_deg: float = 3.0

    @classmethod
    def from_parameters(cls, parameters: Mapping) -> 'PlannerSettings':
        """Return the settings of planner parameters (a mapping of config/planner.yaml keys)."""
        return cls(max_samples=int(parameters['max_samples']),
                   rk4_max_step_s=float(parameters['rk4_max_step_s']),
                   bank_limit_deg=float(parameters['bank_limit_deg']),
                   level_change_vertical_speed_mps=float(
                       parameters['level_change_vertical_speed_mps']))


def kernel_parameters(request, aircraft, model, settings, **world):
    """
    Pack a request, an aircraft and an Earth model into the kernel's arrays: (params, tables).

    The arrays of :func:`kernel_arrays` (``world``: its keywords), without the legs.
    """
    params, tables, _ = kernel_arrays(request, aircraft, model, settings, **world)
    return params, tables


def kernel_arrays(request, aircraft, model, settings, earth_rate_radps=None,
                  gravity_model=None, centripetal=False, radius_m=None,
                  flattening=WGS84_FLATTENING, j2=0.0, legs=None, weather=None):
    """
    Pack a request, an aircraft and an Earth model: (params, tables, legs).

    ``tables`` is the pair (plan table, field): the plan table holds the route's leg table
    (``route.pack_legs``: every plan has one, a direct plan one leg) and, for the ellipsoid,
    each leg's geodesic; the field is ``weather``'s shared read-only table (none without a
    field). ``legs`` are the route's
    ``route.ModelLeg`` in the model's geometry. The keywords change the model's constants
    (tests): ``earth_rate_radps`` (default IERS for the rotating sphere, WGS-84 for the
    ellipsoid), ``gravity_model`` (``layout.GRAVITY_*``; default the model's normal gravity),
    ``centripetal``, ``radius_m`` (the sphere's radius, the ellipsoid's semi-major axis),
    ``flattening`` and ``j2`` (ellipsoid only); ``legs`` the model's legs when already made
    (``route.request_legs``).
    """
    p = np.zeros(L.PARAMETER_SIZE)
    model_index = L.MODEL_NAMES.index(model)
    ellipsoid = model_index == L.MODEL_ROTATING_ELLIPSOID
    lat1 = math.radians(request.origin_latitude_deg)
    p[L.P_MODEL] = model_index
    if earth_rate_radps is None:
        earth_rate_radps = WGS84_EARTH_RATE_RADPS if ellipsoid else EARTH_RATE_RADPS
    rotating = model_index in (L.MODEL_ROTATING_SPHERE, L.MODEL_ROTATING_ELLIPSOID)
    p[L.P_EARTH_RATE] = earth_rate_radps if rotating else 0.0
    p[L.P_CENTRIPETAL] = 1.0 if centripetal else 0.0
    if gravity_model is None:
        gravity_model = (L.GRAVITY_CONSTANT if model_index == L.MODEL_FLAT else
                         L.GRAVITY_SOMIGLIANA if ellipsoid else L.GRAVITY_NORMAL)
    p[L.P_GRAVITY_MODEL] = gravity_model
    # The flat model's one gravity value: eq. 3.8 at the origin and the cruise altitude.
    p[L.P_CONSTANT_GRAVITY] = normal_gravity_mps2(lat1, request.cruise_altitude_m)
    if radius_m is None:
        radius_m = WGS84_SEMI_MAJOR_AXIS_M if ellipsoid else EARTH_RADIUS_M
    p[L.P_RADIUS] = radius_m
    if ellipsoid:
        p[L.P_FLATTENING] = flattening
        p[L.P_J2] = j2
    pack_aircraft(p, aircraft)
    p[L.P_MACH] = request.mach
    p[L.P_ALTITUDE] = request.cruise_altitude_m
    field_table = air_parameters(p, request, weather)
    p[L.P_TAU_SPEED] = settings.tau_speed_s
    p[L.P_TAU_GAMMA] = settings.tau_gamma_s
    p[L.P_TAU_ALTITUDE] = settings.tau_altitude_s
    p[L.P_TAU_COURSE] = settings.tau_course_s
    p[L.P_TRACK_LENGTH] = settings.track_capture_length_m
    p[L.P_BANK_LIMIT] = math.radians(settings.bank_limit_deg)
    p[L.P_GAMMA_LIMIT] = math.radians(settings.gamma_limit_deg)
    p[L.P_CLIMB_RATE] = settings.level_change_vertical_speed_mps
    p[L.P_DESCENT_RATE] = settings.level_change_vertical_speed_mps
    p[L.P_THRUST_RESERVE] = settings.thrust_reserve_fraction
    if legs is None:
        legs = model_legs(request, model, settings, radius_m, flattening if ellipsoid else 0.0)
    return p, L.kernel_tables(pack_legs(p, legs), field_table), legs


def initial_state(request, params, tables=L.NO_TABLES):
    """
    Level flight at the origin on the great-circle course, airspeed at the commanded Mach.

    The airspeed and the wind are those of the air the kernel sees there at departure
    (``air.air_at``): the field's temperature and wind when params/tables carry one.
    """
    course = params[L.P_INITIAL_COURSE]
    y = np.zeros(L.STATE_SIZE)
    y[L.COURSE] = course
    y[L.LONGITUDE] = math.radians(request.origin_longitude_deg)
    y[L.LATITUDE] = math.radians(request.origin_latitude_deg)
    y[L.ALTITUDE] = request.cruise_altitude_m
    y[L.MASS] = request.mass_kg
    _, _, _, sound_speed, wind_e, wind_n = air_at(y, params, tables)
    airspeed = request.mach * sound_speed
    wind_along = wind_e * math.sin(course) + wind_n * math.cos(course)
    wind_cross = wind_e * math.cos(course) - wind_n * math.sin(course)
    y[L.SPEED] = wind_along + math.sqrt(airspeed ** 2 - wind_cross ** 2)
    return y


#: Lower bound of the slowest ground speed the time limit assumes, as a fraction of the TAS.
_SLOWEST_FRACTION_OF_AIRSPEED = 0.25


def time_limit_s(request, params, weather=None):
    """
    Generous bound on the flight time (s): 1.5 x length / slowest ground speed + 10 min.

    The slowest airspeed is that of the slowest leg level (altitude and Mach) in its coldest
    air: the ISA plus the deviation, or a weather field's coldest temperature, less the
    strongest wind (the constant one, or the field's; at least a quarter of that TAS).
    """
    slowest = math.inf
    for altitude_m, mach in leg_levels(request):
        temperature_k = isa_state(altitude_m)[0]
        coldest_k = (weather.min_temperature_k if weather is not None and weather.has_temperature
                     else temperature_k + request.isa_deviation_k)
        airspeed = true_airspeed_mps(altitude_m, mach) * math.sqrt(coldest_k / temperature_k)
        wind = (weather.max_wind_speed_mps if weather is not None
                else math.hypot(request.wind_east_mps, request.wind_north_mps))
        slowest = min(slowest, max(airspeed - wind, _SLOWEST_FRACTION_OF_AIRSPEED * airspeed))
    return 1.5 * params[L.P_ROUTE_TOTAL_M] / slowest + 600.0


@njit(cache=True, nogil=True, error_model='numpy')
def evaluate_states(states, params, tables):
    """Auxiliary outputs (see layout.AUX_*) at each state row: shape (n, AUX_SIZE)."""
    aux = np.empty((states.shape[0], L.AUX_SIZE))
    dydt = np.empty(L.STATE_SIZE)
    for row in range(states.shape[0]):
        evaluate(states[row], params, tables, dydt, aux[row])
    return aux


@njit(cache=True, nogil=True, error_model='numpy')
def evaluate_paths(states, params, tables):
    """Cross- and along-track (AUX_CROSS_TRACK, AUX_ALONG_TRACK) of each state on a path."""
    aux = np.zeros((states.shape[0], L.AUX_SIZE))
    for row in range(states.shape[0]):
        cross, along, _, _ = path_geometry(states[row], params, tables)
        aux[row, L.AUX_CROSS_TRACK] = cross
        aux[row, L.AUX_ALONG_TRACK] = along
    return aux


def integrate_model(request, aircraft, model, settings, progress=None, arrays=None,
                    weather=None):
    """
    Integrate one Earth model: returns (times_s, states, arrays, step_count).

    ``arrays`` is the (params, tables) pair of :func:`kernel_parameters`, made here when not
    given (through ``weather``, if any).
    """
    if arrays is None:
        arrays = kernel_parameters(request, aircraft, model, settings, weather=weather)
    params, tables = arrays
    y0 = initial_state(request, params, tables)
    method = INTEGRATORS[request.integrator]
    times, states, steps = method(y0, params, tables, request.sample_interval_s,
                                  time_limit_s(request, params, weather), settings, progress)
    return times, states, arrays, steps


def check_coverage(request, model, times, states, arrays, weather):
    """Raise InvalidRequest (weather_id) at the first sample the weather field does not cover."""
    if weather is None:
        return
    row = first_uncovered_sample(states, *arrays)
    if row < 0:
        return
    y = states[row]
    reason = weather.uncovered_reason(
        math.degrees(y[L.LATITUDE]), math.degrees(y[L.LONGITUDE]),
        isa_state(y[L.ALTITUDE])[1], departure_time_s(request, weather) + times[row])
    raise InvalidRequest('weather_id', f'{model}: the flight leaves the weather field '
                         f'{times[row]:.0f} s after departure: {reason}')


def build_trajectory(request, times, states, arrays, truth_arrays=None):
    """
    Turn a state history into the published time series (geographic truth for all).

    Direct route: the series are those of :func:`series.trajectory_series` (the one
    computation of the single plan and the batch; each Trajectory field is a row of its
    array): cross-track and distance to go against the great circle on the sphere, and for
    ``rotating_ellipsoid`` against the WGS-84 geodesic. A route through waypoints: the same
    series, with cross-track against the route's path (legs and fly-by arcs) and distance to
    go as the distance to the active leg's end plus the later legs, on the sphere (the sphere
    models; for the flat model ``truth_arrays``, the sphere's kernel arrays of the same route,
    give the path) or the ellipsoid, from the path geometry alone.
    """
    rows = np.empty((SERIES_SIZE, states.shape[0]))
    trajectory_series(times, states, *arrays, route_ends_rad(request), rows)
    legs = int(arrays[0][L.P_LEG_COUNT])
    if legs > 1:
        rows[S_CROSS_TRACK], rows[S_TO_GO] = _route_track_m(
            request, states, arrays, truth_arrays, legs)
    return Trajectory(**dict(zip(TRAJECTORY_FIELDS, rows)))


def _route_track_m(request, states, arrays, truth_arrays, legs):
    # Cross-track and distance to go of a route through waypoints (see build_trajectory).
    params, tables = truth_arrays or arrays
    path = evaluate_paths(states, params, tables)
    cross = path[:, L.AUX_CROSS_TRACK].copy()
    offset = int(params[L.P_LEG_TABLE_OFFSET])
    rows = tables[L.PLAN][offset:offset + legs * L.LEG_ROW].reshape(legs, L.LEG_ROW)
    active = states[:, L.LEG].astype(int)
    remaining = rows[active, L.LEG_REMAINING_M]
    if int(arrays[0][L.P_MODEL]) == L.MODEL_ROTATING_ELLIPSOID:
        return cross, np.hypot(rows[active, L.LEG_LENGTH] - path[:, L.AUX_ALONG_TRACK],
                               cross) + remaining
    ends = np.radians([(p.latitude_deg, p.longitude_deg)
                       for p in route_points(request)[1:]])[active]
    return cross, EARTH_RADIUS_M * geodesy.central_angle_rad(
        states[:, L.LATITUDE], states[:, L.LONGITUDE], ends[:, 0], ends[:, 1]) + remaining


def route_distances_m(request):
    """Great-circle length on the sphere and WGS-84 geodesic length of the route's legs (m)."""
    return _route_distances_m(tuple((point.latitude_deg, point.longitude_deg)
                                    for point in route_points(request)))


@functools.lru_cache(maxsize=4096)
def _route_distances_m(points_deg):
    # geographiclib's inverse problem costs ~0.1 ms a leg in Python: a schedule repeats its
    # routes, so a batch pays it once per route.
    great_circle_m = geodesic_m = 0.0
    for start, end in zip(points_deg[:-1], points_deg[1:]):
        great_circle_m += float(geodesy.great_circle_distance_m(*start, *end))
        geodesic_m += geodesy.wgs84_geodesic_distance_m(*start, *end)
    return great_circle_m, geodesic_m


def summary_of_figures(request, model, figures, steps, compute_time_s, distances_m):
    """Return the Summary of a model given its :func:`series.summary_figures` output."""
    values = dict(zip(SUMMARY_FIGURES, figures.tolist()))
    great_circle_m, geodesic_m = distances_m
    return Summary(
        earth_model=model, aircraft=request.aircraft,
        cruise_altitude_m=request.cruise_altitude_m, mach=request.mach,
        initial_mass_kg=request.mass_kg, great_circle_distance_m=great_circle_m,
        geodesic_distance_m=geodesic_m, mean_true_airspeed_mps=values['mean_airspeed_mps'],
        integrator=request.integrator, step_count=int(steps), compute_time_s=compute_time_s,
        **values)


def summarize(request, model, trajectory, steps, compute_time_s, distances_m=None):
    """Summary figures of one model's trajectory (:func:`series.summary_figures`)."""
    figures = np.empty(FIGURE_COUNT)
    summary_figures(np.stack([getattr(trajectory, name) for name in TRAJECTORY_FIELDS]),
                    figures)
    return summary_of_figures(request, model, figures, steps, compute_time_s,
                              distances_m or route_distances_m(request))


def _at_fractions(trajectory, fractions):
    flown = trajectory.distance_m / trajectory.distance_m[-1]
    lat = np.radians(np.interp(fractions, flown, trajectory.latitude_deg))
    lon = np.radians(np.interp(fractions, flown, np.unwrap(np.radians(
        trajectory.longitude_deg)) * 180 / np.pi))
    bank = np.interp(fractions, flown, trajectory.bank_angle_rad)
    return lat, lon, bank


def compare(reference, other):
    """Compare two ModelResults at equal fractions of the distance flown."""
    fractions = np.linspace(0.0, 1.0, 201)
    lat_r, lon_r, bank_r = _at_fractions(reference.trajectory, fractions)
    lat_o, lon_o, bank_o = _at_fractions(other.trajectory, fractions)
    separation = EARTH_RADIUS_M * geodesy.central_angle_rad(lat_r, lon_r, lat_o, lon_o)
    rs, os_ = reference.summary, other.summary
    return Comparison(
        reference_model=reference.earth_model, other_model=other.earth_model,
        flight_time_difference_s=os_.flight_time_s - rs.flight_time_s,
        fuel_difference_kg=os_.fuel_burned_kg - rs.fuel_burned_kg,
        arrival_separation_m=float(EARTH_RADIUS_M * geodesy.central_angle_rad(
            math.radians(rs.arrival_latitude_deg), math.radians(rs.arrival_longitude_deg),
            math.radians(os_.arrival_latitude_deg), math.radians(os_.arrival_longitude_deg))),
        max_track_separation_m=float(np.max(separation)),
        max_bank_difference_rad=float(np.max(np.abs(bank_o - bank_r))))


def replay_in_ellipsoid(request, aircraft, settings, result, weather=None, **world):
    """
    Fly a model's plan open loop in the rotating-ellipsoid (WGS-84) world: a Replay.

    The plan's own start (position, speed, course, mass) and its time histories of thrust,
    lift coefficient and bank, linear between samples, drive the rotating_ellipsoid
    equations for the plan's flight time (fixed-step RK4 at the plan's samples: the
    history's own resolution bounds the accuracy); the Replay says how far from the
    destination that ends (geodesic distance) and how far from the geodesic it strays. A
    replay whose state leaves the valid state space (beyond the latitudes routes may reach,
    after hours of drift) ends at its last valid sample. The replayed world has the plan's
    weather field, if any; ``world`` changes its constants (:func:`kernel_parameters` keywords,
    e.g. ``earth_rate_radps=0``).
    """
    params, (table, field_table) = kernel_parameters(
        request, aircraft, 'rotating_ellipsoid', settings, weather=weather, **world)
    trajectory = result.trajectory
    history = np.concatenate([trajectory.time_s, trajectory.thrust_n,
                              trajectory.lift_coefficient, trajectory.bank_angle_rad])
    params[L.P_CONTROLS] = L.CONTROLS_HISTORY
    params[L.P_HISTORY_END_TIME] = trajectory.time_s[-1]
    params[L.P_HISTORY_OFFSET] = table.size
    params[L.P_HISTORY_COUNT] = len(trajectory)
    params[L.P_HISTORY_INTERVAL] = request.sample_interval_s
    arrays = (params, L.kernel_tables(np.concatenate([table, history]), field_table))
    y0 = np.zeros(L.STATE_SIZE)
    y0[L.SPEED] = trajectory.ground_speed_mps[0] / math.cos(trajectory.flight_path_angle_rad[0])
    y0[L.GAMMA] = trajectory.flight_path_angle_rad[0]
    y0[L.COURSE] = trajectory.course_rad[0]
    y0[L.LONGITUDE] = math.radians(trajectory.longitude_deg[0])
    y0[L.LATITUDE] = math.radians(trajectory.latitude_deg[0])
    y0[L.ALTITUDE] = trajectory.altitude_m[0]
    y0[L.MASS] = trajectory.mass_kg[0]
    times, states, _ = INTEGRATORS['rk4'](
        y0, params, arrays[1], request.sample_interval_s, trajectory.time_s[-1] + 600.0,
        settings, None)
    valid = np.isfinite(states).all(axis=1) & (
        np.abs(states[:, L.LATITUDE]) <= math.radians(MAX_ROUTE_LATITUDE_DEG))
    if not valid.all():
        keep = max(1, int(np.argmin(valid)))
        times, states = times[:keep], states[:keep]
    flown = build_trajectory(request, times, states, arrays)
    aux_end = evaluate_states(states[-1:], *arrays)[0]
    return Replay(
        model=result.earth_model, trajectory=flown,
        miss_m=geodesy.wgs84_geodesic_distance_m(
            float(flown.latitude_deg[-1]), float(flown.longitude_deg[-1]),
            request.destination_latitude_deg, request.destination_longitude_deg),
        max_deviation_m=float(np.max(np.abs(flown.cross_track_m))),
        end_cross_track_m=float(flown.cross_track_m[-1]),
        end_along_track_to_go_m=float(aux_end[L.AUX_TO_GO]),
        flight_time_s=float(times[-1]))


def plan(request: RouteRequest, aircraft: Aircraft, settings: PlannerSettings,
         weather: Optional[WeatherField] = None,
         progress: Optional[Callable[[str, float, float, float], bool]] = None,
         replays: bool = True) -> RoutePlan:
    """
    Plan a route for every requested Earth model.

    ``progress(model, fraction_of_model, sim_time_s, distance_to_go_m)`` is called during
    the integration when given; returning False cancels (Canceled). With ``replays`` and
    ``rotating_ellipsoid`` among the models, every other model's plan is replayed in the
    rotating-ellipsoid world (RoutePlan.replays, in request order). ``weather`` is the field to
    fly through (None: the ISA, its deviation and the constant wind of the request); it must
    cover the whole flight (InvalidRequest naming ``weather_id`` and the point where the
    flight leaves it otherwise). Raises InvalidRequest or Infeasible naming the field at fault.

    With a ``route_objective`` of ``time`` or ``fuel`` the track is searched first
    (``route_search``) and flown as a route through its waypoints; the great circle is flown
    too, for the comparison (``RoutePlan.optimized``, :func:`search_models`). ``progress``
    then hears ``SEARCH_STAGE`` during the search and ``COMPARISON_STAGE`` during the
    great circle's flight besides the models.
    """
    validate_request(request, aircraft, settings.max_samples, weather)
    checked_legs = request_legs(request, settings)
    if request.route_objective != GREAT_CIRCLE:
        return _plan_optimized(request, aircraft, settings, weather, progress, replays)
    distances_m = route_distances_m(request)
    checked = [name for name in TRAJECTORY_FIELDS if name not in aircraft.unavailable_series]
    results = []
    for model in request.earth_models:
        started = time.perf_counter()
        callback = None
        if progress is not None:
            callback = _model_progress(progress, model, distances_m[0])
        params, tables, legs = kernel_arrays(request, aircraft, model, settings,
                                             legs=checked_legs.get(model), weather=weather)
        times, states, arrays, steps = integrate_model(request, aircraft, model, settings,
                                                       progress=callback,
                                                       arrays=(params, tables), weather=weather)
        check_coverage(request, model, times, states, arrays, weather)
        truth = None
        if model == 'flat' and len(legs) > 1:
            # The route on the sphere (the sphere models' legs are the same).
            truth = kernel_parameters(request, aircraft, 'sphere', settings, legs=next(
                (checked_legs[m] for m in ('sphere', 'rotating_sphere') if m in checked_legs),
                None))
        trajectory = build_trajectory(request, times, states, arrays, truth)
        if not np.isfinite(np.concatenate([getattr(trajectory, name) for name in checked])).all():
            raise Infeasible('earth_models', f'{model}: the integration left the valid '
                             'state space')
        empty_kg = aircraft.operating_empty_mass_kg
        if trajectory.mass_kg[-1] < empty_kg:
            raise Infeasible('mass_kg', f'{model}: the flight burns '
                             f'{request.mass_kg - trajectory.mass_kg[-1]:.0f} kg of fuel, more '
                             f'than the {request.mass_kg - empty_kg:.0f} kg the aircraft can '
                             f'carry above its operating empty mass of {empty_kg:g} kg')
        summary = summarize(request, model, trajectory, steps, time.perf_counter() - started,
                            distances_m)
        if summary.max_thrust_fraction > 1.0 + 1e-9:
            raise _thrust_infeasible(model, legs, states, trajectory, summary)
        if len(legs) > 1:
            _check_levels_reached(model, legs, states)
        course = trajectory.course_rad
        wind_along_mps = (trajectory.wind_east_mps * np.sin(course)
                          + trajectory.wind_north_mps * np.cos(course))
        nav_log = tuple(navigation_log(model, legs, times, states, wind_along_mps, arrays))
        results.append(ModelResult(model, trajectory, summary, nav_log))
    # Every pair, in request order (reference first): with flat, sphere and rotating_sphere
    # that is the seed's comparison of the model without Coriolis with the one with it too.
    comparisons = [compare(reference, other) for index, reference in enumerate(results)
                   for other in results[index + 1:]]
    flown = []
    if replays and 'rotating_ellipsoid' in request.earth_models:
        flown = [replay_in_ellipsoid(request, aircraft, settings, result, weather)
                 for result in results if result.earth_model != 'rotating_ellipsoid']
    return RoutePlan(request=request, models=results, comparisons=comparisons, replays=flown,
                     notes=tuple(aircraft.notes),
                     unavailable_series=tuple(aircraft.unavailable_series))


#: Progress stages of a plan with a route objective besides its models' integrations: the
#: search, then (after the models) the great circle flown for the comparison.
SEARCH_STAGE = 'route_search'
COMPARISON_STAGE = 'great_circle'


def search_models(earth_models) -> tuple:
    """
    Return (the model a route search works in, the model whose plans it compares).

    The most faithful model requested: rotating_ellipsoid (WGS-84 geodesic legs), else
    rotating_sphere, else sphere, for both. A request of the flat model alone is searched on
    the sphere (the flat model's plane has no weather of its own: it reads the field where
    its dead reckoning takes it) and compares the flat model's plans.
    """
    for model in ('rotating_ellipsoid', 'rotating_sphere', 'sphere'):
        if model in earth_models:
            return model, model
    return 'sphere', earth_models[0]


def _plan_optimized(request, aircraft, settings, weather, progress, replays):
    """Search the request's track, fly it and the great circle; the RoutePlan of the track."""
    direct = replace(request, route_objective=GREAT_CIRCLE)
    searched_in, compared = search_models(request.earth_models)
    if weather is None:
        # No field to search through: the great circle is the answer, with nothing saved.
        result = plan(direct, aircraft, settings, None, progress, replays)
        own = result.model(compared).summary
        result.optimized = OptimizedRoute(
            request.route_objective, compared, (), own.flight_time_s, own.fuel_burned_kg,
            0.0, 0.0)
        return result
    started = time.perf_counter()
    ends = ((request.origin_latitude_deg, request.origin_longitude_deg),
            (request.destination_latitude_deg, request.destination_longitude_deg))
    to_go_m = route_distances_m(direct)[0]

    def searching(phase, fraction):
        # The graph search is the first half of the stage, the refinement the second.
        done = 0.5 * fraction if phase == 'search' else 0.5 + 0.5 * fraction
        return True if progress is None else progress(SEARCH_STAGE, done, 0.0, to_go_m)

    params, tables = kernel_parameters(direct, aircraft, searched_in, settings,
                                       weather=weather)
    track = optimal_track(params, tables, *ends, request.mass_kg, request.route_objective,
                          weather=weather, progress=searching)
    search_s = time.perf_counter() - started
    waypoints = tuple(Waypoint(waypoint_name(lat, lon), float(lat), float(lon)) for lat, lon in
                      zip(track.latitude_deg[1:-1], track.longitude_deg[1:-1]))
    result = plan(replace(direct, waypoints=waypoints), aircraft, settings, weather, progress,
                  replays)

    def comparing(model, fraction, sim_time_s, distance_to_go_m):
        return progress(COMPARISON_STAGE, fraction, sim_time_s, distance_to_go_m)
    great = plan(replace(direct, earth_models=(compared,)), aircraft, settings, weather,
                 None if progress is None else comparing, replays=False).models[0].summary
    own = result.model(compared).summary
    result.optimized = OptimizedRoute(
        objective=request.route_objective, earth_model=compared,
        waypoints=tuple((w.name, w.latitude_deg, w.longitude_deg) for w in waypoints),
        great_circle_time_s=great.flight_time_s, great_circle_fuel_kg=great.fuel_burned_kg,
        saving_s=great.flight_time_s - own.flight_time_s,
        saving_kg=great.fuel_burned_kg - own.fuel_burned_kg,
        predicted_time_s=track.time_s, predicted_fuel_kg=track.fuel_kg,
        predicted_great_circle_time_s=track.great_circle_time_s,
        predicted_great_circle_fuel_kg=track.great_circle_fuel_kg,
        corridor_half_width_m=track.half_width_m, search_time_s=search_s)
    return result


def _model_progress(progress, model, route_length_m):
    def callback(sim_time_s, state):
        flown = min(1.0, max(0.0, state[L.DISTANCE] / route_length_m))
        to_go = max(0.0, route_length_m - state[L.DISTANCE])
        return progress(model, flown, float(sim_time_s), to_go)
    return callback


#: How close (m) a level change must come to its new level, and stay.
LEVEL_TOLERANCE_M = 50.0


def _thrust_infeasible(model, legs, states, trajectory, summary):
    """Return the Infeasible of a thrust required above the thrust available, naming where."""
    worst = int(np.argmax(trajectory.thrust_n / trajectory.thrust_available_n))
    leg = legs[int(states[worst, L.LEG])]
    reason = (f'{model}: thrust required reaches {summary.max_thrust_fraction:.3f} x thrust '
              'available')
    if leg.start.field == 'origin':
        return Infeasible('cruise_altitude_m, mach, mass_kg', reason)
    return Infeasible(leg.start.field, f'{reason} on the leg from {leg.start.name} at '
                      f'{leg.altitude_m:g} m, Mach {leg.mach:g}')


def _check_levels_reached(model, legs, states):
    """Raise Infeasible naming the waypoint of a level change that does not reach its level."""
    active = states[:, L.LEG].astype(int)
    for index in range(1, len(legs)):
        leg = legs[index]
        if abs(leg.altitude_m - legs[index - 1].altitude_m) <= LEVEL_TOLERANCE_M:
            continue
        until = next((k for k in range(index + 1, len(legs))
                      if legs[k].altitude_m != leg.altitude_m), len(legs))
        flown = states[(active >= index) & (active < until), L.ALTITUDE]
        if flown.size and np.min(np.abs(flown - leg.altitude_m)) <= LEVEL_TOLERANCE_M:
            continue
        ending = legs[until].start.name if until < len(legs) else legs[-1].end.name
        best = float(flown[np.argmin(np.abs(flown - leg.altitude_m))]) if flown.size else (
            legs[index - 1].altitude_m)
        raise Infeasible(f'{leg.start.field}.altitude_m', f'{model}: the level change to '
                         f'{leg.altitude_m:g} m at {leg.start.name} reaches only {best:.0f} m '
                         f'before {ending} (the thrust available limits the climb)')
