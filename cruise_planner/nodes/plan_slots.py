# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The planner's admission gate: at most ``cap`` plans at once, and none while it is closed.

A service request takes a slot when it arrives and gives it back when answered. An action goal
takes its slot in the goal callback, so that a full (or closed) planner rejects the goal
instead of accepting and then aborting it: the slot is a *reservation* until the goal is
handed to execution (:meth:`PlanSlots.claim`). rclpy gives the goal callback no goal id and
may drop an accepted goal before executing it (when its client is gone before the goal
response is sent), so a reservation not claimed within ``RESERVATION_TIMEOUT_S`` is given
back. Closing (deactivation) refuses new requests while the running ones go on;
:meth:`PlanSlots.wait_idle` waits for them. Standard library only.
"""

import collections
import enum
import threading
import time
from typing import Optional

#: A goal reservation not handed to execution within this time is given back [s].
RESERVATION_TIMEOUT_S = 10.0


class Admission(enum.Enum):
    """What :meth:`PlanSlots.take` decided."""

    TAKEN = 'taken'
    CLOSED = 'closed'      # the planner is not active
    FULL = 'full'          # cap plans are running


class PlanSlots:
    """Counts running plans (and goal reservations) under one lock; closed until opened."""

    def __init__(self, clock=time.monotonic):
        """Start closed, with nothing running; ``clock`` gives seconds (monotonic)."""
        self._clock = clock
        self._changed = threading.Condition()
        self._open = False
        self._running = 0
        self._reservations = collections.deque()     # times the goal reservations were made

    def open_gate(self) -> None:
        """Admit requests from now on."""
        with self._changed:
            self._open = True

    def close_gate(self) -> None:
        """Refuse new requests from now on; running plans (and reserved goals) go on."""
        with self._changed:
            self._open = False

    @property
    def is_open(self) -> bool:
        """Whether requests are admitted."""
        with self._changed:
            return self._open

    @property
    def active(self) -> int:
        """Plans running now plus goals reserved and not yet executing."""
        with self._changed:
            self._expire()
            return self._running + len(self._reservations)

    def take(self, cap: int, reserve: bool = False) -> Admission:
        """
        Take a slot if the gate is open and fewer than cap are in use.

        With ``reserve`` (an action goal) the slot is a reservation until :meth:`claim`.
        Every TAKEN must be matched by :meth:`release` (after :meth:`claim` for a reservation).
        """
        with self._changed:
            self._expire()
            if not self._open:
                return Admission.CLOSED
            if self._running + len(self._reservations) >= cap:
                return Admission.FULL
            if reserve:
                self._reservations.append(self._clock())
            else:
                self._running += 1
            return Admission.TAKEN

    def claim(self) -> None:
        """Turn the oldest goal reservation into a running plan (the goal is executing)."""
        with self._changed:
            if self._reservations:
                self._reservations.popleft()
            # An expired reservation was given back already: the goal runs over the cap once.
            self._running += 1

    def release(self) -> None:
        """Give back the slot of a plan that has ended."""
        with self._changed:
            self._running = max(0, self._running - 1)
            self._changed.notify_all()

    def wait_idle(self, timeout_s: Optional[float]) -> bool:
        """Wait until nothing runs or is reserved; return whether that happened in time."""
        deadline = None if timeout_s is None else self._clock() + timeout_s
        with self._changed:
            while True:
                self._expire()
                if self._running == 0 and not self._reservations:
                    return True
                remaining = None if deadline is None else deadline - self._clock()
                if remaining is not None and remaining <= 0:
                    return False
                # Reservations expire without a notification: look again at least every 0.1 s.
                self._changed.wait(0.1 if remaining is None else min(remaining, 0.1))

    def _expire(self):
        now = self._clock()
        while self._reservations and now - self._reservations[0] > RESERVATION_TIMEOUT_S:
            self._reservations.popleft()
