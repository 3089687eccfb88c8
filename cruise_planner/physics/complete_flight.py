# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
One model's complete flight and fuel plan: trip and alternate flown, masses iterated, limits.

For a request with ``flight_profile`` ``complete`` the planner (``physics.planner``) calls
:func:`complete_model_result` per Earth model. It flies the trip (``physics.flight``: climb,
cruise, descent from 1,500 ft above the departure to 1,500 ft above the destination) and,
with an alternate, the alternate's complete flight from 1,500 ft above the destination at a
level suited to its distance; it adds the parts of the fuel policy that are not flown
(``physics.fuel_policy``) and, given a zero-fuel mass or a payload, finds the take-off mass
where the masses agree: take-off mass = zero-fuel mass + take-off fuel (block - taxi), which
depends on the take-off mass through the trip and the reserves. That is a root of
g(m) = ZFW + fuel(m) - m, found by a fixed-point step and then the secant method (g is
smooth and nearly linear, so two or three flights close it to ``MASS_TOLERANCE_KG``). Then the
weight limits: MTOW, MLW, MZFW where known, the fuel capacity; one broken is Infeasible
naming the limit, the value, the excess and the largest payload that would fit.
"""

from dataclasses import dataclass
from dataclasses import replace
import math
import time
from typing import Callable, Dict, List, Optional, Tuple

from cruise_planner.physics import layout as L
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.flight import AIRPORT_HEIGHT_M
from cruise_planner.physics.flight import CompleteFlight
from cruise_planner.physics.flight import FIRST_FLIGHT_MAX_MISS_M
from cruise_planner.physics.flight import flight_profile
from cruise_planner.physics.flight import fly_complete
from cruise_planner.physics.flight import FOOT_M
from cruise_planner.physics.flight import pack_profile
from cruise_planner.physics.flight import predicted_top_of_descent_m
from cruise_planner.physics.flight_results import FuelPlan
from cruise_planner.physics.flight_results import WeightLimit
from cruise_planner.physics.forecast_field import WeatherField
from cruise_planner.physics.fuel_policy import approach_allowance_kg
from cruise_planner.physics.fuel_policy import contingency_kg
from cruise_planner.physics.fuel_policy import final_reserve_kg
from cruise_planner.physics.fuel_policy import takeoff_allowance_kg
from cruise_planner.physics.fuel_policy import taxi_fuel_kg
from cruise_planner.physics.geodesy import wgs84_geodesic_distance_m
from cruise_planner.physics.navlog import split_at_profile_points
from cruise_planner.physics.navlog import TOP_OF_CLIMB
from cruise_planner.physics.navlog import TOP_OF_DESCENT
from cruise_planner.physics.outputs import check_coverage
from cruise_planner.physics.outputs import model_result
from cruise_planner.physics.packing import kernel_arrays
from cruise_planner.physics.request import GREAT_CIRCLE
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.results import ModelResult
from cruise_planner.physics.route import ModelLeg
from cruise_planner.physics.settings import PlannerSettings
from cruise_planner.physics.speed_schedule import schedule_speeds
from cruise_planner.physics.speed_schedule import scheduled_airspeed_mps
import numpy as np

#: The masses agree when |ZFW + take-off fuel - take-off mass| is below this (kg).
MASS_TOLERANCE_KG = 0.5
MAX_MASS_ITERATIONS = 12
#: The alternate's level: 1,000 ft per 10 km of its distance flown in climb and descent,
#: within 80 % of the distance, at least 1,000 ft above the airports' 1,500 ft points.
_ALTITUDE_PER_DISTANCE = 0.8 * 1000.0 * FOOT_M / 10000.0
_LEVEL_STEP_M = 1000.0 * FOOT_M
#: After two flights of the alternate, its fuel at a landing mass this close to the last one
#: is their line's (its curvature with the mass is about 1e-7 per kg: 0.01 kg over a tonne,
#: against the up to 1 kg its 200 m end tolerance leaves), not flown again.
ALTERNATE_LINEAR_SPAN_KG = 1000.0
#: ... from two flights at least this far apart (kg): closer ones give no slope.
ALTERNATE_LINE_BASE_KG = 50.0


def complete_model_result(request: RouteRequest, aircraft: Aircraft, model: str,
                          settings: PlannerSettings, legs: Optional[List[ModelLeg]],
                          distances_m: Tuple[float, float], weather: Optional[WeatherField],
                          time_limit: Callable[[RouteRequest, np.ndarray], float],
                          progress: Optional[Callable[[float, np.ndarray], bool]] = None
                          ) -> ModelResult:
    """
    Fly one model's complete flight and fuel plan: its ModelResult with profile and fuel plan.

    ``legs`` are the model's validated legs (None: made here), ``time_limit(request, params)``
    the planner's bound on a flight's time. Raises Infeasible for a level out of reach, a
    mass iteration that does not close and a weight limit broken, naming the field.
    """
    started = time.perf_counter()
    params, tables, legs = kernel_arrays(request, aircraft, model, settings, legs=legs,
                                         weather=weather)
    tables = pack_profile(params, tables, request, aircraft)
    trip = _Trip(request, aircraft, model, settings, params, tables, weather, time_limit,
                 progress)
    whole = request.whole_flight
    zero_fuel = whole.zero_fuel_mass_kg
    if zero_fuel is None and whole.payload_kg is not None:
        zero_fuel = aircraft.operating_empty_mass_kg + whole.payload_kg
    if zero_fuel is None:
        parts = trip.fuel(request.mass_kg)
        iterations = 0
    else:
        parts, iterations = _close_masses(trip, zero_fuel, aircraft)
    flight = trip.flights[parts.takeoff_mass_kg]
    flown = replace(request, mass_kg=float(flight.states[0, L.MASS]))
    check_coverage(flown, model, flight.times_s, flight.states, (flight.params, flight.tables),
                   weather)
    result = model_result(flown, aircraft, model, legs, (flight.times_s, flight.states,
                                                         (flight.params, flight.tables),
                                                         flight.steps), started, distances_m)
    plan = parts.fuel_plan(iterations, _limits(aircraft, parts))
    # A broken weight limit is the cause of what else fails at that mass (the climb).
    _check_limits(plan, aircraft, request, parts.slope)
    profile = flight_profile(flight, request, aircraft, model, parts.holding_speed_mps)
    start_mass = float(flight.states[0, L.MASS])
    trajectory = result.trajectory
    course = trajectory.course_rad
    wind_along = (trajectory.wind_east_mps * np.sin(course)
                  + trajectory.wind_north_mps * np.cos(course))
    points = [(name, point.time_s, start_mass - point.fuel_kg, point.distance_m,
               point.altitude_m)
              for name, point in ((TOP_OF_CLIMB, profile.top_of_climb),
                                  (TOP_OF_DESCENT, profile.top_of_descent))
              if name == TOP_OF_DESCENT or profile.level_reached]
    nav_log = tuple(split_at_profile_points(result.nav_log, flight.times_s, flight.states,
                                            wind_along, points))
    return replace(result, nav_log=nav_log, profile=profile, fuel_plan=plan)


@dataclass
class _Parts:
    # The fuel plan's parts at one take-off mass (kg), and how the take-off fuel changes
    # with the take-off mass there (the secant's slope, for the largest payload).
    takeoff_mass_kg: float
    taxi_kg: float
    trip_kg: float
    contingency_kg: float
    contingency_rule: str
    alternate_kg: float
    final_reserve_kg: float
    extra_kg: float
    holding_speed_mps: float
    holding_mass_kg: float
    takeoff_allowance_kg: float
    approach_allowance_kg: float
    alternate_name: str = ''
    alternate_distance_m: float = 0.0
    alternate_level_m: float = 0.0
    slope: float = 0.0

    @property
    def takeoff_fuel_kg(self) -> float:
        return (self.trip_kg + self.contingency_kg + self.alternate_kg + self.final_reserve_kg
                + self.extra_kg)

    def fuel_plan(self, iterations: int, limits: Dict[str, WeightLimit]) -> FuelPlan:
        takeoff_fuel = self.takeoff_fuel_kg
        return FuelPlan(
            taxi_kg=self.taxi_kg, trip_kg=self.trip_kg, contingency_kg=self.contingency_kg,
            alternate_kg=self.alternate_kg, final_reserve_kg=self.final_reserve_kg,
            extra_kg=self.extra_kg, block_kg=self.taxi_kg + takeoff_fuel,
            zero_fuel_mass_kg=self.takeoff_mass_kg - takeoff_fuel,
            takeoff_mass_kg=self.takeoff_mass_kg,
            landing_mass_kg=self.takeoff_mass_kg - self.trip_kg, limits=limits,
            iterations=iterations, contingency_rule=self.contingency_rule,
            alternate_name=self.alternate_name, alternate_distance_m=self.alternate_distance_m,
            alternate_level_m=self.alternate_level_m, holding_mass_kg=self.holding_mass_kg,
            takeoff_allowance_kg=self.takeoff_allowance_kg,
            approach_allowance_kg=self.approach_allowance_kg)


class _Trip:
    """The trip (and its alternate) of one model, flown at any take-off mass, remembered."""

    def __init__(self, request, aircraft, model, settings, params, tables, weather,
                 time_limit, progress):
        self.request, self.aircraft, self.settings = request, aircraft, settings
        self.params, self.tables, self.weather = params, tables, weather
        self.time_limit, self.progress = time_limit, progress
        self.model = model
        self.flights: Dict[float, CompleteFlight] = {}
        self.previous: Optional[CompleteFlight] = None
        self.alternate_previous: Optional[CompleteFlight] = None
        self.descent_rate: Optional[float] = None
        self.alternate_descent_rate: Optional[float] = None
        # (landing mass, alternate fuel) of the alternate's flights, kg.
        self.alternate_flown: List[Tuple[float, float]] = []
        self.alternate_flights = 0
        whole = request.whole_flight
        self.destination_hold_m = whole.destination_elevation_m + AIRPORT_HEIGHT_M
        alternate = whole.alternate
        self.reserve_hold_m = (alternate.elevation_m if alternate is not None
                               else whole.destination_elevation_m) + AIRPORT_HEIGHT_M
        self.takeoff_allowance = takeoff_allowance_kg(params, whole.origin_elevation_m)
        self.alternate = None
        if alternate is not None:
            flown, distance_m = _alternate_request(request, aircraft, params)
            alternate_params, alternate_tables, _ = kernel_arrays(
                flown, aircraft, model, settings, weather=weather)
            alternate_tables = pack_profile(alternate_params, alternate_tables, flown, aircraft)
            self.alternate = (flown, alternate_params, alternate_tables, distance_m)

    def fly(self, request, params, tables, top_of_descent_m, progress, descent_rate,
            accept_miss_m=0.0):
        return fly_complete(request, params, tables, self.settings,
                            self.time_limit(request, params), top_of_descent_m, progress,
                            descent_rate, accept_miss_m)

    def fuel(self, takeoff_mass_kg: float, first: bool = False) -> _Parts:
        """
        Return the fuel plan's parts at a take-off mass (its trip and alternate flown).

        ``first``: the mass iteration's first, guessed mass, whose trip may keep its first
        shot (``flight.FIRST_FLIGHT_MAX_MISS_M``) with its fuel corrected for the miss: only
        the next masses depend on it, and they are flown placed.
        """
        whole = self.request.whole_flight
        start_mass = takeoff_mass_kg - self.takeoff_allowance
        params = self.params.copy()
        tables = (self.tables[L.PLAN].copy(), self.tables[L.FIELD])
        flown = replace(self.request, mass_kg=start_mass)
        flight = self.fly(flown, params, tables, None if self.previous is None else
                          predicted_top_of_descent_m(self.previous, flown), self.progress,
                          self.descent_rate, FIRST_FLIGHT_MAX_MISS_M if first else 0.0)
        self.progress = None
        self.previous = flight
        self.descent_rate = flight.descent_rate
        self.flights[takeoff_mass_kg] = flight
        arrival_mass = float(flight.states[-1, L.MASS]) - flight.miss_fuel_kg
        approach = approach_allowance_kg(params, arrival_mass, self.destination_hold_m)
        landing_mass = arrival_mass - approach
        trip = takeoff_mass_kg - landing_mass
        contingency, rule = contingency_kg(params, trip, whole.contingency_percent,
                                           landing_mass, self.destination_hold_m)
        alternate_kg, name, distance_m, level_m = 0.0, '', 0.0, 0.0
        if self.alternate is not None:
            alternate_kg = self._alternate_fuel(landing_mass, float(flight.times_s[-1]))
            name = whole.alternate.name
            distance_m = self.alternate[3]
            level_m = self.alternate[0].cruise_altitude_m
        # At the start of the final reserve's holding the aircraft has flown the trip and the
        # alternate: its mass is the zero-fuel mass + contingency + final reserve + extra.
        holding_mass = landing_mass - alternate_kg
        reserve, speed = final_reserve_kg(params, holding_mass, self.reserve_hold_m)
        return _Parts(
            takeoff_mass_kg=takeoff_mass_kg,
            taxi_kg=taxi_fuel_kg(self.aircraft, whole.taxi_out_min), trip_kg=trip,
            contingency_kg=contingency, contingency_rule=rule, alternate_kg=alternate_kg,
            final_reserve_kg=reserve, extra_kg=whole.extra_fuel_kg, holding_speed_mps=speed,
            holding_mass_kg=holding_mass, takeoff_allowance_kg=self.takeoff_allowance,
            approach_allowance_kg=approach, alternate_name=name,
            alternate_distance_m=distance_m, alternate_level_m=level_m)

    def _alternate_fuel(self, landing_mass_kg: float, trip_time_s: float) -> float:
        # The alternate's complete flight from 1,500 ft over the destination at the landing
        # mass (a missed approach there: the take-off allowance), and its approach. The mass
        # iteration's last steps change the landing mass by a few hundred kg, along which
        # the alternate's fuel is a straight line: after two flights it is read from it.
        if len(self.alternate_flown) >= 2:
            (before, fuel_before), (last, fuel_last) = self.alternate_flown[-2:]
            if abs(last - before) >= ALTERNATE_LINE_BASE_KG and \
                    abs(landing_mass_kg - last) <= ALTERNATE_LINEAR_SPAN_KG:
                return fuel_last + (fuel_last - fuel_before) / (last - before) * (
                    landing_mass_kg - last)
        request, params0, tables0, _ = self.alternate
        go_around = takeoff_allowance_kg(params0, request.whole_flight.origin_elevation_m)
        start_mass = landing_mass_kg - go_around
        params = params0.copy()
        tables = (tables0[L.PLAN].copy(), tables0[L.FIELD])
        departure = self.request.departure_unix_time_s
        flown = replace(request, mass_kg=start_mass, departure_unix_time_s=(
            None if departure is None else departure + trip_time_s))
        flight = self.fly(flown, params, tables, None if self.alternate_previous is None else
                          predicted_top_of_descent_m(self.alternate_previous, flown), None,
                          self.alternate_descent_rate)
        self.alternate_previous = flight
        self.alternate_descent_rate = flight.descent_rate
        self.alternate_flights += 1
        arrival = float(flight.states[-1, L.MASS])
        approach = approach_allowance_kg(params, arrival, self.reserve_hold_m)
        fuel = landing_mass_kg - arrival + approach
        self.alternate_flown.append((landing_mass_kg, fuel))
        return fuel


def _alternate_request(request: RouteRequest, aircraft: Aircraft, params: np.ndarray):
    """
    Return (request, distance_m) of the flight to the alternate.

    A direct complete flight from the destination to the alternate at a level suited to its
    distance (``_ALTITUDE_PER_DISTANCE``, at most the trip's level), at the climb schedule's
    speed there (250 kt below FL100) as its cruise Mach (no cost index: that fixed speed).
    """
    whole = request.whole_flight
    alternate = whole.alternate
    if alternate is None:
        raise ValueError('the request has no alternate')
    distance_m = wgs84_geodesic_distance_m(
        request.destination_latitude_deg, request.destination_longitude_deg,
        alternate.latitude_deg, alternate.longitude_deg)
    floor_m = max(whole.destination_elevation_m, alternate.elevation_m) + AIRPORT_HEIGHT_M \
        + _LEVEL_STEP_M
    level_m = min(request.cruise_altitude_m, aircraft.ceiling_m,
                  max(floor_m, distance_m * _ALTITUDE_PER_DISTANCE))
    level_m = max(floor_m, math.floor(level_m / _LEVEL_STEP_M) * _LEVEL_STEP_M)
    cas, mach = schedule_speeds(L.PHASE_CLIMB, level_m, params)
    _, pressure, _, sound_speed = isa_state(level_m)
    cruise_mach = min(request.mach, scheduled_airspeed_mps(cas, mach, pressure, sound_speed)
                      / sound_speed)
    flown = replace(
        request, origin_latitude_deg=request.destination_latitude_deg,
        origin_longitude_deg=request.destination_longitude_deg,
        destination_latitude_deg=alternate.latitude_deg,
        destination_longitude_deg=alternate.longitude_deg, cruise_altitude_m=level_m,
        mach=cruise_mach, waypoints=(), route_objective=GREAT_CIRCLE,
        origin_name=request.destination_name, destination_name=alternate.name,
        route_id=f'{request.route_id}_alternate', cost_index_kg_per_min=None,
        whole_flight=replace(whole, origin_elevation_m=whole.destination_elevation_m,
                             destination_elevation_m=alternate.elevation_m, alternate=None,
                             payload_kg=None, zero_fuel_mass_kg=None))
    return flown, distance_m


def _close_masses(trip: _Trip, zero_fuel_kg: float, aircraft: Aircraft) -> Tuple[_Parts, int]:
    """Find the take-off mass where ZFW + take-off fuel = take-off mass; its parts, flights."""
    # First guess: the zero-fuel mass and a tenth of it (the secant does the rest).
    masses = [zero_fuel_kg * 1.1]
    residuals = []
    ceiling = 1.3 * aircraft.maximum_takeoff_mass_kg
    for iteration in range(1, MAX_MASS_ITERATIONS + 1):
        parts = trip.fuel(masses[-1], first=iteration == 1)
        if not trip.flights[masses[-1]].placed and abs(
                zero_fuel_kg + parts.takeoff_fuel_kg - masses[-1]) < MASS_TOLERANCE_KG:
            parts = trip.fuel(masses[-1])       # the plan's flight: its descent placed
        residuals.append(zero_fuel_kg + parts.takeoff_fuel_kg - masses[-1])
        if abs(residuals[-1]) < MASS_TOLERANCE_KG:
            if len(masses) > 1:
                # d(take-off fuel)/d(take-off mass) = 1 + dg/dm, for the largest payload.
                parts.slope = 1.0 + (residuals[-1] - residuals[-2]) / (masses[-1] - masses[-2])
            return parts, iteration
        if len(masses) == 1:
            following = masses[-1] + residuals[-1]
        else:
            slope = (residuals[-1] - residuals[-2]) / (masses[-1] - masses[-2])
            following = masses[-1] - residuals[-1] / slope
        masses.append(min(max(following, zero_fuel_kg), ceiling))
    raise Infeasible('payload_kg', f'the take-off mass did not converge in '
                     f'{MAX_MASS_ITERATIONS} flights (last residual {residuals[-1]:.1f} kg)')


def _limits(aircraft: Aircraft, parts: _Parts) -> Dict[str, WeightLimit]:
    """Return the weight limits that apply to the plan: MTOW, MLW, MZFW, fuel capacity."""
    data = aircraft.whole_flight
    takeoff_fuel = parts.takeoff_fuel_kg
    values = {'mtow': (parts.takeoff_mass_kg, aircraft.maximum_takeoff_mass_kg),
              'mlw': (parts.takeoff_mass_kg - parts.trip_kg,
                      None if data is None else data.maximum_landing_mass_kg),
              'mzfw': (parts.takeoff_mass_kg - takeoff_fuel,
                       None if data is None else data.maximum_zero_fuel_mass_kg),
              'fuel_capacity': (parts.taxi_kg + takeoff_fuel,
                                None if data is None else data.fuel_capacity_kg)}
    return {name: WeightLimit(value_kg=float(value), limit_kg=float(limit),
                              margin_kg=float(limit - value))
            for name, (value, limit) in values.items() if limit is not None}


#: Names of the limits in messages, and the zero-fuel mass change (kg per kg of excess) that
#: removes an excess, given the take-off fuel's slope s with the take-off mass.
_LIMIT_NAMES = {'mtow': 'maximum take-off mass (MTOW)', 'mlw': 'maximum landing mass (MLW)',
                'mzfw': 'maximum zero-fuel mass (MZFW)', 'fuel_capacity': 'fuel capacity'}


def _zero_fuel_change_per_excess(name: str, slope: float, plan: FuelPlan) -> float:
    # Take-off mass m = ZFW + F(m): dm/dZFW = 1/(1 - s); the landing mass ZFW + reserves,
    # the reserves about proportional to it; the fuel F: s/(1 - s); the ZFW itself: 1.
    if name == 'mtow':
        return 1.0 - slope
    if name == 'mlw':
        return plan.zero_fuel_mass_kg / plan.landing_mass_kg
    if name == 'fuel_capacity':
        return (1.0 - slope) / max(slope, 1e-6)
    return 1.0


def _check_limits(plan: FuelPlan, aircraft: Aircraft, request: RouteRequest,
                  slope: float) -> None:
    """
    Raise Infeasible for the weight limits the plan breaks, with the payload that fits them all.

    The message names the binding limit (the one that needs the largest cut), its value and
    excess, the others broken, and the largest payload (or zero-fuel mass) that fits.
    """
    whole = request.whole_flight
    broken = {name: -limit.margin_kg for name, limit in plan.limits.items()
              if limit.margin_kg < 0.0}
    if not broken:
        return
    # The zero-fuel mass cut each needs: linear in the excess, plus 0.5 % and 5 kg of margin
    # for the curvature of the fuel with the mass.
    cuts = {name: excess * _zero_fuel_change_per_excess(name, slope, plan) * 1.005 + 5.0
            for name, excess in broken.items()}
    binding = max(cuts, key=lambda name: cuts[name])
    limit = plan.limits[binding]
    reason = (f'the {_LIMIT_NAMES[binding]} is exceeded: {limit.value_kg:.0f} kg against '
              f'{limit.limit_kg:.0f} kg, by {broken[binding]:.0f} kg')
    others = [f'{_LIMIT_NAMES[name]} by {broken[name]:.0f} kg' for name in broken
              if name != binding]
    if others:
        reason += f' (also the {", the ".join(others)})'
    if whole.payload_kg is None and whole.zero_fuel_mass_kg is None:
        raise Infeasible('mass_kg', f"{reason}; the take-off mass is the request's")
    payload = plan.zero_fuel_mass_kg - aircraft.operating_empty_mass_kg
    # Less 0.2 % of the payload more: the other Earth models of the request (their trips
    # differ by tenths of a percent) must fit it too.
    largest = math.floor(payload - cuts[binding] - 0.002 * payload)
    field = 'payload_kg' if whole.payload_kg is not None else 'zero_fuel_mass_kg'
    if largest < 0.0:
        raise Infeasible(field, f'{reason}; no payload fits')
    fits = (f'the largest payload that fits is {largest:.0f} kg' if field == 'payload_kg'
            else 'the largest zero-fuel mass that fits is '
                 f'{largest + aircraft.operating_empty_mass_kg:.0f} kg')
    raise Infeasible(field, f'{reason}; {fits}')
