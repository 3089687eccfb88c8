# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Every bad request is refused with one PlanningError naming the field and its range."""

import dataclasses
import math

from cruise_planner.fleet import load_aircraft
from cruise_planner.physics import plan
from cruise_planner.physics import PlanningError
from cruise_planner.physics.errors import Infeasible as INFEASIBLE
from cruise_planner.physics.errors import InvalidRequest as INVALID_REQUEST
import pytest

NAN, INF = math.nan, math.inf
CASES = [
    # (changes to the Zagreb-London request, field named, words in the message, kind)
    ({'origin_latitude_deg': 91.0}, 'origin.latitude', '[-90, 90]', INVALID_REQUEST),
    ({'destination_latitude_deg': -90.5}, 'destination.latitude', '[-90, 90]', INVALID_REQUEST),
    ({'origin_longitude_deg': 181.0}, 'origin.longitude', '[-180, 180]', INVALID_REQUEST),
    ({'destination_longitude_deg': -180.01}, 'destination.longitude', '[-180, 180]',
     INVALID_REQUEST),
    ({'origin_latitude_deg': NAN}, 'origin.latitude', 'finite', INVALID_REQUEST),
    ({'mach': INF}, 'mach', 'finite', INVALID_REQUEST),
    ({'mass_kg': -INF}, 'mass_kg', 'finite', INVALID_REQUEST),
    ({'wind_east_mps': NAN}, 'wind_mps.x', 'finite', INVALID_REQUEST),
    ({'sample_interval_s': INF}, 'sample_interval_s', 'finite', INVALID_REQUEST),
    ({'cruise_altitude_m': -1.0}, 'cruise_altitude_m', '[0, 20000] m (ISA range)',
     INVALID_REQUEST),
    ({'cruise_altitude_m': 20000.5}, 'cruise_altitude_m', '[0, 20000] m (ISA range)',
     INVALID_REQUEST),
    # Within the modelled ranges but beyond the B747's limits: well formed, not flyable.
    ({'cruise_altitude_m': 14000.0}, 'cruise_altitude_m', 'above the ceiling of b747, 13747 m',
     INFEASIBLE),
    ({'mach': 0.0}, 'mach', '(0, 1]', INVALID_REQUEST),
    ({'mach': -0.5}, 'mach', '(0, 1]', INVALID_REQUEST),
    ({'mach': 1.2}, 'mach', '(0, 1]', INVALID_REQUEST),
    ({'mach': 0.95}, 'mach', 'maximum operating Mach of b747; must be within (0, 0.92]',
     INFEASIBLE),
    ({'mass_kg': -1.0}, 'mass_kg', '[178756, 396893]', INVALID_REQUEST),
    ({'mass_kg': 1e9}, 'mass_kg', '[178756, 396893]', INVALID_REQUEST),
    ({'wind_east_mps': 265.7}, 'wind_mps', 'below the airspeed', INVALID_REQUEST),
    ({'wind_east_mps': 200.0, 'wind_north_mps': 200.0}, 'wind_mps', 'below the airspeed',
     INVALID_REQUEST),
    ({'earth_models': ('flat', 'moon')}, 'earth_models', 'unknown model', INVALID_REQUEST),
    ({'earth_models': ('flat', 'flat')}, 'earth_models', 'at most once', INVALID_REQUEST),
    ({'earth_models': ()}, 'earth_models', 'at least one', INVALID_REQUEST),
    ({'integrator': 'euler'}, 'integrator', 'rk4, adaptive', INVALID_REQUEST),
    ({'route_id': 'x' * 10240}, 'route_id', 'at most 256', INVALID_REQUEST),
    ({'route_id': 'bad\nid'}, 'route_id', 'printable', INVALID_REQUEST),
    ({'destination_latitude_deg': 45.814166666666665,
     'destination_longitude_deg': 15.977777777777778}, 'destination', 'at least 1000 m',
     INVALID_REQUEST),
    ({'destination_latitude_deg': -45.814166666666665,
     'destination_longitude_deg': 15.977777777777778 - 180.0}, 'destination', 'antipodal',
     INVALID_REQUEST),
    ({'origin_latitude_deg': 80.0, 'origin_longitude_deg': 0.0, 'destination_latitude_deg': 80.0,
     'destination_longitude_deg': 180.0}, 'destination', 'latitude', INVALID_REQUEST),
    ({'sample_interval_s': 0.000001}, 'sample_interval_s', '[0.1, 3600]', INVALID_REQUEST),
    ({'sample_interval_s': 0.1, 'origin_latitude_deg': -40.0, 'origin_longitude_deg': 170.0,
     'destination_latitude_deg': 50.0, 'destination_longitude_deg': 10.0},
     'sample_interval_s', 'cap of 100000', INVALID_REQUEST),
    # A constant course of ~31 deg for 7,900 km: the flat plan's rhumb line passes 89.5 N.
    ({'destination_latitude_deg': 60.0, 'destination_longitude_deg': 150.0,
      'earth_models': ('flat',)}, 'earth_models', 'rhumb', INFEASIBLE),
    # Found by the fuzzing: at 1 m and Mach 0.5, 12,400 km burn more fuel than a 747 carries.
    ({'origin_latitude_deg': 1.4, 'origin_longitude_deg': -155.28,
      'destination_latitude_deg': 67.33, 'destination_longitude_deg': -31.91,
      'cruise_altitude_m': 1.0, 'mach': 0.5, 'mass_kg': 377139.2,
      'earth_models': ('rotating_sphere',), 'sample_interval_s': 300.0}, 'mass_kg',
     'operating empty mass', INFEASIBLE),
    ({'cruise_altitude_m': 13700.0, 'mass_kg': 396000.0}, 'cruise_altitude_m, mach, mass_kg',
     'thrust required', INFEASIBLE),
]


@pytest.mark.parametrize('changes, field, words, kind', CASES,
                         ids=[f'{c[1]}-{i}' for i, c in enumerate(CASES)])
def test_bad_request_names_the_field(zagreb_london, b747, changes, field, words, kind, settings):
    with pytest.raises(PlanningError) as error:
        plan(dataclasses.replace(zagreb_london, **changes), b747, settings)
    assert error.value.field == field
    assert words in str(error.value)
    assert type(error.value) is kind
    assert str(error.value).startswith(field + ': ')
    assert len(str(error.value)) < 400


def test_unknown_aircraft_lists_the_known_ones():
    with pytest.raises(PlanningError) as error:
        load_aircraft('a380' * 3000)
    assert error.value.field == 'aircraft'
    assert 'b747' in str(error.value) and 'a320' in str(error.value)
    assert len(str(error.value)) < 300


def test_a_second_aircraft_is_a_new_yaml_file(tmp_path, b747):
    import shutil

    from cruise_planner.config import config_dir
    import yaml
    shutil.copytree(config_dir(), tmp_path / 'config')
    data = yaml.safe_load(open(tmp_path / 'config/aircraft/b747.yaml'))
    data['aerodynamics']['cd_min'] = 0.02
    with open(tmp_path / 'config/aircraft/b747_clean.yaml', 'w') as stream:
        yaml.safe_dump(data, stream)
    clean = load_aircraft('b747_clean', str(tmp_path / 'config'))
    assert clean.performance.cd_min == 0.02 and clean.name == 'b747_clean'
    data['aerodynamics']['cd_min'] = -1
    with open(tmp_path / 'config/aircraft/broken.yaml', 'w') as stream:
        yaml.safe_dump(data, stream)
    with pytest.raises(PlanningError, match='aerodynamics.cd_min: must be > 0'):
        load_aircraft('broken', str(tmp_path / 'config'))
