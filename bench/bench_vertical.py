# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 23: the vertical plan, a 6,000 km complete flight with the 4-D least-cost search.

New York (JFK) - Frankfurt (6,190 km), the B747-400 (OpenAP), payload 40 t (the take-off
mass found by the fuel plan), no cost index (the fixed Mach 0.84: ECON at the thrust limit
in the jet is not yet flyable, see docs/vertical-plan.md), ``--profile complete --levels
auto --route-objective cost`` through the synthetic Atlantic jet (0.5 deg, the complete flight's
pressure levels), rotating_sphere, 60 s samples: ``physics.plan`` as a whole (the fixed
level's lateral least-fuel search and complete flight for the comparison, the 4-D search,
the levels along its track, the chosen complete flight), and its parts (the fixed level's
plan alone). Target 23: the whole plan within 300 ms. opentop (2.7.0 on PyPI) is not
installed by the project: its figure for this case is not measured here.
"""

import benchlib

REPEATS = 5
ORIGIN = (40.6413, -73.7781)          # JFK
DESTINATION = (50.0379, 8.5622)       # FRA
AREA_DEG = (20.0, 75.0, -90.0, 30.0)
AIRCRAFT = 'b744'
PAYLOAD_KG = 40000.0
COST_INDEX = None


def _field():
    from cruise_planner.physics import WeatherField
    from cruise_planner.weather.synthetic import COMPLETE_FLIGHT_LEVELS_HPA, jet_stream_arrays
    return WeatherField(**jet_stream_arrays(0.5, AREA_DEG, (0.0, 6.0, 12.0),
                                            COMPLETE_FLIGHT_LEVELS_HPA), name='atlantic_jet')


def run(profile=False):
    """Measure; return the results dict."""
    from dataclasses import replace

    from cruise_planner import fleet
    from cruise_planner.physics import plan, RouteRequest
    from cruise_planner.physics.vertical.plan import fixed_levels
    from cruise_planner.physics.vertical.request import VerticalRequest
    from cruise_planner.physics.whole_flight_request import WholeFlightRequest
    aircraft = fleet.aircraft_named(AIRCRAFT)
    settings = benchlib.settings()
    field = _field()
    request = RouteRequest(
        *ORIGIN, *DESTINATION, 9448.8, 0.84, aircraft.reference_mass_kg, AIRCRAFT,
        ('rotating_sphere',), 60.0, 'rk4', weather_id=field.name, route_objective='cost',
        cost_index_kg_per_min=COST_INDEX, flight_profile='complete',
        whole_flight=WholeFlightRequest(payload_kg=PAYLOAD_KG),
        vertical=VerticalRequest('auto'))
    fixed = replace(fixed_levels(request), route_objective='fuel', cost_index_kg_per_min=None)

    def whole():
        return plan(request, aircraft, settings, weather=field, replays=False)

    def reference():
        return plan(fixed, aircraft, settings, weather=field, replays=False)

    timed = {part: benchlib.scaled(benchlib.stats(benchlib.time_calls(call, REPEATS)), 1e3)
             for part, call in (('whole', whole), ('fixed_level_plan', reference))}
    result = whole()
    vertical = result.vertical.as_dict()
    return {'route_km': benchlib.great_circle_km(ORIGIN, DESTINATION), 'aircraft': AIRCRAFT,
            'cost_index': COST_INDEX, 'plan_ms': timed,
            'levels': [level['flight_level'] for level in vertical['vertical_plan']['levels']],
            'cost_kg': vertical['vertical_plan']['cost_kg_equivalent'],
            'fixed_cost_kg': (vertical['fixed_level_plan'] or {}).get('cost_kg_equivalent')}


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
