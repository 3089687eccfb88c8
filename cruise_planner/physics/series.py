# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The published series and the summary figures of one model's state history (numba).

One computation for every caller: ``outputs.trajectory_rows`` and
``outputs.post_flight_status`` (a single plan) and the batch kernel (``physics.batch``, many
plans in one compiled call) both call :func:`trajectory_series` and :func:`summary_figures`,
so a batch row equals the plan of the same flight.

- :func:`trajectory_series` fills an array of shape (``SERIES_SIZE``, samples) whose rows are
  the series of ``results.TRAJECTORY_FIELDS``, in that order (geographic truth for all models).
  Cross-track and distance to go are measured against the great circle on the sphere, and for
  ``rotating_ellipsoid`` against the WGS-84 geodesic (the kernel's own geodesic table; the
  distance to go is then the hypotenuse of the along-track distance left and the cross-track,
  the geodesic distance to the destination to second order in the offset).
- :func:`summary_figures` gives the summary's figures (``SUMMARY_FIGURES``, in that order)
  of such an array: end values, extremes and time means (trapezoid rule over the samples).
"""

import math
from typing import TYPE_CHECKING

from cruise_planner.physics import geodesy
from cruise_planner.physics import layout as L
from cruise_planner.physics.earth import EARTH_RADIUS_M
from cruise_planner.physics.guidance import evaluate
from cruise_planner.physics.results import TRAJECTORY_FIELDS
from numba import njit
import numpy as np

if TYPE_CHECKING:
    from cruise_planner.physics.request import RouteRequest

SERIES_SIZE = len(TRAJECTORY_FIELDS)
# Rows of the series array: each the position of its name in TRAJECTORY_FIELDS, so that the
# kernel's rows and the published fields cannot drift apart.
_ROW = {name: index for index, name in enumerate(TRAJECTORY_FIELDS)}
S_TIME = _ROW['time_s']
S_LATITUDE = _ROW['latitude_deg']
S_LONGITUDE = _ROW['longitude_deg']
S_ALTITUDE = _ROW['altitude_m']
S_EAST = _ROW['east_m']
S_NORTH = _ROW['north_m']
S_AIRSPEED = _ROW['airspeed_mps']
S_GROUND_SPEED = _ROW['ground_speed_mps']
S_MACH = _ROW['mach']
S_GAMMA = _ROW['flight_path_angle_rad']
S_COURSE = _ROW['course_rad']
S_HEADING = _ROW['heading_rad']
S_BANK = _ROW['bank_angle_rad']
S_ALPHA = _ROW['angle_of_attack_rad']
S_ELEVATOR = _ROW['elevator_rad']
S_CL = _ROW['lift_coefficient']
S_CD = _ROW['drag_coefficient']
S_THRUST = _ROW['thrust_n']
S_THRUST_AVAILABLE = _ROW['thrust_available_n']
S_FUEL_FLOW = _ROW['fuel_flow_kgps']
S_MASS = _ROW['mass_kg']
S_DISTANCE = _ROW['distance_m']
S_CROSS_TRACK = _ROW['cross_track_m']
S_TO_GO = _ROW['distance_to_go_m']
S_WIND_EAST = _ROW['wind_east_mps']
S_WIND_NORTH = _ROW['wind_north_mps']
S_TEMPERATURE = _ROW['temperature_k']
S_TRUE_AIRSPEED = _ROW['true_airspeed_mps']

#: The Summary fields :func:`summary_figures` computes, in the order of its output.
SUMMARY_FIGURES = (
    'flight_time_s', 'fuel_burned_kg', 'ground_distance_m', 'arrival_latitude_deg',
    'arrival_longitude_deg', 'arrival_altitude_m', 'arrival_miss_m', 'max_abs_cross_track_m',
    'mean_bank_angle_rad', 'max_abs_bank_angle_rad', 'mean_lift_coefficient',
    'mean_drag_coefficient', 'mean_airspeed_mps', 'mean_ground_speed_mps',
    'mean_wind_component_mps', 'max_thrust_fraction')
FIGURE_COUNT = len(SUMMARY_FIGURES)
# Positions in the figures array, by their Summary field (as the rows above).
_FIGURE = {name: index for index, name in enumerate(SUMMARY_FIGURES)}
F_FLIGHT_TIME = _FIGURE['flight_time_s']
F_FUEL_BURNED = _FIGURE['fuel_burned_kg']
F_GROUND_DISTANCE = _FIGURE['ground_distance_m']
F_ARRIVAL_LATITUDE = _FIGURE['arrival_latitude_deg']
F_ARRIVAL_LONGITUDE = _FIGURE['arrival_longitude_deg']
F_ARRIVAL_ALTITUDE = _FIGURE['arrival_altitude_m']
F_ARRIVAL_MISS = _FIGURE['arrival_miss_m']
F_MAX_CROSS_TRACK = _FIGURE['max_abs_cross_track_m']
F_MEAN_BANK = _FIGURE['mean_bank_angle_rad']
F_MAX_BANK = _FIGURE['max_abs_bank_angle_rad']
F_MEAN_CL = _FIGURE['mean_lift_coefficient']
F_MEAN_CD = _FIGURE['mean_drag_coefficient']
F_MEAN_AIRSPEED = _FIGURE['mean_airspeed_mps']
F_MEAN_GROUND_SPEED = _FIGURE['mean_ground_speed_mps']
F_MEAN_WIND = _FIGURE['mean_wind_component_mps']
F_MAX_THRUST_FRACTION = _FIGURE['max_thrust_fraction']

#: Positions in the ``ends_rad`` argument: the route's origin and destination, rad.
END_ORIGIN_LATITUDE = 0
END_ORIGIN_LONGITUDE = 1
END_DESTINATION_LATITUDE = 2
END_DESTINATION_LONGITUDE = 3
END_SIZE = 4


def route_ends_rad(request: 'RouteRequest') -> np.ndarray:
    """Return the ``ends_rad`` array of a request: origin and destination latitude, longitude."""
    return np.radians(np.array([request.origin_latitude_deg, request.origin_longitude_deg,
                                request.destination_latitude_deg,
                                request.destination_longitude_deg]))


@njit(cache=True, nogil=True, error_model='numpy')
def trajectory_series(times, states, params, tables, ends_rad, out):
    """
    Fill out (SERIES_SIZE, samples) with the published series of a state history.

    ``times`` (samples) and ``states`` (samples, STATE_SIZE) are an integration's output,
    ``params``/``tables`` its kernel arrays, ``ends_rad`` the route's ends
    (:func:`route_ends_rad`).
    """
    lat1, lon1 = ends_rad[END_ORIGIN_LATITUDE], ends_rad[END_ORIGIN_LONGITUDE]
    lat2, lon2 = ends_rad[END_DESTINATION_LATITUDE], ends_rad[END_DESTINATION_LONGITUDE]
    ellipsoid = int(params[L.P_MODEL]) == L.MODEL_ROTATING_ELLIPSOID
    aux = np.empty(L.AUX_SIZE)
    dydt = np.empty(L.STATE_SIZE)
    for row in range(states.shape[0]):
        y = states[row]
        evaluate(y, params, tables, dydt, aux)
        lat, lon = y[L.LATITUDE], y[L.LONGITUDE]
        # Azimuthal equidistant projection about the origin: distance and azimuth are true.
        distance = EARTH_RADIUS_M * geodesy.central_angle_rad(lat1, lon1, lat, lon)
        azimuth = geodesy.initial_course_rad(lat1, lon1, lat, lon)
        if ellipsoid:
            cross = aux[L.AUX_CROSS_TRACK]
            to_go = math.hypot(aux[L.AUX_TO_GO], cross)
        else:
            cross = EARTH_RADIUS_M * geodesy.cross_track_rad(lat, lon, lat1, lon1, lat2, lon2)
            to_go = EARTH_RADIUS_M * geodesy.central_angle_rad(lat, lon, lat2, lon2)
        gamma = y[L.GAMMA]
        out[S_TIME, row] = times[row]
        out[S_LATITUDE, row] = np.degrees(lat)
        out[S_LONGITUDE, row] = np.degrees((lon + np.pi) % (2.0 * np.pi) - np.pi)
        out[S_ALTITUDE, row] = y[L.ALTITUDE]
        out[S_EAST, row] = distance * math.sin(azimuth)
        out[S_NORTH, row] = distance * math.cos(azimuth)
        out[S_AIRSPEED, row] = aux[L.AUX_AIRSPEED]
        out[S_GROUND_SPEED, row] = y[L.SPEED] * math.cos(gamma)
        out[S_MACH, row] = aux[L.AUX_MACH]
        out[S_GAMMA, row] = gamma
        out[S_COURSE, row] = y[L.COURSE] % (2.0 * np.pi)
        out[S_HEADING, row] = aux[L.AUX_HEADING]
        out[S_BANK, row] = aux[L.AUX_BANK]
        out[S_ALPHA, row] = aux[L.AUX_ALPHA]
        out[S_ELEVATOR, row] = aux[L.AUX_ELEVATOR]
        out[S_CL, row] = aux[L.AUX_CL]
        out[S_CD, row] = aux[L.AUX_CD]
        out[S_THRUST, row] = aux[L.AUX_THRUST]
        out[S_THRUST_AVAILABLE, row] = aux[L.AUX_THRUST_AVAILABLE]
        out[S_FUEL_FLOW, row] = aux[L.AUX_FUEL_FLOW]
        out[S_MASS, row] = y[L.MASS]
        out[S_DISTANCE, row] = y[L.DISTANCE]
        out[S_CROSS_TRACK, row] = cross
        out[S_TO_GO, row] = to_go
        out[S_WIND_EAST, row] = aux[L.AUX_WIND_EAST]
        out[S_WIND_NORTH, row] = aux[L.AUX_WIND_NORTH]
        out[S_TEMPERATURE, row] = aux[L.AUX_TEMPERATURE]
        out[S_TRUE_AIRSPEED, row] = aux[L.AUX_AIRSPEED]


@njit(cache=True, nogil=True, error_model='numpy')
def _max_abs(values):
    # As numpy's max of abs: NaN when any value is NaN.
    largest = 0.0
    for value in values:
        if math.isnan(value):
            return math.nan
        largest = max(largest, abs(value))
    return largest


@njit(cache=True, nogil=True, error_model='numpy')
def summary_figures(series, out):
    """
    Fill out (FIGURE_COUNT) with the summary figures of a series array.

    Means are over time: trapezoid-rule weights on the samples (equal weights when the
    flight has no duration).
    """
    count = series.shape[1]
    last = count - 1
    out[F_FLIGHT_TIME] = series[S_TIME, last]
    out[F_FUEL_BURNED] = series[S_MASS, 0] - series[S_MASS, last]
    out[F_GROUND_DISTANCE] = series[S_DISTANCE, last]
    out[F_ARRIVAL_LATITUDE] = series[S_LATITUDE, last]
    out[F_ARRIVAL_LONGITUDE] = series[S_LONGITUDE, last]
    out[F_ARRIVAL_ALTITUDE] = series[S_ALTITUDE, last]
    out[F_ARRIVAL_MISS] = series[S_TO_GO, last]
    out[F_MAX_CROSS_TRACK] = _max_abs(series[S_CROSS_TRACK])
    out[F_MAX_BANK] = _max_abs(series[S_BANK])
    duration = series[S_TIME, last] - series[S_TIME, 0]
    timed = count >= 2 and duration > 0.0
    bank = cl = cd = airspeed = ground_speed = wind = 0.0
    largest_fraction = -math.inf
    fraction_nan = False
    for row in range(count):
        if timed:
            weight = 0.0
            if row > 0:
                weight += series[S_TIME, row] - series[S_TIME, row - 1]
            if row < last:
                weight += series[S_TIME, row + 1] - series[S_TIME, row]
            weight /= 2.0 * duration
        else:
            weight = 1.0 / count
        bank += weight * series[S_BANK, row]
        cl += weight * series[S_CL, row]
        cd += weight * series[S_CD, row]
        airspeed += weight * series[S_AIRSPEED, row]
        ground_speed += weight * series[S_GROUND_SPEED, row]
        course = series[S_COURSE, row]
        wind += weight * (series[S_WIND_EAST, row] * math.sin(course)
                          + series[S_WIND_NORTH, row] * math.cos(course))
        fraction = series[S_THRUST, row] / series[S_THRUST_AVAILABLE, row]
        if math.isnan(fraction):
            fraction_nan = True
        largest_fraction = max(largest_fraction, fraction)
    out[F_MEAN_BANK] = bank
    out[F_MEAN_CL] = cl
    out[F_MEAN_CD] = cd
    out[F_MEAN_AIRSPEED] = airspeed
    out[F_MEAN_GROUND_SPEED] = ground_speed
    out[F_MEAN_WIND] = wind
    out[F_MAX_THRUST_FRACTION] = math.nan if fraction_nan else largest_fraction
