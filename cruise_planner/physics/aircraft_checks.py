# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The request checks against the aircraft: its ceiling and MMO, and the thrust at the start.

Two of ``request.CHECKS`` (the named checks run in order); each takes the request check's
context (``request._Checked``: the request, the aircraft, the numbers and the air at the start
it derived) and raises Infeasible naming the field at fault.
"""

import math
from typing import Any

from cruise_planner.physics.aerodynamics import dynamic_pressure_pa
from cruise_planner.physics.errors import Infeasible
from cruise_planner.physics.gravity import normal_gravity_mps2
from cruise_planner.physics.layout import PARAMETER_SIZE
from cruise_planner.physics.performance import drag_coefficient_at
from cruise_planner.physics.performance import pack_aircraft
from cruise_planner.physics.performance import thrust_available_at
import numpy as np


def check_aircraft_limits(c: Any) -> None:
    """Check the cruise level and Mach (and the waypoints') against the ceiling and MMO."""
    altitude_m, mach, aircraft = c.number('cruise_altitude_m'), c.number('mach'), c.aircraft
    if altitude_m > aircraft.ceiling_m:
        raise Infeasible('cruise_altitude_m', f'{altitude_m:g} m is above the ceiling of '
                         f'{aircraft.name}, {aircraft.ceiling_m:g} m; must be within '
                         f'[0, {aircraft.ceiling_m:g}] m')
    if mach > aircraft.maximum_operating_mach:
        raise Infeasible('mach', f'{mach:g} is above the maximum operating Mach of '
                         f'{aircraft.name}; must be within (0, '
                         f'{aircraft.maximum_operating_mach:g}]')
    for index, waypoint in enumerate(c.waypoints):
        field = f'via[{index}]'
        if waypoint.altitude_m is not None and waypoint.altitude_m > aircraft.ceiling_m:
            raise Infeasible(f'{field}.altitude_m', f'the climb to {waypoint.altitude_m:g} m at '
                             f'{waypoint.name} is above the ceiling of {aircraft.name}, '
                             f'{aircraft.ceiling_m:g} m; must be within '
                             f'[0, {aircraft.ceiling_m:g}] m')
        if waypoint.mach is not None and waypoint.mach > aircraft.maximum_operating_mach:
            raise Infeasible(f'{field}.mach', f'{waypoint.mach:g} at {waypoint.name} is above '
                             f'the maximum operating Mach of {aircraft.name}; must be within '
                             f'(0, {aircraft.maximum_operating_mach:g}]')


def check_start_thrust(c: Any) -> None:
    """
    Check the level-flight thrust required at the start against the thrust available.

    A cruise starts at its level; a complete flight starts climbing, and its level is checked
    by the climb (``physics.flight``: at least 300 ft/min at the top of climb).
    """
    vertical = c.request.vertical
    if c.request.flight_profile != 'cruise' or (vertical.auto and not vertical.altitude_given):
        # The planner chooses the levels: each is checked by the search (physics.vertical).
        return
    # Level-flight thrust required at the start against thrust available, both from the
    # aircraft's own performance model (the kernels the integration uses).
    aircraft, altitude_m = c.aircraft, c.number('cruise_altitude_m')
    mach, mass_kg = c.number('mach'), c.number('mass_kg')
    _, pressure, density = c.start_air[:3]
    params = pack_aircraft(np.zeros(PARAMETER_SIZE), aircraft)
    weight_n = mass_kg * normal_gravity_mps2(math.radians(c.number('origin_latitude_deg')),
                                             altitude_m)
    q = dynamic_pressure_pa(density, c.level_airspeeds_mps[0])
    cl = weight_n / (q * aircraft.reference_area_m2)
    required_n = q * aircraft.reference_area_m2 * drag_coefficient_at(cl, mach, params)
    available_n = thrust_available_at(pressure, density, mach, altitude_m, params)
    if required_n > available_n:
        raise Infeasible('cruise_altitude_m, mach, mass_kg',
                         f'thrust required {required_n / 1000:.1f} kN exceeds thrust '
                         f'available {available_n / 1000:.1f} kN ({aircraft.engine_count} x '
                         f'{aircraft.engine_name or "engine"}) at {altitude_m:g} m, '
                         f'Mach {mach:g}, {mass_kg:g} kg')
