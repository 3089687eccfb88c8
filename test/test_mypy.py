# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""The package's type hints checked by mypy (its configuration: setup.cfg's [mypy])."""

import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]


@pytest.mark.linter
@pytest.mark.mypy
@pytest.mark.timeout(600)
def test_mypy():
    # A subprocess in the repository's root, so that mypy finds setup.cfg and the package.
    run = subprocess.run([sys.executable, '-m', 'mypy', 'cruise_planner'], cwd=ROOT,
                         capture_output=True, text=True)
    assert run.returncode == 0, 'mypy found errors:\n' + run.stdout + run.stderr
