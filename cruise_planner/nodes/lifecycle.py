# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The lifecycle (managed node) services of rclpy 7.1.6, made safe to drive from outside.

rclpy's ``~/change_state`` handler hands any transition to the state machine, which raises on
one that is not available from the current state (configure while active, an unknown id);
the exception leaves the service callback and stops the node's executor
(shared/notes/ros-jazzy-on-pip.md). :func:`guard_change_state` wraps the handler: a transition
not available now is answered success=false (and logged with the ones that are), any other
error inside a transition is answered success=false too, and transitions are taken one at a
time. ``~/get_state`` is served meanwhile (the lifecycle services are in a reentrant group).
"""

import threading
from typing import Any, Dict, Optional

from lifecycle_msgs.msg import Transition
from lifecycle_msgs.srv import ChangeState
from rclpy.lifecycle import LifecycleNodeMixin


def available_transitions(state_machine: Any) -> Dict[int, str]:
    """Return {id: label} of the transitions available from the current state."""
    return {description[0]: description[1]
            for description in state_machine.available_transitions}


def transition_problem(state_machine: Any, transition: Transition) -> Optional[str]:
    """Return why a requested transition (by label if given, else by id) is refused, or None."""
    state = state_machine.current_state[1]
    available = available_transitions(state_machine)
    if transition.label:
        if transition.label in available.values():
            return None
        asked = repr(transition.label)
    else:
        if transition.id in available:
            return None
        asked = f'id {transition.id}'
    offered = ', '.join(f'{label} ({number})' for number, label in sorted(available.items()))
    return (f'transition {asked} is not available in state {state!r}; available: '
            f'{offered or "none"}')


def guard_change_state(node: LifecycleNodeMixin) -> None:
    """Wrap a lifecycle node's ``~/change_state`` handler as the module docstring says."""
    service = node._service_change_state       # rclpy 7.1.6's private names (module doc)
    handler = service.callback
    one_at_a_time = threading.Lock()
    logger = node.get_logger()  # type: ignore[attr-defined]  # mixed into a Node

    def change_state(request: ChangeState.Request,
                     response: ChangeState.Response) -> ChangeState.Response:
        with one_at_a_time:
            try:
                problem = transition_problem(node._state_machine, request.transition)
                if problem is not None:
                    logger.warning(f'change_state refused: {problem}')
                    response.success = False
                    return response
                return handler(request, response)
            except Exception as error:  # noqa: B902 - the node must keep running
                logger.error(f'change_state failed: {type(error).__name__}: {error}')
                response.success = False
                return response
    service.callback = change_state
