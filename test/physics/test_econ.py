# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
ECON Mach (physics.econ) against maximum-range Machs found here by brute force.

At CI 0 in calm air ECON is the Mach of the greatest specific range (ground metres per kg):
the tests find it by scanning Mach finely with the aircraft model's own fuel flow (the seed
B747's polar and TSFC through the performance kernels, and its closed form; the a320 through
OpenAP's own ``FuelFlow.enroute`` with wave drag). Then: ECON rises with the cost index and
stops at MMO - 0.02; a headwind at CI > 0 makes it faster; it is smooth in the state.
"""

import math
import warnings

from cruise_planner import fleet
from cruise_planner.physics import econ
from cruise_planner.physics import layout as L
from cruise_planner.physics.atmosphere import geopotential_altitude_m
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.atmosphere import STANDARD_GRAVITY_MPS2
from cruise_planner.physics.performance import drag_coefficient_at
from cruise_planner.physics.performance import fuel_flow_at
from cruise_planner.physics.performance import thrust_available_at
import numpy as np
import pytest

KT, FT = 0.514444, 0.3048           # openap.aero's knot and foot
#: The scan's Mach step: ten times finer than the tolerance.
SCAN_STEP = 0.0005
TOLERANCE = 0.005


def scan_max_range_mach(fuel_flow_of_mach, sound_speed_mps, top_mach):
    """Return the Mach of the least fuel per metre (fuel flow / TAS) on a fine scan."""
    machs = np.arange(econ.ECON_MACH_MIN, top_mach + 1e-12, SCAN_STEP)
    fuel_per_m = [fuel_flow_of_mach(m) / (m * sound_speed_mps) for m in machs]
    return float(machs[int(np.argmin(fuel_per_m))])


def seed_fuel_flow(p, mass_kg, altitude_m):
    """Return the seed's fuel flow of level flight against Mach, from the model's kernels."""
    _, _, density, sound_speed = isa_state(altitude_m)

    def fuel_flow(mach):
        q_area = 0.5 * density * (mach * sound_speed) ** 2 * p[L.P_AREA]
        drag = q_area * drag_coefficient_at(mass_kg * STANDARD_GRAVITY_MPS2 / q_area, mach, p)
        return fuel_flow_at(drag, mach, altitude_m, p)
    return fuel_flow, sound_speed


@pytest.mark.parametrize('mass_kg, altitude_m', [(283175.7, 11000.0), (250000.0, 10000.0)])
def test_seed_ci0_is_the_maximum_range_mach_of_the_scan_and_of_the_closed_form(
        b747, mass_kg, altitude_m):
    p = econ.aircraft_parameters(b747)
    fuel_flow, sound_speed = seed_fuel_flow(p, mass_kg, altitude_m)
    scanned = scan_max_range_mach(fuel_flow, sound_speed, b747.maximum_operating_mach - 0.02)
    point = econ.econ_cruise(b747, mass_kg, altitude_m, 0.0)
    assert point.mach == pytest.approx(scanned, abs=TOLERANCE)
    # Parabolic polar, constant TSFC: the least D/V is at CL = sqrt(CD0 / (3 K)).
    data = b747.performance
    cl = math.sqrt(data.cd_min / (3.0 * data.induced_drag_factor))
    _, _, density, _ = isa_state(altitude_m)
    airspeed = math.sqrt(2.0 * mass_kg * STANDARD_GRAVITY_MPS2
                         / (density * b747.reference_area_m2 * cl))
    assert scanned < b747.maximum_operating_mach - 0.03          # an interior optimum
    assert point.mach == pytest.approx(airspeed / sound_speed, abs=TOLERANCE)


def test_a320_ci0_is_the_maximum_range_mach_of_openaps_own_fuel_flow():
    openap = pytest.importorskip('openap')
    aircraft = fleet.load_aircraft('a320')
    with warnings.catch_warnings():
        warnings.simplefilter('ignore')
        model = openap.FuelFlow('a320')
        model.drag = openap.Drag('a320', wave_drag=True)
    for mass_kg, altitude_m in ((56760.0, 10000.0), (49000.0, 9000.0), (74000.0, 8000.0)):
        _, _, _, sound_speed = isa_state(altitude_m)
        altitude_ft = geopotential_altitude_m(altitude_m) / FT

        def fuel_flow(mach):
            return float(model.enroute(mass_kg, mach * sound_speed / KT, altitude_ft))
        scanned = scan_max_range_mach(fuel_flow, sound_speed,
                                      aircraft.maximum_operating_mach - 0.02)
        point = econ.econ_cruise(aircraft, mass_kg, altitude_m, 0.0)
        assert scanned < aircraft.maximum_operating_mach - 0.03
        assert point.mach == pytest.approx(scanned, abs=TOLERANCE), (mass_kg, altitude_m)


#: (type, mass kg, altitude m, cost indices kg/min): ECON rises with CI up to MMO - 0.02.
RISING = [('b747', 283175.7, 10000.0, (0.0, 5.0, 10.0, 20.0, 30.0, 60.0, 100.0, 999.0)),
          ('a320', 50000.0, 9000.0, (0.0, 2.0, 5.0, 10.0, 20.0, 999.0))]


@pytest.mark.parametrize('name, mass_kg, altitude_m, indices', RISING)
def test_mach_rises_with_the_cost_index_and_stops_at_mmo_less_002(
        name, mass_kg, altitude_m, indices):
    aircraft = fleet.load_aircraft(name)
    p = econ.aircraft_parameters(aircraft)
    top = aircraft.maximum_operating_mach - 0.02
    # The thrust holds level flight at MMO - 0.02 here (so MMO, not thrust, is the bound).
    _, pressure, density, sound_speed = isa_state(altitude_m)
    q_area = 0.5 * density * (top * sound_speed) ** 2 * p[L.P_AREA]
    drag = q_area * drag_coefficient_at(mass_kg * STANDARD_GRAVITY_MPS2 / q_area, top, p)
    assert drag < 0.97 * thrust_available_at(pressure, density, top, altitude_m, p)
    machs = [econ.econ_cruise(aircraft, mass_kg, altitude_m, ci).mach for ci in indices]
    assert machs[0] < top - 0.05
    for low, high in zip(machs, machs[1:]):
        assert high > low + 1e-3 if low < top - 1e-3 else high == pytest.approx(top, abs=1e-4)
    assert machs[-1] == pytest.approx(top, abs=1e-4)
    assert max(machs) <= top + 1e-9


def test_thrust_limit_bounds_econ_below_mmo():
    # The a359 at its reference mass at 10 km: the drag of level flight reaches the thrust
    # available less the 3 % reserve below MMO - 0.02.
    aircraft = fleet.load_aircraft('a359')
    mass_kg, altitude_m = aircraft.reference_mass_kg, 10000.0
    p = econ.aircraft_parameters(aircraft)
    _, pressure, density, sound_speed = isa_state(altitude_m)

    def margin(mach):
        q_area = 0.5 * density * (mach * sound_speed) ** 2 * p[L.P_AREA]
        drag = q_area * drag_coefficient_at(mass_kg * STANDARD_GRAVITY_MPS2 / q_area, mach, p)
        return 0.97 * thrust_available_at(pressure, density, mach, altitude_m, p) - drag
    machs = np.arange(0.5, aircraft.maximum_operating_mach - 0.02, 1e-4)
    feasible = machs[[margin(m) >= 0.0 for m in machs]]
    assert feasible.size and feasible.max() < aircraft.maximum_operating_mach - 0.025
    point = econ.econ_cruise(aircraft, mass_kg, altitude_m, 999.0)
    assert point.mach == pytest.approx(feasible.max(), abs=2e-4)
    assert point.mach_limit == pytest.approx(feasible.max(), abs=2e-4)


#: (type, mass kg, altitude m, cost index kg/min) below ECON's bounds in calm air.
WINDY = [('b747', 283175.7, 10000.0, 20.0), ('a320', 50000.0, 9000.0, 5.0),
         ('a359', 197440.0, 10000.0, 20.0)]


@pytest.mark.parametrize('name, mass_kg, altitude_m, cost_index', WINDY)
def test_headwind_at_ci_above_zero_flies_faster_than_calm_air(
        name, mass_kg, altitude_m, cost_index):
    aircraft = fleet.load_aircraft(name)
    calm = econ.econ_cruise(aircraft, mass_kg, altitude_m, cost_index)
    head = econ.econ_cruise(aircraft, mass_kg, altitude_m, cost_index, wind_along_mps=-40.0)
    tail = econ.econ_cruise(aircraft, mass_kg, altitude_m, cost_index, wind_along_mps=40.0)
    assert head.mach > calm.mach + 0.002
    assert tail.mach < calm.mach - 0.002
    # The cost of the chosen Mach is the least of a fine scan at that wind.
    p = econ.aircraft_parameters(aircraft)
    _, pressure, density, sound_speed = isa_state(altitude_m)
    for point, wind in ((calm, 0.0), (head, -40.0), (tail, 40.0)):
        costs = [econ.cruise_cost_at_mach(m, mass_kg, altitude_m, pressure, density,
                                          sound_speed, STANDARD_GRAVITY_MPS2, wind, 0.0,
                                          cost_index / 60.0, p)
                 for m in np.arange(0.5, point.mach_limit, 1e-3)]
        assert point.cost_kg_per_m <= min(costs) * (1.0 + 1e-9)


def test_econ_is_smooth_in_the_mass():
    # Small changes of the state move the Mach by little (no jump of the coarse grid).
    aircraft = fleet.load_aircraft('a359')
    p = econ.aircraft_parameters(aircraft)
    _, pressure, density, sound_speed = isa_state(11000.0)
    masses = np.arange(150000.0, 200000.0, 10.0)
    machs = np.array([econ.econ_mach_at(m, 11000.0, pressure, density, sound_speed,
                                        STANDARD_GRAVITY_MPS2, -20.0, 10.0, 0.2, p)
                      for m in masses])
    assert machs[-1] - machs[0] > 0.03            # it does change with the mass
    assert np.max(np.abs(np.diff(machs))) < 1e-4
