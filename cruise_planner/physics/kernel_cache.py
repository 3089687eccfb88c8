# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Where numba caches the compiled kernels: a folder keyed on a hash of every physics source.

numba's on-disk cache (``cache=True``) checks only the compiled function's own file: a kernel
that inlines a function of another module, or reads a layout constant from one, is loaded
from the cache even after that other file changed, and then runs the old code. Keying the
whole cache folder on a hash of all the sources of ``cruise_planner.physics`` makes that
impossible: any change to any kernel source selects a new, empty folder.

The folder is ``<base>/numba-<hash>``, where base is ``$CRUISE_PLANNER_CACHE_DIR``, else
``$XDG_CACHE_HOME/cruise_planner``, else ``~/.cache/cruise_planner``. It must be chosen before
the first kernel is decorated, so importing this module calls :func:`use_source_keyed_cache`
and ``cruise_planner/physics/__init__.py`` imports it first of all. It imports only the
standard library (numba reads ``NUMBA_CACHE_DIR`` when it is first imported; if it already
was, its config is set too).
``make setup`` fills the folder once (``cruise-planner warm-up``, which prunes old ones).
"""

import hashlib
import os
from pathlib import Path
import shutil
import sys
from typing import List

#: The package whose sources key the cache (the numba kernels all live in it).
PHYSICS_DIR = Path(__file__).resolve().parent
#: Hex digits of the source hash in the folder name (64 bits: collisions are not a concern).
HASH_DIGITS = 16
#: Cache folders of other source versions kept by :func:`prune_other_caches` (newest first).
KEEP_OTHER_CACHES = 3
CACHE_PREFIX = 'numba-'
#: Written into a cache folder by ``cruise-planner warm-up`` when every kernel is compiled.
WARMED_MARKER = '.warmed'


def source_hash(root: Path = PHYSICS_DIR) -> str:
    """Return a hash of the names and contents of every ``.py`` file below root."""
    digest = hashlib.sha256()
    for path in sorted(root.rglob('*.py')):
        digest.update(path.relative_to(root).as_posix().encode())
        digest.update(b'\0')
        digest.update(path.read_bytes())
        digest.update(b'\0')
    return digest.hexdigest()[:HASH_DIGITS]


def cache_base_dir() -> Path:
    """Return the folder that holds the cache folders of every source version."""
    explicit = os.environ.get('CRUISE_PLANNER_CACHE_DIR')
    if explicit:
        return Path(explicit)
    xdg = os.environ.get('XDG_CACHE_HOME')
    return (Path(xdg) if xdg else Path.home() / '.cache') / 'cruise_planner'


def kernel_cache_dir(root: Path = PHYSICS_DIR) -> Path:
    """Return the cache folder of the current sources (of root's package)."""
    return cache_base_dir() / f'{CACHE_PREFIX}{source_hash(root)}'


def use_source_keyed_cache(root: Path = PHYSICS_DIR) -> Path:
    """Point numba's cache at :func:`kernel_cache_dir` (before any kernel is compiled)."""
    folder = kernel_cache_dir(root)
    os.environ['NUMBA_CACHE_DIR'] = str(folder)
    config = sys.modules.get('numba.core.config')
    if config is not None:
        config.CACHE_DIR = str(folder)  # type: ignore[attr-defined]  # set at run time
    return folder


def prune_other_caches(keep: int = KEEP_OTHER_CACHES) -> List[Path]:
    """Delete all but the ``keep`` newest cache folders of other sources; return the deleted."""
    current = kernel_cache_dir()
    base = cache_base_dir()
    if not base.is_dir():
        return []
    others = sorted((path for path in base.glob(CACHE_PREFIX + '*')
                     if path.is_dir() and path != current),
                    key=lambda path: path.stat().st_mtime, reverse=True)
    deleted = others[keep:]
    for path in deleted:
        shutil.rmtree(path, ignore_errors=True)
    return deleted


def is_warmed() -> bool:
    """Whether the current sources' kernels have all been compiled (the warm-up finished)."""
    return (kernel_cache_dir() / WARMED_MARKER).is_file()


use_source_keyed_cache()

if __name__ == '__main__':
    # `python -S kernel_cache.py` (make setup): the cache folder, and whether it is warmed.
    print(f'{"warm" if is_warmed() else "cold"} {kernel_cache_dir()}')
