# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""The standard ROS docstring test (ament_pep257 0.17.3, Jazzy, "ament" convention)."""

import pathlib

from ament_pep257.main import main
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
LINTED = ['cruise_planner', 'test', 'bench', 'scripts', 'launch', 'setup.py']


@pytest.mark.linter
@pytest.mark.pep257
def test_pep257():
    paths = [str(ROOT / p) for p in LINTED if (ROOT / p).exists()]
    rc = main(argv=paths)
    assert rc == 0, 'Found code style errors / warnings (see the output above)'
