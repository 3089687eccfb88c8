# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The planner node (``cruise_planner``): route planning as a ROS 2 service and action.

Interfaces (``~`` is ``/cruise_planner``):

- service ``~/plan_route`` (cruise_planner_msgs/srv/PlanRoute);
- service ``~/list_aircraft`` (cruise_planner_msgs/srv/ListAircraft): the aircraft ids a
  request may name (the registry cruise_planner.fleet, loaded and checked on configure) and
  their data;
- service ``~/list_weather`` (cruise_planner_msgs/srv/ListWeather): the weather files of the
  ``weather_dir`` parameter and what each covers;
- action ``~/plan_route_action`` (cruise_planner_msgs/action/PlanRoute): feedback with the
  model being planned and the fraction of the whole goal, from the physics progress callback;
  cancelling stops the integration at the next chunk of samples;
- topics ``~/trajectory``, ``~/heading``, ``~/summary``, ``~/nav_log`` (one message per
  requested model per plan) and ``~/path/<model>`` (nav_msgs/Path, local ENU frame),
  reliable and transient local (``interface.plan_topic_qos``) so that late subscribers get
  the latest plans;
- ``/diagnostics`` (diagnostic_msgs/DiagnosticArray, 1 Hz, every lifecycle state): answers
  by outcome and the latency of the last plans (:mod:`cruise_planner.nodes.diagnostics`).

Lifecycle: with ``managed:=true`` the node is a managed node (rclpy.lifecycle), driven
through ``~/change_state`` and ``~/get_state`` (lifecycle_msgs) like nav2's servers; a
transition not available in the current state is answered success=false
(:mod:`cruise_planner.nodes.lifecycle`). Configure loads the configuration and creates the
endpoints; in every state but active, service requests are answered INACTIVE and goals
rejected; deactivate waits up to ``deactivate_timeout_s`` for the running plans (then cancels
them). Without it (the default) the node configures and activates itself at start.

Weather: a request's ``weather_id`` names a file of ``weather_dir``; anything else (a path,
``..``, a link out of the directory) is INVALID_REQUEST and logged as a warning. Fields are
read once per file version and kept in a cache of at most ``weather_cache_mb``
(``weather.cache.WeatherCache``, made on configure); the weather readers (xarray, cfgrib) are
imported on the first request that needs them, so a node that plans without weather never
loads them.

Concurrency: the service and the action share one reentrant callback group, so under the
MultiThreadedExecutor of spin.run_node a long plan does not block a short one (the compiled
kernels release the GIL). At most ``max_concurrent_requests`` plans run at once
(:mod:`cruise_planner.nodes.plan_slots`); past that a service request is answered at once
with BUSY and an action goal is rejected in its goal callback. The executor has more threads
than the largest allowed cap, so a BUSY answer (and parameter services, cancel requests) never
waits for a plan.

Robustness: every exception inside a callback becomes success=false with INTERNAL and is
logged; nothing propagates into the executor. The service and the action's services queue up
to ``interface.SERVICE_QUEUE_DEPTH`` requests. Parameters (declared with the values of
config/planner.yaml) are range-checked by their descriptors and checked for meaning (known
aircraft, route, models, integrator) by an on-set callback and on configure, at start
(unmanaged, bad values: exit code 2; managed: configure fails) and when set at run time
(rejected with a reason, the old value kept).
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
from cruise_planner.interface import error_code_of, ErrorCode, FeedbackStage
from cruise_planner.nodes.diagnostics import DiagnosticsPublisher, planner_status
from cruise_planner.nodes.diagnostics import PlannerStatistics
from cruise_planner.nodes.lifecycle import guard_change_state
from cruise_planner.nodes.plan_slots import Admission, PlanSlots
from cruise_planner.nodes.spin import run_node
from cruise_planner.physics import (
    MODEL_NAMES, plan, PlannerSettings, PlanningError, TRAJECTORY_FIELDS)
from cruise_planner.physics.atmosphere import MAX_ALTITUDE_M
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.planner import COMPARISON_STAGE, search_models, SEARCH_STAGE
from cruise_planner.physics.request import (
    GREAT_CIRCLE, INTEGRATORS, MAX_SAMPLE_INTERVAL_S, MIN_SAMPLE_INTERVAL_S, OBJECTIVES)
from cruise_planner.resolver import RequestDefaults, RequestInputs, resolve_inputs
from cruise_planner.weather.cache import WeatherCache
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.msg import HeadingProfile, NavLog, RouteSummary, Trajectory
from cruise_planner_msgs.srv import ListAircraft
from cruise_planner_msgs.srv import ListWeather
from cruise_planner_msgs.srv import PlanRoute
from nav_msgs.msg import Path
import numpy as np
from rcl_interfaces.msg import (
    FloatingPointRange, IntegerRange, ParameterDescriptor, SetParametersResult)
import rclpy
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.exceptions import ParameterException
from rclpy.lifecycle import LifecycleNodeMixin, TransitionCallbackReturn
from rclpy.node import Node
import yaml

#: Upper end of max_concurrent_requests; the executor gets this many threads plus spares.
MAX_CONCURRENT_LIMIT = 16
SPARE_THREADS = 4
#: Shortest interval between two action feedback messages (first and last always sent) [s].
FEEDBACK_PERIOD_S = 0.005
#: How long a finished goal's result is kept for a late get_result call [s].
RESULT_TIMEOUT_S = 60
#: How long a deactivation waits for plans it cancelled (past deactivate_timeout_s) [s].
CANCEL_WAIT_S = 5.0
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
    ('default_route_objective', _text(
        'Track for requests with an empty route_objective: one of '
        f'{", ".join(OBJECTIVES)}')),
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
    ('weather_dir', _text(
        'Directory of the weather files (GRIB2, NetCDF) requests name by weather_id; empty: '
        'no weather', read_only=True)),
    ('weather_cache_mb', _int(
        'Memory the loaded weather fields may take [MiB]; least recently used ones are '
        'dropped', 1, 1000000, read_only=True)),
    (interface.MANAGED_PARAMETER, ParameterDescriptor(
        description='Run as a managed (lifecycle) node: start unconfigured, then configure '
                    'and activate through ~/change_state', read_only=True)),
    ('deactivate_timeout_s', _float(
        'How long deactivate and shutdown wait for running plans to finish before cancelling '
        'them [s]', 0.0, 3600.0)),
    ('diagnostics_window', _int(
        'Requests (share rejected) and plans served (latency p50/p95) counted in the '
        '/diagnostics window', 1, 100000, read_only=True)),
)


def _shorten(text, limit=LOG_ID_LENGTH):
    return text if len(text) <= limit else f'{text[:limit]}...({len(text)} chars)'


class PlannerNode(LifecycleNodeMixin, Node):
    """
    The ``cruise_planner`` node: PlanRoute service and action, plan topics, /diagnostics.

    Unmanaged (``managed`` false, the default) it configures and activates itself in the
    constructor. Managed, it starts unconfigured, and the lifecycle transitions call the same
    steps: configure = :meth:`_configure` then :meth:`_create_endpoints`; activate = the plan
    publishers on, then the admission gate open; deactivate = the gate closed (new requests
    are refused: INACTIVE, goals rejected), the running plans finished, the publishers off;
    cleanup and shutdown = :meth:`_release`. /diagnostics is published in every state.
    """

    def __init__(self, **kwargs):
        """
        Declare the parameters, start /diagnostics; unmanaged, also configure and activate.

        Raises ValueError with a readable message for invalid parameters (spin.run_node then
        exits with code 2). Keyword arguments go to rclpy.node.Node (context, cli_args, ...).
        """
        Node.__init__(self, interface.PLANNER_NODE, **kwargs)
        try:
            self._start()
        except Exception:
            self.destroy_node()
            raise

    def _start(self):
        self._slots = PlanSlots()
        self._stop_plans = threading.Event()
        self._publish_lock = threading.Lock()
        self._endpoints = []            # destroy functions of what _create_endpoints made
        self._release_configuration()
        self.add_on_set_parameters_callback(self._check_parameters)
        self._declare_parameters()
        self.managed = bool(self.get_parameter(interface.MANAGED_PARAMETER).value)
        self._statistics = PlannerStatistics(self.get_parameter('diagnostics_window').value)
        self._start_diagnostics()
        if self.managed:
            # The lifecycle services in a reentrant group: ~/get_state answers while a
            # deactivation waits for running plans (the guard takes transitions one by one).
            LifecycleNodeMixin.__init__(self, callback_group=ReentrantCallbackGroup())
            guard_change_state(self)
            self.get_logger().info(
                f'unconfigured (managed): configure and activate it through '
                f'{self.get_fully_qualified_name()}/change_state')
        else:
            self._configure()
            self._create_endpoints()
            self._activate()

    def _declare_parameters(self):
        defaults = config.load_planner_defaults()
        for name, descriptor in PARAMETERS:
            try:
                self.declare_parameter(name, defaults[name], descriptor)
            except (ParameterException, TypeError) as error:
                raise ValueError(f'invalid parameter {name!r}: {error}') from None
            except KeyError:
                raise ValueError(f'parameter {name!r} has no default in '
                                 f'{config.config_dir()}/planner.yaml') from None

    # --- the steps of the lifecycle (the unmanaged node takes the first three at once) ------

    def _configure(self):
        """
        Load the configuration: routes, the aircraft, the weather cache; check every parameter.

        The one place where configuration is loaded; raises ValueError saying what is wrong.
        Ends with a warm-up plan of the default request.
        """
        try:
            routes, _ = config.load_routes()
            aircraft_registry = fleet.fleet()
        except (OSError, KeyError, TypeError, ValueError, yaml.YAMLError) as error:
            raise ValueError(f'cannot read the routes and aircraft in {config.config_dir()}: '
                             f'{type(error).__name__}: {error}') from None
        self._routes, self._fleet = routes, aircraft_registry
        self._weather = WeatherCache(
            self.get_parameter('weather_dir').value,
            self.get_parameter('weather_cache_mb').value * 2 ** 20, on_load=self._log_load)
        for name, _ in PARAMETERS:
            problem = self._parameter_problem(name, self.get_parameter(name).value)
            if problem is not None:
                raise ValueError(f'invalid parameter {name!r}: {problem}')
        self._warm_up()

    def _create_endpoints(self):
        """Create the plan publishers, the service and the action: the one place for them."""
        qos = interface.plan_topic_qos(self.get_parameter('history_depth').value)
        own = interface.private_name
        self._trajectory_pub = self._add_publisher(
            Trajectory, own(interface.TRAJECTORY_TOPIC), qos)
        self._heading_pub = self._add_publisher(
            HeadingProfile, own(interface.HEADING_TOPIC), qos)
        self._summary_pub = self._add_publisher(
            RouteSummary, own(interface.SUMMARY_TOPIC), qos)
        self._path_pubs = {
            model: self._add_publisher(Path, own(interface.path_topic(model)), qos)
            for model in MODEL_NAMES}
        self._nav_log_pub = self._add_publisher(NavLog, own(interface.NAV_LOG_TOPIC), qos)
        group = ReentrantCallbackGroup()
        self._add_service(PlanRoute, own(interface.PLAN_ROUTE_SERVICE), self._on_service, group)
        self._add_service(ListAircraft, own(interface.LIST_AIRCRAFT_SERVICE),
                          self._on_list_aircraft, group)
        self._add_service(ListWeather, own(interface.LIST_WEATHER_SERVICE),
                          self._on_list_weather, group)
        service_qos = interface.service_qos()
        action = ActionServer(
            self, PlanRouteAction, own(interface.PLAN_ROUTE_ACTION),
            execute_callback=self._on_goal, goal_callback=self._on_goal_request,
            handle_accepted_callback=self._on_goal_accepted,
            cancel_callback=lambda goal_handle: CancelResponse.ACCEPT,
            callback_group=group, result_timeout=RESULT_TIMEOUT_S,
            goal_service_qos_profile=service_qos, result_service_qos_profile=service_qos,
            cancel_service_qos_profile=service_qos)
        self._endpoints.append(action.destroy)

    def _activate(self):
        """Admit requests (the publishers are on already)."""
        self._stop_plans.clear()
        self._slots.open_gate()
        name = self.get_fully_qualified_name()
        self.get_logger().info(
            f'ready: {name}/plan_route (service) and {name}/plan_route_action (action); at '
            f'most {self.get_parameter("max_concurrent_requests").value} concurrent plans')

    def _finish_running_plans(self):
        """Wait for the running plans (gate closed); past deactivate_timeout_s cancel them."""
        timeout_s = self.get_parameter('deactivate_timeout_s').value
        running = self._slots.active
        if running:
            self.get_logger().info(f'waiting for {running} running plan(s) to finish (at most '
                                   f'deactivate_timeout_s = {timeout_s:g} s)')
        if not self._slots.wait_idle(timeout_s):
            self.get_logger().warning(
                f'{self._slots.active} plan(s) still running after deactivate_timeout_s = '
                f'{timeout_s:g} s: cancelling them')
            self._stop_plans.set()
            if not self._slots.wait_idle(CANCEL_WAIT_S):
                self.get_logger().error(f'{self._slots.active} plan(s) did not stop within '
                                        f'{CANCEL_WAIT_S:g} s of being cancelled')

    def _release(self):
        """Destroy the endpoints and forget the configuration (cleanup, shutdown, error)."""
        for destroy in reversed(self._endpoints):
            try:
                destroy()
            except Exception as error:  # noqa: B902 - release the others all the same
                self.get_logger().error(f'releasing an endpoint: {error!r}')
        self._endpoints = []
        self._release_configuration()

    def _release_configuration(self):
        self._routes = None             # None: not configured
        self._fleet = None
        self._weather = None

    def _add_publisher(self, msg_type, name, qos):
        if self.managed:
            publisher = self.create_lifecycle_publisher(msg_type, name, qos)
            self._endpoints.append(lambda: self.destroy_lifecycle_publisher(publisher))
        else:
            publisher = self.create_publisher(msg_type, name, qos)
            self._endpoints.append(lambda: self.destroy_publisher(publisher))
        return publisher

    def _add_service(self, srv_type, name, callback, group):
        service = self.create_service(srv_type, name, callback,
                                      qos_profile=interface.service_qos(), callback_group=group)
        self._endpoints.append(lambda: self.destroy_service(service))
        return service

    # --- lifecycle transitions (managed) --------------------------------------------------

    def on_configure(self, state):
        """Load the configuration and create the endpoints (publishers off, gate closed)."""
        return self._transition('configure', self._configure, self._create_endpoints)

    def on_activate(self, state):
        """Switch the publishers on, then admit requests."""
        return self._transition('activate', lambda: self._check(super(
            PlannerNode, self).on_activate(state)), self._activate)

    def on_deactivate(self, state):
        """Refuse new requests, finish the running ones, switch the publishers off."""
        return self._transition('deactivate', self._slots.close_gate, self._finish_running_plans,
                                lambda: self._check(super(PlannerNode, self).on_deactivate(state)))

    def on_cleanup(self, state):
        """Release the endpoints and the configuration."""
        return self._transition('cleanup', self._release)

    def on_shutdown(self, state):
        """From any state: refuse new requests, finish the running ones, release everything."""
        return self._transition('shutdown', self._slots.close_gate, self._finish_running_plans,
                                self._release)

    def on_error(self, state):
        """After a failed transition: stop the running plans, release everything."""
        self._slots.close_gate()
        self._stop_plans.set()
        return self._transition('error recovery', self._release)

    def _transition(self, name, *steps):
        """Run the steps of a transition: SUCCESS, FAILURE (ValueError) or ERROR (a bug)."""
        self.get_logger().info(f'lifecycle: {name}')
        try:
            for step in steps:
                step()
        except ValueError as error:
            self.get_logger().error(f'{name} failed: {error}')
            self._slots.close_gate()
            self._release()
            return TransitionCallbackReturn.FAILURE
        except Exception as error:  # noqa: B902 - reported as ERROR, the node goes on
            self.get_logger().error(f'{name}: internal error: {error!r}')
            self.get_logger().error(_traceback())
            return TransitionCallbackReturn.ERROR
        return TransitionCallbackReturn.SUCCESS

    @staticmethod
    def _check(outcome):
        if outcome != TransitionCallbackReturn.SUCCESS:
            raise RuntimeError(f'a managed publisher refused the transition: {outcome}')

    def _state_label(self):
        """Return the lifecycle state's label; 'active' for the unmanaged node."""
        return self._state_machine.current_state[1] if self.managed else 'active'

    # --- diagnostics ----------------------------------------------------------------------

    def _start_diagnostics(self):
        self._diagnostics = DiagnosticsPublisher(
            self, lambda name, hardware_id: planner_status(
                name, hardware_id, self._statistics.figures(), self._state_label(),
                self.managed, self._slots.active))

    # --- parameters -----------------------------------------------------------------------

    def _warm_up(self):
        """Plan the default route once: loads the compiled kernels, checks the defaults."""
        started = time.perf_counter()
        defaults, settings = self._snapshot()
        try:
            resolved = resolve_inputs(RequestInputs(), defaults, self._aircraft)
            plan(resolved.request, resolved.aircraft, settings, replays=False)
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
        """Return why a value is wrong, or None; aircraft and route once configured only."""
        configured = self._routes is not None
        if name == 'default_aircraft' and configured and not self._fleet.knows(value):
            return (f'unknown aircraft {_shorten(str(value))!r}; known: '
                    f'{", ".join(self._fleet.ids)}')
        if name == 'default_route' and configured and value not in self._routes:
            return (f'unknown route {_shorten(str(value))!r}; known: '
                    f'{", ".join(sorted(self._routes))}')
        if name == 'default_integrator' and value not in INTEGRATORS:
            return f'must be one of {", ".join(INTEGRATORS)}, got {_shorten(str(value))!r}'
        if name == 'default_route_objective' and value not in OBJECTIVES:
            return f'must be one of {", ".join(OBJECTIVES)}, got {_shorten(str(value))!r}'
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

    def _weather_field(self, weather_id):
        """Return the field of a request's weather_id; rejected ids are logged (a warning)."""
        try:
            self._weather.path_of(weather_id)
        except InvalidRequest as error:
            self.get_logger().warning(f'weather_id rejected: {error.reason}')
            raise
        return self._weather.field(weather_id)

    def _log_load(self, weather_id, field, seconds):
        self.get_logger().info(
            f'weather: loaded {_shorten(weather_id)} ({field.nbytes / 2 ** 20:.1f} MiB, '
            f'{field.bounds_text()}) in {seconds:.2f} s')

    def _admit(self, reserve=False):
        """Take a plan slot; return None, or the refusal as (ErrorCode, message)."""
        cap = self.get_parameter('max_concurrent_requests').value
        if self._state_label() != 'active':
            # The state machine enters 'deactivating' a moment before on_deactivate closes
            # the gate: a request in between is refused all the same.
            admission = Admission.CLOSED
        else:
            admission = self._slots.take(cap, reserve)
        if admission is Admission.TAKEN:
            return None
        if admission is Admission.FULL:
            return ErrorCode.BUSY, (f'busy: already computing the maximum of {cap} concurrent '
                                    'plans (max_concurrent_requests); retry later')
        return ErrorCode.INACTIVE, (
            f'inactive: the planner is {self._state_label()} (a managed node) and takes no '
            'requests; retry once it is activated')

    # --- the one planning path of service and action --------------------------------------

    def _serve(self, kind, request, result, progress_factory=None, slot_held=False):
        """
        Plan ``request`` into ``result`` (response or action result); never raise.

        Without ``slot_held`` a slot is taken here (a refusal is answered at once); an action
        goal holds one from its goal callback. The slot is given back here in either case.
        """
        started = time.perf_counter()
        route_id = _shorten(request.route_id)
        models = ','.join(_shorten(m, 20) for m in request.earth_models[:4]) or 'default'
        try:
            refusal = None if slot_held else self._admit()
            if refusal is not None:
                convert.fill_error(result, *refusal)
                result.planning_time = convert.duration_msg(time.perf_counter() - started)
            else:
                try:
                    self._plan_into(request, result, progress_factory, started)
                finally:
                    self._slots.release()
            if result.success:
                route_id = _shorten(result.summaries[0].route_id)
                models = ','.join(s.earth_model for s in result.summaries)
        except Exception as error:  # noqa: B902 - the node must never die of a request
            self.get_logger().error(f'{kind}: internal error: {error!r}')
            self.get_logger().error(_traceback())
            try:
                convert.fill_error(result, ErrorCode.INTERNAL,
                                   f'internal error: {type(error).__name__}: {error}')
                result.planning_time = convert.duration_msg(time.perf_counter() - started)
            except Exception:  # noqa: B902
                pass
        self._statistics.record(result.error_code, convert.duration_ns(result.planning_time))
        outcome = 'OK' if result.success else (
            f'{_code_name(result.error_code)} '
            f'({_shorten(result.message, 120)})')
        self.get_logger().info(
            f'{kind} route_id={route_id!r} models={models}: {outcome} in '
            f'{(time.perf_counter() - started) * 1e3:.1f} ms')
        return result

    def _plan_into(self, request, result, progress_factory, started):
        """Resolve, plan and fill result (planning_time included), then publish the plan."""
        defaults, settings = self._snapshot()
        try:
            resolved = resolve_inputs(convert.to_inputs(request), defaults, self._aircraft,
                                      self._weather_field)
            progress = (progress_factory or self._service_progress)(resolved.request)
            # Replays in the rotating-ellipsoid world are not part of the ROS interface
            # (yet): do not spend the time on them.
            route_plan = plan(resolved.request, resolved.aircraft, settings,
                              weather=resolved.weather, progress=progress, replays=False)
        except PlanningError as error:
            convert.fill_error(result, error_code_of(error), str(error))
            result.planning_time = convert.duration_msg(time.perf_counter() - started)
            return
        problem = _non_finite(route_plan)
        if problem is not None:
            convert.fill_error(result, ErrorCode.INTERNAL, f'internal error: {problem}')
            result.planning_time = convert.duration_msg(time.perf_counter() - started)
            return
        header = convert.make_header(self.get_clock().now().to_msg(),
                                     self.get_parameter('path_frame_id').value)
        convert.fill_result(result, route_plan, header)
        result.planning_time = convert.duration_msg(time.perf_counter() - started)
        self._publish(route_plan, result, header)

    def _service_progress(self, route):
        """Return the progress callback of a service request: it stops on close or cancel."""
        return lambda model, fraction, sim_time_s, to_go_m: not self._stop_plans.is_set()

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

    def _on_service(self, request, response):
        """Answer a PlanRoute service request."""
        return self._serve('service', request, response)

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

    def _on_list_weather(self, request, response):
        """Answer a ListWeather request: the files of weather_dir and what each covers."""
        started = time.perf_counter()
        try:
            directory = self._weather.directory
            if not directory:
                response.success = False
                response.message = 'no weather directory: the parameter weather_dir is empty'
            elif not os.path.isdir(directory):
                response.success = False
                response.message = f'weather_dir {directory!r} is not a readable directory'
            else:
                response.fields = [convert.weather_info_msg(info)
                                   for info in self._weather.infos()]
                response.success = True
                response.message = ''
        except Exception as error:  # noqa: B902 - the node must never die of a request
            self.get_logger().error(f'list_weather: internal error: {error!r}')
            self.get_logger().error(_traceback())
            response.success = False
            response.message = f'internal error: {type(error).__name__}: {error}'
            response.fields = []
        self.get_logger().info(
            f'list_weather: {len(response.fields)} files, '
            f'{"OK" if response.success else response.message} in '
            f'{(time.perf_counter() - started) * 1e3:.1f} ms')
        return response

    def _on_goal_request(self, goal):
        """Accept a goal only with a slot reserved for it: a full planner rejects it here."""
        refusal = self._admit(reserve=True)
        if refusal is None:
            return GoalResponse.ACCEPT
        code, message = refusal
        self._statistics.record(code)
        self.get_logger().info(f'action route_id={_shorten(goal.route_id)!r}: goal rejected: '
                               f'{code.name} ({message})')
        return GoalResponse.REJECT

    def _on_goal_accepted(self, goal_handle):
        """Turn the goal's reservation into a running plan and execute it."""
        self._slots.claim()
        goal_handle.execute()

    def _on_goal(self, goal_handle):
        """Execute a PlanRoute action goal: plan with feedback; honour cancel requests."""
        result = PlanRouteAction.Result()
        try:
            reporter = _FeedbackReporter(goal_handle, self._stop_plans)
            self._serve('action', goal_handle.request, result, reporter.progress_for,
                        slot_held=True)
            if result.success:
                reporter.finish(result)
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
        """Refuse new requests and stop running integrations (spin.run_node calls this)."""
        self._slots.close_gate()
        self._stop_plans.set()


class _FeedbackReporter:
    """
    Turns the physics progress callback into action feedback over the whole goal.

    The goal's stages share the fraction equally, in the order they run: the route search
    (a route objective with a weather field), each Earth model's flight, the great circle
    flown for the comparison; the fraction never falls.
    """

    def __init__(self, goal_handle, stop_plans):
        self._goal = goal_handle
        self._stop_plans = stop_plans
        self._stages = ()
        self._searched_in = self._compared = ''
        self._last_fraction = 0.0
        self._last_sent = 0.0

    def progress_for(self, route):
        """Return the physics progress callback for a resolved RouteRequest."""
        models = tuple(route.earth_models)
        self._stages = models
        if route.route_objective != GREAT_CIRCLE and route.weather_id:
            self._stages = (SEARCH_STAGE,) + models + (COMPARISON_STAGE,)
            self._searched_in, self._compared = search_models(models)
        return self.progress

    def progress(self, stage, fraction, sim_time_s, distance_to_go_m):
        """Send (throttled) feedback; return False to cancel the search or integration."""
        if self._goal.is_cancel_requested or self._stop_plans.is_set():
            return False
        index = self._stages.index(stage) if stage in self._stages else 0
        overall = (index + fraction) / len(self._stages)
        kind, model = {SEARCH_STAGE: (FeedbackStage.ROUTE_SEARCH, self._searched_in),
                       COMPARISON_STAGE: (FeedbackStage.COMPARISON, self._compared)}.get(
                           stage, (FeedbackStage.FLIGHT, stage))
        self._send(kind, model, overall, sim_time_s, distance_to_go_m,
                   force=self._last_sent == 0.0)
        return True

    def finish(self, result):
        """Send the final feedback (fraction 1) from the last model's summary."""
        last = result.summaries[-1]
        self._send(FeedbackStage.FLIGHT, last.earth_model, 1.0, last.flight_time_s,
                   last.arrival_miss_m, force=True)

    def _send(self, stage, model, fraction, sim_time_s, distance_to_go_m, force=False):
        now = time.monotonic()
        if not force and now - self._last_sent < FEEDBACK_PERIOD_S:
            return
        fraction = min(1.0, max(fraction, self._last_fraction))
        self._last_fraction = fraction
        self._last_sent = now
        feedback = PlanRouteAction.Feedback(
            stage=stage, earth_model=model, fraction_complete=float(fraction),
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
