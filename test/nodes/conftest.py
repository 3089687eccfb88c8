# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Fixtures of the planner node tests: a ROS domain per test module, clients, node processes.

Every module that uses ``ros_domain`` (directly or through the other fixtures) runs on its
own ROS_DOMAIN_ID in 1..101, claimed with an exclusive lock file so that concurrent pytest
runs on this machine do not collide, and with discovery limited to localhost. Both are set in
os.environ before rclpy.init and so are inherited by the node processes started here.
"""

import itertools
import math
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import threading
import time

from cruise_planner.interface import service_qos
from cruise_planner.nodes.domain_ids import claim_domain_id
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.srv import PlanRoute
import pytest
import rclpy
from rclpy.action import ActionClient
from rclpy.executors import SingleThreadedExecutor
from rclpy.signals import SignalHandlerOptions

ROOT = pathlib.Path(__file__).resolve().parents[2]
VENV_BIN = pathlib.Path(sys.executable).parent
PLANNER_EXE = VENV_BIN / 'planner_node'
PARAMS_FILE = ROOT / 'config' / 'planner.yaml'
SERVICE = '/cruise_planner/plan_route'
ACTION = '/cruise_planner/plan_route_action'
#: ROS domain ids usable here (the Jazzy docs: 0-101; 0 is everyone's default, so not used).
_module_counter = itertools.count()

#: A long route (Dubai - Singapore, ~5 800 km; longer ones now exceed the B747's fuel or the
#: flat model's rhumb line leaves +/-89.5 deg): at a 0.3 s sample interval each model has
#: ~73 000 samples (three models: ~0.8 s of integration, ~40 MB of result), so a plan runs
#: long enough to cancel it or to overlap another request.
LONG_ROUTE = ((25.2528, 55.3644), (1.3644, 103.9915))
LONG_SAMPLE_INTERVAL_S = 0.3
#: London (config/routes.yaml: 51 30 35 N, 0 07 05 W), written out independently here.
LONDON_DEG = (51.0 + 30.0 / 60.0 + 35.0 / 3600.0, -(7.0 / 60.0 + 5.0 / 3600.0))


@pytest.fixture(scope='module')
def ros_domain():
    """Give the module its own ROS_DOMAIN_ID (in os.environ, for child processes too)."""
    domain_id, lock = claim_domain_id(next(_module_counter))
    saved = {k: os.environ.get(k) for k in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE')}
    os.environ['ROS_DOMAIN_ID'] = str(domain_id)
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    try:
        yield domain_id
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value
        lock.close()


@pytest.fixture(scope='module')
def ros_context(ros_domain):
    """Return an initialised rclpy Context on the module's domain (rclpy signal handlers off)."""
    context = rclpy.Context()
    rclpy.init(context=context, domain_id=ros_domain,
               signal_handler_options=SignalHandlerOptions.NO)
    try:
        yield context
    finally:
        context.try_shutdown()


def wait_until(predicate, timeout_s, period_s=0.005):
    """Poll predicate() until true; return whether it became true within timeout_s."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(period_s)
    return bool(predicate())


class RosClient:
    """
    A client node spun by a background thread, with blocking helpers for the tests.

    rclpy 7.1.6's ActionClient registers a request's future only after sending it, so a fast
    answer handled by another thread in between is dropped ("Ignoring unexpected goal
    response", ros2/rclpy#1123) and the future never completes: seen here. So the node is
    spun by a SingleThreadedExecutor (callbacks run in the spinning thread) under ``lock``,
    and the action requests below are sent holding the same lock.
    """

    def __init__(self, context, name):
        """Create the node and start spinning it."""
        self.context = context
        self.node = rclpy.create_node(name, context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.lock = threading.RLock()
        self._running = True
        self._thread = threading.Thread(target=self._spin, daemon=True)
        self._thread.start()
        # Deep queues: a service's responses reach every client's reader, and the default
        # keep-last 10 loses this client's response when others' arrive first (seen here).
        self.service = self.node.create_client(PlanRoute, SERVICE, qos_profile=service_qos())
        self.action = ActionClient(self.node, PlanRouteAction, ACTION,
                                   goal_service_qos_profile=service_qos(),
                                   result_service_qos_profile=service_qos(),
                                   cancel_service_qos_profile=service_qos())

    def _spin(self):
        while self._running and self.context.ok():
            with self.lock:
                self.executor.spin_once(timeout_sec=0.005)
            time.sleep(0.0002)     # let a sender take the lock

    def wait_ready(self, timeout_s=30.0, process=None):
        """Wait for the planner's service and action server (fail early if process died)."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if process is not None and process.poll() is not None:
                raise AssertionError(f'planner exited with {process.returncode}:\n'
                                     f'{process.output()}')
            if self.service.service_is_ready() and self.action.server_is_ready():
                from cruise_planner.nodes.service_handshake import handshake
                handshake(self.service,
                          lambda future, timeout_s: wait_until(future.done, timeout_s))
                return
            time.sleep(0.05)
        raise AssertionError('planner service/action not available in time')

    def result(self, future, timeout_s=60.0, what='answer'):
        """Wait for an rclpy future; its result."""
        assert wait_until(future.done, timeout_s), f'no {what} within {timeout_s} s'
        return future.result()

    def call(self, request, timeout_s=60.0):
        """Call the PlanRoute service; the response."""
        return self.result(self.service.call_async(request), timeout_s)

    def send_goal_async(self, goal, feedback_callback=None):
        """Send an action goal (holding the lock); the future of its goal handle."""
        with self.lock:
            return self.action.send_goal_async(goal, feedback_callback=feedback_callback)

    def result_async(self, handle):
        """Ask for a goal's result (holding the lock); the future of the result response."""
        with self.lock:
            return handle.get_result_async()

    def cancel_async(self, handle):
        """Ask to cancel a goal (holding the lock); the future of the cancel response."""
        with self.lock:
            return handle.cancel_goal_async()

    def send_goal(self, goal, feedback=None, timeout_s=10.0):
        """Send an action goal; the accepted goal handle (feedback appended to a list)."""
        callback = None if feedback is None else (lambda msg: feedback.append(
            (time.monotonic(), msg.feedback)))
        handle = self.result(self.send_goal_async(goal, callback), timeout_s, 'goal response')
        assert handle.accepted
        return handle

    def close(self):
        """Stop spinning and destroy the node."""
        self._running = False
        self._thread.join(timeout=5.0)
        self.executor.shutdown(timeout_sec=2.0)
        self.action.destroy()
        self.node.destroy_node()


@pytest.fixture(scope='module')
def make_client(ros_context):
    """Return a factory of RosClient nodes on the module's context (closed at the end)."""
    clients = []

    def factory(name='test_client'):
        client = RosClient(ros_context, name)
        clients.append(client)
        return client
    yield factory
    for client in clients:
        client.close()


class PlannerProcess:
    """``planner_node`` started by its console entry point, output in a log file."""

    def __init__(self, ros_args=(), log_dir=None):
        """Start the process (inheriting os.environ: ROS_DOMAIN_ID, discovery range)."""
        self.command = [str(PLANNER_EXE), '--ros-args', '--params-file', str(PARAMS_FILE),
                        *ros_args]
        log_dir = pathlib.Path(log_dir or tempfile.gettempdir())
        self.log_path = log_dir / f'planner_{os.getpid()}_{time.monotonic_ns()}.log'
        self._log = open(self.log_path, 'wb')
        self.process = subprocess.Popen(self.command, stdout=self._log,
                                        stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                        cwd=ROOT, env=dict(os.environ), start_new_session=True)
        self.pid = self.process.pid
        self.returncode = None

    def poll(self):
        """Return the exit code, or None while running."""
        self.returncode = self.process.poll()
        return self.returncode

    def output(self):
        """Return what the process printed so far."""
        self._log.flush()
        return self.log_path.read_text(errors='replace')

    def stop(self, signum=signal.SIGTERM, timeout_s=5.0):
        """Send a signal and wait; return (exit code, seconds to exit); SIGKILL if stuck."""
        started = time.monotonic()
        if self.poll() is None:
            os.kill(self.pid, signum)
            try:
                self.returncode = self.process.wait(timeout=timeout_s)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=5.0)
                self.returncode = None
        elapsed = time.monotonic() - started
        self._log.close()
        return self.returncode, elapsed


@pytest.fixture(scope='module')
def start_planner(ros_domain, tmp_path_factory):
    """Return a factory starting planner_node processes; every one is stopped at the end."""
    processes = []
    log_dir = tmp_path_factory.mktemp('planner_logs')

    def factory(*ros_args):
        process = PlannerProcess(ros_args, log_dir)
        processes.append(process)
        return process
    yield factory
    for process in processes:
        process.stop(signal.SIGTERM)


def haversine_m(lat1_deg, lon1_deg, lat2_deg, lon2_deg, radius_m=6371000.0):
    """Great-circle distance (m) by the haversine formula, independent of the project's code."""
    p1, p2 = math.radians(lat1_deg), math.radians(lat2_deg)
    dp, dl = p2 - p1, math.radians(lon2_deg - lon1_deg)
    h = math.sin(dp / 2) ** 2 + math.cos(p1) * math.cos(p2) * math.sin(dl / 2) ** 2
    return 2 * radius_m * math.asin(math.sqrt(h))


def long_request(cls=PlanRoute.Request, models=('flat', 'sphere', 'rotating_sphere'),
                 route_id='long'):
    """Return a long-running request (LONG_ROUTE, 0.3 s samples) of the given message class."""
    request = cls()
    request.route_id = route_id
    (request.origin.latitude, request.origin.longitude), (
        request.destination.latitude, request.destination.longitude) = LONG_ROUTE
    request.earth_models = list(models)
    request.sample_interval_s = LONG_SAMPLE_INTERVAL_S
    return request


@pytest.fixture(scope='session')
def tools():
    """Return the helpers above for test modules (conftest is not importable by name)."""
    import types
    return types.SimpleNamespace(
        LONG_ROUTE=LONG_ROUTE, LONG_SAMPLE_INTERVAL_S=LONG_SAMPLE_INTERVAL_S,
        LONDON_DEG=LONDON_DEG, PARAMS_FILE=PARAMS_FILE, ROOT=ROOT,
        haversine_m=haversine_m, long_request=long_request, wait_until=wait_until)
