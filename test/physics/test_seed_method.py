# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The seed's own method (bench/seed_method.py) flies the seed's case as the planner does.

``seed_method`` is a second, independent implementation of the equations: scalar Python, the
seed's fixed RK4 step of 1 s, its own ISA, gravity and guidance written out, sharing only the
kernel's packed parameters and initial state. It is benchmark 3's baseline and benchmark 4's
reference; this test keeps both honest (a layout change once broke it unnoticed) and checks
the planner's 30 s RK4 against it.
"""

from pathlib import Path

from cruise_planner.physics import plan
from cruise_planner.testing.modules import import_beside
import pytest

BENCH_DIR = Path(__file__).resolve().parents[2] / 'bench'


@pytest.mark.parametrize('model', ['flat', 'rotating_sphere'])
def test_the_seed_method_and_the_planner_fly_the_same_flight(b747, settings, zagreb_london,
                                                             model):
    seed_method = import_beside(BENCH_DIR / 'benchlib.py', 'seed_method')
    seed = seed_method.seed_flight(zagreb_london, b747, model, settings)
    summary = plan(zagreb_london, b747, settings).model(model).summary
    assert seed['steps'] > 5000                  # 1 s steps over 84 minutes
    assert seed['flight_time_s'] == pytest.approx(summary.flight_time_s, abs=1e-3)
    assert seed['fuel_burned_kg'] == pytest.approx(summary.fuel_burned_kg, abs=0.01)
    assert seed['arrival_latitude_deg'] == pytest.approx(summary.arrival_latitude_deg, abs=1e-6)
    assert seed['arrival_longitude_deg'] == pytest.approx(summary.arrival_longitude_deg,
                                                          abs=1e-6)
    assert seed['arrival_altitude_m'] == pytest.approx(summary.arrival_altitude_m, abs=0.01)
