# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
A process-wide stop flag set by SIGINT and SIGTERM, installable before any heavy import.

The console entry points (``cruise_planner.nodes.entry``) install these handlers first of
all, so a signal during the seconds of start-up is not lost (docs/design-notes.md, "Nodes");
``spin.run_node`` reads the same flag. Only the standard library here.
"""

import signal
import threading

STOP_REQUESTED = threading.Event()
_SIGNALS = (signal.SIGINT, signal.SIGTERM)
_previous: dict = {}


def _request_stop(signum, frame):
    STOP_REQUESTED.set()


def install() -> threading.Event:
    """Route SIGINT and SIGTERM to STOP_REQUESTED (idempotent); return the event."""
    for sig in _SIGNALS:
        current = signal.getsignal(sig)
        if current is not _request_stop:
            _previous[sig] = current
            signal.signal(sig, _request_stop)
    return STOP_REQUESTED


def restore() -> None:
    """Put back the handlers that were there before install()."""
    for sig, handler in list(_previous.items()):
        signal.signal(sig, handler)
        del _previous[sig]
