# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Import a helper module that sits next to a test file, under its own name, once per process.

pytest runs with ``--import-mode=importlib``: no test folder is on sys.path, so a test module
cannot ``import`` a helper beside it. :func:`import_beside` loads it from its file and keeps it
in sys.modules, so every test module that asks for it shares one module (and its fixtures).
"""

import importlib.util
from pathlib import Path
import sys
from types import ModuleType
from typing import Union


def import_beside(anchor_file: Union[str, Path], name: str) -> ModuleType:
    """Return the module ``<name>.py`` of anchor_file's folder, imported once as ``name``."""
    if name not in sys.modules:
        spec = importlib.util.spec_from_file_location(name, Path(anchor_file).with_name(
            f'{name}.py'))
        module = importlib.util.module_from_spec(spec)  # type: ignore[arg-type]  # a .py: a spec
        sys.modules[name] = module
        try:
            spec.loader.exec_module(module)  # type: ignore[union-attr]  # and a loader
        except BaseException:
            del sys.modules[name]
            raise
    return sys.modules[name]
