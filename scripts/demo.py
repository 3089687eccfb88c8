# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The demo (``make demo``): Zagreb-London planned through the ROS nodes, recorded and drawn.

Steps, each printed as one line with the elapsed time:

1. start ``planner_node`` and ``logger_node`` as separate processes with
   ``config/planner.yaml``, on their own ROS_DOMAIN_ID with localhost-only discovery; the
   logger records into ``OUT/bag`` (node logs in ``OUT/logs``);
2. wait for the service ``/cruise_planner/plan_route`` and for the logger's subscription;
3. call the service for the default route (every request field zero/empty: the node's
   defaults, i.e. Zagreb-London, B747, 11000 m, Mach 0.9, flat and rotating_sphere), route id
   ``zagreb_london``; then again with a constant wind, route id ``zagreb_london_wind``;
4. wait until the logger has recorded both plans (a CSV per trajectory in ``OUT/bag/csv``);
5. stop both nodes with SIGINT and check their exit codes (they are always stopped, also
   when a step fails);
6. read the bag back and check it holds exactly the trajectories of the responses;
7. write ``OUT/figures/*.png`` (from the responses, with :mod:`cruise_planner.plots`),
   ``OUT/responses.json`` (the raw responses), ``OUT/summary.json`` and ``OUT/summary.md``,
   and print the summary table and the differences between the models.

The wind case: a constant westerly of 40 m/s (air moving toward the east, wind_mps.x = +40),
a typical jet-stream wind at 11 km over Europe in winter. Zagreb-London flies west-north-west,
so it is mostly a headwind (about 33 m/s) with a crosswind from the south-west (about 22 m/s):
longer flight, more fuel, and a heading that differs from the course.

Exit code 0 when every step worked; 1 with a one-line message naming the failed step.
"""

import argparse
import array
import json
import math
import os
from pathlib import Path
import shutil
import signal
import subprocess
import sys
import time
import traceback

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from cruise_planner import interface  # noqa: E402 (after the sys.path line above)

SERVICE = interface.PLAN_ROUTE_SERVICE_NAME
TRAJECTORY_TOPIC = interface.TRAJECTORY_TOPIC_NAME
PLANNER_NODE = interface.PLANNER_NODE
LOGGER_NODE = interface.LOGGER_NODE
#: The wind case: westerly jet stream, 40 m/s toward the east (see the module docstring).
WIND_EAST_MPS = 40.0
WIND_NORTH_MPS = 0.0
CASES = (('zagreb_london', ''), ('zagreb_london_wind', 'wind_'))
STARTUP_TIMEOUT_S = 90.0  # a fresh clone compiles the numba kernels first (~12 s here)
CALL_TIMEOUT_S = 120.0
RECORD_TIMEOUT_S = 30.0
STOP_TIMEOUT_S = 20.0
STARTING_STOP_TIMEOUT_S = 3.0
#: Summary fields shown in the table: (key, header, unit conversion, format).
TABLE_COLUMNS = (
    ('flight_time_s', 'flight time [s]', 1.0, '{:.1f}'),
    ('fuel_burned_kg', 'fuel [kg]', 1.0, '{:.1f}'),
    ('ground_distance_m', 'ground distance [km]', 1e-3, '{:.3f}'),
    ('great_circle_distance_m', 'great circle [km]', 1e-3, '{:.3f}'),
    ('arrival_miss_m', 'arrival miss [m]', 1.0, '{:.3f}'),
    ('max_abs_cross_track_m', 'max cross-track [m]', 1.0, '{:.3f}'),
    ('mean_bank_angle_rad', 'mean bank [deg]', 180.0 / math.pi, '{:+.4f}'),
)
COMPARISON_COLUMNS = (
    ('flight_time_difference_s', 'flight time [s]', 1.0, '{:+.2f}'),
    ('fuel_difference_kg', 'fuel [kg]', 1.0, '{:+.2f}'),
    ('arrival_separation_m', 'arrival separation [m]', 1.0, '{:.1f}'),
    ('max_track_separation_m', 'max track separation [m]', 1.0, '{:.1f}'),
    ('max_bank_difference_rad', 'max bank difference [deg]', 180.0 / math.pi, '{:+.4f}'),
)


def say(*args, **kwargs):
    """Print, flushed; a closed stdout (e.g. piped into head) must not stop the clean-up."""
    try:
        print(*args, **kwargs, flush=True)
    except (BrokenPipeError, ValueError):
        try:
            sys.stdout = open(os.devnull, 'w', encoding='utf-8')
        except OSError:
            pass


class DemoError(RuntimeError):
    """A step of the demo failed; the message says which and why."""


class Progress:
    """One line per stage: ``[ elapsed ] what ... ok (duration)``."""

    def __init__(self):
        """Start the clock."""
        self.start = time.monotonic()

    def elapsed(self):
        """Seconds since the demo started."""
        return time.monotonic() - self.start

    def stage(self, text):
        """Context manager printing text when a stage starts and ok/FAILED when it ends."""
        return _Stage(self, text)


class _Stage:
    def __init__(self, progress, text):
        self.progress, self.text = progress, text

    def __enter__(self):
        self.begin = time.monotonic()
        say(f'[{self.progress.elapsed():6.1f} s] {self.text} ...', end='')
        self.note = ''
        return self

    def tick(self, every_s=2.0):
        """Print a dot if every_s has passed since the last one (shows a long wait moving)."""
        now = time.monotonic()
        if now - getattr(self, '_last_tick', self.begin) >= every_s:
            self._last_tick = now
            say('.', end='')

    def __exit__(self, kind, value, traceback):
        duration = time.monotonic() - self.begin
        if kind is None:
            say(f' ok ({duration:.2f} s){self.note}')
        else:
            say(f' FAILED ({duration:.2f} s)')
        return False


# --- processes ------------------------------------------------------------------------------

def _executable(name):
    """Path of a console script: next to this Python (the venv) or on PATH."""
    candidate = Path(sys.executable).parent / name
    if candidate.exists():
        return str(candidate)
    found = shutil.which(name)
    if not found:
        raise DemoError(f'cannot find the {name} executable (run make setup)')
    return found


def _terminate_with_parent():
    """In the child before exec (Linux): SIGTERM it when the demo dies, even by SIGKILL."""
    try:
        import ctypes
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


class NodeProcess:
    """One ROS node run as a child process, its output in a log file."""

    def __init__(self, name, command, env, log_path):
        """Start the process (in its own session, so a terminal's Ctrl-C reaches only us)."""
        self.name, self.log_path = name, log_path
        self._log = open(log_path, 'w', encoding='utf-8')
        self.process = subprocess.Popen(command, env=env, stdout=self._log,
                                        stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                        start_new_session=True, cwd=str(ROOT),
                                        preexec_fn=_terminate_with_parent)

    def check_running(self):
        """Raise DemoError (with the end of the log) if the process has exited."""
        code = self.process.poll()
        if code is not None:
            raise DemoError(f'{self.name} exited early with code {code}:\n{self.log_tail()}')

    def log_tail(self, lines=15):
        """Return the last lines of the process's log."""
        self._log.flush()
        try:
            text = Path(self.log_path).read_text(encoding='utf-8', errors='replace')
        except OSError:
            return ''
        return '\n'.join('    ' + line for line in text.splitlines()[-lines:])

    def stop(self, timeout_s=STOP_TIMEOUT_S):
        """SIGINT, wait; SIGTERM, then SIGKILL if it hangs. Return (exit code, how stopped)."""
        how = 'SIGINT'
        if self.process.poll() is None:
            self.process.send_signal(signal.SIGINT)
            try:
                self.process.wait(timeout_s)
            except subprocess.TimeoutExpired:
                how = 'SIGTERM after SIGINT timed out'
                self.process.terminate()
                try:
                    self.process.wait(5.0)
                except subprocess.TimeoutExpired:
                    how = 'SIGKILL after SIGINT and SIGTERM timed out'
                    self.process.kill()
                    self.process.wait()
        else:
            how = 'had already exited'
        self._log.close()
        return self.process.returncode, how


def node_environment(domain_id, log_dir):
    """Environment of the node processes: own domain, localhost discovery, logs in log_dir."""
    env = dict(os.environ)
    env['ROS_DOMAIN_ID'] = str(domain_id)
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    env.setdefault('RMW_IMPLEMENTATION', 'rmw_fastrtps_cpp')
    env['ROS_LOG_DIR'] = str(log_dir)
    env['PYTHONUNBUFFERED'] = '1'
    prefix = str(Path(sys.executable).parent.parent)
    paths = env.get('AMENT_PREFIX_PATH', '')
    if prefix not in paths.split(os.pathsep):
        env['AMENT_PREFIX_PATH'] = prefix + (os.pathsep + paths if paths else '')
    return env


def start_nodes(processes, params_file, bag_dir, env, log_dir):
    """Start planner_node and logger_node, appending each to processes as it starts."""
    commands = (
        ('planner_node', ['--ros-args', '--params-file', str(params_file)]),
        ('logger_node', ['--ros-args', '--params-file', str(params_file),
                         '-p', f'output_dir:={bag_dir}']))
    for name, arguments in commands:
        processes.append(NodeProcess(name, [_executable(name)] + arguments, env,
                                     log_dir / f'{name}.log'))


# --- ROS client -----------------------------------------------------------------------------

class DemoClient:
    """The demo's own rclpy node on the demo's domain: waits for the nodes, calls the service."""

    def __init__(self, domain_id):
        """Initialise rclpy in a private context on domain_id and create the client."""
        import rclpy
        from rclpy.signals import SignalHandlerOptions
        from cruise_planner_msgs.srv import PlanRoute
        self.rclpy, self.PlanRoute = rclpy, PlanRoute
        self.context = rclpy.Context()
        rclpy.init(context=self.context, domain_id=domain_id,
                   signal_handler_options=SignalHandlerOptions.NO)
        self.node = rclpy.create_node('cruise_demo', context=self.context)
        self.client = self.node.create_client(PlanRoute, SERVICE)
        from rclpy.executors import SingleThreadedExecutor
        self.executor = SingleThreadedExecutor(context=self.context)
        self.executor.add_node(self.node)

    def wait_ready(self, processes, timeout_s=STARTUP_TIMEOUT_S, tick=lambda: None):
        """Wait for the service and the logger's subscription; check the nodes are alone."""
        deadline = time.monotonic() + timeout_s
        while True:
            for process in processes:
                process.check_running()
            service_ok = self.client.service_is_ready()
            subscribers = {info.node_name for info in
                           self.node.get_subscriptions_info_by_topic(TRAJECTORY_TOPIC)}
            if service_ok and LOGGER_NODE in subscribers:
                break
            if time.monotonic() > deadline:
                missing = [what for what, ok in ((f'service {SERVICE}', service_ok), (
                    f'{LOGGER_NODE} subscribed to {TRAJECTORY_TOPIC}',
                    LOGGER_NODE in subscribers)) if not ok]
                raise DemoError(f'not ready after {timeout_s:.0f} s: {", ".join(missing)}')
            self.executor.spin_once(timeout_sec=0.1)
            tick()
        # The first response can be lost while DDS still matches the response path.
        from cruise_planner.nodes.service_handshake import handshake
        handshake(self.client, lambda future, timeout_s: self.executor.spin_until_future_complete(
            future, timeout_sec=timeout_s) or future.done(), timeout_s=timeout_s)
        names = [name for name, _ in self.node.get_node_names_and_namespaces()]
        for expected in (PLANNER_NODE, LOGGER_NODE):
            if names.count(expected) > 1:
                raise DemoError(f'{names.count(expected)} nodes named {expected} on this '
                                'ROS_DOMAIN_ID (another demo or test?): pass --domain-id')

    def plan(self, route_id, wind_east_mps=0.0, wind_north_mps=0.0, sample_interval_s=0.0,
             timeout_s=CALL_TIMEOUT_S):
        """Call the service with every other field zero/empty (the node's defaults)."""
        request = self.PlanRoute.Request()
        request.route_id = route_id
        request.wind_mps.x = float(wind_east_mps)
        request.wind_mps.y = float(wind_north_mps)
        request.sample_interval_s = float(sample_interval_s)
        future = self.client.call_async(request)
        self.executor.spin_until_future_complete(future, timeout_sec=timeout_s)
        if not future.done():
            self.client.remove_pending_request(future)
            raise DemoError(f'{SERVICE} gave no answer within {timeout_s:.0f} s')
        response = future.result()
        if response is None:
            raise DemoError(f'{SERVICE} call failed: {future.exception()}')
        if not response.success:
            raise DemoError(f'{SERVICE} refused {route_id}: error_code '
                            f'{response.error_code}: {response.message}')
        return response

    def close(self):
        """Destroy the node and shut the private context down."""
        try:
            self.executor.shutdown()
            self.node.destroy_node()
        finally:
            if self.context.ok():
                self.rclpy.shutdown(context=self.context)


# --- messages as plain data -----------------------------------------------------------------

def message_to_dict(message):
    """Convert a ROS message to JSON-ready dicts, lists and numbers (arrays as lists)."""
    if hasattr(message, 'get_fields_and_field_types'):
        return {name: message_to_dict(getattr(message, name))
                for name in message.get_fields_and_field_types()}
    if isinstance(message, array.array):
        return message.tolist()
    if isinstance(message, (list, tuple)):
        return [message_to_dict(item) for item in message]
    if hasattr(message, 'tolist'):  # numpy arrays and scalars
        return message.tolist()
    return message


def plot_models(response):
    """{earth_model: (Trajectory, Summary)} of a PlanRoute response, for plots.draw_all."""
    from cruise_planner.conversion import plot_data
    return {t.earth_model: (plot_data.trajectory_from_message(t),
                            plot_data.summary_from_message(s))
            for t, s in zip(response.trajectories, response.summaries)}


# --- recording ------------------------------------------------------------------------------

def expected_csvs(responses):
    """CSV file names the logger writes for the responses' trajectories."""
    from cruise_planner.recording.csv_export import safe_file_stem
    return sorted(f'{safe_file_stem(t.route_id)}_{safe_file_stem(t.earth_model)}.csv'
                  for response in responses.values() for t in response.trajectories)


def wait_recorded(bag_dir, responses, processes, timeout_s=RECORD_TIMEOUT_S):
    """Wait until the logger has written a CSV per trajectory (written after its bag part)."""
    wanted = expected_csvs(responses)
    csv_dir = Path(bag_dir) / 'csv'
    deadline = time.monotonic() + timeout_s
    while True:
        present = sorted(p.name for p in csv_dir.glob('*.csv')) if csv_dir.is_dir() else []
        missing = [name for name in wanted if name not in present]
        if not missing:
            return [csv_dir / name for name in wanted]
        for process in processes:
            process.check_running()
        if time.monotonic() > deadline:
            raise DemoError(f'the logger did not record within {timeout_s:.0f} s; missing '
                            f'{", ".join(missing)} in {csv_dir}')
        time.sleep(0.1)


def check_bag(bag_dir, responses):
    """Read the bag back; check it holds each response's trajectories and summaries exactly."""
    import numpy as np
    from cruise_planner.conversion import plot_data
    from cruise_planner.physics import TRAJECTORY_FIELDS
    sets = {s.prefix[:-1]: s for s in plot_data.load_bag(str(bag_dir))}
    for route_id, response in responses.items():
        if route_id not in sets:
            raise DemoError(f'the bag in {bag_dir} has no plan {route_id!r} '
                            f'(it has {", ".join(sets) or "none"})')
        recorded = sets[route_id].models
        for message in response.trajectories:
            if message.earth_model not in recorded:
                raise DemoError(f'the bag has no {message.earth_model} trajectory of {route_id}')
            trajectory, summary = recorded[message.earth_model]
            for name in TRAJECTORY_FIELDS:
                if not np.array_equal(getattr(trajectory, name), np.asarray(
                        getattr(message, name))):
                    raise DemoError(f"the bag's {route_id}/{message.earth_model} {name} "
                                    'differs from the service response')
            if summary is None:
                raise DemoError(f'the bag has no summary of {route_id}/{message.earth_model}')
    return sum(len(s.models) for s in sets.values())


# --- summary --------------------------------------------------------------------------------

def summary_data(responses, figures, out_dir, bag_dir, csvs, timings):
    """Build summary.json's content: every number taken unchanged from the responses."""
    cases = {}
    for route_id, response in responses.items():
        models = {}
        for summary in response.summaries:
            entry = message_to_dict(summary)
            entry.pop('header', None)
            entry['mean_bank_deg'] = math.degrees(summary.mean_bank_angle_rad)
            entry['max_abs_bank_deg'] = math.degrees(summary.max_abs_bank_angle_rad)
            models[summary.earth_model] = entry
        comparisons = [message_to_dict(c) for c in response.comparisons]
        for comparison in comparisons:
            comparison['max_bank_difference_deg'] = math.degrees(
                comparison['max_bank_difference_rad'])
        wind = (WIND_EAST_MPS, WIND_NORTH_MPS) if route_id.endswith('_wind') else (0.0, 0.0)
        cases[route_id] = {'wind_mps': {'x_east': wind[0], 'y_north': wind[1]},
                           'models': models, 'comparisons': comparisons}
    calm, windy = (cases[route_id]['models'] for route_id, _ in CASES)
    wind_effect = {name: {
        'flight_time_difference_s': windy[name]['flight_time_s'] - calm[name]['flight_time_s'],
        'fuel_difference_kg': windy[name]['fuel_burned_kg'] - calm[name]['fuel_burned_kg']}
        for name in calm if name in windy}
    return {'cases': cases, 'wind_effect': wind_effect,
            'wind_case': 'constant westerly jet-stream wind: 40 m/s toward the east '
                         '(wind_mps.x = +40), mostly a headwind on Zagreb-London',
            'files': {'bag': os.path.relpath(bag_dir, out_dir),
                      'csv': [os.path.relpath(p, out_dir) for p in csvs],
                      'figures': [os.path.relpath(p, out_dir) for p in figures]},
            'timings_s': timings}


def _table(rows, columns, first_header):
    header = [first_header] + [title for _, title, _, _ in columns]
    lines = [header] + [[name] + [fmt.format(values[key] * scale)
                                  for key, _, scale, fmt in columns]
                        for name, values in rows]
    widths = [max(len(line[i]) for line in lines) for i in range(len(header))]
    out = ['| ' + ' | '.join(cell.ljust(widths[i]) if i == 0 else cell.rjust(widths[i])
                             for i, cell in enumerate(line)) + ' |' for line in lines]
    out.insert(1, '|' + '|'.join('-' * (w + 1) + (':' if i else '-')
                                 for i, w in enumerate(widths)) + '|')
    return '\n'.join(out)


def summary_markdown(data):
    """summary.md: per case a table per model, the models' differences; the wind's effect."""
    lines = ['# cruise_planner demo: Zagreb-London through the ROS nodes', '']
    for route_id, case in data['cases'].items():
        first = next(iter(case['models'].values()))
        wind = case['wind_mps']
        wind_text = ('no wind' if not wind['x_east'] and not wind['y_north'] else
                     f"constant wind x = {wind['x_east']:+g} m/s (east), "
                     f"y = {wind['y_north']:+g} m/s (north)")
        lines += [f'## {route_id}: {first["aircraft"].upper()}, '
                  f'{first["cruise_altitude_m"]:g} m, Mach {first["mach"]:g}, '
                  f'{first["initial_mass_kg"]:g} kg, {wind_text}', '',
                  _table(case['models'].items(), TABLE_COLUMNS, 'model'), '']
        rows = [(f"{c['other_model']} - {c['reference_model']}", c)
                for c in case['comparisons']]
        if rows:
            lines += ['Differences between the models (other minus reference):', '',
                      _table(rows, COMPARISON_COLUMNS, 'models'), '']
    lines += ['## Effect of the wind (wind case minus no wind)', '',
              '| model | flight time [s] | fuel [kg] |', '|---|---:|---:|']
    for name, effect in data['wind_effect'].items():
        lines.append(f"| {name} | {effect['flight_time_difference_s']:+.1f} | "
                     f"{effect['fuel_difference_kg']:+.1f} |")
    lines += ['', f"Wind case: {data['wind_case']}.", '',
              'Figures: ' + ', '.join(f'`{p}`' for p in data['files']['figures']), '',
              f"Bag: `{data['files']['bag']}`; CSVs: "
              + ', '.join(f'`{p}`' for p in data['files']['csv']), '']
    return '\n'.join(lines)


def route_ends(response, params_file):
    """
    Return the figures' route ends: the node's default route from config/, with its names.

    The demo's requests leave origin and destination at zero, so the node plans its
    ``default_route``. The ends are checked against those reconstructed from the response's
    trajectories (plot_data.route_from_trajectories): more than 1 km apart is an error.
    """
    import yaml
    from cruise_planner import config
    from cruise_planner.conversion import plot_data
    from cruise_planner.physics import geodesy
    with open(params_file, encoding='utf-8') as stream:
        parameters = yaml.safe_load(stream)['cruise_planner']['ros__parameters']
    name = parameters.get('default_route', 'zagreb_london')
    known = config.load_routes()[0][name]
    (lat1, lon1), (lat2, lon2) = known.origin.position_deg, known.destination.position_deg
    route = plot_data.RouteEnds(lat1, lon1, lat2, lon2, name, known.origin.name,
                                known.destination.name)
    seen = plot_data.route_from_trajectories(plot_models(response))
    for (lat_a, lon_a), (lat_b, lon_b), end in (
            ((lat1, lon1), (seen.origin_latitude_deg, seen.origin_longitude_deg), 'origin'),
            ((lat2, lon2), (seen.destination_latitude_deg, seen.destination_longitude_deg),
             'destination')):
        apart = float(geodesy.great_circle_distance_m(lat_a, lon_a, lat_b, lon_b))
        if apart > 1000.0:
            raise DemoError(f"the planned route's {end} is {apart / 1000:.1f} km from "
                            f"{name}'s in config/routes.yaml")
    return route


def figure_title(response, route_id):
    """Title suffix of a case's figures: route, aircraft, altitude, Mach, wind."""
    summary = response.summaries[0]
    wind = ('no wind' if not route_id.endswith('_wind') else
            f'wind {WIND_EAST_MPS:g} m/s from the west')
    return (f'{route_id}, {summary.aircraft.upper()}, {summary.cruise_altitude_m:g} m, '
            f'Mach {summary.mach:g}, {wind}')


# --- main -----------------------------------------------------------------------------------

def parse_arguments(argv):
    """Command-line options of the demo."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0].strip())
    parser.add_argument('--out', default=str(ROOT / 'out' / 'demo'),
                        help='output directory (default: out/demo); its bag/, figures/ and '
                             'logs/ are replaced')
    parser.add_argument('--sample-interval-s', type=float, default=0.0,
                        help='sample interval of the trajectories [s]; 0 (default) means the '
                             "node's default (config/planner.yaml)")
    parser.add_argument('--domain-id', type=int, default=None,
                        help='ROS_DOMAIN_ID of the nodes, 0-101 (default: from the process id, '
                             '1-101, so parallel runs do not meet)')
    parser.add_argument('--params-file', default=str(ROOT / 'config' / 'planner.yaml'),
                        help='parameters file of the nodes (default: config/planner.yaml)')
    arguments = parser.parse_args(argv)
    if arguments.domain_id is None:
        arguments.domain_id = 1 + os.getpid() % 101
    if not 0 <= arguments.domain_id <= 101:
        parser.error(f'--domain-id must be within 0-101, got {arguments.domain_id}')
    if arguments.sample_interval_s < 0:
        parser.error('--sample-interval-s must not be negative')
    return arguments


def _shown(path):
    """Return path relative to the working directory if it lies below it, else absolute."""
    relative = os.path.relpath(path)
    return str(path) if relative.startswith('..') else relative


def prepare_out(out_dir):
    """Create out_dir; remove what an earlier demo left in it (bag/, figures/, logs/...)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    for name in ('bag', 'figures', 'logs'):
        shutil.rmtree(out_dir / name, ignore_errors=True)
    for name in ('summary.md', 'summary.json', 'responses.json'):
        (out_dir / name).unlink(missing_ok=True)
    (out_dir / 'logs').mkdir()


def run(arguments):
    """Run every step; return the summary data. Raises DemoError naming a failed step."""
    progress = Progress()
    out_dir = Path(arguments.out).resolve()
    bag_dir, figure_dir, log_dir = out_dir / 'bag', out_dir / 'figures', out_dir / 'logs'
    params_file = Path(arguments.params_file).resolve()
    if not params_file.is_file():
        raise DemoError(f'parameters file {params_file} not found')
    prepare_out(out_dir)
    timings = {}
    env = node_environment(arguments.domain_id, log_dir)
    processes, client, responses, ready = [], None, {}, False
    try:
        with progress.stage(f'starting planner_node and logger_node (ROS_DOMAIN_ID='
                            f'{arguments.domain_id}, localhost discovery)') as stage:
            start_nodes(processes, params_file, bag_dir, env, log_dir)
            from cruise_planner import plots  # matplotlib loads while the nodes start
            client = DemoClient(arguments.domain_id)
            client.wait_ready(processes, tick=stage.tick)
            stage.note = f': {SERVICE} ready, {LOGGER_NODE} subscribed'
            ready = True
        timings['startup'] = progress.elapsed()
        for route_id, _ in CASES:
            wind = (WIND_EAST_MPS, WIND_NORTH_MPS) if route_id.endswith('_wind') else (0, 0)
            with progress.stage(f'planning {route_id} (wind x={wind[0]:+g} y={wind[1]:+g} '
                                'm/s) via the service') as stage:
                begin = time.monotonic()
                response = client.plan(route_id, wind[0], wind[1], arguments.sample_interval_s)
                timings[f'call_{route_id}'] = time.monotonic() - begin
                responses[route_id] = response
                stage.note = ': ' + ', '.join(
                    f'{t.earth_model} {len(t.time_s)} samples' for t in response.trajectories)
        with progress.stage('waiting for the logger to record both plans') as stage:
            csvs = wait_recorded(bag_dir, responses, processes)
            stage.note = f': {len(csvs)} CSVs in {_shown(bag_dir / "csv")}'
    finally:
        if client is not None:
            client.close()
        if processes:
            begin = time.monotonic()
            # A node still starting may miss a SIGINT (seen with planner_node): then SIGTERM
            # comes sooner.
            results = [(p.name, *p.stop(STOP_TIMEOUT_S if ready else STARTING_STOP_TIMEOUT_S))
                       for p in processes]
            say(f'[{begin - progress.start:6.1f} s] stopping the nodes (SIGINT) ... done '
                f'({time.monotonic() - begin:.2f} s): '
                + ', '.join(f'{name} exit {code}' for name, code, _ in results))
    bad = [f'{name} exit code {code} ({how})' for name, code, how in results
           if code != 0 or how != 'SIGINT']
    if bad:
        logs = '\n'.join(p.log_tail() for p in processes)
        raise DemoError(f'a node did not stop cleanly: {"; ".join(bad)}\n{logs}')

    with progress.stage(f'reading the bag back ({_shown(bag_dir)})') as stage:
        count = check_bag(bag_dir, responses)
        stage.note = f': {count} trajectories, equal to the responses'
    figures = []
    with progress.stage(f'drawing the figures into {_shown(figure_dir)}') as stage:
        for route_id, prefix in CASES:
            response = responses[route_id]
            figures += plots.draw_all(plot_models(response), str(figure_dir), prefix,
                                      route_ends(response, params_file),
                                      figure_title(response, route_id))
        stage.note = f': {len(figures)} PNG files'
    timings['total_before_summary'] = progress.elapsed()
    data = summary_data(responses, figures, out_dir, bag_dir, csvs, timings)
    (out_dir / 'responses.json').write_text(json.dumps(
        {route_id: message_to_dict(r) for route_id, r in responses.items()}), encoding='utf-8')
    (out_dir / 'summary.json').write_text(json.dumps(data, indent=2), encoding='utf-8')
    markdown = summary_markdown(data)
    (out_dir / 'summary.md').write_text(markdown, encoding='utf-8')
    say(f'[{progress.elapsed():6.1f} s] wrote {_shown(out_dir)}/summary.md, '
        'summary.json, responses.json\n')
    say(markdown.split('\nFigures:')[0].rstrip())
    return data


def _interrupt(signum, frame):
    """SIGTERM/SIGHUP: unwind like Ctrl-C, so that the nodes are stopped on the way out."""
    raise KeyboardInterrupt(signal.Signals(signum).name)


def main(argv=None):
    """Entry point: run the demo; exit code 0 on success, 1 (with a message) on failure."""
    arguments = parse_arguments(sys.argv[1:] if argv is None else argv)
    for signum in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(signum, _interrupt)
    try:
        run(arguments)
    except DemoError as error:
        print(f'demo: error: {error}', file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print('demo: interrupted (the nodes were stopped)', file=sys.stderr)
        return 130
    except Exception as error:  # noqa: B902 (any other failure: report it, exit nonzero)
        traceback.print_exc()
        print(f'demo: error: unexpected {type(error).__name__}: {error}', file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
