# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The outcomes a plan can fail with, one exception type each.

Every exception names the request field at fault and what is wrong with it (with the allowed
range), so a client can find the culprit: ``str(error)`` is ``'<field>: <reason>'``, and
``error.field`` the field alone (a ROS answer's ``error_field``). Each type carries its
outcome's code as the class attribute ``code``; the ROS error number of that code is looked up
in one place, ``cruise_planner.interface.error_code_of`` (the field: ``error_field_of``).
Imports nothing, so the interface and light tools can use these types.
"""


class PlanningError(ValueError):
    """Base of the planner's outcomes; catch this to catch them all."""

    code = 'INTERNAL'

    def __init__(self, field, reason):
        """Name the field at fault (as in the ROS request) and the reason."""
        super().__init__(f'{field}: {reason}')
        self.field = field
        self.reason = reason


class InvalidRequest(PlanningError):
    """The input is malformed, unknown or out of its allowed range."""

    code = 'INVALID_REQUEST'


class Infeasible(PlanningError):
    """The request is well formed, but the aircraft cannot fly it (thrust, fuel, geometry)."""

    code = 'INFEASIBLE'


class Canceled(PlanningError):
    """The caller stopped the planning (a progress callback returned False)."""

    code = 'CANCELED'

    def __init__(self, reason='canceled by the caller'):
        """Name the goal as the field (a cancellation is about the whole goal)."""
        super().__init__('goal', reason)
