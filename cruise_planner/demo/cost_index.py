# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The demo's cost-index comparison: one long flight flown at CI 0, 50 and 200 kg/min.

London Heathrow (EGLL) to New York JFK (KJFK), the A350-900 (OpenAP's a359) at 200 t, FL312, the
complete flight (climb, cruise at ECON, descent) in the rotating-ellipsoid model, planned in
process by the resolver and planner the node uses. For each cost index it prints and returns
the ECON Mach flown in the cruise (mean, min, max), the climb CAS, time, trip fuel and the
cost fuel + CI x time; each plan's cost is also evaluated at the other cost indices, which
shows that each is the cheapest at its own CI (``physics.cost_index_summary``).
"""

from typing import Any, Dict, List, TYPE_CHECKING

from cruise_planner.demo.progress import Progress, say
from cruise_planner.physics.units import KNOT_MPS

if TYPE_CHECKING:
    from cruise_planner.physics.results import ModelResult

ORIGIN, DESTINATION = 'EGLL', 'KJFK'
AIRCRAFT = 'a359'
MASS_KG = 200000.0
CRUISE_ALTITUDE_M = 9500.0
MODEL = 'rotating_ellipsoid'
COST_INDICES = (0.0, 50.0, 200.0)
#: The output sample interval (s): at most this, whatever the demo's (the complete flight's
#: 300 ft/min check at the top of climb reads the sample before it: coarser samples, an
#: earlier state, and at 300 s the CI 200 climb is found short of it).
SAMPLE_INTERVAL_S = 60.0


def fly(cost_index_kg_per_min: float, sample_interval_s: float = 0.0) -> 'ModelResult':
    """Plan the flight at one cost index (in process): its ModelResult."""
    from cruise_planner import config, fleet
    from cruise_planner.physics import plan, PlannerSettings
    from cruise_planner.resolver import RequestDefaults, RequestInputs, resolve_inputs
    from cruise_planner.resolver import WholeFlightInputs
    parameters = config.load_planner_defaults()
    defaults = RequestDefaults.from_parameters(parameters, config.load_routes()[0])
    inputs = RequestInputs(
        route_id=f'{ORIGIN.lower()}_{DESTINATION.lower()}_ci{cost_index_kg_per_min:g}',
        origin_point=ORIGIN, destination_point=DESTINATION, aircraft=AIRCRAFT,
        mass_kg=MASS_KG, cruise_altitude_m=CRUISE_ALTITUDE_M, earth_models=(MODEL,),
        sample_interval_s=min(sample_interval_s or SAMPLE_INTERVAL_S, SAMPLE_INTERVAL_S),
        whole_flight=WholeFlightInputs(flight_profile='complete'),
        cost_index_kg_per_min=cost_index_kg_per_min)
    resolved = resolve_inputs(inputs, defaults, fleet.aircraft_named)
    return plan(resolved.request, resolved.aircraft,
                PlannerSettings.from_parameters(parameters), replays=False).models[0]


def fly_and_compare(progress: Progress, sample_interval_s: float = 0.0) -> List[Dict[str, Any]]:
    """Fly the flight at each cost index, print the comparison; its rows for summary.json."""
    from cruise_planner.physics.cost_index_summary import cost_index_summary, flight_cost_kg
    rows = []
    with progress.stage(f'planning {ORIGIN}-{DESTINATION} complete, {AIRCRAFT.upper()} '
                        f'{MASS_KG / 1000:g} t, at cost index '
                        f'{", ".join(f"{ci:g}" for ci in COST_INDICES)} kg/min (in process)'):
        for ci in COST_INDICES:
            result = fly(ci, sample_interval_s)
            row = cost_index_summary(result, ci).as_dict()
            profile = result.profile        # a complete flight always has its profile
            row['climb_cas_mps'] = profile.climb_cas_mps if profile is not None else None
            row['cost_at_kg'] = {f'{other:g}': flight_cost_kg(row['fuel_kg'], row['time_s'], other)
                                 for other in COST_INDICES}
            rows.append(row)
    say(f'  Cost index, {ORIGIN}-{DESTINATION}, {AIRCRAFT.upper()}, {MODEL} '
        '(cost = fuel + CI x time, kg, at each CI):')
    say('    CI [kg/min]  ECON Mach (min-max)  climb CAS [kt]  time [min]  trip fuel [kg]  '
        + '  '.join(f'cost @CI {ci:g}' for ci in COST_INDICES))
    for row in rows:
        say(f'    {row["cost_index_kg_per_min"]:11g}  {row["cruise_mach_mean"]:.3f} '
            f'({row["cruise_mach_min"]:.3f}-{row["cruise_mach_max"]:.3f})  '
            f'{row["climb_cas_mps"] / KNOT_MPS:14.0f}  {row["time_s"] / 60:10.1f}  '
            f'{row["fuel_kg"]:14.0f}  '
            + '  '.join(f'{row["cost_at_kg"][f"{ci:g}"]:>{len(f"cost @CI {ci:g}")}.0f}'
                        for ci in COST_INDICES))
    return rows
