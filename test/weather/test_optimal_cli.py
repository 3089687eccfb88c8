# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
`cruise-planner plan --route-objective`, as a process, through a jet stream GRIB2 file.

- an unknown objective: exit code 2 and one stderr line naming route_objective and the
  allowed values;
- ``--json`` has ``route.optimized``: the track's waypoints are the route flown (``via`` and
  the nav log), the saving is the great-circle plan's time and fuel (a second run of the same
  file without an objective) minus the flown plan's;
- no weather file: the great circle, saving 0; a file that covers the great circle but not
  the search's corridor: exit code 2 naming weather_id and the file's bounds.
"""

import json
import os
import subprocess
import sys

from cruise_planner.weather.synthetic import write_jet_stream_file
import pytest

ROUTE = ('--origin', 'KJFK', '--destination', 'EGLL', '--models', 'rotating_sphere')


def run_cli(*arguments):
    """Run cruise-planner in a subprocess; (exit code, stdout, stderr)."""
    done = subprocess.run([sys.executable, '-m', 'cruise_planner.cli', *arguments],
                          capture_output=True, text=True, timeout=120, env=dict(os.environ))
    return done.returncode, done.stdout, done.stderr


@pytest.fixture(scope='module')
def atlantic(tmp_path_factory):
    """Write the synthetic jet over the whole North Atlantic, 1 deg, 12 h."""
    return write_jet_stream_file(tmp_path_factory.mktemp('optimal') / 'atlantic.grib2',
                                 resolution_deg=1.0, area_deg=(20.0, 75.0, -90.0, 30.0),
                                 hours=(0.0, 6.0, 12.0))


def test_an_unknown_objective_is_exit_code_2_naming_the_field_and_the_values():
    code, out, err = run_cli('plan', '--route-objective', 'shortest')
    assert code == 2 and out == ''
    lines = err.strip().splitlines()
    assert len(lines) == 1
    assert 'route_objective' in lines[0] and 'shortest' in lines[0]
    assert all(name in lines[0] for name in ('great_circle', 'time', 'fuel'))


def test_json_has_the_optimized_route_flown_and_its_saving(atlantic):
    code, out, err = run_cli('plan', *ROUTE, '--weather', atlantic, '--route-objective', 'time',
                             '--json')
    assert code == 0, err
    data = json.loads(out)
    route = data['route']
    optimized = route['optimized']
    assert route['route_objective'] == 'time' and optimized['objective'] == 'time'
    assert optimized['earth_model'] == 'rotating_sphere'
    waypoints = optimized['waypoints']
    assert len(waypoints) > 10
    assert all(set(w) == {'name', 'latitude_deg', 'longitude_deg'} for w in waypoints)
    # The route flown is the track: the route's points between its ends and the nav log.

    def points(rows):
        return [(w['name'], w['latitude_deg'], w['longitude_deg']) for w in rows]
    assert points(route['waypoints'][1:-1]) == points(waypoints)
    flown = data['models']['rotating_sphere']
    assert [leg['to'] for leg in flown['nav_log']] == [w['name'] for w in waypoints] + [
        route['destination_name']]
    # The comparison is the great-circle plan through the same file.
    code, out, err = run_cli('plan', *ROUTE, '--weather', atlantic, '--json')
    assert code == 0, err
    great = json.loads(out)
    assert great['route']['route_objective'] == 'great_circle'
    assert 'optimized' not in great['route']
    summary = great['models']['rotating_sphere']['summary']
    assert optimized['great_circle_time_s'] == pytest.approx(summary['flight_time_s'], rel=1e-9)
    assert optimized['great_circle_fuel_kg'] == pytest.approx(summary['fuel_burned_kg'],
                                                              rel=1e-9)
    own = flown['summary']
    assert optimized['saving_s'] == pytest.approx(
        summary['flight_time_s'] - own['flight_time_s'], abs=1e-6)
    assert optimized['saving_kg'] == pytest.approx(
        summary['fuel_burned_kg'] - own['fuel_burned_kg'], abs=1e-6)
    # Eastbound through the jet: more than a minute and a tonne saved.
    assert optimized['saving_s'] > 60.0 and optimized['saving_kg'] > 1000.0


def test_the_table_says_what_the_track_saves(atlantic):
    code, out, err = run_cli('plan', *ROUTE, '--weather', atlantic, '--route-objective', 'fuel')
    assert code == 0, err
    assert 'route objective fuel (rotating_sphere): a track of ' in out
    assert 'navigation log, rotating_sphere:' in out


def test_without_a_file_the_great_circle_saves_nothing():
    code, out, err = run_cli('plan', *ROUTE, '--route-objective', 'time', '--json')
    assert code == 0, err
    optimized = json.loads(out)['route']['optimized']
    assert optimized['waypoints'] == []
    assert optimized['saving_s'] == 0.0 and optimized['saving_kg'] == 0.0


def test_a_file_short_of_the_corridor_is_exit_code_2_naming_its_bounds(tmp_path):
    # Zagreb-London's great circle is inside this file, its search corridor (267 km) is not.
    narrow = write_jet_stream_file(tmp_path / 'narrow.grib2', resolution_deg=0.5,
                                   area_deg=(45.5, 52.0, -1.0, 16.5))
    code, _, err = run_cli('plan', '--models', 'rotating_sphere', '--weather', narrow)
    assert code == 0, err
    code, out, err = run_cli('plan', '--models', 'rotating_sphere', '--weather', narrow,
                             '--route-objective', 'time')
    assert code == 2 and out == ''
    lines = err.strip().splitlines()
    assert len(lines) == 1
    assert 'weather_id' in lines[0] and 'corridor' in lines[0]
    assert 'latitudes 45.50 N to 52.00 N, longitudes 1.00 W to 16.50 E' in lines[0]
