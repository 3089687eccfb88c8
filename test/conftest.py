# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Fixtures every test folder shares: the B747, the planner settings, the seed's request."""

from cruise_planner.config import load_planner_defaults
from cruise_planner.config import load_routes
from cruise_planner.fleet import load_aircraft
from cruise_planner.physics import PlannerSettings
from cruise_planner.physics import RouteRequest
import pytest


@pytest.fixture(scope='session')
def b747():
    """Load the B747 of config/aircraft/b747.yaml."""
    return load_aircraft('b747')


@pytest.fixture(scope='session')
def settings():
    """Return the planner settings of config/planner.yaml."""
    return PlannerSettings.from_parameters(load_planner_defaults())


@pytest.fixture(scope='session')
def zagreb_london(b747):
    """Return the seed's case: Zagreb-London, 11000 m, Mach 0.9, 283175.7 kg, flat + rotating."""
    routes, default = load_routes()
    (lat1, lon1), (lat2, lon2) = (routes[default].origin.position_deg,
                                  routes[default].destination.position_deg)
    return RouteRequest(lat1, lon1, lat2, lon2, 11000.0, 0.9, b747.reference_mass_kg, 'b747',
                        ('flat', 'rotating_sphere'), 30.0, 'rk4', route_id='zagreb_london')


#: Test folders and files whose tests start node or batch processes: their time limits get a
#: node's start-up on top (a cold numba cache on a busy machine), so a slow start-up fails
#: on the readiness wait's own message, not on the test's timeout.
_STARTS_PROCESSES = ('nodes', 'batch', 'test_demo.py', 'test_installed_start.py')


def pytest_collection_modifyitems(config, items):
    """Add STARTUP_TIMEOUT_S to the timeout of every test that starts processes."""
    from cruise_planner.nodes.processes import STARTUP_TIMEOUT_S
    default_s = float(config.getini('timeout') or 0.0)
    for item in items:
        if not any(part in _STARTS_PROCESSES for part in item.path.parts):
            continue
        marker = item.get_closest_marker('timeout')
        own_s = float(marker.args[0]) if marker and marker.args else default_s
        item.add_marker(pytest.mark.timeout(own_s + STARTUP_TIMEOUT_S), append=False)
