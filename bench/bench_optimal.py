# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 13 (issue 17): one least-time optimisation of a 6,190 km route, with the plan flown.

New York JFK - Frankfurt (6,189 km on the sphere) and back, the B747 at 11000 m and Mach
0.85, through the synthetic jet stream spread over the North Atlantic (0.25 deg, as GFS;
20-75 N, 90 W-30 E; 6 levels, 3 times 6 h apart; ``weather.synthetic.jet_stream_arrays``).
Per direction, the whole of ``physics.plan`` with ``route_objective='time'`` (rotating_sphere):
the search, the track flown as a route through its waypoints, and the great circle flown
through the same field for the saving; and its parts timed alone: the search
(``route_search.optimal_track``), the flight along the track (the plan of the request it
returns, through its waypoints) and the great-circle flight. Median of repeats after a
warm-up. Target: the whole plan within 100 ms. Context: opentop (OpenAP's optimiser,
CasADi/IPOPT collocation on a plane, calm air) measured on this machine as issue 17 quotes it:
A320 Zagreb-London 2.4 s (level and Mach fixed), 3.2 s free; B744 New York-London 48 s fixed,
304 s free (a worse local optimum than the fixed solve).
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
    from dataclasses import replace
    from cruise_planner.physics import plan
    from cruise_planner.physics.packing import kernel_parameters
    from cruise_planner.physics.route_search import optimal_track
    aircraft = benchlib.aircraft()
    settings = benchlib.settings()
    field = _field()
    results = {'route_km': benchlib.great_circle_km(ORIGIN, DESTINATION),
               'field_mib': field.nbytes / 2 ** 20, 'opentop_s': OPENTOP_S, 'directions': {}}
    cases = {}
    for name, (origin, destination) in (('eastbound', (ORIGIN, DESTINATION)),
                                        ('westbound', (DESTINATION, ORIGIN))):
        direct = benchlib.route_request(origin, destination, models=('rotating_sphere',),
                                        mach=0.85, weather_id=field.name)
        optimized = replace(direct, route_objective='time')
        flown_request = plan(optimized, aircraft, settings, weather=field,
                             replays=False).request
        params, tables = kernel_parameters(direct, aircraft, 'rotating_sphere', settings,
                                           weather=field)

        def whole(request=optimized):
            return plan(request, aircraft, settings, weather=field, replays=False)

        def search(params=params, tables=tables, request=direct):
            return optimal_track(params, tables, (request.origin_latitude_deg,
                                                  request.origin_longitude_deg),
                                 (request.destination_latitude_deg,
                                  request.destination_longitude_deg), request.mass_kg,
                                 'time', weather=field)

        def track_flight(request=flown_request):
            return plan(request, aircraft, settings, weather=field, replays=False)

        def great_circle_flight(request=direct):
            return plan(request, aircraft, settings, weather=field, replays=False)

        cases[name] = (whole, search, track_flight, great_circle_flight)
    for name, (whole, search, track_flight, great_circle_flight) in cases.items():
        timed = {part: benchlib.time_calls(call, REPEATS) for part, call in (
            ('whole', whole), ('search', search), ('track_flight', track_flight),
            ('great_circle_flight', great_circle_flight))}
        track = search()
        result = whole()
        optimized = result.optimized
        results['directions'][name] = {
            **{f'{part}_ms': benchlib.scaled(benchlib.stats(times), 1e3)
               for part, times in timed.items()},
            'waypoints': len(optimized.waypoints), 'newton_steps': track.iterations,
            'flown_time_s': result.models[0].summary.flight_time_s,
            'flown_great_circle_time_s': optimized.great_circle_time_s,
            'saving_s': optimized.saving_s, 'saving_kg': optimized.saving_kg,
            'predicted_saving_s': track.great_circle_time_s - track.time_s,
        }
    results['worst_total_ms'] = max(d['whole_ms']['median']
                                    for d in results['directions'].values())
    if profile or not benchlib.target_met('13', results['worst_total_ms']):
        results['profile'] = benchlib.profile_text(cases['westbound'][0], repeats=20)
    return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
