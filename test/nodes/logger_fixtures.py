# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Helpers of the logger tests: processes, an in-process plan subscriber, an isolated bag reader.

Loaded by the logger test modules from its file (pytest runs with --import-mode=importlib, so
test folders are not on sys.path), which take the fixtures `procs` and `client` from here.
"""

import json
import math
import os
from pathlib import Path
import signal
import subprocess
import threading
import time

import pytest

ROOT = Path(__file__).resolve().parents[2]
VENV_BIN = ROOT / '.venv' / 'bin'
PYTHON = VENV_BIN / 'python'
TOPICS = ('/cruise_planner/trajectory', '/cruise_planner/heading', '/cruise_planner/summary')

# Run by `python -I` (no PYTHONPATH, no working directory on sys.path): reads a recording as
# one bag with rosbags' AnyReader, and each split listed in its metadata.yaml with the `mcap`
# reader, decoding with only the definitions stored in the files; prints one JSON line.
ISOLATED_READER = r"""
import json, sys
from pathlib import Path
import numpy as np
import yaml
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rosbags.highlevel import AnyReader

def plain(value):
    if isinstance(value, np.ndarray):
        return value.tolist()
    if hasattr(value, '__dataclass_fields__'):
        return {k: plain(getattr(value, k)) for k in value.__dataclass_fields__
                if k != '__msgtype__'}
    if hasattr(value, '__slots__') and not isinstance(value, (str, bytes)):
        return {k: plain(getattr(value, k)) for k in value.__slots__}
    if isinstance(value, (list, tuple)):
        return [plain(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value

root = Path(sys.argv[1])
info = yaml.safe_load((root / 'metadata.yaml').read_text())['rosbag2_bagfile_information']
out = {'metadata': info, 'splits': info['relative_file_paths'],
       'mcap_files': sorted(p.name for p in root.glob('*.mcap')),
       'messages': [], 'storage': [], 'mcap_messages': []}
with AnyReader([root]) as reader:
    for c in reader.connections:
        out['storage'].append([c.topic, c.msgtype, c.msgdef.format.name, c.digest])
    for c, t, raw in reader.messages():
        out['messages'].append([c.topic, t, plain(reader.deserialize(raw, c.msgtype))])
for name in info['relative_file_paths']:
    with open(root / name, 'rb') as stream:
        mcap = make_reader(stream, decoder_factories=[DecoderFactory()])
        for schema, channel, message, decoded in mcap.iter_decoded_messages():
            out['mcap_messages'].append([name, channel.topic, message.log_time,
                                         schema.encoding, plain(decoded)])
out['imported'] = sorted(m for m in sys.modules if m.split('.')[0] in
                         ('cruise_planner', 'cruise_planner_msgs', 'rclpy'))
print(json.dumps(out))
"""


def ros_env(domain_id):
    """Environment of a child process: scripts/env.sh's variables and the test's domain id."""
    env = dict(os.environ)
    venv = str(ROOT / '.venv')
    env['VIRTUAL_ENV'] = venv
    env['PATH'] = f'{VENV_BIN}:{env.get("PATH", "")}'
    if venv not in env.get('AMENT_PREFIX_PATH', '').split(':'):
        env['AMENT_PREFIX_PATH'] = ':'.join(p for p in (venv, env.get('AMENT_PREFIX_PATH'))
                                            if p)
    env.setdefault('RMW_IMPLEMENTATION', 'rmw_fastrtps_cpp')
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    env['ROS_DOMAIN_ID'] = str(domain_id)
    env['PYTHONUNBUFFERED'] = '1'
    return env


class Process:
    """A child process with its output in files; stopped by signal, killed at the latest."""

    def __init__(self, name, command, env, log_dir, cwd=None):
        """Start command; stdout and stderr go to log_dir/<name>.out and .err."""
        self.name = name
        self.out_path = Path(log_dir) / f'{name}.out'
        self.err_path = Path(log_dir) / f'{name}.err'
        self._out = self.out_path.open('wb')
        self._err = self.err_path.open('wb')
        self.popen = subprocess.Popen([str(c) for c in command], env=env, cwd=cwd or ROOT,
                                      stdout=self._out, stderr=self._err,
                                      start_new_session=True)

    @property
    def pid(self):
        """Return the process id."""
        return self.popen.pid

    def alive(self):
        """Whether the process is still running."""
        return self.popen.poll() is None

    def send_signal(self, signum):
        """Send signum to the process (if it runs)."""
        if self.alive():
            self.popen.send_signal(signum)

    def stop(self, signum=signal.SIGTERM, timeout=15.0):
        """Send signum, wait for the exit; kill after timeout; the exit code."""
        self.send_signal(signum)
        try:
            return self.popen.wait(timeout)
        except subprocess.TimeoutExpired:
            self.popen.kill()
            self.popen.wait(5)
            raise AssertionError(f'{self.name} did not exit within {timeout} s of {signum}')
        finally:
            self._out.close()
            self._err.close()

    def kill(self):
        """SIGKILL the process and reap it."""
        if self.alive():
            self.popen.kill()
        self.popen.wait(5)
        self._out.close()
        self._err.close()

    def output(self):
        """Return stdout and stderr text so far."""
        return (self.out_path.read_text(errors='replace') + '\n'
                + self.err_path.read_text(errors='replace'))


class Processes:
    """Starts the planner and loggers of one test and ends every one of them."""

    def __init__(self, domain_id, log_dir):
        """Remember the domain id and the log folder."""
        self.domain_id = domain_id
        self.log_dir = Path(log_dir)
        self.started = []

    def start(self, name, command):
        """Start a process in the test's domain."""
        process = Process(name, command, ros_env(self.domain_id), self.log_dir)
        self.started.append(process)
        return process

    def planner(self):
        """Start the real planner_node process (its entry point)."""
        return self.start('planner', [VENV_BIN / 'planner_node'])

    def logger(self, output_dir, *extra, name='logger'):
        """Start a logger_node process recording to output_dir; extra are more --ros-args."""
        return self.start(name, [VENV_BIN / 'logger_node', '--ros-args',
                                 '-p', f'output_dir:={output_dir}', *extra])

    def end_all(self):
        """Terminate every process still running (SIGTERM, then SIGKILL)."""
        for process in self.started:
            if process.alive():
                try:
                    process.stop(signal.SIGTERM, timeout=5.0)
                except AssertionError:
                    pass
            else:
                process.kill()


def wait_until_done(future, timeout_s, interval_s=0.01):
    """Return whether an rclpy future (spun by another thread) is done within timeout_s."""
    deadline = time.monotonic() + timeout_s
    while not future.done() and time.monotonic() < deadline:
        time.sleep(interval_s)
    return future.done()


def wait_for(predicate, timeout, interval=0.05, message='condition'):
    """Poll predicate until true; AssertionError after timeout seconds."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(interval)
    raise AssertionError(f'timed out after {timeout} s waiting for {message}')


def msg_to_plain(msg):
    """Convert an rclpy message to plain Python values (dicts, lists, floats), as the reader."""
    if hasattr(msg, 'get_fields_and_field_types'):
        return {name: msg_to_plain(getattr(msg, name))
                for name in msg.get_fields_and_field_types()}
    if isinstance(msg, (list, tuple)) or type(msg).__name__ in ('array', 'ndarray'):
        return [msg_to_plain(v) for v in msg]
    if hasattr(msg, 'item'):
        return msg.item()
    return msg


def field_differences(expected, actual, path=''):
    """Return the paths of fields that differ between two plain values (NaN equals NaN)."""
    if isinstance(expected, dict) and isinstance(actual, dict):
        if expected.keys() != actual.keys():
            return [f'{path}: fields {sorted(expected)} != {sorted(actual)}']
        return [d for key in expected
                for d in field_differences(expected[key], actual[key], f'{path}.{key}')]
    if isinstance(expected, list) and isinstance(actual, list):
        if len(expected) != len(actual):
            return [f'{path}: length {len(expected)} != {len(actual)}']
        return [d for i, (e, a) in enumerate(zip(expected, actual))
                for d in field_differences(e, a, f'{path}[{i}]')][:5]
    if isinstance(expected, float) and isinstance(actual, float):
        if expected == actual or (math.isnan(expected) and math.isnan(actual)):
            return []
        return [f'{path}: {expected!r} != {actual!r}']
    if expected != actual or type(expected) is not type(actual):
        return [f'{path}: {expected!r} != {actual!r}']
    return []


def fingerprint(topic, plain):
    """Return a hashable identity of one message (topic and every field value)."""
    return topic, json.dumps(plain, sort_keys=True)


def read_bag_isolated(output_dir):
    """
    Read a recording in a `python -I` child that imports neither ROS nor this package.

    Checks that the `mcap` reader decodes every listed split to the same messages as rosbags.
    """
    env = {'PATH': os.environ.get('PATH', ''), 'HOME': os.environ.get('HOME', '/tmp')}
    done = subprocess.run([str(PYTHON), '-I', '-c', ISOLATED_READER, str(output_dir)],
                          env=env, cwd='/', capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout.strip().splitlines()[-1])
    assert result['imported'] == [], result['imported']
    assert {encoding for *_, encoding, _ in result['mcap_messages']} <= {'ros2msg'}
    mcap = [[topic, stamp, msg] for _, topic, stamp, _, msg in result['mcap_messages']]
    differences = field_differences(result['messages'], mcap)
    assert not differences, f'the mcap reader decodes differently: {differences}'
    return result


def recorded_count(output_dir):
    """Count the messages a recording's metadata.yaml lists (0 before the first split)."""
    import yaml
    meta = Path(output_dir) / 'metadata.yaml'
    if not meta.is_file():
        return 0
    return yaml.safe_load(meta.read_text())['rosbag2_bagfile_information']['message_count']


class PlanClient:
    """In-process rclpy node: subscribes to the plan topics (before any plan) and calls plans."""

    def __init__(self, domain_id, planner_node='cruise_planner'):
        """Start an rclpy context on domain_id: subscriber and client of planner_node's."""
        import rclpy
        from rclpy.context import Context
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.signals import SignalHandlerOptions
        from cruise_planner.interface import plan_topic_qos
        from cruise_planner_msgs.msg import HeadingProfile, RouteSummary, Trajectory
        from cruise_planner_msgs.srv import PlanRoute
        os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
        self._rclpy = rclpy
        self.PlanRoute = PlanRoute
        self.context = Context()
        rclpy.init(context=self.context, domain_id=domain_id,
                   signal_handler_options=SignalHandlerOptions.NO)
        self.node = rclpy.create_node('logger_test_client', context=self.context)
        self.topics = tuple(f'/{planner_node}/{short}'
                            for short in ('trajectory', 'heading', 'summary'))
        self.received = {topic: [] for topic in self.topics}
        self._lock = threading.Lock()
        for topic, kind in zip(self.topics, (Trajectory, HeadingProfile, RouteSummary)):
            self.node.create_subscription(kind, topic, lambda m, t=topic: self._on(t, m),
                                          plan_topic_qos())
        self.client = self.node.create_client(PlanRoute, f'/{planner_node}/plan_route')
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._stop = threading.Event()
        self._thread.start()

    def _spin(self):
        while not self._stop.is_set() and self.context.ok():
            self.executor.spin_once(timeout_sec=0.05)

    def _on(self, topic, msg):
        with self._lock:
            self.received[topic].append(msg)

    def count(self, topic):
        """Return the number of messages received so far on topic."""
        with self._lock:
            return len(self.received[topic])

    def plain(self, topic):
        """Return the messages received on topic, as plain values, in order."""
        with self._lock:
            return [msg_to_plain(m) for m in self.received[topic]]

    def plan(self, timeout=120.0):
        """Call plan_route with the default request (Zagreb-London); wait for its messages."""
        assert self.client.wait_for_service(timeout_sec=60.0), 'no plan_route service'
        from cruise_planner.nodes.service_handshake import handshake
        handshake(self.client, wait_until_done)
        before = {topic: self.count(topic) for topic in self.topics}
        future = self.client.call_async(self.PlanRoute.Request())
        wait_for(future.done, timeout, message='the plan_route response')
        response = future.result()
        assert response.success, response.message
        models = len(response.trajectories)
        wait_for(lambda: all(self.count(t) >= before[t] + models for t in self.topics), 10.0,
                 message='the plan messages at the test subscriber')
        return response

    def close(self):
        """Stop spinning, destroy the node, shut the context down."""
        self._stop.set()
        self._thread.join(5.0)
        self.executor.shutdown(timeout_sec=2.0)
        self.node.destroy_node()
        self._rclpy.try_shutdown(context=self.context)


@pytest.fixture
def procs(ros_domain, tmp_path):
    """Start processes for one test; end every one of them afterwards."""
    processes = Processes(ros_domain, tmp_path)
    yield processes
    processes.end_all()


@pytest.fixture
def client(ros_domain):
    """Run the in-process test subscriber and plan_route client."""
    plan_client = PlanClient(ros_domain)
    yield plan_client
    plan_client.close()
