# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Progress of a batch on stderr: a bar on a terminal, otherwise a plain line every few seconds.

Both say the flights done of the total, the flights failed, the model plans per second and
the time left (from the rate of flights so far). :meth:`BatchProgress.update` counts a
completed chunk, :meth:`BatchProgress.tick` redraws when it is time, :meth:`finish` ends the
bar's line.
"""

import shutil
import sys
import time
from typing import Optional, TextIO, Tuple

#: Seconds between two redraws of the bar, and between two plain lines.
BAR_PERIOD_S = 0.2
LINE_PERIOD_S = 5.0
_BAR_WIDTH = 30


def _duration(seconds):
    seconds = int(round(seconds))
    hours, rest = divmod(seconds, 3600)
    return f'{hours}:{rest // 60:02d}:{rest % 60:02d}' if hours else \
        f'{rest // 60}:{rest % 60:02d}'


class BatchProgress:
    """Counts of a running batch, shown on a stream (stderr by default)."""

    def __init__(self, total_flights: int, stream: Optional[TextIO] = None,
                 terminal: Optional[bool] = None, clock=time.monotonic):
        """Start counting; ``terminal`` (default: whether the stream is a TTY) picks the bar."""
        self.stream = sys.stderr if stream is None else stream
        self.terminal = self.stream.isatty() if terminal is None else terminal
        self.total_flights = total_flights
        self.flights = self.failed = self.plans = 0
        self._clock = clock
        self.started = clock()
        self._shown_at = None
        self._shown_counts: Optional[Tuple[int, int, int]] = None

    def update(self, flights: int, failed: int, plans: int) -> None:
        """Count a completed chunk: its flights, failed flights and model plans."""
        self.flights += flights
        self.failed += failed
        self.plans += plans
        self.tick()

    @property
    def elapsed_s(self) -> float:
        """Seconds since the start."""
        return self._clock() - self.started

    def plans_per_s(self) -> float:
        """Model plans per second so far."""
        elapsed = self.elapsed_s
        return self.plans / elapsed if elapsed > 0 else 0.0

    def text(self) -> str:
        """Return the counts as one line (without the bar)."""
        elapsed = self.elapsed_s
        left = self.total_flights - self.flights
        if self.flights and elapsed > 0:
            eta = _duration(left * elapsed / self.flights)
        else:
            eta = '?'
        return (f'{self.flights}/{self.total_flights} flights, {self.failed} failed, '
                f'{self.plans_per_s():.0f} plans/s, ETA {eta}')

    def tick(self, force: bool = False) -> None:
        """Redraw the bar, or print a line, if its period has passed (always with force)."""
        now = self._clock()
        period = BAR_PERIOD_S if self.terminal else LINE_PERIOD_S
        if not force and self._shown_at is not None and now - self._shown_at < period:
            return
        self._shown_at = now
        self._shown_counts = (self.flights, self.failed, self.plans)
        if self.terminal:
            fraction = self.flights / self.total_flights if self.total_flights else 1.0
            filled = int(round(_BAR_WIDTH * fraction))
            line = f'[{"#" * filled}{"." * (_BAR_WIDTH - filled)}] {self.text()}'
            width = shutil.get_terminal_size((100, 20)).columns - 1
            self.stream.write('\r' + line[:width].ljust(width))
        else:
            self.stream.write(f'batch: {self.text()}\n')
        self.stream.flush()

    def finish(self) -> None:
        """Show the final counts unless just shown (and end the bar's line)."""
        if self.terminal or self._shown_counts != (self.flights, self.failed, self.plans):
            self.tick(force=True)
        if self.terminal:
            self.stream.write('\n')
            self.stream.flush()
