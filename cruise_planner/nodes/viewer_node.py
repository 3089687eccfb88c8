# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The viewer node ``cruise_viewer``: the planner's plans served to Foxglove over a WebSocket.

A Foxglove WebSocket server (foxglove-sdk, subprotocol ``foxglove.sdk.v1``) on ``address``:
``port`` (default ``127.0.0.1:8765``, loopback only unless told otherwise; port 0 picks a free
one, printed in the readiness line). It subscribes, as serialized subscriptions with the
plan-topic QoS, to the plan topics (trajectory, heading, summary, nav_log) and the map topics
(``path/<model>``, ``origin_fix``) of the planner named by ``planner_node``, and

- forwards every message unchanged to the channel of its topic (CDR, ros2msg schemas), first
  of all, so that forwarding costs the planner's subscribers nothing more;
- adds per Earth model a ``foxglove.GeoJSON`` channel (track and waypoints) and a NavSatFix
  channel (a fix per sample, at most ``max_fixes``, status STATUS_FIX) for the Map panel
  (:mod:`cruise_planner.viewer.channels`);
- keeps the last ``history_depth`` messages per topic and the newest plan's map and fixes, and
  sends them to a client that subscribes later (:mod:`cruise_planner.viewer.latest`).

The map layers (most of the viewer's work: the GeoJSON text, a fix per sample) are made when
a client is subscribed to a map or fix channel, or subscribes to one: until then the newest
Trajectory and NavLog bytes of each model wait, unread, so that an unwatched viewer costs a
plan's publication no more than its forwarding.

Messages are logged at their receive time, so Foxglove's live timeline stays at now; the
fixes' headers carry the plan time of their sample. A planner that restarts is picked up by
the same subscriptions. Parameters are read at start (read-only). The process runs at nice
``NICENESS`` (10): on a busy machine the planner's work goes first.
"""

import collections
import ipaddress
import os
import threading
import time
from typing import Dict, List, Optional, Tuple

from cruise_planner import interface
from cruise_planner.conversion.map_layers import cdr_earth_model
from cruise_planner.nodes.spin import run_node
from cruise_planner.physics.earth_models import MODEL_NAMES
from cruise_planner.recording.typestore import build_typestore
from cruise_planner.viewer.channels import PlanChannels, PlanLayers
from cruise_planner.viewer.latest import LatestMessages, Resender
from cruise_planner_msgs.msg import HeadingProfile, NavLog, RouteSummary, Trajectory
import foxglove
from nav_msgs.msg import Path
from rcl_interfaces.msg import ParameterDescriptor, ParameterType
from rclpy.node import Node
from rclpy.serialization import deserialize_message
from sensor_msgs.msg import NavSatFix

NODE_NAME = interface.VIEWER_NODE
#: Messages a client's queue holds before the oldest data is dropped (foxglove-sdk's default
#: is 1024: a plan of four models at 500 fixes each is 2,000 messages at once).
MESSAGE_BACKLOG = 16384
MESSAGE_CLASSES = {interface.RECORDABLE_TOPICS[interface.TRAJECTORY_TOPIC]: Trajectory,
                   interface.RECORDABLE_TOPICS[interface.HEADING_TOPIC]: HeadingProfile,
                   interface.RECORDABLE_TOPICS[interface.SUMMARY_TOPIC]: RouteSummary,
                   interface.RECORDABLE_TOPICS[interface.NAV_LOG_TOPIC]: NavLog,
                   interface.PATH_MESSAGE_TYPE: Path,
                   interface.NAV_SAT_FIX_MESSAGE_TYPE: NavSatFix}
#: The plan messages that have map layers (a model's track and fixes, its route's points).
_LAYER_TYPES = (interface.RECORDABLE_TOPICS[interface.TRAJECTORY_TOPIC],
                interface.RECORDABLE_TOPICS[interface.NAV_LOG_TOPIC])
MAX_PORT = 65535
#: CPU niceness of the viewer process: it is a display, the planner is the service (measured:
#: at nice 0 its map layers competed with the planner's publication on 2 cores, bench V).
NICENESS = 10


def viewer_topic_types(planner_node: str = interface.PLANNER_NODE) -> Dict[str, str]:
    """Return {full topic name: message type} of what the viewer forwards."""
    shorts = dict(interface.RECORDABLE_TOPICS, **interface.map_topic_types(MODEL_NAMES))
    return {interface.planner_endpoint(short, planner_node): msgtype
            for short, msgtype in shorts.items()}


def check_address(value: str) -> str:
    """Return an IP address to listen on; ValueError naming the parameter otherwise."""
    try:
        return str(ipaddress.ip_address(value))
    except ValueError:
        raise ValueError(f'{NODE_NAME}: parameter {interface.VIEWER_ADDRESS_PARAMETER}: must '
                         f'be an IP address such as {interface.VIEWER_ADDRESS}, got '
                         f'{value!r}') from None


def _check_range(name: str, value: int, low: int, high: int) -> int:
    if not low <= value <= high:
        raise ValueError(f'{NODE_NAME}: parameter {name}: must be within {low}-{high}, '
                         f'got {value}')
    return value


class CruiseViewer(Node):
    """Serves the plans to Foxglove: forwarded topics, map layers, latest plans on subscribe."""

    def __init__(self, **node_options):
        """Declare and check the parameters, start the server, subscribe."""
        super().__init__(NODE_NAME, **node_options)
        self._server = None
        self._resender: Optional[Resender] = None
        self._channels: Optional[PlanChannels] = None
        parameters = self._declare()
        self._forwarded = 0
        self._last_forward_s = 0.0
        self._layers = PlanLayers(parameters['max_fixes'])
        self._latest = LatestMessages(parameters['history_depth'])
        # The plan messages whose map layers are not made yet, the newest per (type, model),
        # in arrival order: (topic, type) -> (receive time ns, bytes). The lock also keeps
        # the layers' state to one thread (the callbacks' or the resender's) at a time.
        self._pending: 'collections.OrderedDict[Tuple[str, str], Tuple[str, int, bytes]]' = \
            collections.OrderedDict()
        self._layers_lock = threading.Lock()
        self._context = foxglove.Context()
        self._channels = PlanChannels(self._context, build_typestore())
        self._types = viewer_topic_types(parameters['planner_node'])
        self._channels.advertise(self._types, MODEL_NAMES)
        self._layer_channels = [self._channels.get(name) for model in MODEL_NAMES for name in (
            interface.map_channel(model), interface.fix_channel(model))]
        self._resender = Resender(self._latest, self._log, self.get_logger().error,
                                  prepare=lambda _: self._make_layers())
        try:
            self._server = foxglove.start_server(
                name=NODE_NAME, host=parameters['address'], port=parameters['port'],
                server_listener=self._resender, context=self._context,
                message_backlog_size=MESSAGE_BACKLOG)
        except Exception as error:  # noqa: B902 - foxglove raises its own error types
            self._resender.close()
            raise RuntimeError(f'{NODE_NAME}: cannot serve on {parameters["address"]}:'
                               f'{parameters["port"]}: {error}') from None
        self._subscriptions = [
            self.create_subscription(
                MESSAGE_CLASSES[msgtype], topic,
                lambda data, topic=topic, msgtype=msgtype: self._on_message(
                    topic, msgtype, data),
                interface.plan_topic_qos(interface.PLAN_SUBSCRIPTION_DEPTH), raw=True)
            for topic, msgtype in self._types.items()]
        if parameters['address'] != interface.VIEWER_ADDRESS:
            self.get_logger().warning(f'listening on {parameters["address"]}, not loopback: '
                                      'anyone who reaches it sees the plans')
        self.get_logger().info(
            f'{interface.VIEWER_READY_LINE}ws://{parameters["address"]}:{self.port} '
            f'({len(self._types)} topics of {parameters["planner_node"]} and a map and fix '
            f'channel per Earth model)')

    def _declare(self) -> dict:
        read_only = {'read_only': True}
        specs = [
            (interface.VIEWER_ADDRESS_PARAMETER, interface.VIEWER_ADDRESS,
             ParameterType.PARAMETER_STRING, 'IP address the WebSocket server listens on '
             '(loopback unless told otherwise)'),
            (interface.VIEWER_PORT_PARAMETER, interface.VIEWER_PORT,
             ParameterType.PARAMETER_INTEGER, 'TCP port, 0-65535 (0: any free one)'),
            (interface.VIEWER_PLANNER_PARAMETER, interface.PLANNER_NODE,
             ParameterType.PARAMETER_STRING, 'the planner node whose topics are shown'),
            (interface.VIEWER_MAX_FIXES_PARAMETER, 500, ParameterType.PARAMETER_INTEGER,
             'most fixes per Earth model and plan on the fix channels, 2-100000'),
            (interface.VIEWER_HISTORY_PARAMETER, interface.PLAN_TOPIC_DEPTH,
             ParameterType.PARAMETER_INTEGER, 'messages per topic kept for late '
             'subscribers, 1-10000'),
        ]
        values = {}
        for name, default, kind, text in specs:
            self.declare_parameter(name, default, ParameterDescriptor(
                type=kind, description=text, **read_only))
            values[name] = self.get_parameter(name).value
        values['address'] = check_address(values['address'])
        _check_range('port', values['port'], 0, MAX_PORT)
        _check_range('max_fixes', values['max_fixes'], 2, 100000)
        _check_range('history_depth', values['history_depth'], 1, 10000)
        from cruise_planner.nodes.logger_parameters import validate_planner_node
        problem = validate_planner_node(values['planner_node'])
        if problem:
            raise ValueError(f'{NODE_NAME}: parameter planner_node: {problem}')
        return values

    @property
    def port(self) -> int:
        """Return the TCP port the server listens on."""
        return int(self._server.port) if self._server is not None else 0

    @property
    def last_forward_s(self) -> float:
        """Seconds the last message took from its callback to being logged to the server."""
        return self._last_forward_s

    def _log(self, channel: str, log_time_ns: int, data: bytes) -> None:
        assert self._channels is not None      # made before the server and subscriptions
        self._channels.get(channel).log(data, log_time=log_time_ns)

    def _on_message(self, topic: str, msgtype: str, data: bytes) -> None:
        """Forward the bytes first; then keep them; then the map layers of a plan message."""
        started = time.perf_counter()
        now_ns = self.get_clock().now().nanoseconds
        data = bytes(data)
        self._log(topic, now_ns, data)
        self._last_forward_s = time.perf_counter() - started
        self._forwarded += 1
        self._latest.append(topic, now_ns, data)
        if msgtype not in _LAYER_TYPES:
            return
        try:
            key = (msgtype, cdr_earth_model(data))
        except Exception as error:  # noqa: B902 - a bad message must not stop the viewer
            self.get_logger().error(f'{topic}: no map layers: {error!r}')
            return
        with self._layers_lock:
            self._pending.pop(key, None)
            self._pending[key] = (topic, now_ns, data)
        if any(channel.has_sinks() for channel in self._layer_channels):
            for channel, messages in self._make_layers().items():
                for log_time_ns, payload in messages:
                    self._log(channel, log_time_ns, payload)

    def _make_layers(self) -> Dict[str, List[Tuple[int, bytes]]]:
        """Make the waiting messages' map layers, kept for late clients; return them."""
        made: Dict[str, List[Tuple[int, bytes]]] = {}
        with self._layers_lock:
            while self._pending:
                (msgtype, _), (topic, now_ns, data) = self._pending.popitem(last=False)
                try:
                    layers = self._layers_of(msgtype, data)
                except Exception as error:  # noqa: B902 - a bad message must not stop it
                    self.get_logger().error(f'{topic}: no map layers: {error!r}')
                    continue
                for channel, messages in layers.items():
                    # Logged at the plan's receive time, so the live timeline stays at the
                    # present; the fixes' headers carry their plan times.
                    made[channel] = [(now_ns, payload) for _, payload in messages]
                    self._latest.replace(channel, made[channel])
        return made

    def _layers_of(self, msgtype: str, data: bytes) -> dict:
        if msgtype == interface.RECORDABLE_TOPICS[interface.TRAJECTORY_TOPIC]:
            return self._layers.on_trajectory(deserialize_message(data, Trajectory))
        if msgtype == interface.RECORDABLE_TOPICS[interface.NAV_LOG_TOPIC]:
            return self._layers.on_nav_log(deserialize_message(data, NavLog))
        return {}

    def close(self) -> None:
        """Stop the server and the resend thread (called after spinning stops)."""
        if self._server is not None:
            self._server.stop()
        if self._resender is not None:
            self._resender.close()
        if self._channels is not None:
            self._channels.close()
        self.get_logger().info(f'closed: {self._forwarded} message(s) forwarded')


def main(args: Optional[List[str]] = None) -> int:
    """Entry point ``viewer_node``: serve until SIGINT or SIGTERM; the exit code."""
    # Before rclpy starts its threads (Linux applies niceness per thread; new threads inherit
    # it): the planner's plans and publications go first on a busy machine.
    os.nice(NICENESS)
    return run_node(CruiseViewer, args=args)


if __name__ == '__main__':
    raise SystemExit(main())
