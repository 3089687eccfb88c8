# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""The demo's progress lines: ``[ elapsed ] what ... ok (duration)``, one per stage."""

import os
import sys
import time
from typing import Any


def say(*args: Any, **kwargs: Any) -> None:
    """Print, flushed; a closed stdout (e.g. piped into head) must not stop the clean-up."""
    try:
        print(*args, **kwargs, flush=True)
    except (BrokenPipeError, ValueError):
        try:
            sys.stdout = open(os.devnull, 'w', encoding='utf-8')
        except OSError:
            pass


class Progress:
    """One line per stage: ``[ elapsed ] what ... ok (duration)``."""

    def __init__(self):
        """Start the clock."""
        self.start = time.monotonic()

    def elapsed(self) -> float:
        """Seconds since the demo started."""
        return time.monotonic() - self.start

    def stage(self, text: str) -> '_Stage':
        """Context manager printing text when a stage starts and ok/FAILED when it ends."""
        return _Stage(self, text)


class _Stage:
    def __init__(self, progress: Progress, text: str):
        self.progress, self.text = progress, text

    def __enter__(self):
        self.begin = time.monotonic()
        say(f'[{self.progress.elapsed():6.1f} s] {self.text} ...', end='')
        self.note = ''
        return self

    def tick(self, every_s: float = 2.0) -> None:
        """Print a dot if every_s has passed since the last one (shows a long wait moving)."""
        now = time.monotonic()
        if now - getattr(self, '_last_tick', self.begin) >= every_s:
            self._last_tick = now
            say('.', end='')

    def __exit__(self, kind, value, traceback):
        duration = time.monotonic() - self.begin
        if kind is None:
            say(f' ok ({duration:.2f} s){self.note}')
        else:
            say(f' FAILED ({duration:.2f} s)')
        return False
