# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Shared helpers of the benchmarks: timing statistics, the requests, routes, JSON output.

Every figure of the benchmarks is the median of repeated runs after a warm-up, given with its
minimum and maximum (:func:`stats`); comparisons are ratios of figures measured in the same
process and run. Each bench script is also a program (``python bench/<name>.py --json F``)
that writes its results as JSON; ``run_all.py`` runs them one after the other.
"""

import argparse
import contextlib
import cProfile
import functools
import io
import json
import math
import pathlib
import pstats
import statistics
import time

from cruise_planner.testing.reference import haversine_m, SPHERE_RADIUS_M

ROOT = pathlib.Path(__file__).resolve().parents[1]
OUT_DIR = ROOT / 'out' / 'bench'

#: Scaling routes (name, (lat, lon) origin, (lat, lon) destination), about 500 ... 15 000 km.
#: Airport reference points, rounded; great-circle lengths on the 6371 km sphere.
SCALING_ROUTES = (
    ('rome_milan', (41.8003, 12.2389), (45.6306, 8.7281)),                 # FCO-MXP 511 km
    ('zagreb_london', None, None),                                         # routes.yaml 1337 km
    ('london_lagos', (51.4700, -0.4543), (6.5774, 3.3212)),               # LHR-LOS 5004 km
    ('frankfurt_singapore', (50.0379, 8.5622), (1.3644, 103.9915)),       # FRA-SIN 10278 km
    ('athens_sydney', (37.9364, 23.9445), (-33.9461, 151.1772)),          # ATH-SYD 15302 km
)
#: Cruise of the scaling routes and of the memory benchmark: the B747 can fly 15 000 km with
#: its fuel (take-off at the maximum mass, 218 t above the empty mass) only high up: at
#: 11000 m, Mach 0.9 ATH-SYD would burn 240 t; at 13000 m, Mach 0.9 it burns 215 t.
SCALING_CRUISE = {'cruise_altitude_m': 13000.0, 'mach': 0.9}


def stats(values):
    """Return {'median', 'min', 'max', 'n'} of a list of numbers."""
    return {'median': statistics.median(values), 'min': min(values), 'max': max(values),
            'n': len(values)}


def scaled(figure, factor):
    """Return a stats dict with median, min and max multiplied by factor (e.g. s -> ms)."""
    return {**figure, 'median': figure['median'] * factor, 'min': figure['min'] * factor,
            'max': figure['max'] * factor}


def time_calls(function, repeats, warmup=3):
    """Call function() warmup times, then repeats times; return the list of durations (s)."""
    for _ in range(warmup):
        function()
    durations = []
    for _ in range(repeats):
        started = time.perf_counter()
        function()
        durations.append(time.perf_counter() - started)
    return durations


@functools.lru_cache(maxsize=None)
def aircraft():
    """Return the B747 of config/aircraft/b747.yaml (read once per process)."""
    from cruise_planner.fleet import load_aircraft
    return load_aircraft('b747')


@functools.lru_cache(maxsize=None)
def settings():
    """Return the planner settings of config/planner.yaml (read once per process)."""
    from cruise_planner.config import load_planner_defaults
    from cruise_planner.physics import PlannerSettings
    return PlannerSettings.from_parameters(load_planner_defaults())


def default_route_deg():
    """Return ((lat, lon), (lat, lon)) of the default route of config/routes.yaml."""
    from cruise_planner.config import load_routes
    routes, default = load_routes()
    return routes[default].origin.position_deg, routes[default].destination.position_deg


def zagreb_london_request(models=('flat', 'rotating_sphere'), **changes):
    """Return the default request: Zagreb-London, 11000 m, Mach 0.9, reference mass, 30 s."""
    from cruise_planner.physics import RouteRequest
    (lat1, lon1), (lat2, lon2) = default_route_deg()
    fields = {'cruise_altitude_m': 11000.0, 'mach': 0.9,
              'mass_kg': aircraft().reference_mass_kg, 'aircraft': 'b747',
              'earth_models': tuple(models), 'sample_interval_s': 30.0, 'integrator': 'rk4',
              'route_id': 'zagreb_london'}
    fields.update(changes)
    return RouteRequest(lat1, lon1, lat2, lon2, **fields)


def route_request(origin, destination, models=('flat', 'rotating_sphere'), **changes):
    """Return a request between two (lat, lon) points, otherwise as the default request."""
    from cruise_planner.physics import RouteRequest
    fields = {'cruise_altitude_m': 11000.0, 'mach': 0.9,
              'mass_kg': aircraft().reference_mass_kg, 'aircraft': 'b747',
              'earth_models': tuple(models), 'sample_interval_s': 30.0, 'integrator': 'rk4'}
    fields.update(changes)
    return RouteRequest(origin[0], origin[1], destination[0], destination[1], **fields)


def scaling_routes():
    """Return SCALING_ROUTES with the default route's coordinates filled in."""
    default = default_route_deg()
    return [(name, origin or default[0], destination or default[1])
            for name, origin, destination in SCALING_ROUTES]


def great_circle_km(origin, destination):
    """Great-circle distance (km) between two (lat, lon) points on the 6371 km sphere."""
    return haversine_m(origin[0], origin[1], destination[0], destination[1]) / 1000.0


def position_error_m(lat1_deg, lon1_deg, alt1_m, lat2_deg, lon2_deg, alt2_m):
    """Straight-line distance (m) between two points given geocentrically over the sphere."""
    def cartesian(lat_deg, lon_deg, alt_m):
        lat, lon, r = math.radians(lat_deg), math.radians(lon_deg), SPHERE_RADIUS_M + alt_m
        return (r * math.cos(lat) * math.cos(lon), r * math.cos(lat) * math.sin(lon),
                r * math.sin(lat))
    a, b = cartesian(lat1_deg, lon1_deg, alt1_m), cartesian(lat2_deg, lon2_deg, alt2_m)
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


def profile_text(function, repeats=1, lines=12):
    """
    Run function() repeats times under cProfile; return where the time goes, as text.

    Two tables: the top functions by cumulative time (the phases) and by own time (the hot
    spots), with the total and the time per call of function.
    """
    import time
    profiler = cProfile.Profile()
    started = time.perf_counter()
    profiler.enable()
    for _ in range(repeats):
        function()
    profiler.disable()
    elapsed = time.perf_counter() - started
    parts = [f'cProfile: {repeats} calls, {elapsed / repeats * 1e3:.2f} ms per call '
             '(profiled, so slower than unprofiled)']
    for sort in ('cumulative', 'tottime'):
        stream = io.StringIO()
        pstats.Stats(profiler, stream=stream).strip_dirs().sort_stats(sort).print_stats(lines)
        text = stream.getvalue()
        start = text.find('   ncalls')
        parts.append(f'-- by {sort} time --\n' + (text[start:] if start >= 0 else text).rstrip())
    return '\n'.join(parts) + '\n'


def parse_args(description):
    """Return the parsed command line of a bench script (--json path, --profile)."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument('--json', type=pathlib.Path, help='write the results here as JSON')
    parser.add_argument('--profile', action='store_true',
                        help='also profile the workload and store the top functions')
    return parser.parse_args()


def run_as_program(run, doc):
    """Run a bench script from its command line: --json PATH gets run(profile)'s results."""
    args = parse_args(doc.splitlines()[1])
    write_results(run(args.profile), args.json)


def write_results(results, path):
    """Write results as JSON to path (when given) and print a one-line note."""
    if path is None:
        print(json.dumps(results, indent=2))
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(results, indent=2) + '\n')


# --- ROS (imported lazily: the in-process benchmarks do not need rclpy) -------------------

@contextlib.contextmanager
def planner_session(log_name, client_name='bench_client', extra_env=None):
    """
    Run ``planner_node`` (config/planner.yaml) and a ready client on a domain of their own.

    Yields (node process, PlanRouteClient, domain id); the node's log is
    out/bench/logs/<log_name>. Everything is stopped and the domain released on leaving.
    """
    from cruise_planner.nodes.planner_client import PlanRouteClient
    from cruise_planner.nodes.domains import claim_domain_id
    from cruise_planner.nodes.environment import ros_environment
    from cruise_planner.nodes.processes import start_planner
    domain_id, lock = claim_domain_id()
    with contextlib.ExitStack() as stack:
        stack.enter_context(lock)
        env = dict(ros_environment(domain_id), **(extra_env or {}))
        node = stack.enter_context(start_planner(env, OUT_DIR / 'logs' / log_name))
        client = stack.enter_context(PlanRouteClient(domain_id, client_name, action=False))
        client.wait_ready(processes=[node])
        yield node, client, domain_id


#: Targets on this machine (key: (description, comparison, limit, unit)).
TARGETS = {
    '1': ('in-process plan, both models, Zagreb-London', '<=', 5.0, 'ms'),
    '2': ('service round trip, both models, Zagreb-London', '<=', 15.0, 'ms'),
    '3a': ('speed-up over the seed method (worst of flat, rotating, both)', '>=', 200.0, 'x'),
    '3b': ('arrival error of the planner vs converged (worst model)', '<=', 1.0, 'm'),
    '5': ('spread of the per-1000-km cost across 500-15 000 km', '<=', 20.0, '%'),
    '6': ('batch throughput, 2 workers, both models', '>=', 500.0, 'plans/s'),
    '7': ('peak RSS of planner_node, 15 000 km at 1 s', '<=', 250.0, 'MB'),
    '8': ('plan time rotating_ellipsoid / rotating_sphere (worst route)', '<=', 1.5, 'x'),
    '9': ('plan with an OpenAP type / the B747, same run (worst type)', '<=', 1.3, 'x'),
    '10a': ('plan through a weather field / same plan in a constant wind', '<=', 2.0, 'x'),
    '10b': ('loads of a 0.25 deg global field in 20 requests', '<=', 1.0, ''),
    '11': ('plan through 10 waypoints / the direct plan of the same length', '<=', 1.5, 'x'),
    '12a': ('batch on Dask, rotating_sphere, 2 workers, planning phase', '>=', 2000.0,
            'plans/s'),
    '12b': ('peak RSS of a 100 000-flight batch, both models, all processes', '<=', 2048.0,
            'MB'),
    '12c': ('batch on Dask, 2 workers / 1 worker', '>=', 1.8, 'x'),
    '13': ('least-time plan of 6,190 km through a 0.25 deg field: search, track and great '
           'circle flown (worst way)', '<=', 100.0, 'ms'),
    '14a': ('navigation database (bluesky-navdata) loaded from its cache file', '<=', 1.0, 's'),
    '14b': ('navigation database built from the X-Plane files', '<=', 10.0, 's'),
    '14c': ('airway search, five European city pairs (worst pair)', '<=', 50.0, 'ms'),
    '14d': ('expansion of a 20-token route string', '<=', 5.0, 'ms'),
    '14e': ('plan by route string / the same route as waypoints', '<=', 1.5, 'x'),
    '22a': ('complete Zagreb-London plan of the A320, fuel plan and alternate / its cruise '
            'plan, same run', '<=', 4.0, 'x'),
    '22b': ('batch chunk: complete flights / cruise flights, plans per second', '>=', 0.5,
            'x'),
    '23': ('a 6,190 km complete flight, levels auto, route objective cost through a jet, '
           'flown (plan as a whole)', '<=', 300.0, 'ms'),
    '26a': ('integration per plan, rk4 / dp54, same run (worst of the seed case and ATH-SYD, '
            'both models)', '>=', 5.0, 'x'),
    '26b': ('one right-hand side (guidance.derivative, compiled loop, rotating sphere)', '<=',
            1000.0, 'ns'),
    '26c': ('batch on Dask, 20,000 unique city pairs (500-12,000 km, 26 types, flat and '
            'sphere models), 2 workers, planning phase', '>=', 5000.0, 'plans/s'),
    '26d': ('Python per flight of a batch chunk (CPU less the compiled kernel), unique pairs',
            '<=', 0.1, 'ms'),
    '26e': ('Python around the kernels of the in-process Zagreb-London plan, both models',
            '<=', 0.4, 'ms'),
    'V': ("viewer_node: what forwarding to a Foxglove client adds to a plan's publication",
          '<=', 1.0, 'ms'),
}


def target_met(key, value):
    """Whether value meets target key of TARGETS."""
    _, comparison, limit, _ = TARGETS[key]
    return value <= limit if comparison == '<=' else value >= limit
