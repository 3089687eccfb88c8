# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Pack one model plan for the kernels: its parameter vector, its tables and its initial state.

A request, an aircraft, an Earth model and the settings become the arrays of
``physics.layout`` (``p`` and ``tables``), once per model plan; the single plan
(``physics.planner``), the replay (``physics.replay``), the batch (``physics.batch``) and the
route search all integrate from these. A weather field's table is packed once when the field
is made and shared by every plan through it (``tables[FIELD]``).
"""

import math
from typing import List, Optional, Tuple

from cruise_planner.physics import layout as L
from cruise_planner.physics.air import air_at
from cruise_planner.physics.air import air_parameters
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.earth_models import earth_model
from cruise_planner.physics.econ import cost_index_kg_s
from cruise_planner.physics.econ import econ_mach_of_state
from cruise_planner.physics.forecast_field import WeatherField
from cruise_planner.physics.gravity import normal_gravity_mps2
from cruise_planner.physics.performance import pack_aircraft
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.route import model_legs
from cruise_planner.physics.route import ModelLeg
from cruise_planner.physics.route import pack_legs
from cruise_planner.physics.settings import PlannerSettings
import numpy as np

#: The kernels' tables: (plan table, field table), indexed by ``layout.PLAN``, ``layout.FIELD``.
KernelTables = Tuple[np.ndarray, np.ndarray]


def kernel_parameters(request: RouteRequest, aircraft: Aircraft, model: str,
                      settings: PlannerSettings, **world) -> Tuple[np.ndarray, KernelTables]:
    """
    Pack a request, an aircraft and an Earth model into the kernel's arrays: (params, tables).

    The arrays of :func:`kernel_arrays` (``world``: its keywords), without the legs.
    """
    params, tables, _ = kernel_arrays(request, aircraft, model, settings, **world)
    return params, tables


def kernel_arrays(request: RouteRequest, aircraft: Aircraft, model: str,
                  settings: PlannerSettings, earth_rate_radps: Optional[float] = None,
                  gravity_model: Optional[int] = None, centripetal: bool = False,
                  radius_m: Optional[float] = None, flattening: Optional[float] = None,
                  j2: float = 0.0, legs: Optional[List[ModelLeg]] = None,
                  weather: Optional[WeatherField] = None
                  ) -> Tuple[np.ndarray, KernelTables, List[ModelLeg]]:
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
    (``validate_request``).
    """
    p = np.zeros(L.PARAMETER_SIZE)
    earth = earth_model(model)
    lat1 = math.radians(request.origin_latitude_deg)
    p[L.P_MODEL] = earth.index
    if earth_rate_radps is None:
        earth_rate_radps = earth.rate_radps
    p[L.P_EARTH_RATE] = earth_rate_radps if earth.rotating else 0.0
    p[L.P_CENTRIPETAL] = 1.0 if centripetal else 0.0
    p[L.P_GRAVITY_MODEL] = earth.gravity if gravity_model is None else gravity_model
    # The flat model's one gravity value: eq. 3.8 at the origin and the cruise altitude.
    p[L.P_CONSTANT_GRAVITY] = normal_gravity_mps2(lat1, request.cruise_altitude_m)
    radius_m = earth.radius_m if radius_m is None else radius_m
    flattening = (earth.flattening if flattening is None else flattening) \
        if earth.ellipsoidal else 0.0
    p[L.P_RADIUS] = radius_m
    if earth.ellipsoidal:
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
    if request.cost_index_kg_per_min is not None:
        p[L.P_ECON] = 1.0
        p[L.P_COST_INDEX] = cost_index_kg_s(request.cost_index_kg_per_min)
    if legs is None:
        legs = model_legs(request, model, settings, radius_m, flattening)
    return p, L.kernel_tables(pack_legs(p, legs), field_table), legs


def initial_state(request: RouteRequest, params: np.ndarray,
                  tables: KernelTables = L.NO_TABLES) -> np.ndarray:
    """
    Level flight at the origin on the great-circle course, airspeed at the commanded Mach.

    With a cost index (``params[P_ECON]``) the airspeed is the ECON Mach's there.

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
    wind_along = wind_e * math.sin(course) + wind_n * math.cos(course)
    wind_cross = wind_e * math.cos(course) - wind_n * math.sin(course)
    mach = request.mach
    if params[L.P_ECON] != 0.0:
        # A cost index: at the ECON Mach the hold law will ask for (its weight takes the speed).
        y[L.SPEED] = wind_along + math.sqrt((mach * sound_speed) ** 2 - wind_cross ** 2)
        mach = econ_mach_of_state(y, params, tables)
    airspeed = mach * sound_speed
    y[L.SPEED] = wind_along + math.sqrt(airspeed ** 2 - wind_cross ** 2)
    return y
