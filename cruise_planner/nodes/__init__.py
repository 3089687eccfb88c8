# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""ROS 2 nodes of cruise_planner: the planner and the logger, and what they share."""
