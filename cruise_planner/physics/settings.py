# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The numerical and guidance settings of a plan (PlannerSettings), shared by every stage.

Its own module so that the packing, the replay, the batch and the orchestrator
(``physics.planner``) all take it without importing one another.
"""

from dataclasses import dataclass
from typing import Mapping


@dataclass(frozen=True)
class PlannerSettings:
    """
    Numerical and guidance settings of a plan.

    The first four are planner parameters (config/planner.yaml): build them with
    :meth:`from_parameters`. The rest are the guidance's design constants: among them the
    bank margin of the fly-by turns (they are laid out for the bank limit less it, so that
    the loops keep some bank to correct with) and the thrust a climb or a speed increase
    leaves in reserve for the loops' transients (``physics.guidance``).
    """

    max_samples: int
    rk4_max_step_s: float
    bank_limit_deg: float
    level_change_vertical_speed_mps: float
    adaptive_rtol: float = 1e-10
    # The dp54 integrator's tolerance, a multiple of its absolute tolerances per state
    # (physics.embedded_rk: which, and why they are enough).
    embedded_tolerance: float = 1.0
    turn_bank_margin_deg: float = 2.5
    thrust_reserve_fraction: float = 0.03
    # Soft on purpose: the feed-forward of the hold laws holds the references exactly, the
    # feedback only removes integration error; soft loops leave less of it for RK4 to chase
    # (Zagreb-London at 30 s steps: 11 mm from DOP853 at rtol 1e-12, bank within 2e-7 rad).
    tau_speed_s: float = 60.0
    tau_gamma_s: float = 30.0
    tau_altitude_s: float = 120.0
    tau_course_s: float = 60.0
    track_capture_length_m: float = 60000.0
    gamma_limit_deg: float = 3.0

    @classmethod
    def from_parameters(cls, parameters: Mapping) -> 'PlannerSettings':
        """Return the settings of planner parameters (a mapping of config/planner.yaml keys)."""
        return cls(max_samples=int(parameters['max_samples']),
                   rk4_max_step_s=float(parameters['rk4_max_step_s']),
                   bank_limit_deg=float(parameters['bank_limit_deg']),
                   level_change_vertical_speed_mps=float(
                       parameters['level_change_vertical_speed_mps']))
