# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 3: the seed's method against the planner, Zagreb-London, in the same run.

The seed's method is ``seed_method.py``: fixed-step RK4 at dt = 1 s, one scalar pure-Python
step at a time on plain floats with ``math`` (the SEED-METHOD BASELINE, a benchmark-only
re-implementation of the same equations). It flies one model at a time; its time for both
models is the sum of the two. The planner is ``plan`` at its defaults; its integration alone
(``integrate_model`` of both models: the compiled RK4 and the arrival event, without the
time series, summaries and comparison) is timed too, to show what bounds the ratio, and, as
context, the planner with rk4_max_step_s = 30 s (one RK4 step per 30 s sample; its accuracy
is in bench_accuracy.py). Seed runs and planner runs are interleaved; the ratios are of
medians measured here.

Also measured, for context only: the package's own kernels run by the interpreter
(``NUMBA_DISABLE_JIT=1``, numpy arrays, the same dt = 1 s), in a subprocess.
The accuracy check of the baseline: its arrival point, flight time and fuel against the
planner's (printed; against the converged run in bench_accuracy.py).
"""

import dataclasses
import json
import os
import subprocess
import sys

import benchlib

SEED_REPEATS = 7
PLANNER_REPEATS_PER_SEED = 15
MODELS = ('flat', 'rotating_sphere')

# Run with NUMBA_DISABLE_JIT=1: the package's RK4 kernel interpreted, 1 s step, 1 s samples.
# `python -c` puts the working directory (bench/) first on the module path: benchlib is found.
_INTERPRETED = r"""
import json, sys, time
import benchlib
from cruise_planner.physics import PlannerSettings
from cruise_planner.physics.integrate import integrate_rk4
from cruise_planner.physics.packing import initial_state, kernel_parameters
aircraft = benchlib.aircraft()
request = benchlib.zagreb_london_request()
out = {}
for model in request.earth_models:
    p, tables = kernel_parameters(request, aircraft, model, benchlib.settings())
    y0 = initial_state(request, p)
    durations = []
    for _ in range(int(sys.argv[1])):
        started = time.perf_counter()
        integrate_rk4(y0, p, tables, 1.0, 1.0, 100000)
        durations.append(time.perf_counter() - started)
    out[model] = durations
print(json.dumps(out))
"""


def interpreted_kernels(repeats=2):
    """Return {model: [s, ...]} of the package kernels interpreted, dt = 1 s (subprocess)."""
    env = dict(os.environ, NUMBA_DISABLE_JIT='1')
    output = subprocess.run([sys.executable, '-c', _INTERPRETED, str(repeats)], env=env,
                            cwd=benchlib.ROOT / 'bench', check=True, capture_output=True,
                            text=True, timeout=300).stdout
    return json.loads(output.splitlines()[-1])


def run(profile=False):
    """Measure; return the results dict."""
    import time

    from cruise_planner.config import load_planner_defaults
    from cruise_planner.physics import PlannerSettings
    from cruise_planner.physics import plan
    from cruise_planner.physics.planner import integrate_model
    import seed_method
    aircraft = benchlib.aircraft()
    settings = PlannerSettings.from_parameters(load_planner_defaults())
    requests = {'flat': benchlib.zagreb_london_request(('flat',)),
                'rotating_sphere': benchlib.zagreb_london_request(('rotating_sphere',)),
                'both': benchlib.zagreb_london_request(MODELS)}
    both = requests['both']
    # Warm-up of both (compiled kernels loaded, caches warm).
    for _ in range(5):
        for request in requests.values():
            plan(request, aircraft, settings)
    for model in MODELS:
        seed_method.seed_flight(both, aircraft, model, settings)

    seed = {model: [] for model in MODELS}
    ours = {name: [] for name in requests}
    integration = []
    # Context: the planner with the RK4 step at the whole 30 s sample interval.
    coarse_settings = dataclasses.replace(settings, rk4_max_step_s=30.0)
    coarse = []
    seed_results = {}
    for _ in range(SEED_REPEATS):
        for model in MODELS:
            started = time.perf_counter()
            seed_results[model] = seed_method.seed_flight(both, aircraft, model, settings)
            seed[model].append(time.perf_counter() - started)
        for _ in range(PLANNER_REPEATS_PER_SEED):
            for name, request in requests.items():
                started = time.perf_counter()
                plan(request, aircraft, settings)
                ours[name].append(time.perf_counter() - started)
            started = time.perf_counter()
            for model in MODELS:
                integrate_model(both, aircraft, model, settings)
            integration.append(time.perf_counter() - started)
            started = time.perf_counter()
            plan(both, aircraft, coarse_settings)
            coarse.append(time.perf_counter() - started)
    seed['both'] = [a + b for a, b in zip(seed['flat'], seed['rotating_sphere'])]
    seed_ms = {name: benchlib.scaled(benchlib.stats(d), 1e3) for name, d in seed.items()}
    ours_ms = {name: benchlib.scaled(benchlib.stats(d), 1e3) for name, d in ours.items()}
    ratio = {name: seed_ms[name]['median'] / ours_ms[name]['median'] for name in seed_ms}
    integration_ms = benchlib.scaled(benchlib.stats(integration), 1e3)
    coarse_ms = benchlib.scaled(benchlib.stats(coarse), 1e3)

    reference = plan(both, aircraft, settings)
    differences = {}
    for model in MODELS:
        s, o = seed_results[model], reference.model(model).summary
        differences[model] = {
            'arrival_m': benchlib.position_error_m(
                s['arrival_latitude_deg'], s['arrival_longitude_deg'], s['arrival_altitude_m'],
                o.arrival_latitude_deg, o.arrival_longitude_deg, o.arrival_altitude_m),
            'flight_time_s': s['flight_time_s'] - o.flight_time_s,
            'fuel_kg': s['fuel_burned_kg'] - o.fuel_burned_kg,
            'seed_steps': s['steps'], 'planner_steps': o.step_count}

    interpreted = interpreted_kernels()
    interpreted['both'] = [a + b for a, b in zip(interpreted['flat'],
                                                 interpreted['rotating_sphere'])]
    interpreted_ms = {k: benchlib.scaled(benchlib.stats(v), 1e3) for k, v in interpreted.items()}
    results = {
        'route': 'zagreb_london', 'seed_step_s': seed_method.SEED_STEP_S,
        'seed_ms': seed_ms, 'planner_ms': ours_ms, 'speedup': ratio,
        'planner_integration_only_ms': integration_ms,
        'integration_share_of_plan_pct': integration_ms['median'] / ours_ms['both']['median']
        * 100.0,
        'speedup_integration_only': seed_ms['both']['median'] / integration_ms['median'],
        'planner_30s_step_ms': coarse_ms,
        'speedup_30s_step': seed_ms['both']['median'] / coarse_ms['median'],
        'seed_minus_planner': differences,
        'interpreted_kernels_ms': interpreted_ms,
        'interpreted_speedup': {k: interpreted_ms[k]['median'] / ours_ms[k]['median']
                                for k in interpreted_ms},
    }
    met = benchlib.target_met('3a', min(ratio.values()))
    if profile or not met:
        results['profile_seed'] = benchlib.profile_text(
            lambda: seed_method.seed_flight(both, aircraft, 'rotating_sphere', settings))
        results['profile_planner'] = benchlib.profile_text(
            lambda: plan(both, aircraft, settings), repeats=300)
    return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
