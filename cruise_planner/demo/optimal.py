# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The demo's wind-optimal pair: New York JFK - London Heathrow and back, through the jet stream.

Planned in process, as the replays are, by the resolver and planner the node uses with the
configured defaults (the B747 at 11000 m, Mach 0.9) on rotating_sphere, with
``route_objective`` ``time``: the least-time track searched, flown as a route, and the great
circle flown through the same air for the saving. The field is the demo's synthetic jet
stream (``weather.synthetic.jet_stream_arrays``) spread over the whole North Atlantic (the
demo's GRIB2 file covers Europe only), at 1 deg. Eastbound the track rides the jet, westbound
it leaves it. :func:`fly_and_draw` prints both against their great circles and draws each map
(``plots.optimal_track_figure``).
"""

from pathlib import Path

from cruise_planner.demo.progress import Progress, say

#: The pair: route_id -> (origin, destination) airport codes.
PAIR = {'jfk_heathrow_least_time': ('KJFK', 'EGLL'),
        'heathrow_jfk_least_time': ('EGLL', 'KJFK')}
#: The jet stream's area (south, north, west, east deg), resolution (deg) and times (h).
AREA_DEG = (20.0, 75.0, -90.0, 30.0)
RESOLUTION_DEG = 1.0
HOURS = (0.0, 6.0, 12.0)
FIELD_NAME = 'north_atlantic_jet'
MODEL = 'rotating_sphere'
OBJECTIVE = 'time'
#: The figure of each route is <route_id>_optimal_track.png (plots.OPTIMAL_FIGURE_NAME).


def fly(sample_interval_s: float = 0.0) -> dict:
    """Plan both directions with the least-time objective: {route_id: RoutePlan}."""
    from cruise_planner import config, fleet
    from cruise_planner.physics import plan, PlannerSettings, WeatherField
    from cruise_planner.resolver import RequestDefaults, RequestInputs, resolve_inputs
    from cruise_planner.weather.synthetic import jet_stream_arrays
    parameters = config.load_planner_defaults()
    defaults = RequestDefaults.from_parameters(parameters, config.load_routes()[0])
    settings = PlannerSettings.from_parameters(parameters)
    field = WeatherField(**jet_stream_arrays(RESOLUTION_DEG, AREA_DEG, HOURS), name=FIELD_NAME)
    plans = {}
    for route_id, (origin, destination) in PAIR.items():
        inputs = RequestInputs(route_id=route_id, origin_point=origin,
                               destination_point=destination, earth_models=(MODEL,),
                               weather_id=FIELD_NAME, route_objective=OBJECTIVE,
                               sample_interval_s=sample_interval_s or None)
        resolved = resolve_inputs(inputs, defaults, fleet.aircraft_named, lambda _: field)
        plans[route_id] = plan(resolved.request, resolved.aircraft, settings,
                               weather=resolved.weather, replays=False)
    return plans


def fly_and_draw(progress: Progress, figure_dir: Path, sample_interval_s: float = 0.0) -> dict:
    """
    Plan the pair, print it and draw its maps; return its figures for summary.json.

    Per route: the ends, the track's waypoints, the flown time and fuel of the track and of
    the great circle, the saving, the figure's path.
    """
    from cruise_planner.plots import draw_optimal_track
    data = {}
    with progress.stage('searching the least-time tracks JFK-Heathrow and back through the '
                        'jet stream, flying them and their great circles (in process)') as stage:
        plans = fly(sample_interval_s)
        for route_id, route_plan in plans.items():
            optimized = route_plan.optimized
            summary = route_plan.model(optimized.earth_model).summary
            figure = draw_optimal_track(route_plan, figure_dir, f'{route_id}_', route_id)
            data[route_id] = {
                'origin': PAIR[route_id][0], 'destination': PAIR[route_id][1],
                'earth_model': optimized.earth_model, 'objective': optimized.objective,
                'waypoints': [{'name': name, 'latitude_deg': lat, 'longitude_deg': lon}
                              for name, lat, lon in optimized.waypoints],
                'flight_time_s': summary.flight_time_s,
                'fuel_burned_kg': summary.fuel_burned_kg,
                'great_circle_time_s': optimized.great_circle_time_s,
                'great_circle_fuel_kg': optimized.great_circle_fuel_kg,
                'saving_s': optimized.saving_s, 'saving_kg': optimized.saving_kg,
                'figure': str(figure)}
        stage.note = f': {len(plans)} maps'
    for route_id, entry in data.items():
        say(f'  {entry["origin"]}-{entry["destination"]} least-time track '
            f'({len(entry["waypoints"])} waypoints, {entry["earth_model"]}): '
            f'{entry["flight_time_s"] / 60:.1f} min, {entry["fuel_burned_kg"]:,.0f} kg; '
            f'great circle {entry["great_circle_time_s"] / 60:.1f} min, '
            f'{entry["great_circle_fuel_kg"]:,.0f} kg; saves {entry["saving_s"] / 60:.1f} min '
            f'and {entry["saving_kg"]:,.0f} kg')
    return data
