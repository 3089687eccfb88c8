# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Physics core of cruise_planner: point-mass cruise over flat, spherical and rotating Earths.

Plain functions and dataclasses on floats and numpy arrays in SI units; no ROS, no files.
The public entry point is :func:`plan`; a weather field to plan through is a
:class:`WeatherField` (read from files by ``cruise_planner.weather``).

The package itself imports only ``kernel_cache`` (the standard library): each public name
below loads its module on first use (a module ``__getattr__``), so importing a light module
such as ``physics.errors`` does not load numpy, numba and the compiled kernels.
"""

import importlib
from typing import Any, List, TYPE_CHECKING

# First of all: importing kernel_cache points numba's cache at a folder keyed on the kernel
# sources, before any kernel is decorated.
from cruise_planner.physics import kernel_cache  # noqa: F401

if TYPE_CHECKING:  # what the names are, for type checkers (at run time: __getattr__)
    from cruise_planner.physics.aircraft import Aircraft, aircraft_from_mapping  # noqa: F401
    from cruise_planner.physics.earth_models import MODEL_NAMES  # noqa: F401
    from cruise_planner.physics.errors import (  # noqa: F401
        Canceled, Infeasible, InvalidRequest, PlanningError)
    from cruise_planner.physics.forecast_field import WeatherField  # noqa: F401
    from cruise_planner.physics.planner import plan  # noqa: F401
    from cruise_planner.physics.request import (  # noqa: F401
        RouteRequest, validate_request, Waypoint)
    from cruise_planner.physics.results import (  # noqa: F401
        Comparison, ModelResult, RoutePlan, Summary, Trajectory, TRAJECTORY_FIELDS)
    from cruise_planner.physics.settings import PlannerSettings  # noqa: F401

#: The public names of the package and the module of it that defines each.
_MODULE_OF = {
    'Aircraft': 'aircraft',
    'aircraft_from_mapping': 'aircraft',
    'Canceled': 'errors',
    'Infeasible': 'errors',
    'InvalidRequest': 'errors',
    'PlanningError': 'errors',
    'MODEL_NAMES': 'earth_models',
    'plan': 'planner',
    'PlannerSettings': 'settings',
    'RouteRequest': 'request',
    'validate_request': 'request',
    'Waypoint': 'request',
    'Comparison': 'results',
    'ModelResult': 'results',
    'RoutePlan': 'results',
    'Summary': 'results',
    'Trajectory': 'results',
    'TRAJECTORY_FIELDS': 'results',
    'WeatherField': 'forecast_field',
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
