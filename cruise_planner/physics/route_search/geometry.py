# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The search's geometry: the reference path, the corridor's nodes across it, points on edges.

From ``p[P_MODEL]``: the reference is the geodesic of the model's ellipsoid
(``rotating_ellipsoid``, WGS-84) or the great circle of its sphere (the sphere models; both
from geographiclib, the sphere as an ellipsoid of flattening 0); a track is the chain of
n-vector great-circle arcs between its nodes (on the sphere exactly the great-circle legs a
route flies; on the ellipsoid within metres of the geodesic legs). ``flat`` is Zermelo's
plane: x east and y north in the origin's equirectangular map of the field, lat = lat0 +
y / (R + h), lon = lon0 + x / ((R + h) cos lat0), tracks straight between nodes.

The kernels get the geometry as one float64 vector, ``geometry`` (:func:`geometry_vector`),
indexed by the ``G_*`` constants of ``physics.layout`` (its search-geometry layout).
"""

import math
from typing import Sequence

from cruise_planner.physics import layout as L
from cruise_planner.physics.atmosphere import isa_state
from cruise_planner.physics.earth_models import model_of
from cruise_planner.physics.layout import G_CURVED
from cruise_planner.physics.layout import G_FLATTENING
from cruise_planner.physics.layout import G_HEIGHT
from cruise_planner.physics.layout import G_ISA_TEMPERATURE
from cruise_planner.physics.layout import G_MAP_LATITUDE
from cruise_planner.physics.layout import G_MAP_LONGITUDE
from cruise_planner.physics.layout import G_MAP_RADIUS
from cruise_planner.physics.layout import G_PRESSURE
from cruise_planner.physics.layout import G_SEMI_MAJOR
from cruise_planner.physics.layout import G_SIZE
from geographiclib.geodesic import Geodesic
from numba import njit
import numpy as np


def geometry_vector(params: np.ndarray, origin_deg: Sequence[float]) -> np.ndarray:
    """Return the geometry vector (``G_*``) of a plan's parameters and its origin (deg)."""
    earth = model_of(params)
    geometry = np.zeros(G_SIZE)
    height_m = params[L.P_ALTITUDE]
    temperature_k, pressure_pa, _, _ = isa_state(height_m)
    geometry[G_HEIGHT] = height_m
    geometry[G_PRESSURE] = pressure_pa
    geometry[G_ISA_TEMPERATURE] = temperature_k + params[L.P_ISA_DEVIATION]
    geometry[G_SEMI_MAJOR] = params[L.P_RADIUS]
    if earth.plane:
        geometry[G_MAP_LATITUDE] = math.radians(origin_deg[0])
        geometry[G_MAP_LONGITUDE] = math.radians(origin_deg[1])
        geometry[G_MAP_RADIUS] = params[L.P_RADIUS] + height_m
    else:
        geometry[G_CURVED] = 1.0
        geometry[G_FLATTENING] = params[L.P_FLATTENING] if earth.ellipsoidal else 0.0
    return geometry


class Reference:
    """The reference path (geodesic, great circle or plane line) and frames at its stations."""

    def __init__(self, geometry: np.ndarray, origin_deg: Sequence[float],
                 destination_deg: Sequence[float]) -> None:
        self.geometry = geometry
        if geometry[G_CURVED] == 0.0:
            radius = geometry[G_MAP_RADIUS]
            dlon = (math.radians(destination_deg[1] - origin_deg[1]) + math.pi) % (
                2 * math.pi) - math.pi
            self.end_m = np.array([radius * math.cos(geometry[G_MAP_LATITUDE]) * dlon,
                                   radius * math.radians(destination_deg[0] - origin_deg[0])])
            self.length_m = float(np.hypot(*self.end_m))
        else:
            self.line = Geodesic(geometry[G_SEMI_MAJOR], geometry[G_FLATTENING]).InverseLine(
                *origin_deg, *destination_deg,
                Geodesic.LATITUDE | Geodesic.LONGITUDE | Geodesic.AZIMUTH
                | Geodesic.DISTANCE_IN)
            self.length_m = self.line.s13
            self.ends = np.radians([origin_deg, destination_deg])

    def frames(self, stations: int
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """
        Return (station_m, bases, directions, scales) at ``stations`` even stations.

        A node at lateral offset c of station k is cos(c s) base + sin(c s) direction on the
        n-vector sphere (base: the station's n-vector; direction: the n-image of a step to the
        right, the azimuth + 90 deg; s = its n-angle per metre), base + c direction in the
        plane. On the sphere the great circle's frames are written out (the right-hand
        direction is minus the plane's normal); on the ellipsoid the stations are
        geographiclib's.
        """
        station_m = np.linspace(0.0, self.length_m, stations)
        bases = np.zeros((stations, 3))
        directions = np.zeros((stations, 3))
        scales = np.ones(stations)
        if self.geometry[G_CURVED] == 0.0:
            along = self.end_m / self.length_m
            bases[:, :2] = station_m[:, None] * along
            directions[:, 0], directions[:, 1] = along[1], -along[0]
            return station_m, bases, directions, scales
        if self.geometry[G_FLATTENING] == 0.0:
            self._sphere_frames(station_m, bases, directions, scales)
        else:
            self._ellipsoid_frames(station_m, bases, directions, scales)
        return station_m, bases, directions, scales

    def _sphere_frames(self, station_m, bases, directions, scales):
        # The great circle's frames written out: n-vectors along it, minus its plane's normal.
        (lat1, lon1), (lat2, lon2) = self.ends
        origin = np.array([math.cos(lat1) * math.cos(lon1), math.cos(lat1) * math.sin(lon1),
                           math.sin(lat1)])
        destination = np.array([math.cos(lat2) * math.cos(lon2),
                                math.cos(lat2) * math.sin(lon2), math.sin(lat2)])
        normal = np.cross(origin, destination)
        normal /= np.linalg.norm(normal)
        along = np.cross(normal, origin)
        angle = station_m / self.length_m * math.atan2(
            float(np.linalg.norm(np.cross(origin, destination))), float(origin @ destination))
        bases[:] = np.cos(angle)[:, None] * origin + np.sin(angle)[:, None] * along
        directions[:] = -normal
        scales[:] = 1.0 / self.geometry[G_SEMI_MAJOR]

    def _ellipsoid_frames(self, station_m, bases, directions, scales):
        # geographiclib's stations, the n-image of a step to the right of the azimuth.
        f = self.geometry[G_FLATTENING]
        e2 = f * (2.0 - f)
        mask = Geodesic.LATITUDE | Geodesic.LONGITUDE | Geodesic.AZIMUTH
        for k, s in enumerate(station_m):
            point = self.line.Position(s, mask)
            lat, lon = math.radians(point['lat2']), math.radians(point['lon2'])
            right = math.radians(point['azi2'] + 90.0)
            cl, sl, co, so = math.cos(lat), math.sin(lat), math.cos(lon), math.sin(lon)
            w2 = 1.0 - e2 * sl * sl
            prime_vertical = self.geometry[G_SEMI_MAJOR] / math.sqrt(w2)
            meridian = prime_vertical * (1.0 - e2) / w2
            rate_north, rate_east = math.cos(right) / meridian, math.sin(right) / prime_vertical
            image = (rate_north * np.array([-sl * co, -sl * so, cl])
                     + rate_east * np.array([-so, co, 0.0]))
            scales[k] = math.hypot(rate_north, rate_east)
            bases[k] = (cl * co, cl * so, sl)
            directions[k] = image / scales[k]


def bounds_m(station_m: np.ndarray, length_m: float, half_width_m: float,
             max_angle_rad: float) -> np.ndarray:
    """Return the largest offset (m) the corridor allows at each station (its lens)."""
    reach = math.tan(max_angle_rad) * np.minimum(station_m, length_m - station_m)
    return np.minimum(half_width_m, reach)


def track_nodes(bases: np.ndarray, directions: np.ndarray, scales: np.ndarray,
                track: np.ndarray, geometry: np.ndarray) -> np.ndarray:
    """Return the position vectors (stations, 3) of a track of one offset per station."""
    nodes = np.empty((len(track), 3))
    for k, offset in enumerate(track):
        node(bases, directions, scales, k, float(offset), geometry, nodes[k])
    return nodes


@njit(cache=True, error_model='numpy')
def node(bases, directions, scales, k, offset_m, geometry, out):
    """Write the position vector of station k's node at a lateral offset into out (3)."""
    if geometry[G_CURVED] != 0.0:
        angle = offset_m * scales[k]
        c, s = math.cos(angle), math.sin(angle)
        for i in range(3):
            out[i] = c * bases[k, i] + s * directions[k, i]
    else:
        for i in range(3):
            out[i] = bases[k, i] + offset_m * directions[k, i]


@njit(cache=True, error_model='numpy')
def corridor_nodes(bases, directions, scales, offsets, geometry):
    """Return the position vectors of every station's nodes, (stations, offsets, 3)."""
    stations = bases.shape[0]
    nodes = np.empty((stations, offsets.size, 3))
    for k in range(stations):
        for i in range(offsets.size):
            node(bases, directions, scales, k, offsets[i], geometry, nodes[k, i])
    return nodes


@njit(cache=True, error_model='numpy')
def latitudes_longitudes(nodes, geometry):
    """Return (latitude_rad, longitude_rad) arrays of position vectors (..., 3)."""
    flat = nodes.reshape(-1, 3)
    latitude = np.empty(flat.shape[0])
    longitude = np.empty(flat.shape[0])
    for k in range(flat.shape[0]):
        x, y, z = flat[k, 0], flat[k, 1], flat[k, 2]
        if geometry[G_CURVED] == 0.0:
            radius = geometry[G_MAP_RADIUS]
            latitude[k] = geometry[G_MAP_LATITUDE] + y / radius
            longitude[k] = geometry[G_MAP_LONGITUDE] + x / (
                radius * math.cos(geometry[G_MAP_LATITUDE]))
        else:
            latitude[k] = math.atan2(z, math.sqrt(x * x + y * y))
            longitude[k] = math.atan2(y, x)
    return latitude, longitude


@njit(cache=True, error_model='numpy')
def edge_frame(a, b, geometry):
    """
    Return (tangent x, y, z, angle) of the edge a-b.

    Its path is n(u) = a + u (b - a) in the plane (the tangent is b - a), and
    cos(u angle) a + sin(u angle) tangent on the n-vector sphere, u in [0, 1].
    """
    if geometry[G_CURVED] == 0.0:
        return b[0] - a[0], b[1] - a[1], 0.0, 1.0
    dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    cx = a[1] * b[2] - a[2] * b[1]
    cy = a[2] * b[0] - a[0] * b[2]
    cz = a[0] * b[1] - a[1] * b[0]
    sine = math.sqrt(cx * cx + cy * cy + cz * cz)
    if sine == 0.0:
        return 0.0, 0.0, 0.0, 0.0
    return ((b[0] - dot * a[0]) / sine, (b[1] - dot * a[1]) / sine,
            (b[2] - dot * a[2]) / sine, math.atan2(sine, dot))


@njit(cache=True, error_model='numpy')
def point_on_edge(a, tx, ty, tz, angle, u, geometry):
    """
    Return (latitude_rad, longitude_rad, sin_course, cos_course, ds_du_m) at u of an edge.

    The edge starts at a with the frame of :func:`edge_frame`; ds_du_m is the length its
    path covers per unit of u at the cruise height (the kinematics' radii M + h, N + h).
    """
    if geometry[G_CURVED] == 0.0:
        radius = geometry[G_MAP_RADIUS]
        latitude = geometry[G_MAP_LATITUDE] + (a[1] + u * ty) / radius
        longitude = geometry[G_MAP_LONGITUDE] + (a[0] + u * tx) / (radius * math.cos(
            geometry[G_MAP_LATITUDE]))
        length = math.sqrt(tx * tx + ty * ty)
        if length == 0.0:
            return latitude, longitude, 0.0, 1.0, 0.0
        return latitude, longitude, tx / length, ty / length, length
    c, s = math.cos(u * angle), math.sin(u * angle)
    nx, ny, nz = c * a[0] + s * tx, c * a[1] + s * ty, c * a[2] + s * tz
    dnx, dny, dnz = angle * (c * tx - s * a[0]), angle * (c * ty - s * a[1]), \
        angle * (c * tz - s * a[2])
    horizontal = math.sqrt(nx * nx + ny * ny)
    latitude = math.atan2(nz, horizontal)
    longitude = math.atan2(ny, nx)
    norm = math.sqrt(horizontal * horizontal + nz * nz)
    cl, sl = horizontal / norm, nz / norm
    if horizontal > 0.0:
        co, so = nx / horizontal, ny / horizontal
    else:
        co, so = 1.0, 0.0
    # dn . north is dlat/du, dn . east is cos(lat) dlon/du (n-vector calculus).
    rate_north = -sl * co * dnx - sl * so * dny + cl * dnz
    rate_east = -so * dnx + co * dny
    f = geometry[G_FLATTENING]
    e2 = f * (2.0 - f)
    w2 = 1.0 - e2 * sl * sl
    prime_vertical = geometry[G_SEMI_MAJOR] / math.sqrt(w2)
    meridian = prime_vertical * (1.0 - e2) / w2
    height = geometry[G_HEIGHT]
    north_m = (meridian + height) * rate_north
    east_m = (prime_vertical + height) * rate_east
    length = math.sqrt(north_m * north_m + east_m * east_m)
    if length == 0.0:
        return latitude, longitude, 0.0, 1.0, 0.0
    return latitude, longitude, east_m / length, north_m / length, length
