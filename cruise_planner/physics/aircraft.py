# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The aircraft data model: plain values in SI units, built from a mapping (a parsed YAML).

No file is read here: ``cruise_planner.config`` reads ``config/aircraft/<name>.yaml`` and
passes the mapping to :func:`aircraft_from_mapping`. Adding an aircraft is a new YAML file.
"""

from dataclasses import dataclass
import math

from cruise_planner.physics.aerodynamics import induced_drag_factor
from cruise_planner.physics.errors import InvalidRequest


@dataclass(frozen=True)
class Aircraft:
    """Point-mass aircraft data (SI units, angles in rad)."""

    name: str
    reference_mass_kg: float
    operating_empty_mass_kg: float
    maximum_takeoff_mass_kg: float
    reference_area_m2: float
    mean_aerodynamic_chord_m: float
    aspect_ratio: float
    oswald_efficiency: float
    cd_min: float
    cl_min_drag: float
    cl0: float
    cl_alpha_per_rad: float
    cl_delta_per_rad: float
    cm0: float
    cm_alpha_per_rad: float
    cm_delta_per_rad: float
    engine_count: int
    static_thrust_per_engine_n: float
    thrust_lapse_density_exponent: float
    tsfc_kgpns: float
    maximum_operating_mach: float
    ceiling_m: float

    @property
    def induced_drag_factor(self):
        """Return K = 1 / (pi A e) of the drag polar."""
        return induced_drag_factor(self.aspect_ratio, self.oswald_efficiency)

    @property
    def sea_level_static_thrust_n(self):
        """Return the static thrust of all engines at sea level (N)."""
        return self.engine_count * self.static_thrust_per_engine_n


_SECTIONS = {
    'mass': ('reference_mass_kg', 'operating_empty_mass_kg', 'maximum_takeoff_mass_kg'),
    'geometry': ('reference_area_m2', 'mean_aerodynamic_chord_m', 'aspect_ratio'),
    'aerodynamics': ('cd_min', 'cl_min_drag', 'oswald_efficiency', 'cl0', 'cl_alpha_per_rad',
                     'cl_delta_per_rad', 'cm0', 'cm_alpha_per_rad', 'cm_delta_per_rad'),
    'propulsion': ('engine_count', 'static_thrust_per_engine_n',
                   'thrust_lapse_density_exponent', 'tsfc_kgpns'),
    'limits': ('maximum_operating_mach', 'ceiling_m'),
}
_POSITIVE = ('reference_mass_kg', 'operating_empty_mass_kg', 'maximum_takeoff_mass_kg',
             'reference_area_m2', 'mean_aerodynamic_chord_m', 'aspect_ratio', 'oswald_efficiency',
             'cd_min', 'cl_alpha_per_rad', 'engine_count', 'static_thrust_per_engine_n',
             'tsfc_kgpns', 'maximum_operating_mach', 'ceiling_m')


def aircraft_from_mapping(name, data):
    """Build an Aircraft from a parsed YAML mapping; InvalidRequest names a missing/bad key."""
    values = {'name': name}
    for section, keys in _SECTIONS.items():
        block = data.get(section)
        if not isinstance(block, dict):
            raise InvalidRequest(f'aircraft {name}: {section}', 'missing section')
        for key in keys:
            if key not in block:
                raise InvalidRequest(f'aircraft {name}: {section}.{key}', 'missing value')
            try:
                value = float(block[key])
            except (TypeError, ValueError):
                raise InvalidRequest(f'aircraft {name}: {section}.{key}',
                                     f'must be a number, got {block[key]!r}') from None
            if not math.isfinite(value):
                raise InvalidRequest(f'aircraft {name}: {section}.{key}', 'must be finite')
            if key in _POSITIVE and value <= 0.0:
                raise InvalidRequest(f'aircraft {name}: {section}.{key}', 'must be > 0')
            values[key] = int(value) if key == 'engine_count' else value
    aircraft = Aircraft(**values)
    if not (aircraft.operating_empty_mass_kg <= aircraft.reference_mass_kg
            <= aircraft.maximum_takeoff_mass_kg):
        raise InvalidRequest(f'aircraft {name}: mass.reference_mass_kg',
                             'must lie within [operating_empty_mass_kg, maximum_takeoff_mass_kg]')
    determinant = (aircraft.cl_alpha_per_rad * aircraft.cm_delta_per_rad
                   - aircraft.cl_delta_per_rad * aircraft.cm_alpha_per_rad)
    if abs(determinant) < 1e-9:
        raise InvalidRequest(f'aircraft {name}: aerodynamics',
                             'the trim system of eq. 4.2 is singular (CLa Cmd - CLd Cma = 0)')
    return aircraft
