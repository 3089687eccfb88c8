# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Weather files: reading, caching and writing (the edge; physics gets a WeatherField)."""
