# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
``cruise-planner plan --levels auto`` (and its options) from the command line, and over ROS.

- the JSON has ``vertical_plan`` and ``fixed_level_plan``; its levels are the nav log's, its
  steps are where the flown legs change level, the text nav log shows each leg's FL;
- bad values exit 2 with one line naming the field;
- a PlanRoute request's fields become the resolver's inputs (negative interval: not given).
"""

import json
import os
import subprocess
import sys

from cruise_planner.conversion.messages import to_inputs
from cruise_planner_msgs.srv import PlanRoute
import pytest

FOOT = 0.3048
ISA_RADIUS_M = 6356766.0
ROUTE = ('--origin', 'KJFK', '--destination', 'EGLL', '--aircraft', 'b744', '--mass-kg',
         '330000', '--mach', '0.84', '--models', 'rotating_sphere', '--sample-interval-s', '60')


def run_cli(*arguments):
    done = subprocess.run([sys.executable, '-m', 'cruise_planner.cli', *arguments],
                          capture_output=True, text=True, timeout=300, env=dict(os.environ))
    return done.returncode, done.stdout, done.stderr


def level_of(altitude_m):
    h = ISA_RADIUS_M * altitude_m / (ISA_RADIUS_M + altitude_m)
    return int(round(h / FOOT / 1000.0)) * 10


def test_levels_auto_json_and_nav_log():
    code, out, err = run_cli('plan', *ROUTE, '--levels', 'auto', '--json')
    assert code == 0, err
    data = json.loads(out)
    vertical, fixed = data['vertical_plan'], data['fixed_level_plan']
    legs = data['models']['rotating_sphere']['nav_log']
    flown = [level_of(leg['altitude_m']) for leg in legs]
    assert [level['flight_level'] for level in vertical['levels']] == flown
    assert [(step['from_fl'], step['to_fl']) for step in vertical['steps']] == list(
        zip(flown[:-1], flown[1:]))
    summary = data['models']['rotating_sphere']['summary']
    assert vertical['fuel_kg'] == pytest.approx(summary['fuel_burned_kg'], rel=1e-12)
    assert fixed['fuel_kg'] > vertical['fuel_kg']
    code, out, err = run_cli('plan', *ROUTE, '--levels', 'auto')
    assert code == 0, err
    for level in flown:
        assert f'FL{level:03d}' in out


@pytest.mark.parametrize('arguments, field', [
    (('--levels', 'sometimes'), '--levels'),
    (('--level-rule', 'quadrantal'), '--level-rule'),
    (('--levels', 'auto', '--min-step-interval-min', '-5'), 'min_step_interval_min')])
def test_bad_values_exit_2_with_one_line(arguments, field):
    code, out, err = run_cli('plan', *ROUTE, *arguments)
    assert code == 2
    assert out == ''
    assert field in err.strip().splitlines()[-1]


def test_ros_request_fields_become_inputs():
    request = PlanRoute.Request(cruise_levels='auto', level_rule='none',
                                min_step_interval_min=45.0)
    inputs = to_inputs(request)
    assert (inputs.cruise_levels, inputs.level_rule, inputs.min_step_interval_min) == (
        'auto', 'none', 45.0)
    default = to_inputs(PlanRoute.Request())
    assert (default.cruise_levels, default.level_rule, default.min_step_interval_min) == (
        None, None, None)
