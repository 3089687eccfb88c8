# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""The three Earth models against each other where physics says they must agree."""

import dataclasses

from cruise_planner.physics import plan
from cruise_planner.physics import planner as planner_module
from cruise_planner.physics import RouteRequest
import numpy as np
import pytest


def test_rotating_sphere_with_zero_rate_equals_sphere(zagreb_london, b747, settings):
    request = dataclasses.replace(zagreb_london, earth_models=('sphere',))
    results = []
    for model, rate in (('sphere', 7.2921159e-5), ('rotating_sphere', 0.0)):
        arrays = planner_module.kernel_parameters(request, b747, model, settings,
                                                  earth_rate_radps=rate)
        results.append(planner_module.integrate_model(request, b747, model, settings,
                                                      arrays=arrays))
    (t_s, y_s, _, _), (t_r, y_r, _, _) = results
    assert t_s == pytest.approx(t_r, abs=1e-9)
    assert np.max(np.abs(y_s - y_r)) < 1e-9


def test_flat_and_sphere_agree_on_a_short_route(b747, settings):
    # About 50 km. What still separates them: the flat plan's length D, flown at altitude h,
    # covers D h/(R+h) = 79 m less ground, and its constant course (a rhumb line) leaves the
    # great circle by about D^2 tan(phi) sin(2 psi) / (4 R) = 80 m; together < 200 m, 0.4 % of D.
    # Flight time differs by h/R (the sphere's arc at altitude is longer).
    request = RouteRequest(45.0, 16.0, 45.3, 15.6, 11000.0, 0.85, 280000.0, 'b747',
                           ('flat', 'sphere'), sample_interval_s=10.0, integrator='rk4')
    result = plan(request, b747, settings)
    flat, sphere = result.model('flat').summary, result.model('sphere').summary
    assert 40e3 < flat.great_circle_distance_m < 60e3
    assert result.comparisons[0].arrival_separation_m < 200.0
    assert sphere.flight_time_s / flat.flight_time_s == pytest.approx(1 + 11000 / 6371000,
                                                                      rel=2e-4)
    assert sphere.fuel_burned_kg == pytest.approx(flat.fuel_burned_kg, rel=3e-3)


def test_flat_model_flies_a_rhumb_line_and_drifts(zagreb_london, b747, settings):
    # Flown on the sphere, the flat plan's constant course (304.08 deg) is a rhumb line:
    # for the great-circle length D its latitude gain is D cos(course) / R.
    result = plan(zagreb_london, b747, settings).model('flat')
    import math
    course = math.radians(304.0833)
    expected_lat = 45.814167 + math.degrees(1337.073e3 * math.cos(course) / (6371e3 + 11e3))
    assert result.trajectory.latitude_deg[-1] == pytest.approx(expected_lat, abs=0.01)
    assert result.summary.arrival_miss_m > 100e3
