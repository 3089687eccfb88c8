# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 6: a batch of 1 000 random city pairs, both models, on both cores.

Pairs are drawn with a seeded RNG from CITIES (major airports), kept when the great circle is
500-8 000 km long and the request passes the planner's validation (latitudes, the flat
model's rhumb line, thrust); each is a full request (11000 m, Mach 0.9, the maximum
take-off mass so that the fuel suffices for 8 000 km, both models, 30 s samples), one plan =
one request with both models.

Parallel: a ProcessPoolExecutor with 2 workers (spawned, each warmed up first: the numba
cache loaded and a plan made), requests in chunks; a worker returns the flight time and fuel
of each model (the trajectories stay in the worker, as in a what-if loop that keeps the
figures). Single: the same requests in this process. Each of the REPEATS rounds runs the
whole batch on the workers and then a third of it (every third pair) in this process, so
that the machine's load hits both alike; plans per second of each and their ratio. The CPU
time the workers (psutil) and this process used in the timed runs, over the wall time, says
how many cores the runs actually got on a shared machine; the CPU time per plan is the
load-independent cost.
"""

import random

import benchlib

SEED = 20261213
BATCH = 1000
REPEATS = 3
WORKERS = 2
CHUNK = 25
MIN_KM, MAX_KM = 500.0, 8000.0

#: (IATA code, latitude deg, longitude deg) of airport reference points, rounded.
CITIES = (
    ('ATL', 33.64, -84.43), ('PEK', 40.08, 116.58), ('LAX', 33.94, -118.41),
    ('DXB', 25.25, 55.36), ('HND', 35.55, 139.78), ('ORD', 41.98, -87.90),
    ('LHR', 51.47, -0.45), ('PVG', 31.14, 121.81), ('CDG', 49.01, 2.55),
    ('DFW', 32.90, -97.04), ('CAN', 23.39, 113.30), ('AMS', 52.31, 4.77),
    ('HKG', 22.31, 113.91), ('ICN', 37.46, 126.44), ('FRA', 50.04, 8.56),
    ('DEN', 39.86, -104.67), ('DEL', 28.56, 77.10), ('SIN', 1.36, 103.99),
    ('BKK', 13.69, 100.75), ('JFK', 40.64, -73.78), ('KUL', 2.75, 101.71),
    ('MAD', 40.47, -3.56), ('SFO', 37.62, -122.38), ('CTU', 30.58, 103.95),
    ('SZX', 22.64, 113.81), ('BCN', 41.30, 2.08), ('IST', 41.26, 28.74),
    ('SEA', 47.45, -122.31), ('LAS', 36.08, -115.15), ('MCO', 28.43, -81.31),
    ('YYZ', 43.68, -79.63), ('MEX', 19.44, -99.07), ('CLT', 35.21, -80.94),
    ('SVO', 55.97, 37.41), ('TPE', 25.08, 121.23), ('KMG', 25.10, 102.93),
    ('MUC', 48.35, 11.79), ('BOM', 19.09, 72.87), ('MNL', 14.51, 121.02),
    ('GRU', -23.43, -46.47), ('SYD', -33.95, 151.18), ('JNB', -26.14, 28.25),
    ('CAI', 30.12, 31.41), ('LOS', 6.58, 3.32), ('NBO', -1.32, 36.93),
    ('EZE', -34.82, -58.54), ('BOG', 4.70, -74.15), ('LIM', -12.02, -77.11),
    ('SCL', -33.39, -70.79), ('PER', -31.94, 115.97), ('AKL', -37.01, 174.79),
    ('ZAG', 45.74, 16.07), ('VIE', 48.11, 16.57), ('FCO', 41.80, 12.24),
    ('ATH', 37.94, 23.94), ('HEL', 60.32, 24.96), ('KEF', 63.99, -22.61),
    ('ANC', 61.17, -150.00), ('HNL', 21.32, -157.92), ('RUH', 24.96, 46.70),
)


def batch_request(pair):
    """Return the RouteRequest of a (origin, destination) pair of the batch."""
    return benchlib.route_request(pair[0], pair[1],
                                  mass_kg=benchlib.aircraft().maximum_takeoff_mass_kg)


def city_pairs(count=BATCH, seed=SEED):
    """Return count random valid (origin, destination) (lat, lon) pairs, 500-8 000 km."""
    from cruise_planner.physics import PlanningError
    from cruise_planner.physics import validate_request
    rng = random.Random(seed)
    aircraft = benchlib.aircraft()
    pairs = []
    while len(pairs) < count:
        (_, a_lat, a_lon), (_, b_lat, b_lon) = rng.sample(CITIES, 2)
        pair = ((a_lat, a_lon), (b_lat, b_lon))
        if not MIN_KM <= benchlib.great_circle_km(*pair) <= MAX_KM:
            continue
        try:
            validate_request(batch_request(pair), aircraft, 100000)
        except PlanningError:
            continue
        pairs.append(pair)
    return pairs


_WORKER = {}


def _worker_init():
    """Initialise a worker: aircraft, settings, and one plan (loads the compiled kernels)."""
    from cruise_planner.config import load_planner_defaults
    from cruise_planner.physics import PlannerSettings
    from cruise_planner.physics import plan
    _WORKER['aircraft'] = benchlib.aircraft()
    _WORKER['settings'] = PlannerSettings.from_parameters(load_planner_defaults())
    _WORKER['plan'] = plan
    plan(benchlib.zagreb_london_request(), _WORKER['aircraft'], _WORKER['settings'])


def plan_pair(pair):
    """Plan one request (both models) in a worker; return [(flight time s, fuel kg), ...]."""
    request = batch_request(pair)
    route_plan = _WORKER['plan'](request, _WORKER['aircraft'], _WORKER['settings'])
    return [(m.summary.flight_time_s, m.summary.fuel_burned_kg) for m in route_plan.models]


def _cpu_s(processes):
    """Return the user + system CPU seconds the processes used so far."""
    total = 0.0
    for process in processes:
        times = process.cpu_times()
        total += times.user + times.system
    return total


def run(profile=False):
    """Measure; return the results dict."""
    from concurrent.futures import ProcessPoolExecutor
    import multiprocessing
    import os
    import time

    import psutil
    pairs = city_pairs()
    lengths = [benchlib.great_circle_km(o, d) for o, d in pairs]
    _worker_init()
    parallel, single, answers, serial = [], [], None, []
    context = multiprocessing.get_context('spawn')
    slices = [pairs[k::REPEATS] for k in range(REPEATS)]
    wall = {'parallel': 0.0, 'single': 0.0}
    cpu = {'parallel': 0.0, 'single': 0.0}
    with ProcessPoolExecutor(WORKERS, mp_context=context, initializer=_worker_init) as pool:
        list(pool.map(plan_pair, pairs[:100], chunksize=5))   # warm-up of both workers
        workers = [psutil.Process(p.pid) for p in multiprocessing.active_children()]
        for part in slices:
            # The whole batch on both workers, then a third of it in this process (interleaved,
            # so that the machine's load hits both alike; the workers idle meanwhile).
            cpu_before = _cpu_s(workers)
            started = time.perf_counter()
            answers = list(pool.map(plan_pair, pairs, chunksize=CHUNK))
            elapsed = time.perf_counter() - started
            cpu['parallel'] += _cpu_s(workers) - cpu_before
            wall['parallel'] += elapsed
            parallel.append(len(pairs) / elapsed)
            cpu_before = time.process_time()
            started = time.perf_counter()
            serial.append([plan_pair(pair) for pair in part])
            elapsed = time.perf_counter() - started
            cpu['single'] += time.process_time() - cpu_before
            wall['single'] += elapsed
            single.append(len(part) / elapsed)
    by_slice = [answers[k::REPEATS] for k in range(REPEATS)]
    assert serial == by_slice, 'the workers and the single process disagree'
    results = {
        'plans': len(pairs), 'workers': WORKERS, 'cpu_count': os.cpu_count(),
        'seed': SEED, 'chunk': CHUNK,
        'length_km': {'mean': sum(lengths) / len(lengths), 'min': min(lengths),
                      'max': max(lengths)},
        'parallel_plans_per_s': benchlib.stats(parallel),
        'single_plans_per_s': benchlib.stats(single),
    }
    results['cores_obtained_parallel'] = cpu['parallel'] / wall['parallel']
    results['cores_obtained_single'] = cpu['single'] / wall['single']
    results['cpu_ms_per_plan'] = cpu['parallel'] / (len(pairs) * REPEATS) * 1e3
    results['parallel_over_single'] = (results['parallel_plans_per_s']['median']
                                       / results['single_plans_per_s']['median'])
    met = benchlib.target_met('6', results['parallel_plans_per_s']['median'])
    if profile or not met:
        results['profile'] = benchlib.profile_text(
            lambda: [plan_pair(pair) for pair in pairs[:100]])
    return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
