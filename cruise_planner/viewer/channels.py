# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The Foxglove channels of the plans, one set for the live view and the replay MCAP.

:class:`PlanChannels` makes them in a ``foxglove.Context`` (whose sink is the WebSocket
server or an MCAP writer):

- a plan or map topic forwarded unchanged: named like the ROS topic
  (``/cruise_planner/trajectory``, ``/cruise_planner/path/<model>``,
  ``/cruise_planner/origin_fix``), message encoding ``cdr``, schema ``ros2msg`` (the message
  definition with its dependencies, as rosbag2 embeds it);
- per Earth model ``interface.map_channel(model)``: ``foxglove.GeoJSON`` in JSON encoding
  (Foxglove's own JSON schema), the track and the route's points;
- per Earth model ``interface.fix_channel(model)``: ``sensor_msgs/msg/NavSatFix`` (CDR), one
  fix per sample.

:class:`PlanLayers` turns the Trajectory and NavLog messages of a plan into the GeoJSON and
fix messages of their model (``conversion.map_layers``), for both.
"""

import json
from typing import Any, Dict, List, Tuple

from cruise_planner import interface
from cruise_planner.conversion import map_layers
import foxglove
import numpy as np
from rosbags.typesys.store import Typestore

#: Foxglove's JSON schema of foxglove.GeoJSON (github.com/foxglove/foxglove-sdk, schemas).
GEOJSON_JSON_SCHEMA = {
    'title': interface.GEOJSON_SCHEMA,
    'description': 'GeoJSON data for annotating maps',
    'type': 'object',
    'properties': {'geojson': {'type': 'string',
                               'description': 'GeoJSON data encoded as a UTF-8 string'}},
}

#: Messages for one channel: (log time [ns], bytes), oldest first.
Logged = List[Tuple[int, bytes]]


def ros2msg_schema(typestore: Typestore, msgtype: str) -> foxglove.Schema:
    """Return the ros2msg schema of a message type (its definition and dependencies)."""
    text, _ = typestore.generate_msgdef(msgtype, ros_version=2)
    return foxglove.Schema(name=msgtype, encoding='ros2msg', data=text.encode('utf-8'))


class PlanChannels:
    """The channels by name, made on first use (or all at once by :meth:`advertise`)."""

    def __init__(self, context: foxglove.Context, typestore: Typestore):
        """Make channels in context; ros2msg schemas from typestore (Jazzy + ours)."""
        self._context = context
        self._typestore = typestore
        self._channels: Dict[str, foxglove.Channel] = {}

    def _make(self, topic: str, schema: foxglove.Schema, encoding: str) -> foxglove.Channel:
        if topic not in self._channels:
            self._channels[topic] = foxglove.Channel(
                topic, schema=schema, message_encoding=encoding, context=self._context)
        return self._channels[topic]

    def forwarded(self, topic: str, msgtype: str) -> foxglove.Channel:
        """Return the channel of a ROS topic forwarded as it is (CDR)."""
        return self._make(topic, ros2msg_schema(self._typestore, msgtype), 'cdr')

    def map_of(self, earth_model: str) -> foxglove.Channel:
        """Return the foxglove.GeoJSON channel of an Earth model."""
        schema = foxglove.Schema(name=interface.GEOJSON_SCHEMA, encoding='jsonschema',
                                 data=json.dumps(GEOJSON_JSON_SCHEMA).encode('utf-8'))
        return self._make(interface.map_channel(earth_model), schema, 'json')

    def fix_of(self, earth_model: str) -> foxglove.Channel:
        """Return the NavSatFix channel of an Earth model's fixes along its track."""
        return self._make(interface.fix_channel(earth_model), ros2msg_schema(
            self._typestore, interface.NAV_SAT_FIX_MESSAGE_TYPE), 'cdr')

    def advertise(self, topic_types: Dict[str, str], earth_models: Any) -> None:
        """Make every channel now: the forwarded topics (name: type) and each model's two."""
        for topic, msgtype in topic_types.items():
            self.forwarded(topic, msgtype)
        for model in earth_models:
            self.map_of(model)
            self.fix_of(model)

    def get(self, topic: str) -> foxglove.Channel:
        """Return an existing channel by name (KeyError if none)."""
        return self._channels[topic]

    def topics(self) -> List[str]:
        """Return the names of the channels made so far."""
        return list(self._channels)

    def close(self) -> None:
        """Close every channel (unadvertised from the sink)."""
        for channel in self._channels.values():
            channel.close()


class PlanLayers:
    """Per Earth model, the newest plan's track and points; their GeoJSON and fixes."""

    def __init__(self, max_fixes: int = map_layers.MAX_FIXES):
        """Keep up to max_fixes fixes per model and plan."""
        self.max_fixes = int(max_fixes)
        # model -> (stamp ns, the track Feature's JSON text) / (stamp ns, points)
        self._tracks: Dict[str, Tuple[int, str]] = {}
        self._points: Dict[str, Tuple[int, list]] = {}

    def on_trajectory(self, message: Any) -> Dict[str, Logged]:
        """
        Take a Trajectory message; return {channel: its new messages} (map, fixes).

        Each list replaces what its channel showed of the model before (the newest plan).
        """
        stamp_ns = map_layers.stamp_ns(message.header)
        model = str(message.earth_model)
        series = _Series(message)
        self._tracks[model] = (stamp_ns, map_layers.track_feature_json(
            series, str(message.route_id), model))
        out = self._map(model)
        out[interface.fix_channel(model)] = map_layers.track_fixes(
            series, stamp_ns, str(message.header.frame_id), self.max_fixes)
        return out

    def on_nav_log(self, message: Any) -> Dict[str, Logged]:
        """Take a NavLog message; return the model's new map message if its track is known."""
        model = str(message.earth_model)
        self._points[model] = (map_layers.stamp_ns(message.header),
                               map_layers.nav_log_points(message))
        return self._map(model)

    def _map(self, model: str) -> Dict[str, Logged]:
        if model not in self._tracks:
            return {}
        stamp_ns, track_json = self._tracks[model]
        stamp_points, points = self._points.get(model, (None, []))
        message = map_layers.map_message(track_json, points if stamp_points == stamp_ns else [])
        return {interface.map_channel(model): [(stamp_ns, message)]}


class _Series:
    """The series of a Trajectory message a map needs, as float arrays."""

    def __init__(self, message: Any):
        self.time_s = np.asarray(message.time_s, dtype=float)
        self.latitude_deg = np.asarray(message.latitude_deg, dtype=float)
        self.longitude_deg = np.asarray(message.longitude_deg, dtype=float)
        self.altitude_m = np.asarray(message.altitude_m, dtype=float)
