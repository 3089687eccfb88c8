# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Running the demo: its options, the nodes, the service calls and the outputs, step by step.

:func:`add_arguments` declares the options of ``cruise-planner demo``; :func:`main` runs
every step (see :mod:`cruise_planner.demo`) and returns the exit code. The node processes,
their environment and domain id and the client come from :mod:`cruise_planner.nodes`
(``processes``, ``environment``, ``domains``, ``planner_client``), as for the tests.
"""

import argparse
import json
from pathlib import Path
import shutil
import signal
import sys
import time
import traceback
from typing import Any, Callable, Dict, List, Optional, Sequence, TYPE_CHECKING, Union

from cruise_planner import interface
from cruise_planner.demo import DemoError, view
from cruise_planner.demo.cases import Case, CASES, WEATHER_ID
from cruise_planner.demo.progress import Progress, say
from cruise_planner.nodes.processes import ProcessExited, STARTUP_TIMEOUT_S, wait_until

if TYPE_CHECKING:  # rclpy, loaded with the client once the demo runs
    from cruise_planner.nodes.planner_client import PlanRouteClient
    from cruise_planner.nodes.processes import NodeProcess
    from cruise_planner_msgs.srv import PlanRoute

CALL_TIMEOUT_S = 120.0
RECORD_TIMEOUT_S = 30.0
STOP_TIMEOUT_S = 20.0
#: A node that was never ready is given less time for its SIGINT before SIGTERM.
STARTING_STOP_TIMEOUT_S = 3.0
DOMAIN_IDS = range(0, 102)


def _domain_id(text):
    value = int(text)
    if value not in DOMAIN_IDS:
        raise argparse.ArgumentTypeError(f'must be within 0-101, got {value}')
    return value


def _non_negative_s(text):
    value = float(text)
    if not value >= 0.0:
        raise argparse.ArgumentTypeError(f'must not be negative, got {text}')
    return value


def add_arguments(parser: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """Declare the options of the demo on an argparse parser."""
    parser.add_argument('--out', default=str(Path('out') / 'demo'),
                        help='output directory (default: out/demo); its bag/, figures/ and '
                             'logs/ are replaced')
    parser.add_argument('--sample-interval-s', type=_non_negative_s, default=0.0,
                        help='sample interval of the trajectories [s]; 0 (default) means the '
                             "node's default (config/planner.yaml)")
    parser.add_argument('--domain-id', type=_domain_id, default=None,
                        help='ROS_DOMAIN_ID of the nodes, 0-101 (default: a free one in '
                             '1-101, claimed under a lock, so parallel runs do not meet)')
    parser.add_argument('--params-file', default=None,
                        help='parameters file of the nodes (default: config/planner.yaml)')
    view.add_arguments(parser)
    return parser


def _shown(path):
    """Return path relative to the working directory if it lies below it, else absolute."""
    try:
        return str(Path(path).relative_to(Path.cwd()))
    except ValueError:
        return str(path)


def prepare_out(out_dir: Path) -> None:
    """Create out_dir; remove what an earlier demo left in it (bag/, figures/, logs/...)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    for name in ('bag', 'figures', 'logs', 'weather'):
        shutil.rmtree(out_dir / name, ignore_errors=True)
    for name in ('summary.md', 'summary.json', 'responses.json', 'ofp.txt', view.REPLAY_FILE):
        (out_dir / name).unlink(missing_ok=True)
    (out_dir / 'logs').mkdir()


def write_weather(weather_dir: Path) -> Path:
    """Write the demo's forecast field (the synthetic jet stream, GRIB2) into weather_dir."""
    from cruise_planner.weather.synthetic import write_jet_stream_file
    weather_dir.mkdir(parents=True, exist_ok=True)
    return Path(write_jet_stream_file(str(weather_dir / WEATHER_ID)))


def start_nodes(processes: List['NodeProcess'], domain_id: int,
                params_file: Optional[Union[str, Path]], bag_dir: Path, log_dir: Path,
                weather_dir: Path) -> None:
    """Start planner_node and logger_node, appending each to processes as it starts."""
    from cruise_planner.nodes.environment import ros_environment
    from cruise_planner.nodes.processes import start_logger, start_planner
    env = ros_environment(domain_id, log_dir)
    # The logger is seen subscribed before its subscriptions are matched to the planner's
    # publishers; a transient-local history that holds every plan message of the demo gives
    # it the plans published in between.
    depth = sum(len(case.models) for case in CASES)
    processes.append(start_planner(env, log_dir / 'planner_node.log',
                                   '-p', f'history_depth:={depth}',
                                   '-p', f'weather_dir:={weather_dir}', params_file=params_file))
    processes.append(start_logger(env, log_dir / 'logger_node.log', bag_dir,
                                  params_file=params_file))


def wait_ready(client: 'PlanRouteClient', processes: Sequence['NodeProcess'],
               tick: Callable[[], None]) -> None:
    """Wait for the service and the logger's subscription, handshake; check nodes are alone."""
    topic = interface.TRAJECTORY_TOPIC_NAME

    def logger_subscribed() -> bool:
        return interface.LOGGER_NODE in {
            info.node_name for info in client.node.get_subscriptions_info_by_topic(topic)}

    def missing() -> str:
        return ', '.join(what for what, ok in (
            (f'service {client.service.srv_name}', client.ready()),
            (f'{interface.LOGGER_NODE} subscribed to {topic}', logger_subscribed())) if not ok)
    wait_until(lambda: client.ready() and logger_subscribed(), STARTUP_TIMEOUT_S, processes,
               missing, period_s=0.1, tick=tick)
    client.handshake(STARTUP_TIMEOUT_S)
    names = [name for name, _ in client.node.get_node_names_and_namespaces()]
    for expected in (interface.PLANNER_NODE, interface.LOGGER_NODE):
        if names.count(expected) > 1:
            raise DemoError(f'{names.count(expected)} nodes named {expected} on this '
                            'ROS_DOMAIN_ID (another demo or test?): pass --domain-id')


def plan(client: 'PlanRouteClient', case: Case, sample_interval_s: float
         ) -> 'PlanRoute.Response':
    """Call the service for a case: its fields and models, all else the node's defaults."""
    from cruise_planner.conversion.messages import message_with
    from cruise_planner_msgs.msg import Waypoint
    from cruise_planner_msgs.srv import PlanRoute
    request = message_with(PlanRoute.Request, {
        **case.fields, 'route_id': case.route_id, 'earth_models': list(case.models),
        'sample_interval_s': float(sample_interval_s),
        'waypoints': [Waypoint(id=name, altitude_m=float(altitude_m))
                      for name, altitude_m in case.waypoints]})
    response = client.call(request, CALL_TIMEOUT_S)
    if not response.success:
        raise DemoError(f'{client.service.srv_name} refused {case.route_id}: error_code '
                        f'{response.error_code}: {response.message}')
    return response


def describe(case: Case) -> str:
    """Return a short description of a case's request fields, for the progress line."""
    east, north = case.wind_mps()
    parts = [f'aircraft {case.fields["aircraft"]}'] if 'aircraft' in case.fields else []
    if 'origin_id' in case.fields:
        parts.append(' via '.join([case.fields['origin_id']] + [
            name + (f' (to {altitude_m:g} m)' if altitude_m else '')
            for name, altitude_m in case.waypoints]) + f' to {case.fields["destination_id"]}')
    if 'route_string' in case.fields:
        parts.append(f"route {case.fields['route_string']}")
    if case.fields.get('route_objective'):
        parts.append(f"route_objective {case.fields['route_objective']}")
    if 'origin.latitude' in case.fields:
        parts.append(f'({case.fields["origin.latitude"]:g}, {case.fields["origin.longitude"]:g})'
                     f' to ({case.fields["destination.latitude"]:g}, '
                     f'{case.fields["destination.longitude"]:g})')
    if east or north:
        parts.append(f'wind x={east:+g} y={north:+g} m/s')
    if 'weather_id' in case.fields:
        parts.append(f'through {case.fields["weather_id"]}')
    return ', '.join(parts + [', '.join(case.models)])


def stop_nodes(processes: Sequence['NodeProcess'], progress: Progress, ready: bool) -> List[str]:
    """Stop the nodes with SIGINT and print one line; return what did not stop cleanly."""
    begin = time.monotonic()
    # A node still starting may miss a SIGINT: then SIGTERM comes sooner.
    timeout_s = STOP_TIMEOUT_S if ready else STARTING_STOP_TIMEOUT_S
    codes = [process.stop(signal.SIGINT, timeout_s) for process in processes]
    say(f'[{begin - progress.start:6.1f} s] stopping the nodes (SIGINT) ... done '
        f'({time.monotonic() - begin:.2f} s): '
        + ', '.join(f'{p.name} exit {code}' for p, code in zip(processes, codes)))
    return [f'{p.name} exit code {code} ({p.how_stopped})' for p, code in zip(processes, codes)
            if code != 0 or p.how_stopped != 'SIGINT']


def run(arguments: argparse.Namespace, domain_id: int) -> Dict[str, Any]:
    """Run every step; return the summary data. Raises DemoError naming a failed step."""
    from cruise_planner.demo import complete, cost_index, optimal, recording, replays, summary
    from cruise_planner.nodes.planner_client import PlanRouteClient
    from cruise_planner.nodes.processes import planner_params_file
    progress = Progress()
    out_dir = Path(arguments.out).resolve()
    bag_dir, figure_dir, log_dir = out_dir / 'bag', out_dir / 'figures', out_dir / 'logs'
    weather_dir = out_dir / 'weather'
    params_file = Path(arguments.params_file or planner_params_file()).resolve()
    if not params_file.is_file():
        raise DemoError(f'parameters file {params_file} not found')
    prepare_out(out_dir)
    timings = {}
    processes: List['NodeProcess']  # for mypy; a local annotation is never evaluated
    processes, client, responses, ready, bad = [], None, {}, False, []
    viewer, viewer_url = None, ''
    with progress.stage('writing the forecast field (synthetic jet stream, GRIB2)') as stage:
        weather_file = write_weather(weather_dir)
        stage.note = f': {_shown(weather_file)}'
    try:
        with progress.stage(f'starting planner_node and logger_node (ROS_DOMAIN_ID='
                            f'{domain_id}, localhost discovery)') as stage:
            if arguments.view:
                viewer = view.start(domain_id, log_dir, arguments.view_port,
                                    sum(len(case.models) for case in CASES))
            start_nodes(processes, domain_id, params_file, bag_dir, log_dir, weather_dir)
            from cruise_planner.demo import figures  # matplotlib loads while the nodes start
            client = PlanRouteClient(domain_id, 'cruise_demo', action=False)
            wait_ready(client, processes, stage.tick)
            stage.note = (f': {client.service.srv_name} ready, {interface.LOGGER_NODE} '
                          'subscribed')
            if viewer is not None:
                viewer_url = view.url(viewer)
                stage.note += f', {interface.VIEWER_NODE} at {viewer_url}'
            ready = True
        timings['startup'] = progress.elapsed()
        for case in CASES:
            with progress.stage(f'planning {case.route_id} ({case.group}: '
                                f'{describe(case)}) via the service') as stage:
                begin = time.monotonic()
                response = plan(client, case, arguments.sample_interval_s)
                timings[f'call_{case.route_id}'] = time.monotonic() - begin
                responses[case.route_id] = response
                stage.note = ': ' + ', '.join(
                    f'{t.earth_model} {len(t.time_s)} samples' for t in response.trajectories)
        with progress.stage(f'waiting for the logger to record all {len(CASES)} '
                            'plans') as stage:
            csvs = recording.wait_recorded(bag_dir, responses, processes, RECORD_TIMEOUT_S)
            stage.note = f': {len(csvs)} CSVs in {_shown(bag_dir / "csv")}'
    except BaseException:
        if viewer is not None:
            viewer.stop(signal.SIGINT, STARTING_STOP_TIMEOUT_S)
        raise
    finally:
        if client is not None:
            client.close()
        if processes:
            bad = stop_nodes(processes, progress, ready)
    if bad:
        logs = '\n'.join(p.output_tail() for p in processes)
        raise DemoError(f'a node did not stop cleanly: {"; ".join(bad)}\n{logs}')

    with progress.stage(f'reading the bag back ({_shown(bag_dir)})') as stage:
        count = recording.check_bag(bag_dir, responses)
        stage.note = f': {count} trajectories, equal to the responses'
    with progress.stage('writing the bag as one Foxglove replay file') as stage:
        stage.note = f': {_shown(view.write_replay(bag_dir, out_dir))}'
    with progress.stage('replaying each simpler plan in the rotating-ellipsoid world '
                        '(in process)') as stage:
        flown = replays.fly(arguments.sample_interval_s)
        stage.note = ': ' + ', '.join(f'{route} ({len(route_plan.replays)} replays)'
                                      for route, route_plan in flown.items())
    with progress.stage(f'drawing the figures into {_shown(figure_dir)}') as stage:
        files = figures.draw(responses, flown, figure_dir)
        stage.note = f': {len(files)} PNG files'
    wind_optimal = optimal.fly_and_draw(progress, figure_dir, arguments.sample_interval_s)
    files.extend(entry['figure'] for entry in wind_optimal.values())
    complete_flight = complete.fly_and_write(progress, out_dir, figure_dir,
                                             arguments.sample_interval_s)
    files.append(complete_flight['figure'])
    cost_indices = cost_index.fly_and_compare(progress, arguments.sample_interval_s)
    timings['total_before_summary'] = progress.elapsed()
    data = summary.summary_data(responses, flown, files, out_dir, bag_dir, csvs, timings)
    data['wind_optimal'] = wind_optimal
    data['complete_flight'] = complete_flight
    data['cost_index'] = cost_indices
    (out_dir / 'responses.json').write_text(json.dumps(
        {route_id: summary.message_to_dict(r) for route_id, r in responses.items()}),
        encoding='utf-8')
    (out_dir / 'summary.json').write_text(json.dumps(data, indent=2), encoding='utf-8')
    markdown = summary.summary_markdown(data)
    (out_dir / 'summary.md').write_text(markdown, encoding='utf-8')
    say(f'[{progress.elapsed():6.1f} s] wrote {_shown(out_dir)}/summary.md, '
        f'summary.json, responses.json, {complete.OFP_NAME}\n')
    say(markdown.split('\nFigures:')[0].rstrip())
    if viewer is not None:
        view.serve(viewer, viewer_url)
    return data


def _interrupt(signum, frame):
    """SIGTERM/SIGHUP: unwind like Ctrl-C, so that the nodes are stopped on the way out."""
    raise KeyboardInterrupt(signal.Signals(signum).name)


def main(arguments: argparse.Namespace) -> int:
    """Run the demo with parsed options; return 0 on success, 1 (with a message) on failure."""
    from cruise_planner.nodes.domains import claim_domain_id
    for signum in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(signum, _interrupt)
    lock = None
    try:
        domain_id = arguments.domain_id
        if domain_id is None:
            domain_id, lock = claim_domain_id()
        run(arguments, domain_id)
    except (DemoError, ProcessExited, TimeoutError) as error:
        print(f'demo: error: {error}', file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print('demo: interrupted (the nodes were stopped)', file=sys.stderr)
        return 130
    except Exception as error:  # noqa: B902 (any other failure: report it, exit nonzero)
        traceback.print_exc()
        print(f'demo: error: unexpected {type(error).__name__}: {error}', file=sys.stderr)
        return 1
    finally:
        if lock is not None:
            lock.close()
    return 0
