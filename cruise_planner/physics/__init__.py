# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Physics core of cruise_planner: point-mass cruise over flat, spherical and rotating Earths.

Plain functions and dataclasses on floats and numpy arrays in SI units; no ROS, no files.
The public entry point is :func:`plan`; a weather field to plan through is a
:class:`WeatherField` (read from files by ``cruise_planner.weather``).
"""

# First of all: importing kernel_cache points numba's cache at a folder keyed on the kernel
# sources, before any kernel is decorated.
from cruise_planner.physics import kernel_cache  # noqa: F401
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.aircraft import aircraft_from_mapping
from cruise_planner.physics.errors import Canceled
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.errors import PlanningError
from cruise_planner.physics.forecast_field import WeatherField
from cruise_planner.physics.layout import MODEL_NAMES
from cruise_planner.physics.planner import plan
from cruise_planner.physics.request import RouteRequest
from cruise_planner.physics.request import validate_request
from cruise_planner.physics.request import Waypoint
from cruise_planner.physics.results import Comparison
from cruise_planner.physics.results import ModelResult
from cruise_planner.physics.results import RoutePlan
from cruise_planner.physics.results import Summary
from cruise_planner.physics.results import Trajectory
from cruise_planner.physics.results import TRAJECTORY_FIELDS
from cruise_planner.physics.settings import PlannerSettings

__all__ = ['Aircraft', 'Canceled', 'Comparison', 'Infeasible', 'InvalidRequest', 'MODEL_NAMES',
           'ModelResult', 'PlannerSettings', 'PlanningError', 'RoutePlan', 'RouteRequest',
           'Summary', 'TRAJECTORY_FIELDS', 'Trajectory', 'Waypoint', 'WeatherField',
           'aircraft_from_mapping', 'plan', 'validate_request']
