# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""The standard ROS flake8 test (ament_flake8 0.17.3, Jazzy) over the project's Python files."""

import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
# Folders and files with the project's Python code; those that do not exist yet are skipped.
LINTED = ['cruise_planner', 'test', 'bench', 'scripts', 'launch', 'setup.py']
# flake8 checks files in a multiprocessing pool of forked workers. Forked from a test process
# that has loaded rclpy, DDS and numba (their threads running), the workers crashed with a
# segmentation fault at their first garbage collection and the pool kept replacing them: so it
# runs in a fresh interpreter of its own, which forks nothing but itself.
RUN_AMENT_FLAKE8 = ('import sys; from ament_flake8.main import main_with_errors; '
                    'rc, errors = main_with_errors(argv=sys.argv[1:]); '
                    'print(len(errors)); sys.exit(rc)')


@pytest.mark.flake8
@pytest.mark.linter
def test_flake8():
    paths = [str(ROOT / p) for p in LINTED if (ROOT / p).exists()]
    done = subprocess.run([sys.executable, '-c', RUN_AMENT_FLAKE8, *paths],
                          capture_output=True, text=True, timeout=170)
    assert done.returncode == 0, \
        'ament_flake8 found code style errors / warnings:\n' + done.stdout + done.stderr
