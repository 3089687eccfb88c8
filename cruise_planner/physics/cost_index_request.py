# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The request's cost index: its one named check (``cost_index``, kg/min, 0-999 or not given).

``RouteRequest.cost_index_kg_per_min`` None flies the request's fixed Mach as before; a
number flies ECON (``physics.econ``) and the climb and descent speeds of the cost index
(``physics.cost_index_speeds``). The error names ``cost_index``, the ROS request's field.
"""

import math
from typing import Any

from cruise_planner.physics.econ import COST_INDEX_MAX_KG_PER_MIN
from cruise_planner.physics.econ import COST_INDEX_MIN_KG_PER_MIN
from cruise_planner.physics.errors import InvalidRequest

#: The field the errors name (the ROS request's; the CLI's --cost-index).
COST_INDEX_FIELD = 'cost_index'


def check_cost_index(checked: Any) -> None:
    """
    Check the cost index (one of ``request.CHECKS``); raise InvalidRequest naming cost_index.

    ``checked`` is the request check's context (its ``request``).
    """
    value = checked.request.cost_index_kg_per_min
    if value is None:
        return
    low, high = COST_INDEX_MIN_KG_PER_MIN, COST_INDEX_MAX_KG_PER_MIN
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(
            value) or not low <= value <= high:
        raise InvalidRequest(COST_INDEX_FIELD, f'must be within [{low:g}, {high:g}] kg/min, '
                             f'got {value!r}')
