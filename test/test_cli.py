# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""The `cruise-planner plan` command line contract, run as a real process."""

import json
import os
import subprocess
import sys

from geographiclib.geodesic import Geodesic
import pytest

SUMMARY_KEYS = {'flight_time_s', 'fuel_burned_kg', 'ground_distance_m', 'great_circle_distance_m',
                'arrival_latitude_deg', 'arrival_longitude_deg', 'arrival_miss_m',
                'max_abs_cross_track_m', 'mean_bank_deg', 'max_abs_bank_deg',
                'mean_lift_coefficient', 'mean_drag_coefficient'}


def run_cli(*arguments):
    """Run cruise-planner in a subprocess; (exit code, stdout, stderr)."""
    done = subprocess.run([sys.executable, '-m', 'cruise_planner.cli', *arguments],
                          capture_output=True, text=True, timeout=120, env=dict(os.environ))
    return done.returncode, done.stdout, done.stderr


def test_plan_defaults_to_the_seed_case_as_json():
    code, out, err = run_cli('plan', '--json')
    assert code == 0, err
    data = json.loads(out)
    assert set(data) == {'route', 'models', 'comparison', 'notes', 'unavailable_series'}
    assert data['notes'] == [] and data['unavailable_series'] == []
    assert list(data['models']) == ['flat', 'rotating_sphere']
    assert data['route']['mach'] == 0.9 and data['route']['cruise_altitude_m'] == 11000.0
    assert data['route']['mass_kg'] == 283175.7
    for model in data['models'].values():
        assert SUMMARY_KEYS <= set(model['summary'])
        lengths = {len(series) for series in model['trajectory'].values()}
        assert len(lengths) == 1
    rotating = data['models']['rotating_sphere']['summary']
    miss = Geodesic(6371e3, 0).Inverse(rotating['arrival_latitude_deg'],
                                       rotating['arrival_longitude_deg'],
                                       51.50972222222222, -0.11805555555555555)['s12']
    assert miss < 1000.0
    assert 'rotating_sphere_vs_flat' in data['comparison']


def test_rotating_ellipsoid_by_name_with_its_replays():
    code, out, err = run_cli('plan', '--models', 'flat,rotating_ellipsoid', '--json')
    assert code == 0, err
    data = json.loads(out)
    assert list(data['models']) == ['flat', 'rotating_ellipsoid']
    ellipsoid = data['models']['rotating_ellipsoid']['summary']
    miss = Geodesic.WGS84.Inverse(ellipsoid['arrival_latitude_deg'],
                                  ellipsoid['arrival_longitude_deg'],
                                  51.50972222222222, -0.11805555555555555)['s12']
    assert miss < 10.0
    assert ellipsoid['arrival_miss_m'] == pytest.approx(miss, abs=1e-3)
    assert 'rotating_ellipsoid_vs_flat' in data['comparison']
    replay = data['comparison']['replay']
    assert list(replay) == ['flat']
    assert {'miss_m', 'max_deviation_m'} <= set(replay['flat'])
    track = replay['flat']['track']
    end = Geodesic.WGS84.Inverse(track['latitude_deg'][-1], track['longitude_deg'][-1],
                                 51.50972222222222, -0.11805555555555555)['s12']
    assert replay['flat']['miss_m'] == pytest.approx(end, abs=1e-6)
    assert replay['flat']['max_deviation_m'] == max(abs(x) for x in track['cross_track_m'])
    code, out, _ = run_cli('plan', '--models', 'flat,rotating_ellipsoid')
    assert code == 0
    assert 'flat plan flown in the rotating_ellipsoid world' in out


def test_negative_coordinates_as_people_type_them():
    code, out, err = run_cli('plan', '--origin', '-33.94,151.17', '--destination',
                             '-37.67,144.84', '--models', 'sphere', '--json')
    assert code == 0, err
    route = json.loads(out)['route']
    assert (route['origin_latitude_deg'], route['origin_longitude_deg']) == (-33.94, 151.17)


def test_readable_table_without_json():
    code, out, _ = run_cli('plan', '--models', 'flat,rotating_sphere')
    assert code == 0
    assert 'rotating_sphere - flat' in out and 'mean bank [deg]' in out


@pytest.mark.parametrize('arguments, field', [
    (('--origin', '91,0'), 'origin.latitude'),
    (('--mach', '0'), 'mach'),
    (('--mass-kg', 'nan'), 'mass_kg'),
    (('--models', 'flat,moon'), 'earth_models'),
    (('--aircraft', 'a380'), "aircraft: unknown aircraft 'a380'; known: b747, a20n"),
    (('--aircraft', 'A320', '--mach', '0.9'), 'mach: 0.9 is above the maximum operating Mach'),
    (('--sample-interval-s', '0.000001'), 'sample_interval_s'),
    (('--origin', 'north'), 'origin: '),
])
def test_bad_input_exits_2_with_one_line(arguments, field):
    code, out, err = run_cli('plan', *arguments)
    assert code == 2
    assert out == ''
    assert len(err.strip().splitlines()) == 1
    assert field in err


def _no_nan(text):
    raise ValueError(f'{text} in JSON')


def test_aircraft_lists_the_seed_and_openap_types():
    openap = pytest.importorskip('openap')
    code, out, err = run_cli('aircraft', '--json')
    assert code == 0, err
    rows = json.loads(out, parse_constant=_no_nan)
    assert rows[0]['id'] == 'b747' and rows[0]['source'] == 'seed'
    assert rows[0]['reference_mass_kg'] == 283175.7 and rows[0]['engine'] == 'PW4056'
    openap_rows = [row for row in rows if row['source'] == 'openap']
    assert len(openap_rows) == 26
    for row in openap_rows:
        data = openap.prop.aircraft(row['id'])
        assert (row['maximum_takeoff_mass_kg'], row['operating_empty_mass_kg'],
                row['maximum_operating_mach'], row['ceiling_m']) == (
            data['mtow'], data['oew'], data['mmo'], data['ceiling'])
        assert row['engine_count'] == data['engine']['number']
        assert row['reference_mass_kg'] == pytest.approx(
            data['oew'] + 0.4 * (data['mtow'] - data['oew']))
    code, out, _ = run_cli('aircraft')
    assert code == 0
    assert '4 x CF6-80C2B1F' in out and 'b744: elevator_rad' in out


def test_plan_an_openap_type_in_any_case():
    openap = pytest.importorskip('openap')
    code, out, err = run_cli('plan', '--aircraft', 'A320', '--json')
    assert code == 0, err
    data = json.loads(out, parse_constant=_no_nan)
    a320 = openap.prop.aircraft('a320')
    route = data['route']
    assert route['aircraft'] == 'a320'
    # The defaults of a type that is not the planner's default aircraft: its typical cruise.
    assert (route['mach'], route['cruise_altitude_m']) == (a320['cruise']['mach'],
                                                           a320['cruise']['height'])
    assert route['mass_kg'] == pytest.approx(a320['oew'] + 0.4 * (a320['mtow'] - a320['oew']))
    assert data['unavailable_series'] == ['elevator_rad']
    for model in data['models'].values():
        assert set(model['trajectory']['elevator_rad']) == {None}
        assert None not in model['trajectory']['angle_of_attack_rad']
    code, out, _ = run_cli('plan', '--aircraft', 'a320')
    assert code == 0
    assert 'note: elevator_rad: OpenAP has no pitching-moment data; reported as NaN' in out
