# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
QoS profiles of the plan topics, chosen on purpose and shared by publisher and subscriber.

Plans are published once per request and must reach subscribers that start later (a logger,
a display): reliable, transient local (the publisher keeps the last ``depth`` messages for
late joiners), keep-last history. Subscribers use the same profile, which matches.
"""

from rclpy.qos import DurabilityPolicy
from rclpy.qos import HistoryPolicy
from rclpy.qos import QoSProfile
from rclpy.qos import ReliabilityPolicy

DEFAULT_HISTORY_DEPTH = 10


def plan_topic_qos(depth=DEFAULT_HISTORY_DEPTH):
    """Reliable, transient-local, keep-last(depth) profile for the plan topics."""
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=int(depth),
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)
