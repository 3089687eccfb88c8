# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Link setup.py's data_files into the venv, as an installed ROS package has them.

`pip install -e .` installs the code (editable) and the console scripts, but setuptools'
editable mode skips data_files: share/cruise_planner/package.xml, config/, launch/ and the
ament index marker. This script reads data_files from setup.py itself (one source of truth)
and symlinks each file into sys.prefix, like `colcon build --symlink-install`, so an edited
config file is seen at once. Links it made before and setup.py no longer lists are removed
(the list is kept in <prefix>/.setup/data_files.manifest).

Usage: python install_data_files.py REPO_ROOT  (run with the venv's interpreter)
"""

import os
import pathlib
import runpy
import sys

import setuptools


def read_data_files(root):
    """Run root/setup.py with setuptools.setup() replaced, and return its data_files."""
    captured = {}

    def fake_setup(**kwargs):
        captured.update(kwargs)

    real_setup = setuptools.setup
    setuptools.setup = fake_setup
    cwd = os.getcwd()
    try:
        os.chdir(root)
        runpy.run_path(str(root / 'setup.py'), run_name='__main__')
    finally:
        os.chdir(cwd)
        setuptools.setup = real_setup
    return captured.get('data_files', [])


def link_data_files(root, prefix):
    """Symlink every data file into prefix; return the list of links."""
    links = []
    for dest_dir, files in read_data_files(root):
        for name in files:
            source = (root / name).resolve()
            if not source.is_file():
                raise SystemExit(f'install_data_files: {source} listed in setup.py is missing')
            link = prefix / dest_dir / source.name
            link.parent.mkdir(parents=True, exist_ok=True)
            if link.is_symlink() or link.exists():
                link.unlink()
            link.symlink_to(source)
            links.append(link)
    return links


def main():
    """Link the data files of the repository named on the command line into sys.prefix."""
    if sys.prefix == sys.base_prefix:
        raise SystemExit('install_data_files: run this with the venv interpreter')
    root = pathlib.Path(sys.argv[1]).resolve()
    prefix = pathlib.Path(sys.prefix)
    manifest = prefix / '.setup' / 'data_files.manifest'
    previous = manifest.read_text().split('\n') if manifest.exists() else []
    links = link_data_files(root, prefix)
    for old in set(filter(None, previous)) - {str(link) for link in links}:
        old_path = pathlib.Path(old)
        if old_path.is_symlink():
            old_path.unlink()
    manifest.parent.mkdir(parents=True, exist_ok=True)
    manifest.write_text(''.join(f'{link}\n' for link in links))
    print(f'install_data_files: {len(links)} file(s) linked into {prefix}')


if __name__ == '__main__':
    main()
