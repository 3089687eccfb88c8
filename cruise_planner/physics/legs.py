# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The route's legs: read the active leg's row and its path geometry in each model (numba kernels).

Path geometry, in each model's own geometry:
- ``flat``: the great circle is projected into the origin's local frame with the azimuthal
  equidistant projection centred at the origin. In it the great circle through the origin is
  the straight line at the initial course and distances from the origin are true, so the
  flat model flies that straight line for the great-circle length. Flown on the real Earth
  (dead reckoning in ``dynamics``) that constant course is a rhumb line: the flat model's drift.
- ``sphere`` / ``rotating_sphere``: cross-track and along-track on the sphere from the
  great-circle plane's normal n: cross-track = -R asin(u.n), along = R atan2(u.t, u.o) for the
  position unit vector u; the path course is that of n x u.
- ``rotating_ellipsoid``: the WGS-84 geodesic, from a table of geographiclib's GeodesicLine
  (``geodesic_path``).

A route is a table of legs (``layout.LEG_*``), each on its own path of the kind above (the
flat model's legs are straight lines between the points projected into the origin's plane);
``y[LEG]`` is the active leg, advanced by the integrators where the next leg's fly-by turn
begins (``route_events``). The turn is an arc tangent to both legs (:func:`path_geometry`),
which the guidance's hold laws follow with the arc's turn rate as feed-forward. Each leg also
commands its own level and Mach (:func:`leg_references`: a step climb or descent, a speed
change).
"""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics.geodesic_path import geodesic_leg_track
from cruise_planner.physics.geodesic_path import geodesic_track
from numba import njit


@njit(cache=True, error_model='numpy', inline='always')
def leg_base(y, p):
    """Return the index of the active leg's row in ``tables[PLAN]``; -1: the row at P_LEG."""
    if p[L.P_LEG_COUNT] == 0.0:
        return -1
    return int(p[L.P_LEG_TABLE_OFFSET]) + int(math.floor(y[L.LEG])) * L.LEG_ROW


@njit(cache=True, error_model='numpy')
def leg_row(y, p, tables):
    """
    Return (data, base): the array and index of the active leg's row (layout.LEG_*).

    A plan's legs are rows of the leg table in ``tables[PLAN]`` (y[LEG] selects one); a hand-made
    ``p`` without a leg table (P_LEG_COUNT = 0) has its one leg at P_LEG.
    """
    if p[L.P_LEG_COUNT] == 0.0:
        return p, L.P_LEG
    return tables[L.PLAN], int(p[L.P_LEG_TABLE_OFFSET]) + int(math.floor(y[L.LEG])) * L.LEG_ROW


@njit(cache=True, error_model='numpy', inline='always')
def leg_value(y, p, tables, column):
    """Return one column (layout.LEG_*) of the active leg's row."""
    base = leg_base(y, p)
    return p[L.P_LEG + column] if base < 0 else tables[L.PLAN][base + column]


@njit(cache=True, error_model='numpy', inline='always')
def on_arc(y):
    """Whether the aircraft flies the fly-by arc at the start of its leg (y[LEG] phase)."""
    return y[L.LEG] - math.floor(y[L.LEG]) > 0.25 * L.ARC_PHASE


@njit(cache=True, error_model='numpy', inline='always')
def leg_references(y, p, tables):
    """Return the commanded (altitude_m, mach) of the active leg."""
    base = leg_base(y, p)
    if base < 0:
        return p[L.P_ALTITUDE], p[L.P_MACH]
    plan_table = tables[L.PLAN]
    return plan_table[base + L.LEG_ALTITUDE], plan_table[base + L.LEG_MACH]


@njit(cache=True, error_model='numpy')
def line_geometry(y, p, tables, data, base):
    """
    Return (cross_track_m, along_track_m, path_course_rad, path_course_rate_radps) of a leg.

    The leg row at data[base:] itself, in the model's geometry (without its fly-by arc).
    """
    model = int(p[L.P_MODEL])
    if model == L.MODEL_ROTATING_ELLIPSOID:
        if p[L.P_LEG_COUNT] == 0.0:
            return geodesic_track(y, p, tables[L.PLAN])
        return geodesic_leg_track(y, p, tables[L.PLAN], int(data[base + L.LEG_GEODESIC_OFFSET]),
                                  int(data[base + L.LEG_GEODESIC_SEGMENTS]),
                                  data[base + L.LEG_GEODESIC_SPACING], data[base + L.LEG_START_M])
    if model == L.MODEL_FLAT:
        course0 = data[base + L.LEG_COURSE]
        east = y[L.FLAT_EAST] - data[base + L.LEG_FLAT_EAST]
        north = y[L.FLAT_NORTH] - data[base + L.LEG_FLAT_NORTH]
        along = east * math.sin(course0) + north * math.cos(course0)
        cross = east * math.cos(course0) - north * math.sin(course0)
        return cross, along, course0, 0.0
    lon, lat = y[L.LONGITUDE], y[L.LATITUDE]
    cl, sl = math.cos(lat), math.sin(lat)
    co, so = math.cos(lon), math.sin(lon)
    ux, uy, uz = cl * co, cl * so, sl
    normal, origin, tangent = base + L.LEG_NORMAL, base + L.LEG_ORIGIN, base + L.LEG_TANGENT
    nx, ny, nz = data[normal], data[normal + 1], data[normal + 2]
    radius = p[L.P_RADIUS]
    s_n = ux * nx + uy * ny + uz * nz
    s_n = min(1.0, max(-1.0, s_n))
    cross = -radius * math.asin(s_n)
    along = radius * math.atan2(
        ux * data[tangent] + uy * data[tangent + 1] + uz * data[tangent + 2],
        ux * data[origin] + uy * data[origin + 1] + uz * data[origin + 2])
    # Direction of travel parallel to the great circle: n x u, expressed east / north.
    dx, dy, dz = ny * uz - nz * uy, nz * ux - nx * uz, nx * uy - ny * ux
    d_east = -so * dx + co * dy
    d_north = -sl * co * dx - sl * so * dy + cl * dz
    path_course = math.atan2(d_east, d_north)
    speed, gamma, course = y[L.SPEED], y[L.GAMMA], y[L.COURSE]
    rate = (speed * math.cos(gamma) * math.sin(course) * math.tan(lat)
            / (radius + y[L.ALTITUDE]))
    return cross, along, path_course, rate


@njit(cache=True, error_model='numpy')
def path_geometry(y, p, tables):
    """
    Return (cross_track_m, along_track_m, path_course_rad, path_course_rate_radps).

    Cross-track is positive right of the path; the course rate is the feed-forward turn rate
    of the path itself (zero for the flat model's straight line). Along-track is the active
    leg's, from its start. While the aircraft flies the fly-by turn at the leg's start (the arc
    phase of y[LEG], set at the leg switch and cleared at the arc's end, so that every stage of
    an integration step sees the same path) the path is the turn's arc: a circle of the turn
    radius whose centre lies the turn's anticipation distance along the leg and the radius to
    the side of the turn, in the leg's own (along, cross) coordinates (on the sphere and the
    ellipsoid these are distances along and normal to the leg: over an arc of tens of km their
    metric differs from the plane's by parts in 1e6, so the circle is tangent to both legs to a
    fraction of a metre).
    """
    base = leg_base(y, p)
    if base < 0:
        return _path(y, p, tables, p, L.P_LEG)
    return _path(y, p, tables, tables[L.PLAN], base)


@njit(cache=True, error_model='numpy')
def _path(y, p, tables, data, base):
    # path_geometry of the leg row at data[base:].
    cross, along, path_course, rate = line_geometry(y, p, tables, data, base)
    direction = data[base + L.LEG_TURN_DIRECTION]
    if direction == 0.0 or not on_arc(y):
        return cross, along, path_course, rate
    anticipation = data[base + L.LEG_TURN_ANTICIPATION]
    radius = data[base + L.LEG_TURN_RADIUS]
    offset_along = along - anticipation
    offset_cross = cross - direction * radius
    distance = math.sqrt(offset_along * offset_along + offset_cross * offset_cross)
    # Course offset from the leg of the direction of travel round the centre.
    turned = math.atan2(offset_cross, offset_along) + direction * 0.5 * math.pi
    ground = y[L.SPEED] * math.cos(y[L.GAMMA])
    if int(p[L.P_MODEL]) != L.MODEL_FLAT:
        ground *= p[L.P_RADIUS] / (p[L.P_RADIUS] + y[L.ALTITUDE])
    return (direction * (radius - distance), along, path_course + turned,
            rate + direction * ground / max(distance, 1.0))


@njit(cache=True, error_model='numpy', inline='always')
def route_to_go_m(y, p, tables, along_m):
    """Route length left along the legs (m) at the active leg's along-track ``along_m``."""
    base = leg_base(y, p)
    if base < 0:
        return p[L.P_ROUTE_LENGTH] - along_m
    plan_table = tables[L.PLAN]
    return plan_table[base + L.LEG_LENGTH] - along_m + plan_table[base + L.LEG_REMAINING_M]
