# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Both nodes start as installed: no sourced environment, or one line saying what to source.

The process test runs ``installed_start_driver.py`` in a network namespace of its own
(``unshare -n``, root), so that nodes on the default ROS domain with default discovery stay
apart from every other ROS process on this machine.
"""

import json
import os
from pathlib import Path
import shutil
import subprocess

from cruise_planner.nodes import entry, stop_signals
from cruise_planner.testing.modules import import_beside
import pytest

HERE = Path(__file__).resolve().parent
lf = import_beside(__file__, 'logger_fixtures')
#: Variables of scripts/env.sh or a ROS setup.bash, none of which the nodes may need.
SOURCED = ('AMENT_PREFIX_PATH', 'CMAKE_PREFIX_PATH', 'PYTHONPATH', 'VIRTUAL_ENV',
           'CRUISE_PLANNER_ROOT', 'COLCON_PREFIX_PATH')


@pytest.mark.timeout(180)
def test_nodes_started_without_an_environment_record_a_plan(tmp_path):
    unshare, ip_program = shutil.which('unshare'), shutil.which('ip') or '/usr/sbin/ip'
    if os.geteuid() != 0 or unshare is None:
        pytest.skip('a network namespace of its own (unshare -n) needs root')
    output_dir, log_dir = tmp_path / 'rec', tmp_path / 'logs'
    log_dir.mkdir()
    env = {'PATH': '/usr/local/bin:/usr/bin:/bin', 'HOME': str(tmp_path)}
    done = subprocess.run(
        [unshare, '--net', str(lf.PYTHON), str(HERE / 'installed_start_driver.py'), ip_program,
         str(output_dir), str(log_dir)], env=env, cwd=tmp_path, capture_output=True, text=True,
        timeout=170)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    result = json.loads(done.stdout.strip().splitlines()[-1])
    for name, variables in result['environments'].items():
        assert not [v for v in variables if v in SOURCED or v.startswith(('ROS_', 'RMW_'))], (
            name, variables)
    for name, text in result['output'].items():
        assert not [w for w in ('Traceback', '[ERROR]', 'error:') if w in text], (name, text)
    assert result['codes'] == {'logger': 0, 'planner': 0}, result['output']
    bag = lf.read_bag_isolated(output_dir)
    assert bag['splits'] == bag['mcap_files'] and len(bag['splits']) == 1
    for topic, sent in result['received'].items():
        recorded = [m for t, _, m in bag['messages'] if t == topic]
        assert len(recorded) == len(sent) == 2, topic
        for i, (expected, got) in enumerate(zip(sent, recorded)):
            assert not lf.field_differences(expected, got), (topic, i)
    assert len(list((output_dir / 'csv').glob('*.csv'))) == 2
    assert len(list((output_dir / 'csv' / 'nav_log').glob('*.csv'))) == 2


def test_an_environment_problem_is_one_line_and_exit_code_2(tmp_path, monkeypatch, capsys):
    modules = {
        'needs_definitions_node': (
            'from cruise_planner.recording.typestore import DefinitionsNotFound\n'
            'def main(args):\n'
            '    raise DefinitionsNotFound("the message definitions are not installed")\n'),
        'needs_ament_index_node': (
            'from ament_index_python.packages import get_package_share_directory\n'
            'def main(args):\n'
            '    get_package_share_directory("cruise_planner")\n'),
        'needs_a_library_node': 'import no_such_ros_library  # noqa\n',
        'buggy_node': 'def main(args):\n    raise KeyError("a bug, not the environment")\n',
    }
    for name, text in modules.items():
        (tmp_path / f'{name}.py').write_text(text, encoding='utf-8')
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.delenv('AMENT_PREFIX_PATH', raising=False)
    try:
        for name in ('needs_definitions_node', 'needs_ament_index_node', 'needs_a_library_node'):
            assert entry.run('logger_node', name, []) == 2, name
            lines = capsys.readouterr().err.splitlines()
            assert len(lines) == 1, lines
            assert lines[0].startswith('logger_node: error: '), lines[0]
            assert lines[0].endswith(f'; {entry.SOURCE_HINT}'), lines[0]
            assert entry.SOURCE_HINT == (
                "run '. scripts/env.sh' (or source a ROS 2 Jazzy setup.bash) first")
        with pytest.raises(KeyError):
            entry.run('logger_node', 'buggy_node', [])
    finally:
        stop_signals.restore()
