# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 8: the managed planner's transitions and how fast a full planner says no.

``planner_node --ros-args -p managed:=true -p max_concurrent_requests:=1`` runs as its own
process; this process drives it through ``~/change_state`` (the round trip of each
transition, REPEATS cycles of configure, activate, deactivate, cleanup; configure includes
the warm-up plan) and, while one long goal fills it, times the rejection of goals (goal
response, accepted false) and the BUSY answers of the service. The long goal's own
deactivation shows how long deactivate waits for a running plan.
"""

import benchlib

REPEATS = 10
REJECTIONS = 20
#: Dubai - Singapore, three models at 0.3 s samples: about a second of planning.
LONG_ROUTE = ((25.2528, 55.3644), (1.3644, 103.9915))


def run(profile=False):
    """Measure; return the results dict."""
    import contextlib
    import time

    from cruise_planner.nodes.planner_client import PlanRouteClient
    from cruise_planner.nodes.domains import claim_domain_id
    from cruise_planner.nodes.environment import ros_environment
    from cruise_planner.nodes.processes import start_planner, wait_until
    from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
    from cruise_planner_msgs.srv import PlanRoute
    domain_id, lock = claim_domain_id()
    with contextlib.ExitStack() as stack:
        stack.enter_context(lock)
        node = stack.enter_context(start_planner(
            ros_environment(domain_id), benchlib.OUT_DIR / 'logs' / 'planner_lifecycle.log',
            '-p', 'managed:=true', '-p', 'max_concurrent_requests:=1'))
        client = stack.enter_context(PlanRouteClient(domain_id, 'bench_lifecycle'))
        client.wait_lifecycle_ready(processes=[node])
        transitions = {name: [] for name in ('configure', 'activate', 'deactivate', 'cleanup')}
        for _ in range(REPEATS):
            for name, seconds in transitions.items():
                started = time.perf_counter()
                if not client.change_state(name):
                    raise RuntimeError(f'{name} refused: {node.output()[-2000:]}')
                seconds.append(time.perf_counter() - started)
        assert client.change_state('configure') and client.change_state('activate')
        client.wait_ready(processes=[node])

        goal = PlanRouteAction.Goal(route_id='long', sample_interval_s=0.3,
                                    earth_models=['flat', 'sphere', 'rotating_sphere'])
        (goal.origin.latitude, goal.origin.longitude), (
            goal.destination.latitude, goal.destination.longitude) = LONG_ROUTE
        feedback = []
        handle = client.send_goal(goal, feedback)
        wait_until(lambda: feedback, 30.0, [node], 'the long goal to start')
        rejected, busy = [], []
        quick = {'integrator': 'adaptive'}
        for _ in range(REJECTIONS):
            started = time.perf_counter()
            answer = client.result(client.send_goal_async(PlanRouteAction.Goal(**quick)), 10.0)
            rejected.append(time.perf_counter() - started)
            started = time.perf_counter()
            response = client.call(PlanRoute.Request(**quick))
            busy.append(time.perf_counter() - started)
            if answer.accepted or response.error_code != PlanRoute.Response.BUSY:
                raise RuntimeError('the planner was not full: make the long goal longer')
        result = client.result_async(handle)
        started = time.perf_counter()
        assert client.change_state('deactivate')
        deactivate_running_s = time.perf_counter() - started
        status = client.result(result, 60.0).status
        return {
            'domain_id': domain_id, 'repeats': REPEATS,
            'transition_ms': {name: benchlib.scaled(benchlib.stats(values), 1e3)
                              for name, values in transitions.items()},
            'goal_rejected_ms': benchlib.scaled(benchlib.stats(rejected), 1e3),
            'busy_answer_ms': benchlib.scaled(benchlib.stats(busy), 1e3),
            'deactivate_with_a_running_plan_s': deactivate_running_s,
            'running_plan_status': int(status),
        }


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
