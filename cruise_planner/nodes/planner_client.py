# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
A PlanRoute client (service and action) for the demo, the tests, the benchmarks and the load.

:class:`PlanRouteClient` owns an rclpy node on its own Context (on a given ROS_DOMAIN_ID) or
on one the caller shares. A background thread spins it with a SingleThreadedExecutor under
``lock``, and every action request is sent holding that lock: rclpy 7.1.6's ActionClient
registers a request's future only after sending it, so an answer handled by another thread in
between would be dropped (ros2/rclpy#1123; docs/design-notes.md). Service and action clients
use ``interface.service_qos()``. Waiting on a future blocks on an event set by its done
callback: no polling interval is added to a round trip.

Before the first real request, :meth:`PlanRouteClient.wait_ready` waits for the endpoints and
then runs the one handshake: probe requests that the planner refuses at once (Mach -1:
INVALID_REQUEST, nothing planned or published; INACTIVE from a managed planner not active)
until one is answered. Discovery alone does not mean that the server can already answer this
client (docs/design-notes.md).

A managed planner is driven through :meth:`PlanRouteClient.change_state` and
:meth:`PlanRouteClient.get_state` (its lifecycle_msgs services ``~/change_state`` and
``~/get_state``, as nav2's lifecycle manager calls them).
"""

import contextlib
import os
import threading
import time
from typing import Any, Callable, Iterator, List, Literal, Optional, Sequence, Tuple, Union

from cruise_planner import interface
from cruise_planner.nodes.environment import DISCOVERY_RANGE
from cruise_planner.nodes.processes import NodeProcess
from cruise_planner.nodes.processes import STARTUP_TIMEOUT_S
from cruise_planner.nodes.processes import wait_until
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.srv import PlanRoute
from lifecycle_msgs.msg import Transition
from lifecycle_msgs.srv import ChangeState, GetState
import rclpy
from rclpy.action import ActionClient
from rclpy.action.client import ClientGoalHandle
from rclpy.executors import SingleThreadedExecutor
from rclpy.signals import SignalHandlerOptions
from rclpy.task import Future

#: route_id prefix of the handshake's probe requests.
HANDSHAKE_ROUTE_ID = 'handshake'
#: The probe: a Mach the planner refuses before planning anything.
HANDSHAKE_MACH = -1.0


class PlanRouteClient:
    """Service and action clients of the planner on a node spun in a background thread."""

    def __init__(self, domain_id: Optional[int] = None, name: str = 'plan_route_client',
                 context: Optional[rclpy.Context] = None,
                 planner_node: str = interface.PLANNER_NODE, action: bool = True):
        """
        Create the node and its clients and start spinning.

        Without ``context``, a Context of its own is initialised on ``domain_id`` (None: the
        ROS_DOMAIN_ID of the environment) with localhost discovery unless the environment
        says otherwise, and shut down by :meth:`close`. ``planner_node`` is the planner's full
        node name (with its namespace, e.g. ``faults/cruise_planner``); ``action=False``
        creates no action client.
        """
        self._owns_context = context is None
        if context is None:
            os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', DISCOVERY_RANGE)
            context = rclpy.Context()
            rclpy.init(context=context, domain_id=domain_id,
                       signal_handler_options=SignalHandlerOptions.NO)
        self.context = context
        self.node = rclpy.create_node(name, context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.lock = threading.RLock()
        # Triggered before taking the lock: the spinning thread's wait ends at once.
        self._wake = self.node.create_guard_condition(lambda: None)
        qos = interface.service_qos()
        self.service = self.node.create_client(
            PlanRoute, interface.planner_endpoint(interface.PLAN_ROUTE_SERVICE, planner_node),
            qos_profile=qos)
        self.action_name = interface.planner_endpoint(interface.PLAN_ROUTE_ACTION, planner_node)
        self.planner_node = planner_node
        self._services: dict = {}
        self._lifecycle = None
        self.action = None
        if action:
            self.action = ActionClient(
                self.node, PlanRouteAction, self.action_name, goal_service_qos_profile=qos,
                result_service_qos_profile=qos, cancel_service_qos_profile=qos)
        self._running = True
        self._thread = threading.Thread(target=self._spin, name=f'{name}_spin', daemon=True)
        self._thread.start()

    def _spin(self):
        while self._running and self.context.ok():
            try:
                with self.lock:
                    self.executor.spin_once(timeout_sec=0.005)
            except Exception:  # noqa: B902 - the context was shut down under us: stop
                if self._running and self.context.ok():
                    raise
                return
            time.sleep(0.0002)     # let a sender take the lock

    @contextlib.contextmanager
    def holding_lock(self) -> Iterator[None]:
        """Hold the spin lock (the spinning thread is woken, so it is released at once)."""
        self._wake.trigger()
        with self.lock:
            yield

    # --- readiness ------------------------------------------------------------------------

    def ready(self) -> bool:
        """Whether the service (and the action server, if any) has been discovered."""
        return self.service.service_is_ready() and (
            self.action is None or self.action.server_is_ready())

    def wait_ready(self, timeout_s: float = STARTUP_TIMEOUT_S,
                   processes: Sequence[NodeProcess] = ()) -> None:
        """
        Wait for the planner's readiness line and endpoints, then run the handshake.

        ``processes`` (NodeProcess) are watched: one that exits fails the wait at once, with
        the end of its log (ProcessExited); each one's readiness line (a planner's 'ready:')
        is waited for first. TimeoutError after timeout_s.
        """
        for process in processes:
            process.wait_ready_line(timeout_s)
        wait_until(self.ready, timeout_s, processes,
                   f'the planner service {self.service.srv_name}'
                   + ('' if self.action is None else ' and its action server'))
        self.handshake(timeout_s)

    def handshake(self, timeout_s: float = STARTUP_TIMEOUT_S, attempt_s: float = 2.0) -> int:
        """Send probe requests until one is answered; return the attempts (TimeoutError)."""
        deadline = time.monotonic() + timeout_s
        attempts = 0
        while time.monotonic() < deadline:
            attempts += 1
            probe = PlanRoute.Request(route_id=f'{HANDSHAKE_ROUTE_ID}-{attempts}',
                                      mach=HANDSHAKE_MACH)
            future = self.service.call_async(probe)
            if self.wait_for_future(future, attempt_s):
                return attempts
            self.service.remove_pending_request(future)
        raise TimeoutError(f'no answer from {self.service.srv_name} to a handshake request '
                           f'within {timeout_s:g} s')

    # --- futures --------------------------------------------------------------------------

    @staticmethod
    def wait_for_future(future: Future, timeout_s: float) -> bool:
        """Return whether an rclpy future is done within timeout_s (spun by the thread)."""
        if future.done():
            return True
        done = threading.Event()
        future.add_done_callback(lambda _: done.set())
        return done.wait(timeout_s) or future.done()

    def result(self, future: Future, timeout_s: float = 60.0, what: str = 'answer') -> Any:
        """Wait for a future and return what it holds; TimeoutError names what was awaited."""
        if not self.wait_for_future(future, timeout_s):
            raise TimeoutError(f'no {what} within {timeout_s:g} s')
        return future.result()

    # --- the service ----------------------------------------------------------------------

    def call_async(self, request: PlanRoute.Request) -> Future:
        """Send a PlanRoute service request; return its future."""
        return self.service.call_async(request)

    def call(self, request: PlanRoute.Request, timeout_s: float = 60.0) -> PlanRoute.Response:
        """Call the PlanRoute service; return the response (TimeoutError if none came)."""
        future = self.service.call_async(request)
        if not self.wait_for_future(future, timeout_s):
            self.service.remove_pending_request(future)
            raise TimeoutError(f'{self.service.srv_name} gave no answer within {timeout_s:g} s')
        return future.result()

    # --- the planner's other services (list_aircraft, ...) ---------------------------------

    def call_service(self, srv_type: Any, name: str, request: Any, timeout_s: float = 60.0,
                     attempt_s: float = 3.0) -> Any:
        """
        Call another service of the planner (``name`` relative to it, e.g. list_aircraft).

        Its client is made on first use with ``interface.service_qos()``. A request that gets
        no answer within ``attempt_s`` is sent again until ``timeout_s``: as for PlanRoute, a
        response sent before the server has matched this client's reader is lost
        (docs/design-notes.md, "The service handshake"), so use it for queries only.
        """
        key = (srv_type, name)
        client = self._services.get(key)
        if client is None:
            client = self._services[key] = self.node.create_client(
                srv_type, interface.planner_endpoint(name, self.planner_node),
                qos_profile=interface.service_qos())
        wait_until(client.service_is_ready, timeout_s, (), f'the service {client.srv_name}')
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            future = client.call_async(request)
            if self.wait_for_future(future, min(attempt_s, max(0.0, deadline - time.monotonic()))):
                return future.result()
            client.remove_pending_request(future)
        raise TimeoutError(f'{client.srv_name} gave no answer within {timeout_s:g} s')

    # --- the action -----------------------------------------------------------------------

    def send_goal_async(self, goal: PlanRouteAction.Goal,
                        feedback_callback: Optional[Callable[[Any], None]] = None) -> Future:
        """Send an action goal (holding the lock); return the future of its goal handle."""
        with self.holding_lock():
            # A client made without the action has none: AttributeError, as before.
            return self.action.send_goal_async(  # type: ignore[union-attr]
                goal, feedback_callback=feedback_callback)

    def send_goal(self, goal: PlanRouteAction.Goal,
                  feedback: Optional[List[Tuple[float, Any]]] = None,
                  timeout_s: float = 10.0) -> ClientGoalHandle:
        """
        Send an action goal; return its goal handle once accepted (RuntimeError if rejected).

        ``feedback``, a list, receives (time.monotonic(), feedback message) tuples.
        """
        callback = None if feedback is None else (lambda msg: feedback.append(
            (time.monotonic(), msg.feedback)))
        handle = self.result(self.send_goal_async(goal, callback), timeout_s, 'goal response')
        if not handle.accepted:
            raise RuntimeError(f'{self.action_name}: goal rejected')
        return handle

    def result_async(self, handle: ClientGoalHandle) -> Future:
        """Ask for a goal's result (holding the lock); return the future of the answer."""
        with self.holding_lock():
            return handle.get_result_async()

    def cancel_async(self, handle: ClientGoalHandle) -> Future:
        """Ask to cancel a goal (holding the lock); return the future of the answer."""
        with self.holding_lock():
            return handle.cancel_goal_async()

    def cancel(self, handle: ClientGoalHandle, timeout_s: float = 10.0) -> Any:
        """Cancel a goal; return the cancel response."""
        return self.result(self.cancel_async(handle), timeout_s, 'cancel response')

    # --- the lifecycle of a managed planner ------------------------------------------------

    def _lifecycle_clients(self):
        """Return (change_state, get_state) clients of the planner, created on first use."""
        if self._lifecycle is None:
            with self.holding_lock():
                self._lifecycle = tuple(
                    self.node.create_client(srv_type, interface.planner_endpoint(
                        name, self.planner_node))
                    for srv_type, name in ((ChangeState, 'change_state'),
                                           (GetState, 'get_state')))
        return self._lifecycle

    def lifecycle_ready(self) -> bool:
        """Whether the planner's ~/change_state and ~/get_state have been discovered."""
        return all(client.service_is_ready() for client in self._lifecycle_clients())

    def wait_lifecycle_ready(self, timeout_s: float = STARTUP_TIMEOUT_S,
                             processes: Sequence[NodeProcess] = (),
                             attempt_s: float = 2.0) -> None:
        """
        Wait for the planner's ~/change_state and ~/get_state, then for a get_state answer.

        As with :meth:`handshake`, discovery alone does not mean the server answers yet (or
        it may be a stopped planner of the same name still in the graph); the get_state
        probe is harmless. TimeoutError after timeout_s.
        """
        deadline = time.monotonic() + timeout_s
        wait_until(self.lifecycle_ready, timeout_s, processes,
                   f'the lifecycle services of {self.planner_node}')
        get_state = self._lifecycle_clients()[1]
        while time.monotonic() < deadline:
            for process in processes:
                process.check_alive()
            future = get_state.call_async(GetState.Request())
            if self.wait_for_future(future, attempt_s):
                return
            get_state.remove_pending_request(future)
        raise TimeoutError(f'no answer from {get_state.srv_name} within {timeout_s:g} s')

    def change_state_async(self, transition: Union[int, str]) -> Future:
        """Request a transition (a Transition id, or its label like 'configure'); a future."""
        request = ChangeState.Request()
        if isinstance(transition, str):
            request.transition = Transition(label=transition)
        else:
            request.transition = Transition(id=int(transition))
        return self._lifecycle_clients()[0].call_async(request)

    def change_state(self, transition: Union[int, str],
                     timeout_s: float = STARTUP_TIMEOUT_S) -> bool:
        """Request a transition; return whether the planner answered success."""
        future = self.change_state_async(transition)
        return self.result(future, timeout_s, f'change_state {transition!r} answer').success

    def get_state(self, timeout_s: float = 10.0) -> str:
        """Return the planner's lifecycle state label (unconfigured, inactive, active, ...)."""
        future = self._lifecycle_clients()[1].call_async(GetState.Request())
        return self.result(future, timeout_s, 'get_state answer').current_state.label

    # --- the end --------------------------------------------------------------------------

    def close(self) -> None:
        """Stop spinning, destroy the clients and the node; shut down an own context."""
        self._running = False
        self._thread.join(timeout=5.0)
        self.executor.shutdown(timeout_sec=2.0)
        if self.action is not None:
            self.action.destroy()
        self.node.destroy_node()
        if self._owns_context:
            self.context.try_shutdown()

    def __enter__(self) -> 'PlanRouteClient':
        """Use as a context manager: closed on leaving."""
        return self

    def __exit__(self, *exc_info: Any) -> Literal[False]:
        """Close the client."""
        self.close()
        return False
