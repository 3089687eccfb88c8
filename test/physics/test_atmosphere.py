# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""ISA against the values tabulated in ISO 2533 / U.S. Standard Atmosphere 1976."""

from cruise_planner.physics.atmosphere import isa
from cruise_planner.physics.errors import PlanningError
import pytest

# Geometric altitude (m): temperature (K), pressure (Pa), density (kg/m^3), sound speed (m/s),
# read from the U.S. Standard Atmosphere 1976 tables (identical to ISO 2533 below 32 km).
TABLE = [
    (0.0, 288.150, 101325.0, 1.2250, 340.294),
    (5000.0, 255.676, 54048.3, 0.73643, 320.545),
    (11000.0, 216.774, 22699.9, 0.36480, 295.154),
    (20000.0, 216.650, 5529.31, 0.088910, 295.070),
]


@pytest.mark.parametrize('altitude_m, temperature_k, pressure_pa, density, sound_speed', TABLE)
def test_isa_matches_tabulated_values(altitude_m, temperature_k, pressure_pa, density,
                                      sound_speed):
    state = isa(altitude_m)
    assert state['temperature_k'] == pytest.approx(temperature_k, abs=2e-3)
    assert state['pressure_pa'] == pytest.approx(pressure_pa, rel=2e-5)
    assert state['density_kgpm3'] == pytest.approx(density, rel=1e-4)
    assert state['sound_speed_mps'] == pytest.approx(sound_speed, abs=2e-3)


def test_mach_09_at_11_km_is_the_seed_speed():
    # The notes' anchor: a = 295.15 m/s at 11000 m geometric (10981 m geopotential).
    assert 0.9 * isa(11000.0)['sound_speed_mps'] == pytest.approx(265.64, abs=0.01)


@pytest.mark.parametrize('altitude_m', [-1.0, 20000.1, float('nan'), float('inf')])
def test_isa_refuses_to_extrapolate(altitude_m):
    with pytest.raises(PlanningError) as error:
        isa(altitude_m)
    assert error.value.field == 'altitude_m'
    assert '[0, 20000]' in str(error.value)
