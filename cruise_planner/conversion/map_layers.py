# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
What a map panel draws of a plan: fixes along the track (NavSatFix CDR) and its GeoJSON.

For Foxglove's Map panel (viewer_node and the replay MCAP, docs/foxglove.md), with no ROS
import (the replay is written without rclpy):

- :func:`nav_sat_fix_cdr`: a ``sensor_msgs/msg/NavSatFix`` serialized as CDR (little endian),
  ``status`` a real fix (``STATUS_FIX``, service GPS): Jazzy's default status is
  ``STATUS_UNKNOWN`` (-2), which map panels draw as no fix. The position covariance is
  unknown (type 0);
- :func:`track_fixes`: one such fix per sample of a trajectory (thinned to ``max_fixes``,
  both ends kept), stamped at the plan's stamp plus the sample's flight time, so that a
  timeline plays the flight. ``altitude`` is the sample's ``altitude_m`` (geodetic height
  above WGS-84 for rotating_ellipsoid; above the model's surface for the others);
- :func:`map_geojson`: a FeatureCollection of the track (a LineString of every kept sample,
  coordinates exactly the trajectory's, cut at the antimeridian) and the route's points from
  the nav log, styled for Foxglove; :func:`geojson_message` wraps it as a foxglove.GeoJSON
  message (JSON encoding: ``{"geojson": "<text>"}``).

A trajectory or nav log here is anything with the message's field names (an rclpy message, a
rosbags-decoded one, a physics Trajectory for the series).
"""

import json
import struct
from typing import Any, List, Optional, Sequence, Tuple

from cruise_planner.conversion.track_geometry import MODEL_COLORS, thinned_indices
from cruise_planner.conversion.track_geometry import track_geometry
import numpy as np

#: sensor_msgs/NavSatStatus values (Jazzy): a fix, from GPS.
STATUS_FIX = 0
SERVICE_GPS = 1
#: sensor_msgs/NavSatFix COVARIANCE_TYPE_UNKNOWN.
COVARIANCE_TYPE_UNKNOWN = 0
#: Fixes per model and plan when not told otherwise (a Map panel needs no more).
MAX_FIXES = 500
#: Most positions of a track's LineString.
MAX_TRACK_POINTS = 5000
_POINT_COLOR = '#000000'
_CDR_LITTLE_ENDIAN = b'\0\x01\0\0'

#: A fix to log: (timestamp [ns since the epoch], serialized NavSatFix).
Fix = Tuple[int, bytes]


def stamp_ns(header: Any) -> int:
    """Return a std_msgs/Header's stamp in ns since the epoch."""
    return int(header.stamp.sec) * 1_000_000_000 + int(header.stamp.nanosec)


def cdr_earth_model(data: bytes) -> str:
    """
    Return the ``earth_model`` of a serialized Trajectory or NavLog (CDR), read in place.

    Both begin with a std_msgs/Header (stamp, frame_id), ``route_id`` and ``earth_model``;
    the strings are uint32 lengths (with the NUL) at 4-aligned offsets of the body.
    """
    body = memoryview(data)[len(_CDR_LITTLE_ENDIAN):]
    offset = 8                                      # the stamp: int32 sec, uint32 nanosec
    for _ in range(2):                              # frame_id, route_id
        offset += 4 + struct.unpack_from('<I', body, offset)[0]
        offset += -offset % 4
    length = struct.unpack_from('<I', body, offset)[0]
    return bytes(body[offset + 4:offset + 3 + length]).decode('utf-8')


def _header_cdr(time_ns: int, frame_id: str) -> bytes:
    seconds, nanoseconds = divmod(int(time_ns), 1_000_000_000)
    frame = frame_id.encode('utf-8') + b'\0'
    return struct.pack('<iII', seconds, nanoseconds, len(frame)) + frame


def nav_sat_fix_cdr(time_ns: int, frame_id: str, latitude_deg: float, longitude_deg: float,
                    altitude_m: float, status: int = STATUS_FIX,
                    service: int = SERVICE_GPS) -> bytes:
    """Return a sensor_msgs/msg/NavSatFix as CDR bytes (a fix unless told otherwise)."""
    body = bytearray(_header_cdr(time_ns, frame_id))
    body += struct.pack('<b', status)
    body += b'\0' * (len(body) % 2)                 # uint16 service: 2-aligned
    body += struct.pack('<H', service)
    body += b'\0' * (-len(body) % 8)                # float64s: 8-aligned (of the body)
    body += struct.pack('<3d', latitude_deg, longitude_deg, altitude_m)
    body += struct.pack('<9d', *([0.0] * 9))
    body += struct.pack('<B', COVARIANCE_TYPE_UNKNOWN)
    return _CDR_LITTLE_ENDIAN + bytes(body)


def _fix_layout(frame_id: str) -> Tuple[np.ndarray, int]:
    # A NavSatFix of this frame as bytes, and where its three float64s begin: every fix of a
    # frame has the same layout (the alignment depends on the frame's length only).
    template = np.frombuffer(nav_sat_fix_cdr(0, frame_id, 0.0, 0.0, 0.0), dtype=np.uint8)
    body = 12 + len(frame_id.encode('utf-8')) + 1 + 1      # header, then the int8 status
    body += body % 2 + 2                                    # uint16 service, 2-aligned
    body += -body % 8                                       # float64s, 8-aligned
    return template, len(_CDR_LITTLE_ENDIAN) + body


def nav_sat_fixes_cdr(times_ns: np.ndarray, frame_id: str, latitude_deg: np.ndarray,
                      longitude_deg: np.ndarray, altitude_m: np.ndarray) -> List[bytes]:
    """
    Return NavSatFix CDR messages (fixes) of arrays of positions, as :func:`nav_sat_fix_cdr`.

    Built as one array of rows (a template's bytes with the stamps and positions written in),
    not message by message: a plan's hundreds of fixes cost one numpy pass.
    """
    template, position_at = _fix_layout(frame_id)
    count, size = len(times_ns), template.size
    rows = np.tile(template, (count, 1))
    seconds, nanoseconds = np.divmod(np.asarray(times_ns, dtype=np.int64), 1_000_000_000)
    rows[:, 4:8] = seconds.astype('<i4').view(np.uint8).reshape(count, 4)
    rows[:, 8:12] = nanoseconds.astype('<u4').view(np.uint8).reshape(count, 4)
    positions = np.column_stack([latitude_deg, longitude_deg, altitude_m]).astype('<f8')
    rows[:, position_at:position_at + 24] = positions.view(np.uint8).reshape(count, 24)
    blob = rows.tobytes()
    return [blob[start:start + size] for start in range(0, count * size, size)]


def track_fixes(trajectory: Any, departure_ns: int, frame_id: str,
                max_fixes: int = MAX_FIXES) -> List[Fix]:
    """Return the fixes of a trajectory: (departure + time_s in ns, NavSatFix CDR) each."""
    time_s = np.asarray(trajectory.time_s, dtype=float)
    keep = thinned_indices(len(time_s), max_fixes)
    times_ns = departure_ns + np.round(time_s[keep] * 1e9).astype(np.int64)
    fixes = nav_sat_fixes_cdr(times_ns, frame_id,
                              np.asarray(trajectory.latitude_deg, dtype=float)[keep],
                              np.asarray(trajectory.longitude_deg, dtype=float)[keep],
                              np.asarray(trajectory.altitude_m, dtype=float)[keep])
    return list(zip(times_ns.tolist(), fixes))


def nav_log_points(nav_log: Any) -> List[Tuple[str, float, float]]:
    """Return the route's points of a NavLog message: (name, latitude, longitude), in order."""
    legs = list(nav_log.legs)
    if not legs:
        return []
    points = [(str(leg.from_id), float(leg.from_position.latitude),
               float(leg.from_position.longitude)) for leg in legs]
    last = legs[-1]
    return points + [(str(last.to_id), float(last.to_position.latitude),
                      float(last.to_position.longitude))]


def _track_feature(trajectory: Any, route_id: str, earth_model: str, max_points: int) -> dict:
    color = MODEL_COLORS.get(earth_model, '#555555')
    return {'type': 'Feature', 'geometry': track_geometry(
        trajectory.latitude_deg, trajectory.longitude_deg, decimals=None,
        max_points=max_points), 'properties': {
        'model': earth_model, 'route_id': route_id, 'style': {'color': color, 'weight': 3}}}


def track_feature_json(trajectory: Any, route_id: str, earth_model: str,
                       max_points: int = MAX_TRACK_POINTS) -> str:
    """Return the JSON text of a plan's track Feature (encoded once per plan: map_message)."""
    return json.dumps(_track_feature(trajectory, route_id, earth_model, max_points),
                      allow_nan=False)


def _point_features(points: Sequence[Tuple[str, float, float]]) -> List[dict]:
    features = []
    for index, (name, latitude_deg, longitude_deg) in enumerate(points):
        role = ('origin' if index == 0 else 'destination' if index == len(points) - 1
                else 'waypoint')
        features.append({'type': 'Feature', 'properties': {
            'name': name, 'role': role, 'index': index, 'style': {'color': _POINT_COLOR}},
            'geometry': {'type': 'Point', 'coordinates': [longitude_deg, latitude_deg]}})
    return features


def map_geojson(trajectory: Any, route_id: str, earth_model: str,
                points: Optional[Sequence[Tuple[str, float, float]]] = None,
                max_points: int = MAX_TRACK_POINTS) -> dict:
    """Return a plan's GeoJSON for the Map panel: the model's track and the route's points."""
    return {'type': 'FeatureCollection',
            'features': [_track_feature(trajectory, route_id, earth_model, max_points)]
            + _point_features(list(points or ()))}


def geojson_message(collection: dict) -> bytes:
    """Return a foxglove.GeoJSON message in JSON encoding: ``{"geojson": text}``."""
    return json.dumps({'geojson': json.dumps(collection, allow_nan=False)}).encode('utf-8')


def map_message(track_json: str, points: Sequence[Tuple[str, float, float]]) -> bytes:
    """
    Return the foxglove.GeoJSON message of a track Feature's JSON text and the route's points.

    The same bytes as :func:`geojson_message` of :func:`map_geojson`'s collection, the track
    not encoded again: the viewer sends a plan's map twice (its track, then with the nav log's
    points), and a track is most of the text.
    """
    features = ''.join(', ' + json.dumps(feature, allow_nan=False)
                       for feature in _point_features(list(points)))
    text = '{"type": "FeatureCollection", "features": [' + track_json + features + ']}'
    return ('{"geojson": ' + json.dumps(text) + '}').encode('utf-8')
