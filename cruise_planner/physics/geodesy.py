# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Great-circle geometry on the sphere of radius R, and the WGS-84 geodesic for comparison.

Angles in and out of the public functions are in degrees where named ``_deg`` and radians
where named ``_rad``; distances in metres. Vector forms (unit position vectors in the
Earth-fixed frame) avoid the singularities of the spherical-trigonometry formulas.
"""

import math

from cruise_planner.physics.earth import EARTH_RADIUS_M
from geographiclib.geodesic import Geodesic
import numpy as np


def unit_vector(latitude_rad, longitude_rad):
    """Return the Earth-fixed unit position vector(s), shape (..., 3)."""
    cl = np.cos(latitude_rad)
    if np.ndim(latitude_rad) == 0 and np.ndim(longitude_rad) == 0:
        return np.array([cl * math.cos(longitude_rad), cl * math.sin(longitude_rad),
                         math.sin(latitude_rad)])
    return np.stack([cl * np.cos(longitude_rad), cl * np.sin(longitude_rad),
                     np.sin(latitude_rad)], axis=-1)


def cross3(a, b):
    """Cross product of two 3-vectors (faster than numpy.cross for single vectors)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])


def central_angle_rad(lat1_rad, lon1_rad, lat2_rad, lon2_rad):
    """Return the central angle between two points (rad), accurate at all separations.

    Vincenty's formula for the sphere: atan2(|u1 x u2|, u1 . u2) written out in latitude and
    longitude; elementwise on arrays.
    """
    dlon = np.subtract(lon2_rad, lon1_rad)
    c1, s1 = np.cos(lat1_rad), np.sin(lat1_rad)
    c2, s2 = np.cos(lat2_rad), np.sin(lat2_rad)
    cd = np.cos(dlon)
    across = np.hypot(c2 * np.sin(dlon), c1 * s2 - s1 * c2 * cd)
    return np.arctan2(across, s1 * s2 + c1 * c2 * cd)


def great_circle_distance_m(lat1_deg, lon1_deg, lat2_deg, lon2_deg, radius_m=EARTH_RADIUS_M):
    """Great-circle distance on the sphere (m)."""
    return radius_m * central_angle_rad(np.radians(lat1_deg), np.radians(lon1_deg),
                                        np.radians(lat2_deg), np.radians(lon2_deg))


def initial_course_rad(lat1_rad, lon1_rad, lat2_rad, lon2_rad):
    """Return the initial great-circle course 1 -> 2, from north clockwise, in [0, 2 pi)."""
    dlon = lon2_rad - lon1_rad
    y = np.sin(dlon) * np.cos(lat2_rad)
    x = np.cos(lat1_rad) * np.sin(lat2_rad) - np.sin(lat1_rad) * np.cos(lat2_rad) * np.cos(dlon)
    return np.mod(np.arctan2(y, x), 2.0 * np.pi)


def cross_and_along_track_m(lat_rad, lon_rad, lat1_rad, lon1_rad, lat2_rad, lon2_rad,
                            radius_m=EARTH_RADIUS_M):
    """Cross-track (m, + right of the direction 1 -> 2) and along-track (m) distances."""
    origin = unit_vector(lat1_rad, lon1_rad)
    normal = cross3(origin, unit_vector(lat2_rad, lon2_rad))
    normal = normal / np.linalg.norm(normal)
    tangent = cross3(normal, origin)
    point = unit_vector(lat_rad, lon_rad)
    cross = -radius_m * np.arcsin(np.clip(point @ normal, -1.0, 1.0))
    along = radius_m * np.arctan2(point @ tangent, point @ origin)
    return cross, along


def azimuthal_equidistant_m(lat_rad, lon_rad, lat0_rad, lon0_rad, radius_m=EARTH_RADIUS_M):
    """
    East and north (m) of points in the azimuthal equidistant projection about point 0.

    Distance and azimuth from point 0 are true; great circles through it are straight lines.
    """
    distance = radius_m * central_angle_rad(lat0_rad, lon0_rad, lat_rad, lon_rad)
    azimuth = initial_course_rad(lat0_rad, lon0_rad, lat_rad, lon_rad)
    return distance * np.sin(azimuth), distance * np.cos(azimuth)


def great_circle_points(lat1_rad, lon1_rad, lat2_rad, lon2_rad, count):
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


def highest_latitude_rad(lat1_rad, lon1_rad, lat2_rad, lon2_rad):
    """Largest |latitude| (rad) on the great-circle segment 1 -> 2 (to ~1e-5 rad)."""
    latitudes, _ = great_circle_points(lat1_rad, lon1_rad, lat2_rad, lon2_rad, 2001)
    return float(np.max(np.abs(latitudes)))


def orthodrome_latitude_rad(lon_rad, lat1_rad, lon1_rad, lat2_rad, lon2_rad):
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


def wgs84_geodesic_distance_m(lat1_deg, lon1_deg, lat2_deg, lon2_deg):
    """Geodesic distance on the WGS-84 ellipsoid (m), geographiclib (Karney 2013)."""
    return Geodesic.WGS84.Inverse(lat1_deg, lon1_deg, lat2_deg, lon2_deg)['s12']
