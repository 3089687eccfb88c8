# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Profile figures along the path: coefficients, angles, cross-track, and the overview.

Each takes ``models``, a mapping ``{earth_model: Trajectory}`` (or
``{earth_model: (Trajectory, Summary)}``: ``conversion.plot_data.split_models``), and
returns a matplotlib Figure with one line per model, against the distance flown.
"""

from typing import Mapping

from cruise_planner.conversion.plot_data import RouteEnds, split_models
from cruise_planner.plots.maps import ground_track_axes
from cruise_planner.plots.style import distance_km, figure_title, finish_axes, format_length
from cruise_planner.plots.style import min_span, model_style, plain_numbers
from matplotlib.axes import Axes
from matplotlib.figure import Figure
import numpy as np


def coefficients_figure(models: Mapping, title: str = '') -> Figure:
    """Figure of the lift and drag coefficients along the path, one line per model."""
    trajectories, _ = split_models(models)
    fig = Figure(figsize=(9.0, 6.4), layout='constrained')
    ax_cl, ax_cd = fig.subplots(2, 1, sharex=True)
    for index, (name, trajectory) in enumerate(trajectories.items()):
        style = model_style(name, index)
        x = distance_km(trajectory)
        ax_cl.plot(x, trajectory.lift_coefficient, linewidth=1.6, **style)
        ax_cd.plot(x, trajectory.drag_coefficient, linewidth=1.6, **style)
    ax_cl.set_ylabel('lift coefficient $C_L$ [-]')
    ax_cd.set_ylabel('drag coefficient $C_D$ [-]')
    ax_cd.set_xlabel('distance flown [km]')
    for ax in (ax_cl, ax_cd):
        plain_numbers(ax)
        finish_axes(ax)
    ax_cl.set_title('Lift coefficient along the path (falls as fuel burns off)', fontsize=10)
    ax_cd.set_title('Drag coefficient along the path', fontsize=10)
    fig.suptitle(figure_title('Aerodynamic coefficients', title), fontweight='bold')
    return fig


def angles_figure(models: Mapping, title: str = '') -> Figure:
    """Figure of the flight-path, course (and heading) and bank angles along the path."""
    trajectories, _ = split_models(models)
    fig = Figure(figsize=(9.0, 8.4), layout='constrained')
    ax_gamma, ax_course, ax_bank = fig.subplots(3, 1, sharex=True)
    for index, (name, trajectory) in enumerate(trajectories.items()):
        style = model_style(name, index)
        x = distance_km(trajectory)
        ax_gamma.plot(x, np.degrees(trajectory.flight_path_angle_rad), linewidth=1.6, **style)
        course = np.degrees(np.unwrap(trajectory.course_rad))
        heading = np.degrees(np.unwrap(trajectory.heading_rad))
        ax_course.plot(x, course, linewidth=1.6, **dict(style, label=style['label'] + ' course'))
        if np.max(np.abs(heading - course)) > 0.01:
            ax_course.plot(x, heading, linewidth=1.1, color=style['color'], linestyle=':',
                           label=style['label'] + ' heading')
        bank = np.degrees(trajectory.bank_angle_rad)
        label = f"{style['label']} (mean {np.mean(bank):+.3f} deg)"
        ax_bank.plot(x, bank, linewidth=1.6, **dict(style, label=label))
    ax_gamma.axhline(0.0, color='grey', linewidth=0.6)
    ax_bank.axhline(0.0, color='grey', linewidth=0.6)
    min_span(ax_gamma, 0.02, center=0.0)
    min_span(ax_course, 0.5)
    min_span(ax_bank, 0.02)
    ax_gamma.set_ylabel(r'flight-path angle $\gamma$ [deg]')
    ax_course.set_ylabel(r'course $\chi$, heading $\psi$' '\n[deg from north]')
    ax_bank.set_ylabel(r'bank angle $\mu$ [deg]' '\n(+ right wing down)')
    ax_bank.set_xlabel('distance flown [km]')
    ax_gamma.set_title('Flight-path angle (level cruise)', fontsize=10)
    ax_course.set_title('Course over ground and heading (dotted, where the wind makes '
                        'them differ)', fontsize=10)
    ax_bank.set_title('Bank angle', fontsize=10)
    for ax in (ax_gamma, ax_course, ax_bank):
        plain_numbers(ax)
        finish_axes(ax)
    fig.suptitle(figure_title('Flight-path, course and bank angles', title), fontweight='bold')
    return fig


def _cross_track_unit(trajectory):
    """(peak |cross-track| [m], scale, unit): metres below 1 km, else km."""
    peak = float(np.max(np.abs(trajectory.cross_track_m)))
    return (peak, 1.0, 'm') if peak < 1000.0 else (peak, 1000.0, 'km')


def cross_track_axes(ax: Axes, trajectories: Mapping, unit: str,
                     labels_with_peak: bool = False) -> None:
    """
    Draw the cross-track deviation of the given models into ax, in m or km.

    ``trajectories``: ``{earth_model: (index, Trajectory)}``, the index choosing the style.
    """
    scale = 1.0 if unit == 'm' else 1000.0
    peaks = []
    for name, (index, trajectory) in trajectories.items():
        style = model_style(name, index)
        cross = np.asarray(trajectory.cross_track_m)
        peak = float(np.max(np.abs(cross)))
        peaks.append(peak)
        if labels_with_peak:
            style['label'] += f' (max |deviation| {format_length(peak)})'
        ax.plot(distance_km(trajectory), cross / scale, linewidth=1.7, **style)
    ax.axhline(0.0, color='grey', linewidth=0.6)
    min_span(ax, 0.02 if unit == 'm' else 1.0, center=0.0 if max(peaks) == 0.0 else None)
    ax.set_ylabel(f'cross-track [{unit}]')


def cross_track_figure(models: Mapping, title: str = '') -> Figure:
    """
    Figure of the cross-track deviation from the great circle along the path.

    Top: every model on one scale in km (where the models differ). Below: one panel per
    model on its own scale, in metres when it stays within 1 km, so that a model that holds
    the great circle is readable too.
    """
    trajectories, _ = split_models(models)
    indexed = {name: (i, t) for i, (name, t) in enumerate(trajectories.items())}
    count = len(trajectories)
    fig = Figure(figsize=(9.0, 3.0 + 2.3 * count), layout='constrained')
    axes = fig.subplots(1 + count, 1, sharex=True, squeeze=False)[:, 0]
    cross_track_axes(axes[0], indexed, 'km')
    axes[0].set_title('All models, same scale (+ right of the direction of flight)',
                      fontsize=10)
    for ax, (name, (index, trajectory)) in zip(axes[1:], indexed.items()):
        _, _, unit = _cross_track_unit(trajectory)
        cross_track_axes(ax, {name: (index, trajectory)}, unit, labels_with_peak=True)
        ax.set_title(f"{model_style(name, index)['label']} only, in "
                     f"{'metres' if unit == 'm' else 'km'}", fontsize=10)
    axes[-1].set_xlabel('distance flown [km]')
    for ax in axes:
        plain_numbers(ax)
        finish_axes(ax)
    fig.suptitle(figure_title('Deviation from the great circle', title), fontweight='bold')
    return fig


def overview_figure(models: Mapping, route: RouteEnds, title: str = '') -> Figure:
    """
    One-look summary: ground tracks (left), cross-track in km and in metres (right).

    The right-hand bottom panel shows the models that stay within 1 km of the great circle,
    in metres; it is left out when there are none.
    """
    trajectories, summaries = split_models(models)
    indexed = {name: (i, t) for i, (name, t) in enumerate(trajectories.items())}
    close = {name: value for name, value in indexed.items()
             if _cross_track_unit(value[1])[2] == 'm'}
    fig = Figure(figsize=(14.0, 6.4), layout='constrained')
    grid = fig.add_gridspec(2 if close else 1, 2, width_ratios=(1.1, 1.0))
    ground_track_axes(fig.add_subplot(grid[:, 0]), trajectories, summaries, route,
                      legend_size=8)
    top = fig.add_subplot(grid[0, 1])
    cross_track_axes(top, indexed, 'km')
    top.set_title('Deviation from the great circle, all models [km]', fontsize=10)
    axes = [top]
    if close:
        bottom = fig.add_subplot(grid[1, 1], sharex=top)
        cross_track_axes(bottom, close, 'm', labels_with_peak=True)
        names = ', '.join(model_style(name, i)['label'] for name, (i, _) in close.items())
        bottom.set_title(f'The same for {names}, in metres', fontsize=10)
        top.tick_params(labelbottom=False)
        axes.append(bottom)
    axes[-1].set_xlabel('distance flown [km]')
    for ax in axes:
        plain_numbers(ax)
        finish_axes(ax)
    fig.suptitle(figure_title('Ground track and deviation from the great circle', title),
                 fontweight='bold')
    return fig
