# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
QoS profiles of the plan topics and the planning services, chosen on purpose, shared.

Plans are published once per request and must reach subscribers that start later (a logger,
a display): reliable, transient local (the publisher keeps the last ``depth`` messages for
late joiners), keep-last history. Subscribers use the same profile, which matches.
"""

from rclpy.qos import DurabilityPolicy
from rclpy.qos import HistoryPolicy
from rclpy.qos import QoSProfile
from rclpy.qos import ReliabilityPolicy

DEFAULT_HISTORY_DEPTH = 10
#: Requests (server side) or responses (client side) a service endpoint holds before taking.
#: The ROS default (keep-last 10) silently drops the oldest when more than 10 clients call at
#: once: seen here with 16 clients, about 1 request in 60 never answered; and since every
#: response reaches every client's reader, a client's own response was dropped likewise.
SERVICE_QUEUE_DEPTH = 1000


def plan_topic_qos(depth=DEFAULT_HISTORY_DEPTH):
    """Reliable, transient-local, keep-last(depth) profile for the plan topics."""
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=int(depth),
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)


def service_qos(depth=SERVICE_QUEUE_DEPTH):
    """Reliable, volatile, keep-last(depth) profile for the planning service and its clients."""
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=int(depth),
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)
