# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The level rules (physics.flight_levels) against ICAO Annex 2 App. 3 table a), written out here.

- the semicircular rule's levels for eastern (000-179 deg) and western (180-359 deg) true
  tracks are the table's, FL10 to FL610; ``none`` is every 1,000 ft;
- the ceiling cuts them, the step targets are the next level of the rule (or 2,000 ft up);
- a flight level's altitude is the ISA's geometric altitude of its pressure altitude.
"""

from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.flight_levels import allowed_levels
from cruise_planner.physics.flight_levels import altitude_flight_level
from cruise_planner.physics.flight_levels import level_altitude_m
from cruise_planner.physics.flight_levels import rule_levels
from cruise_planner.physics.flight_levels import step_targets
import pytest

# ICAO Annex 2, Appendix 3, table a) (RVSM), IFR levels, as printed (FL):
EAST = [10, 30, 50, 70, 90, 110, 130, 150, 170, 190, 210, 230, 250, 270, 290, 310, 330, 350,
        370, 390, 410, 450, 490, 530, 570, 610]
WEST = [20, 40, 60, 80, 100, 120, 140, 160, 180, 200, 220, 240, 260, 280, 300, 320, 340, 360,
        380, 400, 430, 470, 510, 550, 590]
FOOT = 0.3048
POLAR_RADIUS_M = 6356766.0   # the ISA's (US Standard Atmosphere 1976) geopotential radius


@pytest.mark.parametrize('track_deg', [0.0, 45.0, 90.0, 179.9, 360.0, -181.0])
def test_eastern_semicircle_is_the_table(track_deg):
    assert rule_levels('semicircular', track_deg) == EAST


@pytest.mark.parametrize('track_deg', [180.0, 225.0, 270.0, 359.9, -1.0])
def test_western_semicircle_is_the_table(track_deg):
    assert rule_levels('semicircular', track_deg) == WEST


def test_no_rule_is_every_thousand_feet():
    assert rule_levels('none', 123.0) == list(range(10, 611, 10))
    assert rule_levels('none', 270.0) == rule_levels('none', 90.0)


def test_the_ceiling_and_the_floor_cut_the_levels():
    ceiling_m = 12600.0        # FL410 is 12,521 m geometric, FL430 13,133 m
    east = allowed_levels('semicircular', 90.0, ceiling_m, lowest_fl=290)
    assert east == [290, 310, 330, 350, 370, 390, 410]
    west = allowed_levels('semicircular', 270.0, ceiling_m, lowest_fl=290)
    assert west == [300, 320, 340, 360, 380, 400]


@pytest.mark.parametrize('rule, track, level, targets', [
    ('semicircular', 90.0, 350, [370]), ('semicircular', 90.0, 410, [450]),
    ('semicircular', 270.0, 400, [430]), ('semicircular', 270.0, 280, [300]),
    ('semicircular', 90.0, 270, [290]), ('none', 90.0, 350, [360, 370]),
    ('none', 270.0, 410, [420, 430])])
def test_step_targets(rule, track, level, targets):
    assert step_targets(rule, track, level, 20000.0) == targets


def test_no_step_above_the_ceiling():
    assert step_targets('semicircular', 90.0, 390, level_altitude_m(410) - 1.0) == []


@pytest.mark.parametrize('flight_level', [100, 290, 350, 410, 450])
def test_level_altitude_is_the_isa_pressure_altitude(flight_level):
    geopotential_m = flight_level * 100 * FOOT
    geometric_m = POLAR_RADIUS_M * geopotential_m / (POLAR_RADIUS_M - geopotential_m)
    assert level_altitude_m(flight_level) == pytest.approx(geometric_m, abs=1e-6)
    assert altitude_flight_level(geometric_m) == pytest.approx(flight_level, abs=1e-9)


def test_unknown_rule_names_the_field():
    with pytest.raises(InvalidRequest) as error:
        rule_levels('quadrantal', 90.0)
    assert error.value.field == 'level_rule'
