# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Point-mass equations of motion, one function per Earth model (numba kernels).

All models share the state of ``layout`` (ground speed V, flight-path angle gamma, course
psi from north clockwise, longitude, latitude, altitude h, distance s, mass m, time) and take the
specific aerodynamic-plus-thrust force in the ground-velocity frame: f_t along the velocity,
f_n normal to it in the vertical plane (up), f_l horizontal to the right. Each function
returns the *non-aerodynamic* accelerations (a_t, a_n, a_l) of its model, so that

    dV/dt            = f_t + a_t
    V dgamma/dt      = f_n + a_n
    V cos(gamma) dpsi/dt = f_l + a_l

``flat``: the seed's eq. 3.6 in a local Cartesian frame at the origin with constant
gravity, bank in the gamma and psi equations: a = (-g sin g, -g cos g, 0).

``sphere``: geocentric coordinates over a non-rotating sphere; the curvature terms
V^2/r cos(gamma) (vertical) and V^2/r cos^2(gamma) sin(psi) tan(phi) (the turn of the local
north along a great circle) appear.

``rotating_sphere``: Earth-fixed geocentric coordinates over a sphere rotating at Omega
(Vinh, *Flight Mechanics of High-Performance Aircraft*, 1993, eq. 2.46, rewritten for a
course measured from north): Coriolis 2 Omega V [cos phi sin psi] in the vertical,
2 Omega V [sin phi cos g - cos phi sin g cos psi] to the right. With eq. 3.8's normal
gravity (default) the centripetal Omega^2 r terms are *not* added: normal gravity already
contains them, and adding both would count the centrifugal part twice and leave a spurious
equatorward pull. With pure gravitation GM/r^2 they are added (``centripetal`` = 1), which
is the form checked against an inertial-frame integration in the tests.

Kinematics, shared: dlambda/dt = V cos g sin psi / (r cos phi), dphi/dt = V cos g cos psi / r,
dh/dt = V sin g, ds/dt = V cos g, r = R + h. In Earth-fixed coordinates dlambda/dt has no
"-Omega" term (the seed's eq. 3.7 has one; it would move the aircraft ~585 km west in 30 min).
For the flat model, longitude and latitude are the dead reckoning of its ground velocity on
the sphere: where an aircraft flying the flat plan's course and speed really goes.
"""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics.gravity import gravitation_mps2
from cruise_planner.physics.gravity import normal_gravity_mps2
from numba import njit


@njit(cache=True, error_model='numpy')
def gravity_mps2(y, p):
    """Gravity magnitude (m/s^2) under the model's gravity option."""
    kind = int(p[L.P_GRAVITY_MODEL])
    if kind == L.GRAVITY_CONSTANT:
        return p[L.P_CONSTANT_GRAVITY]
    if kind == L.GRAVITY_GRAVITATION:
        return gravitation_mps2(p[L.P_RADIUS] + y[L.ALTITUDE])
    return normal_gravity_mps2(y[L.LATITUDE], y[L.ALTITUDE])


@njit(cache=True, error_model='numpy')
def flat_accelerations(y, p):
    """Eq. 3.6: gravity only, (a_t, a_n, a_l) in m/s^2."""
    g = gravity_mps2(y, p)
    gamma = y[L.GAMMA]
    return -g * math.sin(gamma), -g * math.cos(gamma), 0.0


@njit(cache=True, error_model='numpy')
def sphere_accelerations(y, p):
    """Non-rotating sphere: gravity and curvature terms, (a_t, a_n, a_l) in m/s^2."""
    g = gravity_mps2(y, p)
    speed, gamma, course = y[L.SPEED], y[L.GAMMA], y[L.COURSE]
    latitude = y[L.LATITUDE]
    radius = p[L.P_RADIUS] + y[L.ALTITUDE]
    cg, sg = math.cos(gamma), math.sin(gamma)
    v2_over_r = speed * speed / radius
    a_t = -g * sg
    a_n = -g * cg + v2_over_r * cg
    a_l = v2_over_r * cg * cg * math.sin(course) * math.tan(latitude)
    return a_t, a_n, a_l


@njit(cache=True, error_model='numpy')
def rotating_sphere_accelerations(y, p):
    """Sphere rotating at Omega, Earth-fixed frame: sphere terms + Coriolis (+ centripetal)."""
    a_t, a_n, a_l = sphere_accelerations(y, p)
    omega = p[L.P_EARTH_RATE]
    speed, gamma, course = y[L.SPEED], y[L.GAMMA], y[L.COURSE]
    latitude = y[L.LATITUDE]
    cg, sg = math.cos(gamma), math.sin(gamma)
    cl, sl = math.cos(latitude), math.sin(latitude)
    cc, sc = math.cos(course), math.sin(course)
    # Coriolis: minus 2 Omega x V, eq. 3.5 with the signs of a z-down velocity frame.
    a_n += 2.0 * omega * speed * cl * sc
    a_l += 2.0 * omega * speed * (sl * cg - cl * sg * cc)
    if p[L.P_CENTRIPETAL] != 0.0:
        radius = p[L.P_RADIUS] + y[L.ALTITUDE]
        w2r = omega * omega * radius
        a_t += w2r * cl * (cl * sg - sl * cg * cc)
        a_n += w2r * cl * (cl * cg + sl * sg * cc)
        a_l += w2r * sl * cl * sc
    return a_t, a_n, a_l


@njit(cache=True, error_model='numpy')
def model_accelerations(y, p):
    """Dispatch to the Earth model selected in p."""
    model = int(p[L.P_MODEL])
    if model == L.MODEL_FLAT:
        return flat_accelerations(y, p)
    if model == L.MODEL_SPHERE:
        return sphere_accelerations(y, p)
    return rotating_sphere_accelerations(y, p)


@njit(cache=True, error_model='numpy')
def state_derivative(y, p, f_t, f_n, f_l, fuel_flow, dydt):
    """Fill dydt for specific forces (f_t, f_n, f_l) in m/s^2 and a fuel flow in kg/s."""
    a_t, a_n, a_l = model_accelerations(y, p)
    speed, gamma, course = y[L.SPEED], y[L.GAMMA], y[L.COURSE]
    latitude = y[L.LATITUDE]
    radius = p[L.P_RADIUS] + y[L.ALTITUDE]
    cg, sg = math.cos(gamma), math.sin(gamma)
    ground_speed = speed * cg
    dydt[L.SPEED] = f_t + a_t
    dydt[L.GAMMA] = (f_n + a_n) / speed
    dydt[L.COURSE] = (f_l + a_l) / ground_speed
    dydt[L.LONGITUDE] = ground_speed * math.sin(course) / (radius * math.cos(latitude))
    dydt[L.LATITUDE] = ground_speed * math.cos(course) / radius
    dydt[L.ALTITUDE] = speed * sg
    dydt[L.DISTANCE] = ground_speed
    dydt[L.MASS] = -fuel_flow
    dydt[L.TIME] = 1.0
    if int(p[L.P_MODEL]) == L.MODEL_FLAT:
        dydt[L.FLAT_EAST] = ground_speed * math.sin(course)
        dydt[L.FLAT_NORTH] = ground_speed * math.cos(course)
    else:
        dydt[L.FLAT_EAST] = 0.0
        dydt[L.FLAT_NORTH] = 0.0
