# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 26: a batch of unique city pairs on Dask, the Python per flight, the single plan's.

The schedule (``testing.schedule.unique_city_pairs``): FLIGHTS flights between distinct
airport pairs of airportsdata (every unordered pair at most once), 500-12,000 km great
circles, each with a type that can fly it (the seed B747 and 25 OpenAP types) at a mass
that carries the fuel, ends written as IATA codes, ICAO codes or coordinates, and the Earth
model mixes of flat, sphere and rotating sphere (MODELS). The rotating ellipsoid is measured
apart (its geodesic table is still geographiclib's, per plan).

- 26c, throughput: the schedule as a CSV planned by ``batch.runner.run_batch`` (what
  ``cruise-planner batch --workers 2`` runs) on a LocalCluster of 2 workers, the plain rows
  with arrays (``batch.chunk_arrays``) and, for the ratio in the same run, every row one by
  one (``BatchOptions.per_row``: the per-row path of before, which remains selectable),
  alternately, REPEATS times each. Model plans per second of the planning phase; the
  cluster's start and warm-up apart.
- 26d, Python per flight: CHUNK flights of the schedule planned by ``worker.plan_chunk`` in
  this process, the CPU time (``time.process_time``) less that of the compiled kernel
  (``physics.batch.plan_many``), per flight; both ways, REPEATS times each; and once with a
  seventh of the flights on the rotating ellipsoid.
- 26e, the single plan: ``physics.plan`` of Zagreb-London, B747, flat and rotating sphere,
  30 s samples, as bench_inprocess: its time less its integrators' (the compiled RK4 loop),
  i.e. the Python around the kernels (validation, packing, series and summaries, comparison,
  replays), with the profile of where it goes.
"""

import os
import shutil
import tempfile
import time

import benchlib

FLIGHTS = 20000
CHUNK = 1000
REPEATS = 2
SEED = 20261222
#: The Earth model mixes of the throughput schedule (testing.schedule.MODEL_MIXES without the
#: rotating ellipsoid).
MODELS = ('rotating_sphere', 'flat,rotating_sphere', 'sphere', 'flat', 'sphere,rotating_sphere',
          'flat,sphere,rotating_sphere')
SINGLE_REPEATS = 200


def write_schedule(path, count, models=MODELS):
    """Write count flights of the unique schedule to path (CSV); the path."""
    from cruise_planner.testing.flights import write_flights
    from cruise_planner.testing.schedule import unique_city_pairs
    return write_flights(path, unique_city_pairs(count, SEED, models=models))


def throughput_run(path, per_row, out_dir):
    """Plan the file on 2 LocalCluster workers; return the BatchReport."""
    from cruise_planner.batch.runner import BatchOptions
    from cruise_planner.batch.runner import run_batch
    out = os.path.join(out_dir, f'results-{per_row}-{time.monotonic_ns()}.parquet')
    with open(os.devnull, 'w', encoding='utf-8') as quiet:
        report = run_batch(BatchOptions(flights_path=str(path), out=out, workers=2,
                                        per_row=per_row), quiet, terminal=False)
    shutil.rmtree(out)
    return report


def _chunk(models, count=CHUNK):
    import pyarrow as pa

    from cruise_planner.testing.schedule import unique_city_pairs
    rows = unique_city_pairs(count, SEED + 1, models=models)
    return pa.table({name: [row.get(name, '') for row in rows] for name in rows[0]})


def python_per_flight(chunk, per_row):
    """Plan the chunk in this process; return (Python ms per flight, model plans)."""
    import cruise_planner.batch.chunk_arrays as chunk_arrays
    from cruise_planner.batch.worker import BatchContext
    from cruise_planner.batch.worker import plan_chunk
    import cruise_planner.physics.batch as physics_batch
    kernel_s = [0.0]
    original = physics_batch.plan_many

    def timed(*arguments):
        started = time.process_time()
        original(*arguments)
        kernel_s[0] += time.process_time() - started
    physics_batch.plan_many = chunk_arrays.plan_many = timed
    try:
        context = BatchContext.from_config(per_row=per_row)
        started = time.process_time()
        result = plan_chunk(chunk, context)
        cpu_s = time.process_time() - started
    finally:
        physics_batch.plan_many = chunk_arrays.plan_many = original
    return (cpu_s - kernel_s[0]) / result.flights * 1e3, result.plans


def single_plan():
    """Return the plan time and its integrators' of Zagreb-London, both models (ms lists)."""
    from cruise_planner.physics import plan
    import cruise_planner.physics.planner as planner
    aircraft, settings = benchlib.aircraft(), benchlib.settings()
    request = benchlib.zagreb_london_request()
    integrate_s = [0.0]
    original = planner.INTEGRATORS[request.integrator]

    def timed(*arguments):
        started = time.perf_counter()
        outcome = original(*arguments)
        integrate_s[0] += time.perf_counter() - started
        return outcome
    planner.INTEGRATORS[request.integrator] = timed
    try:
        for _ in range(5):
            plan(request, aircraft, settings)
        totals, kernels = [], []
        for _ in range(SINGLE_REPEATS):
            integrate_s[0] = 0.0
            started = time.perf_counter()
            plan(request, aircraft, settings)
            totals.append((time.perf_counter() - started) * 1e3)
            kernels.append(integrate_s[0] * 1e3)
        profile = benchlib.profile_text(lambda: plan(request, aircraft, settings),
                                        repeats=100, lines=15)
    finally:
        planner.INTEGRATORS[request.integrator] = original
    return totals, kernels, profile


def run(profile=False):
    """Measure; return the results dict."""
    from cruise_planner.testing.schedule import lengths_km
    from cruise_planner.testing.schedule import MODEL_MIXES
    results = {'seed': SEED, 'cpu_count': os.cpu_count(), 'repeats': REPEATS,
               'load_average_at_start': os.getloadavg()}
    with tempfile.TemporaryDirectory(prefix='bench_batch_unique_') as folder:
        path = write_schedule(os.path.join(folder, 'unique.csv'), FLIGHTS)
        from cruise_planner.batch.flights import check_flights_file
        from cruise_planner.batch.flights import read_chunks
        rows = next(read_chunks(check_flights_file(str(path)), FLIGHTS)).to_pylist()
        mean_km, min_km, max_km = lengths_km(rows)
        rates, starts, failed, plans = {False: [], True: []}, {False: [], True: []}, {}, {}
        for _ in range(REPEATS):
            for per_row in (False, True):
                report = throughput_run(path, per_row, folder)
                rates[per_row].append(report.plans_per_s)
                starts[per_row].append(report.start_s)
                failed[per_row], plans[per_row] = report.failed, report.plans
    assert plans[False] == plans[True] and failed[False] == failed[True]
    results['schedule'] = {
        'flights': FLIGHTS, 'model_plans': plans[False], 'failed_flights': failed[False],
        'types': len({row['aircraft'] for row in rows}), 'models': list(MODELS),
        'length_km': {'mean': mean_km, 'min': min_km, 'max': max_km}}
    results['throughput'] = {
        'plans_per_s_arrays': benchlib.stats(rates[False]),
        'plans_per_s_per_row': benchlib.stats(rates[True]),
        'start_s_arrays': benchlib.stats(starts[False]),
        'start_s_per_row': benchlib.stats(starts[True])}
    results['throughput_ratio'] = (results['throughput']['plans_per_s_arrays']['median']
                                   / results['throughput']['plans_per_s_per_row']['median'])
    chunk = _chunk(MODELS)
    python_per_flight(chunk.slice(0, 50), False)
    python_per_flight(chunk.slice(0, 50), True)
    per_flight = {False: [], True: []}
    for _ in range(REPEATS):
        for per_row in (False, True):
            per_flight[per_row].append(python_per_flight(chunk, per_row)[0])
    results['python_ms_per_flight'] = {'arrays': benchlib.stats(per_flight[False]),
                                       'per_row': benchlib.stats(per_flight[True]),
                                       'flights': CHUNK}
    results['python_ratio'] = (results['python_ms_per_flight']['per_row']['median']
                               / results['python_ms_per_flight']['arrays']['median'])
    with_ellipsoid = _chunk(MODEL_MIXES)
    results['python_ms_per_flight_with_ellipsoid'] = {
        'arrays': python_per_flight(with_ellipsoid, False)[0],
        'per_row': python_per_flight(with_ellipsoid, True)[0],
        'models': list(MODEL_MIXES)}
    totals, kernels, single_profile = single_plan()
    outside = [total - kernel for total, kernel in zip(totals, kernels)]
    results['single_plan'] = {'plan_ms': benchlib.stats(totals),
                              'integration_ms': benchlib.stats(kernels),
                              'python_around_ms': benchlib.stats(outside)}
    results['load_average_at_end'] = os.getloadavg()
    if profile or not benchlib.target_met('26e', results['single_plan']['python_around_ms'][
            'median']):
        results['profile_single_plan'] = single_profile
    if profile or not benchlib.target_met('26c', results['throughput']['plans_per_s_arrays'][
            'median']):
        results['profile_chunk'] = benchlib.profile_text(
            lambda: python_per_flight(chunk, False))
    return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
