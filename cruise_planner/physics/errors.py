# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""The one exception type of the physics core."""

INVALID_REQUEST = 'INVALID_REQUEST'
INFEASIBLE = 'INFEASIBLE'
CANCELED = 'CANCELED'


class PlanningError(ValueError):
    """
    A request the planner cannot serve, naming the field and the allowed range.

    ``field`` is the request field at fault (as named in RouteRequest and the ROS
    request), ``reason`` what is wrong with it, ``kind`` one of INVALID_REQUEST (the
    input is malformed or out of range), INFEASIBLE (well formed, but the aircraft cannot
    fly it) or CANCELED.
    """

    def __init__(self, field, reason, kind=INVALID_REQUEST):
        super().__init__(f'{field}: {reason}')
        self.field = field
        self.reason = reason
        self.kind = kind


class PlanningCanceled(PlanningError):
    """Raised when a progress callback asks to stop the integration."""

    def __init__(self, reason='canceled by the caller'):
        super().__init__('goal', reason, CANCELED)
