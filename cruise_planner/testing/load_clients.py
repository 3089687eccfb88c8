# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Load-test clients of the planner, each in its own process (multiprocessing, spawn).

Used by test/nodes/test_load_and_faults.py and bench/load.py; a spawned child imports
:func:`run_client` from this module by its name, so it lives in the package.

Each client is a :class:`~cruise_planner.nodes.planner_client.PlanRouteClient` on the ROS_DOMAIN_ID
of its environment: it waits for the planner's service and the handshake, waits at a barrier
shared with all clients, then sends its requests one after another (each with a timeout) and
checks every response itself. It puts one ``(index, records, error)`` tuple on the queue; a
record is ``(number, status, latency_s, finished_monotonic_s, problem)`` with status ``ok``,
``busy``, ``timeout`` or ``wrong``. time.monotonic is the system's CLOCK_MONOTONIC,
comparable across processes.
"""

import math
import time
import traceback
from typing import Any, Dict, Iterable, Mapping, Optional, Sequence, Tuple
from typing import TYPE_CHECKING

from cruise_planner.interface import ErrorCode
from cruise_planner.testing.reference import haversine_m

if TYPE_CHECKING:  # imported where used: a client process loads them after its start
    from multiprocessing.process import BaseProcess
    from multiprocessing.queues import Queue
    from multiprocessing.synchronize import Barrier

    from cruise_planner_msgs.srv import PlanRoute

#: Zagreb and London as in config/routes.yaml (45 48 51 N 15 58 40 E; 51 30 35 N 0 07 05 W).
ZAGREB_DEG = (45.0 + 48.0 / 60.0 + 51.0 / 3600.0, 15.0 + 58.0 / 60.0 + 40.0 / 3600.0)
LONDON_DEG = (51.0 + 30.0 / 60.0 + 35.0 / 3600.0, -(7.0 / 60.0 + 5.0 / 3600.0))
ARRIVAL_TOLERANCE_M = 1000.0
MODELS = ('flat', 'rotating_sphere')


def zagreb_london_request(route_id: str) -> 'PlanRoute.Request':
    """Return an explicit Zagreb-London PlanRoute request (flat and rotating_sphere)."""
    from cruise_planner_msgs.srv import PlanRoute
    request = PlanRoute.Request(route_id=route_id, earth_models=list(MODELS))
    request.origin.latitude, request.origin.longitude = ZAGREB_DEG
    request.destination.latitude, request.destination.longitude = LONDON_DEG
    request.cruise_altitude_m = 11000.0
    request.mach = 0.9
    request.sample_interval_s = 30.0
    return request


def response_problem(response: 'PlanRoute.Response', route_id: str) -> Optional[str]:
    """Return what is wrong with a Zagreb-London response, or None if it is correct."""
    import numpy as np
    if not response.success or response.error_code != ErrorCode.NONE:
        return f'success={response.success} code={response.error_code}: {response.message}'
    models = [t.earth_model for t in response.trajectories]
    if models != list(MODELS):
        return f'models {models}'
    if [s.earth_model for s in response.summaries] != models:
        return 'summaries do not match the trajectories'
    for trajectory in response.trajectories:
        if trajectory.route_id != route_id:
            return f'route_id {trajectory.route_id!r}, sent {route_id!r}'
        for name in ('latitude_deg', 'longitude_deg', 'time_s', 'mass_kg', 'altitude_m'):
            values = np.asarray(getattr(trajectory, name))
            if values.size < 2 or not np.all(np.isfinite(values)):
                return f'{trajectory.earth_model} {name}: {values.size} values, not all finite'
    last = response.trajectories[1]
    miss_m = haversine_m(last.latitude_deg[-1], last.longitude_deg[-1], *LONDON_DEG)
    if not miss_m < ARRIVAL_TOLERANCE_M:
        return f'rotating_sphere ends {miss_m:.0f} m from London'
    return None


def run_client(index: int, count: int, timeout_s: float, barrier: 'Barrier',
               queue: 'Queue') -> None:
    """Process target: send ``count`` Zagreb-London requests, put the records on the queue."""
    records = []
    error = None
    client = None
    try:
        from cruise_planner.nodes.planner_client import PlanRouteClient
        client = PlanRouteClient(name=f'load_client_{index}', action=False)
        client.wait_ready()
        barrier.wait(timeout=120.0)
        for number in range(count):
            route_id = f'load-{index}-{number}'
            request = zagreb_london_request(route_id)
            started = time.monotonic()
            try:
                response = client.call(request, timeout_s)
            except TimeoutError:
                finished = time.monotonic()
                records.append((number, 'timeout', finished - started, finished, ''))
                continue
            finished = time.monotonic()
            if response.error_code == ErrorCode.BUSY:
                records.append((number, 'busy', finished - started, finished,
                                response.message))
                continue
            problem = response_problem(response, route_id)
            records.append((number, 'ok' if problem is None else 'wrong',
                            finished - started, finished, problem or ''))
    except Exception:  # noqa: B902 - reported to the parent, which fails the test
        error = traceback.format_exc()
    finally:
        try:
            if client is not None:
                client.close()
        except Exception:  # noqa: B902
            error = error or traceback.format_exc()
        queue.put((index, records, error))


def start_clients(clients: int, count: int, timeout_s: float
                  ) -> Tuple[Sequence['BaseProcess'], 'Barrier', 'Queue']:
    """
    Start ``clients`` spawned processes; return (processes, barrier, queue).

    The children inherit os.environ (ROS_DOMAIN_ID, discovery range) at their start. The
    barrier has one party more than there are clients: the caller passes it when it wants the
    load to start.
    """
    import multiprocessing
    context = multiprocessing.get_context('spawn')
    barrier = context.Barrier(clients + 1)
    queue = context.Queue()
    processes = [context.Process(target=run_client, name=f'load_client_{i}',
                                 args=(i, count, timeout_s, barrier, queue), daemon=True)
                 for i in range(clients)]
    for process in processes:
        process.start()
    return processes, barrier, queue


def collect(processes: Sequence['BaseProcess'], queue: 'Queue',
            timeout_s: float) -> Dict[int, Tuple[list, Optional[str]]]:
    """Return {index: (records, error)} from the queue, waiting at most timeout_s in all."""
    import queue as queue_module
    results: Dict[int, Tuple[list, Optional[str]]] = {}
    deadline = time.monotonic() + timeout_s
    while len(results) < len(processes) and time.monotonic() < deadline:
        try:
            index, records, error = queue.get(timeout=max(0.1, deadline - time.monotonic()))
        except queue_module.Empty:
            break
        results[index] = (records, error)
    return results


def end_processes(processes: Iterable['BaseProcess'], timeout_s: float = 5.0) -> None:
    """Join every process; terminate, then kill, the ones still running."""
    for process in processes:
        process.join(timeout=timeout_s)
        if process.is_alive():
            process.terminate()
            process.join(timeout=timeout_s)
        if process.is_alive():
            process.kill()
            process.join(timeout=timeout_s)


def run_load(clients: int, count: int, timeout_s: float, collect_timeout_s: float
             ) -> Tuple[Dict[int, Tuple[list, Optional[str]]], float]:
    """
    Run ``clients`` client processes of ``count`` requests each, released at once.

    Return ({index: (records, error)}, the monotonic time of the release); at most
    collect_timeout_s is waited for the reports, then every client process is ended.
    """
    processes, barrier, queue = start_clients(clients, count, timeout_s)
    try:
        barrier.wait(timeout=120.0)
        started = time.monotonic()
        results = collect(processes, queue, collect_timeout_s)
    finally:
        end_processes(processes)
    return results, started


def settled_rss_bytes(pid: int, samples: int = 5, period_s: float = 0.2) -> int:
    """Return the smallest of a few RSS readings of a process (settles short spikes)."""
    import psutil
    process = psutil.Process(pid)
    readings = []
    for _ in range(samples):
        readings.append(process.memory_info().rss)
        time.sleep(period_s)
    return min(readings)


def percentile(values: Iterable[float], fraction: float) -> float:
    """Return the nearest-rank percentile of values (fraction in 0..1)."""
    ordered = sorted(values)
    if not ordered:
        return math.nan
    rank = max(1, math.ceil(fraction * len(ordered)))
    return ordered[rank - 1]


def figures(records: Sequence[tuple], started: float) -> Dict[str, Any]:
    """Return the load figures of records: counts, span, throughput (answered/s), latencies."""
    answered = [r for r in records if r[1] != 'timeout']
    latencies = [r[2] for r in answered]
    span_s = max(r[3] for r in records) - started if records else math.nan
    statuses: Dict[str, int] = {}
    for record in records:
        statuses[record[1]] = statuses.get(record[1], 0) + 1
    return {'requests': len(records), 'statuses': statuses, 'span_s': span_s,
            'throughput_per_s': len(answered) / span_s if records else math.nan,
            'p50_s': percentile(latencies, 0.5), 'p95_s': percentile(latencies, 0.95),
            'max_s': max(latencies) if latencies else math.nan}


def describe(figures: Mapping[str, Any], clients: int, rss_warm: Optional[int] = None,
             rss_after: Optional[int] = None) -> str:
    """Return a one-paragraph text of load figures (and RSS before/after, if given)."""
    text = (f'{figures["requests"]} requests from {clients} client processes in '
            f'{figures["span_s"]:.2f} s: {figures["statuses"]}; throughput '
            f'{figures["throughput_per_s"]:.1f} answered requests/s; latency p50 '
            f'{figures["p50_s"] * 1e3:.0f} ms, p95 {figures["p95_s"] * 1e3:.0f} ms, max '
            f'{figures["max_s"] * 1e3:.0f} ms')
    if rss_warm is not None and rss_after is not None:
        text += (f'; planner RSS after warm-up {rss_warm / 2 ** 20:.1f} MiB, after the load '
                 f'{rss_after / 2 ** 20:.1f} MiB ({(rss_after / rss_warm - 1) * 100:+.1f}%)')
    return text
