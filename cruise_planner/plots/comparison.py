# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Comparison figures: a plan against another way of flying it (replays, the searched track).

:func:`replay_figure` shows each simpler model's plan flown open loop in the
rotating-ellipsoid world against the WGS-84 geodesic; :func:`optimal_track_figure` the
searched track of a plan with a route objective, flown, beside the great circle.
"""

from dataclasses import replace
from typing import Any, Dict, Sequence, TYPE_CHECKING, Union

from cruise_planner.conversion.plot_data import replay_tracks, route_from_request, RouteEnds
from cruise_planner.conversion.plot_data import with_place_names
from cruise_planner.physics.earth_models import earth_model
from cruise_planner.plots.maps import draw_map, geodesic_deg, great_circle_deg
from cruise_planner.plots.maps import locally_true_shape
from cruise_planner.plots.style import figure_title, finish_axes, format_length
from cruise_planner.plots.style import GEODESIC_STYLE, GREAT_CIRCLE_STYLE, model_style
from cruise_planner.plots.style import OPTIMAL_COLOR, plain_numbers
from matplotlib.figure import Figure
import numpy as np

if TYPE_CHECKING:
    from cruise_planner.physics.request import RouteRequest
    from cruise_planner.physics.results import (
        OptimizedRoute, Replay, RoutePlan, Summary, Trajectory)


def optimal_track_figure(route_plan: 'RoutePlan', title: str = '') -> Figure:
    """
    Map of a searched track flown (``RoutePlan.optimized``) beside the great circle.

    The flown trajectory of the searched model (solid, gid ``optimal_track``), the track's
    waypoints (dots), and the great circle (or WGS-84 geodesic) of the ends (dashed, gid
    ``great_circle``), each labelled with its flight time and fuel; the title gives the saving.
    """
    optimized: OptimizedRoute = route_plan.optimized  # type: ignore[assignment]  # object
    request: RouteRequest = route_plan.request
    result = route_plan.model(optimized.earth_model)
    route = route_from_request(replace(request, waypoints=()))
    return searched_track_figure(optimized, result.trajectory, result.summary, route, title)


def searched_track_figure(optimized: 'OptimizedRoute', trajectory: 'Trajectory',
                          summary: 'Summary', route: RouteEnds, title: str = '') -> Figure:
    """
    :func:`optimal_track_figure` from its parts (a plan JSON's, for ``cruise-planner plot``).

    ``optimized``: the OptimizedRoute; ``trajectory``/``summary``: the flown plan of its
    ``earth_model``; ``route``: the RouteEnds of the ends.
    """
    route = with_place_names(route)
    fig = Figure(figsize=(10.0, 6.6), layout='constrained')
    ax = fig.subplots()
    if earth_model(optimized.earth_model).ellipsoidal:
        gc_lat, gc_lon = geodesic_deg(route)
        reference = 'WGS-84 geodesic'
    else:
        gc_lat, gc_lon = great_circle_deg(route)
        reference = 'great circle'
    ax.plot(gc_lon, gc_lat, gid='great_circle', zorder=3,
            label=f'{reference}: {optimized.great_circle_time_s / 60:.1f} min, '
                  f'{optimized.great_circle_fuel_kg:,.0f} kg', **GREAT_CIRCLE_STYLE)
    ax.plot(trajectory.longitude_deg, trajectory.latitude_deg, color=OPTIMAL_COLOR,
            linewidth=2.6, gid='optimal_track', zorder=2,
            label=f'least-{optimized.objective} track flown: {summary.flight_time_s / 60:.1f} '
                  f'min, {summary.fuel_burned_kg:,.0f} kg')
    ax.plot([w[2] for w in optimized.waypoints], [w[1] for w in optimized.waypoints],
            marker='.', markersize=5, color=OPTIMAL_COLOR, linestyle='none', zorder=4,
            gid='optimal_waypoints', label=f'its {len(optimized.waypoints)} waypoints')
    for lon, lat, place, marker, size in (
            (route.origin_longitude_deg, route.origin_latitude_deg,
             route.origin_name or 'origin', '^', 10),
            (route.destination_longitude_deg, route.destination_latitude_deg,
             route.destination_name or 'destination', '*', 15)):
        ax.plot(lon, lat, marker=marker, markersize=size, color='black', linestyle='none',
                zorder=5)
        ax.annotate(place, (lon, lat), textcoords='offset points', xytext=(0, 10),
                    ha='center', fontsize=9, fontweight='bold', zorder=6)
    locally_true_shape(ax, route)
    draw_map(ax, np.concatenate([gc_lon, trajectory.longitude_deg]),
             np.concatenate([gc_lat, trajectory.latitude_deg]))
    ax.set_xlabel('longitude [deg east]')
    ax.set_ylabel('latitude [deg north]')
    ax.grid(True, alpha=0.35)
    ax.legend(loc='best', fontsize=9, framealpha=0.9)
    ax.set_title(f'{optimized.earth_model.replace("_", " ")}, flown by the equations of motion: '
                 f'saves {optimized.saving_s / 60:.1f} min and {optimized.saving_kg:,.0f} kg',
                 fontsize=9)
    fig.suptitle(figure_title(f'Least-{optimized.objective} track against the {reference}',
                              title), fontweight='bold')
    return fig


def replay_figure(replays: Union['RoutePlan', Sequence['Replay'], Dict[str, Any]],
                  route: RouteEnds, title: str = '') -> Figure:
    """
    Figure of each simpler model's plan flown open loop in the rotating-ellipsoid world.

    Left: the replayed ground tracks against the WGS-84 geodesic, each end annotated with
    its distance from the destination. Right: the distance from the geodesic against time.
    ``replays``: a RoutePlan, a list of Replays or the JSON mapping ``comparison.replay``.
    """
    tracks = replay_tracks(replays)
    if not tracks:
        raise ValueError('no replays to draw')
    fig = Figure(figsize=(14.0, 6.4), layout='constrained')
    ax_map, ax_cross = fig.subplots(1, 2, width_ratios=(1.1, 1.0))
    destination = route.destination_name or 'destination'
    for index, track in enumerate(tracks):
        style = model_style(track.model, index)
        style['label'] = f"{style['label']} plan (ends {format_length(track.miss_m)} away)"
        ax_map.plot(track.longitude_deg, track.latitude_deg, linewidth=2.4, alpha=0.8,
                    zorder=2, **style)
        ax_map.plot(track.longitude_deg[-1], track.latitude_deg[-1], marker='o', markersize=6,
                    color=style['color'], linestyle='none', zorder=3)
        ax_map.annotate(f'{format_length(track.miss_m)} from {destination}',
                        (track.longitude_deg[-1], track.latitude_deg[-1]),
                        textcoords='offset points', xytext=(8, -4 - 10 * index), fontsize=8,
                        color=style['color'], fontweight='bold')
        ax_cross.plot(track.time_s / 60.0, track.cross_track_m / 1000.0, linewidth=1.8,
                      **dict(style, label=f"{model_style(track.model, index)['label']} plan "
                                          f'(max {format_length(track.max_deviation_m)})'))
    geo_lat, geo_lon = geodesic_deg(route)
    ax_map.plot(geo_lon, geo_lat, label='WGS-84 geodesic (shortest route)', gid='geodesic',
                zorder=4, **GEODESIC_STYLE)
    for lon, lat, place, role, marker, size in (
            (route.origin_longitude_deg, route.origin_latitude_deg, route.origin_name,
             'origin', '^', 10),
            (route.destination_longitude_deg, route.destination_latitude_deg,
             route.destination_name, 'destination', '*', 15)):
        ax_map.plot(lon, lat, marker=marker, markersize=size, color='black', linestyle='none',
                    label=f'{role} ({place})' if place else role, zorder=5)
    locally_true_shape(ax_map, route)
    ax_map.set_xlabel('longitude [deg east]')
    ax_map.set_ylabel('latitude [deg north]')
    ax_map.set_title('Replayed ground tracks; dots: where each plan really ends', fontsize=10)
    ax_cross.axhline(0.0, color='grey', linewidth=0.6)
    ax_cross.set_xlabel('time since departure [min]')
    ax_cross.set_ylabel('distance from the geodesic [km]\n(+ right of the direction of flight)')
    ax_cross.set_title('Drift from the geodesic', fontsize=10)
    plain_numbers(ax_cross)
    for ax in (ax_map, ax_cross):
        finish_axes(ax)
    fig.suptitle(figure_title('Each plan flown open loop (thrust, lift coefficient, bank) on '
                              'the rotating WGS-84 Earth', title), fontweight='bold')
    return fig
