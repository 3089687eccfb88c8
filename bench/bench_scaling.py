# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 5: scaling with route length, about 500, 1 400, 5 000, 10 000 and 15 000 km.

Real airport pairs (benchlib.SCALING_ROUTES: FCO-MXP, Zagreb-London of routes.yaml, LHR-LOS,
FRA-SIN, ATH-SYD; all great circles and the flat model's rhumb lines stay below 89.5 deg
latitude), both models, 13000 m, Mach 0.9, the maximum take-off mass 396 893 kg (the only
cruise found at which the B747 carries the fuel for 15 000 km; ``plan`` checks thrust and fuel
and refuses an infeasible flight), default sample interval. Per route: time per plan and per
1 000 km of route, the samples per model and the size of the output, as float64 arrays and as the
serialised cruise_planner_msgs/Trajectory message (rclpy.serialization, CDR). The routes
are interleaved; a least-squares line time = fixed + per_km * length separates the cost that
does not grow with length. The integration alone (``integrate_model`` of both models, the
compiled RK4 kernel and its arrival event) is timed in the same loop, per 1 000 km too.
"""

import benchlib

REPEATS = 40


def run(profile=False):
    """Measure; return the results dict."""
    import time

    from cruise_planner.config import load_planner_defaults
    from cruise_planner.physics import PlannerSettings
    from cruise_planner.conversion import messages as convert
    from cruise_planner.physics import plan
    from cruise_planner.physics import TRAJECTORY_FIELDS
    from cruise_planner.physics.planner import integrate_model
    import numpy as np
    from rclpy.serialization import serialize_message
    aircraft = benchlib.aircraft()
    settings = PlannerSettings.from_parameters(load_planner_defaults())
    routes = benchlib.scaling_routes()
    requests = {name: benchlib.route_request(o, d, mass_kg=aircraft.maximum_takeoff_mass_kg,
                                             route_id=name, **benchlib.SCALING_CRUISE)
                for name, o, d in routes}
    lengths_km = {name: benchlib.great_circle_km(o, d) for name, o, d in routes}
    plans = {}
    for name, request in requests.items():
        for _ in range(3):
            plans[name] = plan(request, aircraft, settings)
    durations = {name: [] for name in requests}
    integration = {name: [] for name in requests}
    for _ in range(REPEATS):
        for name, request in requests.items():
            started = time.perf_counter()
            plan(request, aircraft, settings)
            middle = time.perf_counter()
            for model in request.earth_models:
                integrate_model(request, aircraft, model, settings)
            integration[name].append(time.perf_counter() - middle)
            durations[name].append(middle - started)

    header = convert.make_header(frame_id='route_enu')
    results = {'sample_interval_s': requests[routes[0][0]].sample_interval_s,
               'mass_kg': aircraft.maximum_takeoff_mass_kg, **benchlib.SCALING_CRUISE,
               'repeats': REPEATS, 'routes': {}}
    for name, _, _ in routes:
        route_plan = plans[name]
        message_bytes = [len(serialize_message(convert.trajectory_msg(
            m.trajectory, name, m.earth_model, header))) for m in route_plan.models]
        samples = [len(m.trajectory) for m in route_plan.models]
        per_plan_ms = benchlib.scaled(benchlib.stats(durations[name]), 1e3)
        integration_ms = benchlib.scaled(benchlib.stats(integration[name]), 1e3)
        results['routes'][name] = {
            'length_km': lengths_km[name], 'plan_ms': per_plan_ms,
            'ms_per_1000_km': benchlib.scaled(per_plan_ms, 1000.0 / lengths_km[name]),
            'integration_ms': integration_ms,
            'integration_ms_per_1000_km': benchlib.scaled(integration_ms,
                                                          1000.0 / lengths_km[name]),
            'samples_per_model': samples,
            'array_bytes': sum(n * 8 * len(TRAJECTORY_FIELDS) for n in samples),
            'message_bytes': sum(message_bytes),
            'fuel_burned_kg': [m.summary.fuel_burned_kg for m in route_plan.models],
            'max_thrust_fraction': [m.summary.max_thrust_fraction for m in route_plan.models]}
    per_km = [r['ms_per_1000_km']['median'] for r in results['routes'].values()]
    results['per_1000_km_spread_pct'] = (max(per_km) / min(per_km) - 1.0) * 100.0
    per_km = [r['integration_ms_per_1000_km']['median'] for r in results['routes'].values()]
    results['integration_per_1000_km_spread_pct'] = (max(per_km) / min(per_km) - 1.0) * 100.0
    x = np.array([r['length_km'] for r in results['routes'].values()])
    y = np.array([r['plan_ms']['median'] for r in results['routes'].values()])
    slope, intercept = np.polyfit(x, y, 1)
    results['fit'] = {'fixed_ms': float(intercept), 'ms_per_1000_km': float(slope * 1000.0)}
    met = benchlib.target_met('5', results['per_1000_km_spread_pct'])
    if profile or not met:
        shortest, longest = routes[0][0], routes[-1][0]
        results['profile_shortest'] = benchlib.profile_text(
            lambda: plan(requests[shortest], aircraft, settings), repeats=300)
        results['profile_longest'] = benchlib.profile_text(
            lambda: plan(requests[longest], aircraft, settings), repeats=30)
    return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
