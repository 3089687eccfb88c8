# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""The generated cruise_planner_msgs Python types: fields (the contract), constants, CDR."""

import array

from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.msg import AircraftType
from cruise_planner_msgs.msg import FlightProfile
from cruise_planner_msgs.msg import FuelPlan
from cruise_planner_msgs.msg import GeoPoint
from cruise_planner_msgs.msg import HeadingProfile
from cruise_planner_msgs.msg import ModelComparison
from cruise_planner_msgs.msg import NavLog
from cruise_planner_msgs.msg import NavLogLeg
from cruise_planner_msgs.msg import OptimizedRoute
from cruise_planner_msgs.msg import ProfilePoint
from cruise_planner_msgs.msg import RouteSummary
from cruise_planner_msgs.msg import Trajectory
from cruise_planner_msgs.msg import Waypoint
from cruise_planner_msgs.msg import WeatherInfo
from cruise_planner_msgs.msg import WeightLimit
from cruise_planner_msgs.srv import ListAircraft
from cruise_planner_msgs.srv import ListWeather
from cruise_planner_msgs.srv import PlanRoute
import numpy as np
import pytest
from rclpy.serialization import deserialize_message
from rclpy.serialization import serialize_message

HEADER_FIELDS = {'header': 'std_msgs/Header', 'route_id': 'string', 'earth_model': 'string'}

TRAJECTORY_ARRAYS = [
    'time_s', 'latitude_deg', 'longitude_deg', 'altitude_m', 'east_m', 'north_m',
    'airspeed_mps', 'ground_speed_mps', 'mach', 'flight_path_angle_rad', 'course_rad',
    'heading_rad', 'bank_angle_rad', 'angle_of_attack_rad', 'elevator_rad', 'lift_coefficient',
    'drag_coefficient', 'thrust_n', 'thrust_available_n', 'fuel_flow_kgps', 'mass_kg',
    'distance_m', 'cross_track_m', 'distance_to_go_m', 'wind_east_mps', 'wind_north_mps',
    'temperature_k', 'true_airspeed_mps',
]
HEADING_ARRAYS = [
    'time_s', 'distance_m', 'flight_path_angle_rad', 'course_rad', 'heading_rad',
    'bank_angle_rad',
]
ROUTE_SUMMARY = {
    **HEADER_FIELDS,
    'aircraft': 'string',
    'cruise_altitude_m': 'double', 'mach': 'double', 'initial_mass_kg': 'double',
    'flight_time_s': 'double', 'fuel_burned_kg': 'double', 'ground_distance_m': 'double',
    'great_circle_distance_m': 'double', 'geodesic_distance_m': 'double',
    'arrival': 'cruise_planner_msgs/GeoPoint', 'arrival_miss_m': 'double',
    'max_abs_cross_track_m': 'double', 'mean_bank_angle_rad': 'double',
    'max_abs_bank_angle_rad': 'double', 'mean_lift_coefficient': 'double',
    'mean_drag_coefficient': 'double', 'mean_airspeed_mps': 'double',
    'mean_ground_speed_mps': 'double', 'mean_true_airspeed_mps': 'double',
    'mean_wind_component_mps': 'double', 'max_thrust_fraction': 'double',
    'integrator': 'string', 'step_count': 'uint32', 'compute_time_s': 'double',
    'planning_time': 'builtin_interfaces/Duration',
    'flight_profile': 'string', 'fuel_plan': 'cruise_planner_msgs/FuelPlan',
    'profile': 'cruise_planner_msgs/FlightProfile',
}
PROFILE_POINT = {'distance_m': 'double', 'time_s': 'double', 'altitude_m': 'double',
                 'fuel_kg': 'double'}
WEIGHT_LIMIT = {'name': 'string', 'value_kg': 'double', 'limit_kg': 'double',
                'margin_kg': 'double'}
FUEL_PLAN = {
    'valid': 'boolean', 'taxi_kg': 'double', 'trip_kg': 'double', 'contingency_kg': 'double',
    'alternate_kg': 'double', 'final_reserve_kg': 'double', 'extra_kg': 'double',
    'block_kg': 'double', 'zero_fuel_mass_kg': 'double', 'takeoff_mass_kg': 'double',
    'landing_mass_kg': 'double', 'limits': 'sequence<cruise_planner_msgs/WeightLimit>',
    'iterations': 'uint32', 'contingency_rule': 'string', 'alternate_name': 'string',
    'alternate_distance_m': 'double', 'alternate_level_m': 'double',
    'holding_mass_kg': 'double', 'takeoff_allowance_kg': 'double',
    'approach_allowance_kg': 'double',
}
FLIGHT_PROFILE = {
    'valid': 'boolean', 'top_of_climb': 'cruise_planner_msgs/ProfilePoint',
    'top_of_descent': 'cruise_planner_msgs/ProfilePoint', 'climb_fuel_kg': 'double',
    'cruise_fuel_kg': 'double', 'descent_fuel_kg': 'double', 'holding_speed_mps': 'double',
    'climb_cas_mps': 'double', 'climb_mach': 'double', 'descent_mach': 'double',
    'descent_cas_mps': 'double', 'speed_source': 'string', 'final_altitude_m': 'double',
    'final_altitude_error_m': 'double', 'descent_end_miss_m': 'double', 'shots': 'uint32',
    'level_reached': 'boolean',
}
MODEL_COMPARISON = {
    'reference_model': 'string', 'other_model': 'string',
    'flight_time_difference_s': 'double', 'fuel_difference_kg': 'double',
    'arrival_separation_m': 'double', 'max_track_separation_m': 'double',
    'max_bank_difference_rad': 'double',
}
PLAN_REQUEST = {
    'route_id': 'string',
    'origin': 'cruise_planner_msgs/GeoPoint', 'destination': 'cruise_planner_msgs/GeoPoint',
    'cruise_altitude_m': 'double', 'mach': 'double', 'mass_kg': 'double',
    'aircraft': 'string', 'earth_models': 'sequence<string>',
    'wind_mps': 'geometry_msgs/Vector3', 'sample_interval_s': 'double', 'integrator': 'string',
    'weather_id': 'string', 'departure_time': 'builtin_interfaces/Time',
    'isa_deviation_k': 'double',
    'origin_id': 'string', 'destination_id': 'string',
    'waypoints': 'sequence<cruise_planner_msgs/Waypoint>',
    'route_objective': 'string', 'route_string': 'string',
    'flight_profile': 'string', 'payload_kg': 'double', 'zero_fuel_mass_kg': 'double',
    'extra_fuel_kg': 'double', 'alternate_id': 'string', 'climb_cas_kt': 'double',
    'climb_mach': 'double', 'descent_mach': 'double', 'descent_cas_kt': 'double',
    'taxi_out_min': 'double', 'contingency_percent': 'double', 'cost_index': 'double',
    'cruise_levels': 'string', 'level_rule': 'string', 'min_step_interval_min': 'double',
}
PLAN_RESPONSE = {
    'success': 'boolean', 'error_code': 'uint8', 'message': 'string',
    'trajectories': 'sequence<cruise_planner_msgs/Trajectory>',
    'summaries': 'sequence<cruise_planner_msgs/RouteSummary>',
    'comparisons': 'sequence<cruise_planner_msgs/ModelComparison>',
    'planning_time': 'builtin_interfaces/Duration',
    'nav_logs': 'sequence<cruise_planner_msgs/NavLog>',
    'optimized': 'cruise_planner_msgs/OptimizedRoute',
    'error_field': 'string', 'route_string': 'string',
}
WAYPOINT = {'id': 'string', 'position': 'cruise_planner_msgs/GeoPoint', 'altitude_m': 'double',
            'mach': 'double'}
NAV_LOG_LEG = {
    'from_id': 'string', 'to_id': 'string', 'from_position': 'cruise_planner_msgs/GeoPoint',
    'to_position': 'cruise_planner_msgs/GeoPoint', 'airway': 'string', 'distance_m': 'double',
    'initial_course_rad': 'double', 'altitude_m': 'double', 'mach': 'double',
    'time_s': 'double', 'elapsed_s': 'double', 'fuel_kg': 'double', 'fuel_total_kg': 'double',
    'mass_end_kg': 'double', 'mean_ground_speed_mps': 'double',
    'mean_wind_component_mps': 'double', 'passed_within_m': 'double',
}
NAV_LOG = {**HEADER_FIELDS, 'legs': 'sequence<cruise_planner_msgs/NavLogLeg>'}
OPTIMIZED_ROUTE = {
    'route_objective': 'string', 'earth_model': 'string',
    'waypoints': 'sequence<cruise_planner_msgs/Waypoint>', 'great_circle_time_s': 'double',
    'great_circle_fuel_kg': 'double', 'saving_s': 'double', 'saving_kg': 'double',
}
PLAN_FEEDBACK = {
    'stage': 'string', 'earth_model': 'string', 'fraction_complete': 'double',
    'sim_time_s': 'double',
    'distance_to_go_m': 'double',
}
AIRCRAFT_TYPE = {
    'id': 'string', 'title': 'string', 'source': 'string',
    'maximum_takeoff_mass_kg': 'double', 'operating_empty_mass_kg': 'double',
    'reference_mass_kg': 'double', 'maximum_operating_mach': 'double', 'ceiling_m': 'double',
    'reference_area_m2': 'double', 'engine_count': 'uint8', 'engine': 'string',
    'engine_options': 'sequence<string>', 'typical_cruise_altitude_m': 'double',
    'typical_cruise_mach': 'double', 'unavailable_series': 'sequence<string>',
    'notes': 'sequence<string>',
}
LIST_AIRCRAFT_RESPONSE = {
    'aircraft': 'sequence<cruise_planner_msgs/AircraftType>', 'default_aircraft': 'string',
}
WEATHER_INFO = {
    'weather_id': 'string', 'file_format': 'string', 'size_bytes': 'uint64',
    'readable': 'boolean', 'problem': 'string', 'south_latitude_deg': 'double',
    'north_latitude_deg': 'double', 'west_longitude_deg': 'double',
    'east_longitude_deg': 'double', 'global_longitude': 'boolean',
    'pressure_levels_pa': 'sequence<double>', 'times': 'sequence<builtin_interfaces/Time>',
    'has_temperature': 'boolean',
}
LIST_WEATHER_RESPONSE = {
    'success': 'boolean', 'message': 'string',
    'fields': 'sequence<cruise_planner_msgs/WeatherInfo>',
}
ERROR_CODES = {'NONE': 0, 'INVALID_REQUEST': 1, 'INFEASIBLE': 2, 'BUSY': 3, 'CANCELED': 4,
               'INTERNAL': 5, 'INACTIVE': 6}


def fields(msg_type):
    """Return a message type's field names and types, in declaration order."""
    return list(msg_type.get_fields_and_field_types().items())


@pytest.mark.parametrize('msg_type, expected', [
    (GeoPoint, {'latitude': 'double', 'longitude': 'double', 'altitude': 'double'}),
    (Trajectory, {**HEADER_FIELDS, **dict.fromkeys(TRAJECTORY_ARRAYS, 'sequence<double>')}),
    (HeadingProfile, {**HEADER_FIELDS, **dict.fromkeys(HEADING_ARRAYS, 'sequence<double>')}),
    (RouteSummary, ROUTE_SUMMARY),
    (ModelComparison, MODEL_COMPARISON),
    (PlanRoute.Request, PLAN_REQUEST),
    (PlanRoute.Response, PLAN_RESPONSE),
    (PlanRouteAction.Feedback, PLAN_FEEDBACK),
    (AircraftType, AIRCRAFT_TYPE),
    (ListAircraft.Request, {}),
    (ListAircraft.Response, LIST_AIRCRAFT_RESPONSE),
    (WeatherInfo, WEATHER_INFO),
    (ListWeather.Request, {}),
    (ListWeather.Response, LIST_WEATHER_RESPONSE),
    (Waypoint, WAYPOINT),
    (NavLogLeg, NAV_LOG_LEG),
    (NavLog, NAV_LOG),
    (OptimizedRoute, OPTIMIZED_ROUTE),
    (ProfilePoint, PROFILE_POINT),
    (WeightLimit, WEIGHT_LIMIT),
    (FuelPlan, FUEL_PLAN),
    (FlightProfile, FLIGHT_PROFILE),
], ids=lambda v: getattr(v, '__qualname__', None))
def test_fields_are_the_contract(msg_type, expected):
    assert fields(msg_type) == list(expected.items())


def test_action_goal_has_the_fields_of_the_service_request():
    assert fields(PlanRouteAction.Goal) == fields(PlanRoute.Request)


def test_action_result_has_the_fields_of_the_service_response():
    assert fields(PlanRouteAction.Result) == fields(PlanRoute.Response)


@pytest.mark.parametrize('msg_type', [PlanRoute.Response, PlanRouteAction.Result],
                         ids=['srv_response', 'action_result'])
def test_error_code_constants(msg_type):
    assert {name: getattr(msg_type, name) for name in ERROR_CODES} == ERROR_CODES
    assert msg_type().error_code == msg_type.NONE


def test_defaults_are_zero_and_empty():
    request = PlanRoute.Request()
    assert (request.origin.latitude, request.origin.longitude) == (0.0, 0.0)
    assert request.mach == 0.0 and request.mass_kg == 0.0 and request.sample_interval_s == 0.0
    assert list(request.earth_models) == [] and request.aircraft == '' and request.integrator == ''
    assert request.weather_id == '' and request.isa_deviation_k == 0.0
    assert (request.departure_time.sec, request.departure_time.nanosec) == (0, 0)
    # The whole flight: a cruise; where 0 is a value, -1 (negative) is "not given".
    assert request.flight_profile == '' and request.alternate_id == ''
    assert (request.payload_kg, request.zero_fuel_mass_kg, request.taxi_out_min,
            request.contingency_percent) == (-1.0, -1.0, -1.0, -1.0)
    assert (request.extra_fuel_kg, request.climb_cas_kt, request.climb_mach,
            request.descent_mach, request.descent_cas_kt) == (0.0,) * 5
    assert PlanRouteAction.Goal().payload_kg == -1.0
    assert request.cost_index == -1.0 and PlanRouteAction.Goal().cost_index == -1.0
    summary = RouteSummary()
    assert not summary.fuel_plan.valid and not summary.profile.valid
    assert list(summary.fuel_plan.limits) == [] and summary.flight_profile == ''


def test_trajectory_with_10000_samples_round_trips_through_cdr():
    n = 10_000
    msg = Trajectory(route_id='LDZA-EGLL', earth_model='rotating_sphere')
    msg.header.frame_id = 'map'
    msg.header.stamp.sec = 1_700_000_000
    expected = {}
    for k, name in enumerate(TRAJECTORY_ARRAYS):
        values = np.linspace(-1.0, 1.0, n) * (k + 1) + np.pi * k
        expected[name] = values
        # float64[] fields are array.array('d'); numpy arrays are not accepted directly.
        setattr(msg, name, array.array('d', values.tobytes()))
    data = serialize_message(msg)
    assert len(data) > len(TRAJECTORY_ARRAYS) * n * 8
    back = deserialize_message(data, Trajectory)
    assert back == msg
    assert (back.route_id, back.earth_model) == ('LDZA-EGLL', 'rotating_sphere')
    assert back.header.frame_id == 'map' and back.header.stamp.sec == 1_700_000_000
    for name in TRAJECTORY_ARRAYS:
        np.testing.assert_array_equal(np.frombuffer(getattr(back, name), dtype=np.float64),
                                      expected[name], err_msg=name)


def test_service_response_round_trips_with_nested_messages():
    response = PlanRoute.Response(success=False, error_code=PlanRoute.Response.INFEASIBLE,
                                  message='mach: above the maximum')
    response.trajectories = [Trajectory(earth_model='flat', time_s=[0.0, 1.0])]
    response.summaries = [RouteSummary(earth_model='flat', step_count=7,
                                       arrival=GeoPoint(latitude=51.47, longitude=-0.45))]
    response.comparisons = [ModelComparison(reference_model='flat', other_model='sphere',
                                            max_bank_difference_rad=-0.01)]
    back = deserialize_message(serialize_message(response), PlanRoute.Response)
    assert back == response
    assert back.summaries[0].arrival.longitude == -0.45


def test_summary_with_a_fuel_plan_round_trips_through_cdr():
    summary = RouteSummary(earth_model='sphere', flight_profile='complete')
    summary.fuel_plan = FuelPlan(valid=True, trip_kg=5042.5, iterations=3, limits=[
        WeightLimit(name='mtow', value_kg=64551.2, limit_kg=78000.0, margin_kg=13448.8)])
    summary.profile = FlightProfile(valid=True, shots=2, top_of_climb=ProfilePoint(
        distance_m=314097.5, time_s=1557.2, altitude_m=10985.0, fuel_kg=1950.8))
    back = deserialize_message(serialize_message(summary), RouteSummary)
    assert back == summary
    assert back.fuel_plan.limits[0].margin_kg == 13448.8
    assert back.profile.top_of_climb.time_s == 1557.2
