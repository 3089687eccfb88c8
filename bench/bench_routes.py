# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 11: a route through 10 waypoints against the direct plan of the same length.

``plan(request, aircraft, settings)`` with both default models (flat, rotating_sphere), the
B747 at 11000 m, Mach 0.85, 30 s samples: a route from Zagreb west across Europe through 10
waypoints that zigzag 80 km either side of the mean track (course changes of 12-18 deg, each a
fly-by turn, and a step climb to 12000 m at the fifth), against a direct route from the same
origin whose great circle is as long as the route's legs together. Both are interleaved, so
that machine noise hits them alike; the ratio is the medians'. What the route adds: the leg
table, the turns' events, the nav log's re-flown intervals at each waypoint and the route's
validation. Target: at most 1.5 x the direct plan.
"""

import benchlib

REPEATS = 100
WAYPOINTS = 10
LEG_M = 300000.0
ZIGZAG_M = 80000.0


def route_requests():
    """Return (route request, direct request, route length m) of the benchmark."""
    import dataclasses
    import math

    from cruise_planner.physics.request import Waypoint
    from geographiclib.geodesic import Geodesic
    sphere = Geodesic(benchlib.SPHERE_RADIUS_M, 0.0)
    (lat0, lon0), _ = benchlib.default_route_deg()
    points = [(lat0, lon0)]
    line = sphere.Line(lat0, lon0, 285.0)
    for k in range(1, WAYPOINTS + 2):
        along = line.Position(k * LEG_M)
        side = 0.0 if k == WAYPOINTS + 1 else ZIGZAG_M * (1 if k % 2 else -1)
        point = sphere.Direct(along['lat2'], along['lon2'], along['azi2'] + 90.0, side)
        points.append((point['lat2'], point['lon2']))
    length_m = sum(sphere.Inverse(*a, *b)['s12'] for a, b in zip(points[:-1], points[1:]))
    waypoints = tuple(Waypoint(f'WP{k:02d}', lat, lon, 12000.0 if k == 5 else None)
                      for k, (lat, lon) in enumerate(points[1:-1], start=1))
    base = benchlib.route_request(points[0], points[-1], mach=0.85, route_id='zigzag')
    route = dataclasses.replace(base, waypoints=waypoints)
    end = sphere.Direct(lat0, lon0, 285.0, length_m)
    direct = dataclasses.replace(base, destination_latitude_deg=end['lat2'],
                                 destination_longitude_deg=end['lon2'], route_id='direct')
    assert math.isclose(sphere.Inverse(lat0, lon0, end['lat2'], end['lon2'])['s12'], length_m)
    return route, direct, length_m


def run(profile=False):
    """Measure; return the results dict."""
    import time

    from cruise_planner.physics import plan
    settings = benchlib.settings()
    aircraft = benchlib.aircraft()
    route, direct, length_m = route_requests()
    cases = {'route': route, 'direct': direct}
    for request in cases.values():
        for _ in range(5):
            plan(request, aircraft, settings)
    durations = {name: [] for name in cases}
    for _ in range(REPEATS):
        for name, request in cases.items():
            started = time.perf_counter()
            plan(request, aircraft, settings)
            durations[name].append(time.perf_counter() - started)
    plan_ms = {name: benchlib.scaled(benchlib.stats(values), 1e3)
               for name, values in durations.items()}
    flown = {name: plan(request, aircraft, settings) for name, request in cases.items()}
    results = {
        'waypoints': WAYPOINTS, 'route_length_km': length_m / 1000.0,
        'models': list(route.earth_models), 'repeats': REPEATS, 'plan_ms': plan_ms,
        'ratio': plan_ms['route']['median'] / plan_ms['direct']['median'],
        # The least disturbed runs of each, for a loaded machine (not the target).
        'ratio_of_minimums': plan_ms['route']['min'] / plan_ms['direct']['min'],
        'steps_per_model': {name: p.models[0].summary.step_count for name, p in flown.items()},
        'flight_time_s': {name: p.models[-1].summary.flight_time_s
                          for name, p in flown.items()}}
    if profile or not benchlib.target_met('11', results['ratio']):
        results['profile'] = benchlib.profile_text(
            lambda: plan(route, aircraft, settings), repeats=100)
    return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
