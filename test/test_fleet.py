# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""The aircraft registry: ids of both sources, any case, what is left out and why."""

import shutil
import warnings

from cruise_planner import fleet
from cruise_planner.config import config_dir
from cruise_planner.fleet import load_aircraft
from cruise_planner.physics import InvalidRequest
from cruise_planner.physics.aircraft import OpenapPerformance
from cruise_planner.physics.aircraft import SeedPerformance
import pytest
import yaml

openap = pytest.importorskip('openap')


def openap_types_with_a_polar():
    """Return OpenAP's types whose openap.Drag loads without a synonym, by OpenAP itself."""
    usable = []
    for code in openap.prop.available_aircraft():
        try:
            with warnings.catch_warnings():
                warnings.simplefilter('ignore')
                openap.Drag(code)
                openap.FuelFlow(code)
        except ValueError:
            continue
        usable.append(code)
    return usable


def test_ids_are_the_seed_files_and_openaps_types_with_a_polar():
    registry = fleet.fleet()
    usable = openap_types_with_a_polar()
    assert registry.ids == ('b747', *sorted(usable))
    assert len(usable) == 26
    assert sorted(registry.left_out) == sorted(set(openap.prop.available_aircraft())
                                               - set(usable))
    assert all('no drag polar' in reason for reason in registry.left_out.values())


@pytest.mark.parametrize('name, code, source, model', [
    ('A320', 'a320', 'openap', OpenapPerformance), ('b744', 'b744', 'openap', OpenapPerformance),
    ('B747', 'b747', 'seed', SeedPerformance), ('A359', 'a359', 'openap', OpenapPerformance)])
def test_any_case_names_the_same_aircraft(name, code, source, model):
    aircraft = load_aircraft(name)
    assert aircraft is fleet.aircraft_named(code) and aircraft.name == code
    assert aircraft.source == source and isinstance(aircraft.performance, model)


@pytest.mark.parametrize('name', ['a380', 'b7471', '', None, 747, 'x' * 5000])
def test_unknown_names_name_themselves_and_the_known_ids(name):
    with pytest.raises(InvalidRequest) as error:
        fleet.aircraft_named(name)
    assert error.value.field == 'aircraft'
    assert 'known: b747, a20n, a319' in error.value.reason and 'glf6' in error.value.reason
    assert repr(name)[:20].strip("'") in error.value.reason
    assert len(str(error.value)) < 300


def test_a_seed_file_named_like_an_openap_type_is_refused(tmp_path):
    shutil.copytree(config_dir(), tmp_path / 'config')
    shutil.copy(tmp_path / 'config/aircraft/b747.yaml', tmp_path / 'config/aircraft/a320.yaml')
    with pytest.raises(InvalidRequest, match='a320: both a seed file'):
        fleet.Fleet(str(tmp_path / 'config'))


def test_the_reference_mass_fraction_comes_from_the_config(tmp_path):
    shutil.copytree(config_dir(), tmp_path / 'config')
    path = tmp_path / 'config' / fleet.OPENAP_SETTINGS_FILE
    settings = yaml.safe_load(path.read_text())
    settings['reference_mass_fraction'] = 0.25
    path.write_text(yaml.safe_dump(settings))
    b744 = fleet.Fleet(str(tmp_path / 'config')).aircraft_named('b744')
    data = openap.prop.aircraft('b744')
    assert b744.reference_mass_kg == pytest.approx(data['oew'] + 0.25 * (data['mtow']
                                                                         - data['oew']))
    assert any('OEW + 0.25 (MTOW - OEW)' in note for note in b744.notes)


def test_notes_say_what_is_used_where_openap_has_no_value():
    # a359: no t/c, no cruise thrust of its engine, no fitted fuel model (asserted on OpenAP).
    data = openap.prop.aircraft('a359')
    engine = openap.prop.engine(data['engine']['default'])
    assert data['wing']['t/c'] is None and not engine['cruise_thrust'] > 0
    notes = ' | '.join(fleet.aircraft_named('a359').notes)
    assert 't/c not in OpenAP; 0.12' in notes
    assert f'{0.2 * engine["max_thrust"] + 890:.0f} N per engine' in notes
    assert 'no fuel model fitted for this type' in notes
    # a320: its engine has a cruise thrust; its fuel model is fitted for another variant.
    a320 = ' | '.join(fleet.aircraft_named('a320').notes)
    assert 'cruise thrust' not in a320 and 'fitted for CFM56-5B4/P' in a320
