# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
``planner_node`` with a weather directory, as a separate process.

weather_id, departure_time, ~/list_weather, the cache, and weather_ids that try to leave the
directory (rejected and logged).

Results are compared with the physics core called in this process on the same files.
"""

import os
import re
import time

from cruise_planner import interface
from cruise_planner.config import load_planner_defaults, load_routes
from cruise_planner.fleet import load_aircraft
from cruise_planner.physics import plan, PlannerSettings, TRAJECTORY_FIELDS
from cruise_planner.resolver import RequestDefaults, RequestInputs, resolve_inputs
from cruise_planner.weather.reader import read_weather
from cruise_planner.weather.synthetic import jet_stream_arrays
from cruise_planner.weather.synthetic import JET_STREAM_FIRST_TIME_S
from cruise_planner.weather.synthetic import write_jet_stream_file
from cruise_planner.weather.synthetic import write_weather_file
from cruise_planner_msgs.action import PlanRoute as PlanRouteAction
from cruise_planner_msgs.srv import ListWeather, PlanRoute
import numpy as np
import pytest

pytestmark = pytest.mark.timeout(120)

CODES = PlanRoute.Response
OTHER_NODE = 'planner_without_weather'


@pytest.fixture(scope='module')
def weather_dir(tmp_path_factory):
    root = tmp_path_factory.mktemp('weather_node')
    folder = root / 'weather'
    folder.mkdir()
    write_jet_stream_file(folder / 'jet.grib2')
    write_jet_stream_file(folder / 'jet.nc', file_format='netcdf')
    (folder / 'cut.grib2').write_bytes((folder / 'jet.grib2').read_bytes()[:4000])
    (folder / 'notes.txt').write_text('not a weather file\n')
    write_jet_stream_file(root / 'secret.grib2')
    os.symlink(root / 'secret.grib2', folder / 'out.grib2')
    (folder / 'sub').mkdir()
    write_jet_stream_file(folder / 'sub' / 'jet.grib2')
    return folder


@pytest.fixture(scope='module')
def planner(start_planner, weather_dir):
    return start_planner('-p', f'weather_dir:={weather_dir}')


@pytest.fixture(scope='module')
def client(planner, make_client):
    client = make_client('weather_client')
    client.wait_ready(processes=[planner])
    return client


def expected_plan(path, departure_s=None):
    """Plan the node's default request through a file, in this process."""
    parameters = load_planner_defaults()
    defaults = RequestDefaults.from_parameters(parameters, load_routes()[0])
    resolved = resolve_inputs(
        RequestInputs(weather_id=os.path.basename(path), departure_unix_time_s=departure_s),
        defaults, load_aircraft, lambda weather_id: read_weather(path, name=weather_id))
    return plan(resolved.request, resolved.aircraft, PlannerSettings.from_parameters(parameters),
                weather=resolved.weather)


def assert_answer_is(answer, expected):
    assert answer.success, answer.message
    for message, model in zip(answer.trajectories, expected.models):
        for name in TRAJECTORY_FIELDS:
            np.testing.assert_array_equal(np.frombuffer(getattr(message, name)),
                                          getattr(model.trajectory, name), err_msg=name)
    for summary, model in zip(answer.summaries, expected.models):
        assert summary.flight_time_s == model.summary.flight_time_s
        assert summary.mean_wind_component_mps == model.summary.mean_wind_component_mps
        assert summary.mean_true_airspeed_mps == model.summary.mean_true_airspeed_mps


def weather_request(weather_id, cls=PlanRoute.Request, departure_s=None):
    request = cls()
    request.weather_id = weather_id
    if departure_s is not None:
        request.departure_time.sec = int(departure_s)
        request.departure_time.nanosec = int(round((departure_s % 1) * 1e9))
    return request


def loads_logged(planner, weather_id):
    return len(re.findall(rf'weather: loaded {re.escape(weather_id)} ', planner.output()))


def test_plans_through_weather_files_by_service_and_action(client, weather_dir):
    for name in ('jet.grib2', 'jet.nc'):
        answer = client.call(weather_request(name))
        assert_answer_is(answer, expected_plan(weather_dir / name))
        assert answer.summaries[0].mean_wind_component_mps < -10.0
    departure_s = JET_STREAM_FIRST_TIME_S + 2 * 3600.0 + 0.25
    handle = client.send_goal(weather_request('jet.grib2', PlanRouteAction.Goal, departure_s))
    result = client.result(client.result_async(handle)).result
    assert_answer_is(result, expected_plan(weather_dir / 'jet.grib2', departure_s))


def test_a_field_is_loaded_once_and_reloaded_when_its_file_changes(client, planner,
                                                                   weather_dir):
    for _ in range(4):
        assert client.call(weather_request('jet.nc')).success
    assert loads_logged(planner, 'jet.nc') == 1
    # Replace the file by another field: a stronger jet.
    arrays = jet_stream_arrays()
    arrays['wind_east_mps'] = arrays['wind_east_mps'] * 1.3
    staging = weather_dir / '.jet.nc.new'
    write_weather_file(staging, **arrays, file_format='netcdf')
    os.replace(staging, weather_dir / 'jet.nc')
    answer = client.call(weather_request('jet.nc'))
    assert_answer_is(answer, expected_plan(weather_dir / 'jet.nc'))
    assert loads_logged(planner, 'jet.nc') == 2


@pytest.mark.parametrize('weather_id', [
    '../secret.grib2', '/etc/passwd', 'out.grib2', 'sub/jet.grib2', '..', 'sub/../jet.grib2',
    'jet.grib2/..', '.jet.nc.new'])
def test_weather_ids_leading_out_are_rejected_and_logged(client, planner, weather_id):
    before = planner.output().count('weather_id rejected')
    answer = client.call(weather_request(weather_id))
    assert not answer.success and answer.error_code == CODES.INVALID_REQUEST
    assert answer.message.startswith('weather_id: ')
    assert answer.trajectories == [] and answer.summaries == []
    deadline = time.monotonic() + 5.0
    while planner.output().count('weather_id rejected') == before:
        assert time.monotonic() < deadline, 'the rejection was not logged'
        time.sleep(0.05)
    assert planner.alive(), planner.output()
    assert client.call(weather_request('jet.grib2')).success     # still serving


@pytest.mark.parametrize('weather_id, departure_s, field, reason', [
    ('cut.grib2', None, 'weather_id', 'cannot be read as GRIB'),
    ('notes.txt', None, 'weather_id', 'neither a GRIB nor a NetCDF'),
    ('missing.nc', None, 'weather_id', 'no weather file'),
    ('jet.grib2', JET_STREAM_FIRST_TIME_S - 60.0, 'departure_time', 'outside the times'),
    ('jet.grib2', JET_STREAM_FIRST_TIME_S + 5.5 * 3600.0, 'weather_id', 'outside its times'),
])
def test_bad_weather_requests_name_the_field(client, weather_id, departure_s, field, reason):
    answer = client.call(weather_request(weather_id, departure_s=departure_s))
    assert not answer.success and answer.error_code == CODES.INVALID_REQUEST
    assert answer.message.startswith(f'{field}: ') and reason in answer.message


def test_list_weather_says_what_each_file_covers(client):
    response = client.call_service(ListWeather, interface.LIST_WEATHER_SERVICE,
                                   ListWeather.Request())
    assert response.success, response.message
    entries = {entry.weather_id: entry for entry in response.fields}
    assert set(entries) == {'cut.grib2', 'jet.grib2', 'jet.nc'}
    assert not entries['cut.grib2'].readable and entries['cut.grib2'].problem
    for name, kind in (('jet.grib2', 'grib'), ('jet.nc', 'netcdf')):
        entry = entries[name]
        assert entry.readable and entry.file_format == kind and entry.has_temperature
        assert (entry.south_latitude_deg, entry.north_latitude_deg) == (30.0, 70.0)
        assert entry.west_longitude_deg == pytest.approx(-40.0)
        assert entry.east_longitude_deg == pytest.approx(40.0)
        assert not entry.global_longitude
        assert list(entry.pressure_levels_pa) == [15000.0, 20000.0, 25000.0, 30000.0,
                                                  40000.0, 50000.0]
        assert [t.sec for t in entry.times] == [int(JET_STREAM_FIRST_TIME_S),
                                                int(JET_STREAM_FIRST_TIME_S) + 21600]
        assert entry.size_bytes > 0


def test_a_planner_without_weather_dir_refuses_weather_ids(start_planner, make_client, client):
    other = start_planner('-r', f'__node:={OTHER_NODE}')
    other_client = make_client('no_weather_client', planner_node=OTHER_NODE)
    other_client.wait_ready(processes=[other])
    answer = other_client.call(weather_request('jet.grib2'))
    assert not answer.success and answer.error_code == CODES.INVALID_REQUEST
    assert 'no weather directory' in answer.message
    listing = other_client.call_service(ListWeather, interface.LIST_WEATHER_SERVICE,
                                        ListWeather.Request())
    assert not listing.success and 'weather_dir' in listing.message
