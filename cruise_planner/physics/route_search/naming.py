# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The names of a searched track's waypoints: ICAO field-15 coordinates (``4738N04512W``).

Parsing these names is ``cruise_planner.points``' (the command line's points); the naming is
here because the physics names the waypoints it finds and imports nothing above it.
"""


def waypoint_name(latitude_deg: float, longitude_deg: float) -> str:
    """Return a position's name in ICAO field-15 degrees and minutes: ``4738N04512W``."""
    lat_min = round(abs(latitude_deg) * 60.0)
    lon_min = round(abs(longitude_deg) * 60.0) % (360 * 60)
    return (f'{lat_min // 60:02d}{lat_min % 60:02d}{"N" if latitude_deg >= 0 else "S"}'
            f'{lon_min // 60:03d}{lon_min % 60:02d}{"E" if longitude_deg >= 0 else "W"}')
