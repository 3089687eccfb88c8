# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The vertical plan: the cruise levels, step climbs and speeds of least cost, chosen globally.

``request`` (the request's fields), ``stage`` (a stage's Mach and cost, a step climb's cost:
kernels), ``graph`` (the dynamic programming over station, lateral node and level),
``search`` (its entry point), ``plan`` (the chosen plan flown, and the request's own levels
beside it: the ``VerticalPlan``). See docs/vertical-plan.md.
"""
