# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The command line's options of the cruise levels: fixed or chosen, the level rule, the steps.

``cruise-planner plan --levels auto`` and its options, each named as the request field
(``--level-rule`` is ``level_rule``); :func:`vertical_inputs` returns them as the
resolver's ``RequestInputs`` keywords.
"""

import argparse
from typing import Any, Dict

from cruise_planner.physics.flight_levels import LEVEL_RULES
from cruise_planner.physics.vertical.request import CRUISE_LEVELS


def add_vertical_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the cruise levels' options to the ``plan`` parser."""
    parser.add_argument('--levels', choices=CRUISE_LEVELS, default=None, dest='cruise_levels',
                        help="fixed: the cruise altitude and the waypoints' levels as given "
                             '(default); auto: the planner chooses the levels and step '
                             'climbs of least cost (an --altitude-m given is the first level)')
    parser.add_argument('--level-rule', choices=LEVEL_RULES, default=None,
                        help='the levels --levels auto may fly: semicircular (ICAO Annex 2 '
                             'App. 3 by the true track; default) or none (every 1,000 ft)')
    parser.add_argument('--min-step-interval-min', type=float, default=None, metavar='MIN',
                        help='least time between two step climbs, min (default 30)')


def vertical_inputs(arguments: argparse.Namespace) -> Dict[str, Any]:
    """Return the cruise levels' RequestInputs keywords of parsed ``plan`` arguments."""
    return {'cruise_levels': arguments.cruise_levels, 'level_rule': arguments.level_rule,
            'min_step_interval_min': arguments.min_step_interval_min}
