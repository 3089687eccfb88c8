# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""`cruise-planner plan --weather FILE`, `--departure-time`, `--isa-deviation-k`, as a process."""

import json
import math
import os
import subprocess
import sys

from cruise_planner.weather.synthetic import JET_STREAM_FIRST_TIME_S
from cruise_planner.weather.synthetic import write_jet_stream_file
import pytest

SERIES = ('wind_east_mps', 'wind_north_mps', 'temperature_k', 'true_airspeed_mps')


def run_cli(*arguments):
    """Run cruise-planner in a subprocess; (exit code, stdout, stderr)."""
    done = subprocess.run([sys.executable, '-m', 'cruise_planner.cli', *arguments],
                          capture_output=True, text=True, timeout=120, env=dict(os.environ))
    return done.returncode, done.stdout, done.stderr


@pytest.fixture(scope='module')
def jet(tmp_path_factory):
    return write_jet_stream_file(tmp_path_factory.mktemp('cli') / 'jet.grib2')


def test_plan_through_a_weather_file(jet):
    code, out, err = run_cli('plan', '--weather', jet, '--json')
    assert code == 0, err
    data = json.loads(out)
    route = data['route']
    assert route['weather_id'] == 'jet.grib2'
    assert route['departure_unix_time_s'] == JET_STREAM_FIRST_TIME_S
    for model in data['models'].values():
        trajectory, summary = model['trajectory'], model['summary']
        for name in SERIES:
            assert len(trajectory[name]) == len(trajectory['time_s'])
        assert trajectory['true_airspeed_mps'] == trajectory['airspeed_mps']
        assert summary['mean_true_airspeed_mps'] == summary['mean_airspeed_mps']
        # The jet stream blows against a flight to London: a headwind.
        assert summary['mean_wind_component_mps'] < -10.0
        assert min(trajectory['temperature_k']) > 210.0
    later = json.loads(run_cli('plan', '--weather', jet, '--json', '--departure-time',
                               '2017-10-18T13:30Z')[1])
    assert later['route']['departure_unix_time_s'] == JET_STREAM_FIRST_TIME_S + 5400.0
    assert (later['models']['flat']['summary']['flight_time_s']
            != data['models']['flat']['summary']['flight_time_s'])


def test_the_table_shows_the_air(jet):
    code, out, err = run_cli('plan', '--weather', jet, '--models', 'rotating_sphere')
    assert code == 0, err
    assert 'air: weather jet.grib2, departure 2017-10-18T12:00:00Z' in out
    assert 'rotating_sphere: mean wind component -' in out


def test_an_isa_deviation_without_a_file():
    code, out, err = run_cli('plan', '--json', '--models', 'sphere', '--isa-deviation-k', '-12')
    assert code == 0, err
    data = json.loads(out)
    warm = data['models']['sphere']['trajectory']
    standard = json.loads(run_cli('plan', '--json', '--models', 'sphere')[1])
    base = standard['models']['sphere']['trajectory']
    ratio = math.sqrt(warm['temperature_k'][0] / base['temperature_k'][0])
    assert warm['temperature_k'][0] == pytest.approx(base['temperature_k'][0] - 12.0)
    assert warm['true_airspeed_mps'][5] == pytest.approx(base['true_airspeed_mps'][5] * ratio,
                                                         rel=1e-9)


@pytest.mark.parametrize('arguments, field', [
    (('--departure-time', '2017-10-18T19:00Z'), 'departure_time'),
    (('--departure-time', '2017-10-18T17:00Z'), 'outside its times'),
    (('--isa-deviation-k', '5'), 'isa_deviation_k'),
    (('--destination', '10,10'), 'destination'),
    (('--departure-time', 'noon'), '--departure-time'),
])
def test_bad_weather_input_exits_2_with_one_line(jet, arguments, field):
    code, out, err = run_cli('plan', '--weather', jet, *arguments)
    assert code == 2, err
    assert out == ''
    assert len(err.strip().splitlines()) == 1
    assert field in err


def test_bad_weather_files_exit_2_with_one_line(tmp_path, jet):
    (tmp_path / 'cut.grib2').write_bytes(open(jet, 'rb').read()[:3000])
    (tmp_path / 'notes.txt').write_text('hello\n')
    for path, reason in ((tmp_path / 'cut.grib2', 'cannot be read as GRIB'),
                         (tmp_path / 'notes.txt', 'neither a GRIB nor a NetCDF'),
                         (tmp_path / 'none.nc', 'cannot be read')):
        code, out, err = run_cli('plan', '--weather', str(path))
        assert code == 2 and out == ''
        assert len(err.strip().splitlines()) == 1
        assert err.startswith(f'cruise-planner: error: weather_id: {path.name}: ')
        assert reason in err
