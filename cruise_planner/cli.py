# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Command line: ``cruise-planner plan``, ``batch``, ``plot``, ``aircraft`` and ``demo``.

``plan`` plans a route, ``batch`` plans a file of flights on Dask (``cruise_planner.batch``),
``plot`` draws the figures of a plan or a bag, ``aircraft`` lists the aircraft types, ``demo``
runs the main job.

``plan`` uses the defaults of config/planner.yaml and config/routes.yaml for everything not
given (Zagreb-London, B747, 11000 m, Mach 0.9, flat and rotating_sphere); ``--aircraft``
takes any id of ``cruise-planner aircraft`` in any case (``b747``, the seed's, or an OpenAP
type such as ``a320``). ``--origin``, ``--destination`` and ``--via`` take airport codes,
``LAT,LON`` or field-15 coordinates (:mod:`cruise_planner.points`); with waypoints the text
output adds a navigation log per model. ``--geojson FILE`` writes the tracks and the
waypoints (:mod:`cruise_planner.conversion.geojson`). ``--weather FILE`` plans through a GRIB
or NetCDF weather file (``--departure-time``, UTC, defaults to its first time);
``--isa-deviation-k`` warms or cools the ISA, with or without a file. ``--route-objective
time`` (or ``fuel``) searches the least-time (least-fuel) track through the weather file and
flies it, and the great circle for the saving (``route.optimized`` in ``--json``). Bad input
exits with code 2 and one line on stderr naming the field.
"""

import argparse
from datetime import datetime, timezone
import functools
import json
import math
import os
import sys
from typing import List, NoReturn, Optional, Sequence, TYPE_CHECKING

from cruise_planner import fleet
from cruise_planner import warm_up
from cruise_planner.cli_vertical import add_vertical_arguments
from cruise_planner.cli_vertical import vertical_inputs
from cruise_planner.cli_whole_flight import add_whole_flight_arguments
from cruise_planner.cli_whole_flight import whole_flight_inputs
from cruise_planner.config import load_planner_defaults
from cruise_planner.config import load_routes
from cruise_planner.conversion.geojson import write_geojson
from cruise_planner.conversion.nav_log_table import format_nav_log
from cruise_planner.conversion.ofp import format_fuel_plan
from cruise_planner.conversion.ofp import write_ofp
from cruise_planner.conversion.plan_json import leg_airways
from cruise_planner.conversion.plan_json import plan_to_dict
from cruise_planner.conversion.plan_json import row_airways
from cruise_planner.demo import run as demo
from cruise_planner.navdata.database import load_database
from cruise_planner.navdata.route_text import request_route_string
from cruise_planner.physics import MODEL_NAMES
from cruise_planner.physics import plan
from cruise_planner.physics import PlannerSettings
from cruise_planner.physics import PlanningError
from cruise_planner.physics.cost_index_summary import format_cost_index
from cruise_planner.physics.request import OBJECTIVES
from cruise_planner.physics.utc_time import format_time_utc
from cruise_planner.resolver import RequestDefaults
from cruise_planner.resolver import RequestInputs
from cruise_planner.resolver import resolve_inputs
from cruise_planner.resolver import WaypointInput

if TYPE_CHECKING:
    from cruise_planner.physics import Aircraft, RoutePlan, RouteRequest, WeatherField
    from cruise_planner.physics.results import OptimizedRoute

PROGRAM = 'cruise-planner'
_POSITION_OPTIONS = ('--origin', '--destination', '--via', '--route')


class _OneLineParser(argparse.ArgumentParser):
    """An ArgumentParser whose errors are one line on stderr and exit code 2."""

    def error(self, message: str) -> NoReturn:
        """Print one line and exit 2."""
        print(f'{self.prog}: error: {message}', file=sys.stderr)
        sys.exit(2)


def _utc_time(text):
    value = text.strip()
    if value[-1:] in ('Z', 'z'):
        value = value[:-1] + '+00:00'
    try:
        moment = datetime.fromisoformat(value)
    except ValueError:
        raise argparse.ArgumentTypeError(
            f'expected a UTC time such as 2017-10-18T12:00Z, got {text!r}') from None
    if moment.tzinfo is None:
        moment = moment.replace(tzinfo=timezone.utc)
    return moment.timestamp()


def _models(text):
    names = tuple(name.strip() for name in text.split(',') if name.strip())
    if not names:
        raise argparse.ArgumentTypeError(f'expected a comma-separated list of {MODEL_NAMES}')
    return names


def _join_negative_positions(argv):
    # "--origin -33.94,151.17" would be read as an unknown option: glue the value on.
    joined = []
    index = 0
    while index < len(argv):
        token = argv[index]
        if token in _POSITION_OPTIONS and index + 1 < len(argv) and argv[index + 1][:1] == '-':
            joined.append(f'{token}={argv[index + 1]}')
            index += 2
            continue
        joined.append(token)
        index += 1
    return joined


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser of the command line."""
    parser = _OneLineParser(prog=PROGRAM, description=__doc__.split('\n')[0])
    commands = parser.add_subparsers(dest='command', required=True, parser_class=_OneLineParser)
    plan_parser = commands.add_parser('plan', help='plan a route and print the results')
    point = 'an airport code (LDZA, LHR), LAT,LON in decimal degrees or 46N010E / 4630N01030E'
    plan_parser.add_argument('--origin', help=point)
    plan_parser.add_argument('--destination', help=point)
    plan_parser.add_argument('--via', action='append', default=[], metavar='POINT',
                             help=f'a waypoint, flown in order (repeatable): {point}; '
                             'POINT:ALTITUDE_M or POINT:ALTITUDE_M:MACH changes the level there')
    plan_parser.add_argument('--route', metavar='TEXT',
                             help='an ICAO field-15 route string, e.g. "LDZA DCT ZAG UL607 '
                             'KONAN DCT EGLL" (docs/airways.md)')
    plan_parser.add_argument('--navdata', metavar='DIR',
                             help='X-Plane 10/11 fix, nav and awy files (default: the '
                             'bluesky-navdata package, cycle 2013.10)')
    plan_parser.add_argument('--altitude-m', type=float, help='cruise altitude, m')
    plan_parser.add_argument('--mach', type=float, help='cruise Mach number')
    plan_parser.add_argument('--mass-kg', type=float, help='initial mass, kg')
    plan_parser.add_argument('--aircraft', help='aircraft id, any case (see `aircraft`)')
    plan_parser.add_argument('--wind-east-mps', type=float, default=0.0,
                             help='constant wind toward east, m/s')
    plan_parser.add_argument('--wind-north-mps', type=float, default=0.0,
                             help='constant wind toward north, m/s')
    plan_parser.add_argument('--weather', metavar='FILE',
                             help='plan through a GRIB2 or NetCDF weather file (u, v and '
                                  'optionally t on pressure levels)')
    plan_parser.add_argument('--departure-time', type=_utc_time, metavar='UTC',
                             help='departure, e.g. 2017-10-18T12:00Z (default: the weather '
                                  "file's first time)")
    plan_parser.add_argument('--isa-deviation-k', type=float, default=0.0, metavar='DT',
                             help='ISA temperature deviation, K (where no weather file gives '
                                  'the temperature)')
    plan_parser.add_argument('--cost-index', type=float, metavar='CI', dest='cost_index',
                             help='cost index, kg/min (0-999): cruise at ECON, climb and '
                                  'descent speeds by CI (docs/cost-index.md)')
    plan_parser.add_argument('--route-objective', metavar='OBJECTIVE',
                             help=f'the track: {" | ".join(OBJECTIVES)} (least time or fuel '
                             'through the weather file; default: planner.yaml '
                             'default_route_objective)')
    plan_parser.add_argument('--models', type=_models,
                             help=f'comma-separated Earth models of {", ".join(MODEL_NAMES)}')
    plan_parser.add_argument('--integrator', help='rk4 (fast, default), adaptive (DOP853) or '
                             'dp54 (compiled Dormand-Prince 5(4) with step control)')
    plan_parser.add_argument('--sample-interval-s', type=float, help='output sample interval, s')
    plan_parser.add_argument('--route-id', default=None, help='name of the route in the output')
    plan_parser.add_argument('--json', action='store_true', help='print one JSON object')
    plan_parser.add_argument('--geojson', metavar='FILE',
                             help='also write the tracks and waypoints as a GeoJSON file')
    add_whole_flight_arguments(plan_parser)
    add_vertical_arguments(plan_parser)
    add_batch_arguments(commands.add_parser(
        'batch', help='plan a CSV or Parquet file of flights on Dask, results to Parquet'))
    plot_parser = commands.add_parser('plot', help='draw the figures of a bag or a plan JSON')
    plot_parser.add_argument('source', help='a recorded bag directory or a `plan --json` file')
    plot_parser.add_argument('--out', required=True, help='directory for the PNG figures')
    plot_parser.add_argument('--foxglove', metavar='FILE.mcap',
                             help='also write one MCAP that Foxglove plays (docs/foxglove.md)')
    demo.add_arguments(commands.add_parser(
        'demo', help='plan Zagreb-London through the ROS nodes, record it, draw and summarise'))
    list_parser = commands.add_parser('aircraft', help='list the aircraft types and their data')
    list_parser.add_argument('--json', action='store_true', help='print one JSON list')
    warm_up.add_arguments(commands.add_parser(
        'warm-up', help="compile every kernel into numba's cache once (make setup runs it)"))
    return parser


def _positive_int(text):
    try:
        value = int(text)
    except ValueError:
        value = 0
    if value < 1:
        raise argparse.ArgumentTypeError(f'expected a whole number of at least 1, got {text!r}')
    return value


def add_batch_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the options of ``batch`` to its parser."""
    parser.add_argument('flights', metavar='FLIGHTS',
                        help='a .csv or .parquet file: flight_id, origin, destination and '
                             'optionally the options of `plan` as columns')
    parser.add_argument('--out', required=True, metavar='RESULTS.parquet',
                        help='results directory (Parquet parts), one row per flight and model')
    parser.add_argument('--scheduler', metavar='tcp://HOST:PORT',
                        help='a running Dask scheduler (default: a local cluster)')
    parser.add_argument('--workers', type=_positive_int, metavar='N',
                        help='worker processes of the local cluster (default: one per core); '
                             'with --scheduler, the workers to wait for')
    parser.add_argument('--chunk-size', type=_positive_int, metavar='N',
                        help='flights per task (default: up to 1000)')
    parser.add_argument('--resume', action='store_true',
                        help='continue RESULTS: plan only the flights not in it')


def _run_batch(arguments):
    from cruise_planner.batch import runner
    return runner.main(runner.BatchOptions(
        flights_path=arguments.flights, out=arguments.out, scheduler=arguments.scheduler,
        workers=arguments.workers, chunk_size=arguments.chunk_size, resume=arguments.resume))


def inputs_from_arguments(arguments: argparse.Namespace) -> RequestInputs:
    """Return the RequestInputs of parsed ``plan`` arguments (an option not given is None)."""
    return RequestInputs(
        route_id=arguments.route_id, origin_point=arguments.origin,
        destination_point=arguments.destination,
        via=tuple(WaypointInput(text=text) for text in arguments.via),
        cruise_altitude_m=arguments.altitude_m,
        mach=arguments.mach, mass_kg=arguments.mass_kg, aircraft=arguments.aircraft,
        earth_models=arguments.models, wind_east_mps=arguments.wind_east_mps,
        wind_north_mps=arguments.wind_north_mps, sample_interval_s=arguments.sample_interval_s,
        integrator=arguments.integrator,
        weather_id=os.path.basename(arguments.weather) if arguments.weather else None,
        departure_unix_time_s=arguments.departure_time,
        isa_deviation_k=arguments.isa_deviation_k,
        route_objective=arguments.route_objective, route_string=arguments.route,
        whole_flight=whole_flight_inputs(arguments), cost_index_kg_per_min=arguments.cost_index,
        **vertical_inputs(arguments))


def format_table(route_plan: 'RoutePlan') -> str:
    """Format the summaries and the model differences as a readable table."""
    rows = [('model', 'time [min]', 'fuel [kg]', 'ground [km]', 'great circle [km]',
             'arrival miss [m]', 'max |xtrack| [m]', 'mean bank [deg]', 'mean CL', 'mean CD')]
    for result in route_plan.models:
        s = result.summary
        rows.append((s.earth_model, f'{s.flight_time_s / 60:.2f}', f'{s.fuel_burned_kg:.1f}',
                     f'{s.ground_distance_m / 1000:.2f}',
                     f'{s.great_circle_distance_m / 1000:.2f}', f'{s.arrival_miss_m:.1f}',
                     f'{s.max_abs_cross_track_m:.1f}',
                     f'{math.degrees(s.mean_bank_angle_rad):.4f}',
                     f'{s.mean_lift_coefficient:.4f}', f'{s.mean_drag_coefficient:.5f}'))
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    lines = ['  '.join(cell.rjust(width) for cell, width in zip(row, widths)) for row in rows]
    for c in route_plan.comparisons:
        lines.append(f'{c.other_model} - {c.reference_model}: time '
                     f'{c.flight_time_difference_s:+.1f} s, fuel {c.fuel_difference_kg:+.1f} kg, '
                     'arrival separation '
                     f'{c.arrival_separation_m / 1000:.2f} km, max track separation '
                     f'{c.max_track_separation_m / 1000:.2f} km, max bank difference '
                     f'{math.degrees(c.max_bank_difference_rad):.4f} deg')
    for r in route_plan.replays:
        lines.append(f'{r.model} plan flown in the rotating_ellipsoid world: ends '
                     f'{r.miss_m / 1000:.2f} km from the destination '
                     f'({r.end_cross_track_m / 1000:+.2f} km cross-track, '
                     f'{r.end_along_track_to_go_m / 1000:+.2f} km to go), max deviation from '
                     f'the geodesic {r.max_deviation_m / 1000:.2f} km')
    request: RouteRequest = route_plan.request
    if request.weather_id or request.isa_deviation_k:
        lines.append(_air_line(request))
        for result in route_plan.models:
            s = result.summary
            lines.append(f'{s.earth_model}: mean wind component {s.mean_wind_component_mps:+.1f}'
                         f' m/s (+ tailwind), mean true airspeed {s.mean_true_airspeed_mps:.1f}'
                         ' m/s')
    if route_plan.optimized is not None:
        lines.append(format_optimized(route_plan))
    if request.cost_index_kg_per_min is not None:
        lines.extend(format_cost_index(result, request.cost_index_kg_per_min)
                     for result in route_plan.models)
    lines.extend(f'note: {note}' for note in route_plan.notes)
    return '\n'.join(lines)


def format_optimized(route_plan: 'RoutePlan') -> str:
    """Format a route search's outcome: the track flown against the great circle."""
    o: OptimizedRoute = route_plan.optimized  # type: ignore[assignment]  # typed object
    own = route_plan.model(o.earth_model).summary
    if not o.waypoints:
        return (f'route objective {o.objective}: no weather field to search through, the great '
                'circle flown (saving 0)')
    return (f'route objective {o.objective} ({o.earth_model}): a track of {len(o.waypoints)} '
            f'waypoints, {own.flight_time_s / 60:.2f} min and {own.fuel_burned_kg:.1f} kg '
            f'against the great circle: {o.great_circle_time_s / 60:.2f} min and '
            f'{o.great_circle_fuel_kg:.1f} kg: saves {o.saving_s:.1f} s and {o.saving_kg:.1f} kg '
            f'(search {o.search_time_s * 1000:.0f} ms)')


def format_aircraft_table(aircraft_list: Sequence['Aircraft']) -> str:
    """Format the aircraft listing as a readable table, with each type's notes below it."""
    rows = [('id', 'source', 'type', 'MTOW [kg]', 'OEW [kg]', 'ref. mass [kg]', 'MMO',
             'ceiling [m]', 'cruise', 'engines')]
    for a in aircraft_list:
        rows.append((a.name, a.source, a.title, f'{a.maximum_takeoff_mass_kg:.0f}',
                     f'{a.operating_empty_mass_kg:.0f}', f'{a.reference_mass_kg:.0f}',
                     f'{a.maximum_operating_mach:g}', f'{a.ceiling_m:.0f}',
                     f'{a.typical_cruise_altitude_m:.0f} m M{a.typical_cruise_mach:g}',
                     f'{a.engine_count} x {a.engine_name}'))
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    lines = ['  '.join(cell.ljust(width) for cell, width in zip(row, widths)).rstrip()
             for row in rows]
    for a in aircraft_list:
        lines.extend(f'{a.name}: {note}' for note in a.notes)
    return '\n'.join(lines)


def _air_line(request):
    parts = []
    if request.weather_id:
        parts.append(f'weather {request.weather_id}')
    if request.departure_unix_time_s is not None:
        parts.append(f'departure {format_time_utc(request.departure_unix_time_s)}')
    if request.isa_deviation_k:
        parts.append(f'ISA {request.isa_deviation_k:+g} K')
    return 'air: ' + ', '.join(parts)


def _run_plan(arguments):
    parameters = load_planner_defaults()
    defaults = RequestDefaults.from_parameters(parameters, load_routes()[0])

    def weather_named(weather_id: str) -> 'WeatherField':
        from cruise_planner.weather.reader import read_weather
        return read_weather(arguments.weather, name=weather_id)
    resolved = resolve_inputs(inputs_from_arguments(arguments), defaults,
                              fleet.aircraft_named, weather_named,
                              functools.partial(load_database, arguments.navdata))
    route_plan = plan(resolved.request, resolved.aircraft,
                      PlannerSettings.from_parameters(parameters), weather=resolved.weather)
    if arguments.geojson:
        write_geojson(route_plan, arguments.geojson)
    if arguments.ofp:
        write_ofp(route_plan, arguments.ofp)
    if arguments.json:
        json.dump(plan_to_dict(route_plan), sys.stdout, allow_nan=False)
        sys.stdout.write('\n')
    else:
        print(format_table(route_plan))
        first = route_plan.models[0]
        if first.fuel_plan is not None:
            print(f'\nfuel plan, {first.earth_model}:')
            print(format_fuel_plan(first))
        if route_plan.request.waypoints:
            print(f'\nroute: {request_route_string(route_plan.request)}')
        if route_plan.request.waypoints or first.fuel_plan is not None:
            for result in route_plan.models:
                print(f'\nnavigation log, {result.earth_model}:')
                print(format_nav_log(result.nav_log, row_airways(
                    result.nav_log, leg_airways(route_plan.request))))
    return 0


def _run_aircraft(arguments):
    aircraft_list = fleet.fleet().listing()
    if arguments.json:
        json.dump([fleet.listing_row(a) for a in aircraft_list], sys.stdout, allow_nan=False)
        sys.stdout.write('\n')
    else:
        print(format_aircraft_table(aircraft_list))
    return 0


def _run_plot(arguments):
    if arguments.foxglove is not None and not arguments.foxglove.endswith('.mcap'):
        raise ValueError(f'--foxglove: must name an .mcap file, got {arguments.foxglove!r}')
    from cruise_planner.plots import plot_command
    for path in plot_command(arguments.source, arguments.out):
        print(path)
    if arguments.foxglove is not None:
        from cruise_planner.viewer.replay import write_replay
        print(write_replay(arguments.source, arguments.foxglove))
    return 0


def main(argv: Optional[List[str]] = None) -> int:
    """Entry point of ``cruise-planner``; returns the exit code."""
    parser = build_parser()
    arguments = parser.parse_args(_join_negative_positions(
        list(sys.argv[1:] if argv is None else argv)))
    if arguments.command == 'demo':
        return demo.main(arguments)
    if arguments.command == 'warm-up':
        return warm_up.main(arguments)
    try:
        if arguments.command == 'plan':
            return _run_plan(arguments)
        if arguments.command == 'aircraft':
            return _run_aircraft(arguments)
        if arguments.command == 'batch':
            return _run_batch(arguments)
        return _run_plot(arguments)
    except PlanningError as error:
        print(f'{PROGRAM}: error: {error}', file=sys.stderr)
        return 2
    except (OSError, ValueError) as error:
        print(f'{PROGRAM}: error: {error}', file=sys.stderr)
        return 2


if __name__ == '__main__':
    sys.exit(main())
