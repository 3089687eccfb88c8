# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 1: in-process plan time, Zagreb-London, each Earth model alone and both.

``plan(request, aircraft, settings)`` as a library caller sees it (validation, integration,
time series, summaries, comparison), at the default sample interval (30 s) and RK4 step
(15 s). The three cases are interleaved, so that machine noise hits them alike.
"""

import benchlib

REPEATS = 100
CASES = (('flat', ('flat',)), ('rotating_sphere', ('rotating_sphere',)),
         ('both', ('flat', 'rotating_sphere')))


def run(profile=False):
    """Measure; return the results dict."""
    import time

    from cruise_planner.config import load_planner_defaults
    from cruise_planner.physics import PlannerSettings
    from cruise_planner.physics import plan
    aircraft = benchlib.aircraft()
    settings = PlannerSettings.from_parameters(load_planner_defaults())
    requests = {name: benchlib.zagreb_london_request(models) for name, models in CASES}
    for request in requests.values():
        for _ in range(5):
            plan(request, aircraft, settings)
    durations = {name: [] for name in requests}
    for _ in range(REPEATS):
        for name, request in requests.items():
            started = time.perf_counter()
            plan(request, aircraft, settings)
            durations[name].append(time.perf_counter() - started)
    both = plan(requests['both'], aircraft, settings)
    results = {
        'route': 'zagreb_london', 'sample_interval_s': requests['both'].sample_interval_s,
        'rk4_max_step_s': settings.rk4_max_step_s, 'repeats': REPEATS,
        'plan_ms': {name: benchlib.scaled(benchlib.stats(d), 1e3)
                    for name, d in durations.items()},
        'samples_per_model': len(both.models[0].trajectory),
        'rk4_steps_per_model': {m.earth_model: m.summary.step_count for m in both.models},
    }
    met = benchlib.target_met('1', results['plan_ms']['both']['median'])
    if profile or not met:
        results['profile'] = benchlib.profile_text(
            lambda: plan(requests['both'], aircraft, settings), repeats=300)
    return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
