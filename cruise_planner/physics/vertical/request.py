# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
What a request says about its cruise levels: fixed or chosen, the level rule, the steps' gap.

A :class:`VerticalRequest` rides in ``RouteRequest.vertical``; :func:`check_vertical` is the
request's named check of its fields (``request.CHECKS``). ``cruise_levels`` ``fixed`` flies
the request's levels as given (today's plans); ``auto`` lets the planner choose them
(``physics.vertical``). ``altitude_given``: the caller gave the cruise altitude itself
(``--altitude-m``), which then wins as the initial level.
"""

from dataclasses import dataclass
import math
from typing import Any, Optional

from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.flight_levels import LEVEL_RULES
from cruise_planner.physics.flight_levels import SEMICIRCULAR

#: The ways a request's cruise levels are set: as given, or chosen by the planner.
FIXED_LEVELS = 'fixed'
AUTO_LEVELS = 'auto'
CRUISE_LEVELS = (FIXED_LEVELS, AUTO_LEVELS)
#: The range of the least time between two step climbs, min.
STEP_INTERVAL_RANGE_MIN = (0.0, 600.0)


@dataclass(frozen=True)
class VerticalRequest:
    """The cruise levels' fields of a request (see the module docstring)."""

    cruise_levels: str = FIXED_LEVELS
    level_rule: str = SEMICIRCULAR
    min_step_interval_min: float = 30.0
    altitude_given: bool = False

    @property
    def auto(self) -> bool:
        """Whether the planner chooses the levels."""
        return self.cruise_levels == AUTO_LEVELS

    @classmethod
    def from_inputs(cls, cruise_levels: Optional[str], level_rule: Optional[str],
                    min_step_interval_min: Optional[float],
                    altitude_given: bool) -> 'VerticalRequest':
        """Return the fields a caller gave (None: the default), unchecked (``check_vertical``)."""
        default = cls()
        return cls(cruise_levels=default.cruise_levels if cruise_levels is None
                   else cruise_levels,
                   level_rule=default.level_rule if level_rule is None else level_rule,
                   min_step_interval_min=default.min_step_interval_min
                   if min_step_interval_min is None else min_step_interval_min,
                   altitude_given=altitude_given)


def check_vertical(checked: Any) -> None:
    """Check the cruise levels' fields (one of ``request.CHECKS``); raise InvalidRequest."""
    vertical = checked.request.vertical
    if vertical.cruise_levels not in CRUISE_LEVELS:
        raise InvalidRequest('cruise_levels', f'must be one of {", ".join(CRUISE_LEVELS)}, '
                             f'got {vertical.cruise_levels!r}')
    if vertical.level_rule not in LEVEL_RULES:
        raise InvalidRequest('level_rule', f'must be one of {", ".join(LEVEL_RULES)}, got '
                             f'{vertical.level_rule!r}')
    value = vertical.min_step_interval_min
    low, high = STEP_INTERVAL_RANGE_MIN
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(
            value) or not low <= value <= high:
        raise InvalidRequest('min_step_interval_min', f'must be within [{low:g}, {high:g}] '
                             f'min, got {value!r}')
