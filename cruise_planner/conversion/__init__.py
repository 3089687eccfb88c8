# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Plans in other forms: ROS messages, the JSON of ``plan --json``, plot data (both ways)."""
