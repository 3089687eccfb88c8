# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The complete flight's shortcuts keep its answer: the alternate read from its line, not flown.

After two flights of the alternate the mass iteration reads the alternate's fuel from the
straight line through them (``complete_flight.ALTERNATE_LINEAR_SPAN_KG``). Against the same
plan with the alternate flown at every iteration (the span set below zero), the fuel plan
agrees within a small part of the mass closure's 0.5 kg, the masses still close, and the
alternate is flown fewer times.
"""

from cruise_planner import fleet
from cruise_planner.physics import plan
from cruise_planner.physics import RouteRequest
import cruise_planner.physics.complete_flight as complete_flight
from cruise_planner.physics.whole_flight_request import Alternate
from cruise_planner.physics.whole_flight_request import WholeFlightRequest
import pytest

GATWICK_EGKK = Alternate('EGKK', 51.1481, -0.1903, 62.0)


def _planned(monkeypatch, settings, aircraft, span_kg):
    """Plan LDZA-EGLL, payload 15 t, alternate EGKK; return (fuel plan, alternate flights)."""
    flown = []
    fly = complete_flight.fly_complete

    def counting(request, *args, **kwargs):
        flown.append(request.route_id)
        return fly(request, *args, **kwargs)
    monkeypatch.setattr(complete_flight, 'fly_complete', counting)
    monkeypatch.setattr(complete_flight, 'ALTERNATE_LINEAR_SPAN_KG', span_kg)
    whole = WholeFlightRequest(origin_elevation_m=108.0, destination_elevation_m=25.0,
                               payload_kg=15000.0, alternate=GATWICK_EGKK)
    request = RouteRequest(45.7429, 16.0688, 51.4706, -0.4619,
                           aircraft.typical_cruise_altitude_m, aircraft.typical_cruise_mach,
                           aircraft.reference_mass_kg, aircraft.name, ('rotating_sphere',),
                           30.0, 'rk4', flight_profile='complete', whole_flight=whole)
    fuel = plan(request, aircraft, settings).models[0].fuel_plan
    return fuel, sum(name.endswith('_alternate') for name in flown)


@pytest.mark.parametrize('aircraft_name', ['a320', 'b747'])
def test_the_alternate_read_from_its_line_is_the_flown_one(monkeypatch, settings,
                                                           aircraft_name):
    aircraft = fleet.aircraft_named(aircraft_name)
    read, read_flights = _planned(monkeypatch, settings, aircraft,
                                  complete_flight.ALTERNATE_LINEAR_SPAN_KG)
    flown, flown_flights = _planned(monkeypatch, settings, aircraft, -1.0)
    assert flown_flights == flown.iterations
    assert read.alternate_kg == pytest.approx(flown.alternate_kg, abs=0.05)
    assert read.takeoff_mass_kg == pytest.approx(flown.takeoff_mass_kg, abs=0.5)
    assert read.block_kg == pytest.approx(flown.block_kg, abs=0.5)
    # The masses close with the line's alternate too, and it was flown less often.
    takeoff_fuel = (read.trip_kg + read.contingency_kg + read.alternate_kg
                    + read.final_reserve_kg + read.extra_kg)
    assert read.zero_fuel_mass_kg + takeoff_fuel == pytest.approx(read.takeoff_mass_kg,
                                                                  abs=0.5)
    assert read_flights < flown_flights
