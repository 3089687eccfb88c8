# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The viewer's map layers built in bulk decode as the messages they stand for.

The fixes (one numpy pass for a plan) are decoded by rosbags' CDR deserializer with Jazzy's
own NavSatFix definition, not by the project's code; the map message is parsed as JSON (the
track's coordinates exactly the series'); a serialized Trajectory/NavLog's ``earth_model``,
read in place, is rclpy's serialization of the message's field.
"""

import json

from cruise_planner.conversion import map_layers
from cruise_planner_msgs.msg import NavLog, Trajectory
import numpy as np
import pytest
from rclpy.serialization import serialize_message
from rosbags.typesys import get_typestore, Stores
from std_msgs.msg import Header

NAV_SAT_FIX = 'sensor_msgs/msg/NavSatFix'


class _Track:
    def __init__(self, count, seed):
        rng = np.random.default_rng(seed)
        self.time_s = np.cumsum(rng.uniform(1.0, 60.0, count))
        self.latitude_deg = rng.uniform(-89.0, 89.0, count)
        self.longitude_deg = rng.uniform(-179.0, 179.0, count)
        self.altitude_m = rng.uniform(-50.0, 13000.0, count)


@pytest.mark.parametrize('frame_id', ['', 'a', 'ab', 'abc', 'route_enu', 'zone_ü'])
def test_bulk_fixes_decode_with_the_ros_definition(frame_id):
    store = get_typestore(Stores.ROS2_JAZZY)
    track = _Track(203, len(frame_id))
    departure_ns = 1_766_000_000_123_456_789
    fixes = map_layers.track_fixes(track, departure_ns, frame_id, max_fixes=100)
    assert len(fixes) == 100
    keep = np.unique(np.linspace(0, 202, 100).round().astype(int))
    for (time_ns, data), index in zip(fixes, keep):
        fix = store.deserialize_cdr(data, NAV_SAT_FIX)
        expected_ns = departure_ns + round(track.time_s[index] * 1e9)
        assert time_ns == expected_ns
        assert fix.header.stamp.sec * 1_000_000_000 + fix.header.stamp.nanosec == expected_ns
        assert fix.header.frame_id == frame_id
        assert (fix.latitude, fix.longitude, fix.altitude) == (
            track.latitude_deg[index], track.longitude_deg[index], track.altitude_m[index])
        assert fix.status.status == 0 and fix.status.service == 1      # a GPS fix
        assert fix.position_covariance_type == 0 and not fix.position_covariance.any()


def test_map_message_is_geojson_of_the_track_and_points():
    track = _Track(57, 3)
    # Zagreb-London-like longitudes (the antimeridian cut is track_geometry's own test).
    track.longitude_deg = np.linspace(16.07, -0.46, 57) + track.latitude_deg * 1e-3
    points = [('LDZA', 45.74, 16.07), ('LOWW', 48.11, 16.57), ('EGLL', 51.47, -0.46)]
    text = map_layers.track_feature_json(track, 'r1', 'rotating_sphere')
    for shown in ([], points):
        message = json.loads(map_layers.map_message(text, shown))
        collection = json.loads(message['geojson'])
        assert collection['type'] == 'FeatureCollection'
        line, *marks = collection['features']
        coordinates = np.array(line['geometry']['coordinates'])
        assert line['geometry']['type'] == 'LineString'
        assert np.array_equal(coordinates, np.column_stack([track.longitude_deg,
                                                            track.latitude_deg]))
        assert [(mark['properties']['name'], *mark['geometry']['coordinates'][::-1])
                for mark in marks] == shown


@pytest.mark.parametrize('message_class', [Trajectory, NavLog])
@pytest.mark.parametrize('frame_id', ['', 'abc', 'route_enu'])
@pytest.mark.parametrize('route_id', ['', 'x', 'zagreb_london'])
def test_earth_model_read_in_place(message_class, frame_id, route_id):
    for model in ('flat', 'sphere', 'rotating_sphere', 'rotating_ellipsoid'):
        message = message_class(header=Header(frame_id=frame_id), route_id=route_id,
                                earth_model=model)
        assert map_layers.cdr_earth_model(serialize_message(message)) == model
