# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Message definitions found without the ament index; installed share dirs; the CSV export."""

import csv
import io
import json
from pathlib import Path
import sys

from cruise_planner import interface
from cruise_planner.physics import TRAJECTORY_FIELDS
from cruise_planner.recording import typestore as recording_types
from cruise_planner.recording.csv_export import safe_file_stem, TrajectoryCsvExport
from cruise_planner.share_dirs import package_share_dir
import numpy as np
import pytest

VENV = Path(sys.prefix)
TRAJECTORY_TYPE = interface.RECORDABLE_TOPICS[interface.TRAJECTORY_TOPIC]


def test_definitions_are_found_without_ament_prefix_path(monkeypatch):
    expected = VENV / 'share' / interface.MSG_PACKAGE / 'msg'
    assert recording_types.message_definition_dir() == expected        # the ament index
    monkeypatch.delenv('AMENT_PREFIX_PATH', raising=False)
    assert recording_types.message_definition_dir() == expected        # beside the package
    typestore = recording_types.build_typestore()
    for name in interface.RECORDED_MESSAGE_NAMES:
        msgtype = f'{interface.MSG_PACKAGE}/msg/{name}'
        # rosidl wrote the type hashes next to the .msg files when it built the package.
        description = json.loads((expected / f'{name}.json').read_text(encoding='utf-8'))
        hashes = {h['type_name']: h['hash_string'] for h in description['type_hashes']}
        assert typestore.hash_rihs01(msgtype) == hashes[msgtype], name


def test_missing_definitions_say_what_is_missing(tmp_path):
    with pytest.raises(recording_types.DefinitionsNotFound, match='GeoPoint.msg'):
        recording_types.build_typestore(tmp_path)


def _fake_install(prefix, package, site='lib/python3.11/site-packages'):
    """Lay out <prefix>/<site>/<package>/__init__.py and <prefix>/share/<package>/config/."""
    (prefix / site / package).mkdir(parents=True)
    (prefix / site / package / '__init__.py').write_text('', encoding='utf-8')
    (prefix / 'share' / package / 'config').mkdir(parents=True)
    return prefix / site


def test_share_dir_beside_an_installed_package_and_from_the_ament_index(tmp_path, monkeypatch):
    package = 'cruise_share_probe'
    site = _fake_install(tmp_path / 'install' / package, package,
                         'local/lib/python3.11/dist-packages')
    monkeypatch.syspath_prepend(str(site))
    monkeypatch.delenv('AMENT_PREFIX_PATH', raising=False)
    beside = tmp_path / 'install' / package / 'share' / package
    assert package_share_dir(package, 'config') == beside
    assert package_share_dir(package, 'no_such_folder') is None
    # With the ament index set, the package registered there comes first.
    indexed = tmp_path / 'underlay'
    _fake_install(indexed, package)
    marker = indexed / 'share' / 'ament_index' / 'resource_index' / 'packages' / package
    marker.parent.mkdir(parents=True)
    marker.write_text('', encoding='utf-8')
    monkeypatch.setenv('AMENT_PREFIX_PATH', str(indexed))
    assert package_share_dir(package, 'config') == indexed / 'share' / package
    assert package_share_dir('cruise_share_unknown', 'config') is None


def _trajectory_cdr(typestore, route_id, earth_model, samples):
    types = typestore.types
    header = types['std_msgs/msg/Header'](
        stamp=types['builtin_interfaces/msg/Time'](sec=1, nanosec=2), frame_id='enu')
    arrays = {name: np.sqrt(np.arange(samples) + index) * (-1) ** index
              for index, name in enumerate(TRAJECTORY_FIELDS)}
    message = types[TRAJECTORY_TYPE](header=header, route_id=route_id,
                                     earth_model=earth_model, **arrays)
    return bytes(typestore.serialize_cdr(message, TRAJECTORY_TYPE)), arrays


def test_trajectory_csv_holds_every_sample_exactly(tmp_path):
    typestore = recording_types.build_typestore()
    export = TrajectoryCsvExport(typestore)
    data, arrays = _trajectory_cdr(typestore, 'zagreb/london', 'flat', 7)
    first = export.write(tmp_path, data)
    second = export.write(tmp_path, data)
    assert (first.name, second.name) == ('zagreb_london_flat.csv', 'zagreb_london_flat_2.csv')
    rows = list(csv.reader(io.StringIO(first.read_text(encoding='utf-8'))))
    assert rows[0] == list(TRAJECTORY_FIELDS)          # the .msg order, units in the names
    assert len(rows) == 8
    for column, name in enumerate(TRAJECTORY_FIELDS):
        assert [float(row[column]) for row in rows[1:]] == arrays[name].tolist(), name
    assert second.read_bytes() == first.read_bytes()
    assert not list((tmp_path / 'csv').glob('.*'))     # no temporary file left


def test_file_stems_are_safe():
    assert safe_file_stem('../etc/passwd') == '_etc_passwd'
    assert safe_file_stem('') == 'unnamed'
    assert len(safe_file_stem('x' * 500)) == 80
