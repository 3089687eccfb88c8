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
import cProfile
import functools
import io
import json
import math
import os
import pathlib
import pstats
import statistics
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
OUT_DIR = ROOT / 'out' / 'bench'
VENV_BIN = pathlib.Path(sys.executable).parent
EARTH_RADIUS_M = 6371000.0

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
    from cruise_planner.config import load_aircraft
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
    p1, p2 = math.radians(origin[0]), math.radians(destination[0])
    dl = math.radians(destination[1] - origin[1])
    h = (math.sin((p2 - p1) / 2) ** 2
         + math.cos(p1) * math.cos(p2) * math.sin(dl / 2) ** 2)
    return 2 * EARTH_RADIUS_M * math.asin(math.sqrt(min(1.0, h))) / 1000.0


def position_error_m(lat1_deg, lon1_deg, alt1_m, lat2_deg, lon2_deg, alt2_m):
    """Straight-line distance (m) between two points given geocentrically over the sphere."""
    def cartesian(lat_deg, lon_deg, alt_m):
        lat, lon, r = math.radians(lat_deg), math.radians(lon_deg), EARTH_RADIUS_M + alt_m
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


def write_results(results, path):
    """Write results as JSON to path (when given) and print a one-line note."""
    if path is None:
        print(json.dumps(results, indent=2))
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(results, indent=2) + '\n')


# --- ROS helpers (imported lazily: the in-process benchmarks do not need rclpy) ------------

def claim_domain_id():
    """Lock a free ROS_DOMAIN_ID (the node tests' lock folder); return (id, lock file)."""
    from cruise_planner.nodes.domain_ids import claim_domain_id as claim
    return claim()


def ros_environment(domain_id):
    """Return os.environ with the domain id and localhost discovery (for the node too)."""
    env = dict(os.environ)
    venv = str(VENV_BIN.parent)
    env['ROS_DOMAIN_ID'] = str(domain_id)
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    env.setdefault('RMW_IMPLEMENTATION', 'rmw_fastrtps_cpp')
    if venv not in env.get('AMENT_PREFIX_PATH', '').split(':'):
        env['AMENT_PREFIX_PATH'] = ':'.join(p for p in (venv, env.get('AMENT_PREFIX_PATH'))
                                            if p)
    return env


class PlannerNodeProcess:
    """``planner_node`` started by its console script with config/planner.yaml."""

    def __init__(self, env, log_path):
        """Start the node; its output goes to log_path."""
        import subprocess
        self.log_path = pathlib.Path(log_path)
        self.log_path.parent.mkdir(parents=True, exist_ok=True)
        self._log = self.log_path.open('wb')
        command = [str(VENV_BIN / 'planner_node'), '--ros-args', '--params-file',
                   str(ROOT / 'config' / 'planner.yaml')]
        self.process = subprocess.Popen(command, stdout=self._log, stderr=subprocess.STDOUT,
                                        stdin=subprocess.DEVNULL, cwd=ROOT, env=env,
                                        start_new_session=True)
        self.pid = self.process.pid

    def alive(self):
        """Whether the node process still runs."""
        return self.process.poll() is None

    def stop(self):
        """SIGINT the node, wait up to 10 s, kill it if needed; return the exit code."""
        import signal
        import subprocess
        if self._log.closed:
            return self.process.returncode
        if self.alive():
            self.process.send_signal(signal.SIGINT)
            try:
                self.process.wait(timeout=10.0)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait(timeout=5.0)
        self._log.close()
        return self.process.returncode

    def output(self):
        """Return the node's output so far."""
        if not self._log.closed:
            self._log.flush()
        return self.log_path.read_text(errors='replace')


class ServiceClient:
    """
    A client node in this process, spun by an executor in a background thread.

    The caller waits on a threading.Event set by the future's done callback: no polling
    interval is added to a round trip, and the waiting thread takes no CPU from the node.
    """

    def __init__(self, domain_id, name='bench_client'):
        """Initialise rclpy on the domain, create the PlanRoute client, start spinning."""
        import threading

        from cruise_planner import interface
        from cruise_planner_msgs.srv import PlanRoute
        import rclpy
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.signals import SignalHandlerOptions
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id,
                   signal_handler_options=SignalHandlerOptions.NO)
        self.node = rclpy.create_node(name, context=self.context)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)
        self.client = self.node.create_client(PlanRoute, interface.PLAN_ROUTE_SERVICE_NAME)
        self.request_type = PlanRoute.Request
        self.response_type = PlanRoute.Response
        self._thread = threading.Thread(target=self.executor.spin, daemon=True)
        self._thread.start()

    def wait_ready(self, node_process, timeout_s=60.0):
        """Wait until the planner's service is available (fail if the node exited)."""
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if not node_process.alive():
                raise RuntimeError(f'planner_node exited:\n{node_process.output()}')
            if self.client.service_is_ready():
                from cruise_planner.nodes.service_handshake import handshake
                handshake(self.client, self._wait_for_future, timeout_s=timeout_s)
                return
            time.sleep(0.05)
        raise RuntimeError(f'planner service not available in {timeout_s} s:\n'
                           f'{node_process.output()}')

    @staticmethod
    def _wait_for_future(future, timeout_s):
        """Return whether a future (spun by the executor thread) is done within timeout_s."""
        import threading
        done = threading.Event()
        future.add_done_callback(lambda _: done.set())
        return done.wait(timeout_s) or future.done()

    def call(self, request, timeout_s=120.0):
        """Call the service and wait for the answer; return the response."""
        future = self.client.call_async(request)
        if not self._wait_for_future(future, timeout_s):
            raise RuntimeError('no answer from the planner in time')
        return future.result()

    def close(self):
        """Stop spinning, destroy the node and shut the context down."""
        self.executor.shutdown(timeout_sec=2.0)
        self._thread.join(timeout=5.0)
        self.node.destroy_node()
        self.context.try_shutdown()


#: Targets on this machine (key: (description, comparison, limit, unit)).
TARGETS = {
    '1': ('in-process plan, both models, Zagreb-London', '<=', 5.0, 'ms'),
    '2': ('service round trip, both models, Zagreb-London', '<=', 15.0, 'ms'),
    '3a': ('speed-up over the seed method (worst of flat, rotating, both)', '>=', 200.0, 'x'),
    '3b': ('arrival error of the planner vs converged (worst model)', '<=', 1.0, 'm'),
    '5': ('spread of the per-1000-km cost across 500-15 000 km', '<=', 20.0, '%'),
    '6': ('batch throughput, 2 workers, both models', '>=', 500.0, 'plans/s'),
    '7': ('peak RSS of planner_node, 15 000 km at 1 s', '<=', 250.0, 'MB'),
    '12a': ('plan through a weather field / same plan in a constant wind', '<=', 2.0, 'x'),
    '12b': ('loads of a 0.25 deg global field in 20 requests', '<=', 1.0, ''),
}


def target_met(key, value):
    """Whether value meets target key of TARGETS."""
    _, comparison, limit, _ = TARGETS[key]
    return value <= limit if comparison == '<=' else value >= limit
