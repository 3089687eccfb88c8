# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Figures (cruise_planner.plots) and their data (conversion.plot_data): plan, JSON, bag."""

import json
import math
import struct
import types

from cruise_planner import plots
from cruise_planner.config import load_planner_defaults, load_routes
from cruise_planner.conversion import plot_data
from cruise_planner.conversion.plan_json import plan_to_dict
from cruise_planner.fleet import load_aircraft
from cruise_planner.physics import geodesy, plan, PlannerSettings, RouteRequest
from cruise_planner.physics import TRAJECTORY_FIELDS
import numpy as np
import pytest

PNG_SIGNATURE = b'\x89PNG\r\n\x1a\n'
FIGURES = plots.FIGURE_NAMES


def _settings():
    defaults = load_planner_defaults()
    return PlannerSettings.from_parameters(defaults)


def _request(wind_east_mps=0.0, route_id='zagreb_london'):
    aircraft = load_aircraft('b747')
    routes, default = load_routes()
    (lat1, lon1), (lat2, lon2) = (routes[default].origin.position_deg,
                                  routes[default].destination.position_deg)
    return RouteRequest(lat1, lon1, lat2, lon2, 11000.0, 0.9, aircraft.reference_mass_kg,
                        'b747', ('flat', 'rotating_sphere'), wind_east_mps=wind_east_mps,
                        sample_interval_s=60.0, route_id=route_id, integrator='rk4')


@pytest.fixture(scope='module')
def calm_plan():
    """Zagreb-London without wind, 60 s samples."""
    return plan(_request(), load_aircraft('b747'), _settings())


@pytest.fixture(scope='module')
def wind_plan():
    """Zagreb-London with a 40 m/s westerly, 60 s samples."""
    return plan(_request(40.0, 'zagreb_london_wind'), load_aircraft('b747'), _settings())


def _models(route_plan):
    return {m.earth_model: (m.trajectory, m.summary) for m in route_plan.models}


def assert_png(path, min_bytes=20000):
    """Check path is a PNG of a plausible figure size with real content."""
    with open(path, 'rb') as stream:
        data = stream.read()
    assert data[:8] == PNG_SIGNATURE, path
    assert data[12:16] == b'IHDR', path
    width, height = struct.unpack('>II', data[16:24])
    assert width >= 800 and height >= 600, (path, width, height)
    assert len(data) >= min_bytes, (path, len(data))


def test_draw_all_from_a_plan(calm_plan, tmp_path):
    files = plots.draw_all(_models(calm_plan), str(tmp_path),
                           route=plot_data.route_from_request(calm_plan.request), title='test')
    assert [p.rsplit('/', 1)[-1] for p in files] == list(FIGURES)
    for path in files:
        assert_png(path)


def test_wind_prefix_and_plain_trajectories(wind_plan, tmp_path):
    models = {m.earth_model: m.trajectory for m in wind_plan.models}
    files = plots.draw_all(models, str(tmp_path), prefix='wind_')
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted('wind_' + n for n in FIGURES)
    for path in files:
        assert_png(path)


def test_great_circle_line_matches_geodesy(calm_plan):
    route = plot_data.route_from_request(calm_plan.request)
    fig = plots.ground_track_figure(_models(calm_plan), route)
    (line,) = [ln for ln in fig.axes[0].get_lines() if ln.get_gid() == 'great_circle']
    lon = np.radians(line.get_xdata())
    lat = np.radians(line.get_ydata())
    request = calm_plan.request
    ends = [math.radians(v) for v in (
        request.origin_latitude_deg, request.origin_longitude_deg,
        request.destination_latitude_deg, request.destination_longitude_deg)]
    assert lat[0] == pytest.approx(ends[0], abs=1e-12)
    assert lon[0] == pytest.approx(ends[1], abs=1e-12)
    assert lat[-1] == pytest.approx(ends[2], abs=1e-12)
    assert lon[-1] == pytest.approx(ends[3], abs=1e-12)
    cross, along = geodesy.cross_and_along_track_m(lat, lon, *ends)
    assert np.max(np.abs(cross)) < 1e-6
    assert np.all(np.diff(along) > 0)
    length = geodesy.great_circle_distance_m(request.origin_latitude_deg,
                                             request.origin_longitude_deg,
                                             request.destination_latitude_deg,
                                             request.destination_longitude_deg)
    assert along[-1] == pytest.approx(length, rel=1e-12)
    assert calm_plan.model('flat').summary.great_circle_distance_m == pytest.approx(
        length, rel=1e-9)


def test_route_reconstructed_from_trajectories(calm_plan):
    request = calm_plan.request
    for models in (_models(calm_plan), {m.earth_model: m.trajectory for m in calm_plan.models}):
        route = plot_data.route_from_trajectories(models)
        miss = geodesy.great_circle_distance_m(route.destination_latitude_deg,
                                               route.destination_longitude_deg,
                                               request.destination_latitude_deg,
                                               request.destination_longitude_deg)
        assert miss < 1.0
        assert route.origin_latitude_deg == pytest.approx(request.origin_latitude_deg, abs=1e-9)


def test_figures_are_readable(calm_plan):
    models = _models(calm_plan)
    angles = plots.angles_figure(models)
    gamma_ax, _, bank_ax = angles.axes
    low, high = gamma_ax.get_ylim()
    assert high - low >= 0.02  # a level flight reads 0, not numerical noise
    bank = np.degrees(calm_plan.model('rotating_sphere').trajectory.bank_angle_rad)
    low, high = bank_ax.get_ylim()
    assert low <= bank.min() and bank.max() <= high
    assert (high - low) < 10 * max(abs(bank.min()), 0.02)  # not lost in a wide range
    cross = plots.cross_track_figure(models)
    labels = [ax.get_ylabel() for ax in cross.axes]
    assert labels == ['cross-track [km]', 'cross-track [km]', 'cross-track [m]']
    for figure in (angles, cross, plots.coefficients_figure(models)):
        for ax in figure.axes:
            assert ax.get_ylabel() and '[' in ax.get_ylabel()
            assert ax.get_legend() is not None
        assert '[km]' in figure.axes[-1].get_xlabel()


def test_json_round_trip(calm_plan, tmp_path):
    source = tmp_path / 'plan.json'
    source.write_text(json.dumps(plan_to_dict(calm_plan)), encoding='utf-8')
    (plot_set,) = plot_data.load_source(str(source))
    assert plot_set.prefix == ''
    assert plot_set.route == plot_data.route_from_request(calm_plan.request)
    assert set(plot_set.models) == {'flat', 'rotating_sphere'}
    for result in calm_plan.models:
        trajectory, summary = plot_set.models[result.earth_model]
        for name in TRAJECTORY_FIELDS:
            np.testing.assert_array_equal(getattr(trajectory, name),
                                          getattr(result.trajectory, name))
        assert summary == result.summary
    files = plots.plot_command(str(source), str(tmp_path / 'figures'))
    assert sorted(p.name for p in (tmp_path / 'figures').iterdir()) == sorted(FIGURES)
    for path in files:
        assert_png(path)


@pytest.fixture(scope='module')
def replay_plan():
    """Zagreb-London on the flat, sphere and rotating-ellipsoid Earths: two replays."""
    import dataclasses
    request = dataclasses.replace(_request(), earth_models=('flat', 'sphere',
                                                            'rotating_ellipsoid'))
    return plan(request, load_aircraft('b747'), _settings())


def test_replay_figure_from_a_plan_and_from_its_json(replay_plan, tmp_path):
    path = plots.draw_replays(replay_plan, str(tmp_path))
    assert path.endswith(plots.REPLAY_FIGURE_NAME)
    assert_png(path)
    route = plots.route_from_request(replay_plan.request)
    data = json.loads(json.dumps(plan_to_dict(replay_plan)))
    for source in (replay_plan, data['comparison']['replay']):
        fig = plots.replay_figure(source, route)
        lines = fig.axes[0].get_lines()
        for replay in replay_plan.replays:
            # One track per replay, its own lon/lat, ending at its end point.
            (track,) = [ln for ln in lines if len(ln.get_xdata()) == len(replay.trajectory)
                        and ln.get_label().startswith(plots._style(replay.model, 0)['label'])]
            np.testing.assert_array_equal(track.get_ydata(), replay.trajectory.latitude_deg)
        (geodesic,) = [ln for ln in lines if ln.get_gid() == 'geodesic']
        # The reference line is the WGS-84 geodesic: a geographiclib point is on it.
        lat, lon = geodesic.get_ydata(), geodesic.get_xdata()
        from geographiclib.geodesic import Geodesic
        middle = Geodesic.WGS84.InverseLine(route.origin_latitude_deg,
                                            route.origin_longitude_deg,
                                            route.destination_latitude_deg,
                                            route.destination_longitude_deg)
        point = middle.Position(middle.s13 / 2)
        k = len(lat) // 2
        assert (lat[k], lon[k]) == pytest.approx((point['lat2'], point['lon2']), abs=1e-9)
    source = tmp_path / 'plan.json'
    source.write_text(json.dumps(data), encoding='utf-8')
    files = plots.plot_command(str(source), str(tmp_path / 'figures'))
    assert sorted(p.name for p in (tmp_path / 'figures').iterdir()) == sorted(
        FIGURES + (plots.REPLAY_FIGURE_NAME,))
    assert_png(files[-1])


def test_bad_sources(tmp_path):
    with pytest.raises(FileNotFoundError):
        plot_data.load_source(str(tmp_path / 'missing.json'))
    bad = tmp_path / 'bad.json'
    bad.write_text('{"route": {}}', encoding='utf-8')
    with pytest.raises(ValueError, match='models'):
        plot_data.load_source(str(bad))


def _fake_message(trajectory, route_id, model):
    fields = {name: getattr(trajectory, name) for name in TRAJECTORY_FIELDS}
    return types.SimpleNamespace(route_id=route_id, earth_model=model, **fields)


def test_messages_grouped_by_route(calm_plan, wind_plan):
    older = _fake_message(wind_plan.model('flat').trajectory, 'a', 'flat')
    messages = [older]
    for route_id, route_plan in (('a', calm_plan), ('b', wind_plan)):
        messages += [_fake_message(m.trajectory, route_id, m.earth_model)
                     for m in route_plan.models]
    sets = plot_data.plan_sets_from_messages(messages)
    assert [s.prefix for s in sets] == ['a_', 'b_']
    flat_a, summary = sets[0].models['flat']
    assert summary is None
    np.testing.assert_array_equal(flat_a.time_s, calm_plan.model('flat').trajectory.time_s)


def test_plot_command_on_a_recorded_bag(calm_plan, wind_plan, tmp_path):
    """A bag written by the logger's own bag writer (no nodes needed), drawn per route_id."""
    from cruise_planner import interface
    from cruise_planner.conversion import messages as convert
    from cruise_planner.recording.bag_writer import bag_qos, BagWriter
    from cruise_planner.recording.typestore import build_typestore
    from rclpy.serialization import serialize_message
    bag = BagWriter(tmp_path / 'bag', build_typestore(), [bag_qos(interface.plan_topic_qos())])
    header = convert.make_header()
    stamp = 1
    for route_plan in (calm_plan, wind_plan):
        route_id = route_plan.request.route_id
        batch = []
        for result in route_plan.models:
            for key, msg in (
                    ('trajectory', convert.trajectory_msg(result.trajectory, route_id,
                                                          result.earth_model, header)),
                    ('summary', convert.summary_msg(result.summary, route_id, header))):
                batch.append((interface.planner_endpoint(key), interface.RECORDABLE_TOPICS[key],
                              stamp, serialize_message(msg)))
                stamp += 1
        bag.write_split(batch)
    files = plots.plot_command(str(tmp_path / 'bag'), str(tmp_path / 'figures'))
    expected = sorted(f'{route_id}_{name}' for route_id in ('zagreb_london', 'zagreb_london_wind')
                      for name in FIGURES)
    assert sorted(p.name for p in (tmp_path / 'figures').iterdir()) == expected
    for path in files:
        assert_png(path)
    sets = {s.prefix: s for s in plot_data.load_source(str(tmp_path / 'bag'))}
    trajectory, summary = sets['zagreb_london_wind_'].models['rotating_sphere']
    expected_result = wind_plan.model('rotating_sphere')
    for name in TRAJECTORY_FIELDS:
        np.testing.assert_array_equal(getattr(trajectory, name),
                                      getattr(expected_result.trajectory, name))
    assert summary == expected_result.summary


def test_place_names_from_the_configured_routes(calm_plan):
    route = plot_data.with_place_names(plot_data.route_from_request(calm_plan.request))
    assert (route.origin_name, route.destination_name) == ('Zagreb', 'London')
    elsewhere = plot_data.RouteEnds(10.0, 20.0, 11.0, 25.0)
    assert plot_data.with_place_names(elsewhere) == elsewhere
