# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The ellipsoid's path: cross-track, along-track and course of the geodesic (numba kernel).

The reference is geographiclib's GeodesicLine (Karney, "Algorithms for geodesics", J. Geodesy
87, 2013). :func:`geodesic_table` samples it once per plan at nodes at most
``NODE_SPACING_M`` apart (position and azimuth); :func:`geodesic_track` then works with that
table only, fast enough for every right-hand side evaluation.

Representation: each position is its n-vector n (the unit ellipsoid normal, Gade, "A
non-singular horizontal position representation", J. Navigation 63, 2010). Between two nodes
the geodesic's n-image is a curve on the unit sphere close to the great-circle chord through
the two nodes' n-vectors; its lateral offset from the chord, as a function of the fraction u
of the chord, is the cubic Hermite curve that matches the geodesic's direction at both nodes
(the n-image of the azimuth alpha is S t = (cos alpha / M, sin alpha / N) north/east, S the
ellipsoid's shape operator), and the along-track distance is the cubic Hermite of u with the
node distances and ds/du at both nodes. For a point with n-vector n at lateral n-angle zeta
from that curve (left positive):

- cross-track c = -zeta sqrt(N^2 cos^2 alpha + M^2 sin^2 alpha), positive right: to first
  order in zeta, a displacement c perpendicular to the geodesic moves n by c K / |S t|
  across the n-image, K = 1/(M N) the Gaussian curvature;
- the foot point's chord fraction is the point's, corrected by the slope of the n-image and
  by the part of the perpendicular displacement that S turns along the n-image
  (c sin alpha cos alpha (1/N^2 - 1/M^2) / |S t|);
- the path course at height h is the course whose n-rate follows the n-image direction d:
  atan2((N + h) d_east, (M + h) d_north) (the foot point of an aircraft at course psi moves at
  an azimuth slightly different from psi, since M and N scale differently with h);
- the feed-forward course rate is the geodesic's d alpha/ds = sin alpha tan phi / N times the
  speed of the foot point.

Measured against geographiclib (test/physics/test_geodesic_path.py): with 200 km nodes,
points on the geodesic have cross-track below 1 mm and along-track within 1 mm; 20 km off it,
the cross-track is within 0.5 m (the first-order conversion; 300 km off, within 0.03 %).
With f = 0 every formula is the great-circle one of the sphere models.
"""

import math

from cruise_planner.physics import layout as L
from cruise_planner.physics.dynamics import ellipsoid_radii_m
from geographiclib.geodesic import Geodesic
from numba import njit
import numpy as np

#: Largest distance between two nodes of the geodesic table, m.
NODE_SPACING_M = 200000.0

_NODE_MASK = Geodesic.LATITUDE | Geodesic.LONGITUDE | Geodesic.AZIMUTH


def geodesic_table(lat1_deg: float, lon1_deg: float, lat2_deg: float, lon2_deg: float,
                   semi_major_m: float, flattening: float, max_spacing_m: float = NODE_SPACING_M
                   ) -> tuple[np.ndarray, float, float, float]:
    """
    Sample the geodesic 1 -> 2 of the ellipsoid (a, f) into the kernel's table.

    Returns (table, segment_length_m, length_m, initial_azimuth_rad): ``table`` the flat
    float64 array of one ``layout.GEODESIC_ROW`` row per segment (``layout.GEODESIC_*``),
    all segments ``segment_length_m`` long, ``length_m`` the geodesic's length.
    """
    geodesic = Geodesic(semi_major_m, flattening)
    line = geodesic.InverseLine(lat1_deg, lon1_deg, lat2_deg, lon2_deg,
                                _NODE_MASK | Geodesic.DISTANCE_IN)
    length_m = line.s13
    count = max(1, math.ceil(length_m / max_spacing_m))
    spacing_m = length_m / count
    nodes_deg = np.array([[point['lat2'], point['lon2'], point['azi2']]
                          for point in (line.Position(k * spacing_m, _NODE_MASK)
                                        for k in range(count + 1))])
    table = _segment_rows(np.radians(nodes_deg), spacing_m, semi_major_m, flattening)
    return table.ravel(), spacing_m, length_m, math.radians(nodes_deg[0, 2])


@njit(cache=True, error_model='numpy')
def _segment_rows(nodes_rad, spacing_m, semi_major_m, flattening):
    # nodes_rad: (count + 1, 3) latitude, longitude, azimuth of the nodes.
    count = nodes_rad.shape[0] - 1
    e2 = flattening * (2.0 - flattening)
    n = np.empty((count + 1, 3))
    image = np.empty((count + 1, 3))
    image_per_m = np.empty(count + 1)
    for k in range(count + 1):
        lat, lon, azimuth = nodes_rad[k, 0], nodes_rad[k, 1], nodes_rad[k, 2]
        cl, sl, co, so = math.cos(lat), math.sin(lat), math.cos(lon), math.sin(lon)
        n[k, 0], n[k, 1], n[k, 2] = cl * co, cl * so, sl
        w2 = 1.0 - e2 * sl * sl
        prime_vertical = semi_major_m / math.sqrt(w2)
        meridian = prime_vertical * (1.0 - e2) / w2
        # Direction of the geodesic's n-image (S t, per metre of along-track), north + east.
        rate_north, rate_east = math.cos(azimuth) / meridian, math.sin(azimuth) / prime_vertical
        image[k, 0] = -rate_north * sl * co - rate_east * so
        image[k, 1] = -rate_north * sl * so + rate_east * co
        image[k, 2] = rate_north * cl
        image_per_m[k] = math.sqrt(rate_north * rate_north + rate_east * rate_east)
    table = np.empty((count, L.GEODESIC_ROW))
    for k in range(count):
        a, b = n[k], n[k + 1]
        normal = np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                           a[0] * b[1] - a[1] * b[0]])
        norm = math.sqrt(normal[0] ** 2 + normal[1] ** 2 + normal[2] ** 2)
        angle = math.atan2(norm, a[0] * b[0] + a[1] * b[1] + a[2] * b[2])
        normal /= norm
        start = np.array([normal[1] * a[2] - normal[2] * a[1], normal[2] * a[0] - normal[0] * a[2],
                          normal[0] * a[1] - normal[1] * a[0]])
        end = np.array([normal[1] * b[2] - normal[2] * b[1], normal[2] * b[0] - normal[0] * b[2],
                        normal[0] * b[1] - normal[1] * b[0]])
        row = table[k]
        row[L.GEODESIC_NODE:L.GEODESIC_NODE + 3] = a
        row[L.GEODESIC_CHORD_NORMAL:L.GEODESIC_CHORD_NORMAL + 3] = normal
        row[L.GEODESIC_CHORD_START:L.GEODESIC_CHORD_START + 3] = start
        row[L.GEODESIC_CHORD_ANGLE] = angle
        row[L.GEODESIC_SLOPE_START] = np.dot(image[k], normal) / np.dot(image[k], start)
        row[L.GEODESIC_SLOPE_END] = np.dot(image[k + 1], normal) / np.dot(image[k + 1], end)
        row[L.GEODESIC_START_M] = k * spacing_m
        row[L.GEODESIC_LENGTH_M] = spacing_m
        row[L.GEODESIC_TANGENT_START] = angle / image_per_m[k]
        row[L.GEODESIC_TANGENT_END] = angle / image_per_m[k + 1]
    return table


def course_at_height_rad(azimuth_rad: float, latitude_rad: float, height_m: float,
                         semi_major_m: float, flattening: float) -> float:
    """
    Return the course (rad) at height h whose foot point moves at the azimuth given.

    tan(course) = tan(azimuth) (N + h) M / ((M + h) N): north and east speeds of the foot
    point are M/(M + h) and N/(N + h) times the aircraft's.
    """
    e2 = flattening * (2.0 - flattening)
    w2 = 1.0 - e2 * math.sin(latitude_rad) ** 2
    prime_vertical = semi_major_m / math.sqrt(w2)
    meridian = prime_vertical * (1.0 - e2) / w2
    return math.atan2(math.sin(azimuth_rad) * (prime_vertical + height_m) / prime_vertical,
                      math.cos(azimuth_rad) * (meridian + height_m) / meridian) % (2 * math.pi)


@njit(cache=True, error_model='numpy')
def geodesic_track(y, p, tables):
    """
    Return (cross_track_m, along_track_m, path_course_rad, path_course_rate_radps).

    The geodesic of ``geodesic_table`` (its offset and size in p); cross-track positive right
    of the direction of travel, along-track from the origin, both on the ellipsoid's surface
    (the foot of the normal through the aircraft).
    """
    return geodesic_leg_track(y, p, tables, int(p[L.P_GEODESIC_OFFSET]),
                              int(p[L.P_GEODESIC_SEGMENTS]), p[L.P_GEODESIC_SPACING], 0.0)


@njit(cache=True, error_model='numpy')
def geodesic_leg_track(y, p, tables, base, count, spacing_m, start_m):
    """
    Return what :func:`geodesic_track` does for the geodesic table at ``base`` in ``tables``.

    ``count`` segments of ``spacing_m``; ``start_m`` is the route length before this geodesic
    (a leg of a route), so that the distance flown less it guesses the segment.
    """
    lat, lon = y[L.LATITUDE], y[L.LONGITUDE]
    cl, sl = math.cos(lat), math.sin(lat)
    co, so = math.cos(lon), math.sin(lon)
    nx, ny, nz = cl * co, cl * so, sl
    # The segment: first guess from the distance flown, then step to the one that holds n.
    segment = min(count - 1, max(0, int((y[L.DISTANCE] - start_m) / spacing_m)))
    row, u = base, 0.0
    for _ in range(count):
        row = base + segment * L.GEODESIC_ROW
        node = row + L.GEODESIC_NODE
        chord = row + L.GEODESIC_CHORD_START
        u = math.atan2(nx * tables[chord] + ny * tables[chord + 1] + nz * tables[chord + 2],
                       nx * tables[node] + ny * tables[node + 1] + nz * tables[node + 2]
                       ) / tables[row + L.GEODESIC_CHORD_ANGLE]
        if u < 0.0 and segment > 0:
            segment -= 1
        elif u > 1.0 and segment < count - 1:
            segment += 1
        else:
            break
    cx = tables[row + L.GEODESIC_CHORD_NORMAL]
    cy = tables[row + L.GEODESIC_CHORD_NORMAL + 1]
    cz = tables[row + L.GEODESIC_CHORD_NORMAL + 2]
    angle = tables[row + L.GEODESIC_CHORD_ANGLE]
    m0, m1 = tables[row + L.GEODESIC_SLOPE_START], tables[row + L.GEODESIC_SLOPE_END]
    n_c = min(1.0, max(-1.0, nx * cx + ny * cy + nz * cz))
    # Lateral n-angle from the Hermite curve of the geodesic's n-image (left positive).
    u1 = 1.0 - u
    zeta = math.asin(n_c) - angle * u * u1 * (m0 * u1 - m1 * u)
    slope = m0 * (3.0 * u * u - 4.0 * u + 1.0) + m1 * (3.0 * u * u - 2.0 * u)
    # Direction d of the n-image at the point: chord direction + slope x chord normal, both
    # in the tangent plane at n; then north / east.
    dx = cy * nz - cz * ny + slope * (cx - n_c * nx)
    dy = cz * nx - cx * nz + slope * (cy - n_c * ny)
    dz = cx * ny - cy * nx + slope * (cz - n_c * nz)
    d_east = -so * dx + co * dy
    d_north = -sl * co * dx - sl * so * dy + cl * dz
    meridian, prime_vertical = ellipsoid_radii_m(lat, p)
    # Surface azimuth alpha of the geodesic: t ~ S^-1 d = (M d_north, N d_east).
    t_north, t_east = meridian * d_north, prime_vertical * d_east
    t_norm = math.sqrt(t_north * t_north + t_east * t_east)
    ca, sa = t_north / t_norm, t_east / t_norm
    cross = -zeta * math.sqrt(prime_vertical * prime_vertical * ca * ca
                              + meridian * meridian * sa * sa)
    # Foot point: the slope of the n-image and the along part of S applied to the offset.
    image_per_m = math.sqrt((ca / meridian) ** 2 + (sa / prime_vertical) ** 2)
    turn = cross * sa * ca * (1.0 / (prime_vertical * prime_vertical)
                              - 1.0 / (meridian * meridian)) / image_per_m
    uf = u + (zeta * slope - turn) / angle
    uf2 = uf * uf
    along = (tables[row + L.GEODESIC_START_M]
             + tables[row + L.GEODESIC_LENGTH_M] * uf2 * (3.0 - 2.0 * uf)
             + tables[row + L.GEODESIC_TANGENT_START] * uf * (1.0 - uf) ** 2
             - tables[row + L.GEODESIC_TANGENT_END] * uf2 * (1.0 - uf))
    height = y[L.ALTITUDE]
    path_course = math.atan2((prime_vertical + height) * d_east, (meridian + height) * d_north)
    # d alpha / ds = sin(alpha) tan(phi) / N (Clairaut), times the foot point's speed.
    speed, gamma, course = y[L.SPEED], y[L.GAMMA], y[L.COURSE]
    cc, sc = math.cos(course), math.sin(course)
    foot_north = cc * meridian / (meridian + height)
    foot_east = sc * prime_vertical / (prime_vertical + height)
    rate = (speed * math.cos(gamma) * math.sqrt(foot_north * foot_north + foot_east * foot_east)
            * sc * math.tan(lat) / prime_vertical)
    return cross, along, path_course, rate
