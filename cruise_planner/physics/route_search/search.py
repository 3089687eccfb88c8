# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The search's entry point: a plan's corridor built, searched, and its candidates refined.

:func:`optimal_track` takes the kernel's arrays of one plan (``packing.kernel_parameters``:
the Earth model, the aircraft, the cruise level and Mach, the weather field in
``tables[FIELD]``), the route's ends and the start mass, and returns the track that minimises
the flight time (``time``) or the fuel burned (``fuel``), with the time and fuel it predicts
along it and along the great circle (the reference path) in the same air.

The corridor: stations evenly spaced along the reference (at most ``search_stage_m`` apart)
and at each of them ``lateral_nodes`` nodes evenly spaced across it (offset + right of the
direction of travel), at most ``corridor_fraction`` of the route's length either side of the
reference (between ``min_half_width_m`` and ``max_half_width_m``) and inside the lens that
``max_track_angle_deg`` leaves from both ends. For a 6,000 km route: 1,200 km either side, 41
nodes 60 km apart at 25 stations 250 km apart (about 1,000 nodes, 8,000 edges of at most 45
deg off the reference); for Zagreb-London (1,337 km), 267 km either side, 41 nodes 13 km
apart at 7 stations. It is searched (``graph``) and its candidates refined (``refine``) at
the track's stations, the search's and their middles.
"""

from dataclasses import dataclass
import math
from typing import Callable, Optional, Sequence, Tuple, TYPE_CHECKING

from cruise_planner.physics import layout as L
from cruise_planner.physics.errors import Canceled
from cruise_planner.physics.errors import InvalidRequest
from cruise_planner.physics.field_interpolation import level_table
from cruise_planner.physics.layout import G_PRESSURE
from cruise_planner.physics.layout import G_SEMI_MAJOR
from cruise_planner.physics.request import SEARCH_OBJECTIVES
from cruise_planner.physics.route_search.cost import edge_parts
from cruise_planner.physics.route_search.cost import field_cell_m
from cruise_planner.physics.route_search.cost import track_cost
from cruise_planner.physics.route_search.coverage import check_coverage
from cruise_planner.physics.route_search.coverage import corridor_rows
from cruise_planner.physics.route_search.geometry import bounds_m
from cruise_planner.physics.route_search.geometry import corridor_nodes
from cruise_planner.physics.route_search.geometry import geometry_vector
from cruise_planner.physics.route_search.geometry import latitudes_longitudes
from cruise_planner.physics.route_search.geometry import Reference
from cruise_planner.physics.route_search.geometry import track_nodes
from cruise_planner.physics.route_search.graph import corridor_search
from cruise_planner.physics.route_search.graph import distinct_candidates
from cruise_planner.physics.route_search.refine import refine
import numpy as np

if TYPE_CHECKING:
    from cruise_planner.physics.forecast_field import WeatherField


@dataclass(frozen=True)
class SearchSettings:
    """
    The corridor and the grid of the search (design constants; see the module docstring).

    The corridor's half-width is ``corridor_fraction`` of the route's length, bounded by
    ``min_half_width_m`` and ``max_half_width_m``; ``lateral_nodes`` (odd) span it; the search
    stations are at most ``search_stage_m`` apart (at least ``min_stages`` stages, at most
    half of ``max_waypoints`` + 1), the track's are them and their middles; no edge of the
    search is more than ``max_track_angle_deg`` off the reference.
    """

    corridor_fraction: float = 0.2
    min_half_width_m: float = 100000.0
    max_half_width_m: float = 1500000.0
    lateral_nodes: int = 41
    search_stage_m: float = 250000.0
    min_stages: int = 6
    #: At most this many waypoints (the track's stations between the ends).
    max_waypoints: int = 99
    max_track_angle_deg: float = 45.0
    max_newton_iterations: int = 20
    #: The search's distinct best tracks refined (see graph.distinct_candidates), within this
    #: fraction of the best one's objective.
    candidates: int = 3
    candidate_margin: float = 0.01
    #: Newton stops when a step gains less than this fraction of the objective, or when the
    #: step that would gain is shorter than step_tolerance_m (m) at every node.
    gain_tolerance: float = 1e-7
    step_tolerance_m: float = 1.0


@dataclass(frozen=True)
class OptimalTrack:
    """
    A track from the origin to the destination and what it is predicted to cost.

    ``latitude_deg`` / ``longitude_deg``: its nodes, origin and destination included (the
    waypoints are the ones in between); ``offset_m``: each node's lateral offset from the
    reference (+ right of the direction of travel), at ``station_m`` along it. ``time_s``
    and ``fuel_kg`` are predicted along the track, ``great_circle_time_s`` and
    ``great_circle_fuel_kg`` along the reference (the great circle, or the ellipsoid's
    geodesic), in the same air and with the same quadrature. ``half_width_m`` is the
    corridor's; ``iterations`` the refinement's Newton steps.
    """

    objective: str
    latitude_deg: np.ndarray
    longitude_deg: np.ndarray
    offset_m: np.ndarray
    station_m: np.ndarray
    time_s: float
    fuel_kg: float
    great_circle_time_s: float
    great_circle_fuel_kg: float
    half_width_m: float
    search_stations: int
    iterations: int

    @property
    def waypoint_count(self) -> int:
        """Return the number of waypoints (the nodes between the ends)."""
        return len(self.latitude_deg) - 2


@dataclass(frozen=True)
class _Corridor:
    """One search's corridor: its geometry, the search's grid, the track's stations, the air."""

    geometry: np.ndarray
    length_m: float
    half_width_m: float
    max_angle_rad: float
    #: The field's smaller cell side, m (inf without a field).
    cell_m: float
    #: (station_m, bases, directions, scales) at the track's stations (the search's are every
    #: other one of them).
    track_frames: Tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]
    search_station_m: np.ndarray
    #: The sub-intervals of an edge: the search's (coarse enough to rank tracks) and the
    #: track's (the refinement measures).
    search_parts: int
    track_parts: int
    #: The lateral offsets of a search station's nodes, m, spacing_m apart.
    offsets: np.ndarray
    spacing_m: float
    allowed: np.ndarray
    reach: int
    nodes: np.ndarray
    #: The field at the cruise level over the corridor's rows (weather.level_table).
    level: np.ndarray


def optimal_track(params: np.ndarray, tables: L.KernelTables, origin_deg: Sequence[float],
                  destination_deg: Sequence[float], mass_kg: float, objective: str = 'time',
                  search: SearchSettings = SearchSettings(),
                  weather: Optional['WeatherField'] = None,
                  progress: Optional[Callable[[str, float], bool]] = None) -> OptimalTrack:
    """
    Search the track that minimises ``objective`` ('time' or 'fuel'); see the module docstring.

    ``params`` / ``tables``: the kernel's arrays of the plan (``packing.kernel_parameters``:
    Earth model, aircraft, cruise altitude and Mach, the air; ``tables[FIELD]`` the weather
    field, or none: the ISA and the constant wind); ``origin_deg`` / ``destination_deg``
    (latitude, longitude); ``mass_kg`` the mass at the origin. ``weather`` is the WeatherField
    of ``tables[FIELD]``, to name its bounds when the corridor leaves it (InvalidRequest naming
    ``weather_id``). ``progress(phase, fraction)`` is told 'search' (0, then 1 when the
    graph is searched) and 'refine' (the fraction of the candidates refined); returning False
    cancels (Canceled).
    """
    if objective not in SEARCH_OBJECTIVES:
        raise InvalidRequest('route_objective', f'the search minimises time or fuel, got '
                             f'{objective!r}')
    with_fuel = objective == 'fuel'
    field = tables[L.FIELD]
    corridor = _corridor(params, field, origin_deg, destination_deg, search, weather)
    air = (corridor.geometry, params, field, corridor.level)
    _report(progress, 'search', 0.0)
    candidates = _search(corridor, with_fuel, mass_kg, air, search)
    _report(progress, 'search', 1.0)
    track, iterations = _refine_candidates(corridor, candidates, with_fuel, mass_kg, air,
                                           search, progress)
    return _measured(objective, corridor, track, iterations, mass_kg, air, origin_deg,
                     destination_deg)


def search_corridor(params: np.ndarray, field: np.ndarray, origin_deg: Sequence[float],
                    destination_deg: Sequence[float],
                    search: SearchSettings = SearchSettings(),
                    weather: Optional['WeatherField'] = None) -> _Corridor:
    """Return the corridor a search of these ends builds (its nodes, the field checked)."""
    return _corridor(params, field, origin_deg, destination_deg, search, weather)


def _report(progress, phase, fraction):
    """Tell progress (if any) the phase and its fraction done; Canceled if it returns False."""
    if progress is not None and progress(phase, fraction) is False:
        raise Canceled()


def _corridor(params, field, origin_deg, destination_deg, search, weather):
    """
    Return the _Corridor of a plan: its graph, the track's stations and the field over it.

    InvalidRequest (weather_id) if the field does not cover every node of the corridor.
    """
    geometry = geometry_vector(params, origin_deg)
    weathered = params[L.P_WEATHER] != 0.0
    reference = Reference(geometry, origin_deg, destination_deg)
    length_m = reference.length_m
    half_width_m = min(search.max_half_width_m,
                       max(search.min_half_width_m, search.corridor_fraction * length_m))
    max_angle = math.radians(search.max_track_angle_deg)
    cell_m = field_cell_m(params, field, geometry[G_SEMI_MAJOR])
    # The search stations, and the track's (them and their middles).
    stages = max(search.min_stages, math.ceil(length_m / search.search_stage_m))
    stages = min(stages, (search.max_waypoints + 1) // 2)
    track_frames = reference.frames(2 * stages + 1)
    station_m, bases, directions, scales = (array[::2] for array in track_frames)
    offsets = np.linspace(-half_width_m, half_width_m, search.lateral_nodes | 1)
    spacing_m = offsets[1] - offsets[0]
    bounds = bounds_m(station_m, length_m, half_width_m, max_angle)
    allowed = np.abs(offsets)[None, :] <= bounds[:, None] + 1e-6 * spacing_m
    reach = max(1, int(math.tan(max_angle) * station_m[1] / spacing_m + 1e-9))
    nodes = corridor_nodes(bases, directions, scales, offsets, geometry)
    level = np.zeros(1)
    if weathered:
        latitude, longitude = latitudes_longitudes(nodes[allowed], geometry)
        check_coverage(latitude, longitude, geometry, params, field, weather, half_width_m)
        level = level_table(geometry[G_PRESSURE], params, field,
                            *corridor_rows(params, field, latitude.min(), latitude.max()))
    return _Corridor(geometry=geometry, length_m=length_m, half_width_m=half_width_m,
                     max_angle_rad=max_angle, cell_m=cell_m, track_frames=track_frames,
                     search_station_m=station_m,
                     search_parts=edge_parts(station_m[1], cell_m, 4.0),
                     track_parts=edge_parts(track_frames[0][1], cell_m, 1.0),
                     offsets=offsets, spacing_m=spacing_m, allowed=allowed, reach=reach,
                     nodes=nodes, level=level)


def _search(corridor, with_fuel, mass_kg, air, search):
    """Search the corridor's graph; return its distinct best tracks (node indices), best first."""
    to_here, from_here, before, after = corridor_search(
        corridor.nodes, corridor.allowed, corridor.reach, with_fuel, corridor.search_parts,
        mass_kg, *air)
    if not math.isfinite(to_here[-1, len(corridor.offsets) // 2]):
        raise InvalidRequest('weather_id', 'no track through the corridor is flyable: the '
                             'wind is faster than the airspeed somewhere across every one')
    return distinct_candidates(to_here + from_here, before, after, search)


def _refine_candidates(corridor, candidates, with_fuel, mass_kg, air, search, progress):
    """Refine each candidate at the track's stations; return (the best, Newton steps)."""
    station_m, bases, directions, scales = corridor.track_frames
    parts = corridor.track_parts
    bounds = bounds_m(station_m, corridor.length_m, corridor.half_width_m,
                      corridor.max_angle_rad)
    curvature_step_m = max(1000.0, min(0.25 * corridor.cell_m, 0.1 * corridor.spacing_m))
    best = None
    iterations = 0
    for number, indices in enumerate(candidates):
        start = np.interp(station_m, corridor.search_station_m, corridor.offsets[indices])
        refined, value, steps = refine(bases, directions, scales, start, bounds, parts,
                                       with_fuel, mass_kg, air, curvature_step_m, search)
        iterations += steps
        if best is None or value < best[1]:
            best = (refined, value)
        _report(progress, 'refine', (number + 1) / len(candidates))
    return best[0], iterations


def _measured(objective, corridor, track, iterations, mass_kg, air, origin_deg,
              destination_deg):
    """Return the OptimalTrack of a refined track: its nodes, its and the reference's costs."""
    station_m, bases, directions, scales = corridor.track_frames
    geometry = corridor.geometry
    parts = corridor.track_parts
    times = np.empty(len(track))
    masses = np.empty(len(track))
    time_s, fuel_kg = track_cost(bases, directions, scales, track, parts, True, mass_kg,
                                 *air, times, masses)
    gc_time_s, gc_fuel_kg = track_cost(bases, directions, scales, np.zeros(len(track)), parts,
                                       True, mass_kg, *air, times, masses)
    latitude, longitude = latitudes_longitudes(
        track_nodes(bases, directions, scales, track, geometry), geometry)
    latitude_deg = np.degrees(latitude)
    longitude_deg = np.degrees((longitude + math.pi) % (2 * math.pi) - math.pi)
    latitude_deg[0], longitude_deg[0] = origin_deg
    latitude_deg[-1], longitude_deg[-1] = destination_deg
    return OptimalTrack(objective=objective, latitude_deg=latitude_deg,
                        longitude_deg=longitude_deg, offset_m=track, station_m=station_m,
                        time_s=float(time_s), fuel_kg=float(fuel_kg),
                        great_circle_time_s=float(gc_time_s),
                        great_circle_fuel_kg=float(gc_fuel_kg),
                        half_width_m=corridor.half_width_m,
                        search_stations=len(corridor.search_station_m), iterations=iterations)
