# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The aircraft registry: every aircraft id the planner knows, its source and its data.

Two sources, one namespace of lower-case ids (a request's ``aircraft`` is matched
case-insensitively):

- ``seed``: the YAML files of ``config/aircraft/`` (``b747``: the seed's B747 with its own
  aerodynamic data), read by ``cruise_planner.config``;
- ``openap``: OpenAP's types with a drag polar and engine data (``cruise_planner.openap_types``,
  choices in ``config/openap_fleet.yaml``), e.g. ``a320``, ``b744``, ``a359``.

A :class:`Fleet` loads and checks every aircraft once, when it is made (at the entry of the
CLI and of the planner node): a bad seed file fails there, naming the key; an OpenAP type with
incomplete data is left out, with the reason in :attr:`Fleet.left_out`. An id in both sources
is an error. :func:`aircraft_named` is the look-up the request resolver is given.
"""

import functools
import os
import re
from typing import Dict, List, Optional, Tuple, TypeGuard

from cruise_planner import config
from cruise_planner.openap_types import openap_fleet
from cruise_planner.physics.aircraft import Aircraft
from cruise_planner.physics.errors import InvalidRequest

#: File of the planner's OpenAP choices, in the config directory.
OPENAP_SETTINGS_FILE = 'openap_fleet.yaml'
#: Seed file names (config/aircraft/<id>.yaml): the ids they may give.
_SEED_ID = re.compile(r'^[a-z0-9_][a-z0-9_.-]{0,63}$')
_SHOWN_NAME_LENGTH = 40


def _shown(name):
    text = name if isinstance(name, str) else repr(name)
    return text if len(text) <= _SHOWN_NAME_LENGTH else f'{text[:_SHOWN_NAME_LENGTH]}...'


class Fleet:
    """Every aircraft of a config directory's seed files and of OpenAP, loaded and checked."""

    def __init__(self, directory: Optional[str] = None):
        """Load every aircraft; InvalidRequest names a bad seed file's key or a duplicate id."""
        self.directory = directory or config.config_dir()
        seed = {name: config.load_seed_aircraft(name, self.directory)
                for name in config.seed_aircraft_names(self.directory)}
        for name in seed:
            if not _SEED_ID.match(name):
                raise InvalidRequest(f'aircraft {name}', 'a seed file name must be a lower-case '
                                     'id (letters, digits, _ . -)')
        settings = config.read_yaml(os.path.join(self.directory, OPENAP_SETTINGS_FILE))
        openap, left_out = openap_fleet(settings)
        both = sorted(set(seed) & set(openap))
        if both:
            raise InvalidRequest('aircraft', f'{", ".join(both)}: both a seed file in '
                                 'config/aircraft/ and an OpenAP type; rename the file')
        self._aircraft: Dict[str, Aircraft] = {**seed, **openap}
        self.left_out: Dict[str, str] = left_out

    @property
    def ids(self) -> Tuple[str, ...]:
        """Return every known id: the seed's first, then OpenAP's, each sorted."""
        return tuple(sorted(self._aircraft, key=lambda name: (
            self._aircraft[name].source != 'seed', name)))

    def knows(self, name: object) -> TypeGuard[str]:
        """Return whether a name (any case) is a known aircraft id."""
        return isinstance(name, str) and name.lower() in self._aircraft

    def aircraft_named(self, name: object) -> Aircraft:
        """Return the Aircraft of an id, any case; InvalidRequest names an unknown one."""
        if not self.knows(name):
            raise InvalidRequest('aircraft', f'unknown aircraft {_shown(name)!r}; known: '
                                 f'{", ".join(self.ids)}')
        return self._aircraft[name.lower()]

    def listing(self) -> List[Aircraft]:
        """Return every aircraft, in the order of :attr:`ids`."""
        return [self._aircraft[name] for name in self.ids]


@functools.lru_cache(maxsize=8)
def _fleet_of(directory):
    return Fleet(directory)


def fleet(directory: Optional[str] = None) -> Fleet:
    """Return the Fleet of a config directory (default: config.config_dir()), made once."""
    return _fleet_of(os.path.abspath(directory or config.config_dir()))


def load_aircraft(name: str, directory: Optional[str] = None) -> Aircraft:
    """Return the Aircraft of an id, any case; InvalidRequest names an unknown one."""
    return _fleet_for(directory).aircraft_named(name)


def available_aircraft(directory: Optional[str] = None) -> List[str]:
    """Return every known aircraft id (seed files and OpenAP types), as Fleet.ids."""
    return list(_fleet_for(directory).ids)


def _fleet_for(directory):
    # The default fleet is made once; one of another directory is read afresh (tests).
    return fleet() if directory is None else Fleet(directory)


def aircraft_named(name: object) -> Aircraft:
    """Return the Aircraft of an id (any case) of the default fleet; the resolver's look-up."""
    return fleet().aircraft_named(name)


def listing_row(aircraft: Aircraft) -> dict:
    """Return the JSON-ready listing of one aircraft (``cruise-planner aircraft --json``)."""
    return {
        'id': aircraft.name, 'title': aircraft.title, 'source': aircraft.source,
        'maximum_takeoff_mass_kg': aircraft.maximum_takeoff_mass_kg,
        'operating_empty_mass_kg': aircraft.operating_empty_mass_kg,
        'reference_mass_kg': aircraft.reference_mass_kg,
        'maximum_operating_mach': aircraft.maximum_operating_mach,
        'ceiling_m': aircraft.ceiling_m, 'reference_area_m2': aircraft.reference_area_m2,
        'engine_count': aircraft.engine_count, 'engine': aircraft.engine_name,
        'engine_options': list(aircraft.engine_options),
        'typical_cruise_altitude_m': aircraft.typical_cruise_altitude_m,
        'typical_cruise_mach': aircraft.typical_cruise_mach,
        'unavailable_series': list(aircraft.unavailable_series),
        'notes': list(aircraft.notes),
    }
