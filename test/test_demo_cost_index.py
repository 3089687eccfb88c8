# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The demo's cost-index comparison (``demo.cost_index``): each plan is cheapest at its own CI.

Each row's cost fuel + CI x time is evaluated at every cost index of the comparison: the plan
flown at a CI must cost the least at that CI (ECON does what it is for), higher CI flies
faster and burns more, and the climb speed rises with CI.
"""

from cruise_planner.demo import cost_index
from cruise_planner.demo.progress import Progress
import pytest


@pytest.fixture(scope='module')
def rows():
    """Fly the comparison (three complete flights, in process): its rows."""
    pytest.importorskip('openap')
    return cost_index.fly_and_compare(Progress())


def test_each_cost_index_flies_the_cheapest_plan_at_its_own_index(rows):
    for own in rows:
        key = f'{own["cost_index_kg_per_min"]:g}'
        assert own['cost_at_kg'][key] == min(row['cost_at_kg'][key] for row in rows)
        assert own['cost_at_kg'][key] == pytest.approx(own['cost_kg'])


def test_higher_cost_index_is_faster_burns_more_and_climbs_faster(rows):
    for slow, fast in zip(rows, rows[1:]):
        assert fast['time_s'] < slow['time_s']
        assert fast['fuel_kg'] > slow['fuel_kg']
        assert fast['cruise_mach_mean'] > slow['cruise_mach_mean']
        assert fast['climb_cas_mps'] > slow['climb_cas_mps']
