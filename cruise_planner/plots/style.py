# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The figures' common style: each model's line, the colours, axes helpers and saving a PNG.

Every figure module draws with these, so a model looks the same in every figure and every
PNG is written at the same resolution.
"""

import os
from typing import Any, Dict, Optional, TYPE_CHECKING, Union

from cruise_planner.conversion.plot_data import MODEL_COLORS
from matplotlib.axes import Axes
from matplotlib.figure import Figure
from matplotlib.ticker import ScalarFormatter
import numpy as np

if TYPE_CHECKING:
    from cruise_planner.physics.results import Trajectory

DPI = 130

# The rotating sphere is dashed: drawn after the sphere, it lets that line show through where
# the two coincide (ground track, course, cross-track).
MODEL_STYLES = {
    'flat': {'color': MODEL_COLORS['flat'], 'label': 'flat Earth', 'linestyle': '-'},
    'sphere': {'color': MODEL_COLORS['sphere'], 'label': 'sphere', 'linestyle': '-'},
    'rotating_sphere': {'color': MODEL_COLORS['rotating_sphere'], 'label': 'rotating sphere',
                        'linestyle': '--'},
    'rotating_ellipsoid': {'color': MODEL_COLORS['rotating_ellipsoid'],
                           'label': 'rotating ellipsoid (WGS-84)', 'linestyle': '-'},
}
FALLBACK_COLORS = ('#7570b3', '#e7298a', '#66a61e', '#a6761d')
GREAT_CIRCLE_STYLE: Dict[str, Any] = {'color': 'black', 'linestyle': '--', 'linewidth': 1.2}
LAND_COLOR, SEA_COLOR = '#f1efe6', '#e3eef6'
COAST_COLOR, BORDER_COLOR = '#8c8c8c', '#a0a0a0'
GEODESIC_STYLE: Dict[str, Any] = {'color': 'black', 'linestyle': '--', 'linewidth': 1.2}
OPTIMAL_COLOR = '#d62728'


def model_style(name: str, index: int) -> dict:
    """Return the line style (color, label, linestyle) of model name, the index-th drawn."""
    if name in MODEL_STYLES:
        return dict(MODEL_STYLES[name])
    return {'color': FALLBACK_COLORS[index % len(FALLBACK_COLORS)],
            'label': name.replace('_', ' '), 'linestyle': '-'}


def distance_km(trajectory: 'Trajectory') -> np.ndarray:
    """Return the distance flown of a trajectory in km (the x axis of the profiles)."""
    return np.asarray(trajectory.distance_m) / 1000.0


def min_span(ax: Axes, span: float, center: Optional[float] = None) -> None:
    """Widen the y range of ax to at least span (so that noise around a constant reads 0)."""
    low, high = ax.get_ylim()
    if high - low < span:
        middle = 0.5 * (low + high) if center is None else center
        ax.set_ylim(middle - span / 2.0, middle + span / 2.0)


def plain_numbers(ax: Axes) -> None:
    """Label the y axis of ax with plain numbers: no offset, no scientific notation."""
    formatter = ScalarFormatter(useOffset=False)
    formatter.set_scientific(False)
    ax.yaxis.set_major_formatter(formatter)


def figure_title(kind: str, title: str) -> str:
    """Return a figure's title: its kind, and the caller's title on a second line."""
    return f'{kind}\n{title}' if title else kind


def save(fig: Figure, out_dir: Union[str, 'os.PathLike[str]'], prefix: str, name: str) -> str:
    """Write fig as out_dir/<prefix><name> (PNG at DPI); return the path."""
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, prefix + name)
    fig.savefig(path, dpi=DPI)
    return path


def finish_axes(ax: Axes) -> None:
    """Give ax the common grid and legend."""
    ax.grid(True, alpha=0.35)
    ax.legend(loc='best', fontsize=9, framealpha=0.9)


def format_length(metres: float) -> str:
    """Return a distance as text: km from 1 km on, else metres to 3 significant digits."""
    if metres >= 1000.0:
        return f'{metres / 1000.0:.1f} km'
    return f'{metres:.3g} m'


def format_position(lat: float, lon: float) -> str:
    """Return a position as text, e.g. 45.81°N 15.98°E."""
    return (f"{abs(lat):.2f}\N{DEGREE SIGN}{'N' if lat >= 0 else 'S'} "
            f"{abs(lon):.2f}\N{DEGREE SIGN}{'E' if lon >= 0 else 'W'}")
