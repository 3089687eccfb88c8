# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The fast path (compiled RK4) against the reference path: speed never changes results.

Reference: scipy's DOP853 at rtol 1e-12 on the same equations; and the same kernel run by
the Python interpreter (NUMBA_DISABLE_JIT=1 in a subprocess) against the compiled one.
Stated tolerance of the fast path at its defaults (30 s steps): 1 m in position, 1 ms in
time, 0.01 kg in fuel, 1e-5 rad (0.0006 deg) in angles along the whole trajectory.
"""

import dataclasses
import json

from cruise_planner.fleet import load_aircraft
from cruise_planner.physics import layout as L
from cruise_planner.physics import plan
from cruise_planner.testing.interpreted import compiled_and_interpreted
from cruise_planner.testing.interpreted import KERNEL_SCRIPT
import numpy as np
import pytest


def with_aircraft(request, name):
    """Return the request flown by another aircraft: its reference mass and typical cruise."""
    if name == request.aircraft:
        return request
    aircraft = load_aircraft(name)
    return dataclasses.replace(request, aircraft=aircraft.name,
                               mass_kg=aircraft.reference_mass_kg,
                               cruise_altitude_m=aircraft.typical_cruise_altitude_m,
                               mach=aircraft.typical_cruise_mach)


@pytest.mark.parametrize('aircraft_id', ['b747', 'a359'])
@pytest.mark.parametrize('wind', [(0.0, 0.0), (35.0, -15.0)])
def test_rk4_equals_dop853(zagreb_london, wind, settings, aircraft_id):
    request = dataclasses.replace(
        with_aircraft(zagreb_london, aircraft_id),
        earth_models=('flat', 'sphere', 'rotating_sphere', 'rotating_ellipsoid'),
        wind_east_mps=wind[0], wind_north_mps=wind[1])
    aircraft = load_aircraft(aircraft_id)
    fast = plan(request, aircraft, settings, replays=False)
    reference = plan(dataclasses.replace(request, integrator='adaptive'), aircraft,
                     dataclasses.replace(settings, adaptive_rtol=1e-12), replays=False)
    for f, r in zip(fast.models, reference.models):
        ft, rt = f.trajectory, r.trajectory
        assert len(ft) == len(rt)
        assert ft.time_s[-1] == pytest.approx(rt.time_s[-1], abs=1e-3)
        position_error = 6371e3 * np.radians(np.hypot(
            ft.latitude_deg - rt.latitude_deg,
            (ft.longitude_deg - rt.longitude_deg) * np.cos(np.radians(rt.latitude_deg))))
        assert np.max(position_error) < 1.0, f.earth_model
        assert np.max(np.abs(ft.mass_kg - rt.mass_kg)) < 0.01
        for name in ('bank_angle_rad', 'course_rad', 'heading_rad', 'flight_path_angle_rad'):
            assert np.max(np.abs(getattr(ft, name) - getattr(rt, name))) < 1e-5, name


_INTERPRETED = KERNEL_SCRIPT + r"""
for model in request.earth_models:
    p, tables = kernel_parameters(request, load_aircraft(request.aircraft), model, settings)
    y = initial_state(request, p)
    y[L.LATITUDE] += 0.01; y[L.COURSE] += 0.02; y[L.GAMMA] = 0.001; y[L.ALTITUDE] += 30
    dydt, aux = np.empty(L.STATE_SIZE), np.empty(L.AUX_SIZE)
    evaluate(y, p, tables, dydt, aux)
    out.append(np.concatenate([dydt, aux]).tolist())
    if model == 'rotating_ellipsoid':
        # The replay's open loop: a control history read at y[TIME].
        history = np.array([0.0, 30.0, 45.0, 2.1e5, 2.2e5, 2.3e5, 0.45, 0.44, 0.43,
                            -0.003, -0.002, -0.001])
        p[L.P_CONTROLS] = L.CONTROLS_HISTORY
        p[L.P_HISTORY_OFFSET], p[L.P_HISTORY_COUNT] = tables[L.PLAN].size, 3
        p[L.P_HISTORY_INTERVAL], p[L.P_HISTORY_END_TIME] = 30.0, 45.0
        y[L.TIME] = 37.5
        evaluate(y, p, L.kernel_tables(np.concatenate([tables[L.PLAN], history]),
                                       tables[L.FIELD]), dydt, aux)
        out.append(np.concatenate([dydt, aux]).tolist())
print(json.dumps(out))
"""


@pytest.mark.parametrize('aircraft_id', ['b747', 'a359'])
def test_compiled_kernel_equals_interpreted_python(zagreb_london, aircraft_id):
    request = dataclasses.replace(
        with_aircraft(zagreb_london, aircraft_id),
        earth_models=('flat', 'sphere', 'rotating_sphere', 'rotating_ellipsoid'),
        wind_east_mps=20.0)
    argument = json.dumps(dataclasses.asdict(request))
    compiled, interpreted = compiled_and_interpreted(_INTERPRETED, argument)
    # The elevator of an OpenAP type is NaN by design (no pitching-moment data).
    elevator = L.STATE_SIZE + L.AUX_ELEVATOR
    assert np.isfinite(np.delete(compiled, elevator, axis=1)).all()
    assert np.isnan(compiled[:, elevator]).all() == (aircraft_id != 'b747')
    assert compiled == pytest.approx(interpreted, rel=1e-12, abs=1e-15, nan_ok=True)
