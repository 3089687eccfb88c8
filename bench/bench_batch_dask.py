# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 11: `cruise-planner batch` on a Dask LocalCluster: throughput, scaling, memory.

A schedule of flights of Zagreb-London length in a CSV file: ROUTES city pairs (1200-1500
km great circles from around Zagreb), each flight on one of them with its own B747 mass
(260-320 t) and Mach number (0.86-0.9) (``testing.flights.random_flights``). A route's
geodesic length (geographiclib, ~0.13 ms in Python) is then computed once per worker and
route, as a schedule or its re-planning repeats routes; the profile of a chunk shows the
cost per flight otherwise.

- Throughput (12a) and scaling (12c): THROUGHPUT_FLIGHTS flights, rotating_sphere only,
  planned by ``batch.runner.run_batch`` in this process on a LocalCluster of 2 workers and of
  1 worker, alternately, REPEATS times each. Plans per second are those of the planning
  phase (the first chunk sent to the last part written): Dask's scheduling, the transfer of
  the chunks and results, the Parquet writing and the per-flight Python (resolution,
  validation, packing) included; the cluster's start (and the warm-up of its workers) is
  given apart. The workers' CPU time over the wall time says how many cores they got.
- Memory (12b): the CLI as a process (``cruise-planner batch``, default models flat and
  rotating_sphere) on SMALL_FLIGHTS and on MEMORY_FLIGHTS flights; the peak, over the run,
  of the summed RSS of the process and all its children (the LocalCluster's workers),
  sampled every 0.1 s. Constant in the batch size means the two peaks differ little.
"""

import os
import shutil
import subprocess
import sys
import tempfile
import threading
import time

import benchlib

THROUGHPUT_FLIGHTS = 12000
REPEATS = 3
SMALL_FLIGHTS = 20000
MEMORY_FLIGHTS = 100000
SEED = 20261215
#: City pairs of the schedule: flights share them (each flight its own mass and Mach).
ROUTES = 500
SAMPLE_PERIOD_S = 0.1


def write_flights(path, count, models=None):
    """Write count Zagreb-London-length flights on ROUTES routes to path (CSV); the path."""
    from cruise_planner.testing.flights import random_flights
    from cruise_planner.testing.flights import write_flights as write
    return write(path, random_flights(count, SEED, models=models, route_count=ROUTES))


class _WorkerCpu:
    """
    A progress stream that samples the CPU time of this process's children (the workers).

    The runner writes its 'in chunks of' line once the cluster is up and warm, and its last
    progress line when the last part is written: the CPU between the two, over the wall
    time between them, is the cores the workers got while planning.
    """

    def __init__(self):
        import psutil
        self._me = psutil.Process()
        self.start = self.last = None

    def _sample(self):
        total = 0.0
        for child in self._me.children(recursive=True):
            try:
                times = child.cpu_times()
                total += times.user + times.system
            except Exception:
                pass
        return time.monotonic(), total, time.process_time()

    def write(self, text):
        """Sample at the start line and at every later line."""
        if 'in chunks of' in text:
            self.start = self._sample()
        elif self.start is not None:
            self.last = self._sample()

    def flush(self):
        """Nothing is buffered."""

    def isatty(self):
        """Plain lines, not a bar."""
        return False

    def cores(self):
        """Return the CPU seconds per wall second of the workers and of this process."""
        (t0, workers0, own0), (t1, workers1, own1) = self.start, self.last
        return (workers1 - workers0) / (t1 - t0), (own1 - own0) / (t1 - t0)


def throughput_run(path, workers, out_dir):
    """Plan the file on a LocalCluster of workers; return (report, cores the workers got)."""
    from cruise_planner.batch.runner import BatchOptions
    from cruise_planner.batch.runner import run_batch
    out = os.path.join(out_dir, f'results-{workers}-{time.monotonic_ns()}.parquet')
    watch = _WorkerCpu()
    report = run_batch(BatchOptions(flights_path=str(path), out=out, workers=workers), watch,
                       terminal=False)
    shutil.rmtree(out)
    return report, watch.cores()


def rss_run(path, out_dir):
    """Run the CLI as a process on the file; return (peak summed RSS MB, its report line)."""
    import psutil
    out = os.path.join(out_dir, f'memory-{time.monotonic_ns()}.parquet')
    process = subprocess.Popen(
        [os.path.join(os.path.dirname(sys.executable), 'cruise-planner'), 'batch', str(path),
         '--out', out], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    root = psutil.Process(process.pid)
    peak = [0]

    def sample():
        while process.poll() is None:
            total = 0
            for member in [root, *root.children(recursive=True)]:
                try:
                    total += member.memory_info().rss
                except psutil.Error:
                    pass
            peak[0] = max(peak[0], total)
            time.sleep(SAMPLE_PERIOD_S)
    sampler = threading.Thread(target=sample, daemon=True)
    sampler.start()
    _, err = process.communicate(timeout=550)
    sampler.join()
    if process.returncode != 0:
        raise RuntimeError(f'cruise-planner batch failed: {err}')
    shutil.rmtree(out)
    return peak[0] / 2 ** 20, err.strip().splitlines()[-1]


def run(profile=False):
    """Measure; return the results dict."""
    results = {'seed': SEED, 'cpu_count': os.cpu_count(), 'repeats': REPEATS}
    with tempfile.TemporaryDirectory(prefix='bench_batch_dask_') as folder:
        path = write_flights(os.path.join(folder, 'sphere.csv'), THROUGHPUT_FLIGHTS,
                             models='rotating_sphere')
        rates, starts = {1: [], 2: []}, {1: [], 2: []}
        cores, client_cores = {1: [], 2: []}, {1: [], 2: []}
        for _ in range(REPEATS):
            for workers in (2, 1):
                report, (got, client) = throughput_run(path, workers, folder)
                assert report.failed == 0 and report.plans == THROUGHPUT_FLIGHTS
                rates[workers].append(report.plans_per_s)
                starts[workers].append(report.start_s)
                cores[workers].append(got)
                client_cores[workers].append(client)
        results['throughput'] = {
            'flights': THROUGHPUT_FLIGHTS, 'model': 'rotating_sphere',
            'plans_per_s_2_workers': benchlib.stats(rates[2]),
            'plans_per_s_1_worker': benchlib.stats(rates[1]),
            'start_s_2_workers': benchlib.stats(starts[2]),
            'start_s_1_worker': benchlib.stats(starts[1]),
            'worker_cores_2_workers': benchlib.stats(cores[2]),
            'worker_cores_1_worker': benchlib.stats(cores[1]),
            'client_cores_2_workers': benchlib.stats(client_cores[2])}
        per_core = [rate / got for rate, got in zip(rates[2] + rates[1], cores[2] + cores[1])]
        results['throughput']['plans_per_worker_cpu_s'] = benchlib.stats(per_core)
        results['scaling_1_to_2'] = (results['throughput']['plans_per_s_2_workers']['median']
                                     / results['throughput']['plans_per_s_1_worker']['median'])
        memory = {}
        for count in (SMALL_FLIGHTS, MEMORY_FLIGHTS):
            flights = write_flights(os.path.join(folder, f'two_models_{count}.csv'), count)
            peak_mb, line = rss_run(flights, folder)
            memory[str(count)] = {'peak_rss_mb': peak_mb, 'report': line}
            os.remove(flights)
        results['memory'] = memory
        results['peak_rss_mb'] = memory[str(MEMORY_FLIGHTS)]['peak_rss_mb']
        results['peak_rss_growth_pct'] = 100.0 * (
            memory[str(MEMORY_FLIGHTS)]['peak_rss_mb'] / memory[str(SMALL_FLIGHTS)]['peak_rss_mb']
            - 1.0)
    met = benchlib.target_met('12a', results['throughput']['plans_per_s_2_workers']['median'])
    if profile or not met:
        results['profile'] = _profile_chunk()
    return results


def _profile_chunk():
    """Profile one chunk of 1000 schedule flights planned in this process (a worker's part)."""
    import pyarrow as pa

    from cruise_planner.batch.worker import BatchContext
    from cruise_planner.batch.worker import plan_chunk
    from cruise_planner.batch.worker import warm_up
    from cruise_planner.testing.flights import random_flights
    context = BatchContext.from_config()
    warm_up(context)
    rows = random_flights(1000, SEED, models='rotating_sphere', route_count=ROUTES)
    chunk = pa.table({name: [row[name] for row in rows] for name in rows[0]})
    return benchlib.profile_text(lambda: plan_chunk(chunk, context))


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
