# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Great-circle geometry on the sphere of radius R, and the WGS-84 geodesic for comparison.

Angles in and out of the public functions are in degrees where named ``_deg`` and radians
where named ``_rad``; distances in metres. Vector forms (unit position vectors in the
Earth-fixed frame) avoid the singularities of the spherical-trigonometry formulas.
"""

import math
from typing import Any, Union

from cruise_planner.physics.earth import EARTH_RADIUS_M
from geographiclib.geodesic import Geodesic
from numba import njit
from numba import vectorize
import numpy as np

# A scalar or an array of them (the functions below take either, like numpy's ufuncs).
Floats = Union[float, np.ndarray]
# What they return: a float for scalars, an array for arrays; Any, as mypy cannot follow that.
FloatsOut = Any

_F4 = ['float64(float64, float64, float64, float64)']
_F6 = ['float64(float64, float64, float64, float64, float64, float64)']


def unit_vector(latitude_rad: Floats, longitude_rad: Floats) -> np.ndarray:
    """Return the Earth-fixed unit position vector(s), shape (..., 3)."""
    cl = np.cos(latitude_rad)
    if np.ndim(latitude_rad) == 0 and np.ndim(longitude_rad) == 0:
        return np.array([cl * math.cos(longitude_rad), cl * math.sin(longitude_rad),
                         math.sin(latitude_rad)])
    return np.stack([cl * np.cos(longitude_rad), cl * np.sin(longitude_rad),
                     np.sin(latitude_rad)], axis=-1)


def cross3(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross product of two 3-vectors (faster than numpy.cross for single vectors)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


@vectorize(_F4, cache=True)
def central_angle_rad(lat1_rad, lon1_rad, lat2_rad, lon2_rad):
    """
    Return the central angle between two points (rad), accurate at all separations.

    Vincenty's formula for the sphere, atan2(|u1 x u2|, u1 . u2) written out in latitude and
    longitude; a numpy ufunc (scalars or arrays).
    """
    dlon = lon2_rad - lon1_rad
    c1, s1 = math.cos(lat1_rad), math.sin(lat1_rad)
    c2, s2 = math.cos(lat2_rad), math.sin(lat2_rad)
    cd = math.cos(dlon)
    across = math.hypot(c2 * math.sin(dlon), c1 * s2 - s1 * c2 * cd)
    return math.atan2(across, s1 * s2 + c1 * c2 * cd)


def great_circle_distance_m(lat1_deg: Floats, lon1_deg: Floats, lat2_deg: Floats,
                            lon2_deg: Floats, radius_m: float = EARTH_RADIUS_M) -> FloatsOut:
    """Great-circle distance on the sphere (m)."""
    return radius_m * central_angle_rad(np.radians(lat1_deg), np.radians(lon1_deg),
                                        np.radians(lat2_deg), np.radians(lon2_deg))


@vectorize(_F4, cache=True)
def initial_course_rad(lat1_rad, lon1_rad, lat2_rad, lon2_rad):
    """Return the initial great-circle course 1 -> 2, from north clockwise, in [0, 2 pi)."""
    dlon = lon2_rad - lon1_rad
    y = math.sin(dlon) * math.cos(lat2_rad)
    x = (math.cos(lat1_rad) * math.sin(lat2_rad)
         - math.sin(lat1_rad) * math.cos(lat2_rad) * math.cos(dlon))
    return math.atan2(y, x) % (2.0 * math.pi)


@njit(cache=True, error_model='numpy')
def _track_dot_products(lat_rad, lon_rad, lat1_rad, lon1_rad, lat2_rad, lon2_rad):
    # Unit vectors u (point), o (origin), d (destination); n = o x d / |o x d|, t = n x o.
    # Returns (u.n, u.t, u.o).
    cl = math.cos(lat_rad)
    ux, uy, uz = cl * math.cos(lon_rad), cl * math.sin(lon_rad), math.sin(lat_rad)
    c1 = math.cos(lat1_rad)
    ox, oy, oz = c1 * math.cos(lon1_rad), c1 * math.sin(lon1_rad), math.sin(lat1_rad)
    c2 = math.cos(lat2_rad)
    dx, dy, dz = c2 * math.cos(lon2_rad), c2 * math.sin(lon2_rad), math.sin(lat2_rad)
    nx, ny, nz = oy * dz - oz * dy, oz * dx - ox * dz, ox * dy - oy * dx
    norm = math.sqrt(nx * nx + ny * ny + nz * nz)
    nx, ny, nz = nx / norm, ny / norm, nz / norm
    tx, ty, tz = ny * oz - nz * oy, nz * ox - nx * oz, nx * oy - ny * ox
    return (ux * nx + uy * ny + uz * nz, ux * tx + uy * ty + uz * tz,
            ux * ox + uy * oy + uz * oz)


@vectorize(_F6, cache=True)
def cross_track_rad(lat_rad, lon_rad, lat1_rad, lon1_rad, lat2_rad, lon2_rad):
    """Return the cross-track angle of a point from the great circle 1 -> 2 (rad, + right)."""
    u_n, _, _ = _track_dot_products(lat_rad, lon_rad, lat1_rad, lon1_rad, lat2_rad, lon2_rad)
    return -math.asin(min(1.0, max(-1.0, u_n)))


@vectorize(_F6, cache=True)
def along_track_rad(lat_rad, lon_rad, lat1_rad, lon1_rad, lat2_rad, lon2_rad):
    """Return the along-track angle of a point on the great circle 1 -> 2 from point 1 (rad)."""
    _, u_t, u_o = _track_dot_products(lat_rad, lon_rad, lat1_rad, lon1_rad, lat2_rad, lon2_rad)
    return math.atan2(u_t, u_o)


def cross_and_along_track_m(lat_rad: Floats, lon_rad: Floats, lat1_rad: float, lon1_rad: float,
                            lat2_rad: float, lon2_rad: float,
                            radius_m: float = EARTH_RADIUS_M) -> tuple[FloatsOut, FloatsOut]:
    """Return cross-track (m, + right of the direction 1 -> 2) and along-track (m) distances."""
    ends = (lat1_rad, lon1_rad, lat2_rad, lon2_rad)
    return (radius_m * cross_track_rad(lat_rad, lon_rad, *ends),
            radius_m * along_track_rad(lat_rad, lon_rad, *ends))


def azimuthal_equidistant_m(lat_rad: Floats, lon_rad: Floats, lat0_rad: float, lon0_rad: float,
                            radius_m: float = EARTH_RADIUS_M) -> tuple[FloatsOut, FloatsOut]:
    """
    East and north (m) of points in the azimuthal equidistant projection about point 0.

    Distance and azimuth from point 0 are true; great circles through it are straight lines.
    """
    distance = radius_m * central_angle_rad(lat0_rad, lon0_rad, lat_rad, lon_rad)
    azimuth = initial_course_rad(lat0_rad, lon0_rad, lat_rad, lon_rad)
    return distance * np.sin(azimuth), distance * np.cos(azimuth)


def great_circle_points(lat1_rad: float, lon1_rad: float, lat2_rad: float, lon2_rad: float,
                        count: int) -> tuple[np.ndarray, np.ndarray]:
    """Latitudes and longitudes (rad) of count points evenly spaced on the segment 1 -> 2."""
    origin = unit_vector(lat1_rad, lon1_rad)
    destination = unit_vector(lat2_rad, lon2_rad)
    normal = cross3(origin, destination)
    angle = math.atan2(np.linalg.norm(normal), origin @ destination)
    normal = normal / np.linalg.norm(normal)
    tangent = cross3(normal, origin)
    fractions = np.linspace(0.0, angle, count)[:, np.newaxis]
    points = np.cos(fractions) * origin + np.sin(fractions) * tangent
    return np.arcsin(np.clip(points[:, 2], -1.0, 1.0)), np.arctan2(points[:, 1], points[:, 0])


def highest_latitude_rad(lat1_rad: float, lon1_rad: float, lat2_rad: float,
                         lon2_rad: float) -> float:
    """
    Return the largest |latitude| (rad) on the great-circle segment 1 -> 2.

    Clairaut: the great circle's vertex has cos(lat_v) = |sin(course1) cos(lat1)|; the segment
    contains a vertex exactly when the course crosses east or west on the way, i.e. when the
    northward component of the course changes sign between the two ends (a segment shorter
    than half a circle passes at most one vertex).
    """
    course1 = float(initial_course_rad(lat1_rad, lon1_rad, lat2_rad, lon2_rad))
    course2 = float(initial_course_rad(lat2_rad, lon2_rad, lat1_rad, lon1_rad)) + math.pi
    ends = max(abs(lat1_rad), abs(lat2_rad))
    if math.cos(course1) * math.cos(course2) < 0.0:
        return max(ends, math.acos(min(1.0, abs(math.sin(course1) * math.cos(lat1_rad)))))
    return ends


def orthodrome_latitude_rad(lon_rad: Floats, lat1_rad: float, lon1_rad: float, lat2_rad: float,
                            lon2_rad: float) -> FloatsOut:
    """
    Latitude of the orthodrome at a longitude, seed eq. 3.9/3.10 (both branches).

    tan(phi) = tan(phi1) sin(lambda - lambda1 + beta) / sin(beta) for phi1 != 0, with
    cot(beta) = tan(phi2) / (tan(phi1) sin(dlambda)) - cot(dlambda). The seed's eq. 3.10
    omits the "- cot(dlambda)" term; without it the curve misses point 2. For phi1 = 0:
    tan(phi) = tan(phi2) sin(lambda - lambda1) / sin(dlambda). Undefined for meridional
    routes (dlambda = 0 or pi), where the orthodrome is a meridian: ValueError.
    """
    dlon = lon2_rad - lon1_rad
    if abs(math.sin(dlon)) < 1e-12:
        raise ValueError('orthodrome_latitude_rad: the route is along a meridian')
    if lat1_rad == 0.0:
        return np.arctan(math.tan(lat2_rad) * np.sin(lon_rad - lon1_rad) / math.sin(dlon))
    beta = math.atan2(math.tan(lat1_rad) * math.sin(dlon),
                      math.tan(lat2_rad) - math.tan(lat1_rad) * math.cos(dlon))
    return np.arctan(math.tan(lat1_rad) * np.sin(lon_rad - lon1_rad + beta) / math.sin(beta))


def wgs84_geodesic_distance_m(lat1_deg: float, lon1_deg: float, lat2_deg: float,
                              lon2_deg: float) -> float:
    """Geodesic distance on the WGS-84 ellipsoid (m), geographiclib (Karney 2013)."""
    return Geodesic.WGS84.Inverse(lat1_deg, lon1_deg, lat2_deg, lon2_deg,
                                  Geodesic.DISTANCE)['s12']


def wgs84_geodesic_points_deg(lat1_deg: float, lon1_deg: float, lat2_deg: float, lon2_deg: float,
                              count: int) -> tuple[np.ndarray, np.ndarray]:
    """Latitudes and longitudes (deg) of count points evenly spaced on the WGS-84 geodesic."""
    line = Geodesic.WGS84.InverseLine(lat1_deg, lon1_deg, lat2_deg, lon2_deg,
                                      Geodesic.LATITUDE | Geodesic.LONGITUDE
                                      | Geodesic.DISTANCE_IN)
    points = [line.Position(s, Geodesic.LATITUDE | Geodesic.LONGITUDE)
              for s in np.linspace(0.0, line.s13, count)]
    return (np.array([point['lat2'] for point in points]),
            np.array([point['lon2'] for point in points]))
