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

``rotating_ellipsoid``: Earth-fixed geodetic latitude phi, longitude and ellipsoidal height h
over an ellipsoid (a = P_RADIUS, f = P_FLATTENING; WGS-84 by default) rotating at Omega. The
velocity is resolved in the local north-east-down frame of the ellipsoid normal and obeys the
navigation equation in that frame (Stevens & Lewis, *Aircraft Control and Simulation*, 3rd ed.,
2016, ch. 1: WGS-84 geodesy, M and N, and the equations over a round rotating Earth; Titterton
& Weston, *Strapdown Inertial Navigation Technology*, 2nd ed., 2004, ch. 3: the navigation
equation in the local geographic frame):

    dv/dt|NED = f + g - (2 Omega_ie + omega_en) x v,
    omega_en = (dlambda/dt cos phi, -dphi/dt, -dlambda/dt sin phi),
    Omega_ie = Omega (cos phi, 0, -sin phi),

phi geodetic, with the meridian radius M = a (1 - e^2) / W^3 and the prime-vertical radius
N = a / W, W = sqrt(1 - e^2 sin^2 phi), in the kinematics
dphi/dt = V cos g cos psi / (M + h), dlambda/dt = V cos g sin psi / ((N + h) cos phi).
Resolved along the velocity frame (along, up-normal, right) the transport-rate terms are the
curvature terms V^2 cos g [sin^2 psi / (N+h) + cos^2 psi / (M+h)] (up: Euler's normal
curvature) and V^2 cos g [cos g sin psi tan phi / (N+h) + sin g sin psi cos psi (1/(M+h) -
1/(N+h))] (right); Coriolis has the rotating sphere's form with geodetic latitude. Gravity
is a vector in north and down: WGS-84 normal gravity (Somigliana, along the normal, its
centrifugal part included, so no centripetal term: default) or, for the inertial-frame
cross-check, Newtonian gravitation GM (+ J2) with the centripetal acceleration
Omega^2 (N + h) cos phi (-sin phi, 0, -cos phi) added. With f = 0 every term is the
rotating sphere's with R = a.

Kinematics of the sphere models: dlambda/dt = V cos g sin psi / (r cos phi),
dphi/dt = V cos g cos psi / r, dh/dt = V sin g, ds/dt = V cos g, r = R + h. In Earth-fixed
coordinates dlambda/dt has no "-Omega" term (the seed's eq. 3.7 has one; it would move the
aircraft ~585 km west in 30 min). For the flat model, longitude and latitude are the dead
reckoning of its ground velocity on the sphere: where an aircraft flying the flat plan's
course and speed really goes.
"""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics.gravity import gravitation_meridian_mps2
from cruise_planner.physics.gravity import gravitation_mps2
from cruise_planner.physics.gravity import normal_gravity_mps2
from cruise_planner.physics.gravity import somigliana_gravity_mps2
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
def ellipsoid_radii_m(latitude_rad, p):
    """Return (M, N): meridian and prime-vertical radii of curvature (m) at a geodetic latitude."""
    f = p[L.P_FLATTENING]
    e2 = f * (2.0 - f)
    w2 = 1.0 - e2 * math.sin(latitude_rad) ** 2
    prime_vertical = p[L.P_RADIUS] / math.sqrt(w2)
    return prime_vertical * (1.0 - e2) / w2, prime_vertical


@njit(cache=True, error_model='numpy')
def ellipsoid_gravity_mps2(y, p, prime_vertical_m):
    """Gravity (g_north, g_down) in m/s^2 on the ellipsoid under the model's gravity option."""
    latitude, altitude = y[L.LATITUDE], y[L.ALTITUDE]
    if int(p[L.P_GRAVITY_MODEL]) != L.GRAVITY_GRAVITATION:
        return 0.0, somigliana_gravity_mps2(latitude, altitude)
    g_north, g_down = gravitation_meridian_mps2(latitude, altitude, p[L.P_RADIUS],
                                                p[L.P_FLATTENING], p[L.P_J2])
    if p[L.P_CENTRIPETAL] != 0.0:
        omega = p[L.P_EARTH_RATE]
        axis_distance = (prime_vertical_m + altitude) * math.cos(latitude)
        w2_rho = omega * omega * axis_distance
        g_north -= w2_rho * math.sin(latitude)
        g_down -= w2_rho * math.cos(latitude)
    return g_north, g_down


@njit(cache=True, error_model='numpy')
def rotating_ellipsoid_accelerations(y, p):
    """Rotating ellipsoid, Earth-fixed geodetic frame: gravity, curvature (M, N), Coriolis."""
    speed, gamma, course = y[L.SPEED], y[L.GAMMA], y[L.COURSE]
    latitude = y[L.LATITUDE]
    meridian, prime_vertical = ellipsoid_radii_m(latitude, p)
    g_north, g_down = ellipsoid_gravity_mps2(y, p, prime_vertical)
    cg, sg = math.cos(gamma), math.sin(gamma)
    cl, sl = math.cos(latitude), math.sin(latitude)
    cc, sc = math.cos(course), math.sin(course)
    # Gravity on the along / up-normal / right axes of the ground velocity.
    a_t = g_north * cg * cc - g_down * sg
    a_n = -g_north * sg * cc - g_down * cg
    a_l = -g_north * sc
    # -omega_en x v: the curvature terms, with M and N.
    inverse_m = 1.0 / (meridian + y[L.ALTITUDE])
    inverse_n = 1.0 / (prime_vertical + y[L.ALTITUDE])
    v2_cg = speed * speed * cg
    a_n += v2_cg * (sc * sc * inverse_n + cc * cc * inverse_m)
    a_l += v2_cg * (cg * sc * math.tan(latitude) * inverse_n
                    + sg * sc * cc * (inverse_m - inverse_n))
    # -2 Omega_ie x v: Coriolis with the geodetic latitude.
    omega = p[L.P_EARTH_RATE]
    a_n += 2.0 * omega * speed * cl * sc
    a_l += 2.0 * omega * speed * (sl * cg - cl * sg * cc)
    return a_t, a_n, a_l


@njit(cache=True, error_model='numpy')
def model_accelerations(y, p):
    """Dispatch to the Earth model selected in p."""
    model = int(p[L.P_MODEL])
    if model == L.MODEL_FLAT:
        return flat_accelerations(y, p)
    if model == L.MODEL_SPHERE:
        return sphere_accelerations(y, p)
    if model == L.MODEL_ROTATING_ELLIPSOID:
        return rotating_ellipsoid_accelerations(y, p)
    return rotating_sphere_accelerations(y, p)


@njit(cache=True, error_model='numpy')
def state_derivative(y, p, f_t, f_n, f_l, fuel_flow, dydt, accelerations):
    """
    Fill dydt for specific forces (f_t, f_n, f_l) in m/s^2 and a fuel flow in kg/s.

    ``accelerations`` is :func:`model_accelerations` at y, which the caller (the guidance)
    has computed already: passed, not evaluated twice per right-hand side.
    """
    a_t, a_n, a_l = accelerations
    speed, gamma, course = y[L.SPEED], y[L.GAMMA], y[L.COURSE]
    latitude = y[L.LATITUDE]
    if int(p[L.P_MODEL]) == L.MODEL_ROTATING_ELLIPSOID:
        meridian, prime_vertical = ellipsoid_radii_m(latitude, p)
        radius_north = meridian + y[L.ALTITUDE]
        radius_east = prime_vertical + y[L.ALTITUDE]
    else:
        radius_north = radius_east = p[L.P_RADIUS] + y[L.ALTITUDE]
    cg, sg = math.cos(gamma), math.sin(gamma)
    ground_speed = speed * cg
    dydt[L.SPEED] = f_t + a_t
    dydt[L.GAMMA] = (f_n + a_n) / speed
    dydt[L.COURSE] = (f_l + a_l) / ground_speed
    dydt[L.LONGITUDE] = ground_speed * math.sin(course) / (radius_east * math.cos(latitude))
    dydt[L.LATITUDE] = ground_speed * math.cos(course) / radius_north
    dydt[L.ALTITUDE] = speed * sg
    dydt[L.DISTANCE] = ground_speed
    dydt[L.MASS] = -fuel_flow
    dydt[L.TIME] = 1.0
    dydt[L.LEG] = 0.0          # the integrators advance the leg at its switch event
    dydt[L.PHASE] = 0.0        # and the phase at the top of climb and of descent
    if int(p[L.P_MODEL]) == L.MODEL_FLAT:
        dydt[L.FLAT_EAST] = ground_speed * math.sin(course)
        dydt[L.FLAT_NORTH] = ground_speed * math.cos(course)
    else:
        dydt[L.FLAT_EAST] = 0.0
        dydt[L.FLAT_NORTH] = 0.0
