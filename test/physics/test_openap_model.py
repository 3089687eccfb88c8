# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The compiled OpenAP branch against OpenAP's own functions (openap 2.6.2), for every type.

Each condition is posed to both in their own units: here a geometric altitude (m), Mach and
mass; to OpenAP the geopotential (pressure) altitude in ft, the true airspeed in kt and the
mass, since OpenAP's atmosphere takes geopotential height. OpenAP's level-flight lift is
m g0, so the kernels are given CL = m g0 / (q S) too. OpenAP's FuelFlow.enroute uses a Drag
without wave drag; the kernels model it (``Drag(ac, wave_drag=True)``), so enroute is checked
with that drag put in, and as it ships at conditions below the critical Mach (no wave drag).
"""

import itertools
import math
import warnings

from cruise_planner import fleet
from cruise_planner.physics import layout as L
from cruise_planner.physics.atmosphere import geopotential_altitude_m
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.openap_model import critical_mach
from cruise_planner.physics.performance import drag_coefficient_at
from cruise_planner.physics.performance import fuel_flow_at
from cruise_planner.physics.performance import pack_aircraft
from cruise_planner.physics.performance import thrust_available_at
from cruise_planner.physics.performance import trim_at
import numpy as np
import pytest

openap = pytest.importorskip('openap')

KT, FT, FPM, G0 = 0.514444, 0.3048, 0.00508, 9.80665     # OpenAP's units (openap.aero)
OPENAP_TYPES = [a.name for a in fleet.fleet().listing() if a.source == 'openap']


def openap_models(code):
    """Return OpenAP's (Drag with wave drag, Thrust, FuelFlow with that drag, FuelFlow)."""
    with warnings.catch_warnings():
        warnings.simplefilter('ignore')          # "Wave drag is experimental"
        drag = openap.Drag(code, wave_drag=True)
        with_wave = openap.FuelFlow(code)
        with_wave.drag = drag
        return drag, openap.Thrust(code), with_wave, openap.FuelFlow(code)


def conditions(aircraft):
    """Return at least 10 cruise conditions of a type: (mass kg, geometric altitude m, Mach)."""
    masses = [aircraft.operating_empty_mass_kg + f * (aircraft.maximum_takeoff_mass_kg
                                                      - aircraft.operating_empty_mass_kg)
              for f in (0.15, 0.4, 0.7)]
    top = min(aircraft.ceiling_m, 12000.0)
    altitudes = [8000.0, 10000.0, top]
    typical = aircraft.typical_cruise_mach
    machs = [typical - 0.15, typical - 0.06, typical,
             min(aircraft.maximum_operating_mach, typical + 0.04)]
    return list(itertools.product(masses, altitudes, machs))


def ours(aircraft, mass_kg, altitude_m, mach):
    """Return (CL, drag N, thrust available N, fuel flow kg/s at thrust = drag) of the kernels."""
    p = pack_aircraft(np.zeros(L.PARAMETER_SIZE), aircraft)
    _, pressure, density, sound_speed = isa_state(altitude_m)
    q_s = 0.5 * density * (mach * sound_speed) ** 2 * aircraft.reference_area_m2
    cl = mass_kg * G0 / q_s
    drag = q_s * drag_coefficient_at(cl, mach, p)
    return (cl, drag, thrust_available_at(pressure, density, mach, altitude_m, p),
            fuel_flow_at(drag, mach, altitude_m, p))


def openap_inputs(altitude_m, mach):
    """Return OpenAP's (tas kt, altitude ft) of a geometric altitude and Mach."""
    return (mach * isa_state(altitude_m)[3] / KT, geopotential_altitude_m(altitude_m) / FT)


@pytest.mark.parametrize('code', OPENAP_TYPES)
def test_drag_fuel_flow_and_thrust_equal_openap(code):
    aircraft = fleet.aircraft_named(code)
    drag_model, thrust_model, fuel_with_wave, fuel_as_shipped = openap_models(code)
    cases = conditions(aircraft)
    assert len(cases) >= 10
    below_critical = 0
    for mass, altitude, mach in cases:
        cl, drag, thrust, fuel = ours(aircraft, mass, altitude, mach)
        tas_kt, alt_ft = openap_inputs(altitude, mach)
        assert drag == pytest.approx(float(drag_model.clean(mass, tas_kt, alt_ft)), rel=5e-3)
        assert fuel == pytest.approx(
            float(fuel_with_wave.enroute(mass, tas_kt, alt_ft, vs=0)), rel=1e-2)
        assert thrust == pytest.approx(float(thrust_model.cruise(tas_kt, alt_ft)), rel=5e-3)
        p = pack_aircraft(np.zeros(L.PARAMETER_SIZE), aircraft)
        if mach < critical_mach(cl, p[L.P_CRITICAL_MACH_BASE], p[L.P_CRITICAL_MACH_SLOPE]):
            below_critical += 1
            assert fuel == pytest.approx(
                float(fuel_as_shipped.enroute(mass, tas_kt, alt_ft, vs=0)), rel=1e-2)
    assert below_critical >= 3         # the slowest conditions at least: no wave drag there


@pytest.mark.parametrize('code', ['a320', 'b744', 'a359', 'b77w', 'e190'])
def test_thrust_model_segments_equal_openap(code):
    # Below 10,000 ft, between 10,000 and 30,000 ft, above 30,000 ft (Bartel and Young).
    aircraft = fleet.aircraft_named(code)
    _, thrust_model, _, _ = openap_models(code)
    for altitude, mach in ((1500.0, 0.35), (2900.0, 0.45), (6000.0, 0.6), (8500.0, 0.7),
                           (9500.0, 0.78), (11500.0, 0.8)):
        _, _, thrust, _ = ours(aircraft, aircraft.reference_mass_kg, altitude, mach)
        assert thrust == pytest.approx(float(thrust_model.cruise(*openap_inputs(altitude,
                                                                                mach))),
                                       rel=5e-3)


@pytest.mark.parametrize('code', OPENAP_TYPES)
def test_fuel_flow_over_the_whole_thrust_range_equals_openap(code):
    # at_thrust with its soft limits: idle, cruise, climb and past the rated thrust.
    aircraft = fleet.aircraft_named(code)
    _, _, fuel_model, _ = openap_models(code)
    p = pack_aircraft(np.zeros(L.PARAMETER_SIZE), aircraft)
    rated = aircraft.engine_count * aircraft.performance.engine_max_thrust_n
    for fraction in (0.0, 0.02, 0.05, 0.2, 0.5, 0.9, 1.1, 1.3, 3.0):
        assert fuel_flow_at(fraction * rated, 0.8, 11000.0, p) == pytest.approx(
            float(fuel_model.at_thrust(fraction * rated)), rel=1e-9)


@pytest.mark.parametrize('code', OPENAP_TYPES)
def test_data_equal_openap(code):
    """Limits, engines, polar and the thrust and fuel references as OpenAP's objects hold them."""
    aircraft = fleet.aircraft_named(code)
    data = openap.prop.aircraft(code)
    drag_model, thrust_model, fuel_model, _ = openap_models(code)
    assert (aircraft.maximum_takeoff_mass_kg, aircraft.operating_empty_mass_kg,
            aircraft.maximum_operating_mach, aircraft.ceiling_m) == (
        data['limits']['MTOW'], data['limits']['OEW'], data['limits']['MMO'],
        data['limits']['ceiling'])
    assert aircraft.reference_area_m2 == data['wing']['area']
    assert aircraft.engine_name == data['engine']['default']
    assert aircraft.engine_count == thrust_model.eng_number
    performance = aircraft.performance
    assert (performance.cd0, performance.induced_drag_factor) == (
        drag_model.polar['clean']['cd0'], drag_model.polar['clean']['k'])
    assert performance.engine_max_thrust_n == thrust_model.eng_max_thrust
    assert performance.engine_cruise_thrust_n == pytest.approx(thrust_model.eng_cruise_thrust)
    assert performance.thrust_reference_mach == thrust_model.cruise_mach
    assert performance.thrust_reference_altitude_m == pytest.approx(thrust_model.cruise_alt * FT)
    x = np.linspace(0.03, 1.2, 7)
    ours_per_engine = performance.fuel_scale * (
        performance.fuel_c1 - np.exp(-performance.fuel_c2 * (
            x * np.exp(performance.fuel_c3 * x) - np.log(performance.fuel_c1)
            / performance.fuel_c2)))
    assert ours_per_engine == pytest.approx(fuel_model.func_fuel(x), rel=1e-12)
    assert (aircraft.operating_empty_mass_kg < aircraft.reference_mass_kg
            < aircraft.maximum_takeoff_mass_kg)


def datcom_lift_slope(mach, span_m, area_m2, sweep_deg, eta=0.95):
    """Return Raymer's eq. 12.6 lift slope (1/rad), without the exposed-area factors."""
    aspect = span_m ** 2 / area_m2
    beta2 = 1.0 - mach ** 2
    tan_sweep = math.tan(math.radians(sweep_deg))
    return 2 * math.pi * aspect / (2 + math.sqrt(
        4 + aspect ** 2 * beta2 / eta ** 2 * (1 + tan_sweep ** 2 / beta2)))


@pytest.mark.parametrize('code', ['a320', 'b744', 'c550'])
def test_trim_is_cl_over_the_datcom_slope_and_no_elevator(code):
    aircraft = fleet.aircraft_named(code)
    wing = openap.prop.aircraft(code)['wing']
    p = pack_aircraft(np.zeros(L.PARAMETER_SIZE), aircraft)
    for cl, mach in ((0.3, 0.5), (0.5, 0.78), (0.6, 0.85)):
        alpha, elevator = trim_at(cl, mach, p)
        assert alpha == pytest.approx(cl / datcom_lift_slope(mach, wing['span'], wing['area'],
                                                             wing['sweep']), rel=1e-12)
        assert math.isnan(elevator)
