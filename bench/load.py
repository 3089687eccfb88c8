# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark: throughput and latency of planner_node under many client processes.

Starts planner_node (config/planner.yaml, max_concurrent_requests:=16) on its own
ROS_DOMAIN_ID with localhost discovery, warms it up, then runs N spawned client processes
(:mod:`cruise_planner.testing.load_clients`) sending M Zagreb-London requests each, all at
once, and prints the outcome counts, throughput, latency percentiles and the planner's RSS.
Prints figures only; nothing is asserted (the load test is test/nodes/test_load_and_faults.py).

Run: ``.venv/bin/python bench/load.py [--clients 16] [--requests 20] [--domain N]``; without
``--domain`` a free domain id is claimed. ``--external --domain N`` uses a planner already
running on domain N instead of starting one.
"""

import argparse
import contextlib
import os
import pathlib
import signal
import sys

from cruise_planner.nodes.domains import claim_domain_id
from cruise_planner.nodes.environment import process_environment, ros_environment
from cruise_planner.nodes.processes import start_planner
from cruise_planner.testing import load_clients

LOG_PATH = pathlib.Path(__file__).resolve().parents[1] / 'out' / 'bench' / 'logs' / 'load.log'


def parse_args(argv):
    """Return the command line options."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument('--clients', type=int, default=16)
    parser.add_argument('--requests', type=int, default=20, help='per client')
    parser.add_argument('--timeout', type=float, default=10.0, help='per request [s]')
    parser.add_argument('--domain', type=int, default=None,
                        help='ROS_DOMAIN_ID (1-101; default: a free one, claimed)')
    parser.add_argument('--concurrent', type=int, default=16,
                        help='max_concurrent_requests of the started planner')
    parser.add_argument('--external', action='store_true',
                        help='use a planner already running on the domain')
    options = parser.parse_args(argv)
    if options.external and options.domain is None:
        parser.error('--external needs --domain (the domain of the running planner)')
    return options


def planner_pid(domain_id):
    """Return the pid of the planner_node running on domain_id (for --external), or None."""
    import psutil
    for process in psutil.process_iter(['cmdline', 'environ']):
        try:
            cmdline = ' '.join(process.info['cmdline'] or [])
            domain = (process.info['environ'] or {}).get('ROS_DOMAIN_ID')
        except (psutil.Error, TypeError):
            continue
        if 'planner' in cmdline and domain == str(domain_id):
            return process.pid
    return None


def main(argv=None):
    """Run the benchmark; return the exit code (1 if a client failed to run)."""
    options = parse_args(argv)
    with contextlib.ExitStack() as stack:
        domain_id = options.domain
        if domain_id is None:
            domain_id, lock = claim_domain_id()
            stack.enter_context(lock)
        stack.enter_context(process_environment(domain_id))   # the clients inherit it
        if options.external:
            pid = planner_pid(domain_id)
        else:
            planner = start_planner(ros_environment(domain_id), LOG_PATH,
                                    '-p', f'max_concurrent_requests:={options.concurrent}')
            stack.callback(planner.stop, signal.SIGTERM, 10.0)
            pid = planner.pid
        # Warm-up: 8 client processes, 4 requests each.
        load_clients.run_load(8, 4, options.timeout, 4 * options.timeout + 30.0)
        rss_warm = load_clients.settled_rss_bytes(pid) if pid else None
        results, started = load_clients.run_load(options.clients, options.requests,
                                                 options.timeout,
                                                 options.requests * options.timeout + 60.0)
        rss_after = load_clients.settled_rss_bytes(pid) if pid else None
    records = [r for i in sorted(results) for r in results[i][0]]
    errors = {i: e for i, (_, e) in results.items() if e}
    figures = load_clients.figures(records, started)
    print(f'{os.cpu_count()} CPUs, ROS_DOMAIN_ID={domain_id}: '
          + load_clients.describe(figures, options.clients, rss_warm, rss_after))
    for index, error in sorted(errors.items()):
        print(f'client {index} failed:\n{error}', file=sys.stderr)
    return 1 if errors or len(results) < options.clients else 0


if __name__ == '__main__':
    sys.exit(main())
