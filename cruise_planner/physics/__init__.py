# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Physics core of cruise_planner: point-mass cruise over flat, spherical and rotating Earths.

Plain functions and dataclasses on floats and numpy arrays in SI units; no ROS, no files.
The public entry point is :func:`plan`; a weather field to plan through is a
:class:`WeatherField` (read from files by ``cruise_planner.weather``).

The package itself imports nothing: each public name below loads its module on first use
(a module ``__getattr__``), so importing a light module such as ``physics.errors`` does not
load numpy, numba and the compiled kernels.
"""

import importlib
from typing import Any, List

#: The public names of the package and the module of it that defines each.
_MODULE_OF = {
    'Aircraft': 'aircraft',
    'aircraft_from_mapping': 'aircraft',
    'Canceled': 'errors',
    'Infeasible': 'errors',
    'InvalidRequest': 'errors',
    'PlanningError': 'errors',
    'MODEL_NAMES': 'layout',
    'plan': 'planner',
    'PlannerSettings': 'planner',
    'RouteRequest': 'request',
    'validate_request': 'request',
    'Waypoint': 'request',
    'Comparison': 'results',
    'ModelResult': 'results',
    'RoutePlan': 'results',
    'Summary': 'results',
    'Trajectory': 'results',
    'TRAJECTORY_FIELDS': 'results',
    'WeatherField': 'weather',
}

__all__ = list(_MODULE_OF)


def __getattr__(name: str) -> Any:
    """Return a public name, importing its module the first time (PEP 562)."""
    module = _MODULE_OF.get(name)
    if module is None:
        # Not a public name: a submodule not imported yet is found by the import system.
        raise AttributeError(f'module {__name__!r} has no attribute {name!r}')
    value = getattr(importlib.import_module(f'{__name__}.{module}'), name)
    globals()[name] = value
    return value


def __dir__() -> List[str]:
    """List the module's names with the public ones not loaded yet."""
    return sorted(set(globals()) | set(__all__))
