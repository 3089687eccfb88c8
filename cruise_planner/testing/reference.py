# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Reference formulas for tests and benchmarks, independent of the project's own code.

A test compares the planner's result with these, so they are written out here from the
textbook formula and import nothing of the package (in particular not its geodesy).
"""

import math

#: Mean Earth radius of the seed's sphere, metres (written out again on purpose).
SPHERE_RADIUS_M = 6371000.0


def haversine_m(lat1_deg: float, lon1_deg: float, lat2_deg: float, lon2_deg: float,
                radius_m: float = SPHERE_RADIUS_M) -> float:
    """Return the great-circle distance (m) between two points by the haversine formula."""
    p1, p2 = math.radians(lat1_deg), math.radians(lat2_deg)
    dp, dl = p2 - p1, math.radians(lon2_deg - lon1_deg)
    h = math.sin(dp / 2) ** 2 + math.cos(p1) * math.cos(p2) * math.sin(dl / 2) ** 2
    return 2 * radius_m * math.asin(math.sqrt(min(1.0, h)))
