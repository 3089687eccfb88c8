# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark: throughput and latency of planner_node under many client processes.

Starts planner_node (config/planner.yaml, max_concurrent_requests:=16) on its own
ROS_DOMAIN_ID with localhost discovery, warms it up, then runs N spawned client processes
(test/nodes/load_clients.py) sending M Zagreb-London requests each, all at once, and prints the
outcome counts, throughput, latency percentiles and the planner's RSS. Prints figures only;
nothing is asserted (the load test is test/nodes/test_load_and_faults.py).

Run: ``.venv/bin/python bench/load.py [--clients 16] [--requests 20] [--domain 88]``;
``--external`` uses a planner already running on the domain instead of starting one.
"""

import argparse
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / 'test' / 'nodes'))
import load_clients  # noqa: E402, I100 - from the test folder, on sys.path just above


def parse_args(argv):
    """Return the command line options."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--clients', type=int, default=16)
    parser.add_argument('--requests', type=int, default=20, help='per client')
    parser.add_argument('--timeout', type=float, default=10.0, help='per request [s]')
    parser.add_argument('--domain', type=int, default=88, help='ROS_DOMAIN_ID (1-101)')
    parser.add_argument('--concurrent', type=int, default=16,
                        help='max_concurrent_requests of the started planner')
    parser.add_argument('--external', action='store_true',
                        help='use a planner already running on the domain')
    return parser.parse_args(argv)


def start_planner(concurrent, log):
    """Start planner_node with config/planner.yaml; return the Popen."""
    command = [str(pathlib.Path(sys.executable).parent / 'planner_node'), '--ros-args',
               '--params-file', str(ROOT / 'config' / 'planner.yaml'),
               '-p', f'max_concurrent_requests:={concurrent}']
    return subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL, cwd=ROOT, start_new_session=True)


def planner_pid():
    """Return the pid of the running planner_node (for --external), or None."""
    import psutil
    for process in psutil.process_iter(['cmdline', 'environ']):
        try:
            cmdline = ' '.join(process.info['cmdline'] or [])
            domain = (process.info['environ'] or {}).get('ROS_DOMAIN_ID')
        except (psutil.Error, TypeError):
            continue
        if 'planner' in cmdline and domain == os.environ['ROS_DOMAIN_ID']:
            return process.pid
    return None


def rss_bytes(pid):
    """Return the smallest of five RSS readings of a process, 0.2 s apart."""
    import psutil
    process = psutil.Process(pid)
    readings = []
    for _ in range(5):
        readings.append(process.memory_info().rss)
        time.sleep(0.2)
    return min(readings)


def warm_up(timeout_s):
    """Serve a few rounds of 8 concurrent requests from one client process."""
    processes, barrier, queue = load_clients.start_clients(8, 4, timeout_s)
    try:
        barrier.wait(timeout=120.0)
        load_clients.collect(processes, queue, 4 * timeout_s + 30.0)
    finally:
        load_clients.end_processes(processes)


def main(argv=None):
    """Run the benchmark; return the exit code (1 if a client failed to run)."""
    options = parse_args(argv)
    os.environ['ROS_DOMAIN_ID'] = str(options.domain)
    os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    planner = None
    log = tempfile.NamedTemporaryFile(prefix='bench_planner_', suffix='.log', delete=False)
    try:
        if options.external:
            pid = planner_pid()
        else:
            planner = start_planner(options.concurrent, log)
            pid = planner.pid
        warm_up(options.timeout)
        rss_warm = rss_bytes(pid) if pid else None
        processes, barrier, queue = load_clients.start_clients(
            options.clients, options.requests, options.timeout)
        try:
            barrier.wait(timeout=120.0)
            started = time.monotonic()
            results = load_clients.collect(processes, queue,
                                           options.requests * options.timeout + 60.0)
        finally:
            load_clients.end_processes(processes)
        rss_after = rss_bytes(pid) if pid else None
        records = [r for i in sorted(results) for r in results[i][0]]
        errors = {i: e for i, (_, e) in results.items() if e}
        figures = load_clients.figures(records, started)
        print(f'{os.cpu_count()} CPUs: '
              + load_clients.describe(figures, options.clients, rss_warm, rss_after))
        for index, error in sorted(errors.items()):
            print(f'client {index} failed:\n{error}', file=sys.stderr)
        return 1 if errors or len(results) < options.clients else 0
    finally:
        if planner is not None:
            planner.send_signal(signal.SIGTERM)
            try:
                planner.wait(timeout=10.0)
            except subprocess.TimeoutExpired:
                planner.kill()
                planner.wait(timeout=5.0)
        log.close()


if __name__ == '__main__':
    sys.exit(main())
