# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Whether a recording directory can be written (recording/disk.py), on real folders."""

import errno
import os
import shutil

from cruise_planner.recording.disk import directory_problem, free_disk_bytes


def test_a_writable_directory_and_one_still_to_be_created_are_fine(tmp_path):
    assert directory_problem(tmp_path) is None
    assert directory_problem(tmp_path / 'not' / 'yet' / 'there') is None


def test_a_file_in_the_way_is_enotdir_naming_it(tmp_path):
    blocker = tmp_path / 'blocker'
    blocker.write_text('a file')
    for path in (blocker, blocker / 'rec', blocker / 'rec' / 'deeper'):
        problem = directory_problem(path)
        assert problem.errno == errno.ENOTDIR and problem.filename == str(blocker), path


def test_not_writable_for_this_process(tmp_path):
    folder = tmp_path / 'locked'
    folder.mkdir(mode=0o500)
    try:
        problem = directory_problem(folder / 'rec')
        # root writes through permission bits; everyone else is refused.
        if os.geteuid() == 0:
            assert problem is None
        else:
            assert problem.errno == errno.EACCES and problem.filename == str(folder)
    finally:
        folder.chmod(0o700)


def test_free_space_is_that_of_the_file_system(tmp_path):
    free = shutil.disk_usage(tmp_path).free
    assert abs(free_disk_bytes(tmp_path / 'not' / 'there') - free) < max(2**28, 0.02 * free)
