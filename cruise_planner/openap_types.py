# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
OpenAP's aircraft types as :class:`~cruise_planner.physics.aircraft.Aircraft` (an edge reader).

OpenAP (``openap`` on PyPI, 2.6.2, LGPL-3.0; Sun, Hoekstra and Ellerbroek 2020) ships, in
``openap/data/``, aircraft data (``aircraft/<type>.yml``: MTOW, OEW, MMO, ceiling, wing, cruise,
engines), 26 drag polars (``dragpolar/<type>.yml``), the ICAO engine databank with cruise
thrust (``engine/engines.csv``) and fitted fuel-flow models (``fuel/fuel_models.csv``). This
module reads those files with the same look-ups as ``openap.prop``, ``openap.Drag``,
``openap.Thrust`` and ``openap.FuelFlow`` (tested equal against them) and turns each type into
plain values for the physics. It does not import ``openap``: that loads pandas and
scipy.signal (0.8 s and about 100 MB here), which the planner node does not need.

A type is offered when it has a drag polar and its default engine is in the engine table
(26 of OpenAP's 37 types; the other 11 have no drag polar of their own: OpenAP's "synonyms"
would borrow another type's, which this planner does not do). Where OpenAP lacks a value the
type's ``notes`` say what is used (OpenAP's own fallbacks, so that the figures stay OpenAP's):

- wing thickness-to-chord ratio: 0.12, as ``openap.Drag`` (after Obert 2009);
- an engine without cruise thrust in the databank: OpenAP's 0.2 x rated thrust + 890 N per
  engine at the aircraft's cruise Mach, as ``openap.Thrust``;
- a type without a fitted fuel model: OpenAP's default model scaled by the engine's take-off
  fuel flow, as ``openap.FuelFlow``; a model fitted for another engine variant is scaled by
  the ratio of the two take-off fuel flows, likewise;
- pitching-moment data: none, so the elevator is NaN, and the angle of attack comes from CL
  with the DATCOM lift-slope estimate (``physics.openap_model``);
- the reference (default) mass: ``reference_mass_fraction`` of the way from OEW to MTOW
  (``config/openap_fleet.yaml``).
"""

import csv
import functools
import importlib.util
import math
import os
from typing import Any, Dict, List, Mapping, Optional, Tuple

from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.aircraft import check_aircraft
from cruise_planner.physics.aircraft import FUEL_DENSITY_KGPL
from cruise_planner.physics.aircraft import KNOT_MPS
from cruise_planner.physics.aircraft import OpenapPerformance
from cruise_planner.physics.aircraft import SOURCE_OPENAP
from cruise_planner.physics.aircraft import WholeFlightData
import yaml

#: OpenAP's constants in drag.py: supercritical airfoils, default t/c (Obert 2009).
WAVE_DRAG_KAPPA = 0.95
DEFAULT_THICKNESS_TO_CHORD = 0.12
#: OpenAP's fallback cruise thrust per engine in thrust.py: 0.2 x rated thrust + 890 N.
FALLBACK_CRUISE_THRUST_FRACTION = 0.2
FALLBACK_CRUISE_THRUST_N = 890.0
#: The fuel model OpenAP uses for a type without its own (fuel_models.csv).
DEFAULT_FUEL_MODEL = 'default'
#: The speed schedule of a type without WRAP statistics (OpenAP has them for 17 types): climb
#: and descent at 280 kt CAS and at the type's cruise Mach (the common airline schedule of
#: jet transports; the 250 kt below FL100 applies on top).
DEFAULT_SCHEDULE_CAS_KT = 280.0
#: WRAP variables (data/wrap/<type>.txt, column ``opt``: the most likely value) of the schedule.
_WRAP_SCHEDULE = {'climb_cas_mps': 'cl_v_cas_const', 'climb_mach': 'cl_v_mach_const',
                  'descent_mach': 'de_v_mach_const', 'descent_cas_mps': 'de_v_cas_const'}
#: OpenAP's idle: 7 % of the take-off thrust (``Thrust.descent_idle``).
IDLE_THRUST_RATIO = 0.07
#: The series an OpenAP type cannot give.
UNAVAILABLE_SERIES = ('elevator_rad',)


def data_directory() -> Optional[str]:
    """Return the ``openap/data`` directory of the installed wheel, or None without openap."""
    spec = importlib.util.find_spec('openap')
    if spec is None or not spec.submodule_search_locations:
        return None
    return os.path.join(list(spec.submodule_search_locations)[0], 'data')


#: libyaml's loader where PyYAML has it: 26 types load in 16 ms instead of 230 ms.
_LOADER = getattr(yaml, 'CSafeLoader', yaml.SafeLoader)


def _read_yaml(path):
    with open(path, encoding='utf-8') as stream:
        return yaml.load(stream, Loader=_LOADER)


def _number(text):
    # pandas reads an empty CSV cell as NaN; so does this.
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


@functools.lru_cache(maxsize=4)
def _engine_table(directory):
    with open(os.path.join(directory, 'engine', 'engines.csv'), encoding='utf-8') as stream:
        return tuple(csv.DictReader(stream))


@functools.lru_cache(maxsize=4)
def _fuel_models(directory):
    with open(os.path.join(directory, 'fuel', 'fuel_models.csv'), encoding='utf-8') as stream:
        return {row['typecode'].lower(): row for row in csv.DictReader(stream)}


def engine_data(directory: str, name: str) -> Dict[str, Any]:
    """
    Return the engine table's row for an engine name, as ``openap.prop.engine`` finds it.

    The first row (file order) whose name starts with ``name``, case-insensitive; KeyError
    when there is none. Numbers are floats (NaN where the cell is empty).
    """
    wanted = name.strip().upper()
    for row in _engine_table(directory):
        if row['name'].upper().startswith(wanted):
            return {key: (value if key in ('uid', 'name', 'manufacturer', 'type')
                          else _number(value)) for key, value in row.items()}
    raise KeyError(f'engine {name!r} not in the engine table of OpenAP')


def type_codes(directory: str) -> Tuple[List[str], Dict[str, str]]:
    """Return OpenAP's aircraft type codes with a drag polar, and {code: reason} of the rest."""
    with_polar = {name[:-4] for name in os.listdir(os.path.join(directory, 'dragpolar'))
                  if name.endswith('.yml')}
    codes = sorted(name[:-4] for name in os.listdir(os.path.join(directory, 'aircraft'))
                   if name.endswith('.yml'))
    left_out = {code: 'no drag polar in OpenAP (its synonyms borrow the polar of another type)'
                for code in codes if code not in with_polar}
    return [code for code in codes if code in with_polar], left_out


def _engine_options(options):
    if isinstance(options, dict):
        return tuple(str(value) for value in options.values())
    return tuple(str(value) for value in options or ())


def fuel_model(directory: str, code: str, engine_name: str, engine: Mapping[str, Any]
               ) -> Tuple[float, float, float, float, Optional[str]]:
    """Return (c1, c2, c3, scale, note) of OpenAP's fuel model for a type (as FuelFlow does)."""
    models = _fuel_models(directory)
    fitted = code in models
    params = models[code if fitted else DEFAULT_FUEL_MODEL]
    c1, c2, c3 = (float(params[key]) for key in ('c1', 'c2', 'c3'))
    if not fitted:
        return c1, c2, c3, engine['ff_to'], (
            'fuel flow: no fuel model fitted for this type in OpenAP; its default model scaled '
            f'by the take-off fuel flow of {engine_name}, {engine["ff_to"]:g} kg/s per engine')
    if engine_name.upper() != params['engine_type'].upper():
        reference = engine_data(directory, params['engine_type'])
        return c1, c2, c3, engine['ff_to'] / reference['ff_to'], (
            f'fuel flow: the model of OpenAP fitted for {params["engine_type"]}, scaled to '
            f'{engine_name} by the take-off fuel flows ({engine["ff_to"]:g} / '
            f'{reference["ff_to"]:g} kg/s)')
    return c1, c2, c3, 1.0, None


def openap_aircraft(directory: str, code: str, settings: Mapping) -> Aircraft:
    """
    Return the Aircraft of an OpenAP type code (lower case) from OpenAP's data files.

    ``settings`` is config/openap_fleet.yaml (reference_mass_fraction,
    lift_slope_airfoil_efficiency). KeyError or ValueError when the type's data are
    incomplete (the registry leaves such a type out, with the reason).
    """
    data = _read_yaml(os.path.join(directory, 'aircraft', f'{code}.yml'))
    polar = _read_yaml(os.path.join(directory, 'dragpolar', f'{code}.yml'))['clean']
    engine_name = str(data['engine']['default'])
    engine = engine_data(directory, engine_name)
    engine_count = int(data['engine']['number'])
    notes = []
    for key in ('mtow', 'oew', 'mmo', 'ceiling'):
        if data.get(key) is None:
            raise ValueError(f'OpenAP has no {key} for {code}')
    wing = data['wing']
    thickness = wing.get('t/c')
    if thickness is None:
        thickness = DEFAULT_THICKNESS_TO_CHORD
        notes.append(f'wave drag: wing t/c not in OpenAP; {thickness:g}, the default of OpenAP')
    cruise_mach = float(data['cruise']['mach'])
    if engine['cruise_mach'] > 0:
        reference_mach, cruise_thrust = engine['cruise_mach'], engine['cruise_thrust']
    else:
        reference_mach = cruise_mach
        cruise_thrust = (FALLBACK_CRUISE_THRUST_FRACTION * engine['max_thrust']
                         + FALLBACK_CRUISE_THRUST_N)
        notes.append(f'thrust: no cruise thrust of {engine_name} in the engine table of OpenAP; '
                     f'its fallback 0.2 x rated thrust + 890 N = {cruise_thrust:.0f} N per engine '
                     f'at Mach {reference_mach:g}')
    c1, c2, c3, scale, fuel_note = fuel_model(directory, code, engine_name, engine)
    if fuel_note:
        notes.append(fuel_note)
    oew, mtow = float(data['oew']), float(data['mtow'])
    fraction = float(settings['reference_mass_fraction'])
    reference_mass = oew + fraction * (mtow - oew)
    aspect_ratio = float(wing['span']) ** 2 / float(wing['area'])
    efficiency = float(settings['lift_slope_airfoil_efficiency'])
    notes.append(f'reference mass: OEW + {fraction:g} (MTOW - OEW) = {reference_mass:.0f} kg')
    notes.append('angle_of_attack_rad: CL / CLa from the zero-lift line, CLa the DATCOM '
                 f'estimate (A = {aspect_ratio:.2f}, sweep {float(wing["sweep"]):g} deg, '
                 f'eta {efficiency:g})')
    notes.append('elevator_rad: OpenAP has no pitching-moment data; reported as NaN')
    whole_flight = _whole_flight_data(directory, code, data, engine, engine_count, cruise_mach)
    performance = OpenapPerformance(
        cd0=float(polar['cd0']), induced_drag_factor=float(polar['k']),
        wing_sweep_rad=math.radians(float(wing['sweep'])),
        thickness_to_chord=float(thickness), wave_drag_kappa=WAVE_DRAG_KAPPA,
        aspect_ratio=aspect_ratio, lift_slope_efficiency=efficiency,
        engine_max_thrust_n=float(engine['max_thrust']),
        engine_cruise_thrust_n=float(cruise_thrust),
        thrust_reference_mach=float(reference_mach),
        thrust_reference_altitude_m=float(data['cruise']['height']),
        fuel_c1=c1, fuel_c2=c2, fuel_c3=c3, fuel_scale=float(scale))
    for name, value in vars(performance).items():
        if not math.isfinite(value):
            raise ValueError(f'OpenAP data of {code}: {name} is not a number')
    return check_aircraft(Aircraft(
        name=code, title=str(data['aircraft']), source=SOURCE_OPENAP,
        reference_mass_kg=reference_mass, operating_empty_mass_kg=oew,
        maximum_takeoff_mass_kg=mtow, reference_area_m2=float(wing['area']),
        maximum_operating_mach=float(data['mmo']), ceiling_m=float(data['ceiling']),
        engine_count=engine_count, engine_name=engine_name,
        engine_options=_engine_options(data['engine'].get('options')),
        typical_cruise_altitude_m=float(data['cruise']['height']),
        typical_cruise_mach=cruise_mach, performance=performance, notes=tuple(notes),
        unavailable_series=UNAVAILABLE_SERIES, whole_flight=whole_flight))


def wrap_schedule(directory: str, code: str) -> Optional[Dict[str, float]]:
    """
    Return a type's climb and descent speeds from OpenAP's WRAP data (SI), None without them.

    The ``opt`` column (the most likely value of the ADS-B statistics) of ``cl_v_cas_const``,
    ``cl_v_mach_const``, ``de_v_mach_const`` and ``de_v_cas_const``, as ``openap.WRAP``'s
    ``climb_const_vcas()['default']`` and the like give them.
    """
    table = _wrap_table(directory, code)
    if table is None:
        return None
    rows, columns = table
    opt = columns.index('opt') - len(columns)     # counted from the end: names have spaces
    return {key: float(rows[variable][opt]) for key, variable in _WRAP_SCHEDULE.items()}


def _wrap_table(directory, code):
    # ({variable: its row's words}, the header's words) of data/wrap/<code>.txt, or None.
    path = os.path.join(directory, 'wrap', f'{code}.txt')
    if not os.path.exists(path):
        return None
    with open(path, encoding='utf-8') as stream:
        rows = {line.split()[0]: line.split() for line in stream if line.strip()}
    return rows, rows.pop('variable')


def wrap_schedule_ranges(directory: str, code: str
                         ) -> Optional[Tuple[Tuple[float, float], ...]]:
    """
    Return the (min, max) of the WRAP schedule speeds (SI), None without WRAP data.

    In ``WholeFlightData``'s order (climb CAS, climb Mach, descent Mach, descent CAS): the
    ``min`` and ``max`` columns of the variables :func:`wrap_schedule` reads (the range of
    the cost index's climb and descent speeds, ``physics.cost_index_speeds``).
    """
    table = _wrap_table(directory, code)
    if table is None:
        return None
    rows, columns = table
    low, high = (columns.index(name) - len(columns) for name in ('min', 'max'))
    return tuple((float(rows[variable][low]), float(rows[variable][high]))
                 for variable in _WRAP_SCHEDULE.values())


def _whole_flight_data(directory, code, data, engine, engine_count, cruise_mach):
    # The schedule (WRAP, else the default), the engines' idle and the weight limits.
    schedule = wrap_schedule(directory, code)
    source = f'OpenAP WRAP {code} (ADS-B statistics)'
    if schedule is None:
        cas = DEFAULT_SCHEDULE_CAS_KT * KNOT_MPS
        schedule = {'climb_cas_mps': cas, 'climb_mach': cruise_mach, 'descent_mach': cruise_mach,
                    'descent_cas_mps': cas}
        source = (f'no WRAP data of {code} in OpenAP: {DEFAULT_SCHEDULE_CAS_KT:g} kt CAS and '
                  f'the cruise Mach {cruise_mach:g}')
    mmo = float(data['mmo'])
    for key in ('climb_mach', 'descent_mach'):
        schedule[key] = min(schedule[key], mmo - 0.02)
    capacity_l = data.get('mfc')
    landing = data.get('mlw')
    return WholeFlightData(
        **schedule, speed_source=source, schedule_ranges=wrap_schedule_ranges(directory, code),
        idle_fuel_flow_kgps=float(engine['ff_idl']) * engine_count,
        idle_thrust_ratio=IDLE_THRUST_RATIO, bypass_ratio=float(engine['bpr']),
        maximum_landing_mass_kg=None if landing is None else float(landing),
        fuel_capacity_kg=None if capacity_l is None else float(capacity_l) * FUEL_DENSITY_KGPL)


def openap_fleet(settings: Mapping) -> Tuple[Dict[str, Aircraft], Dict[str, str]]:
    """Return ({code: Aircraft} of every usable OpenAP type, {code: reason} of the others)."""
    directory = data_directory()
    if directory is None:
        return {}, {'openap': 'the openap package is not installed'}
    codes, left_out = type_codes(directory)
    fleet = {}
    for code in codes:
        try:
            fleet[code] = openap_aircraft(directory, code, settings)
        except (KeyError, ValueError, TypeError) as error:
            left_out[code] = f'incomplete OpenAP data: {error}'
    return fleet, left_out
