# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Claim a free ROS_DOMAIN_ID for a test module, a benchmark or a demo run, under a file lock.

Domain ids 1-101 are the range Jazzy's documentation recommends (higher ids map to ports in
the ephemeral range here). Tests, benchmarks and demos started at the same time on one machine
must never share a domain, so each id is taken by an exclusive flock on a file in one shared
folder, held for as long as the caller keeps the returned file open. Standard library only.
"""

import fcntl
import os
import pathlib
import tempfile
from typing import IO, Tuple

DOMAIN_IDS = range(1, 102)
LOCK_DIR = pathlib.Path(tempfile.gettempdir()) / 'cruise_planner_ros_domains'


def claim_domain_id(salt: int = 0) -> Tuple[int, IO[str]]:
    """
    Lock a free domain id; return (domain_id, open lock file). Close the file to release it.

    The search starts at a place derived from the process id and ``salt`` (a counter when one
    process claims several), so concurrent claimants rarely try the same id first.
    """
    LOCK_DIR.mkdir(exist_ok=True)
    start = (os.getpid() * 31 + salt * 7 + 13) % len(DOMAIN_IDS)
    for k in range(len(DOMAIN_IDS)):
        domain_id = DOMAIN_IDS[(start + k) % len(DOMAIN_IDS)]
        lock = open(LOCK_DIR / f'{domain_id}.lock', 'w')
        try:
            fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            lock.close()
            continue
        return domain_id, lock
    raise RuntimeError(f'no free ROS_DOMAIN_ID in {DOMAIN_IDS.start}..{DOMAIN_IDS.stop - 1}')
