# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Reading the data in ``config/``: aircraft, routes and the planner's default parameters.

This is the edge where files are read; the physics receives plain values. The aircraft
registry over the seed files and OpenAP's types is ``cruise_planner.fleet``;
:func:`load_aircraft` and :func:`available_aircraft` are its entry points here.
"""

from dataclasses import dataclass
import os
from typing import Any, Dict, List, Optional, Tuple, Union

from cruise_planner.interface import PACKAGE
from cruise_planner.physics.aircraft import Aircraft, aircraft_from_mapping
from cruise_planner.share_dirs import package_share_dir
import yaml


def config_dir() -> str:
    """
    Return the config directory: $CRUISE_PLANNER_CONFIG_DIR, the source tree's, or the share.

    The installed share directory (``<prefix>/share/cruise_planner/config``) is found with
    the ament index when it is set, else relative to where this package is installed.
    """
    override = os.environ.get('CRUISE_PLANNER_CONFIG_DIR')
    if override:
        return override
    here = os.path.dirname(os.path.abspath(__file__))
    source_tree = os.path.join(os.path.dirname(here), 'config')
    if os.path.isdir(source_tree):
        return source_tree
    share = package_share_dir(PACKAGE, 'config')
    return str(share / 'config') if share is not None else source_tree


def read_yaml(path: Union[str, 'os.PathLike[str]']) -> Any:
    """Return the parsed YAML file at path."""
    with open(path, encoding='utf-8') as stream:
        return yaml.safe_load(stream)


def seed_aircraft_names(directory: Optional[str] = None) -> List[str]:
    """Names of the seed-model aircraft: the YAML files in config/aircraft/."""
    folder = os.path.join(directory or config_dir(), 'aircraft')
    return sorted(name[:-5] for name in os.listdir(folder) if name.endswith('.yaml'))


def load_seed_aircraft(name: str, directory: Optional[str] = None) -> Aircraft:
    """Read config/aircraft/<name>.yaml as an Aircraft; InvalidRequest names a bad key."""
    path = os.path.join(directory or config_dir(), 'aircraft', f'{name}.yaml')
    return aircraft_from_mapping(name, read_yaml(path))


def parse_dms(text: Union[str, float]) -> float:
    """Decimal degrees of 'DD MM SS H' (H in N, S, E, W), or of a plain number."""
    parts = str(text).split()
    if len(parts) == 1:
        return float(parts[0])
    hemisphere = parts[-1].upper()
    numbers = [float(value) for value in parts[:-1]]
    degrees = sum(value / 60.0 ** i for i, value in enumerate(numbers))
    if hemisphere in ('S', 'W'):
        return -degrees
    if hemisphere not in ('N', 'E'):
        raise ValueError(f'bad hemisphere in {text!r}')
    return degrees


@dataclass(frozen=True)
class Place:
    """A named point (degrees): a route's end, a waypoint."""

    name: str
    latitude_deg: float
    longitude_deg: float

    @property
    def position_deg(self) -> Tuple[float, float]:
        """Return (latitude_deg, longitude_deg)."""
        return (self.latitude_deg, self.longitude_deg)


@dataclass(frozen=True)
class NamedRoute:
    """A route of config/routes.yaml: its name and its two ends."""

    name: str
    origin: Place
    destination: Place


def load_routes(directory: Optional[str] = None) -> Tuple[Dict[str, NamedRoute], str]:
    """Return the named routes of config/routes.yaml, {name: NamedRoute}, and the default name."""
    data = read_yaml(os.path.join(directory or config_dir(), 'routes.yaml'))
    routes = {}
    for name, route in data['routes'].items():
        ends = [Place(str(route[end].get('name', end)), parse_dms(route[end]['latitude']),
                      parse_dms(route[end]['longitude'])) for end in ('origin', 'destination')]
        routes[name] = NamedRoute(name, *ends)
    return routes, data['default_route']


def load_planner_defaults(directory: Optional[str] = None) -> Dict[str, object]:
    """Return the planner node's ros__parameters from config/planner.yaml, as a dict."""
    data = read_yaml(os.path.join(directory or config_dir(), 'planner.yaml'))
    return dict(data['cruise_planner']['ros__parameters'])
