# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 8: cost of a plan with an OpenAP type against the seed's B747, same run.

``plan(request, aircraft, settings)`` on Zagreb-London, both default models, 30 s samples,
each aircraft at its reference mass, in two groups:

- ``same_flight`` (the target): every aircraft at 11000 m, Mach 0.78 (which all of them can
  fly), so that each plan integrates the same number of steps and the ratio is the cost of
  the aircraft model itself (the OpenAP branch evaluates more per step: wave drag,
  Bartel-Young thrust with a calibrated airspeed, the fuel model's exponentials);
- ``typical_cruise``: the B747 at the seed's case (Mach 0.9) and each OpenAP type at its
  typical cruise; slower types fly longer and take more steps.

All cases are interleaved, so that machine noise hits them alike; each OpenAP type's ratio is
its median over the B747's of the same group. Target: at most 1.3 x the B747.
"""

import benchlib

REPEATS = 100
OPENAP_TYPES = ('a320', 'b744', 'a359', 'b77w')
SAME_FLIGHT = {'cruise_altitude_m': 11000.0, 'mach': 0.78}


def run(profile=False):
    """Measure; return the results dict."""
    import dataclasses
    import time

    from cruise_planner import fleet
    from cruise_planner.physics import plan
    settings = benchlib.settings()
    seed = benchlib.zagreb_london_request()
    groups = {'same_flight': {}, 'typical_cruise': {}}
    for code in ('b747',) + OPENAP_TYPES:
        aircraft = fleet.aircraft_named(code)
        own = dataclasses.replace(seed, aircraft=code, mass_kg=aircraft.reference_mass_kg)
        groups['same_flight'][code] = (dataclasses.replace(
            own, **SAME_FLIGHT), aircraft)
        groups['typical_cruise'][code] = (own if code == 'b747' else dataclasses.replace(
            own, cruise_altitude_m=aircraft.typical_cruise_altitude_m,
            mach=aircraft.typical_cruise_mach), aircraft)
    cases = [(group, code, case) for group, members in groups.items()
             for code, case in members.items()]
    for _, _, (request, aircraft) in cases:
        for _ in range(5):
            plan(request, aircraft, settings)
    durations = {(group, code): [] for group, code, _ in cases}
    for _ in range(REPEATS):
        for group, code, (request, aircraft) in cases:
            started = time.perf_counter()
            plan(request, aircraft, settings)
            durations[group, code].append(time.perf_counter() - started)
    results = {'route': 'zagreb_london', 'models': list(seed.earth_models),
               'repeats': REPEATS, 'same_flight': SAME_FLIGHT}
    for group, members in groups.items():
        plan_ms = {code: benchlib.scaled(benchlib.stats(durations[group, code]), 1e3)
                   for code in members}
        results[group] = {
            'plan_ms': plan_ms,
            'ratio_to_b747': {code: plan_ms[code]['median'] / plan_ms['b747']['median']
                              for code in OPENAP_TYPES},
            'steps_per_model': {code: plan(request, aircraft, settings).models[0]
                                .summary.step_count
                                for code, (request, aircraft) in members.items()}}
    ratios = results['same_flight']['ratio_to_b747']
    results['worst_ratio'] = max(ratios.values())
    if profile or not benchlib.target_met('9', results['worst_ratio']):
        request, aircraft = groups['same_flight'][max(ratios, key=ratios.get)]
        results['profile'] = benchlib.profile_text(
            lambda: plan(request, aircraft, settings), repeats=300)
    return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
