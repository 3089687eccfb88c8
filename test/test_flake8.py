# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""The standard ROS flake8 test (ament_flake8 0.17.3, Jazzy) over the project's Python files."""

import pathlib

from ament_flake8.main import main_with_errors
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
# Folders and files with the project's Python code; those that do not exist yet are skipped.
LINTED = ['cruise_planner', 'test', 'bench', 'scripts', 'launch', 'setup.py']


@pytest.mark.flake8
@pytest.mark.linter
def test_flake8():
    paths = [str(ROOT / p) for p in LINTED if (ROOT / p).exists()]
    rc, errors = main_with_errors(argv=paths)
    assert rc == 0, \
        'Found %d code style errors / warnings:\n' % len(errors) + '\n'.join(errors)
