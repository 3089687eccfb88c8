# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 4: accuracy of the planner and of the seed's method against a converged run.

Converged run, per Earth model: the adaptive integrator (scipy DOP853) with rtol tightened
1e-10 -> 1e-11 -> 1e-12 -> 1e-13 until the arrival point moves less than 1 mm between two
steps of the tightening; the tighter run is the reference. Errors of the planner at its
defaults (RK4, 15 s steps, 30 s samples) and of the seed's method (scalar RK4, dt = 1 s):
arrival position (straight-line distance, m), flight time (s) and fuel burned (kg). Context:
the planner with rk4_max_step_s = 30 s (one step per sample).
"""

import dataclasses

import benchlib

RTOLS = (1e-10, 1e-11, 1e-12, 1e-13)
CONVERGED_M = 1e-3
MODELS = ('flat', 'rotating_sphere')


def _arrival(summary):
    return (summary.arrival_latitude_deg, summary.arrival_longitude_deg,
            summary.arrival_altitude_m)


def converged(request, aircraft, settings, model):
    """Return (Summary of the converged run, its rtol, [(rtol, arrival shift m), ...])."""
    from cruise_planner.physics import plan
    adaptive = dataclasses.replace(request, earth_models=(model,), integrator='adaptive')
    previous, shifts = None, []
    for rtol in RTOLS:
        summary = plan(adaptive, aircraft,
                       dataclasses.replace(settings, adaptive_rtol=rtol)).models[0].summary
        if previous is not None:
            shift = benchlib.position_error_m(*_arrival(previous), *_arrival(summary))
            shifts.append((rtol, shift))
            if shift < CONVERGED_M:
                return summary, rtol, shifts
        previous = summary
    return summary, None, shifts


def errors(lat_deg, lon_deg, alt_m, time_s, fuel_kg, reference):
    """Return the arrival, flight-time and fuel errors of a flight against a Summary."""
    return {'arrival_m': benchlib.position_error_m(lat_deg, lon_deg, alt_m,
                                                   *_arrival(reference)),
            'flight_time_s': time_s - reference.flight_time_s,
            'fuel_kg': fuel_kg - reference.fuel_burned_kg}


def run(profile=False):
    """Measure; return the results dict."""
    from cruise_planner.config import load_planner_defaults
    from cruise_planner.physics import PlannerSettings
    from cruise_planner.physics import plan
    import seed_method
    aircraft = benchlib.aircraft()
    settings = PlannerSettings.from_parameters(load_planner_defaults())
    request = benchlib.zagreb_london_request(MODELS)
    ours = plan(request, aircraft, settings)
    coarse = plan(request, aircraft, dataclasses.replace(settings, rk4_max_step_s=30.0))
    results = {'route': 'zagreb_london', 'models': {}}
    for model in MODELS:
        reference, rtol, shifts = converged(request, aircraft, settings, model)
        o = ours.model(model).summary
        c = coarse.model(model).summary
        s = seed_method.seed_flight(request, aircraft, model, settings)
        results['models'][model] = {
            'converged_rtol': rtol, 'rtol_arrival_shifts_m': shifts,
            'converged_flight_time_s': reference.flight_time_s,
            'converged_fuel_kg': reference.fuel_burned_kg,
            'planner': errors(*_arrival(o), o.flight_time_s, o.fuel_burned_kg, reference),
            'planner_30s_step': errors(*_arrival(c), c.flight_time_s, c.fuel_burned_kg,
                                       reference),
            'seed_method': errors(s['arrival_latitude_deg'], s['arrival_longitude_deg'],
                                  s['arrival_altitude_m'], s['flight_time_s'],
                                  s['fuel_burned_kg'], reference)}
    return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
