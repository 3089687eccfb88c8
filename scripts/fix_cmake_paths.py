# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Point the ROS wheels' exported CMake targets at this venv's Python and numpy headers.

The Jazzy wheels on PyPI were built in a manylinux container whose Python lives in
/opt/python/cp311-cp311; their exported CMake targets name that interpreter's include
directory and numpy's. CMake's generate step fails on non-existent include directories, so
these paths are rewritten in the .cmake files under the venv's share/ folder, and nowhere
else. Running it again changes nothing (idempotent).

Usage: python fix_cmake_paths.py  (run with the venv's interpreter)
"""

import pathlib
import sys
import sysconfig

import numpy

BUILD_PREFIX = '/opt/python/cp311-cp311'


def replacements():
    """Return (old, new) path pairs, the longer (more specific) path first."""
    build_site = f'{BUILD_PREFIX}/lib/python3.11/site-packages'
    return [
        (f'{build_site}/numpy/_core/include', numpy.get_include()),
        (f'{BUILD_PREFIX}/include/python3.11', sysconfig.get_paths()['include']),
    ]


def fix(prefix):
    """Rewrite the build machine's paths in prefix/share/**/*.cmake; return files changed."""
    pairs = replacements()
    for _, new in pairs:
        if not pathlib.Path(new).is_dir():
            raise SystemExit(f'fix_cmake_paths: include directory {new} does not exist')
    changed = []
    for path in sorted(pathlib.Path(prefix, 'share').glob('*/cmake/*.cmake')):
        text = path.read_text()
        if BUILD_PREFIX not in text:
            continue
        new_text = text
        for old, new in pairs:
            new_text = new_text.replace(old, new)
        if new_text != text:
            path.write_text(new_text)
            changed.append(path)
    return changed


def main():
    """Fix the current interpreter's prefix (the venv) and report what changed."""
    if sys.prefix == sys.base_prefix:
        raise SystemExit('fix_cmake_paths: run this with the venv interpreter, not the system one')
    changed = fix(sys.prefix)
    print(f'fix_cmake_paths: {len(changed)} CMake file(s) rewritten in {sys.prefix}')


if __name__ == '__main__':
    main()
