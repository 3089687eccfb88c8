# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 26a/26b: the integration per plan (rk4 vs dp54) and the right-hand side's cost.

26a: the seed's case (Zagreb-London, flat and rotating sphere, 30 s samples) and the longest
scaling route (ATH-SYD, 15 300 km, benchlib.SCALING_CRUISE at the maximum mass): per model,
the integrator alone (``integrate.INTEGRATORS``, on arrays packed beforehand) with ``rk4`` at
the planner's default step (rk4_max_step_s of config/planner.yaml) and with ``dp54``
(physics.embedded_rk, its default tolerance), interleaved in one loop; the integration time
and the right-hand-side evaluations (rk4: four per step, its located steps included; dp54:
counted by the kernel, rejected steps included), and their ratios. 26b: nanoseconds per call
of ``guidance.evaluate`` (the right-hand side and the published aux outputs) and of
``guidance.derivative`` (the right-hand side alone, what both integrators now call) at the
seed's cruise state, each in a compiled loop of 20 000 calls.
"""

import benchlib

REPEATS = 30
LOOP_CALLS = 20000


def _loop_kernels():
    from cruise_planner.physics import layout as L
    from cruise_planner.physics.guidance import derivative
    from cruise_planner.physics.guidance import evaluate
    from numba import njit
    import numpy as np

    @njit(cache=False)
    def evaluate_loop(y, p, tables, calls):
        dydt = np.empty(L.STATE_SIZE)
        aux = np.empty(L.AUX_SIZE)
        total = 0.0
        for i in range(calls):
            y[L.SPEED] += 1e-12            # a new state each call: nothing is hoisted
            evaluate(y, p, tables, dydt, aux)
            total += dydt[L.MASS] + aux[L.AUX_ALPHA]
        return total

    @njit(cache=False)
    def derivative_loop(y, p, tables, calls):
        dydt = np.empty(L.STATE_SIZE)
        total = 0.0
        for i in range(calls):
            y[L.SPEED] += 1e-12
            derivative(y, p, tables, dydt)
            total += dydt[L.MASS]
        return total
    return evaluate_loop, derivative_loop


def _integration(request, aircraft, settings, integrator, model):
    """Return (seconds, right-hand-side evaluations) of one model's integration alone."""
    import dataclasses
    import time

    from cruise_planner.physics import embedded_rk
    from cruise_planner.physics.integrate import INTEGRATORS
    from cruise_planner.physics.packing import initial_state
    from cruise_planner.physics.packing import kernel_parameters
    from cruise_planner.physics.planner import time_limit_s
    flown = dataclasses.replace(request, integrator=integrator)
    params, tables = kernel_parameters(flown, aircraft, model, settings)
    y0 = initial_state(flown, params, tables)
    limit_s = time_limit_s(flown, params)
    started = time.perf_counter()
    steps = INTEGRATORS[integrator](y0, params, tables, flown.sample_interval_s, limit_s,
                                    settings, None)[2]
    seconds = time.perf_counter() - started
    if integrator == 'rk4':
        return seconds, 4 * steps
    statistics: dict = {}
    embedded_rk.integrate_embedded(y0, params, tables, flown.sample_interval_s,
                                   settings.max_samples, tolerance=settings.embedded_tolerance,
                                   statistics=statistics)
    return seconds, statistics['evaluations']


def run(profile=False):
    """Measure; return the results dict."""
    import time

    from cruise_planner.physics import layout as L
    from cruise_planner.physics.packing import initial_state
    from cruise_planner.physics.packing import kernel_parameters
    aircraft = benchlib.aircraft()
    settings = benchlib.settings()
    seed = benchlib.zagreb_london_request()
    name, origin, destination = benchlib.scaling_routes()[-1]
    longest = benchlib.route_request(origin, destination,
                                     mass_kg=aircraft.maximum_takeoff_mass_kg, route_id=name,
                                     **benchlib.SCALING_CRUISE)
    cases = {f'zagreb_london {model}': (seed, model) for model in seed.earth_models}
    cases.update({f'{name} {model}': (longest, model) for model in longest.earth_models})
    integrators = ('rk4', 'dp54')
    for request, model in cases.values():
        for integrator in integrators:
            _integration(request, aircraft, settings, integrator, model)
    seconds = {case: {i: [] for i in integrators} for case in cases}
    evaluations = {case: {} for case in cases}
    for _ in range(REPEATS):
        for case, (request, model) in cases.items():
            for integrator in integrators:
                spent, count = _integration(request, aircraft, settings, integrator, model)
                seconds[case][integrator].append(spent)
                evaluations[case][integrator] = count
    results = {'rk4_max_step_s': settings.rk4_max_step_s,
               'dp54_tolerance': settings.embedded_tolerance, 'repeats': REPEATS, 'cases': {}}
    for case in cases:
        ms = {i: benchlib.scaled(benchlib.stats(seconds[case][i]), 1e3) for i in integrators}
        results['cases'][case] = {
            'integration_ms': ms, 'evaluations': evaluations[case],
            'time_ratio': ms['rk4']['median'] / ms['dp54']['median'],
            'evaluation_ratio': evaluations[case]['rk4'] / evaluations[case]['dp54']}
    results['least_time_ratio'] = min(c['time_ratio'] for c in results['cases'].values())
    results['least_evaluation_ratio'] = min(c['evaluation_ratio']
                                            for c in results['cases'].values())

    evaluate_loop, derivative_loop = _loop_kernels()
    params, tables = kernel_parameters(seed, aircraft, 'rotating_sphere', settings)
    y = initial_state(seed, params, tables)
    per_call = {'evaluate': [], 'derivative': []}
    for loop in (evaluate_loop, derivative_loop):
        loop(y.copy(), params, tables, 10)
    for _ in range(REPEATS):
        for key, loop in (('evaluate', evaluate_loop), ('derivative', derivative_loop)):
            state = y.copy()
            started = time.perf_counter()
            loop(state, params, tables, LOOP_CALLS)
            per_call[key].append((time.perf_counter() - started) / LOOP_CALLS)
    results['rhs_ns'] = {key: benchlib.scaled(benchlib.stats(values), 1e9)
                         for key, values in per_call.items()}
    results['rhs_state_size'] = L.STATE_SIZE
    results['evaluate_over_derivative'] = (results['rhs_ns']['evaluate']['median']
                                           / results['rhs_ns']['derivative']['median'])
    return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
