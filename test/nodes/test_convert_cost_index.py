# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The cost index from a ROS request or a batch row to the RouteRequest, and its check.

ROS ``cost_index`` (kg/min): negative (the message default) is not given, 0 is a value (CI 0,
maximum range); the batch column ``cost_index`` likewise (an empty cell: not given). A NaN or
a value outside 0-999 is INVALID_REQUEST naming ``cost_index``.
"""

import math

from cruise_planner.batch.flights import request_of_row
from cruise_planner.conversion import messages as convert
from cruise_planner.fleet import load_aircraft
from cruise_planner.physics import InvalidRequest
from cruise_planner.physics.request import validate_request
from cruise_planner.resolver import RequestDefaults, resolve_inputs
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.srv import PlanRoute
import pytest

DEFAULTS = RequestDefaults(
    aircraft='b747', cruise_altitude_m=11000.0, mach=0.9, earth_models=('sphere',),
    integrator='rk4', sample_interval_s=30.0, route_id='zl', origin_deg=(45.0, 15.0),
    destination_deg=(51.0, 0.0))


def resolved(inputs):
    """Return the RouteRequest of RequestInputs with the defaults above."""
    b747 = load_aircraft('b747')
    return resolve_inputs(inputs, DEFAULTS, lambda name: b747).request


@pytest.mark.parametrize('cls', [PlanRoute.Request, PlanRouteAction.Goal])
def test_the_message_default_is_no_cost_index_and_zero_is_one(cls):
    assert cls().cost_index < 0.0
    assert resolved(convert.to_inputs(cls())).cost_index_kg_per_min is None
    assert resolved(convert.to_inputs(cls(cost_index=0.0))).cost_index_kg_per_min == 0.0
    assert resolved(convert.to_inputs(cls(cost_index=35.5))).cost_index_kg_per_min == 35.5


@pytest.mark.parametrize('value', [math.nan, 999.5, 1e9])
def test_a_bad_cost_index_is_named(value):
    request = resolved(convert.to_inputs(PlanRoute.Request(cost_index=value)))
    with pytest.raises(InvalidRequest) as error:
        validate_request(request, load_aircraft('b747'), 100000)
    assert error.value.field == 'cost_index'
    assert '[0, 999] kg/min' in str(error.value)


def test_the_batch_column_gives_the_cost_index():
    row = {'flight_id': 'f1', 'origin': 'LDZA', 'destination': 'EGLL'}
    assert request_of_row(row).cost_index_kg_per_min is None
    assert request_of_row(dict(row, cost_index='')).cost_index_kg_per_min is None
    assert request_of_row(dict(row, cost_index='80')).cost_index_kg_per_min == 80.0
