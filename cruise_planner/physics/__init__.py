# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Physics core of cruise_planner: point-mass cruise over flat, spherical and rotating Earths.

Plain functions and dataclasses on floats and numpy arrays in SI units; no ROS, no files.
The public entry point is :func:`plan`.
"""

from cruise_planner.physics.aircraft import Aircraft, aircraft_from_mapping
from cruise_planner.physics.errors import PlanningCanceled, PlanningError
from cruise_planner.physics.layout import MODEL_NAMES
from cruise_planner.physics.planner import PlannerSettings, plan
from cruise_planner.physics.request import RouteRequest, validate_request
from cruise_planner.physics.results import (
    Comparison, ModelResult, RoutePlan, Summary, TRAJECTORY_FIELDS, Trajectory)

__all__ = ['Aircraft', 'Comparison', 'MODEL_NAMES', 'ModelResult', 'PlannerSettings',
           'PlanningCanceled', 'PlanningError', 'RoutePlan', 'RouteRequest', 'Summary',
           'TRAJECTORY_FIELDS', 'Trajectory', 'aircraft_from_mapping', 'plan',
           'validate_request']
