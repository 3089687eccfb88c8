# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Writing the figures as PNG files: one figure, a plan's whole set, or a recorded source's.

Every ``draw_*`` function takes ``models``, a mapping ``{earth_model: Trajectory}`` (or
``{earth_model: (Trajectory, Summary)}``), and an output directory, writes one PNG and
returns its path. :func:`draw_all` draws the whole set of one plan; :func:`draw_plan` a
RoutePlan's (with its replays, searched track and, for complete flights, the vertical profile
beside the map: :func:`draw_vertical_profile`); :func:`plot_command` every plot set of a
``cruise-planner plan --json`` file or of a bag recorded by the logger node, as
:mod:`cruise_planner.conversion.plot_data` reads them (one set per route_id).
"""

from dataclasses import replace
from typing import Any, Dict, Mapping, Optional, Sequence, TYPE_CHECKING, Union

from cruise_planner.conversion.plot_data import load_source, route_from_request, RouteEnds
from cruise_planner.conversion.plot_data import route_from_trajectories, with_place_names
from cruise_planner.plots.comparison import optimal_track_figure, replay_figure
from cruise_planner.plots.comparison import searched_track_figure
from cruise_planner.plots.maps import ground_track_figure
from cruise_planner.plots.profiles import angles_figure, coefficients_figure
from cruise_planner.plots.profiles import cross_track_figure, overview_figure
from cruise_planner.plots.style import save
from cruise_planner.plots.vertical import VERTICAL_FIGURE_NAME, vertical_profile_figure

if TYPE_CHECKING:
    import os

    from cruise_planner.physics.request import RouteRequest
    from cruise_planner.physics.results import OptimizedRoute, Replay, RoutePlan

#: File names of one figure set (before the prefix), in drawing order.
FIGURE_NAMES = ('coefficients.png', 'angles.png', 'ground_track.png', 'cross_track.png',
                'overview.png')
#: File name of the replay figure (before the prefix), drawn when a plan has replays.
REPLAY_FIGURE_NAME = 'replay.png'
#: File name of the optimal track's figure, drawn when a plan has a searched track.
OPTIMAL_FIGURE_NAME = 'optimal_track.png'


def draw_coefficients(models: Mapping, out_dir: str, prefix: str = '', title: str = '') -> str:
    """Write <prefix>coefficients.png (CL and CD along the path); return its path."""
    return save(coefficients_figure(models, title), out_dir, prefix, 'coefficients.png')


def draw_angles(models: Mapping, out_dir: str, prefix: str = '', title: str = '') -> str:
    """Write <prefix>angles.png (flight-path, course and bank angles); return its path."""
    return save(angles_figure(models, title), out_dir, prefix, 'angles.png')


def draw_ground_track(models: Mapping, out_dir: str, route: Optional[RouteEnds] = None,
                      prefix: str = '', title: str = '') -> str:
    """Write <prefix>ground_track.png (tracks and great circle); return its path."""
    route = route or route_from_trajectories(models)
    return save(ground_track_figure(models, route, title), out_dir, prefix,
                'ground_track.png')


def draw_cross_track(models: Mapping, out_dir: str, prefix: str = '', title: str = '') -> str:
    """Write <prefix>cross_track.png (deviation from the great circle); return its path."""
    return save(cross_track_figure(models, title), out_dir, prefix, 'cross_track.png')


def draw_overview(models: Mapping, out_dir: str, route: Optional[RouteEnds] = None,
                  prefix: str = '', title: str = '') -> str:
    """Write <prefix>overview.png (ground track and cross-track side by side); its path."""
    route = route or route_from_trajectories(models)
    return save(overview_figure(models, route, title), out_dir, prefix, 'overview.png')


def draw_all(models: Mapping, out_dir: str, prefix: str = '',
             route: Optional[RouteEnds] = None, title: str = '') -> list:
    """
    Draw every figure of one plan into out_dir; return the list of files written.

    ``route`` (RouteEnds) gives the great circle's end points; without it they are
    reconstructed from the trajectories (:func:`route_from_trajectories`). ``title`` is
    appended to every figure's title (e.g. the route id and the wind).
    """
    route = with_place_names(route or route_from_trajectories(models))
    return [draw_coefficients(models, out_dir, prefix, title),
            draw_angles(models, out_dir, prefix, title),
            draw_ground_track(models, out_dir, route, prefix, title),
            draw_cross_track(models, out_dir, prefix, title),
            draw_overview(models, out_dir, route, prefix, title)]


def draw_plan(route_plan: 'RoutePlan', out_dir: str, prefix: str = '', title: str = '') -> list:
    """
    Draw every figure of a RoutePlan into out_dir (its route, waypoints and replays).

    The ground-track figures (ground_track.png, overview.png) are maps: land, coastlines and
    country borders under the tracks, the route's points labelled. A plan with a searched
    track (``RoutePlan.optimized``) draws its tracks against the great circle of its ends
    (the track's waypoints are not labelled there) and adds optimal_track.png. Returns the
    files written.
    """
    request: RouteRequest = route_plan.request
    optimized: Optional[OptimizedRoute] = route_plan.optimized
    searched = optimized is not None and bool(optimized.waypoints)
    route = route_from_request(replace(request, waypoints=()) if searched else request)
    files = draw_all({m.earth_model: m for m in route_plan.models}, out_dir, prefix, route,
                     title)
    if route_plan.replays:
        files.append(draw_replays(route_plan, out_dir, route, prefix, title))
    if searched:
        files.append(draw_optimal_track(route_plan, out_dir, prefix, title))
    profiles = {m.earth_model: m.profile for m in route_plan.models if m.profile is not None}
    if profiles:
        steps = () if route_plan.vertical is None else route_plan.vertical.steps
        files.append(draw_vertical_profile({m.earth_model: m for m in route_plan.models},
                                           profiles, out_dir, route, prefix, title, steps))
    return files


def draw_vertical_profile(models: Mapping, profiles: Mapping, out_dir: str,
                          route: Optional[RouteEnds] = None, prefix: str = '',
                          title: str = '', steps: Sequence = ()) -> str:
    """
    Write <prefix>vertical_profile.png (:func:`vertical.vertical_profile_figure`); its path.

    ``profiles``: ``{earth_model: FlightProfile}`` of the complete flights among ``models``;
    ``steps``: the step climbs the planner chose, (at_distance_m, from_fl, to_fl).
    """
    route = with_place_names(route or route_from_trajectories(models))
    figure, _ = vertical_profile_figure(models, profiles, route, title, steps)
    return save(figure, out_dir, prefix, VERTICAL_FIGURE_NAME)


def draw_optimal_track(route_plan: 'RoutePlan', out_dir: Union[str, 'os.PathLike[str]'],
                       prefix: str = '', title: str = '') -> str:
    """Write <prefix>optimal_track.png (:func:`optimal_track_figure`); return its path."""
    return save(optimal_track_figure(route_plan, title), out_dir, prefix, OPTIMAL_FIGURE_NAME)


def draw_replays(replays: Union['RoutePlan', Sequence['Replay'], Dict[str, Any]], out_dir: str,
                 route: Optional[RouteEnds] = None, prefix: str = '', title: str = '') -> str:
    """
    Write <prefix>replay.png (the replayed tracks, see replay_figure); return its path.

    ``replays``: a RoutePlan (its route is then the default ``route``), a list of Replays or
    the JSON mapping ``comparison.replay``.
    """
    if route is None:
        if not hasattr(replays, 'request'):
            raise ValueError('draw_replays: give the route when replays are not a RoutePlan')
        route = route_from_request(replays.request)
    route = with_place_names(route)
    return save(replay_figure(replays, route, title), out_dir, prefix, REPLAY_FIGURE_NAME)


def plot_command(source_path: str, out_dir: str) -> list:
    """Draw every figure of a plan JSON file or a bag into out_dir; return the files."""
    files = []
    for plot_set in load_source(source_path):
        files.extend(draw_all(plot_set.models, out_dir, plot_set.prefix, plot_set.route,
                              plot_set.title))
        if plot_set.replays:
            files.append(draw_replays(plot_set.replays, out_dir, plot_set.route,
                                      plot_set.prefix, plot_set.title))
        optimized = plot_set.optimized
        if optimized is not None and optimized.waypoints:
            trajectory, summary = plot_set.models[optimized.earth_model]
            files.append(save(searched_track_figure(optimized, trajectory, summary,
                                                    plot_set.route, plot_set.title),
                              out_dir, plot_set.prefix, OPTIMAL_FIGURE_NAME))
        if plot_set.profiles:
            files.append(draw_vertical_profile(plot_set.models, plot_set.profiles, out_dir,
                                               plot_set.route, plot_set.prefix,
                                               plot_set.title, plot_set.steps))
    return files
