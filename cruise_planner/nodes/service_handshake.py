# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Make sure a PlanRoute client's response path works before its first real request.

``wait_for_service`` / ``service_is_ready`` only mean the server's endpoints were discovered.
Fast DDS matches a service's request and response topics separately, and a response sent
before the server has matched the client's response reader is dropped (it waits up to 100 ms
for the match: ros2/rmw_fastrtps#390, #467). On a loaded 2-core machine that happened to a
first request now and then, and the caller waited for an answer that never came. So a cheap
request that the planner refuses at once (Mach -1: INVALID_REQUEST, nothing planned or
published) is sent until one is answered; after that the path is matched.
"""

import time

HANDSHAKE_ROUTE_ID = 'handshake'


def handshake(client, wait_for_future, timeout_s=60.0, attempt_s=2.0):
    """
    Send probe requests on ``client`` until one is answered; return the number of attempts.

    ``wait_for_future(future, timeout_s) -> bool`` waits for a future the way the caller spins
    (an executor thread, spin_until_future_complete, ...). Raises TimeoutError after timeout_s.
    """
    from cruise_planner_msgs.srv import PlanRoute
    deadline = time.monotonic() + timeout_s
    attempts = 0
    while time.monotonic() < deadline:
        attempts += 1
        probe = PlanRoute.Request(route_id=f'{HANDSHAKE_ROUTE_ID}-{attempts}', mach=-1.0)
        future = client.call_async(probe)
        if wait_for_future(future, attempt_s) and future.done():
            return attempts
        client.remove_pending_request(future)
    raise TimeoutError(f'no answer from {client.srv_name} to a handshake request within '
                       f'{timeout_s:.0f} s')
