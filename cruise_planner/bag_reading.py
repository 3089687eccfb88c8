# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Reading what the logger node recorded (for tests, plots and users), with rosbags only.

A recording directory (the logger's ``output_dir``) holds one complete rosbag2 bag per message
group (``part_000001/``, ``part_000002/`` ...); a single rosbag2 bag directory is accepted too.
Messages are decoded with the message definitions stored in the bags themselves (rosbags
``AnyReader``), so neither ROS nor cruise_planner_msgs is needed to read them. Decoded messages
are rosbags dataclasses with the fields of the .msg files (``float64[]`` as numpy arrays).

Example::

    from cruise_planner.bag_reading import latest_plan, read_plan_messages
    for topic, stamp_ns, msg in read_plan_messages('out/bags/2026_12_13-09_30_00_000000'):
        print(topic, stamp_ns, msg.route_id, msg.earth_model)
    plan = latest_plan('out/bags/...')   # {'flat': {'trajectory': msg, 'heading': msg, ...}}
"""

from pathlib import Path

from cruise_planner import interface
from rosbags.highlevel import AnyReader

TOPIC_KINDS = {interface.planner_endpoint(short): short for short in interface.RECORDABLE_TOPICS}


def list_bags(path):
    """
    Return the bag directories of a recording, in order.

    ``path`` is either a bag directory itself (has a metadata.yaml) or a directory of bags;
    hidden entries (an unfinished ``.incomplete-<pid>/`` part) are skipped.
    """
    path = Path(path)
    if (path / 'metadata.yaml').is_file():
        return [path]
    if not path.is_dir():
        raise FileNotFoundError(f'no recording at {path}')
    return sorted(entry for entry in path.iterdir()
                  if not entry.name.startswith('.') and (entry / 'metadata.yaml').is_file())


def read_plan_messages(path, topics=None):
    """
    Read every message of a recording: a list of (topic, timestamp_ns, decoded message).

    Sorted by the bag timestamp (the logger's receive time, ns since the epoch). ``topics``
    (an iterable of topic names) keeps only those topics. Decoding uses only the definitions
    stored in the bags.
    """
    bags = list_bags(path)
    if not bags:
        return []
    wanted = None if topics is None else set(topics)
    result = []
    with AnyReader(bags) as reader:
        connections = [c for c in reader.connections if wanted is None or c.topic in wanted]
        if not connections:
            return []
        for connection, timestamp_ns, raw in reader.messages(connections=connections):
            result.append((connection.topic, timestamp_ns,
                           reader.deserialize(raw, connection.msgtype)))
    return result


def latest_plan(path):
    """
    Return the newest recorded plan: ``{earth_model: {'trajectory': msg, 'heading': msg, ...}}``.

    The newest plan is the messages with the latest header stamp; a topic that was not
    recorded is missing from the inner dictionaries.
    """
    messages = read_plan_messages(path, TOPIC_KINDS)
    if not messages:
        return {}

    def stamp(msg):
        return (msg.header.stamp.sec, msg.header.stamp.nanosec)
    newest = max(stamp(msg) for _, _, msg in messages)
    plan = {}
    for topic, _, msg in messages:
        if stamp(msg) == newest:
            plan.setdefault(msg.earth_model, {})[TOPIC_KINDS[topic]] = msg
    return plan
