# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 12 (issue 17): the least-time track of a 6,190 km route through a gridded field.

New York JFK - Frankfurt (6,189 km on the sphere) and back, the B747 at 11000 m and Mach
0.85, through the synthetic jet stream spread over the North Atlantic (0.25 deg, as GFS;
20-75 N, 90 W-30 E; 6 levels, 3 times 6 h apart; ``weather.synthetic.jet_stream_arrays``).
Per direction: the search alone (``route_search.optimal_track``: corridor, dynamic
programming, candidates, Newton) and the great-circle plan of the same request flown by the
rotating_sphere equations (what a route plan adds to the search), median of repeats after a
warm-up. Target: the search and the flown plan within 100 ms. Context: opentop (OpenAP's
optimiser, CasADi/IPOPT collocation on a plane, calm air) measured on this machine as issue 17
quotes it: A320 Zagreb-London 2.4 s (level and Mach fixed), 3.2 s free; B744 New York-London
48 s fixed, 304 s free (a worse local optimum than the fixed solve).
"""

import benchlib

REPEATS = 30
ORIGIN = (40.6413, -73.7781)          # JFK
DESTINATION = (50.0379, 8.5622)       # FRA
AREA_DEG = (20.0, 75.0, -90.0, 30.0)
#: opentop's figures of issue 17 (s): fixed level and Mach, and free.
OPENTOP_S = {'a320_zagreb_london': {'fixed': 2.4, 'free': 3.2},
             'b744_new_york_london': {'fixed': 48.0, 'free': 304.0}}


def _field():
    from cruise_planner.physics import WeatherField
    from cruise_planner.weather.synthetic import jet_stream_arrays
    return WeatherField(**jet_stream_arrays(0.25, AREA_DEG, (0.0, 6.0, 12.0)),
                        name='atlantic_jet')


def run(profile=False):
    """Measure; return the results dict."""
    from cruise_planner.physics import plan
    from cruise_planner.physics.planner import kernel_parameters
    from cruise_planner.physics.route_search import optimal_track
    aircraft = benchlib.aircraft()
    settings = benchlib.settings()
    field = _field()
    results = {'route_km': benchlib.great_circle_km(ORIGIN, DESTINATION),
               'field_mib': field.nbytes / 2 ** 20, 'opentop_s': OPENTOP_S, 'directions': {}}
    cases = {}
    for name, (origin, destination) in (('eastbound', (ORIGIN, DESTINATION)),
                                        ('westbound', (DESTINATION, ORIGIN))):
        request = benchlib.route_request(origin, destination, models=('rotating_sphere',),
                                         mach=0.85, weather_id=field.name)
        params, tables = kernel_parameters(request, aircraft, 'rotating_sphere', settings,
                                           weather=field)

        def search(params=params, tables=tables, request=request):
            return optimal_track(params, tables, (request.origin_latitude_deg,
                                                  request.origin_longitude_deg),
                                 (request.destination_latitude_deg,
                                  request.destination_longitude_deg), request.mass_kg,
                                 'time', weather=field)

        def flight(request=request):
            return plan(request, aircraft, settings, weather=field, replays=False)

        cases[name] = (search, flight)
    for name, (search, flight) in cases.items():
        search_s = benchlib.time_calls(search, REPEATS)
        flight_s = benchlib.time_calls(flight, REPEATS)
        total = [a + b for a, b in zip(search_s, flight_s)]
        track = search()
        flown = flight().models[0].summary
        results['directions'][name] = {
            'search_ms': benchlib.scaled(benchlib.stats(search_s), 1e3),
            'flight_ms': benchlib.scaled(benchlib.stats(flight_s), 1e3),
            'total_ms': benchlib.scaled(benchlib.stats(total), 1e3),
            'waypoints': track.waypoint_count, 'newton_steps': track.iterations,
            'predicted_time_s': track.time_s,
            'predicted_great_circle_time_s': track.great_circle_time_s,
            'predicted_saving_s': track.great_circle_time_s - track.time_s,
            'flown_great_circle_time_s': flown.flight_time_s,
        }
    results['worst_total_ms'] = max(d['total_ms']['median']
                                    for d in results['directions'].values())
    if profile or not benchlib.target_met('12', results['worst_total_ms']):
        results['profile'] = benchlib.profile_text(cases['westbound'][0], repeats=20)
    return results


def main():
    """Run as a program: --json PATH writes the results."""
    benchlib.run_as_program(run, __doc__)


if __name__ == '__main__':
    main()
