# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The cruise levels a track may fly: the semicircular rule of ICAO Annex 2, or every 1,000 ft.

ICAO Annex 2, Appendix 3, table a) (RVSM, the levels of IFR flights), by the *true* track
here (the planner has no magnetic variation):

============================  ============================================================
track 000-179 deg (east)      FL10, 30, 50 ... 250, 270 (every 2,000 ft, odd);
                              FL290, 310, 330, 350, 370, 390, 410 (RVSM, odd);
                              FL450, 490, 530 ... (every 4,000 ft above FL410)
track 180-359 deg (west)      FL20, 40, 60 ... 260, 280 (every 2,000 ft, even);
                              FL300, 320, 340, 360, 380, 400 (RVSM, even);
                              FL430, 470, 510 ... (every 4,000 ft above FL400)
============================  ============================================================

``none`` (``--level-rule none``): every 1,000 ft, FL10 upward, whatever the track.

A flight level is a pressure altitude (hundreds of feet in the ISA's pressure): its geometric
altitude in the ISA is :func:`level_altitude_m` (FL350: 10,668 m geopotential, 10,686 m
geometric), the altitude the planner's ISA and the kernel's ``LEG_ALTITUDE`` use. The levels
a plan may choose are the rule's at or below the aircraft's ceiling (:func:`allowed_levels`).
"""

import math
from typing import List, Tuple

from cruise_planner.physics.atmosphere import geometric_altitude_m
from cruise_planner.physics.atmosphere import geopotential_altitude_m
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.units import FOOT_M

#: The level rules: the semicircular rule of ICAO Annex 2 App. 3, or every 1,000 ft.
SEMICIRCULAR = 'semicircular'
NO_RULE = 'none'
LEVEL_RULES = (SEMICIRCULAR, NO_RULE)
#: The highest level the rule is written out to (far above any airliner's ceiling).
HIGHEST_FL = 610
#: The lowest level a plan's cruise may choose (below it the planner does not cruise).
LOWEST_CRUISE_FL = 100


def level_altitude_m(flight_level: int) -> float:
    """Return the geometric altitude (m) of a flight level in the ISA (its pressure altitude)."""
    return float(geometric_altitude_m(flight_level * 100.0 * FOOT_M))


def altitude_flight_level(altitude_m: float) -> float:
    """Return the flight level (hundreds of feet of pressure altitude) of an ISA altitude."""
    return float(geopotential_altitude_m(altitude_m)) / (100.0 * FOOT_M)


def is_eastbound(track_deg: float) -> bool:
    """Whether a true track (deg) is in the eastern semicircle, 000-179 deg (Annex 2 App. 3)."""
    return (track_deg % 360.0) < 180.0


def rule_levels(rule: str, track_deg: float) -> List[int]:
    """Return every flight level of a rule for a true track, lowest first, FL10 to HIGHEST_FL."""
    if rule == NO_RULE:
        return list(range(10, HIGHEST_FL + 1, 10))
    if rule != SEMICIRCULAR:
        raise InvalidRequest('level_rule', f'must be one of {", ".join(LEVEL_RULES)}, '
                             f'got {rule!r}')
    east = is_eastbound(track_deg)
    # Below RVSM every 2,000 ft (odd east, even west), RVSM likewise, then every 4,000 ft.
    levels = list(range(10 if east else 20, 411 if east else 401, 20))
    levels += list(range(450 if east else 430, HIGHEST_FL + 1, 40))
    return levels


def allowed_levels(rule: str, track_deg: float, ceiling_m: float,
                   lowest_fl: int = LOWEST_CRUISE_FL) -> List[int]:
    """Return the rule's levels for a track from ``lowest_fl`` up to the ceiling (m)."""
    return [level for level in rule_levels(rule, track_deg)
            if lowest_fl <= level and level_altitude_m(level) <= ceiling_m + 1e-6]


def step_targets(rule: str, track_deg: float, flight_level: int,
                 ceiling_m: float) -> List[int]:
    """
    Return the levels a step climb from ``flight_level`` may reach on a track, lowest first.

    The next level of the rule above, and the level 2,000 ft above if the rule has it (under
    ``none``: 1,000 and 2,000 ft above; under the semicircular rule the next level is
    2,000 ft above up to FL410 and 4,000 ft above beyond), within the ceiling.
    """
    levels = allowed_levels(rule, track_deg, ceiling_m, lowest_fl=0)
    above = [level for level in levels if level > flight_level]
    targets = set(above[:1]) | ({flight_level + 20} & set(levels))
    return sorted(targets)


def nearest_level(rule: str, track_deg: float, altitude_m: float,
                  ceiling_m: float) -> Tuple[int, float]:
    """Return (the rule's level nearest an altitude on a track, its altitude m), in the ceiling."""
    levels = allowed_levels(rule, track_deg, ceiling_m, lowest_fl=0)
    if not levels:
        raise InvalidRequest('cruise_levels', f'no level of the {rule} rule is below the '
                             f'ceiling of {ceiling_m:g} m')
    best = min(levels, key=lambda level: abs(level_altitude_m(level) - altitude_m))
    return best, level_altitude_m(best)


def flight_level_text(flight_level: float) -> str:
    """Return a level written as FL followed by three digits (FL350)."""
    return f'FL{int(math.floor(flight_level + 0.5)):03d}'
