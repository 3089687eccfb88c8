# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""The batch's progress: a bar on a terminal, a plain line every few seconds otherwise."""

import io

from cruise_planner.batch.progress import BatchProgress
from cruise_planner.batch.progress import LINE_PERIOD_S


class Clock:
    """A clock the test moves by hand."""

    def __init__(self):
        self.now = 100.0

    def __call__(self):
        return self.now


def test_plain_lines_every_few_seconds_with_counts_rate_and_eta():
    clock, stream = Clock(), io.StringIO()
    progress = BatchProgress(1000, stream, terminal=False, clock=clock)
    clock.now += 10.0
    progress.update(100, 3, 200)
    clock.now += LINE_PERIOD_S / 2
    progress.update(20, 0, 40)          # too soon for another line
    clock.now += LINE_PERIOD_S / 2
    progress.tick()
    progress.finish()                   # the counts were just shown
    lines = stream.getvalue().splitlines()
    # 100 of 1000 flights in 10 s: 900 left at 10 flights/s; 200 plans in 10 s.
    assert lines[0] == 'batch: 100/1000 flights, 3 failed, 20 plans/s, ETA 1:30'
    assert lines[1] == 'batch: 120/1000 flights, 3 failed, 16 plans/s, ETA 1:50'
    assert len(lines) == 2


def test_a_bar_on_a_terminal():
    clock, stream = Clock(), io.StringIO()
    progress = BatchProgress(40, stream, terminal=True, clock=clock)
    clock.now += 2.0
    progress.update(10, 1, 10)
    clock.now += 2.0
    progress.update(30, 0, 30)
    progress.finish()
    text = stream.getvalue()
    frames = text.split('\r')[1:]
    assert frames[0].startswith('[' + '#' * 8 + '.' * 22 + '] 10/40 flights, 1 failed, '
                                '5 plans/s, ETA 0:06')
    assert frames[-1].startswith('[' + '#' * 30 + '] 40/40 flights, 1 failed, 10 plans/s')
    assert text.endswith('\n')
