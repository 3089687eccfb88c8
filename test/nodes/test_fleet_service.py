# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The fleet through a real ``planner_node`` process: ~/list_aircraft and PlanRoute by type.

The listing is checked against OpenAP's own data (openap.prop) and the planner's config; a
plan by an OpenAP id through the service equals physics.plan of the same request.
"""

import time

from cruise_planner import fleet
from cruise_planner.config import load_planner_defaults
from cruise_planner.interface import LIST_AIRCRAFT_SERVICE_NAME
from cruise_planner.interface import PLAN_ROUTE_SERVICE_NAME
from cruise_planner.interface import service_qos
from cruise_planner.physics import plan
from cruise_planner.physics import PlannerSettings
from cruise_planner.physics import RouteRequest
from cruise_planner_msgs.srv import ListAircraft
from cruise_planner_msgs.srv import PlanRoute
import numpy as np
import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor

pytestmark = pytest.mark.timeout(120)

openap = pytest.importorskip('openap')

LONDON_HEATHROW, NEW_YORK_JFK = (51.4700, -0.4543), (40.6413, -73.7781)
CODES = PlanRoute.Response


class Clients:
    """A client node with a ListAircraft and a PlanRoute client, spun while waiting."""

    def __init__(self, context):
        """Create the node, its clients and an executor on ``context``."""
        self.node = rclpy.create_node('fleet_test_client', context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.list_aircraft = self.node.create_client(
            ListAircraft, LIST_AIRCRAFT_SERVICE_NAME, qos_profile=service_qos())
        self.plan_route = self.node.create_client(
            PlanRoute, PLAN_ROUTE_SERVICE_NAME, qos_profile=service_qos())

    def call(self, client, request, timeout_s=60.0, attempt_s=3.0):
        """
        Call a service; retry a request that gets no answer within attempt_s.

        A response sent before Fast DDS has matched the client's response reader is dropped
        (ros2/rmw_fastrtps#390), so the first request after discovery is repeated if needed;
        both requests here are harmless to repeat.
        """
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            future = client.call_async(request)
            self.executor.spin_until_future_complete(future, timeout_sec=attempt_s)
            if future.done():
                return future.result()
            client.remove_pending_request(future)
        raise AssertionError(f'no answer from {client.srv_name} within {timeout_s} s')

    def close(self):
        """Destroy the node."""
        self.executor.shutdown(timeout_sec=2.0)
        self.node.destroy_node()


@pytest.fixture(scope='module')
def clients(start_planner, ros_context):
    process = start_planner()
    clients = Clients(ros_context)
    deadline = time.monotonic() + 60.0
    while not (clients.list_aircraft.service_is_ready() and clients.plan_route.service_is_ready()):
        assert process.poll() is None, f'planner exited: {process.output()}'
        assert time.monotonic() < deadline, 'planner services not available in time'
        clients.executor.spin_once(timeout_sec=0.05)
    yield clients
    clients.close()


def test_list_aircraft_gives_every_type_with_openaps_data(clients):
    response = clients.call(clients.list_aircraft, ListAircraft.Request())
    ids = [entry.id for entry in response.aircraft]
    assert ids[0] == 'b747' and response.default_aircraft == 'b747'
    assert {'a320', 'b744', 'a359', 'b77w', 'a388'} <= set(ids)
    assert ids == list(fleet.fleet().ids) and len(ids) == len(set(ids)) == 27
    for entry in response.aircraft:
        if entry.source == 'seed':
            assert (entry.maximum_takeoff_mass_kg, entry.reference_mass_kg) == (
                396893.0, 283175.7)
            assert list(entry.unavailable_series) == []
            continue
        assert entry.source == 'openap'
        data = openap.prop.aircraft(entry.id)
        assert (entry.maximum_takeoff_mass_kg, entry.operating_empty_mass_kg,
                entry.maximum_operating_mach, entry.ceiling_m, entry.engine_count,
                entry.engine) == (
            data['mtow'], data['oew'], data['mmo'], data['ceiling'], data['engine']['number'],
            data['engine']['default'])
        assert entry.operating_empty_mass_kg < entry.reference_mass_kg < (
            entry.maximum_takeoff_mass_kg)
        assert list(entry.unavailable_series) == ['elevator_rad']
        assert any('NaN' in note for note in entry.notes)


def transatlantic(aircraft_id, mach):
    request = PlanRoute.Request(route_id='lhr-jfk', aircraft=aircraft_id, mach=mach,
                                earth_models=['flat', 'rotating_sphere'])
    (request.origin.latitude, request.origin.longitude) = LONDON_HEATHROW
    (request.destination.latitude, request.destination.longitude) = NEW_YORK_JFK
    return request


@pytest.mark.parametrize('aircraft_id', ['B744', 'a359'])
def test_an_openap_type_plans_through_the_service_as_in_the_physics(clients, aircraft_id):
    response = clients.call(clients.plan_route, transatlantic(aircraft_id, 0.85))
    assert response.success, response.message
    assert 'elevator_rad' in response.message and 'NaN' in response.message
    aircraft = fleet.aircraft_named(aircraft_id)
    expected = plan(RouteRequest(*LONDON_HEATHROW, *NEW_YORK_JFK,
                                 aircraft.typical_cruise_altitude_m, 0.85,
                                 aircraft.reference_mass_kg, aircraft.name,
                                 ('flat', 'rotating_sphere'), 30.0, 'rk4', route_id='lhr-jfk'),
                    aircraft, PlannerSettings.from_parameters(load_planner_defaults()))
    for summary, trajectory, model in zip(response.summaries, response.trajectories,
                                          expected.models):
        assert summary.aircraft == aircraft.name
        assert (summary.flight_time_s, summary.fuel_burned_kg, summary.initial_mass_kg) == (
            model.summary.flight_time_s, model.summary.fuel_burned_kg,
            aircraft.reference_mass_kg)
        assert np.isnan(np.frombuffer(trajectory.elevator_rad, dtype=np.float64)).all()
        assert np.isfinite(np.frombuffer(trajectory.angle_of_attack_rad, dtype=np.float64)).all()
    assert response.summaries[1].arrival_miss_m < 1.0


def test_unknown_type_is_invalid_and_names_the_known_ids(clients):
    response = clients.call(clients.plan_route, transatlantic('a380', 0.85))
    assert not response.success and response.error_code == CODES.INVALID_REQUEST
    assert response.message.startswith("aircraft: unknown aircraft 'a380'; known: b747, a20n")
    assert 'a388' in response.message and 'b744' in response.message


def test_above_the_types_maximum_operating_mach_is_infeasible(clients):
    response = clients.call(clients.plan_route, transatlantic('a320', 0.83))
    assert not response.success and response.error_code == CODES.INFEASIBLE
    assert response.message.startswith('mach: 0.83 is above the maximum operating Mach of a320')
    response = clients.call(clients.plan_route, transatlantic('b747', 0.0))   # still serving
    assert response.success and response.message == ''
