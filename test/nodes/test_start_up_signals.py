# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
A SIGINT or SIGTERM during a node's start-up (imports, kernel loading) is never lost.

The process is started the way a non-interactive shell starts a background job: with SIGINT
ignored, which an exec'd Python keeps until it installs its own handlers. Before the console
entry points installed the stop handlers first of all, such a node ran on after the signal.
"""

import os
import signal
import subprocess
import time

import pytest

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NODES = {'planner_node': ['--params-file', os.path.join(REPO, 'config', 'planner.yaml')],
         'logger_node': ['-p', 'write_csv:=false']}


def _ignore_sigint():
    signal.signal(signal.SIGINT, signal.SIG_IGN)


@pytest.mark.timeout(120)
@pytest.mark.parametrize('executable', sorted(NODES))
@pytest.mark.parametrize('signum, delay_s', [(signal.SIGINT, 0.3), (signal.SIGINT, 1.0),
                                             (signal.SIGTERM, 0.3)])
def test_signal_during_start_up_stops_the_node(ros_domain, tmp_path, executable, signum,
                                               delay_s):
    arguments = ['--ros-args', *NODES[executable]]
    if executable == 'logger_node':
        arguments += ['-p', f'output_dir:={tmp_path / "bag"}']
    process = subprocess.Popen([executable, *arguments], cwd=tmp_path,
                               stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                               preexec_fn=_ignore_sigint)
    try:
        time.sleep(delay_s)
        process.send_signal(signum)
        code = process.wait(timeout=60)
    finally:
        if process.poll() is None:
            process.kill()
            process.wait()
    assert code == 0, process.stderr.read().decode()[-2000:]
