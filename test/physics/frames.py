# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Transformation matrices of the seed's chapter 2 and the Coriolis acceleration of chapter 3.

Frames: geocentric Earth-fixed E (z on the rotation axis, x through Greenwich), carried
frame O at the aircraft (x at azimuth A from north in the horizontal plane, z down) and
velocity frame V (x along the Earth-relative velocity, z down in the vertical plane). A
matrix L_BA maps components in frame A to frame B. With A = 0 the carried frame is
north-east-down and the velocity's heading angle chi is the course from true north,
clockwise, the convention used throughout this project; the seed's eq. 3.1 is this case
(its text says A = pi/2, which would make x point east and does not give eq. 3.1).
"""

import numpy as np


def _rot_z(angle_rad):
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    return np.array([[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]])


def _rot_y(angle_rad):
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    return np.array([[c, 0.0, -s], [0.0, 1.0, 0.0], [s, 0.0, c]])


def carried_from_geocentric(longitude_rad: float, latitude_rad: float,
                            azimuth_rad: float = 0.0) -> np.ndarray:
    """L_OE of eq. 2.1: rotations about z by lambda, about y by -(phi + pi/2), about z by A."""
    return _rot_z(azimuth_rad) @ _rot_y(-(latitude_rad + np.pi / 2.0)) @ _rot_z(longitude_rad)


def velocity_from_carried(flight_path_angle_rad: float, course_rad: float) -> np.ndarray:
    """L_VO of eq. 2.2: rotation about z by chi, then about y by gamma."""
    return _rot_y(flight_path_angle_rad) @ _rot_z(course_rad)


def velocity_from_geocentric(longitude_rad: float, latitude_rad: float,
                             flight_path_angle_rad: float, course_rad: float) -> np.ndarray:
    """L_VE = L_VO L_OE (eq. 2.3/2.4), carried frame north-east-down (A = 0)."""
    return (velocity_from_carried(flight_path_angle_rad, course_rad)
            @ carried_from_geocentric(longitude_rad, latitude_rad))


def earth_rate_velocity_frame(latitude_rad: float, flight_path_angle_rad: float,
                              course_rad: float, earth_rate_radps: float) -> np.ndarray:
    """Earth's angular velocity in the velocity frame, eq. 3.1 (rad/s); independent of lambda."""
    lve = velocity_from_geocentric(0.0, latitude_rad, flight_path_angle_rad, course_rad)
    return lve @ np.array([0.0, 0.0, earth_rate_radps])


def coriolis_acceleration_velocity_frame(speed_mps: float, latitude_rad: float,
                                         flight_path_angle_rad: float, course_rad: float,
                                         earth_rate_radps: float) -> np.ndarray:
    """
    Coriolis acceleration a_K = 2 Omega x V in the velocity frame, eq. 3.2-3.5 (m/s^2).

    The equations of motion in the Earth-fixed frame carry -a_K: with z down, the vertical
    component enters V dgamma/dt with a plus sign (the seed's eq. 3.7 subtracts it).
    """
    omega_v = earth_rate_velocity_frame(latitude_rad, flight_path_angle_rad, course_rad,
                                        earth_rate_radps)
    return 2.0 * np.cross(omega_v, np.array([speed_mps, 0.0, 0.0]))


def coriolis_acceleration_closed_form(speed_mps: float, latitude_rad: float,
                                      flight_path_angle_rad: float, course_rad: float,
                                      earth_rate_radps: float) -> np.ndarray:
    """Eq. 3.5 as printed: [0, -2 V Om (cg sphi - cphi cchi sg), 2 V Om cphi schi] (m/s^2)."""
    cg, sg = np.cos(flight_path_angle_rad), np.sin(flight_path_angle_rad)
    cl, sl = np.cos(latitude_rad), np.sin(latitude_rad)
    cc, sc = np.cos(course_rad), np.sin(course_rad)
    return np.array([0.0,
                     -2.0 * speed_mps * earth_rate_radps * (cg * sl - cl * cc * sg),
                     2.0 * speed_mps * earth_rate_radps * cl * sc])
