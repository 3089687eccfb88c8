# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Finding a ROS package's installed share directory, with or without the ament index.

``<prefix>/share/<package>`` holds what a package installs besides its Python code (the .msg
files of cruise_planner_msgs, the config/ of cruise_planner). The ament index
(``AMENT_PREFIX_PATH``, set by ``scripts/env.sh`` or a ROS setup.bash) is asked first when it
is set; without it the prefix is found from where the package's Python modules are installed
(``<prefix>/lib/python3.X/site-packages/<package>`` in the venv and in a colcon install), so a
console script started without any environment still finds its data.
"""

import importlib.util
import os
from pathlib import Path
import sys
from typing import Optional

#: How far above a Python package's folder its installation prefix may lie
#: (<prefix>/local/lib/python3.X/dist-packages/<package> is 5 levels).
MAX_PREFIX_LEVELS = 5


def _from_ament_index(package):
    if not os.environ.get('AMENT_PREFIX_PATH'):
        return None
    try:
        from ament_index_python.packages import get_package_share_directory
        return Path(get_package_share_directory(package))
    except (ImportError, LookupError, OSError, ValueError):
        return None


def _python_package_dir(package):
    try:
        spec = importlib.util.find_spec(package)
    except (ImportError, ValueError):
        return None
    if spec is None:
        return None
    if spec.submodule_search_locations:
        return Path(next(iter(spec.submodule_search_locations)))
    return Path(spec.origin).parent if spec.origin else None


def package_share_dir(package: str, required: str = '') -> Optional[Path]:
    """
    Return ``<prefix>/share/<package>`` (the first that has ``required`` inside), or None.

    Looked for in the ament index (when ``AMENT_PREFIX_PATH`` is set), then above the folder
    the package's Python modules are imported from, then under ``sys.prefix`` (the venv).
    """
    candidates = [_from_ament_index(package)]
    module_dir = _python_package_dir(package)
    if module_dir is not None:
        candidates += [parent / 'share' / package
                       for parent in module_dir.resolve().parents[:MAX_PREFIX_LEVELS]]
    candidates.append(Path(sys.prefix) / 'share' / package)
    for candidate in candidates:
        if candidate is not None and (candidate / required).exists():
            return candidate
    return None
