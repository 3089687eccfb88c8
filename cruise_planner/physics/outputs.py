# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Turn an integrated state history into results, after the one set of post-flight checks.

A model's integration (times and states) becomes its published time series
(:func:`build_trajectory`, on ``series.trajectory_series``), its Summary
(:func:`summary_of_figures`, on ``series.summary_figures``) and its navigation log, in a
ModelResult (:func:`model_result`); :func:`compare` compares two of them. The checks after
an integration: :func:`check_coverage` (the flight leaves the weather field, on
``air.first_uncovered_sample``), then :func:`post_flight_status` (a series not finite, more
fuel burned than the aircraft carries, thrust required above thrust available), one compiled
function that the single plan and the batch kernel (``physics.batch.plan_many``) both call,
so that a batch row is refused or planned exactly as ``plan`` plans it; ``plan`` then raises
an exception naming the field at fault, the batch keeps the status (``PLANNED``,
``FAILED_*``). A route through waypoints is also checked to reach each level it changes to.
"""

import functools
import math
import time
from typing import Optional, Sequence, Tuple

from cruise_planner.physics import geodesy
from cruise_planner.physics import layout as L
from cruise_planner.physics.air import departure_time_s
from cruise_planner.physics.air import first_uncovered_sample
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.earth import EARTH_RADIUS_M
from cruise_planner.physics.earth_models import model_of
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.forecast_field import WeatherField
from cruise_planner.physics.guidance import evaluate
from cruise_planner.physics.legs import path_geometry
from cruise_planner.physics.navlog import navigation_log
from cruise_planner.physics.packing import KernelTables
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.results import Comparison
from cruise_planner.physics.results import ModelResult
from cruise_planner.physics.results import Summary
from cruise_planner.physics.results import Trajectory
from cruise_planner.physics.results import TRAJECTORY_FIELDS
from cruise_planner.physics.route import ModelLeg
from cruise_planner.physics.route import route_points
from cruise_planner.physics.series import F_MAX_THRUST_FRACTION
from cruise_planner.physics.series import FIGURE_COUNT
from cruise_planner.physics.series import route_ends_rad
from cruise_planner.physics.series import S_CROSS_TRACK
from cruise_planner.physics.series import S_MASS
from cruise_planner.physics.series import S_TO_GO
from cruise_planner.physics.series import SERIES_SIZE
from cruise_planner.physics.series import SUMMARY_FIGURES
from cruise_planner.physics.series import summary_figures
from cruise_planner.physics.series import trajectory_series
from numba import njit
import numpy as np

#: The kernel's arrays of one model plan: (params, tables) of ``packing.kernel_parameters``.
KernelArrays = Tuple[np.ndarray, KernelTables]
#: One model's integration: (times_s, states, arrays, step_count) of ``planner.integrate_model``.
Flight = Tuple[np.ndarray, np.ndarray, KernelArrays, int]

# Outcome of one model plan's integration and checks (the batch's status per plan).
PLANNED = 0
FAILED_SAMPLES = 1       # the arrival not reached within max_samples (planner: Infeasible)
FAILED_COVERAGE = 2      # the flight leaves the weather field (InvalidRequest weather_id)
FAILED_STATE = 3         # a series not finite (Infeasible earth_models)
FAILED_FUEL = 4          # more fuel than the aircraft carries (Infeasible mass_kg)
FAILED_THRUST = 5        # thrust required above thrust available (Infeasible)
#: Thrust fraction (required / available) above which a plan is infeasible: 1 less rounding.
THRUST_FRACTION_LIMIT = 1.0 + 1e-9
#: How close (m) a level change must come to its new level, and stay.
LEVEL_TOLERANCE_M = 50.0


def checked_series_mask(aircraft: Aircraft) -> np.ndarray:
    """Return which series must be finite in a plan of this aircraft (the others are NaN)."""
    return np.array([name not in aircraft.unavailable_series for name in TRAJECTORY_FIELDS])


@njit(cache=True, nogil=True, error_model='numpy')
def post_flight_status(series, checked_series, empty_mass_kg, figures):
    """
    Check a flown plan's series (``series.trajectory_series`` rows); return its status.

    PLANNED, or the first check that fails: FAILED_STATE (a series of checked_series not
    finite), FAILED_FUEL (the last mass below empty_mass_kg) or FAILED_THRUST (the largest
    thrust fraction above THRUST_FRACTION_LIMIT). figures receives the summary's figures
    (``series.summary_figures``) once the series are finite and the fuel suffices.
    """
    count = series.shape[1]
    for name in range(SERIES_SIZE):
        if checked_series[name]:
            for row in range(count):
                if not np.isfinite(series[name, row]):
                    return FAILED_STATE
    if series[S_MASS, count - 1] < empty_mass_kg:
        return FAILED_FUEL
    summary_figures(series, figures)
    if figures[F_MAX_THRUST_FRACTION] > THRUST_FRACTION_LIMIT:
        return FAILED_THRUST
    return PLANNED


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


def check_coverage(request: RouteRequest, model: str, times: np.ndarray, states: np.ndarray,
                   arrays: KernelArrays, weather: Optional[WeatherField]) -> None:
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


def trajectory_rows(request: RouteRequest, times: np.ndarray, states: np.ndarray,
                    arrays: KernelArrays, truth_arrays: Optional[KernelArrays] = None
                    ) -> np.ndarray:
    """
    Turn a state history into the published time series (geographic truth for all).

    An array of shape (``SERIES_SIZE``, samples) whose rows are the Trajectory fields
    (``results.TRAJECTORY_FIELDS``, in that order). Direct route: the series of
    :func:`series.trajectory_series` (the one computation of the single plan and the batch):
    cross-track and distance to go against the great circle on the sphere, and for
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
    return rows


def build_trajectory(request: RouteRequest, times: np.ndarray, states: np.ndarray,
                     arrays: KernelArrays, truth_arrays: Optional[KernelArrays] = None
                     ) -> Trajectory:
    """Return the Trajectory of a state history: the rows of :func:`trajectory_rows`."""
    return Trajectory(**dict(zip(TRAJECTORY_FIELDS, trajectory_rows(
        request, times, states, arrays, truth_arrays))))


def _route_track_m(request, states, arrays, truth_arrays, legs):
    # Cross-track and distance to go of a route through waypoints (see trajectory_rows).
    params, tables = truth_arrays or arrays
    path = evaluate_paths(states, params, tables)
    cross = path[:, L.AUX_CROSS_TRACK].copy()
    offset = int(params[L.P_LEG_TABLE_OFFSET])
    rows = tables[L.PLAN][offset:offset + legs * L.LEG_ROW].reshape(legs, L.LEG_ROW)
    active = states[:, L.LEG].astype(int)
    remaining = rows[active, L.LEG_REMAINING_M]
    earth = model_of(arrays[0])
    if earth.ellipsoidal:
        return cross, np.hypot(rows[active, L.LEG_LENGTH] - path[:, L.AUX_ALONG_TRACK],
                               cross) + remaining
    ends = np.radians([(p.latitude_deg, p.longitude_deg)
                       for p in route_points(request)[1:]])[active]
    return cross, earth.radius_m * geodesy.central_angle_rad(
        states[:, L.LATITUDE], states[:, L.LONGITUDE], ends[:, 0], ends[:, 1]) + remaining


def route_distances_m(request: RouteRequest) -> Tuple[float, float]:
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


def summary_of_figures(request: RouteRequest, model: str, figures: np.ndarray, steps: int,
                       compute_time_s: float, distances_m: Tuple[float, float]) -> Summary:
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


def model_result(request: RouteRequest, aircraft: Aircraft, model: str,
                 legs: Sequence[ModelLeg], flight: Flight, started_s: float,
                 distances_m: Tuple[float, float],
                 truth_arrays: Optional[KernelArrays] = None) -> ModelResult:
    """
    Check one model's integration and turn it into its ModelResult (after :func:`check_coverage`).

    ``flight`` is the model's integration (:data:`Flight`), ``started_s`` the
    ``time.perf_counter()`` when its packing began (the summary's compute time),
    ``truth_arrays`` those of :func:`trajectory_rows`. Raises as ``plan`` does after an
    integration: Infeasible for a :func:`post_flight_status` failure or a level change not
    reached, naming the field at fault.
    """
    times, states, arrays, steps = flight
    rows = trajectory_rows(request, times, states, arrays, truth_arrays)
    figures = np.empty(FIGURE_COUNT)
    status = post_flight_status(rows, checked_series_mask(aircraft),
                                aircraft.operating_empty_mass_kg, figures)
    trajectory = Trajectory(**dict(zip(TRAJECTORY_FIELDS, rows)))
    if status == FAILED_STATE:
        raise Infeasible('earth_models', f'{model}: the integration left the valid '
                         'state space')
    empty_kg = aircraft.operating_empty_mass_kg
    if status == FAILED_FUEL:
        raise Infeasible('mass_kg', f'{model}: the flight burns '
                         f'{request.mass_kg - trajectory.mass_kg[-1]:.0f} kg of fuel, more '
                         f'than the {request.mass_kg - empty_kg:.0f} kg the aircraft can '
                         f'carry above its operating empty mass of {empty_kg:g} kg')
    summary = summary_of_figures(request, model, figures, steps,
                                 time.perf_counter() - started_s, distances_m)
    if status == FAILED_THRUST:
        raise _thrust_infeasible(model, legs, states, trajectory, summary)
    if len(legs) > 1:
        _check_levels_reached(model, legs, states)
    course = trajectory.course_rad
    wind_along_mps = (trajectory.wind_east_mps * np.sin(course)
                      + trajectory.wind_north_mps * np.cos(course))
    nav_log = tuple(navigation_log(model, legs, times, states, wind_along_mps, arrays))
    return ModelResult(model, trajectory, summary, nav_log)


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


def _at_fractions(trajectory, fractions):
    flown = trajectory.distance_m / trajectory.distance_m[-1]
    lat = np.radians(np.interp(fractions, flown, trajectory.latitude_deg))
    lon = np.radians(np.interp(fractions, flown, np.unwrap(np.radians(
        trajectory.longitude_deg)) * 180 / np.pi))
    bank = np.interp(fractions, flown, trajectory.bank_angle_rad)
    return lat, lon, bank


def compare(reference: ModelResult, other: ModelResult) -> Comparison:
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
