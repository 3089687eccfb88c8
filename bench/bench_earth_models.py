# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 8: what the WGS-84 model costs: rotating_ellipsoid / rotating_sphere per plan.

Each model planned alone (``plan``: validation, the geodesic table, integration, time series,
summary) on Zagreb-London (the default request) and on Frankfurt-Singapore (10 278 km, the
scaling benchmark's cruise), the four cases interleaved in the same run so that machine noise
hits them alike; the figure is the ratio of the medians per route. Also, untimed, the
replays: each simpler model's plan flown in the rotating-ellipsoid world (miss and largest
deviation from the geodesic), and the time of a four-model plan with its three replays.
"""

import benchlib

REPEATS = 100
LONG_ROUTE = ('frankfurt_singapore', (50.0379, 8.5622), (1.3644, 103.9915))
MODELS = ('rotating_sphere', 'rotating_ellipsoid')
ALL_MODELS = ('flat', 'sphere', 'rotating_sphere', 'rotating_ellipsoid')


def _requests(models):
    aircraft = benchlib.aircraft()
    name, origin, destination = LONG_ROUTE
    return {'zagreb_london': benchlib.zagreb_london_request(models),
            name: benchlib.route_request(origin, destination, models,
                                         mass_kg=aircraft.maximum_takeoff_mass_kg,
                                         route_id=name, **benchlib.SCALING_CRUISE)}


def run(profile=False):
    """Measure; return the results dict."""
    import dataclasses
    import time

    from cruise_planner.physics import plan
    aircraft, settings = benchlib.aircraft(), benchlib.settings()
    cases = {(route, model): dataclasses.replace(request, earth_models=(model,))
             for route, request in _requests(MODELS).items() for model in MODELS}
    for request in cases.values():
        for _ in range(5):
            plan(request, aircraft, settings)
    durations = {case: [] for case in cases}
    for _ in range(REPEATS):
        for case, request in cases.items():
            started = time.perf_counter()
            plan(request, aircraft, settings)
            durations[case].append(time.perf_counter() - started)
    routes = {}
    for route, request in _requests(ALL_MODELS).items():
        plan(request, aircraft, settings)
        four = benchlib.stats(benchlib.time_calls(lambda: plan(request, aircraft, settings), 10))
        route_plan = plan(request, aircraft, settings)
        stats = {model: benchlib.scaled(benchlib.stats(durations[(route, model)]), 1e3)
                 for model in MODELS}
        routes[route] = {
            'plan_ms': stats,
            'ratio': stats['rotating_ellipsoid']['median'] / stats['rotating_sphere']['median'],
            'four_models_with_replays_ms': benchlib.scaled(four, 1e3),
            'replays': {r.model: {'miss_m': r.miss_m, 'max_deviation_m': r.max_deviation_m,
                                  'end_cross_track_m': r.end_cross_track_m,
                                  'end_along_track_to_go_m': r.end_along_track_to_go_m}
                        for r in route_plan.replays},
            'ellipsoid_minus_rotating_sphere': {
                'flight_time_s': (route_plan.model('rotating_ellipsoid').summary.flight_time_s
                                  - route_plan.model('rotating_sphere').summary.flight_time_s),
                'fuel_kg': (route_plan.model('rotating_ellipsoid').summary.fuel_burned_kg
                            - route_plan.model('rotating_sphere').summary.fuel_burned_kg)},
        }
    results = {'repeats': REPEATS, 'routes': routes,
               'worst_ratio': max(route['ratio'] for route in routes.values())}
    if profile or not benchlib.target_met('8', results['worst_ratio']):
        request = cases[('zagreb_london', 'rotating_ellipsoid')]
        results['profile'] = benchlib.profile_text(lambda: plan(request, aircraft, settings),
                                                   repeats=300)
    return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
