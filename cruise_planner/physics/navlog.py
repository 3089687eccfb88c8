# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The navigation log of a flown route: one entry per leg, from the integrated states.

Leg k ends where the aircraft passes the waypoint at its end: at the closest approach to it
(for a fly-by turn, the middle of the arc), measured in the model's own geometry (the flat
model's plane, the sphere of the sphere models, the WGS-84 ellipsoid); the last leg ends at
the arrival. The closest approach is found between the samples by re-flying the two sample
intervals around the nearest sample with the plan's own kernel at a fine step
(``FINE_STEP_S``, RK4) and a parabola through the three nearest fine points of the squared
distance; time, mass and distance flown there are interpolated linearly between the fine
points. So each leg's figures (time, fuel, distance, mean ground speed = distance / time, the
time mean of the wind along the track) add up to the flight's: the last ``elapsed_s`` is the
flight time and the last ``fuel_total_kg`` the fuel burned, exactly.
"""

from dataclasses import dataclass
from dataclasses import fields
import math
from typing import List

from cruise_planner.physics import geodesy
from cruise_planner.physics import layout as L
from cruise_planner.physics.integrate import rk4_advance
import numpy as np

#: Step of the re-flown intervals around a waypoint, s (at most; a quarter sample interval
#: when the samples are closer than 4 s).
FINE_STEP_S = 1.0


@dataclass(frozen=True)
class NavLogEntry:
    """
    One leg of a navigation log (SI units; the course in rad, true).

    ``passed_within_m``: the closest approach to the leg's end point, in the model's own
    geometry. Positions of the ends in degrees.
    """

    from_name: str
    to_name: str
    from_latitude_deg: float
    from_longitude_deg: float
    to_latitude_deg: float
    to_longitude_deg: float
    distance_m: float
    initial_course_rad: float
    altitude_m: float
    mach: float
    time_s: float
    elapsed_s: float
    fuel_kg: float
    fuel_total_kg: float
    mass_end_kg: float
    mean_ground_speed_mps: float
    mean_wind_component_mps: float
    passed_within_m: float

    #: Keys of :meth:`as_dict` (the JSON form), in order.
    KEYS = ('from', 'to', 'distance_m', 'initial_course_deg', 'altitude_m', 'mach', 'time_s',
            'elapsed_s', 'fuel_kg', 'fuel_total_kg', 'mass_end_kg', 'mean_ground_speed_mps',
            'mean_wind_component_mps', 'passed_within_m')

    def as_dict(self) -> dict:
        """Return the JSON form: the keys of KEYS, the course in degrees."""
        data = {'from': self.from_name, 'to': self.to_name,
                'initial_course_deg': math.degrees(self.initial_course_rad) % 360.0}
        for key in self.KEYS:
            if key not in data:
                data[key] = getattr(self, key)
        return {key: data[key] for key in self.KEYS}

    @classmethod
    def from_dict(cls, data: dict, positions=None) -> 'NavLogEntry':
        """Inverse of as_dict; ``positions`` ((lat, lon) of from and to) or NaN."""
        (lat1, lon1), (lat2, lon2) = positions or ((math.nan, math.nan), (math.nan, math.nan))
        values = {key: data[key] for key in cls.KEYS if key not in (
            'from', 'to', 'initial_course_deg')}
        return cls(from_name=data['from'], to_name=data['to'], from_latitude_deg=lat1,
                   from_longitude_deg=lon1, to_latitude_deg=lat2, to_longitude_deg=lon2,
                   initial_course_rad=math.radians(data['initial_course_deg']), **values)


#: The numeric fields of a NavLogEntry after the names and positions, in order.
NAV_LOG_NUMBERS = tuple(field.name for field in fields(NavLogEntry))[6:]


class _Distance:
    """Distance (m) of states from a point, in one model's own geometry."""

    def __init__(self, model, leg, at_end, params):
        self.model = model
        point = leg.end if at_end else leg.start
        self.lat = math.radians(point.latitude_deg)
        self.lon = math.radians(point.longitude_deg)
        row = leg.row
        if model == 'flat':
            east, north = row[L.LEG_FLAT_EAST], row[L.LEG_FLAT_NORTH]
            if at_end:
                east += leg.length_m * math.sin(leg.initial_course_rad)
                north += leg.length_m * math.cos(leg.initial_course_rad)
            self.plane = (east, north)
        self.radius = params[L.P_RADIUS]
        self.e2 = params[L.P_FLATTENING] * (2.0 - params[L.P_FLATTENING])
        if model == 'rotating_ellipsoid':
            self.point = self._surface(np.array([self.lat]), np.array([self.lon]))[0]

    def _surface(self, lat, lon):
        # Earth-fixed position of the foot points on the ellipsoid (m).
        prime_vertical = self.radius / np.sqrt(1.0 - self.e2 * np.sin(lat) ** 2)
        return np.column_stack([prime_vertical * np.cos(lat) * np.cos(lon),
                                prime_vertical * np.cos(lat) * np.sin(lon),
                                prime_vertical * (1.0 - self.e2) * np.sin(lat)])

    def __call__(self, states):
        if self.model == 'flat':
            return np.hypot(states[:, L.FLAT_EAST] - self.plane[0],
                            states[:, L.FLAT_NORTH] - self.plane[1])
        lat, lon = states[:, L.LATITUDE], states[:, L.LONGITUDE]
        if self.model == 'rotating_ellipsoid':
            # The chord between foot points: the geodesic to 0.1 m within 50 km.
            return np.linalg.norm(self._surface(lat, lon) - self.point, axis=1)
        return self.radius * geodesy.central_angle_rad(lat, lon, self.lat, self.lon)


def _fine_states(start_state, arrays, duration_s, step_s):
    """Fly ``duration_s`` on from a state at ``step_s`` (RK4); return the states, start first."""
    y = start_state.copy()
    count = max(2, int(math.ceil(duration_s / step_s)))
    samples = np.empty((count, L.STATE_SIZE))
    written, _, _, _ = rk4_advance(y, arrays[0], arrays[1], step_s, 1, count, samples)
    return np.vstack([start_state[np.newaxis, :], samples[:written]])


def _closest_approach(states, times, distance, legs_flown, arrays, sample_interval_s):
    """Return (state at the closest approach, distance there) among samples of legs_flown."""
    candidates = np.flatnonzero(np.isin(np.floor(states[:, L.LEG]), legs_flown))
    nearest = candidates[np.argmin(distance(states[candidates]))]
    first = max(0, nearest - 1)
    last = min(len(times) - 1, nearest + 1)
    step_s = min(FINE_STEP_S, 0.25 * sample_interval_s)
    fine = _fine_states(states[first], arrays, times[last] - times[first], step_s)
    squared = distance(fine) ** 2
    j = int(np.clip(np.argmin(squared), 1, len(fine) - 2))
    left, middle, right = squared[j - 1:j + 2]
    curvature = left - 2.0 * middle + right
    shift = 0.0 if curvature <= 0.0 else float(np.clip(0.5 * (left - right) / curvature,
                                                       -1.0, 1.0))
    lowest = middle - 0.25 * (left - right) * shift
    index = j + shift
    low = int(math.floor(index))
    weight = index - low
    high = min(low + 1, len(fine) - 1)
    state = fine[low] + weight * (fine[high] - fine[low])
    return state, math.sqrt(max(0.0, min(lowest, middle)))


def _wind_along(states, aux):
    course = states[:, L.COURSE]
    return aux[:, L.AUX_WIND_EAST] * np.sin(course) + aux[:, L.AUX_WIND_NORTH] * np.cos(course)


def _time_mean(times, values, start_s, end_s):
    inside = (times > start_s) & (times < end_s)
    at = np.concatenate([[start_s], times[inside], [end_s]])
    return float(np.trapezoid(np.interp(at, times, values), at) / (end_s - start_s))


def navigation_log(model: str, legs, times, states, aux, arrays,
                   sample_interval_s: float) -> List[NavLogEntry]:
    """
    Return one NavLogEntry per leg of a flown route.

    ``legs`` are the route's ``route.ModelLeg`` of the model, ``times``/``states`` the
    integrated samples (the arrival last), ``aux`` their auxiliary outputs and ``arrays`` the
    kernel's (params, tables).
    """
    params = arrays[0]
    wind = _wind_along(states, aux)
    boundaries = [(states[0], 0.0)]
    for index in range(1, len(legs)):
        distance = _Distance(model, legs[index], False, params)
        boundaries.append(_closest_approach(states, times, distance, (index - 1, index),
                                            arrays, sample_interval_s))
    end_distance = _Distance(model, legs[-1], True, params)
    boundaries.append((states[-1], float(end_distance(states[-1:])[0])))
    initial_mass = float(states[0, L.MASS])
    entries = []
    for index, leg in enumerate(legs):
        (start, _), (end, passed) = boundaries[index], boundaries[index + 1]
        last = index == len(legs) - 1
        start_s = float(start[L.TIME])
        end_s = float(times[-1]) if last else float(end[L.TIME])
        end_mass = float(states[-1, L.MASS]) if last else float(end[L.MASS])
        distance_m = float(end[L.DISTANCE] - start[L.DISTANCE])
        time_s = end_s - start_s
        entries.append(NavLogEntry(
            from_name=leg.start.name, to_name=leg.end.name,
            from_latitude_deg=leg.start.latitude_deg, from_longitude_deg=leg.start.longitude_deg,
            to_latitude_deg=leg.end.latitude_deg, to_longitude_deg=leg.end.longitude_deg,
            distance_m=distance_m, initial_course_rad=leg.initial_course_rad,
            altitude_m=leg.altitude_m, mach=leg.mach, time_s=time_s, elapsed_s=end_s,
            fuel_kg=float(start[L.MASS]) - end_mass, fuel_total_kg=initial_mass - end_mass,
            mass_end_kg=end_mass, mean_ground_speed_mps=distance_m / time_s,
            mean_wind_component_mps=_time_mean(times, wind, start_s, end_s),
            passed_within_m=passed))
    return entries
