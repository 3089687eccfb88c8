# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Reading a recording back (for tests, plots and users), with rosbags only.

A recording is one rosbag2 bag directory (the logger's ``output_dir``: metadata.yaml and its
MCAP splits, :mod:`cruise_planner.recording.bag_writer`); a single ``.mcap`` file is accepted
too. Messages are decoded with the definitions stored in the bag itself (rosbags
``AnyReader``), so neither ROS nor cruise_planner_msgs is needed. Decoded messages are rosbags
dataclasses with the fields of the .msg files (``float64[]`` as numpy arrays).

Example::

    from cruise_planner.recording.bag_reader import latest_plan, read_plan_messages
    for topic, stamp_ns, msg in read_plan_messages('out/bags/2026_12_13-09_30_00_000000'):
        print(topic, stamp_ns, msg.route_id, msg.earth_model)
    plan = latest_plan('out/bags/...')   # {'flat': {'trajectory': msg, 'heading': msg, ...}}
"""

import os
from pathlib import Path
from typing import Any, Iterable, Optional, Tuple, Union

from cruise_planner import interface
from rosbags.highlevel import AnyReader

#: Message type -> short topic name (trajectory, heading, summary) of the recorded topics.
KIND_OF_TYPE = {msgtype: short for short, msgtype in interface.RECORDABLE_TOPICS.items()}


def bag_path(path: Union[str, 'os.PathLike[str]']) -> Path:
    """Return path if it is a bag directory (has metadata.yaml) or an .mcap file; else raise."""
    path = Path(path)
    if (path / 'metadata.yaml').is_file() or (path.is_file() and path.suffix == '.mcap'):
        return path
    if not path.exists():
        raise FileNotFoundError(f'{path}: no such file or directory')
    raise FileNotFoundError(f'{path}: not a rosbag2 bag (no metadata.yaml) nor an .mcap file')


def read_recorded(path: Union[str, 'os.PathLike[str]'],
                  topics: Optional[Iterable[str]] = None) -> list:
    """
    Read every message of a bag: a list of (topic, message type, timestamp_ns, message).

    Sorted by the bag timestamp (the logger's receive time, ns since the epoch). ``topics``
    (an iterable of topic names) keeps only those topics.
    """
    wanted = None if topics is None else set(topics)
    with AnyReader([bag_path(path)]) as reader:
        connections = [c for c in reader.connections if wanted is None or c.topic in wanted]
        if not connections:
            return []
        return [(connection.topic, connection.msgtype, timestamp_ns,
                 reader.deserialize(raw, connection.msgtype))
                for connection, timestamp_ns, raw in reader.messages(connections=connections)]


def read_plan_messages(path: Union[str, 'os.PathLike[str]'],
                       topics: Optional[Iterable[str]] = None) -> list:
    """Read every message of a bag: a list of (topic, timestamp_ns, decoded message)."""
    return [(topic, timestamp_ns, message)
            for topic, _, timestamp_ns, message in read_recorded(path, topics)]


def latest_plan(path: Union[str, Path]) -> dict:
    """
    Return the newest recorded plan: ``{earth_model: {'trajectory': msg, 'heading': msg, ...}}``.

    The newest plan is the messages with the latest header stamp; a topic that was not
    recorded is missing from the inner dictionaries.
    """
    messages = [(KIND_OF_TYPE[msgtype], msg) for _, msgtype, _, msg in read_recorded(path)
                if msgtype in KIND_OF_TYPE]
    if not messages:
        return {}

    def stamp(msg: Any) -> Tuple[int, int]:
        return (msg.header.stamp.sec, msg.header.stamp.nanosec)
    newest = max(stamp(msg) for _, msg in messages)
    plan: dict = {}
    for kind, msg in messages:
        if stamp(msg) == newest:
            plan.setdefault(msg.earth_model, {})[kind] = msg
    return plan
