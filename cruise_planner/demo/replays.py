# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The demo's replays: each simpler model's plan flown open loop in the rotating-ellipsoid world.

The service has no replays, so these plans are made in process, by the same resolver and
planner the node uses, with the configured defaults: the seed's case (every Earth model) on
the routes of ``cases.ROUTES``. ``cruise_planner.physics.plan`` flies each other model's time
histories of thrust, lift coefficient and bank in the rotating-ellipsoid world and reports
where it ends (:class:`cruise_planner.physics.results.Replay`).
"""

from typing import Dict, TYPE_CHECKING

from cruise_planner.demo.cases import MODELS, ROUTES

if TYPE_CHECKING:
    from cruise_planner.physics.results import RoutePlan


def fly(sample_interval_s: float = 0.0) -> Dict[str, 'RoutePlan']:
    """Plan every route of cases.ROUTES with all models and their replays: {route: RoutePlan}."""
    from cruise_planner import config, fleet
    from cruise_planner.conversion.messages import message_with, to_inputs
    from cruise_planner.physics import plan, PlannerSettings
    from cruise_planner.resolver import RequestDefaults, resolve_inputs
    from cruise_planner_msgs.srv import PlanRoute
    parameters = config.load_planner_defaults()
    defaults = RequestDefaults.from_parameters(parameters, config.load_routes()[0])
    settings = PlannerSettings.from_parameters(parameters)
    plans = {}
    for route, fields in ROUTES.items():
        message = message_with(PlanRoute.Request, {
            **fields, 'route_id': route, 'earth_models': list(MODELS),
            'sample_interval_s': float(sample_interval_s)})
        resolved = resolve_inputs(to_inputs(message), defaults, fleet.aircraft_named)
        plans[route] = plan(resolved.request, resolved.aircraft, settings, replays=True)
    return plans
