# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The aircraft data model: plain values in SI units (angles in rad); no file is read here.

An :class:`Aircraft` holds what every performance model shares (masses, wing area, limits,
engines, typical cruise) and the data of its own performance model in ``performance``:

- :class:`SeedPerformance`: the seed's B747 model (parabolic polar, eq. 4.2/4.3 trim,
  density-lapse thrust, constant TSFC), built by :func:`aircraft_from_mapping` from a parsed
  ``config/aircraft/<name>.yaml``;
- :class:`OpenapPerformance`: an OpenAP type (drag polar with wave drag, Bartel-Young thrust,
  ICAO-databank fuel flow), built by ``cruise_planner.openap_types`` from OpenAP's data.

``cruise_planner.fleet`` is the registry that names them; ``physics.performance`` packs either
into the kernel's parameter vector.
"""

from dataclasses import dataclass
import math
from typing import Any, Dict, Mapping, Optional, Tuple, Union

from cruise_planner.physics.aerodynamics import induced_drag_factor
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.units import KNOT_MPS

#: Where an aircraft's data come from.
SOURCE_SEED = 'seed'
SOURCE_OPENAP = 'openap'


@dataclass(frozen=True)
class SeedPerformance:
    """The seed's point-mass model data (Zubak 2019, Tables 4.1-4.2, sourced in the YAML)."""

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
    static_thrust_per_engine_n: float
    thrust_lapse_density_exponent: float
    tsfc_kgpns: float

    @property
    def induced_drag_factor(self) -> float:
        """Return K = 1 / (pi A e) of the drag polar."""
        return induced_drag_factor(self.aspect_ratio, self.oswald_efficiency)


@dataclass(frozen=True)
class OpenapPerformance:
    """
    An OpenAP type's performance data, as OpenAP 2.6.2 uses them (see physics.performance).

    The thrust reference is OpenAP's ``Thrust``: ``engine_cruise_thrust_n`` at
    ``thrust_reference_mach`` and ``thrust_reference_altitude_m`` (a geopotential, i.e.
    pressure, altitude: OpenAP's atmosphere takes geopotential height). The fuel model is
    ``FuelFlow``'s: fuel flow per engine = scale (c1 - exp(-c2 (x e^(c3 x) - ln c1 / c2))) at
    the thrust ratio x = thrust per engine / ``engine_max_thrust_n``.
    """

    cd0: float
    induced_drag_factor: float
    wing_sweep_rad: float
    thickness_to_chord: float
    wave_drag_kappa: float
    aspect_ratio: float
    lift_slope_efficiency: float
    engine_max_thrust_n: float
    engine_cruise_thrust_n: float
    thrust_reference_mach: float
    thrust_reference_altitude_m: float
    fuel_c1: float
    fuel_c2: float
    fuel_c3: float
    fuel_scale: float


#: Jet fuel's density (kg/L) that turns a fuel capacity in litres into kilograms: the standard
#: value of weight-and-balance manuals for Jet A-1 (0.775-0.840 kg/L at 15 C, ASTM D1655).
FUEL_DENSITY_KGPL = 0.8


@dataclass(frozen=True)
class WholeFlightData:
    """
    What a complete flight and its fuel plan need of a type (SI units; None: not known).

    The speed schedule (``climb_cas_mps``, ``climb_mach``, ``descent_mach``,
    ``descent_cas_mps``; ``speed_source`` says where they come from), the thrust ratings (the
    seed's climb thrust as a fraction of its thrust available; idle as a fraction of the
    take-off thrust), the engines' ground idle fuel flow (all engines: taxi) and the weight
    limits.
    """

    climb_cas_mps: float
    climb_mach: float
    descent_mach: float
    descent_cas_mps: float
    speed_source: str
    idle_fuel_flow_kgps: float
    idle_thrust_ratio: float = 0.07
    climb_thrust_ratio: float = 1.0
    bypass_ratio: float = 0.0
    maximum_landing_mass_kg: Optional[float] = None
    maximum_zero_fuel_mass_kg: Optional[float] = None
    fuel_capacity_kg: Optional[float] = None
    #: (low, high) of each schedule speed, in the order above (the type's WRAP min and max;
    #: None: ``physics.cost_index_speeds``'s default band): the cost index's range.
    schedule_ranges: Optional[Tuple[Tuple[float, float], ...]] = None


@dataclass(frozen=True)
class Aircraft:
    """
    Point-mass aircraft data (SI units, angles in rad) and its performance model.

    ``engine_options`` are the engines the type is offered with (``engine_name`` is the one
    modelled); ``notes`` say where data were missing and what is used instead (shown with
    every plan);
    ``unavailable_series`` names the trajectory series this model cannot give (NaN there).
    """

    name: str
    title: str
    source: str
    reference_mass_kg: float
    operating_empty_mass_kg: float
    maximum_takeoff_mass_kg: float
    reference_area_m2: float
    maximum_operating_mach: float
    ceiling_m: float
    engine_count: int
    engine_name: str
    typical_cruise_altitude_m: float
    typical_cruise_mach: float
    performance: Union[SeedPerformance, OpenapPerformance]
    engine_options: Tuple[str, ...] = ()
    notes: Tuple[str, ...] = ()
    unavailable_series: Tuple[str, ...] = ()
    whole_flight: Optional[WholeFlightData] = None


def check_aircraft(aircraft: Aircraft) -> Aircraft:
    """Return the aircraft if its shared values are consistent; InvalidRequest names the first."""
    prefix = f'aircraft {aircraft.name}'
    for key in ('reference_mass_kg', 'operating_empty_mass_kg', 'maximum_takeoff_mass_kg',
                'reference_area_m2', 'maximum_operating_mach', 'ceiling_m',
                'typical_cruise_altitude_m', 'typical_cruise_mach'):
        value = getattr(aircraft, key)
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0.0):
            raise InvalidRequest(f'{prefix}: {key}', f'must be a finite number > 0, got {value!r}')
    if aircraft.engine_count < 1:
        raise InvalidRequest(f'{prefix}: engine_count', 'must be at least 1')
    if not (aircraft.operating_empty_mass_kg <= aircraft.reference_mass_kg
            <= aircraft.maximum_takeoff_mass_kg):
        raise InvalidRequest(f'{prefix}: reference_mass_kg',
                             'must lie within [operating_empty_mass_kg, maximum_takeoff_mass_kg]')
    return aircraft


_SECTIONS = {
    'mass': ('reference_mass_kg', 'operating_empty_mass_kg', 'maximum_takeoff_mass_kg'),
    'geometry': ('reference_area_m2', 'mean_aerodynamic_chord_m', 'aspect_ratio'),
    'aerodynamics': ('cd_min', 'cl_min_drag', 'oswald_efficiency', 'cl0', 'cl_alpha_per_rad',
                     'cl_delta_per_rad', 'cm0', 'cm_alpha_per_rad', 'cm_delta_per_rad'),
    'propulsion': ('engine_count', 'static_thrust_per_engine_n',
                   'thrust_lapse_density_exponent', 'tsfc_kgpns'),
    'limits': ('maximum_operating_mach', 'ceiling_m'),
    'cruise': ('altitude_m', 'mach'),
}
_POSITIVE = ('reference_mass_kg', 'operating_empty_mass_kg', 'maximum_takeoff_mass_kg',
             'reference_area_m2', 'mean_aerodynamic_chord_m', 'aspect_ratio', 'oswald_efficiency',
             'cd_min', 'cl_alpha_per_rad', 'engine_count', 'static_thrust_per_engine_n',
             'tsfc_kgpns', 'maximum_operating_mach', 'ceiling_m', 'altitude_m', 'mach')
_SHARED = ('reference_mass_kg', 'operating_empty_mass_kg', 'maximum_takeoff_mass_kg',
           'reference_area_m2', 'maximum_operating_mach', 'ceiling_m')


def _numbers(name, data):
    values = {}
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
            values[key] = value
    return values


def aircraft_from_mapping(name: str, data: dict) -> Aircraft:
    """Build a seed-model Aircraft from a parsed YAML mapping; InvalidRequest names a bad key."""
    values = _numbers(name, data)
    performance = SeedPerformance(**{
        key: values[key] for key in SeedPerformance.__dataclass_fields__})
    determinant = (performance.cl_alpha_per_rad * performance.cm_delta_per_rad
                   - performance.cl_delta_per_rad * performance.cm_alpha_per_rad)
    if abs(determinant) < 1e-9:
        raise InvalidRequest(f'aircraft {name}: aerodynamics',
                             'the trim system of eq. 4.2 is singular (CLa Cmd - CLd Cma = 0)')
    propulsion = data['propulsion']
    aircraft = Aircraft(
        name=name, title=str(data.get('title', name)), source=SOURCE_SEED,
        **{key: values[key] for key in _SHARED}, engine_count=int(values['engine_count']),
        engine_name=str(propulsion.get('engine_name', '')),
        typical_cruise_altitude_m=values['altitude_m'], typical_cruise_mach=values['mach'],
        performance=performance, whole_flight=_whole_flight_data(
            name, data.get('whole_flight'), int(values['engine_count'])))
    try:
        return check_aircraft(aircraft)
    except InvalidRequest as error:
        field = error.field.replace('reference_mass_kg', 'mass.reference_mass_kg')
        raise InvalidRequest(field, error.reason) from None


#: Keys of a seed aircraft's ``whole_flight`` section: required, then optional limits.
_WHOLE_FLIGHT_KEYS = ('climb_cas_kt', 'climb_mach', 'descent_mach', 'descent_cas_kt',
                      'speed_source', 'idle_fuel_flow_per_engine_kgps', 'idle_thrust_ratio',
                      'climb_thrust_ratio')
_WHOLE_FLIGHT_LIMITS = ('maximum_landing_mass_kg', 'maximum_zero_fuel_mass_kg',
                        'fuel_capacity_l')


def _whole_flight_data(name: str, section: Optional[Mapping[str, Any]], engine_count: int
                       ) -> Optional[WholeFlightData]:
    """Return the WholeFlightData of a seed YAML's ``whole_flight`` section (None if absent)."""
    if section is None:
        return None
    values: Dict[str, Optional[float]] = {}
    for key in _WHOLE_FLIGHT_KEYS + _WHOLE_FLIGHT_LIMITS:
        if key == 'speed_source':
            continue
        if key not in section:
            if key in _WHOLE_FLIGHT_LIMITS:
                values[key] = None
                continue
            raise InvalidRequest(f'aircraft {name}: whole_flight.{key}', 'missing value')
        value = section[key]
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0.0):
            raise InvalidRequest(f'aircraft {name}: whole_flight.{key}',
                                 f'must be a finite number > 0, got {value!r}')
        values[key] = float(value)
    number = {key: float(value) for key, value in values.items() if value is not None}
    capacity = values['fuel_capacity_l']
    return WholeFlightData(
        climb_cas_mps=number['climb_cas_kt'] * KNOT_MPS, climb_mach=number['climb_mach'],
        descent_mach=number['descent_mach'], descent_cas_mps=number['descent_cas_kt'] * KNOT_MPS,
        speed_source=str(section.get('speed_source', '')),
        idle_fuel_flow_kgps=number['idle_fuel_flow_per_engine_kgps'] * engine_count,
        idle_thrust_ratio=number['idle_thrust_ratio'],
        climb_thrust_ratio=number['climb_thrust_ratio'],
        maximum_landing_mass_kg=values['maximum_landing_mass_kg'],
        maximum_zero_fuel_mass_kg=values['maximum_zero_fuel_mass_kg'],
        fuel_capacity_kg=None if capacity is None else capacity * FUEL_DENSITY_KGPL)
