# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The repository builds as a ROS workspace with colcon, the venv being the underlay.

The package sources are copied to a temporary folder and built there with
`colcon build --base-paths . msg_schemas` (colcon does not look inside the root package's
folder by itself), as a ROS developer would in a workspace's src/.
"""

import os
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
VENV = pathlib.Path(sys.prefix)
SOURCES = ['package.xml', 'setup.py', 'setup.cfg', 'resource', 'cruise_planner', 'config',
           'launch', 'msg_schemas']
PY_SITE = f'lib/python{sys.version_info[0]}.{sys.version_info[1]}/site-packages'


def copy_sources(destination):
    """Copy the packages' sources (those that exist) into destination."""
    ignore = shutil.ignore_patterns('__pycache__', '*.pyc', '*.egg-info')
    for name in SOURCES:
        source = ROOT / name
        if source.is_dir():
            shutil.copytree(source, destination / name, ignore=ignore)
        elif source.is_file():
            shutil.copy2(source, destination / name)


# 30-45 s on an idle 2-core machine; 280 s did not suffice beside a full test run and two
# other CPU-heavy jobs (load average 6): a generous bound, which a finished build ends early.
COLCON_BUILD_TIMEOUT_S = 900


@pytest.mark.timeout(COLCON_BUILD_TIMEOUT_S + 120)
def test_colcon_builds_both_packages(tmp_path):
    workspace = tmp_path / 'ws'
    workspace.mkdir()
    copy_sources(workspace)
    env = dict(os.environ)
    env['AMENT_PREFIX_PATH'] = str(VENV)
    env['CMAKE_PREFIX_PATH'] = str(VENV)
    env['PATH'] = str(VENV / 'bin') + os.pathsep + env.get('PATH', '')
    env.pop('COLCON_PREFIX_PATH', None)
    env['COLCON_HOME'] = str(tmp_path / 'colcon_home')  # no user defaults.yaml
    command = [
        str(VENV / 'bin' / 'colcon'), 'build',
        '--base-paths', '.', 'msg_schemas',
        '--event-handlers', 'console_direct-', 'console_stderr-', 'status-',
        'desktop_notification-', 'terminal_title-',
        '--parallel-workers', str(os.cpu_count() or 1),
        # No CMAKE_BUILD_TYPE: no optimisation, about 30 % less compile time than Release.
        '--cmake-args', '-DBUILD_TESTING=OFF',
        f'-DPython3_EXECUTABLE={VENV / "bin" / "python"}',
    ]
    result = subprocess.run(command, cwd=workspace, env=env, stdin=subprocess.DEVNULL,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            timeout=COLCON_BUILD_TIMEOUT_S)
    logs = '\n'.join(p.read_text(errors='replace')[-3000:]
                     for p in sorted((workspace / 'log').glob('latest_build/*/std*.log')))
    assert result.returncode == 0, f'colcon failed:\n{result.stdout[-4000:]}\n{logs}'

    install = workspace / 'install'
    for package in ('cruise_planner_msgs', 'cruise_planner'):
        marker = install / package / 'share' / 'colcon-core' / 'packages' / package
        assert marker.is_file(), f'{package} was not built:\n{result.stdout[-4000:]}'
    msgs_py = install / 'cruise_planner_msgs' / PY_SITE / 'cruise_planner_msgs'
    assert (msgs_py / 'msg' / '_trajectory.py').is_file()
    assert list(msgs_py.glob('cruise_planner_msgs_s__rosidl_typesupport_c*.so'))
    package = install / 'cruise_planner'
    assert (package / 'share' / 'cruise_planner' / 'package.xml').is_file()
    assert (package / 'share' / 'ament_index' / 'resource_index' / 'packages'
            / 'cruise_planner').is_file()
    assert (package / PY_SITE / 'cruise_planner' / '__init__.py').is_file()
    # ROS-style executables (setup.cfg): where `ros2 run` and launch look for them.
    for script in ('planner_node', 'logger_node', 'cruise-planner'):
        assert (package / 'lib' / 'cruise_planner' / script).is_file(), script

    # Without any environment (no AMENT_PREFIX_PATH, nothing sourced), the installed
    # packages find their config and message definitions in their own install prefixes.
    probe = ('from cruise_planner.config import config_dir\n'
             'from cruise_planner.recording.typestore import message_definition_dir\n'
             'print(config_dir()); print(message_definition_dir())\n')
    python_path = os.pathsep.join(str(install / name / PY_SITE)
                                  for name in ('cruise_planner', 'cruise_planner_msgs'))
    found = subprocess.run([str(VENV / 'bin' / 'python'), '-c', probe], cwd=tmp_path,
                           env={'PATH': '/usr/bin:/bin', 'HOME': str(tmp_path),
                                'PYTHONPATH': python_path},
                           capture_output=True, text=True, timeout=60)
    assert found.returncode == 0, found.stderr
    assert found.stdout.split() == [
        str((package / 'share' / 'cruise_planner' / 'config').resolve()),
        str((install / 'cruise_planner_msgs' / 'share' / 'cruise_planner_msgs' / 'msg').resolve())]
