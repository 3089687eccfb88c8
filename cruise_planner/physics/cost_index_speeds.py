# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The climb and descent speeds of a cost index: faster with a higher CI, within the type's range.

Each of the four schedule speeds (climb CAS, climb Mach, descent Mach, descent CAS) runs over
the type's range (``WholeFlightData.schedule_ranges``: OpenAP's WRAP ``min`` and ``max`` of
ADS-B climbs and descents; without them the schedule's value +/- ``DEFAULT_CAS_BAND_MPS`` or
``DEFAULT_MACH_BAND``, about the spread of WRAP's ranges) by the share

    s(CI) = CI / (CI + CI_MIDDLE_KG_PER_MIN)

speed = low + (high - low) s(CI): CI 0 flies the range's low end (the slowest climb and
descent the type is seen to fly), CI 50 kg/min its middle (close to WRAP's most likely
value, the schedule without a CI), CI 200 80 % of it, CI 999 95 %. The Machs stay at most
MMO - 0.02 and the 250 kt below FL100 applies on top (``physics.speed_schedule``).
"""

from typing import Tuple

from cruise_planner.physics.aircraft import WholeFlightData
from cruise_planner.physics.econ import MMO_MARGIN
from cruise_planner.physics.units import KNOT_MPS

#: The cost index (kg/min) at which the speeds are at the middle of their range.
CI_MIDDLE_KG_PER_MIN = 50.0
#: The band about the schedule's speeds of a type without WRAP ranges.
DEFAULT_CAS_BAND_MPS = 20.0 * KNOT_MPS
DEFAULT_MACH_BAND = 0.03


def speed_share(cost_index_kg_per_min: float) -> float:
    """Return s(CI) = CI / (CI + 50): where in its range a speed is flown (0 to < 1)."""
    return cost_index_kg_per_min / (cost_index_kg_per_min + CI_MIDDLE_KG_PER_MIN)


def speed_ranges(data: WholeFlightData) -> Tuple[Tuple[float, float], ...]:
    """Return the (low, high) of climb CAS, climb Mach, descent Mach, descent CAS (SI)."""
    if data.schedule_ranges is not None:
        return data.schedule_ranges
    values = (data.climb_cas_mps, data.climb_mach, data.descent_mach, data.descent_cas_mps)
    bands = (DEFAULT_CAS_BAND_MPS, DEFAULT_MACH_BAND, DEFAULT_MACH_BAND, DEFAULT_CAS_BAND_MPS)
    return tuple((value - band, value + band) for value, band in zip(values, bands))


def cost_index_schedule(data: WholeFlightData, maximum_operating_mach: float,
                        cost_index_kg_per_min: float) -> Tuple[float, float, float, float]:
    """Return the (climb CAS m/s, climb Mach, descent Mach, descent CAS m/s) of a cost index."""
    share = speed_share(cost_index_kg_per_min)
    climb_cas, climb_mach, descent_mach, descent_cas = (
        low + (high - low) * share for low, high in speed_ranges(data))
    top = maximum_operating_mach - MMO_MARGIN
    return climb_cas, min(climb_mach, top), min(descent_mach, top), descent_cas
