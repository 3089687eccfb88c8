# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""cruise_planner: a ROS 2 Jazzy flight-planning service for airliner cruise flights."""

__version__ = '0.1.0'
