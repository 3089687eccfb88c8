# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
A real Dask cluster on this machine for tests and benchmarks: ``dask scheduler`` and workers.

:class:`DaskCluster` starts ``dask scheduler`` on the loopback interface on a free port (the
port 0 it is given picks one; its scheduler file says which) and single-threaded ``dask
worker`` processes without a nanny (a worker that is killed stays dead, as a lost machine
would), each a :class:`~cruise_planner.nodes.processes.NodeProcess` with its own log. It is
a context manager that stops them all; :meth:`DaskCluster.kill_worker` kills one. Imports
only the standard library and the harness; the ``dask`` console script of this venv runs
the processes.
"""

import json
from pathlib import Path
import re
import socket
import time

from cruise_planner.nodes.processes import NodeProcess

LOOPBACK = '127.0.0.1'
START_TIMEOUT_S = 60.0
_CONNECTED = re.compile(r'Registered to:\s+tcp://')


def _scheduler_address(scheduler_file):
    try:
        return json.loads(Path(scheduler_file).read_text())['address']
    except (OSError, ValueError, KeyError):
        return None


class DaskCluster:
    """A scheduler and worker processes on 127.0.0.1; their logs in ``log_dir``."""

    def __init__(self, log_dir, workers=2, env=None):
        """Start the scheduler and ``workers`` workers; return once every worker has joined."""
        self.log_dir = Path(log_dir)
        self.log_dir.mkdir(parents=True, exist_ok=True)
        self.env = env
        self.workers = []
        scheduler_file = self.log_dir / f'scheduler-{time.monotonic_ns()}.json'
        self.scheduler = NodeProcess(
            ['dask', 'scheduler', '--host', LOOPBACK, '--port', '0', '--no-dashboard',
             '--scheduler-file', scheduler_file], env, self.log_dir / 'scheduler.log',
            'dask-scheduler')
        try:
            self.address = self.scheduler.wait_until(
                lambda: _scheduler_address(scheduler_file), START_TIMEOUT_S,
                'the scheduler file')
            for index in range(workers):
                self.add_worker(f'worker-{index}')
            for worker in self.workers:
                worker.wait_until(lambda w=worker: _CONNECTED.search(w.output()),
                                  START_TIMEOUT_S, f'{worker.name} to join')
        except BaseException:
            self.stop()
            raise

    def add_worker(self, name: str) -> NodeProcess:
        """Start one more worker (single-threaded, no nanny); return its process."""
        worker = NodeProcess(
            ['dask', 'worker', self.address, '--nthreads', '1', '--no-nanny', '--no-dashboard',
             '--host', LOOPBACK, '--name', name, '--local-directory', self.log_dir / name],
            self.env, self.log_dir / f'{name}.log', name)
        self.workers.append(worker)
        return worker

    def kill_worker(self, index: int) -> int:
        """SIGKILL a worker, as a machine that is lost; return its exit code."""
        return self.workers[index].kill()

    def stop(self) -> None:
        """Stop every worker, then the scheduler."""
        for worker in self.workers:
            worker.stop()
        self.scheduler.stop()

    def __enter__(self):
        """Use as a context manager: stopped on leaving."""
        return self

    def __exit__(self, *exc_info):
        """Stop the cluster."""
        self.stop()
        return False


def free_port(host: str = LOOPBACK) -> int:
    """Return a port nothing listened on a moment ago."""
    with socket.socket() as probe:
        probe.bind((host, 0))
        return probe.getsockname()[1]
