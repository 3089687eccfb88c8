# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The logger node ``cruise_logger``: records the plan topics to rosbag2 (MCAP) bags and CSV.

Subscribes to ``/cruise_planner/trajectory``, ``/cruise_planner/heading`` and
``/cruise_planner/summary`` with the plan-topic QoS (reliable, transient local: the latest
plans published before the logger started are received too), as serialized subscriptions:
the CDR bytes are recorded exactly as they arrived, never re-encoded.

Layout of ``output_dir`` (parameter, default ``out/bags/<UTC timestamp>``)::

    output_dir/
        part_000001/            a complete rosbag2 bag (metadata.yaml version 9 + one MCAP file
            metadata.yaml       with the message definitions embedded as MCAP schemas, so
            part_000001.mcap    ``ros2 bag info``, Foxglove or rosbags decode it without this
        part_000002/            package), holding one group of messages
        ...
        csv/<route_id>_<earth_model>.csv    one per received trajectory (``_2``, ``_3`` ... when
                                            the same route and model come again)

Design for SIGKILL. rosbags' MCAP writer keeps everything in memory until a 1 MiB chunk fills
or the file is closed, and writes metadata.yaml only at close, so a bag left open is lost when
the process is killed. Here no bag stays open: callbacks only queue the bytes; one writer
thread takes the queued messages of one plan (same header stamp: the planner stamps a plan
once), writes them into a new bag in ``output_dir/.incomplete-<pid>/``, closes it and renames
the finished directory into ``output_dir`` (an atomic rename: a part is complete or absent).
A plan is written as soon as a message of a newer plan arrives, else ``GROUP_LINGER_S``
(0.05 s) after its first message, so the plan's burst (every model, three topics) lands in one
part; when the writer lags behind (a burst of plans), all complete plans queued go into one part.

Bound: a SIGKILL loses at most the plan being received at that moment (the newest plan is
held for ``GROUP_LINGER_S`` after its first message) and the part being written at that instant
(a part takes ~25-60 ms to write here, mostly rosbags' YAML metadata; Zagreb-London:
~93 KB MCAP + 2.5 KB metadata.yaml per plan). So between plans nothing is lost; in a burst of
plans, also those received during the last part write. Every part closed before stays
readable. (Data handed to the kernel survives a SIGKILL; there is no fsync, so a power loss
may lose more.)

SIGINT/SIGTERM: spinning stops, ``close()`` lets the writer thread write everything queued and
joins it: every received message is in a bag.

A disk or permission error (bag or CSV) is logged with the path and errno; the node keeps running.
A part that could not be written stays queued and is retried every ``RETRY_INTERVAL_S`` (up to
``MAX_PENDING_BYTES``; beyond that the oldest messages are dropped, with an error); a CSV that
could not be written is logged and skipped (its trajectory is still in the bag).

``cruise_planner.bag_reading.read_plan_messages(output_dir)`` reads all parts back in order.
"""

import csv
import datetime
import errno
import io
import os
from pathlib import Path
import re
import shutil
import struct
import sys
import threading
import time

from ament_index_python.packages import get_package_share_directory, PackageNotFoundError
from cruise_planner import interface
from cruise_planner.interface import plan_topic_qos
from cruise_planner.nodes.spin import run_node
from cruise_planner_msgs.msg import HeadingProfile, RouteSummary, Trajectory
from rcl_interfaces.msg import ParameterDescriptor, ParameterType, SetParametersResult
from rclpy.exceptions import ParameterException
from rclpy.node import Node
from rclpy.serialization import deserialize_message
from rosbags.interfaces import Qos as BagQos
from rosbags.interfaces import (QosDurability, QosHistory, QosLiveliness, QosReliability,
                                QosTime)
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.rosbag2.errors import WriterError
from rosbags.typesys import get_types_from_msg, get_typestore, Stores

NODE_NAME = interface.LOGGER_NODE
MSG_PACKAGE = interface.MSG_PACKAGE
_CLASSES = {interface.TRAJECTORY_TOPIC: Trajectory, interface.HEADING_TOPIC: HeadingProfile,
            interface.SUMMARY_TOPIC: RouteSummary}
# Short name -> (topic, rclpy message class, rosbag2 type name).
TOPICS = {short: (interface.planner_endpoint(short), _CLASSES[short], msgtype)
          for short, msgtype in interface.RECORDABLE_TOPICS.items()}
# Definitions registered in the typestore, dependencies first.
MSG_NAMES = interface.RECORDED_MESSAGE_NAMES
SUBSCRIPTION_DEPTH = interface.PLAN_SUBSCRIPTION_DEPTH
# Time the writer waits after the first queued message, so one plan lands in one part [s].
GROUP_LINGER_S = 0.05
# Retry interval of a part that could not be written (disk or permission error) [s].
RETRY_INTERVAL_S = 1.0
# Largest amount of unwritten message data kept for retrying [bytes].
MAX_PENDING_BYTES = 256 * 2**20
# Longest wait in close() for the writer thread to finish [s].
CLOSE_TIMEOUT_S = 30.0
PART_PATTERN = re.compile(r'^part_(\d+)$')
MAX_PATH_CHARS = 4096
# Longest file-name stem taken from a route id or model name [characters].
MAX_NAME_CHARS = 80


def default_output_dir(now=None):
    """Return ``out/bags/<UTC timestamp to the microsecond>`` (relative to the working dir)."""
    now = now or datetime.datetime.now(datetime.timezone.utc)
    return os.path.join('out', 'bags', now.strftime('%Y_%m_%d-%H_%M_%S_%f'))


def describe_os_error(error):
    """Describe an OSError (or a rosbags WriterError) in one line with its path and errno."""
    if isinstance(error, OSError) and error.errno is not None:
        code = errno.errorcode.get(error.errno, str(error.errno))
        where = error.filename if error.filename is not None else '?'
        return f'{where}: [{code} {error.errno}] {error.strerror}'
    return str(error)


def safe_file_stem(text):
    """Make a route id or model name safe as a file name (letters, digits, ``._-``)."""
    stem = re.sub(r'[^A-Za-z0-9._-]', '_', text)[:MAX_NAME_CHARS].strip('.')
    return stem or 'unnamed'


def header_stamp(data):
    """
    Return (sec, nanosec) of the std_msgs/Header that starts a serialized plan message.

    All messages of one plan carry the same stamp (the planner stamps a plan once); None if
    data is too short. CDR: a 4-byte encapsulation header (byte 1 odd: little endian), then
    int32 sec and uint32 nanosec.
    """
    if len(data) < 12:
        return None
    return struct.unpack_from('<iI' if data[1] & 1 else '>iI', data, 4)


def validate_output_dir(value):
    """Return None if value is an acceptable output_dir, else the reason."""
    if not isinstance(value, str):
        return 'must be a string'
    if '\0' in value or '\n' in value:
        return 'must not contain NUL or newline characters'
    if len(value) > MAX_PATH_CHARS:
        return f'must be at most {MAX_PATH_CHARS} characters'
    if value.strip() != value:
        return 'must not start or end with white space'
    return None


def normalize_topics(values):
    """
    Map topic names (short ``trajectory`` or full ``/cruise_planner/trajectory``) to keys.

    Raises ValueError naming the bad entry and the allowed names.
    """
    allowed = ', '.join(f'{key} ({topic})' for key, (topic, _, _) in TOPICS.items())
    full = {topic: key for key, (topic, _, _) in TOPICS.items()}
    keys = []
    for value in values:
        key = value if value in TOPICS else full.get(value)
        if key is None:
            raise ValueError(f'unknown topic {value!r}; allowed: {allowed}')
        if key in keys:
            raise ValueError(f'topic {value!r} listed twice')
        keys.append(key)
    if not keys:
        raise ValueError(f'at least one topic is needed; allowed: {allowed}')
    return keys


def build_typestore():
    """Jazzy typestore plus the cruise_planner_msgs definitions from their installed .msg files."""
    try:
        share = Path(get_package_share_directory(MSG_PACKAGE))
    except (PackageNotFoundError, KeyError, ValueError):
        share = Path(sys.prefix) / 'share' / MSG_PACKAGE
    typestore = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for name in MSG_NAMES:
        text = (share / 'msg' / f'{name}.msg').read_text(encoding='utf-8')
        types.update(get_types_from_msg(text, f'{MSG_PACKAGE}/msg/{name}'))
    typestore.register(types)
    return typestore


def bag_qos(profile):
    """Convert an rclpy QoS profile to rosbags form (the bag's offered_qos_profiles)."""
    return BagQos(history=QosHistory(int(profile.history)), depth=int(profile.depth),
                  reliability=QosReliability(int(profile.reliability)),
                  durability=QosDurability(int(profile.durability)),
                  deadline=QosTime(0, 0), lifespan=QosTime(0, 0),
                  liveliness=QosLiveliness.AUTOMATIC, liveliness_lease_duration=QosTime(0, 0),
                  avoid_ros_namespace_conventions=False)


def trajectory_csv_text(msg):
    """
    Return the CSV text of a Trajectory: a header row of array names (with units), rows of samples.

    Values are written with Python's shortest round-trip repr, so they read back exactly.
    """
    names = [name for name, kind in msg.get_fields_and_field_types().items()
             if kind == 'sequence<double>']
    columns = [getattr(msg, name) for name in names]
    lengths = {len(column) for column in columns}
    if len(lengths) > 1:
        raise ValueError(f'trajectory arrays differ in length: {sorted(lengths)}')
    out = io.StringIO()
    writer = csv.writer(out, lineterminator='\n')
    writer.writerow(names)
    for row in zip(*columns):
        writer.writerow([repr(float(value)) for value in row])
    return out.getvalue()


class BagParts:
    """
    Writes groups of serialized messages as complete rosbag2 bags ("parts") in one directory.

    Plain Python (no ROS): one instance per logger, used by the writer thread only.
    """

    def __init__(self, typestore, qos_profile):
        """Keep the typestore (message definitions) and the QoS recorded as offered."""
        self.typestore = typestore
        self.offered_qos = [bag_qos(qos_profile)]
        self._next_index = {}

    def _index(self, output_dir):
        """Next free part number in output_dir (continues an existing directory's numbering)."""
        if output_dir not in self._next_index:
            highest = 0
            if output_dir.is_dir():
                for entry in output_dir.iterdir():
                    match = PART_PATTERN.match(entry.name)
                    if match:
                        highest = max(highest, int(match.group(1)))
            self._next_index[output_dir] = highest + 1
        return self._next_index[output_dir]

    def write(self, output_dir, messages):
        """
        Write messages [(topic, msgtype, timestamp_ns, bytes)] as one new part; its path.

        The bag is written in ``output_dir/.incomplete-<pid>/`` and renamed into output_dir
        once closed. Raises OSError or WriterError (nothing is left half-written in output_dir).
        """
        output_dir = Path(output_dir)
        staging = output_dir / f'.incomplete-{os.getpid()}'
        index = self._index(output_dir)
        while (output_dir / f'part_{index:06d}').exists():
            index += 1
        name = f'part_{index:06d}'
        tmp = staging / name
        if tmp.exists():
            shutil.rmtree(tmp)
        staging.mkdir(parents=True, exist_ok=True)
        writer = Writer(tmp, version=9, storage_plugin=StoragePlugin.MCAP)
        writer.set_custom_data('cruise_planner.part', name)
        writer.open()
        try:
            connections = {}
            for topic, msgtype, timestamp_ns, data in messages:
                if topic not in connections:
                    connections[topic] = writer.add_connection(
                        topic, msgtype, typestore=self.typestore,
                        offered_qos_profiles=self.offered_qos)
                writer.write(connections[topic], timestamp_ns, data)
            writer.close()
        except BaseException:
            writer.abort()
            shutil.rmtree(tmp, ignore_errors=True)
            raise
        final = output_dir / name
        os.rename(tmp, final)
        self._next_index[output_dir] = index + 1
        return final

    def used_dirs(self):
        """Return the output directories parts were written to (or tried)."""
        return list(self._next_index)

    @staticmethod
    def remove_staging(output_dir):
        """Remove this process's (empty) staging directory, if any."""
        try:
            (Path(output_dir) / f'.incomplete-{os.getpid()}').rmdir()
        except OSError:
            pass


class CruiseLogger(Node):
    """Records the plan topics into rosbag2 (MCAP) bag parts and one CSV per trajectory."""

    def __init__(self, **node_options):
        """
        Declare and validate parameters, subscribe, start the writer thread.

        node_options go to rclpy's Node (e.g. context, parameter_overrides).
        """
        super().__init__(NODE_NAME, **node_options)
        self._lock = threading.Condition()
        # Not yet in a bag: [(topic, msgtype, timestamp_ns, bytes, plan stamp, monotonic s)].
        self._queue = []
        self._queued_bytes = 0
        self._stopping = False
        self._subs = {}
        self._csv_names = set()
        self.recorded = 0         # messages in closed parts
        self.dropped = 0
        self.add_on_set_parameters_callback(self._validate_parameters)
        try:
            self.declare_parameter('output_dir', '', ParameterDescriptor(
                type=ParameterType.PARAMETER_STRING,
                description='Directory of the recording (one complete rosbag2 MCAP bag per '
                            'message group, part_NNNNNN/, and csv/). Empty: '
                            'out/bags/<UTC timestamp>. Changing it sends later parts there.'))
            self.declare_parameter('topics', list(TOPICS), ParameterDescriptor(
                type=ParameterType.PARAMETER_STRING_ARRAY,
                description='Topics to record: any of trajectory, heading, summary (or their '
                            'full names /cruise_planner/...), no duplicates, at least one.'))
            self.declare_parameter('write_csv', True, ParameterDescriptor(
                type=ParameterType.PARAMETER_BOOL,
                description='Also write csv/<route_id>_<earth_model>.csv per trajectory.'))
        except ParameterException as error:
            raise ValueError(f'{NODE_NAME}: invalid parameter: {error}') from None
        output_dir = self.get_parameter('output_dir').value or default_output_dir()
        self._output_dir = Path(os.path.abspath(output_dir))
        self._write_csv = self.get_parameter('write_csv').value
        self._typestore = build_typestore()
        self._parts = BagParts(self._typestore, plan_topic_qos())
        self._apply_topics(normalize_topics(self.get_parameter('topics').value))
        self.add_post_set_parameters_callback(self._apply_parameters)
        self._check_output_dir()
        self._thread = threading.Thread(target=self._writer_loop, name='bag_writer', daemon=True)
        self._thread.start()
        self.get_logger().info(
            f'recording {", ".join(TOPICS[k][0] for k in self._subs)} to '
            f'{self._output_dir} (csv: {"on" if self._write_csv else "off"})')

    @property
    def output_dir(self):
        """Absolute path of the current recording directory."""
        return self._output_dir

    # Parameters -------------------------------------------------------------------------

    def _validate_parameters(self, parameters):
        """Reject bad output_dir/topics values (at declaration, i.e. start, and on set)."""
        for parameter in parameters:
            reason = None
            if parameter.name == 'output_dir':
                reason = validate_output_dir(parameter.value)
            elif parameter.name == 'topics':
                try:
                    normalize_topics(list(parameter.value or []))
                except ValueError as error:
                    reason = str(error)
            if reason:
                return SetParametersResult(successful=False,
                                           reason=f'{parameter.name}: {reason}')
        return SetParametersResult(successful=True)

    def _apply_parameters(self, parameters):
        """Apply accepted new values: output_dir for later parts, topics, write_csv."""
        for parameter in parameters:
            if parameter.name == 'output_dir':
                with self._lock:
                    self._output_dir = Path(os.path.abspath(parameter.value
                                                            or default_output_dir()))
                self.get_logger().info(f'recording to {self._output_dir} from now on')
                self._check_output_dir()
            elif parameter.name == 'topics':
                self._apply_topics(normalize_topics(list(parameter.value)))
            elif parameter.name == 'write_csv':
                self._write_csv = parameter.value

    def _apply_topics(self, keys):
        """Subscribe to the topics named by keys, unsubscribe from the others."""
        for key in [k for k in self._subs if k not in keys]:
            self.destroy_subscription(self._subs.pop(key))
        for key in keys:
            if key not in self._subs:
                topic, msg_class, msgtype = TOPICS[key]
                self._subs[key] = self.create_subscription(
                    msg_class, topic,
                    lambda data, topic=topic, msgtype=msgtype: self._on_message(
                        topic, msgtype, data),
                    plan_topic_qos(SUBSCRIPTION_DEPTH), raw=True)

    def _check_output_dir(self):
        """Create the output directory now, so an unwritable one is reported at once."""
        try:
            self._output_dir.mkdir(parents=True, exist_ok=True)
            if not os.access(self._output_dir, os.W_OK | os.X_OK):
                raise PermissionError(errno.EACCES, os.strerror(errno.EACCES),
                                      str(self._output_dir))
        except OSError as error:
            self.get_logger().error(
                f'output directory not writable: {describe_os_error(error)}; messages are '
                f'kept and retried every {RETRY_INTERVAL_S} s')

    # Receiving and writing ------------------------------------------------------------

    def _on_message(self, topic, msgtype, data):
        """Queue the serialized message with its receive time (ns) and its plan's stamp."""
        stamp = self.get_clock().now().nanoseconds
        data = bytes(data)
        with self._lock:
            if self._stopping:
                return
            self._queue.append((topic, msgtype, stamp, data, header_stamp(data),
                                time.monotonic()))
            self._queued_bytes += len(data)
            self._lock.notify()

    def _next_group(self):
        """
        Wait for the next group of queued messages (lock held); None once closed and empty.

        A group is one plan (the queued messages with its header stamp). A plan is taken as
        complete once a message of a newer plan has arrived; then every complete plan queued
        is written together (one part per plan normally, larger parts when the writer lags
        behind). The newest plan is written when its first message is GROUP_LINGER_S old, or
        at close.
        """
        while True:
            if not self._queue:
                if self._stopping:
                    return None
                self._lock.wait()
                continue
            first_index = {}
            for index, message in enumerate(self._queue):
                first_index.setdefault(message[4], index)
            newest = max(first_index, key=first_index.get)
            complete = [m for m in self._queue if m[4] != newest]
            age_s = time.monotonic() - self._queue[first_index[newest]][5]
            if complete and not self._stopping:
                group = complete
            elif self._stopping or age_s >= GROUP_LINGER_S:
                group = list(self._queue)
            else:
                self._lock.wait(GROUP_LINGER_S - age_s)
                continue
            taken = {id(m) for m in group}
            self._queue = [m for m in self._queue if id(m) not in taken]
            self._queued_bytes -= sum(len(m[3]) for m in group)
            return group

    def _writer_loop(self):
        """Writer thread: write queued groups as parts until close() and the queue is empty."""
        failing = False
        while True:
            with self._lock:
                group = self._next_group()
                if group is None:
                    return
                output_dir = self._output_dir
                stopping = self._stopping
            if self._write_batch(output_dir, group, report=not failing):
                if failing:
                    self.get_logger().info(f'writing to {output_dir} works again')
                failing = False
                continue
            failing = True
            with self._lock:
                self._requeue(group)
                if stopping:
                    self._report_lost()
                    return
                self._lock.wait(RETRY_INTERVAL_S)

    def _write_batch(self, output_dir, batch, report=True):
        """Write one part and the CSVs of its trajectories; False if the part failed."""
        try:
            self._parts.write(output_dir, [m[:4] for m in batch])
        except (OSError, WriterError) as error:
            if report:
                self.get_logger().error(
                    f'cannot write bag part in {output_dir}: {describe_os_error(error)}; '
                    f'{len(batch)} message(s) kept, retrying every {RETRY_INTERVAL_S} s')
            return False
        self.recorded += len(batch)
        if self._write_csv:
            for topic, _, _, data, *_ in batch:
                if topic == TOPICS['trajectory'][0]:
                    self._write_trajectory_csv(output_dir, data)
        return True

    def _requeue(self, batch):
        """Put a failed batch back in front of the queue; drop the oldest beyond the cap."""
        self._queue[:0] = batch
        self._queued_bytes += sum(len(m[3]) for m in batch)
        while self._queued_bytes > MAX_PENDING_BYTES and len(self._queue) > 1:
            topic, _, _, data, *_ = self._queue.pop(0)
            self._queued_bytes -= len(data)
            self.dropped += 1
            self.get_logger().error(
                f'dropped a message of {topic} ({len(data)} bytes): more than '
                f'{MAX_PENDING_BYTES} bytes could not be written')

    def _report_lost(self):
        """At close with a failing disk: say how many messages could not be recorded."""
        if self._queue:
            self.get_logger().error(
                f'{len(self._queue)} received message(s) could not be written to '
                f'{self._output_dir} and are lost')

    def _write_trajectory_csv(self, output_dir, data):
        """Write csv/<route_id>_<earth_model>[_n].csv for one serialized Trajectory."""
        path = None
        try:
            msg = deserialize_message(data, Trajectory)
            stem = f'{safe_file_stem(msg.route_id)}_{safe_file_stem(msg.earth_model)}'
            csv_dir = Path(output_dir) / 'csv'
            csv_dir.mkdir(parents=True, exist_ok=True)
            path = csv_dir / f'{stem}.csv'
            number = 1
            while path.exists() or path in self._csv_names:
                number += 1
                path = csv_dir / f'{stem}_{number}.csv'
            self._csv_names.add(path)
            tmp = csv_dir / f'.{path.name}.tmp'
            tmp.write_text(trajectory_csv_text(msg), encoding='utf-8')
            os.replace(tmp, path)
        except OSError as error:
            self.get_logger().error(f'cannot write CSV {path or output_dir}: '
                                    f'{describe_os_error(error)} (the trajectory is in the bag)')
        except ValueError as error:
            self.get_logger().error(f'cannot write CSV {path}: {error}')

    def close(self):
        """Write every queued message, stop the writer thread (called after spinning stops)."""
        with self._lock:
            self._stopping = True
            self._lock.notify_all()
        self._thread.join(timeout=CLOSE_TIMEOUT_S)
        for output_dir in self._parts.used_dirs():
            BagParts.remove_staging(output_dir)
        self.get_logger().info(f'closed: {self.recorded} message(s) recorded in '
                               f'{self._output_dir}, {self.dropped} dropped')


def main(args=None):
    """Entry point ``logger_node``: run the logger until SIGINT or SIGTERM; the exit code."""
    return run_node(CruiseLogger, args=args)


if __name__ == '__main__':
    raise SystemExit(main())
