# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The one public entry point of the physics core: a RouteRequest in, a RoutePlan out.

``plan`` validates the request and, for each requested Earth model, packs it
(``physics.packing``), integrates it from the origin to the arrival event
(:func:`integrate_model`) and turns the state history into the published time series and
summary after the post-flight checks (``physics.outputs``); then it compares the models.
When ``rotating_ellipsoid`` is among them, each other model's plan is also replayed in the
rotating-ellipsoid world (``physics.replay``). A route objective searches the track first
(``route_search``). A weather field (``physics.forecast_field.WeatherField``) is an argument
beside the aircraft: packed once when it is made, its table is shared by every plan through
it (``tables[FIELD]``). Nothing here reads files or knows about ROS.
"""

from dataclasses import replace
import math
import time
from typing import Callable, Dict, List, Optional, Sequence, Tuple

from cruise_planner.physics import layout as L
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.complete_flight import complete_model_result
from cruise_planner.physics.earth_models import earth_model
from cruise_planner.physics.earth_models import REFERENCE_MODEL
from cruise_planner.physics.earth_models import SEARCH_MODEL_ORDER
from cruise_planner.physics.forecast_field import WeatherField
from cruise_planner.physics.integrate import INTEGRATORS
from cruise_planner.physics.outputs import check_coverage
from cruise_planner.physics.outputs import compare
from cruise_planner.physics.outputs import Flight
from cruise_planner.physics.outputs import KernelArrays
from cruise_planner.physics.outputs import model_result
from cruise_planner.physics.outputs import route_distances_m
from cruise_planner.physics.packing import initial_state
from cruise_planner.physics.packing import kernel_arrays
from cruise_planner.physics.packing import kernel_parameters
from cruise_planner.physics.replay import replay_in_ellipsoid
from cruise_planner.physics.request import AFTER_LEGS_CHECKS
from cruise_planner.physics.request import COST_OBJECTIVE
from cruise_planner.physics.request import GREAT_CIRCLE
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.request import SEARCH_OBJECTIVES
from cruise_planner.physics.request import validate_request
from cruise_planner.physics.request import Waypoint
from cruise_planner.physics.results import ModelResult
from cruise_planner.physics.results import OptimizedRoute
from cruise_planner.physics.results import RoutePlan
from cruise_planner.physics.route import leg_levels
from cruise_planner.physics.route import ModelLeg
from cruise_planner.physics.route import request_legs
from cruise_planner.physics.route import true_airspeed_mps
from cruise_planner.physics.route_search import optimal_track
from cruise_planner.physics.route_search import waypoint_name
from cruise_planner.physics.settings import PlannerSettings
from cruise_planner.physics.vertical.plan import plan_auto_levels
from cruise_planner.physics.whole_flight_request import COMPLETE_PROFILE
import numpy as np

#: Lower bound of the slowest ground speed the time limit assumes, as a fraction of the TAS.
_SLOWEST_FRACTION_OF_AIRSPEED = 0.25

#: Progress stages of a plan with a route objective besides its models' integrations: the
#: search, then (after the models) the great circle flown for the comparison.
SEARCH_STAGE = 'route_search'
COMPARISON_STAGE = 'great_circle'


def time_limit_s(request: RouteRequest, params: np.ndarray,
                 weather: Optional[WeatherField] = None) -> float:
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


def integrate_model(request: RouteRequest, aircraft: Aircraft, model: str,
                    settings: PlannerSettings,
                    progress: Optional[Callable[[float, np.ndarray], bool]] = None,
                    arrays: Optional[KernelArrays] = None,
                    weather: Optional[WeatherField] = None) -> Flight:
    """
    Integrate one Earth model: returns (times_s, states, arrays, step_count).

    ``arrays`` is the (params, tables) pair of ``packing.kernel_parameters``, made here when
    not given (through ``weather``, if any).
    """
    if arrays is None:
        arrays = kernel_parameters(request, aircraft, model, settings, weather=weather)
    params, tables = arrays
    y0 = initial_state(request, params, tables)
    method = INTEGRATORS[request.integrator]
    times, states, steps = method(y0, params, tables, request.sample_interval_s,
                                  time_limit_s(request, params, weather), settings, progress)
    return times, states, arrays, steps


def validated_legs(request: RouteRequest, aircraft: Aircraft, settings: PlannerSettings,
                   weather: Optional[WeatherField] = None) -> Dict[str, List[ModelLeg]]:
    """
    Check a request and make its legs: ``{model: [ModelLeg]}`` (empty for a direct route).

    The request's checks, then its legs (their fly-by turns are checked as they are made),
    then the checks after them: every caller (a plan, a batch row) reports the same first
    error for the same request.
    """
    checked = validate_request(request, aircraft, settings.max_samples, weather)
    legs = request_legs(request, settings)
    validate_request(request, aircraft, settings.max_samples, weather, AFTER_LEGS_CHECKS,
                     checked)
    return legs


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
    great circle's flight besides the models. With ``cruise_levels`` auto, or the objective
    ``cost`` (the track, levels and speeds of least fuel + CI x time), the planner chooses
    the levels (``physics.vertical.plan``): ``RoutePlan.vertical``.
    """
    checked_legs = validated_legs(request, aircraft, settings, weather)
    if request.vertical.auto or request.route_objective == COST_OBJECTIVE:
        return plan_auto_levels(request, aircraft, settings, weather, plan,
                                search_models(request.earth_models), progress, replays)
    if request.route_objective in SEARCH_OBJECTIVES:
        return _plan_optimized(request, aircraft, settings, weather, progress, replays)
    distances_m = route_distances_m(request)
    results = [_plan_model(request, aircraft, model, settings, checked_legs, distances_m,
                           weather, progress) for model in request.earth_models]
    # Every pair, in request order (reference first): with flat, sphere and rotating_sphere
    # that is the seed's comparison of the model without Coriolis with the one with it too.
    comparisons = [compare(reference, other) for index, reference in enumerate(results)
                   for other in results[index + 1:]]
    flown = []
    if replays and REFERENCE_MODEL in request.earth_models:
        flown = [replay_in_ellipsoid(request, aircraft, settings, result, weather)
                 for result in results if result.earth_model != REFERENCE_MODEL]
    return RoutePlan(request=request, models=results, comparisons=comparisons, replays=flown,
                     notes=tuple(aircraft.notes),
                     unavailable_series=tuple(aircraft.unavailable_series))


def _plan_model(request: RouteRequest, aircraft: Aircraft, model: str,
                settings: PlannerSettings, checked_legs: Dict[str, List[ModelLeg]],
                distances_m: Tuple[float, float], weather: Optional[WeatherField],
                progress) -> ModelResult:
    """Pack, integrate and check one model of a validated request: its ModelResult."""
    started = time.perf_counter()
    callback = None
    if progress is not None:
        callback = _model_progress(progress, model, distances_m[0])
    if request.flight_profile == COMPLETE_PROFILE:
        return complete_model_result(
            request, aircraft, model, settings, checked_legs.get(model), distances_m, weather,
            lambda flown, params: time_limit_s(flown, params, weather), callback)
    params, tables, legs = kernel_arrays(request, aircraft, model, settings,
                                         legs=checked_legs.get(model), weather=weather)
    flight = integrate_model(request, aircraft, model, settings, progress=callback,
                             arrays=(params, tables), weather=weather)
    check_coverage(request, model, *flight[:3], weather)
    truth = None
    if earth_model(model).plane and len(legs) > 1:
        # The route on the sphere (the sphere models' legs are the same).
        truth = kernel_parameters(request, aircraft, 'sphere', settings, legs=next(
            (checked_legs[m] for m in checked_legs if _on_the_sphere(m)), None))
    return model_result(request, aircraft, model, legs, flight, started, distances_m, truth)


def _on_the_sphere(model: str) -> bool:
    """Whether a model flies the sphere (its legs are the great circles of EARTH_RADIUS_M)."""
    earth = earth_model(model)
    return not (earth.plane or earth.ellipsoidal)


def search_models(earth_models: Sequence[str]) -> Tuple[str, str]:
    """
    Return (the model a route search works in, the model whose plans it compares).

    The most faithful model requested: rotating_ellipsoid (WGS-84 geodesic legs), else
    rotating_sphere, else sphere, for both. A request of the flat model alone is searched on
    the sphere (the flat model's plane has no weather of its own: it reads the field where
    its dead reckoning takes it) and compares the flat model's plans.
    """
    for model in SEARCH_MODEL_ORDER:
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

    def searching(phase: str, fraction: float) -> bool:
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

    def comparing(model: str, fraction: float, sim_time_s: float,
                  distance_to_go_m: float) -> bool:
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
    def callback(sim_time_s: float, state: np.ndarray) -> bool:
        flown = min(1.0, max(0.0, state[L.DISTANCE] / route_length_m))
        to_go = max(0.0, route_length_m - state[L.DISTANCE])
        return progress(model, flown, float(sim_time_s), to_go)
    return callback
