# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The client side of a batch: the cluster, the chunks sent to it, the results written back.

:func:`run_batch` checks the flights file and the output before any work (FlightsFileError,
OutputError), then starts a Dask ``LocalCluster`` (one single-threaded worker process per
core, or ``workers``) or connects to the scheduler it is given, loads the compiled kernels
in every worker once (a worker plugin, so workers that join later warm up too) and sends the
flights in chunks (``worker.plan_chunk``), at most two per worker thread in flight, so that
memory follows the chunk size and not the batch size. Each completed chunk is written at
once as a part of the results dataset (``output.ResultsDataset``); a worker lost mid-batch
costs only its chunks, which Dask runs again elsewhere, and each chunk's result is written
once. With ``resume`` the flights already in the output are skipped. Ctrl-C (or SIGTERM)
stops the batch, keeps every part written, and :func:`main` exits with 130.

The LocalCluster's processes are started with SIGINT ignored: a terminal's Ctrl-C reaches the
whole process group, and the workers must not die of it while this process stops the batch.
"""

import contextlib
from dataclasses import dataclass
import logging
import math
import os
import signal
import sys
import time
from typing import Any, Optional, TextIO

from cruise_planner.batch.flights import check_flights_file
from cruise_planner.batch.flights import FlightsFileError
from cruise_planner.batch.flights import read_chunks
from cruise_planner.batch.output import OutputError
from cruise_planner.batch.output import ResultsDataset
from cruise_planner.batch.progress import BatchProgress
from cruise_planner.batch.worker import BatchContext
from cruise_planner.batch.worker import plan_chunk
from distributed import Client
from distributed import LocalCluster
from distributed import wait
from distributed import WorkerPlugin

#: Largest chunk the runner picks by itself (flights); --chunk-size sets any other.
MAX_AUTO_CHUNK_FLIGHTS = 1000
#: Chunks in flight per worker thread: one running, one queued.
CHUNKS_PER_THREAD = 2
#: Chunks per worker thread the automatic chunk size aims at (for an even finish).
_CHUNKS_PER_THREAD_TARGET = 4
CONNECT_TIMEOUT_S = 10.0
WORKER_TIMEOUT_S = 60.0
#: Seconds between two looks at the cluster's size, and the progress's redraw period.
_CLUSTER_LOOK_S = 2.0
_POLL_S = 0.2
EXIT_INTERRUPTED = 130


class BatchError(RuntimeError):
    """The batch cannot run (the cluster is unreachable, the workers lack the package)."""


@dataclass(frozen=True)
class BatchOptions:
    """What ``cruise-planner batch`` was asked (see cli.py for each option)."""

    flights_path: str
    out: str
    scheduler: Optional[str] = None
    workers: Optional[int] = None
    chunk_size: Optional[int] = None
    resume: bool = False
    #: Every row one by one (``worker.BatchContext.per_row``): the benchmark's comparison.
    per_row: bool = False


@dataclass
class BatchReport:
    """What a batch did: flights of the file, skipped, planned now, failed; times."""

    flights_in_file: int
    skipped: int
    flights: int = 0
    failed: int = 0
    plans: int = 0
    parts: int = 0
    worker_threads: int = 0
    chunk_size: int = 0
    start_s: float = 0.0
    planning_s: float = 0.0
    interrupted: bool = False

    @property
    def plans_per_s(self) -> float:
        """Model plans per second of the planning phase (chunks sent to results written)."""
        return self.plans / self.planning_s if self.planning_s > 0 else 0.0


class _WarmUp(WorkerPlugin):
    """Load the compiled kernels in a worker once, when it joins (before any chunk)."""

    name = 'cruise_planner-batch-warm-up'

    def __init__(self, context):
        self.context = context

    def setup(self, worker: Any) -> None:
        """Plan one flight with every model in the worker's process."""
        from cruise_planner.batch.worker import warm_up
        warm_up(self.context)


@contextlib.contextmanager
def _signal_ignored(signum):
    previous = signal.signal(signum, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signum, previous)


@contextlib.contextmanager
def _client(options):
    """Yield a Client of the options' cluster (a LocalCluster unless a scheduler is given)."""
    logging.getLogger('distributed').setLevel(logging.ERROR)
    if options.scheduler:
        try:
            client = Client(options.scheduler, timeout=CONNECT_TIMEOUT_S)
        except (OSError, TimeoutError, ValueError) as error:
            raise BatchError(f'--scheduler {options.scheduler}: cannot connect: {error}') \
                from None
        try:
            try:
                client.wait_for_workers(options.workers or 1, timeout=WORKER_TIMEOUT_S)
            except TimeoutError:
                raise BatchError(f'--scheduler {options.scheduler}: fewer than '
                                 f'{options.workers or 1} workers joined within '
                                 f'{WORKER_TIMEOUT_S:g} s') from None
            yield client
        finally:
            client.close()
        return
    # The workers' own logs stay quiet: a heartbeat racing the scheduler's close logs an
    # error with a traceback; what matters reaches the client (task errors, a lost worker).
    with _signal_ignored(signal.SIGINT):
        cluster = LocalCluster(n_workers=options.workers or os.cpu_count() or 1,
                               threads_per_worker=1, processes=True, host='127.0.0.1',
                               dashboard_address=None, silence_logs=logging.CRITICAL)
    try:
        client = Client(cluster)
        try:
            yield client
        finally:
            client.close()
    finally:
        cluster.close()


def _threads(client):
    return sum(client.nthreads().values())


def _warm_up(client, context):
    try:
        client.register_plugin(_WarmUp(context))
    except (ImportError, AttributeError) as error:
        raise BatchError(f'the workers cannot run the batch ({error}); install cruise_planner '
                         'in their environment') from None


def _chunk_size(options, remaining, threads):
    if options.chunk_size:
        return options.chunk_size
    target = math.ceil(remaining / (_CHUNKS_PER_THREAD_TARGET * max(1, threads)))
    return max(1, min(MAX_AUTO_CHUNK_FLIGHTS, target))


def _say(stream, text):
    stream.write(f'batch: {text}\n')
    stream.flush()


def _plan_chunks(client, chunks, context, dataset, report, progress):
    """Send the chunks, keeping a few per worker thread in flight; write each result."""
    in_flight = set()
    exhausted = False
    limit, looked_at = 0, -math.inf
    try:
        while True:
            if time.monotonic() - looked_at > _CLUSTER_LOOK_S:
                limit = CHUNKS_PER_THREAD * max(1, _threads(client))
                looked_at = time.monotonic()
            while not exhausted and len(in_flight) < limit:
                chunk = next(chunks, None)
                if chunk is None:
                    exhausted = True
                    break
                in_flight.add(client.submit(plan_chunk, chunk, context, pure=False))
            if not in_flight:
                return
            try:
                done, in_flight = wait(in_flight, timeout=_POLL_S, return_when='FIRST_COMPLETED')
            except TimeoutError:
                progress.tick()
                continue
            for future in done:
                result = future.result()
                dataset.write(result.table)
                report.parts += 1
                report.flights += result.flights
                report.failed += result.failed_flights
                report.plans += result.plans
                progress.update(result.flights, result.failed_flights, result.plans)
                future.release()
    finally:
        for future in in_flight:
            future.cancel()


def run_batch(options: BatchOptions, stream: Optional[TextIO] = None,
              terminal: Optional[bool] = None) -> BatchReport:
    """
    Run a batch; return its report (``interrupted`` when stopped by Ctrl-C).

    Raises FlightsFileError or OutputError before any work for a file or an output that
    cannot be used, BatchError when the cluster cannot run it. Progress goes to ``stream``
    (stderr), as a bar when ``terminal`` (default: the stream is a TTY).
    """
    stream = sys.stderr if stream is None else stream
    started = time.monotonic()
    flights = check_flights_file(options.flights_path)
    dataset = ResultsDataset(options.out, options.resume)
    done = dataset.done_ids() if options.resume else set()
    context = BatchContext.from_config(options.per_row)
    report = BatchReport(flights_in_file=flights.row_count, skipped=0)
    remaining = flights.row_count
    if done:
        report.skipped = flights.row_count - sum(
            len(chunk) for chunk in read_chunks(flights, 65536, skip_ids=done))
        remaining -= report.skipped
        _say(stream, f'{report.skipped} of {flights.row_count} flights are in {options.out} '
                     'already: planning the other '
                     f'{remaining}')
    if not remaining:
        _say(stream, f'nothing to plan: every flight of {options.flights_path} is in '
                     f'{options.out}')
        return report
    with _client(options) as client:
        _warm_up(client, context)
        report.worker_threads = _threads(client)
        report.chunk_size = _chunk_size(options, remaining, report.worker_threads)
        where = (f'the cluster at {options.scheduler}' if options.scheduler else
                 'a local cluster')
        _say(stream, f'{remaining} flights from {options.flights_path} in chunks of '
                     f'{report.chunk_size} on {where} ({report.worker_threads} worker '
                     f'threads)')
        report.start_s = time.monotonic() - started
        progress = BatchProgress(remaining, stream, terminal)
        try:
            _plan_chunks(client, read_chunks(flights, report.chunk_size, skip_ids=done),
                         context, dataset, report, progress)
        except KeyboardInterrupt:
            report.interrupted = True
        report.planning_s = progress.elapsed_s
        progress.finish()
    return report


def _stop_on_sigterm(signum, frame):
    raise KeyboardInterrupt


def main(options: BatchOptions, stream: Optional[TextIO] = None) -> int:
    """Run a batch from the command line; return the exit code (2: bad input, 130: stopped)."""
    stream = sys.stderr if stream is None else stream
    previous = signal.signal(signal.SIGTERM, _stop_on_sigterm)
    try:
        report = run_batch(options, stream)
    except (FlightsFileError, OutputError, BatchError) as error:
        stream.write(f'cruise-planner: error: {error}\n')
        return 2
    except KeyboardInterrupt:
        stream.write('cruise-planner: stopped before any flight was planned\n')
        return EXIT_INTERRUPTED
    finally:
        signal.signal(signal.SIGTERM, previous)
    if report.interrupted:
        _say(stream, f'stopped after {report.flights} flights; their results are in '
                     f'{options.out}: rerun with --resume to plan the other '
                     f'{report.flights_in_file - report.skipped - report.flights}')
        return EXIT_INTERRUPTED
    if report.flights:
        _say(stream, f'{report.flights} flights ({report.plans} model plans) in '
                     f'{report.planning_s:.1f} s, {report.plans_per_s:.0f} plans/s after '
                     f'{report.start_s:.1f} s of start-up; {report.failed} flights failed '
                     f'(success false in {options.out})')
    return 0
