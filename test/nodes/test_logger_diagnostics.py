# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The logger's /diagnostics, seen from this process: what it recorded, and ERROR while it cannot.

The planner and the logger run as processes (``logger_fixtures``). The figures are checked
against the bag on disk (its metadata.yaml, the raw messages read back with rosbags) and the
file system; the output directory is made unwritable the way root cannot write through
either: it is replaced by a file (ENOTDIR), and put back.
"""

import os
import shutil
import time

from cruise_planner.interface import LoggerDiagnosticKey as Key
from cruise_planner.nodes.processes import EVENT_TIMEOUT_S
from cruise_planner.testing.diagnostics import DiagnosticsMonitor, logger_status_name
from cruise_planner.testing.modules import import_beside
from diagnostic_msgs.msg import DiagnosticStatus
import pytest
from rosbags.highlevel import AnyReader

lf = import_beside(__file__, 'logger_fixtures')
procs = lf.procs
client = lf.client

NAME = logger_status_name()
OK, WARN, ERROR = (int.from_bytes(level, 'little') for level in (
    DiagnosticStatus.OK, DiagnosticStatus.WARN, DiagnosticStatus.ERROR))


#: messages_recorded of one and of two plans (every recorded topic, both default models).
ONE_PLAN, TWO_PLANS = str(lf.PER_PLAN), str(2 * lf.PER_PLAN)


@pytest.fixture
def monitor(client):
    return DiagnosticsMonitor(client.ros)


def start(procs, client, monitor, output_dir):
    """Start the planner and a logger; return the logger once its status is published."""
    procs.planner()
    logger = procs.logger(output_dir)
    monitor.wait_for(NAME, 30.0, processes=[logger])
    return logger


def raw_bytes(output_dir):
    """Return the total size of the serialized messages in the bag, read back with rosbags."""
    with AnyReader([output_dir]) as reader:
        return sum(len(raw) for _, _, raw in reader.messages())


@pytest.mark.timeout(90)
def test_figures_are_those_of_the_bag_on_disk(procs, client, monitor, tmp_path):
    output_dir = tmp_path / 'rec'
    logger = start(procs, client, monitor, output_dir)
    client.plan()
    client.plan()
    status = monitor.wait_for(NAME, EVENT_TIMEOUT_S,
                              lambda s: s.values[Key.MESSAGES_RECORDED] == TWO_PLANS,
                              processes=[logger])
    assert lf.recorded_count(output_dir) == 2 * lf.PER_PLAN
    assert status.number(Key.BYTES_RECORDED) == raw_bytes(output_dir)
    assert status.values[Key.BAG] == str(output_dir)
    assert status.values[Key.MESSAGES_PENDING] == '0'
    assert status.values[Key.MESSAGES_DROPPED] == '0'
    assert status.values[Key.LAST_WRITE_ERROR] == ''
    free = shutil.disk_usage(output_dir).free
    assert abs(status.number(Key.FREE_DISK_BYTES) - free) < max(2**28, 0.02 * free)
    assert (status.level, status.message) == (OK, 'recording')
    assert status.hardware_id


@pytest.mark.timeout(90)
def test_unwritable_output_dir_is_error_within_2_s_and_ok_once_writable(procs, client,
                                                                        monitor, tmp_path):
    output_dir = tmp_path / 'rec'
    moved = tmp_path / 'rec.moved'
    logger = start(procs, client, monitor, output_dir)
    client.plan()
    monitor.wait_for(NAME, EVENT_TIMEOUT_S, lambda s: s.values[Key.MESSAGES_RECORDED] == ONE_PLAN
                     and s.level == OK, processes=[logger])

    os.rename(output_dir, moved)
    output_dir.write_text('a file where the recording was')
    since = time.time()
    error = monitor.wait_for(NAME, 2.0, lambda s: s.level == ERROR, stamped_after=since,
                             processes=[logger])
    assert 'ENOTDIR' in error.message and str(output_dir) in error.message, error

    # A plan now cannot be written: kept, the write error reported, still ERROR.
    client.plan()
    failing = monitor.wait_for(NAME, EVENT_TIMEOUT_S, lambda s: 'ENOTDIR' in s.values[
        Key.LAST_WRITE_ERROR] and s.values[Key.MESSAGES_PENDING] == ONE_PLAN, processes=[logger])
    assert failing.level == ERROR and failing.values[Key.MESSAGES_RECORDED] == ONE_PLAN

    output_dir.unlink()
    os.rename(moved, output_dir)
    since = time.time()
    recovered = monitor.wait_for(
        NAME, EVENT_TIMEOUT_S,
        lambda s: s.level == OK and s.values[Key.MESSAGES_RECORDED] == TWO_PLANS,
        stamped_after=since, processes=[logger])
    assert recovered.values[Key.MESSAGES_PENDING] == '0'
    assert 'ENOTDIR' in recovered.values[Key.LAST_WRITE_ERROR]     # the last error, kept
    assert lf.recorded_count(output_dir) == 2 * lf.PER_PLAN
    assert logger.alive()


@pytest.mark.timeout(90)
def test_a_csv_that_cannot_be_written_is_a_warning(procs, client, monitor, tmp_path):
    output_dir = tmp_path / 'rec'
    output_dir.mkdir()
    (output_dir / 'csv').write_text('a file where the csv folder would go')
    logger = start(procs, client, monitor, output_dir)
    client.plan()
    status = monitor.wait_for(
        NAME, EVENT_TIMEOUT_S, lambda s: s.values[Key.MESSAGES_RECORDED] == ONE_PLAN
        and s.level == WARN, processes=[logger])
    assert 'CSV' in status.message and 'csv' in status.values[Key.LAST_WRITE_ERROR]
