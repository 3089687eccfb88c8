# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Replay a model's plan open loop in the rotating-ellipsoid (WGS-84) world: where it really ends.

``plan`` replays each other model's plan this way when ``rotating_ellipsoid`` is among the
requested models (``RoutePlan.replays``): the plan's time histories of thrust, lift
coefficient and bank drive the rotating-ellipsoid equations from the plan's own start.
"""

import math
from typing import Optional

from cruise_planner.physics import geodesy
from cruise_planner.physics import layout as L
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.earth_models import REFERENCE_MODEL
from cruise_planner.physics.forecast_field import WeatherField
from cruise_planner.physics.integrate import INTEGRATORS
from cruise_planner.physics.outputs import build_trajectory
from cruise_planner.physics.outputs import evaluate_states
from cruise_planner.physics.packing import kernel_parameters
from cruise_planner.physics.request import MAX_ROUTE_LATITUDE_DEG
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.results import ModelResult
from cruise_planner.physics.results import Replay
from cruise_planner.physics.settings import PlannerSettings
import numpy as np


def replay_in_ellipsoid(request: RouteRequest, aircraft: Aircraft, settings: PlannerSettings,
                        result: ModelResult, weather: Optional[WeatherField] = None,
                        **world) -> Replay:
    """
    Fly a model's plan open loop in the rotating-ellipsoid (WGS-84) world: a Replay.

    The plan's own start (position, speed, course, mass) and its time histories of thrust,
    lift coefficient and bank, linear between samples, drive the rotating_ellipsoid
    equations for the plan's flight time (fixed-step RK4 at the plan's samples: the
    history's own resolution bounds the accuracy); the Replay says how far from the
    destination that ends (geodesic distance) and how far from the geodesic it strays. A
    replay whose state leaves the valid state space (beyond the latitudes routes may reach,
    after hours of drift) ends at its last valid sample. The replayed world has the plan's
    weather field, if any; ``world`` changes its constants (``packing.kernel_parameters``
    keywords, e.g. ``earth_rate_radps=0``).
    """
    params, (table, field_table) = kernel_parameters(
        request, aircraft, REFERENCE_MODEL, settings, weather=weather, **world)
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
