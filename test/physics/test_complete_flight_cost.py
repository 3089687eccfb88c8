# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The complete flight's shortcuts keep its answer, against the same plan without them.

- After two flights of the alternate the mass iteration reads the alternate's fuel from the
  straight line through them (``complete_flight.ALTERNATE_LINEAR_SPAN_KG``): against the
  alternate flown at every iteration (the span set below zero) the fuel plan agrees within a
  small part of the mass closure's 0.5 kg, the masses still close, the alternate is flown
  fewer times.
- The mass iteration's first flight keeps its first shot, its fuel corrected for the miss
  (``FIRST_FLIGHT_MAX_MISS_M``): against every flight's descent placed (set to 0) the take-off
  mass and block fuel agree within the two closures' 0.5 kg each, in fewer shots.
"""

from cruise_planner import fleet
from cruise_planner.physics import plan
from cruise_planner.physics import RouteRequest
import cruise_planner.physics.complete_flight as complete_flight
from cruise_planner.physics.whole_flight_request import Alternate
from cruise_planner.physics.whole_flight_request import WholeFlightRequest
import pytest

GATWICK_EGKK = Alternate('EGKK', 51.1481, -0.1903, 62.0)
FLY_COMPLETE = complete_flight.fly_complete


def _planned(monkeypatch, settings, aircraft, span_kg,
             first_miss_m=complete_flight.FIRST_FLIGHT_MAX_MISS_M, shots=None):
    """Plan LDZA-EGLL, payload 15 t, alternate EGKK; return (fuel plan, alternate flights)."""
    flown = []

    def counting(request, *args, **kwargs):
        flight = FLY_COMPLETE(request, *args, **kwargs)
        flown.append(request.route_id)
        if shots is not None:
            shots.append(flight.shots)
        return flight
    monkeypatch.setattr(complete_flight, 'fly_complete', counting)
    monkeypatch.setattr(complete_flight, 'ALTERNATE_LINEAR_SPAN_KG', span_kg)
    monkeypatch.setattr(complete_flight, 'FIRST_FLIGHT_MAX_MISS_M', first_miss_m)
    whole = WholeFlightRequest(origin_elevation_m=108.0, destination_elevation_m=25.0,
                               payload_kg=15000.0, alternate=GATWICK_EGKK)
    request = RouteRequest(45.7429, 16.0688, 51.4706, -0.4619,
                           aircraft.typical_cruise_altitude_m, aircraft.typical_cruise_mach,
                           aircraft.reference_mass_kg, aircraft.name, ('rotating_sphere',),
                           30.0, 'rk4', flight_profile='complete', whole_flight=whole)
    fuel = plan(request, aircraft, settings).models[0].fuel_plan
    return fuel, sum(name.endswith('_alternate') for name in flown)


def _closure_kg(fuel):
    """Return |ZFW + take-off fuel - take-off mass| of a fuel plan (kg)."""
    takeoff_fuel = (fuel.trip_kg + fuel.contingency_kg + fuel.alternate_kg
                    + fuel.final_reserve_kg + fuel.extra_kg)
    return abs(fuel.zero_fuel_mass_kg + takeoff_fuel - fuel.takeoff_mass_kg)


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
    assert _closure_kg(read) < 0.5
    assert read_flights < flown_flights


@pytest.mark.parametrize('aircraft_name', ['a320', 'b744', 'b747'])
def test_a_kept_first_shot_leaves_the_plan_as_placed_shots_do(monkeypatch, settings,
                                                              aircraft_name):
    aircraft = fleet.aircraft_named(aircraft_name)
    span = complete_flight.ALTERNATE_LINEAR_SPAN_KG
    kept_shots, placed_shots = [], []
    kept, _ = _planned(monkeypatch, settings, aircraft, span, shots=kept_shots)
    placed, _ = _planned(monkeypatch, settings, aircraft, span, 0.0, shots=placed_shots)
    assert kept.takeoff_mass_kg == pytest.approx(placed.takeoff_mass_kg, abs=1.0)
    assert kept.block_kg == pytest.approx(placed.block_kg, abs=1.0)
    assert kept.trip_kg == pytest.approx(placed.trip_kg, abs=1.0)
    assert _closure_kg(kept) < 0.5
    # Never more shots; the first flight (the trip's, flown first) in one where placing it
    # took more (the guessed top of descent misses by 1-5 km).
    assert sum(kept_shots) <= sum(placed_shots)
    if placed_shots[0] > 1:
        assert kept_shots[0] == 1 and sum(kept_shots) < sum(placed_shots)
