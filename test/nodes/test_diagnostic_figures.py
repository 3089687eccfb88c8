# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""The planner's figures for /diagnostics (nodes/diagnostics.py), against counts by hand."""

import math
import random

from cruise_planner import interface
from cruise_planner.interface import ErrorCode, LoggerDiagnosticKey, PlannerDiagnosticKey
from cruise_planner.nodes.diagnostics import (
    logger_status, LoggerHealth, planner_status, PlannerStatistics, seconds_text)
from diagnostic_msgs.msg import DiagnosticStatus
import pytest


def nearest_rank(values, fraction):
    ordered = sorted(values)
    return ordered[math.ceil(fraction * len(ordered)) - 1]


@pytest.mark.parametrize('window', [1, 2, 5, 20, 100])
def test_counts_and_window_percentiles_match_a_count_by_hand(window):
    rng = random.Random(window)
    statistics = PlannerStatistics(window)
    outcomes = []
    for _ in range(3 * window + 7):
        code = rng.choice(list(ErrorCode))
        latency_ns = rng.randrange(10**5, 10**10) if code == ErrorCode.NONE else None
        statistics.record(code, latency_ns)
        outcomes.append((code, latency_ns))
    figures = statistics.figures()
    assert figures.requests == len(outcomes)
    assert figures.plans_served == sum(1 for code, _ in outcomes if code == ErrorCode.NONE)
    assert figures.busy_rejections == sum(1 for code, _ in outcomes if code == ErrorCode.BUSY)
    assert figures.inactive_rejections == sum(
        1 for code, _ in outcomes if code == ErrorCode.INACTIVE)
    assert figures.failures == {code: sum(1 for c, _ in outcomes if c == code)
                                for code in (ErrorCode.INVALID_REQUEST, ErrorCode.INFEASIBLE,
                                             ErrorCode.CANCELED, ErrorCode.INTERNAL)}
    recent = outcomes[-window:]
    assert figures.rejected_in_window == sum(
        1 for code, _ in recent if code not in (ErrorCode.NONE, ErrorCode.CANCELED))
    served = [ns for code, ns in outcomes if code == ErrorCode.NONE][-window:]
    assert figures.latency_samples == len(served)
    if served:
        assert figures.latency_p50_ns == nearest_rank(served, 0.50)
        assert figures.latency_p95_ns == nearest_rank(served, 0.95)


def test_no_plans_no_percentiles():
    figures = PlannerStatistics(10).figures()
    assert (figures.latency_samples, figures.latency_p50_ns, figures.latency_p95_ns) == (
        0, None, None)
    status = planner_status('cruise_planner', 'host', figures, 'active', False, 0)
    values = {pair.key: pair.value for pair in status.values}
    assert values[PlannerDiagnosticKey.LATENCY_P50_S] == ''
    assert status.level == DiagnosticStatus.OK and status.message == 'serving'


@pytest.mark.parametrize('rejected, served, level', [      # of 3 cancelled + these
    (0, 4, DiagnosticStatus.OK), (4, 3, DiagnosticStatus.OK), (5, 2, DiagnosticStatus.OK),
    (6, 1, DiagnosticStatus.WARN), (4, 0, DiagnosticStatus.WARN)])
def test_warn_when_most_requests_of_the_window_are_rejected(rejected, served, level):
    statistics = PlannerStatistics(10)
    for _ in range(served):
        statistics.record(ErrorCode.NONE, 1000)
    for _ in range(rejected):
        statistics.record(ErrorCode.BUSY)
    for _ in range(3):
        statistics.record(ErrorCode.CANCELED)    # asked for by the client: not a rejection
    status = planner_status('ns/cruise_planner', 'host', statistics.figures(), 'active', True,
                            1)
    assert status.level == level
    assert status.name == f'ns/cruise_planner: {interface.PLANNER_DIAGNOSTIC_TASK}'
    keys = [pair.key for pair in status.values]
    assert len(keys) == len(set(keys))
    assert {interface.failure_key(code) for code in interface.FAILURE_CODES} <= set(keys)


@pytest.mark.parametrize('nanoseconds, text', [
    (0, '0.000000000'), (1, '0.000000001'), (2_500_000_000, '2.500000000'),
    (12_345_678_901, '12.345678901'), (None, '')])
def test_seconds_text_is_exact(nanoseconds, text):
    assert seconds_text(nanoseconds) == text


@pytest.mark.parametrize('bag_problem, csv_failing, level', [
    (None, False, DiagnosticStatus.OK), (None, True, DiagnosticStatus.WARN),
    ('x: [ENOTDIR 20] Not a directory', False, DiagnosticStatus.ERROR),
    ('x: [ENOTDIR 20] Not a directory', True, DiagnosticStatus.ERROR)])
def test_logger_level(bag_problem, csv_failing, level):
    health = LoggerHealth(messages_recorded=6, bytes_recorded=1234, messages_pending=0,
                          messages_dropped=0, bag='/tmp/rec', free_disk_bytes=None,
                          last_write_error='earlier', bag_problem=bag_problem,
                          csv_failing=csv_failing)
    status = logger_status('cruise_logger', 'host', health)
    assert status.level == level
    values = {pair.key: pair.value for pair in status.values}
    assert values[LoggerDiagnosticKey.BYTES_RECORDED] == '1234'
    assert values[LoggerDiagnosticKey.FREE_DISK_BYTES] == ''
    if bag_problem:
        assert bag_problem in status.message
