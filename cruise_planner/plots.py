# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Figures of planned flights (matplotlib, PNG files).

Every ``draw_*`` function takes ``models``, a mapping ``{earth_model: Trajectory}`` (or
``{earth_model: (Trajectory, Summary)}`` as
:func:`cruise_planner.conversion.plan_json.models_from_dict` returns), and an output
directory, writes one PNG and returns its path. :func:`draw_all` draws the whole set;
:func:`plot_command` draws it from a ``cruise-planner plan --json`` file or from a bag recorded
by the logger node (one set per route_id).

Figures are made with matplotlib.figure.Figure (no pyplot, no global backend state: PNGs are
rendered with the Agg canvas, so no display is needed and drawing is thread-safe).
The great circle drawn for reference is computed here from the route's end points with the
physics geodesy helpers, independently of the planner's guidance. No map tiles, no downloads.
"""

from dataclasses import dataclass, replace
import json
import math
import os

from cruise_planner import interface
from cruise_planner.physics import geodesy
from cruise_planner.physics.earth import EARTH_RADIUS_M
from cruise_planner.physics.results import Summary, Trajectory, TRAJECTORY_FIELDS
from matplotlib.figure import Figure
from matplotlib.ticker import ScalarFormatter
import numpy as np

DPI = 130
#: File names of one figure set (before the prefix), in drawing order.
FIGURE_NAMES = ('coefficients.png', 'angles.png', 'ground_track.png', 'cross_track.png',
                'overview.png')

_STYLE = {
    'flat': {'color': '#d95f02', 'label': 'flat Earth', 'linestyle': '-'},
    'sphere': {'color': '#1b9e77', 'label': 'sphere', 'linestyle': '-'},
    'rotating_sphere': {'color': '#1f4e9a', 'label': 'rotating sphere', 'linestyle': '-'},
}
_FALLBACK_COLORS = ('#7570b3', '#e7298a', '#66a61e', '#a6761d')
_GREAT_CIRCLE_STYLE = {'color': 'black', 'linestyle': '--', 'linewidth': 1.2}


@dataclass(frozen=True)
class RouteEnds:
    """Origin and destination of a route (degrees); optional names of the route and ends."""

    origin_latitude_deg: float
    origin_longitude_deg: float
    destination_latitude_deg: float
    destination_longitude_deg: float
    name: str = ''
    origin_name: str = ''
    destination_name: str = ''


# --- inputs ---------------------------------------------------------------------------------

def _split(models):
    """({name: Trajectory}, {name: Summary or None}) from either accepted form of models."""
    trajectories, summaries = {}, {}
    for name, value in models.items():
        if isinstance(value, (tuple, list)):
            trajectories[name], summaries[name] = value[0], value[1]
        elif hasattr(value, 'trajectory'):  # a ModelResult
            trajectories[name], summaries[name] = value.trajectory, value.summary
        else:
            trajectories[name], summaries[name] = value, None
    if not trajectories:
        raise ValueError('no models to draw')
    for name, trajectory in trajectories.items():
        if len(trajectory) < 2:
            raise ValueError(f'model {name!r}: trajectory has {len(trajectory)} samples, '
                             'need at least 2')
    return trajectories, summaries


def trajectory_from_message(message):
    """Convert a cruise_planner_msgs/Trajectory (rclpy or decoded from a bag) to a Trajectory."""
    return Trajectory(**{name: np.asarray(getattr(message, name), dtype=float).copy()
                         for name in TRAJECTORY_FIELDS})


def summary_from_message(message):
    """Convert a cruise_planner_msgs/RouteSummary (rclpy or from a bag) to a Summary."""
    arrival = message.arrival
    return Summary(
        earth_model=str(message.earth_model), aircraft=str(message.aircraft),
        cruise_altitude_m=float(message.cruise_altitude_m), mach=float(message.mach),
        initial_mass_kg=float(message.initial_mass_kg),
        flight_time_s=float(message.flight_time_s),
        fuel_burned_kg=float(message.fuel_burned_kg),
        ground_distance_m=float(message.ground_distance_m),
        great_circle_distance_m=float(message.great_circle_distance_m),
        geodesic_distance_m=float(message.geodesic_distance_m),
        arrival_latitude_deg=float(arrival.latitude),
        arrival_longitude_deg=float(arrival.longitude),
        arrival_altitude_m=float(arrival.altitude),
        arrival_miss_m=float(message.arrival_miss_m),
        max_abs_cross_track_m=float(message.max_abs_cross_track_m),
        mean_bank_angle_rad=float(message.mean_bank_angle_rad),
        max_abs_bank_angle_rad=float(message.max_abs_bank_angle_rad),
        mean_lift_coefficient=float(message.mean_lift_coefficient),
        mean_drag_coefficient=float(message.mean_drag_coefficient),
        mean_airspeed_mps=float(message.mean_airspeed_mps),
        mean_ground_speed_mps=float(message.mean_ground_speed_mps),
        mean_true_airspeed_mps=float(message.mean_true_airspeed_mps),
        mean_wind_component_mps=float(message.mean_wind_component_mps),
        max_thrust_fraction=float(message.max_thrust_fraction),
        integrator=str(message.integrator), step_count=int(message.step_count),
        compute_time_s=float(message.compute_time_s))


def route_from_request(request, name=''):
    """Return the ends of a RouteRequest or of its JSON mapping (plan_json.route_to_dict)."""
    get = request.get if isinstance(request, dict) else (lambda key: getattr(request, key))
    return RouteEnds(float(get('origin_latitude_deg')), float(get('origin_longitude_deg')),
                     float(get('destination_latitude_deg')),
                     float(get('destination_longitude_deg')),
                     name or str(get('route_id') or ''))


def route_from_trajectories(models, name=''):
    """
    Reconstruct the route's ends from the trajectories alone (e.g. from a bag).

    The origin is the first sample; every model starts on the great-circle course, so the
    destination lies along that initial course at the route's length (the distance to go
    at departure, or the summary's great-circle distance), on the sphere.
    """
    trajectories, summaries = _split(models)
    model = next(iter(trajectories))
    trajectory = trajectories[model]
    lat0 = math.radians(float(trajectory.latitude_deg[0]))
    lon0 = math.radians(float(trajectory.longitude_deg[0]))
    summary = summaries[model]
    length_m = (summary.great_circle_distance_m if summary is not None
                else float(trajectory.distance_to_go_m[0]))
    course = float(trajectory.course_rad[0])
    angle = length_m / EARTH_RADIUS_M
    east = np.array([-math.sin(lon0), math.cos(lon0), 0.0])
    north = np.array([-math.sin(lat0) * math.cos(lon0), -math.sin(lat0) * math.sin(lon0),
                      math.cos(lat0)])
    direction = math.sin(course) * east + math.cos(course) * north
    point = math.cos(angle) * geodesy.unit_vector(lat0, lon0) + math.sin(angle) * direction
    return RouteEnds(math.degrees(lat0), math.degrees(lon0),
                     math.degrees(math.asin(max(-1.0, min(1.0, point[2])))),
                     math.degrees(math.atan2(point[1], point[0])), name)


def with_place_names(route, tolerance_m=1000.0):
    """
    Return route with the names of its ends from config/routes.yaml, where they match.

    A configured route whose origin and destination both lie within tolerance_m of route's
    gives the names (e.g. Zagreb, London). Names already set, or no match: route unchanged.
    """
    if route.origin_name or route.destination_name:
        return route
    try:
        from cruise_planner import config
        routes, _ = config.load_routes()
    except (OSError, KeyError, TypeError, ValueError, ImportError):
        return route
    for name, known in routes.items():
        apart = [geodesy.great_circle_distance_m(*place.position_deg, lat, lon)
                 for place, lat, lon in (
                     (known.origin, route.origin_latitude_deg, route.origin_longitude_deg),
                     (known.destination, route.destination_latitude_deg,
                      route.destination_longitude_deg))]
        if max(apart) <= tolerance_m:
            return replace(route, name=route.name or name, origin_name=known.origin.name,
                           destination_name=known.destination.name)
    return route


def great_circle_deg(route, count=361):
    """Latitudes and longitudes (deg) of count points on the great circle of a route."""
    lat, lon = geodesy.great_circle_points(
        math.radians(route.origin_latitude_deg), math.radians(route.origin_longitude_deg),
        math.radians(route.destination_latitude_deg),
        math.radians(route.destination_longitude_deg), count)
    return np.degrees(lat), np.degrees(lon)


# --- drawing helpers ------------------------------------------------------------------------

def _style(name, index):
    if name in _STYLE:
        return dict(_STYLE[name])
    return {'color': _FALLBACK_COLORS[index % len(_FALLBACK_COLORS)],
            'label': name.replace('_', ' '), 'linestyle': '-'}


def _distance_km(trajectory):
    return np.asarray(trajectory.distance_m) / 1000.0


def _min_span(ax, span, center=None):
    """Widen the y range of ax to at least span (so that noise around a constant reads 0)."""
    low, high = ax.get_ylim()
    if high - low < span:
        middle = 0.5 * (low + high) if center is None else center
        ax.set_ylim(middle - span / 2.0, middle + span / 2.0)


def _plain_numbers(ax):
    formatter = ScalarFormatter(useOffset=False)
    formatter.set_scientific(False)
    ax.yaxis.set_major_formatter(formatter)


def _title(kind, title):
    return f'{kind}\n{title}' if title else kind


def _save(fig, out_dir, prefix, name):
    os.makedirs(out_dir, exist_ok=True)
    path = os.path.join(out_dir, prefix + name)
    fig.savefig(path, dpi=DPI)
    return path


def _finish_axes(ax):
    ax.grid(True, alpha=0.35)
    ax.legend(loc='best', fontsize=9, framealpha=0.9)


# --- the figures ----------------------------------------------------------------------------

def coefficients_figure(models, title=''):
    """Figure of the lift and drag coefficients along the path, one line per model."""
    trajectories, _ = _split(models)
    fig = Figure(figsize=(9.0, 6.4), layout='constrained')
    ax_cl, ax_cd = fig.subplots(2, 1, sharex=True)
    for index, (name, trajectory) in enumerate(trajectories.items()):
        style = _style(name, index)
        x = _distance_km(trajectory)
        ax_cl.plot(x, trajectory.lift_coefficient, linewidth=1.6, **style)
        ax_cd.plot(x, trajectory.drag_coefficient, linewidth=1.6, **style)
    ax_cl.set_ylabel('lift coefficient $C_L$ [-]')
    ax_cd.set_ylabel('drag coefficient $C_D$ [-]')
    ax_cd.set_xlabel('distance flown [km]')
    for ax in (ax_cl, ax_cd):
        _plain_numbers(ax)
        _finish_axes(ax)
    ax_cl.set_title('Lift coefficient along the path (falls as fuel burns off)', fontsize=10)
    ax_cd.set_title('Drag coefficient along the path', fontsize=10)
    fig.suptitle(_title('Aerodynamic coefficients', title), fontweight='bold')
    return fig


def angles_figure(models, title=''):
    """Figure of the flight-path, course (and heading) and bank angles along the path."""
    trajectories, _ = _split(models)
    fig = Figure(figsize=(9.0, 8.4), layout='constrained')
    ax_gamma, ax_course, ax_bank = fig.subplots(3, 1, sharex=True)
    for index, (name, trajectory) in enumerate(trajectories.items()):
        style = _style(name, index)
        x = _distance_km(trajectory)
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
    _min_span(ax_gamma, 0.02, center=0.0)
    _min_span(ax_course, 0.5)
    _min_span(ax_bank, 0.02)
    ax_gamma.set_ylabel(r'flight-path angle $\gamma$ [deg]')
    ax_course.set_ylabel(r'course $\chi$, heading $\psi$' '\n[deg from north]')
    ax_bank.set_ylabel(r'bank angle $\mu$ [deg]' '\n(+ right wing down)')
    ax_bank.set_xlabel('distance flown [km]')
    ax_gamma.set_title('Flight-path angle (level cruise)', fontsize=10)
    ax_course.set_title('Course over ground (solid) and heading (dotted, where the wind makes '
                        'them differ)', fontsize=10)
    ax_bank.set_title('Bank angle', fontsize=10)
    for ax in (ax_gamma, ax_course, ax_bank):
        _plain_numbers(ax)
        _finish_axes(ax)
    fig.suptitle(_title('Flight-path, course and bank angles', title), fontweight='bold')
    return fig


def _end_miss_m(trajectory, summary, route):
    """Distance from a model's last point to the destination [m] (the summary's if known)."""
    if summary is not None:
        return float(summary.arrival_miss_m)
    return float(geodesy.great_circle_distance_m(
        trajectory.latitude_deg[-1], trajectory.longitude_deg[-1],
        route.destination_latitude_deg, route.destination_longitude_deg))


def _ground_track_axes(ax, trajectories, summaries, route, legend_size=9):
    """Draw the ground tracks, the great circle and the route's ends into ax."""
    destination = route.destination_name or 'destination'
    for index, (name, trajectory) in enumerate(trajectories.items()):
        style = _style(name, index)
        ax.plot(trajectory.longitude_deg, trajectory.latitude_deg, linewidth=3.0, alpha=0.75,
                zorder=2, **style)
        lon, lat = trajectory.longitude_deg[-1], trajectory.latitude_deg[-1]
        ax.plot(lon, lat, marker='o', markersize=6, color=style['color'], linestyle='none',
                zorder=3)
        miss = _end_miss_m(trajectory, summaries.get(name), route)
        if miss >= 1000.0:
            ax.annotate(f"{style['label']} ends\n{_format_length(miss)} from {destination}",
                        (lon, lat), textcoords='offset points', xytext=(10, 4), fontsize=8,
                        color=style['color'], fontweight='bold')
    gc_lat, gc_lon = great_circle_deg(route)
    ax.plot(gc_lon, gc_lat, label='great circle (shortest route)', gid='great_circle',
            zorder=4, **_GREAT_CIRCLE_STYLE)
    ends = (
        (route.origin_longitude_deg, route.origin_latitude_deg, route.origin_name, 'origin',
         '^', 10),
        (route.destination_longitude_deg, route.destination_latitude_deg,
         route.destination_name, 'destination', '*', 15))
    for lon, lat, place, role, marker, size in ends:
        label = f'{role} ({place})' if place else role
        ax.plot(lon, lat, marker=marker, markersize=size, color='black', linestyle='none',
                label=label, zorder=5)
        # Below the origin, above the destination: clear of the tracks between them.
        ax.annotate(f'{place or role}\n{_format_position(lat, lon)}', (lon, lat),
                    textcoords='offset points', xytext=(0, -14 if role == 'origin' else 12),
                    ha='center', va='top' if role == 'origin' else 'bottom', fontsize=8,
                    zorder=6)
    ax.margins(0.1)
    mean_lat = 0.5 * (route.origin_latitude_deg + route.destination_latitude_deg)
    ax.set_aspect(1.0 / max(math.cos(math.radians(mean_lat)), 0.05), adjustable='datalim')
    ax.set_xlabel('longitude [deg east]')
    ax.set_ylabel('latitude [deg north]')
    ax.grid(True, alpha=0.35)
    ax.legend(loc='best', fontsize=legend_size, framealpha=0.9)


def ground_track_figure(models, route, title=''):
    """Figure of each model's ground track (lon/lat) against the route's great circle."""
    trajectories, summaries = _split(models)
    fig = Figure(figsize=(9.0, 6.6), layout='constrained')
    ax = fig.subplots()
    _ground_track_axes(ax, trajectories, summaries, route)
    ax.set_title('Dots: where each model ends. Lon/lat axes scaled to be locally '
                 'true to shape.', fontsize=9)
    fig.suptitle(_title('Ground track against the great circle', title), fontweight='bold')
    return fig


def _format_position(lat, lon):
    return (f"{abs(lat):.2f}\N{DEGREE SIGN}{'N' if lat >= 0 else 'S'} "
            f"{abs(lon):.2f}\N{DEGREE SIGN}{'E' if lon >= 0 else 'W'}")


def _cross_track_unit(trajectory):
    """(peak |cross-track| [m], scale, unit): metres below 1 km, else km."""
    peak = float(np.max(np.abs(trajectory.cross_track_m)))
    return (peak, 1.0, 'm') if peak < 1000.0 else (peak, 1000.0, 'km')


def _cross_track_axes(ax, trajectories, unit, labels_with_peak=False):
    """Draw the cross-track deviation of the given models into ax, in m or km."""
    scale = 1.0 if unit == 'm' else 1000.0
    peaks = []
    for name, (index, trajectory) in trajectories.items():
        style = _style(name, index)
        cross = np.asarray(trajectory.cross_track_m)
        peak = float(np.max(np.abs(cross)))
        peaks.append(peak)
        if labels_with_peak:
            style['label'] += f' (max |deviation| {_format_length(peak)})'
        ax.plot(_distance_km(trajectory), cross / scale, linewidth=1.7, **style)
    ax.axhline(0.0, color='grey', linewidth=0.6)
    _min_span(ax, 0.02 if unit == 'm' else 1.0, center=0.0 if max(peaks) == 0.0 else None)
    ax.set_ylabel(f'cross-track [{unit}]')


def cross_track_figure(models, title=''):
    """
    Figure of the cross-track deviation from the great circle along the path.

    Top: every model on one scale in km (where the models differ). Below: one panel per
    model on its own scale, in metres when it stays within 1 km, so that a model that holds
    the great circle is readable too.
    """
    trajectories, _ = _split(models)
    indexed = {name: (i, t) for i, (name, t) in enumerate(trajectories.items())}
    count = len(trajectories)
    fig = Figure(figsize=(9.0, 3.0 + 2.3 * count), layout='constrained')
    axes = fig.subplots(1 + count, 1, sharex=True, squeeze=False)[:, 0]
    _cross_track_axes(axes[0], indexed, 'km')
    axes[0].set_title('All models, same scale (+ right of the direction of flight)',
                      fontsize=10)
    for ax, (name, (index, trajectory)) in zip(axes[1:], indexed.items()):
        _, _, unit = _cross_track_unit(trajectory)
        _cross_track_axes(ax, {name: (index, trajectory)}, unit, labels_with_peak=True)
        ax.set_title(f"{_style(name, index)['label']} only, in "
                     f"{'metres' if unit == 'm' else 'km'}", fontsize=10)
    axes[-1].set_xlabel('distance flown [km]')
    for ax in axes:
        _plain_numbers(ax)
        _finish_axes(ax)
    fig.suptitle(_title('Deviation from the great circle', title), fontweight='bold')
    return fig


def overview_figure(models, route, title=''):
    """
    One-look summary: ground tracks (left), cross-track in km and in metres (right).

    The right-hand bottom panel shows the models that stay within 1 km of the great circle,
    in metres; it is left out when there are none.
    """
    trajectories, summaries = _split(models)
    indexed = {name: (i, t) for i, (name, t) in enumerate(trajectories.items())}
    close = {name: value for name, value in indexed.items()
             if _cross_track_unit(value[1])[2] == 'm'}
    fig = Figure(figsize=(14.0, 6.4), layout='constrained')
    grid = fig.add_gridspec(2 if close else 1, 2, width_ratios=(1.1, 1.0))
    _ground_track_axes(fig.add_subplot(grid[:, 0]), trajectories, summaries, route,
                       legend_size=8)
    top = fig.add_subplot(grid[0, 1])
    _cross_track_axes(top, indexed, 'km')
    top.set_title('Deviation from the great circle, all models [km]', fontsize=10)
    axes = [top]
    if close:
        bottom = fig.add_subplot(grid[1, 1], sharex=top)
        _cross_track_axes(bottom, close, 'm', labels_with_peak=True)
        names = ', '.join(_style(name, i)['label'] for name, (i, _) in close.items())
        bottom.set_title(f'The same for {names}, in metres', fontsize=10)
        top.tick_params(labelbottom=False)
        axes.append(bottom)
    axes[-1].set_xlabel('distance flown [km]')
    for ax in axes:
        _plain_numbers(ax)
        _finish_axes(ax)
    fig.suptitle(_title('Ground track and deviation from the great circle', title),
                 fontweight='bold')
    return fig


def _format_length(metres):
    if metres >= 1000.0:
        return f'{metres / 1000.0:.1f} km'
    return f'{metres:.3g} m'


def draw_coefficients(models, out_dir, prefix='', title=''):
    """Write <prefix>coefficients.png (CL and CD along the path); return its path."""
    return _save(coefficients_figure(models, title), out_dir, prefix, 'coefficients.png')


def draw_angles(models, out_dir, prefix='', title=''):
    """Write <prefix>angles.png (flight-path, course and bank angles); return its path."""
    return _save(angles_figure(models, title), out_dir, prefix, 'angles.png')


def draw_ground_track(models, out_dir, route=None, prefix='', title=''):
    """Write <prefix>ground_track.png (tracks and great circle); return its path."""
    route = route or route_from_trajectories(models)
    return _save(ground_track_figure(models, route, title), out_dir, prefix,
                 'ground_track.png')


def draw_cross_track(models, out_dir, prefix='', title=''):
    """Write <prefix>cross_track.png (deviation from the great circle); return its path."""
    return _save(cross_track_figure(models, title), out_dir, prefix, 'cross_track.png')


def draw_overview(models, out_dir, route=None, prefix='', title=''):
    """Write <prefix>overview.png (ground track and cross-track side by side); its path."""
    route = route or route_from_trajectories(models)
    return _save(overview_figure(models, route, title), out_dir, prefix, 'overview.png')


def draw_all(models, out_dir, prefix='', route=None, title=''):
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


# --- sources: JSON and bags -----------------------------------------------------------------

@dataclass
class PlotSet:
    """One plan to draw: models {name: (Trajectory, Summary or None)}, route, file prefix."""

    prefix: str
    models: dict
    route: RouteEnds
    title: str = ''


def _wind_text(east, north):
    if not east and not north:
        return 'no wind'
    return f'wind {math.hypot(east, north):.0f} m/s toward ({east:+.0f} E, {north:+.0f} N)'


def load_plan_json(path):
    """Read the plot set of a ``cruise-planner plan --json`` file (one set, no prefix)."""
    from cruise_planner.conversion.plan_json import models_from_dict
    with open(path, encoding='utf-8') as stream:
        data = json.load(stream)
    if not isinstance(data, dict) or 'models' not in data:
        raise ValueError(f'{path}: not the JSON form of a plan (no "models" key)')
    models = models_from_dict(data)
    request = data.get('route')
    if request:
        route = route_from_request(request)
        wind = _wind_text(request.get('wind_east_mps', 0.0), request.get('wind_north_mps', 0.0))
        title = f'{route.name} ({wind})' if route.name else wind
    else:
        route = route_from_trajectories(models)
        title = ''
    return [PlotSet('', models, route, title)]


def plan_sets_from_messages(trajectories, summaries=()):
    """
    Group decoded Trajectory and RouteSummary messages into plot sets, one per route_id.

    Messages are taken in order; a later plan of the same route_id and model replaces an
    earlier one. Each set's prefix is '<route_id>_'.
    """
    groups = {}
    for message in trajectories:
        groups.setdefault(str(message.route_id), {})[str(message.earth_model)] = [
            trajectory_from_message(message), None]
    for message in summaries:
        entry = groups.get(str(message.route_id), {}).get(str(message.earth_model))
        if entry is not None:
            entry[1] = summary_from_message(message)
    sets = []
    for route_id, models in groups.items():
        models = {name: tuple(value) for name, value in models.items()}
        title = route_id
        summary = next((value[1] for value in models.values() if value[1] is not None), None)
        if summary is not None:
            title += (f', {summary.aircraft.upper()}, {summary.cruise_altitude_m:g} m, '
                      f'Mach {summary.mach:g}')
        sets.append(PlotSet(f'{route_id}_', models, route_from_trajectories(models, route_id),
                            title))
    return sets


def load_bag(path):
    """Read the plot sets of a bag recorded by the logger node (one set per route_id)."""
    from cruise_planner.bag_reading import read_plan_messages
    messages = read_plan_messages(path)
    trajectories, summaries = _messages_by_kind(messages)
    if not trajectories:
        raise ValueError(f'{path}: the bag holds no Trajectory messages')
    return plan_sets_from_messages(trajectories, summaries)


def _messages_by_kind(messages):
    """(trajectories, summaries) from what read_plan_messages returns."""
    if isinstance(messages, dict):
        trajectories = messages.get(interface.TRAJECTORY_TOPIC_NAME,
                                    messages.get(interface.TRAJECTORY_TOPIC, []))
        summaries = messages.get(interface.SUMMARY_TOPIC_NAME,
                                 messages.get(interface.SUMMARY_TOPIC, []))
        return list(trajectories), list(summaries)
    trajectories, summaries = [], []
    for item in messages:
        message = item[-1] if isinstance(item, tuple) else item
        message = getattr(message, 'message', message)
        if hasattr(message, 'lift_coefficient'):
            trajectories.append(message)
        elif hasattr(message, 'fuel_burned_kg'):
            summaries.append(message)
    return trajectories, summaries


def load_source(path):
    """Read the plot sets of a plan JSON file or of a recorded bag (directory or .mcap)."""
    if not os.path.exists(path):
        raise FileNotFoundError(f'{path}: no such file or directory')
    if os.path.isfile(path) and not path.endswith('.mcap'):
        return load_plan_json(path)
    return load_bag(path)


def plot_command(source_path, out_dir):
    """Draw every figure of a plan JSON file or a bag into out_dir; return the files."""
    files = []
    for plot_set in load_source(source_path):
        files.extend(draw_all(plot_set.models, out_dir, plot_set.prefix, plot_set.route,
                              plot_set.title))
    return files
