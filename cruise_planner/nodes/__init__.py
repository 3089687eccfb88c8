# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
ROS 2 nodes of cruise_planner: the planner and the logger, and what they share.

Also how they are run and called from outside (the demo, the tests, the benchmarks): node
processes (``processes``, ``environment``, ``domains``) and the PlanRoute client
(``planner_client``). Importing this package loads no ROS library.
"""
