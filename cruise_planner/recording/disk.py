# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Whether a recording directory can be written now, and the free space where it lives.

Checked without writing anything: the directory (or, while it does not exist yet, the nearest
folder above it, where it would be created) must be a directory, on a file system mounted
read-write, and writable and searchable by this process (``os.access``, which also refuses
root an immutable directory). Standard library only.
"""

import errno
import os
from pathlib import Path
import shutil
from typing import Optional, Union


def _nearest_existing(path: Path) -> Path:
    """Return path or the nearest folder above it that exists."""
    current = path
    while not current.exists() and current.parent != current:
        current = current.parent
    return current


def directory_problem(path: Union[str, Path]) -> Optional[OSError]:
    """Return an OSError (errno, path) saying why path cannot be written now, None if it can."""
    existing = _nearest_existing(Path(os.path.abspath(path)))
    try:
        read_only = existing.is_dir() and bool(os.statvfs(existing).f_flag & os.ST_RDONLY)
    except OSError as error:
        return error
    if not existing.is_dir():
        code = errno.ENOTDIR
    elif read_only:
        code = errno.EROFS
    elif not os.access(existing, os.W_OK | os.X_OK):
        code = errno.EACCES
    else:
        return None
    return OSError(code, os.strerror(code), str(existing))


def free_disk_bytes(path: Union[str, Path]) -> Optional[int]:
    """Return the bytes free to unprivileged users on path's file system; None if unknown."""
    try:
        return shutil.disk_usage(_nearest_existing(Path(os.path.abspath(path)))).free
    except OSError:
        return None
