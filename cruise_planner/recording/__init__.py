# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Recording the plan topics: one rosbag2 bag per logger run, read back, exported as CSV.

``typestore`` (the message definitions), ``bag_writer`` and ``bag_reader`` (the bag on disk),
``csv_export`` (one CSV per trajectory). Plain Python with rosbags: no ROS node here; the
logger node (``cruise_planner.nodes.logger_node``) wires them to its subscriptions.
"""
