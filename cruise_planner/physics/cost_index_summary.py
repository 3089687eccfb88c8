# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
What a plan flown with a cost index reports per model: the ECON Mach flown and the cost.

The cost is the trip's fuel + CI x its time (kg: the cost index in kg/min turns a minute into
kilograms of fuel); the cruise Mach is the trajectory's Mach over the cruise (a complete
flight's samples from its top of climb to its top of descent, a cruise profile's all).
"""

from dataclasses import asdict
from dataclasses import dataclass
from typing import Any, Dict

from cruise_planner.physics.results import ModelResult
import numpy as np


@dataclass(frozen=True)
class CostIndexSummary:
    """One model's ECON figures: the cost index, the cruise Mach flown, fuel, time and cost."""

    cost_index_kg_per_min: float
    cruise_mach_mean: float
    cruise_mach_min: float
    cruise_mach_max: float
    fuel_kg: float
    time_s: float
    cost_kg: float

    def as_dict(self) -> Dict[str, Any]:
        """Return a JSON-ready mapping."""
        return asdict(self)


def flight_cost_kg(fuel_kg: float, time_s: float, cost_index_kg_per_min: float) -> float:
    """Return the cost fuel + CI x time (kg) of a flight at a cost index in kg/min."""
    return fuel_kg + cost_index_kg_per_min * time_s / 60.0


def cost_index_summary(result: ModelResult, cost_index_kg_per_min: float) -> CostIndexSummary:
    """Return a model's CostIndexSummary (see the module docstring for what counts)."""
    trajectory, summary = result.trajectory, result.summary
    mach = np.asarray(trajectory.mach)
    if result.profile is not None:
        time_s = np.asarray(trajectory.time_s)
        cruise = ((time_s >= result.profile.top_of_climb.time_s)
                  & (time_s <= result.profile.top_of_descent.time_s))
        if cruise.any():
            mach = mach[cruise]
    return CostIndexSummary(
        cost_index_kg_per_min=float(cost_index_kg_per_min),
        cruise_mach_mean=float(np.mean(mach)), cruise_mach_min=float(np.min(mach)),
        cruise_mach_max=float(np.max(mach)), fuel_kg=float(summary.fuel_burned_kg),
        time_s=float(summary.flight_time_s),
        cost_kg=flight_cost_kg(summary.fuel_burned_kg, summary.flight_time_s,
                               cost_index_kg_per_min))


def format_cost_index(result: ModelResult, cost_index_kg_per_min: float) -> str:
    """Return one text line of a model's ECON figures (the CLI's table)."""
    s = cost_index_summary(result, cost_index_kg_per_min)
    return (f'{result.earth_model}: cost index {s.cost_index_kg_per_min:g} kg/min: ECON Mach '
            f'{s.cruise_mach_mean:.3f} ({s.cruise_mach_min:.3f}-{s.cruise_mach_max:.3f}), '
            f'fuel {s.fuel_kg:.1f} kg + CI x {s.time_s / 60:.2f} min = cost {s.cost_kg:.1f} kg')
