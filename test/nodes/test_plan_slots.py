# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""The admission gate of the planner (nodes/plan_slots.py): cap, closing, reservations."""

import threading
import time

from cruise_planner.nodes.plan_slots import Admission, PlanSlots, RESERVATION_TIMEOUT_S


class FakeClock:
    """A monotonic clock the test moves by hand."""

    def __init__(self):
        self.now_s = 1000.0

    def __call__(self):
        return self.now_s


def test_closed_until_opened_and_again_once_closed():
    slots = PlanSlots()
    assert slots.take(4) is Admission.CLOSED
    slots.open_gate()
    assert slots.take(4) is Admission.TAKEN
    slots.close_gate()
    assert slots.take(4) is Admission.CLOSED
    assert slots.active == 1          # closing does not end what runs
    slots.release()
    assert slots.active == 0


def test_cap_counts_running_plans_and_reservations_together():
    slots = PlanSlots()
    slots.open_gate()
    assert slots.take(2) is Admission.TAKEN
    assert slots.take(2, reserve=True) is Admission.TAKEN
    assert slots.take(2) is Admission.FULL
    assert slots.take(2, reserve=True) is Admission.FULL
    assert slots.take(3) is Admission.TAKEN      # a larger cap set at run time
    slots.claim()                                # the reserved goal starts executing
    assert slots.active == 3
    for _ in range(3):
        slots.release()
    assert slots.active == 0 and slots.take(1) is Admission.TAKEN


def test_an_unclaimed_reservation_is_given_back_after_its_timeout():
    clock = FakeClock()
    slots = PlanSlots(clock)
    slots.open_gate()
    assert slots.take(1, reserve=True) is Admission.TAKEN
    clock.now_s += RESERVATION_TIMEOUT_S * 0.9
    assert slots.take(1) is Admission.FULL
    clock.now_s += RESERVATION_TIMEOUT_S * 0.2
    assert slots.active == 0
    assert slots.take(1) is Admission.TAKEN


def test_wait_idle_returns_when_the_last_plan_ends():
    slots = PlanSlots()
    slots.open_gate()
    for _ in range(2):
        assert slots.take(4) is Admission.TAKEN
    slots.close_gate()
    assert not slots.wait_idle(0.05)
    ended = []

    def finish():
        for _ in range(2):
            time.sleep(0.1)
            ended.append(time.monotonic())
            slots.release()
    thread = threading.Thread(target=finish)
    thread.start()
    assert slots.wait_idle(5.0)
    idle_at = time.monotonic()
    thread.join()
    assert len(ended) == 2 and idle_at >= ended[-1]
