# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Logger faults: SIGKILL between and during plans, restart.

The module runs on its own ROS_DOMAIN_ID (conftest's ``ros_domain``, localhost discovery).
The planner and the loggers run as separate processes; the bag is read back in a ``python -I``
child with rosbags and the mcap reader and the definitions stored in the bag only. A logger
restarted on the same output_dir continues the bag (new splits, the earlier ones untouched).
"""

import hashlib
from pathlib import Path
import signal
import time

from cruise_planner.nodes.processes import EVENT_TIMEOUT_S
from cruise_planner.testing.modules import import_beside
import pytest

# Plans the planner keeps for late subscribers: history_depth 10 / two models per plan.
HISTORY_PLANS = 5


lf = import_beside(__file__, 'logger_fixtures')

# The fixtures of the logger tests (the test module namespace is where pytest finds them).
procs = lf.procs
client = lf.client


def _start_logger(procs, output_dir, name):
    logger = procs.logger(output_dir, name=name)
    logger.wait_ready_line()
    assert logger.alive(), logger.output()
    return logger


def _plans(client):
    """Group what the test subscriber received by plan: {header stamp: {fingerprint}}."""
    plans = {}
    for topic in lf.TOPICS:
        for msg in client.plain(topic):
            stamp = (msg['header']['stamp']['sec'], msg['header']['stamp']['nanosec'])
            plans.setdefault(stamp, set()).add(lf.fingerprint(topic, msg))
    return plans


def _recorded(bag):
    """Return the fingerprints of the messages of a read-back recording, in order."""
    return [lf.fingerprint(topic, msg) for topic, _, msg in bag['messages']]


def _split_digests(output_dir):
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest()
            for p in Path(output_dir).glob('*.mcap')}


@pytest.mark.timeout(120)
def test_sigkill_between_plans_then_restart(procs, client, tmp_path):
    """SIGKILL between plans: the bag is intact; the restart continues it with the kept plans."""
    output_dir = tmp_path / 'rec'
    procs.planner()
    first = _start_logger(procs, output_dir, 'logger1')
    client.plan()
    client.plan()
    lf.wait_for(lambda: lf.recorded_count(output_dir) >= 2 * lf.PER_PLAN, EVENT_TIMEOUT_S,
                message='two plans on disk')
    first.kill()
    assert first.popen.returncode == -signal.SIGKILL

    plans = _plans(client)
    assert len(plans) == 2
    sent = set().union(*plans.values())
    before = lf.read_bag_isolated(output_dir)
    assert sorted(_recorded(before)) == sorted(sent)      # nothing lost, nothing twice
    assert before['splits'] == before['mcap_files']     # between plans: every split listed
    digests = _split_digests(output_dir)

    # Restart into the same directory: transient local delivers the kept plans again.
    second = _start_logger(procs, output_dir, 'logger2')
    latest = plans[max(plans)]
    lf.wait_for(lambda: lf.recorded_count(output_dir) >= 4 * lf.PER_PLAN, EVENT_TIMEOUT_S,
                message='the restarted logger recording the kept plans')
    client.plan()
    lf.wait_for(lambda: lf.recorded_count(output_dir) >= 5 * lf.PER_PLAN, EVENT_TIMEOUT_S,
                message='the third plan')
    time.sleep(0.3)
    assert second.stop(signal.SIGTERM) == 0, second.output()

    after_digests = _split_digests(output_dir)
    assert {k: after_digests[k] for k in digests} == digests   # earlier splits untouched
    after = lf.read_bag_isolated(output_dir)
    # The same bag, continued: the earlier splits first, then the restarted logger's.
    assert after['splits'][:len(before['splits'])] == before['splits']
    assert len(after['splits']) > len(before['splits'])
    assert after['splits'] == after['mcap_files']
    assert after['metadata']['message_count'] == len(after['messages']) == 5 * lf.PER_PLAN
    recorded = _recorded(after)
    for fingerprint in latest:
        assert recorded.count(fingerprint) == 2, 'latest plan not recorded again on restart'
    assert set(recorded) == set().union(*_plans(client).values())


@pytest.mark.timeout(120)
def test_sigkill_during_plans_loses_at_most_the_plan_being_received(procs, client, tmp_path):
    """SIGKILL right after plans: the bag stays one bag; only the newest plan may be lost."""
    output_dir = tmp_path / 'rec'
    procs.planner()
    client.plan()
    for round_ in range(2):
        on_disk = lf.recorded_count(output_dir)
        kept = lf.PER_PLAN * min(len(_plans(client)), HISTORY_PLANS)
        logger = _start_logger(procs, output_dir, f'logger{round_}')
        # The kept plans on disk also show that the logger is matched (discovery takes 1-3 s).
        lf.wait_for(lambda: lf.recorded_count(output_dir) >= on_disk + kept, EVENT_TIMEOUT_S,
                    message='the kept plans recorded on start')
        for _ in range(3):
            client.plan()
            time.sleep(0.1)        # plans 0.1 s apart: the newer one completes the older
        # Under load the writer may lag behind a plan every 0.1 s (that is a burst, whose bound
        # is weaker: module docstring); the claim here is about plans recorded before the kill.
        lf.wait_for(lambda: lf.recorded_count(output_dir) >= on_disk + kept + lf.PER_PLAN * 3,
                    EVENT_TIMEOUT_S,
                    message='the three plans recorded before the kill')
        client.plan()              # ... and the kill while this plan is being received
        logger.kill()
        bag = lf.read_bag_isolated(output_dir)   # one bag, every listed split readable
        # At most the split renamed in at the kill is not listed yet (the next logger lists it).
        unlisted = set(bag['mcap_files']) - set(bag['splits'])
        assert set(bag['splits']) <= set(bag['mcap_files']) and len(unlisted) <= 1, bag
        recorded = set(_recorded(bag))
        plans = _plans(client)
        newest = max(plans)
        for stamp, messages in plans.items():
            if stamp != newest:
                assert messages <= recorded, (
                    f'plan {sorted(plans).index(stamp) + 1} of {len(plans)} lost by SIGKILL in '
                    f'round {round_}: {len(messages - recorded)} of {len(messages)} messages '
                    f'missing; splits {bag["splits"]}\n{logger.output()}')
        print(f'round {round_}: {len(plans[newest] & recorded)} of {len(plans[newest])} '
              'messages of the plan being received at the kill were on disk')
    # What a kill leaves besides the bag: at most the unfinished split of the last killed
    # logger (the restarted one removed the first one's when it wrote).
    leftovers = [p for p in output_dir.iterdir() if p.name.startswith('.incomplete-')]
    assert len(leftovers) <= 1 and all(len(list(p.iterdir())) <= 1 for p in leftovers)
