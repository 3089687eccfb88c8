# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The environment of node processes started by the harness, built in one place.

It holds what ``scripts/env.sh`` sets for a shell (this venv first on PATH and on
AMENT_PREFIX_PATH, the RMW) plus what keeps a run apart from every other on the machine: its
own ROS_DOMAIN_ID and discovery limited to localhost. Standard library only.
"""

import contextlib
import os
from pathlib import Path
import shutil
import sys
from typing import Dict, Iterator, Mapping, Optional, Union

#: Fast DDS, the only RMW the venv installs (also its default; named to be explicit).
RMW_IMPLEMENTATION = 'rmw_fastrtps_cpp'
#: Discovery only over the loopback interface: processes on this machine still meet.
DISCOVERY_RANGE = 'LOCALHOST'


def venv_prefix() -> Optional[Path]:
    """Return the prefix of the running Python's venv (``.venv``), or None outside a venv."""
    return Path(sys.prefix) if sys.prefix != sys.base_prefix else None


def console_script(name: str) -> str:
    """Return the path of a console script of this venv (or found on PATH)."""
    candidate = Path(sys.executable).parent / name
    if candidate.exists():
        return str(candidate)
    found = shutil.which(name)
    if not found:
        raise FileNotFoundError(f'cannot find the {name} executable (run make setup)')
    return found


def _prepend(env, name, entry):
    """Put entry first on the os.pathsep list env[name] unless it is on it already."""
    entries = [part for part in env.get(name, '').split(os.pathsep) if part]
    if entry not in entries:
        env[name] = os.pathsep.join([entry, *entries])


def ros_environment(domain_id: int, log_dir: Optional[Union[str, Path]] = None,
                    base: Optional[Mapping[str, str]] = None) -> Dict[str, str]:
    """
    Return the environment of a node process on domain_id (a new dict).

    ``base`` (default os.environ) is copied; a RMW_IMPLEMENTATION already set is kept.
    ``log_dir`` becomes ROS_LOG_DIR (rcl's log files) when given. Output is unbuffered, so
    that a node's log file is complete up to the moment it is read.
    """
    env = dict(os.environ if base is None else base)
    prefix = venv_prefix()
    if prefix is not None:
        env['VIRTUAL_ENV'] = str(prefix)
        _prepend(env, 'PATH', str(Path(sys.executable).parent))
        _prepend(env, 'AMENT_PREFIX_PATH', str(prefix))
    env.setdefault('RMW_IMPLEMENTATION', RMW_IMPLEMENTATION)
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = DISCOVERY_RANGE
    env['ROS_DOMAIN_ID'] = str(int(domain_id))
    env['PYTHONUNBUFFERED'] = '1'
    if log_dir is not None:
        env['ROS_LOG_DIR'] = str(log_dir)
    return env


@contextlib.contextmanager
def process_environment(domain_id: int) -> Iterator[int]:
    """
    Set this process's ROS_DOMAIN_ID and localhost discovery while the block runs.

    For an rclpy context created in this process (rmw reads the discovery range from the
    environment at init) and for children that inherit os.environ. Restored afterwards.
    """
    wanted = {'ROS_DOMAIN_ID': str(int(domain_id)),
              'ROS_AUTOMATIC_DISCOVERY_RANGE': DISCOVERY_RANGE}
    saved = {key: os.environ.get(key) for key in wanted}
    os.environ.update(wanted)
    try:
        yield domain_id
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value
