# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The planner node (``cruise_planner``): route planning as a ROS 2 service and action.

Interfaces (``~`` is ``/cruise_planner``):

- service ``~/plan_route`` (cruise_planner_msgs/srv/PlanRoute);
- service ``~/list_aircraft`` (cruise_planner_msgs/srv/ListAircraft): the aircraft ids a
  request may name (the registry cruise_planner.fleet, loaded and checked at start) and
  their data;
- action ``~/plan_route_action`` (cruise_planner_msgs/action/PlanRoute): feedback with the
  model being planned and the fraction of the whole goal, from the physics progress callback;
  cancelling stops the integration at the next chunk of samples;
- topics ``~/trajectory``, ``~/heading``, ``~/summary``, ``~/nav_log`` (one message per
  requested model per plan) and ``~/path/<model>`` (nav_msgs/Path, local ENU frame),
  reliable and transient local (``interface.plan_topic_qos``) so that late subscribers get
  the latest plans.

Concurrency: the service and the action share one reentrant callback group, so under the
MultiThreadedExecutor of spin.run_node a long plan does not block a short one (the compiled
kernels release the GIL). At most ``max_concurrent_requests`` plans run at once; past that a
request is answered at once with BUSY. The executor has more threads than the largest allowed
cap, so a BUSY answer (and parameter services, cancel requests) never waits for a plan.

Robustness: every exception inside a callback becomes success=false with INTERNAL and is
logged; nothing propagates into the executor. The service and the action's services queue up
to ``interface.SERVICE_QUEUE_DEPTH`` requests. Parameters (declared with the values of
config/planner.yaml) are range-checked by their descriptors and checked for meaning (known
aircraft, route, models, integrator) by an on-set callback, at start (bad values: exit code 2)
and when set at run time (rejected with a reason, the old value kept).
"""

import gc
import os
import sys
import threading
import time
import traceback
from typing import List, Optional

from cruise_planner import config
from cruise_planner import fleet
from cruise_planner import interface
from cruise_planner.conversion import messages as convert
from cruise_planner.interface import error_code_of, ErrorCode
from cruise_planner.nodes.spin import run_node
from cruise_planner.physics import (
    MODEL_NAMES, plan, PlannerSettings, PlanningError, TRAJECTORY_FIELDS)
from cruise_planner.physics.atmosphere import MAX_ALTITUDE_M
from cruise_planner.physics.request import (
    INTEGRATORS, MAX_SAMPLE_INTERVAL_S, MIN_SAMPLE_INTERVAL_S)
from cruise_planner.resolver import RequestDefaults, RequestInputs, resolve_request
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.msg import HeadingProfile, NavLog, RouteSummary, Trajectory
from cruise_planner_msgs.srv import ListAircraft
from cruise_planner_msgs.srv import PlanRoute
from nav_msgs.msg import Path
import numpy as np
from rcl_interfaces.msg import (
    FloatingPointRange, IntegerRange, ParameterDescriptor, SetParametersResult)
import rclpy
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.exceptions import ParameterException
from rclpy.node import Node
import yaml

#: Upper end of max_concurrent_requests; the executor gets this many threads plus spares.
MAX_CONCURRENT_LIMIT = 16
SPARE_THREADS = 4
#: Shortest interval between two action feedback messages (first and last always sent) [s].
FEEDBACK_PERIOD_S = 0.005
#: How long a finished goal's result is kept for a late get_result call [s].
RESULT_TIMEOUT_S = 60
LOG_ID_LENGTH = 40


def _float(description, low, high, read_only=False):
    return ParameterDescriptor(description=description, read_only=read_only,
                               floating_point_range=[FloatingPointRange(
                                   from_value=float(low), to_value=float(high), step=0.0)])


def _int(description, low, high, read_only=False):
    return ParameterDescriptor(description=description, read_only=read_only,
                               integer_range=[IntegerRange(from_value=int(low),
                                                           to_value=int(high), step=1)])


def _text(description, read_only=False):
    return ParameterDescriptor(description=description, read_only=read_only)


#: (name, descriptor) of every parameter; the default values are config/planner.yaml's.
PARAMETERS = (
    ('default_aircraft', _text(
        'Aircraft for requests with an empty aircraft: an id of ~/list_aircraft (any case)')),
    ('default_cruise_altitude_m', _float(
        'Cruise altitude for requests with cruise_altitude_m = 0 [m]', 1.0, MAX_ALTITUDE_M)),
    ('default_mach', _float('Cruise Mach number for requests with mach = 0 [-]', 0.1, 1.0)),
    ('default_earth_models', _text(
        'Earth models for requests with empty earth_models: each of '
        f'{", ".join(MODEL_NAMES)} at most once')),
    ('default_integrator', _text(
        f'Integrator for requests with an empty integrator: one of {", ".join(INTEGRATORS)}')),
    ('default_sample_interval_s', _float(
        'Output sample interval for requests with sample_interval_s = 0 [s]',
        MIN_SAMPLE_INTERVAL_S, MAX_SAMPLE_INTERVAL_S)),
    ('default_route', _text(
        'Route (a name in config/routes.yaml) for requests with origin and destination '
        'both at (0, 0)')),
    ('max_samples', _int(
        'Cap on samples per trajectory; requests that would exceed it are INVALID_REQUEST',
        100, 1000000)),
    ('max_concurrent_requests', _int(
        'Plans computed at once (service and action together); more are answered BUSY',
        1, MAX_CONCURRENT_LIMIT)),
    ('rk4_max_step_s', _float('Largest RK4 step [s] (the step divides the sample '
                              'interval)', 0.01, 600.0)),
    ('bank_limit_deg', _float('Bank angle limit of the guidance [deg]', 1.0, 60.0)),
    ('level_change_vertical_speed_mps', _float(
        'Vertical speed of a climb or descent to the new level of a waypoint, at most (as the '
        'thrust permits) [m/s]', 0.5, 30.0)),
    ('history_depth', _int(
        'Plans kept per topic for late subscribers (transient local keep-last depth)',
        1, 1000, read_only=True)),
    ('path_frame_id', _text(
        'frame_id of the published headers: the local ENU frame at the route origin')),
    ('path_max_poses', _int(
        'Most poses per published nav_msgs/Path (evenly thinned, ends kept); 0 = every '
        'sample', 0, 1000000)),
)


def _shorten(text, limit=LOG_ID_LENGTH):
    return text if len(text) <= limit else f'{text[:limit]}...({len(text)} chars)'


class PlannerNode(Node):
    """The ``cruise_planner`` node: PlanRoute service and action, plan topics."""

    def __init__(self, **kwargs):
        """
        Declare and check the parameters, warm up the planner, create the interfaces.

        Raises ValueError with a readable message for invalid parameters (spin.run_node then
        exits with code 2). Keyword arguments go to rclpy.node.Node (context, cli_args, ...).
        """
        super().__init__(interface.PLANNER_NODE, **kwargs)
        try:
            self._setup()
        except Exception:
            self.destroy_node()
            raise

    # --- set-up ---------------------------------------------------------------------------

    def _setup(self):
        try:
            self._routes, _ = config.load_routes()
            self._fleet = fleet.fleet()
        except (OSError, KeyError, TypeError, ValueError, yaml.YAMLError) as error:
            raise ValueError(f'cannot read the routes and aircraft in {config.config_dir()}: '
                             f'{type(error).__name__}: {error}') from None
        self._slots_lock = threading.Lock()
        self._active = 0
        self._publish_lock = threading.Lock()
        self._closing = threading.Event()
        self.add_on_set_parameters_callback(self._check_parameters)
        defaults = config.load_planner_defaults()
        for name, descriptor in PARAMETERS:
            try:
                self.declare_parameter(name, defaults[name], descriptor)
            except ParameterException as error:
                raise ValueError(f'invalid parameter {name!r}: {error}') from None
            except TypeError as error:
                raise ValueError(f'invalid parameter {name!r}: {error}') from None
        self._warm_up()

        depth = self.get_parameter('history_depth').value
        qos = interface.plan_topic_qos(depth)
        own = interface.private_name
        self._trajectory_pub = self.create_publisher(
            Trajectory, own(interface.TRAJECTORY_TOPIC), qos)
        self._heading_pub = self.create_publisher(
            HeadingProfile, own(interface.HEADING_TOPIC), qos)
        self._summary_pub = self.create_publisher(RouteSummary, own(interface.SUMMARY_TOPIC), qos)
        self._path_pubs = {
            model: self.create_publisher(Path, own(interface.path_topic(model)), qos)
            for model in MODEL_NAMES}
        self._nav_log_pub = self.create_publisher(NavLog, own(interface.NAV_LOG_TOPIC), qos)
        group = ReentrantCallbackGroup()
        service_qos = interface.service_qos()
        self._service = self.create_service(
            PlanRoute, own(interface.PLAN_ROUTE_SERVICE), self._on_service,
            qos_profile=service_qos, callback_group=group)
        self._action = ActionServer(
            self, PlanRouteAction, own(interface.PLAN_ROUTE_ACTION),
            execute_callback=self._on_goal,
            goal_callback=lambda goal: GoalResponse.ACCEPT,
            cancel_callback=lambda goal_handle: CancelResponse.ACCEPT,
            callback_group=group, result_timeout=RESULT_TIMEOUT_S,
            goal_service_qos_profile=service_qos, result_service_qos_profile=service_qos,
            cancel_service_qos_profile=service_qos)
        self._create_aircraft_listing(group, service_qos)
        self.get_logger().info(
            f'ready: {self.get_fully_qualified_name()}/plan_route (service) and '
            f'{self.get_fully_qualified_name()}/plan_route_action (action); at most '
            f'{self.get_parameter("max_concurrent_requests").value} concurrent plans')

    def _warm_up(self):
        """Plan the default route once: loads the compiled kernels, checks the defaults."""
        started = time.perf_counter()
        defaults, settings = self._snapshot()
        try:
            request, aircraft = resolve_request(RequestInputs(), defaults, self._aircraft)
            plan(request, aircraft, settings)
        except PlanningError as error:
            raise ValueError(f'the default parameters do not give a valid plan: {error}') \
                from None
        self.get_logger().debug(f'warm-up plan in {time.perf_counter() - started:.2f} s')

    def _check_parameters(self, parameters):
        """Check the meaning of new values (ranges are the descriptors' job)."""
        for parameter in parameters:
            reason = self._parameter_problem(parameter.name, parameter.value)
            if reason is not None:
                return SetParametersResult(successful=False,
                                           reason=f'{parameter.name}: {reason}')
        return SetParametersResult(successful=True)

    def _parameter_problem(self, name, value):
        if name == 'default_aircraft' and not self._fleet.knows(value):
            return (f'unknown aircraft {_shorten(str(value))!r}; known: '
                    f'{", ".join(self._fleet.ids)}')
        if name == 'default_route' and value not in self._routes:
            return (f'unknown route {_shorten(str(value))!r}; known: '
                    f'{", ".join(sorted(self._routes))}')
        if name == 'default_integrator' and value not in INTEGRATORS:
            return f'must be one of {", ".join(INTEGRATORS)}, got {_shorten(str(value))!r}'
        if name == 'default_earth_models':
            models = list(value)
            if not models or any(m not in MODEL_NAMES for m in models) or len(set(models)) != len(
                    models):
                return (f'must name each of {", ".join(MODEL_NAMES)} at most once (at least '
                        f'one), got {models}')
        if name == 'path_frame_id' and (not value or not str(value).isprintable()):
            return 'must be a non-empty printable frame name'
        return None

    # --- per-request state ----------------------------------------------------------------

    def _snapshot(self):
        """Return the defaults and planner settings of the current parameter values."""
        values = {name: self.get_parameter(name).value for name, _ in PARAMETERS}
        return (RequestDefaults.from_parameters(values, self._routes),
                PlannerSettings.from_parameters(values))

    def _aircraft(self, name):
        return self._fleet.aircraft_named(name)

    def _acquire_slot(self):
        cap = self.get_parameter('max_concurrent_requests').value
        with self._slots_lock:
            if self._active >= cap:
                return False
            self._active += 1
            return True

    def _release_slot(self):
        with self._slots_lock:
            self._active -= 1

    # --- the one planning path of service and action --------------------------------------

    def _serve(self, kind, request, result, progress_factory=None):
        """Plan ``request`` into ``result`` (response or action result); never raise."""
        started = time.perf_counter()
        route_id = _shorten(request.route_id)
        models = ','.join(_shorten(m, 20) for m in request.earth_models[:4]) or 'default'
        try:
            if not self._acquire_slot():
                convert.fill_error(result, ErrorCode.BUSY, 'busy: already computing the maximum '
                                   f'of {self.get_parameter("max_concurrent_requests").value} '
                                   'concurrent plans (max_concurrent_requests); retry later')
            else:
                try:
                    self._plan_into(request, result, progress_factory)
                finally:
                    self._release_slot()
            if result.success:
                route_id = _shorten(result.summaries[0].route_id)
                models = ','.join(s.earth_model for s in result.summaries)
        except Exception as error:  # noqa: B902 - the node must never die of a request
            self.get_logger().error(f'{kind}: internal error: {error!r}')
            self.get_logger().error(_traceback())
            try:
                convert.fill_error(result, ErrorCode.INTERNAL,
                                   f'internal error: {type(error).__name__}: {error}')
            except Exception:  # noqa: B902
                pass
        outcome = 'OK' if result.success else (
            f'{_code_name(result.error_code)} '
            f'({_shorten(result.message, 120)})')
        self.get_logger().info(
            f'{kind} route_id={route_id!r} models={models}: {outcome} in '
            f'{(time.perf_counter() - started) * 1e3:.1f} ms')
        return result

    def _plan_into(self, request, result, progress_factory):
        defaults, settings = self._snapshot()
        try:
            route, aircraft = resolve_request(convert.to_inputs(request), defaults,
                                              self._aircraft)
            progress = (progress_factory or self._service_progress)(route)
            # Replays in the rotating-ellipsoid world are not part of the ROS interface
            # (yet): do not spend the time on them.
            route_plan = plan(route, aircraft, settings, progress=progress, replays=False)
        except PlanningError as error:
            convert.fill_error(result, error_code_of(error), str(error))
            return
        problem = _non_finite(route_plan)
        if problem is not None:
            convert.fill_error(result, ErrorCode.INTERNAL, f'internal error: {problem}')
            return
        header = convert.make_header(self.get_clock().now().to_msg(),
                                     self.get_parameter('path_frame_id').value)
        convert.fill_result(result, route_plan, header)
        self._publish(route_plan, result, header)

    def _service_progress(self, route):
        """Return the progress callback of a service request: it stops only on close."""
        return lambda model, fraction, sim_time_s, to_go_m: not self._closing.is_set()

    def _publish(self, route_plan, result, header):
        max_poses = self.get_parameter('path_max_poses').value
        paths = [convert.path_cdr(m.trajectory, header, max_poses) for m in route_plan.models]
        with self._publish_lock:
            for trajectory, summary, nav_log, model, path in zip(
                    result.trajectories, result.summaries, result.nav_logs, route_plan.models,
                    paths):
                self._trajectory_pub.publish(trajectory)
                self._heading_pub.publish(convert.heading_msg(
                    model.trajectory, trajectory.route_id, model.earth_model, header))
                self._summary_pub.publish(summary)
                self._nav_log_pub.publish(nav_log)
                self._path_pubs[model.earth_model].publish(path)

    # --- callbacks ------------------------------------------------------------------------

    def _create_aircraft_listing(self, group, service_qos):
        """Create ``~/list_aircraft``: the fleet does not change while the node runs."""
        self._list_aircraft_service = self.create_service(
            ListAircraft, interface.private_name(interface.LIST_AIRCRAFT_SERVICE),
            self._on_list_aircraft, qos_profile=service_qos, callback_group=group)

    def _on_list_aircraft(self, request, response):
        """Answer a ListAircraft request: every known aircraft type and the default one."""
        try:
            default = self._fleet.aircraft_named(
                self.get_parameter('default_aircraft').value).name
            return convert.fill_aircraft_list(response, self._fleet.listing(), default)
        except Exception as error:  # noqa: B902 - the node must never die of a request
            self.get_logger().error(f'list_aircraft: internal error: {error!r}')
            self.get_logger().error(_traceback())
            return ListAircraft.Response()

    def _on_service(self, request, response):
        """Answer a PlanRoute service request."""
        return self._serve('service', request, response)

    def _on_goal(self, goal_handle):
        """Execute a PlanRoute action goal: plan with feedback; honour cancel requests."""
        result = PlanRouteAction.Result()
        try:
            if goal_handle.is_cancel_requested:
                convert.fill_error(result, ErrorCode.CANCELED, 'goal: canceled before start')
            else:
                reporter = _FeedbackReporter(goal_handle, self._closing)
                self._serve('action', goal_handle.request, result, reporter.progress_for)
                if result.success:
                    reporter.finish(result)
            if result.success:
                goal_handle.succeed()
            elif result.error_code == ErrorCode.CANCELED and goal_handle.is_cancel_requested:
                goal_handle.canceled()
            else:
                goal_handle.abort()
        except Exception as error:  # noqa: B902 - the node must never die of a goal
            self.get_logger().error(f'action: internal error: {error!r}')
            self.get_logger().error(_traceback())
            convert.fill_error(result, ErrorCode.INTERNAL,
                               f'internal error: {type(error).__name__}: {error}')
            try:
                if goal_handle.is_active:
                    goal_handle.abort()
            except Exception:  # noqa: B902
                pass
        return result

    def close(self):
        """Stop running integrations (spin.run_node calls this before destruction)."""
        self._closing.set()


class _FeedbackReporter:
    """Turns the physics progress callback into action feedback over the whole goal."""

    def __init__(self, goal_handle, closing):
        self._goal = goal_handle
        self._closing = closing
        self._models = ()
        self._last_fraction = 0.0
        self._last_sent = 0.0

    def progress_for(self, route):
        """Return the physics progress callback for a resolved RouteRequest."""
        self._models = tuple(route.earth_models)
        return self.progress

    def progress(self, model, fraction, sim_time_s, distance_to_go_m):
        """Send (throttled) feedback; return False to cancel the integration."""
        if self._goal.is_cancel_requested or self._closing.is_set():
            return False
        overall = (self._models.index(model) + fraction) / len(self._models)
        self._send(model, overall, sim_time_s, distance_to_go_m, force=self._last_sent == 0.0)
        return True

    def finish(self, result):
        """Send the final feedback (fraction 1) from the last model's summary."""
        last = result.summaries[-1]
        self._send(last.earth_model, 1.0, last.flight_time_s, last.arrival_miss_m, force=True)

    def _send(self, model, fraction, sim_time_s, distance_to_go_m, force=False):
        now = time.monotonic()
        if not force and now - self._last_sent < FEEDBACK_PERIOD_S:
            return
        fraction = min(1.0, max(fraction, self._last_fraction))
        self._last_fraction = fraction
        self._last_sent = now
        feedback = PlanRouteAction.Feedback(
            earth_model=model, fraction_complete=float(fraction),
            sim_time_s=float(sim_time_s), distance_to_go_m=float(distance_to_go_m))
        self._goal.publish_feedback(feedback)


def _non_finite(route_plan):
    """Describe the first non-finite value in a plan; None if there is none."""
    for model in route_plan.models:
        for name in TRAJECTORY_FIELDS:
            if name in route_plan.unavailable_series:
                continue        # NaN by the aircraft model's design (the message says so)
            if not np.all(np.isfinite(getattr(model.trajectory, name))):
                return f'non-finite values in {model.earth_model} {name}'
    return None


def _traceback():
    return traceback.format_exc()


def _code_name(code):
    try:
        return ErrorCode(code).name
    except ValueError:
        return str(code)


def main(args: Optional[List[str]] = None) -> int:
    """
    Run the ``planner_node`` entry point: spin until SIGINT/SIGTERM, then end the process.

    Once the node is destroyed and rclpy is shut down (spin.run_node), the process ends with
    ``os._exit(code)`` after flushing, which skips the slow interpreter teardown of
    numba/llvmlite/scipy (docs/design-notes.md). Do not call this from Python code that must
    go on; use ``run_node(PlannerNode)`` there.
    """
    code = run_node(PlannerNode, args=args, threads=MAX_CONCURRENT_LIMIT + SPARE_THREADS)
    gc.collect()
    try:
        rclpy.get_default_context().destroy()    # the DDS participant leaves the graph now
    except Exception:  # noqa: B902 - exiting anyway
        pass
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


if __name__ == '__main__':
    main()
