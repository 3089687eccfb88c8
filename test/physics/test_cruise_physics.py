# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""Whole plans against closed-form physics: Breguet, the Coriolis bank, wind, arrival."""

import dataclasses
import math

from cruise_planner.physics import plan
from cruise_planner.physics import RouteRequest
from cruise_planner.physics.atmosphere import isa
from cruise_planner.physics.earth import EARTH_RADIUS_M
from cruise_planner.physics.earth import EARTH_RATE_RADPS
from cruise_planner.physics.gravity import normal_gravity_mps2
from geographiclib.geodesic import Geodesic
import numpy as np
import pytest


def test_rotating_sphere_arrives_at_london(zagreb_london, b747, settings):
    summary = plan(zagreb_london, b747, settings).model('rotating_sphere').summary
    miss = Geodesic(EARTH_RADIUS_M, 0.0).Inverse(summary.arrival_latitude_deg,
                                                 summary.arrival_longitude_deg,
                                                 51.50972222222222, -0.11805555555555555)['s12']
    assert miss < 1000.0
    assert summary.arrival_miss_m == pytest.approx(miss, abs=1e-3)


def test_fuel_matches_breguet_for_constant_altitude_and_speed(b747, settings):
    # Level flight at constant altitude and airspeed on the flat Earth: L = m g, so
    # CL = a m with a = g / (q S), and D = q S (CD0 + K a^2 m^2). With dm/ds = -c D / V:
    #   atan(a k m1) - atan(a k m2) = c q S a sqrt(K CD0) s / V,   k = sqrt(K / CD0),
    # the Breguet-type range equation for constant altitude and speed (e.g. Anderson,
    # Aircraft Performance and Design, eq. 5.153 with CL varying as m).
    request = RouteRequest(10.0, 20.0, 10.0, 50.0, 11000.0, 0.85, 380000.0, 'b747', ('flat',),
                           sample_interval_s=60.0, integrator='rk4')
    summary = plan(request, b747, settings).model('flat').summary
    air = isa(11000.0)
    speed = 0.85 * air['sound_speed_mps']
    q = 0.5 * air['density_kgpm3'] * speed ** 2
    g = normal_gravity_mps2(math.radians(10.0), 11000.0)
    seed = b747.performance
    cd0, k_ind, c = seed.cd_min, seed.induced_drag_factor, seed.tsfc_kgpns
    a = g / (q * b747.reference_area_m2)
    k = math.sqrt(k_ind / cd0)
    s = summary.ground_distance_m
    burn = c * q * b747.reference_area_m2 * a * math.sqrt(k_ind * cd0) * s / speed
    m2 = math.tan(math.atan(a * k * 380000.0) - burn) / (a * k)
    assert summary.fuel_burned_kg == pytest.approx(380000.0 - m2, rel=1e-6)
    assert summary.flight_time_s == pytest.approx(s / speed, rel=1e-9)


def _expected_bank_rad(trajectory):
    # Holding a great circle on the rotating Earth needs a lateral force that cancels the
    # horizontal Coriolis term 2 Omega V sin(phi); lift balances gravity less the centripetal
    # V^2/r and the vertical Coriolis (Eotvos) term 2 Omega V cos(phi) sin(psi):
    #   tan(mu) = -2 Omega V sin(phi) / (g - V^2/r - 2 Omega V cos(phi) sin(psi)).
    lat = np.radians(trajectory.latitude_deg)
    speed = trajectory.ground_speed_mps
    g = np.array([normal_gravity_mps2(p, h) for p, h in zip(lat, trajectory.altitude_m)])
    vertical = (g - speed ** 2 / (EARTH_RADIUS_M + trajectory.altitude_m)
                - 2 * EARTH_RATE_RADPS * speed * np.cos(lat) * np.sin(trajectory.course_rad))
    return np.arctan(-2 * EARTH_RATE_RADPS * speed * np.sin(lat) / vertical)


def test_coriolis_bank_on_the_great_circle(zagreb_london, b747, settings):
    result = plan(zagreb_london, b747, settings)
    trajectory = result.model('rotating_sphere').trajectory
    assert trajectory.bank_angle_rad == pytest.approx(_expected_bank_rad(trajectory), rel=2e-3)
    # The rough estimate -2 Omega V sin(phi) / g, left bank in the northern hemisphere.
    lat = np.radians(trajectory.latitude_deg)
    rough = -2 * EARTH_RATE_RADPS * trajectory.ground_speed_mps * np.sin(lat) / 9.78
    assert trajectory.bank_angle_rad == pytest.approx(rough, rel=0.02)
    assert np.all(trajectory.bank_angle_rad < 0.0)
    assert np.max(np.abs(result.model('flat').trajectory.bank_angle_rad)) < 1e-9


def test_bank_matches_jsbsim_747_near_zagreb(b747, settings):
    # JSBSim's 747, trimmed at 11000 m, M0.85 on its rotating WGS-84 Earth near Zagreb,
    # holds the great circle with -0.155 deg of bank (shared/notes/physics.md).
    request = RouteRequest(45.81, 15.98, 51.51, -0.12, 11000.0, 0.85, 283175.7, 'b747',
                           ('rotating_sphere',), sample_interval_s=30.0, integrator='rk4')
    bank_deg = math.degrees(plan(request, b747, settings).model('rotating_sphere').trajectory
                            .bank_angle_rad[0])
    assert bank_deg == pytest.approx(-0.155, rel=0.03)


def test_southern_hemisphere_banks_right(b747, settings):
    request = RouteRequest(-33.94, 151.17, -37.67, 144.84, 11000.0, 0.85, 283175.7, 'b747',
                           ('rotating_sphere',), sample_interval_s=30.0, integrator='rk4')
    bank_rad = plan(request, b747, settings).model('rotating_sphere').trajectory.bank_angle_rad
    assert np.all(bank_rad > 0)


MERIDIAN = {'origin_latitude_deg': 10.0, 'origin_longitude_deg': 20.0,
            'destination_latitude_deg': 25.0, 'destination_longitude_deg': 20.0,
            'cruise_altitude_m': 11000.0, 'mach': 0.85, 'mass_kg': 283175.7,
            'aircraft': 'b747', 'earth_models': ('sphere',), 'sample_interval_s': 30.0,
            'integrator': 'rk4'}


def test_tailwind_shortens_the_flight_by_v_over_v_plus_w(b747, settings):
    # Northbound along a meridian the course is constant; a north wind w adds to the
    # airspeed V: t_wind / t_calm = V / (V + w).
    calm = plan(RouteRequest(**MERIDIAN), b747, settings).model('sphere').summary
    windy = plan(RouteRequest(**MERIDIAN, wind_north_mps=40.0), b747,
                 settings).model('sphere').summary
    airspeed = 0.85 * isa(11000.0)['sound_speed_mps']
    assert windy.flight_time_s / calm.flight_time_s == pytest.approx(
        airspeed / (airspeed + 40.0), rel=1e-6)
    assert windy.fuel_burned_kg < calm.fuel_burned_kg
    assert windy.mean_airspeed_mps == pytest.approx(airspeed, rel=1e-6)


def test_crosswind_gives_the_crab_angle(b747, settings):
    # An east wind w on a northbound course: the nose points into it by asin(w / V) and the
    # ground speed is sqrt(V^2 - w^2).
    result = plan(RouteRequest(**MERIDIAN, wind_east_mps=50.0), b747, settings).model('sphere')
    airspeed = 0.85 * isa(11000.0)['sound_speed_mps']
    t = result.trajectory
    crab = np.angle(np.exp(1j * (t.heading_rad - t.course_rad)))
    assert crab == pytest.approx(np.full(len(t), -math.asin(50.0 / airspeed)), abs=1e-6)
    assert t.ground_speed_mps == pytest.approx(
        np.full(len(t), math.sqrt(airspeed ** 2 - 50.0 ** 2)), rel=1e-6)
    assert result.summary.arrival_miss_m < 1.0


def test_wind_keeps_the_rotating_model_on_the_great_circle(zagreb_london, b747, settings):
    request = dataclasses.replace(zagreb_london, wind_east_mps=40.0, wind_north_mps=-10.0)
    result = plan(request, b747, settings).model('rotating_sphere')
    assert result.summary.max_abs_cross_track_m < 5.0
    assert result.summary.arrival_miss_m < 1000.0
    assert result.summary.mean_airspeed_mps == pytest.approx(0.9 * isa(11000.0)[
        'sound_speed_mps'], rel=1e-4)
