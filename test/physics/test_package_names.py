# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The physics package's public names: loaded on first use, and declared in step for checkers.

- Importing ``physics.errors`` (what a ROS-free caller catches) loads no numpy, numba or scipy.
- Every public name resolves to the object its module defines.
- The ``TYPE_CHECKING`` imports (what mypy sees) name exactly the public names.
"""

import ast
import importlib
from pathlib import Path
import subprocess
import sys

import cruise_planner.physics as physics

INIT = Path(physics.__file__)


def test_the_errors_module_loads_nothing_heavy():
    code = ('import sys, cruise_planner.physics.errors\n'
            'print(sorted({m.split(".")[0] for m in sys.modules} & {"numpy", "numba", "scipy"}))')
    out = subprocess.run([sys.executable, '-c', code], check=True, text=True,
                         capture_output=True).stdout.strip()
    assert out == '[]'


def test_every_public_name_is_its_modules_object():
    for name, module in physics._MODULE_OF.items():
        defined = getattr(importlib.import_module(f'cruise_planner.physics.{module}'), name)
        assert getattr(physics, name) is defined, name
    assert sorted(physics.__all__) == sorted(physics._MODULE_OF)


def test_the_names_type_checkers_see_are_the_public_names():
    tree = ast.parse(INIT.read_text())
    guarded = next(node for node in tree.body if isinstance(node, ast.If)
                   and ast.unparse(node.test) == 'TYPE_CHECKING')
    seen = {}
    for node in guarded.body:
        assert isinstance(node, ast.ImportFrom)
        for alias in node.names:
            seen[alias.name] = node.module.rsplit('.', 1)[-1]
    assert seen == physics._MODULE_OF
