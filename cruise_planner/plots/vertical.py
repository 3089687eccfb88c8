# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The vertical profile of a complete flight beside its map: altitude and speed, TOC, TOD, steps.

:func:`vertical_profile_figure` draws the ground tracks on the map (left, TOC and TOD marked
where they lie on the track) and, against the distance flown (right): the altitude, the true
airspeed and ground speed, and the Mach number, one line per model, the top of climb and of
descent marked on each panel at the distance of the model's ``FlightProfile``
(``top_of_climb`` / ``top_of_descent``; the profile's distances are flown from 1,500 ft above
the departure, as the trajectory's ``distance_m``). It returns the figure and the marks'
positions, so that a caller (a test) can check where they are drawn. The step climbs the
planner chose (``--levels auto``) are marked as TOC and TOD, named by their levels.
"""

from typing import Any, Dict, Mapping, Sequence, Tuple

from cruise_planner.conversion.plot_data import RouteEnds, split_models
from cruise_planner.physics.flight_results import FlightProfile
from cruise_planner.plots.maps import ground_track_axes
from cruise_planner.plots.style import distance_km, figure_title, finish_axes, model_style
from cruise_planner.plots.style import plain_numbers
from matplotlib.figure import Figure
import numpy as np

#: File name of the figure (before the prefix), drawn for a plan with complete flights.
VERTICAL_FIGURE_NAME = 'vertical_profile.png'
TOP_OF_CLIMB, TOP_OF_DESCENT = 'TOC', 'TOD'
#: The marks of the profiles: {earth_model: {'TOC'/'TOD': (distance flown km, altitude m)}}.
Marks = Dict[str, Dict[str, Tuple[float, float]]]


def profile_marks(profile: FlightProfile) -> Dict[str, Tuple[float, float]]:
    """Return {'TOC'/'TOD': (distance flown km, altitude m)} of a flight profile."""
    marks = {}
    if profile.level_reached:
        marks[TOP_OF_CLIMB] = (profile.top_of_climb.distance_m / 1000.0,
                               profile.top_of_climb.altitude_m)
    marks[TOP_OF_DESCENT] = (profile.top_of_descent.distance_m / 1000.0,
                             profile.top_of_descent.altitude_m)
    return marks


def _mark_panels(axes, name, index, marks):
    # A vertical line at each mark on every panel, a dot and its name on the altitude.
    style = model_style(name, index)
    for mark, (x_km, altitude_m) in marks.items():
        for ax in axes:
            ax.axvline(x_km, color=style['color'], linestyle=':', linewidth=1.0,
                       gid=f'{name}:{mark}')
        axes[0].plot(x_km, altitude_m, marker='v' if mark == TOP_OF_DESCENT else '^',
                     markersize=7, color=style['color'], linestyle='none')
        axes[0].annotate(mark, (x_km, altitude_m), textcoords='offset points',
                         xytext=(4, 6), fontsize=8, color=style['color'], fontweight='bold')


def _mark_map(ax, name, index, trajectory, marks):
    # Where the marks lie on the ground track (interpolated at their distance flown).
    style = model_style(name, index)
    x = distance_km(trajectory)
    for mark, (x_km, _) in marks.items():
        lon = float(np.interp(x_km, x, trajectory.longitude_deg))
        lat = float(np.interp(x_km, x, trajectory.latitude_deg))
        ax.plot(lon, lat, marker='D', markersize=5, color=style['color'], linestyle='none',
                zorder=5)
        ax.annotate(mark, (lon, lat), textcoords='offset points', xytext=(5, -10), fontsize=8,
                    color=style['color'])


def step_marks(trajectory: Any, steps: Sequence[Tuple[float, int, int]]
               ) -> Dict[str, Tuple[float, float]]:
    """
    Return {'FL350-370': (distance km, altitude m)} of a plan's step climbs on a trajectory.

    At the step's distance along the route (``vertical_plan.steps``' ``at_distance_m``), the
    altitude the trajectory has there (the step's start).
    """
    x = distance_km(trajectory)
    return {f'FL{a:03d}-{b:03d}': (at_m / 1000.0, float(np.interp(at_m / 1000.0, x,
                                                                  trajectory.altitude_m)))
            for at_m, a, b in steps}


def vertical_profile_figure(models: Mapping, profiles: Mapping[str, FlightProfile],
                            route: RouteEnds, title: str = '',
                            steps: Sequence[Tuple[float, int, int]] = ()
                            ) -> Tuple[Figure, Marks]:
    """
    Return the figure (map left; altitude, speeds and Mach right) and its marks.

    ``models`` as for every figure (``{earth_model: Trajectory, (Trajectory, Summary) or
    ModelResult}``), ``profiles`` ``{earth_model: FlightProfile}`` of the complete flights
    among them (a model without one is drawn unmarked). The marks are ``{earth_model:
    {'TOC'/'TOD': (distance flown km, altitude m)}}`` (TOC left out where the climb did not
    reach the level), and each step climb of ``steps`` ((at_distance_m, from_fl, to_fl), the
    planner's choice: ``VerticalPlan.steps``) as ``'FL350-370'``.
    """
    trajectories, summaries = split_models(models)
    fig = Figure(figsize=(15.0, 7.6), layout='constrained')
    grid = fig.add_gridspec(3, 2, width_ratios=(1.0, 1.15))
    ax_map = fig.add_subplot(grid[:, 0])
    ground_track_axes(ax_map, trajectories, summaries, route, legend_size=8)
    ax_alt = fig.add_subplot(grid[0, 1])
    ax_speed = fig.add_subplot(grid[1, 1], sharex=ax_alt)
    ax_mach = fig.add_subplot(grid[2, 1], sharex=ax_alt)
    marks: Marks = {}
    for index, (name, trajectory) in enumerate(trajectories.items()):
        style = model_style(name, index)
        x = distance_km(trajectory)
        ax_alt.plot(x, trajectory.altitude_m, linewidth=1.6, **style)
        ax_speed.plot(x, trajectory.true_airspeed_mps, linewidth=1.6,
                      **dict(style, label=style['label'] + ' TAS'))
        ax_speed.plot(x, trajectory.ground_speed_mps, linewidth=1.0, color=style['color'],
                      linestyle=':', label=style['label'] + ' ground speed')
        ax_mach.plot(x, trajectory.mach, linewidth=1.6, **style)
        if name in profiles:
            marks[name] = dict(profile_marks(profiles[name]), **step_marks(trajectory, steps))
            _mark_panels((ax_alt, ax_speed, ax_mach), name, index, marks[name])
            _mark_map(ax_map, name, index, trajectory, marks[name])
    ax_alt.margins(y=0.12)   # room above the level for the marks' names
    ax_map.set_title('Ground track; TOC and TOD where they lie on it', fontsize=9)
    ax_alt.set_ylabel('altitude [m]')
    ax_speed.set_ylabel('speed [m/s]')
    ax_mach.set_ylabel('Mach [-]')
    ax_mach.set_xlabel('distance flown from 1,500 ft above the departure [km]')
    ax_alt.set_title('Altitude: climb to the top of climb (TOC), cruise, idle descent from '
                     'the top of descent (TOD)', fontsize=10)
    ax_speed.set_title('True airspeed (solid) and ground speed (dotted)', fontsize=10)
    ax_mach.set_title('Mach number', fontsize=10)
    for ax in (ax_alt, ax_speed, ax_mach):
        plain_numbers(ax)
        finish_axes(ax)
    ax_alt.tick_params(labelbottom=False)
    ax_speed.tick_params(labelbottom=False)
    fig.suptitle(figure_title('Vertical profile of the complete flight', title),
                 fontweight='bold')
    return fig, marks
