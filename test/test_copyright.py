# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Every Python file of the project starts with the project's copyright and license header.

ament_copyright has no Jazzy wheel on PyPI, so this is the project's own check: the first two
lines of each file must be exactly HEADER (no shebang or blank line before them).
"""

import pathlib

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
HEADER = [
    '# Copyright 2026 The cruise_planner authors',
    '# SPDX-License-Identifier: Apache-2.0',
]
CHECKED_DIRS = ['cruise_planner', 'test', 'bench', 'scripts', 'launch']


def python_files():
    """Return every .py file in CHECKED_DIRS and at the repository's top level."""
    files = sorted(ROOT.glob('*.py'))
    for folder in CHECKED_DIRS:
        files += sorted(p for p in (ROOT / folder).rglob('*.py') if '__pycache__' not in p.parts)
    return files


def header_problem(path):
    """Return why path lacks the header, or None when it starts with it."""
    lines = path.read_text(encoding='utf-8').splitlines()[:len(HEADER)]
    if lines != HEADER:
        return f'{path}: starts with {lines!r}'
    return None


@pytest.mark.copyright
@pytest.mark.linter
def test_copyright():
    files = python_files()
    assert ROOT / 'setup.py' in files and len(files) > 5, 'the file search found too little'
    problems = [p for p in map(header_problem, files) if p]
    assert not problems, 'Files not starting with\n  {}\n:\n'.format(
        '\n  '.join(HEADER)) + '\n'.join(problems)


def test_header_check_rejects_a_shebang_before_the_header(tmp_path):
    bad = tmp_path / 'bad.py'
    bad.write_text('#!/usr/bin/env python3\n' + '\n'.join(HEADER) + '\n')
    good = tmp_path / 'good.py'
    good.write_text('\n'.join(HEADER) + '\n"""Doc."""\n')
    assert header_problem(bad) is not None
    assert header_problem(good) is None
