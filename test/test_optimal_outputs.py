# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
A searched track's GeoJSON features and map figure, beside the great circle.

- GeoJSON: an ``optimal`` LineString through the track's points (origin, waypoints,
  destination) and a ``great_circle`` LineString whose every position is on the great circle
  of the ends (a cross product here), each with its plan's time and fuel;
- the figure: the flown trajectory (``optimal_track``) and the great circle of the ends
  (``great_circle``) on a map, and draw_plan writes optimal_track.png.
"""

import os

from cruise_planner.config import load_planner_defaults
from cruise_planner.conversion.geojson import plan_feature_collection
from cruise_planner.fleet import load_aircraft
from cruise_planner.physics import plan, PlannerSettings, RouteRequest, WeatherField
from cruise_planner.weather.synthetic import jet_stream_arrays
import numpy as np
import pytest

JFK = (40.6413, -73.7781)
LHR = (51.4700, -0.4543)
R = 6371000.0


def unit(lat_deg, lon_deg):
    lat, lon = np.radians(lat_deg), np.radians(lon_deg)
    return np.stack([np.cos(lat) * np.cos(lon), np.cos(lat) * np.sin(lon), np.sin(lat)], -1)


def off_great_circle_m(lat_deg, lon_deg):
    """Distance (m, sphere) of points from the JFK-LHR great circle."""
    normal = np.cross(unit(*JFK), unit(*LHR))
    normal /= np.linalg.norm(normal)
    return R * np.abs(np.arcsin(unit(np.asarray(lat_deg), np.asarray(lon_deg)) @ normal))


@pytest.fixture(scope='module')
def route_plan():
    b747 = load_aircraft('b747')
    field = WeatherField(**jet_stream_arrays(1.0, (20.0, 75.0, -90.0, 30.0), (0.0, 6.0, 12.0)),
                         name='atlantic')
    request = RouteRequest(*JFK, *LHR, 11000.0, 0.85, b747.reference_mass_kg, 'b747',
                           ('rotating_sphere',), 30.0, 'rk4', weather_id='atlantic',
                           route_objective='time', origin_name='KJFK', destination_name='EGLL')
    return plan(request, b747, PlannerSettings.from_parameters(load_planner_defaults()), field)


def test_geojson_has_the_optimal_track_beside_the_great_circle(route_plan):
    features = plan_feature_collection(route_plan)['features']
    tracks = {f['properties']['track']: f for f in features if 'track' in f['properties']}
    assert set(tracks) == {'optimal', 'great_circle'}
    optimal, great = tracks['optimal'], tracks['great_circle']
    optimized = route_plan.optimized
    points = [JFK] + [(lat, lon) for _, lat, lon in optimized.waypoints] + [LHR]
    assert optimal['geometry']['type'] == 'LineString'
    np.testing.assert_allclose(optimal['geometry']['coordinates'],
                               [[lon, lat] for lat, lon in points], atol=1e-7)
    lon, lat = np.array(great['geometry']['coordinates']).T
    assert off_great_circle_m(lat, lon).max() < 1.0
    np.testing.assert_allclose([lat[0], lon[0], lat[-1], lon[-1]], [*JFK, *LHR], atol=1e-7)
    assert off_great_circle_m(*np.array(points).T).max() > 100e3
    summary = route_plan.models[0].summary
    assert optimal['properties']['flight_time_s'] == summary.flight_time_s
    assert optimal['properties']['saving_s'] == optimized.saving_s
    assert great['properties']['flight_time_s'] == optimized.great_circle_time_s
    assert great['properties']['fuel_burned_kg'] == optimized.great_circle_fuel_kg
    assert {optimal['properties']['objective'], great['properties']['objective']} == {'time'}


def test_the_map_draws_the_flown_track_beside_the_great_circle(route_plan, tmp_path):
    from cruise_planner.plots import draw_plan, optimal_track_figure
    ax = optimal_track_figure(route_plan).axes[0]
    lines = {line.get_gid(): line for line in ax.lines if line.get_gid()}
    trajectory = route_plan.models[0].trajectory
    np.testing.assert_array_equal(lines['optimal_track'].get_xdata(), trajectory.longitude_deg)
    np.testing.assert_array_equal(lines['optimal_track'].get_ydata(), trajectory.latitude_deg)
    great = lines['great_circle']
    assert off_great_circle_m(great.get_ydata(), great.get_xdata()).max() < 1.0
    assert {'land', 'coastlines'} <= {c.get_gid() for c in ax.collections}
    assert 'saves' in ax.get_title()
    files = draw_plan(route_plan, tmp_path)
    names = [os.path.basename(f) for f in files]
    assert 'optimal_track.png' in names and 'ground_track.png' in names
    assert all(os.path.getsize(f) > 20000 for f in files)


def test_plot_of_the_plan_json_draws_the_optimal_map(route_plan, tmp_path):
    """`cruise-planner plot` of `plan --json`: the same map, the ends alone on the others."""
    import json
    from cruise_planner.conversion.plan_json import plan_to_dict
    from cruise_planner.conversion.plot_data import load_plan_json
    from cruise_planner.plots import plot_command, searched_track_figure
    path = tmp_path / 'plan.json'
    path.write_text(json.dumps(plan_to_dict(route_plan)), encoding='utf-8')
    (plot_set,) = load_plan_json(str(path))
    assert plot_set.route.waypoints == ()      # 45 track waypoints are not labelled
    assert (plot_set.route.origin_name, plot_set.route.destination_name) == ('KJFK', 'EGLL')
    optimized = plot_set.optimized
    assert optimized.waypoints == route_plan.optimized.waypoints
    assert optimized.saving_s == route_plan.optimized.saving_s
    trajectory, summary = plot_set.models[optimized.earth_model]
    ax = searched_track_figure(optimized, trajectory, summary, plot_set.route).axes[0]
    lines = {line.get_gid(): line for line in ax.lines if line.get_gid()}
    flown = route_plan.models[0].trajectory
    np.testing.assert_allclose(lines['optimal_track'].get_ydata(), flown.latitude_deg,
                               atol=1e-9)
    great = lines['great_circle']
    assert off_great_circle_m(great.get_ydata(), great.get_xdata()).max() < 1.0
    out = tmp_path / 'figures'
    out.mkdir()
    names = [os.path.basename(f) for f in plot_command(str(path), str(out))]
    assert 'optimal_track.png' in names and 'ground_track.png' in names
