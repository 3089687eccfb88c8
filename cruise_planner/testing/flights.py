# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Flights files for batch tests and benchmarks: random routes of a chosen length, CSV or Parquet.

:func:`random_flights` draws flights whose great circle is between ``min_km`` and ``max_km``
long, starting within a box around a centre (default: Zagreb), with random masses and Mach
numbers in given ranges; every value is a text cell, as in a CSV. :func:`write_flights`
writes rows (mappings of column to text) as CSV or Parquet by the file's suffix. The
destination point is computed on the sphere here (the haversine's inverse), independent of
the package's geodesy.
"""

import csv
import math
from pathlib import Path
import random
from typing import Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

from cruise_planner.testing.reference import SPHERE_RADIUS_M

#: Zagreb's airport, and the box (deg) around it the origins are drawn in.
ZAGREB_DEG = (45.743, 16.069)
ORIGIN_SPREAD_DEG = 3.0


def destination_deg(lat_deg: float, lon_deg: float, course_deg: float, distance_m: float,
                    radius_m: float = SPHERE_RADIUS_M) -> Tuple[float, float]:
    """Return the point at distance_m along the great circle leaving at course_deg (deg)."""
    lat, lon, course = map(math.radians, (lat_deg, lon_deg, course_deg))
    angle = distance_m / radius_m
    lat2 = math.asin(math.sin(lat) * math.cos(angle)
                     + math.cos(lat) * math.sin(angle) * math.cos(course))
    lon2 = lon + math.atan2(math.sin(course) * math.sin(angle) * math.cos(lat),
                            math.cos(angle) - math.sin(lat) * math.sin(lat2))
    return math.degrees(lat2), (math.degrees(lon2) + 180.0) % 360.0 - 180.0


def random_flights(count: int, seed: int, min_km: float = 1200.0, max_km: float = 1500.0,
                   mass_kg: Tuple[float, float] = (260000.0, 320000.0),
                   mach: Tuple[float, float] = (0.86, 0.9),
                   course_deg: Tuple[float, float] = (270.0, 320.0),
                   centre_deg: Tuple[float, float] = ZAGREB_DEG, models: Optional[str] = None,
                   prefix: str = 'F', route_count: Optional[int] = None) -> List[Dict[str, str]]:
    """
    Return count flights (dicts of text cells) with routes min_km..max_km long.

    Initial courses, masses and Mach numbers are drawn uniformly in their ranges (the default
    courses: west to north-west, as Zagreb-London); ``models`` (text) fills earth_models.
    With ``route_count``, that many routes are drawn first and each flight flies one of them,
    as a schedule's flights share their city pairs.
    """
    rng = random.Random(seed)

    def route() -> Tuple[float, float, float, float]:
        lat = centre_deg[0] + rng.uniform(-ORIGIN_SPREAD_DEG, ORIGIN_SPREAD_DEG)
        lon = centre_deg[1] + rng.uniform(-ORIGIN_SPREAD_DEG, ORIGIN_SPREAD_DEG)
        return (lat, lon) + destination_deg(lat, lon, rng.uniform(*course_deg),
                                            rng.uniform(min_km, max_km) * 1000.0)
    routes = [route() for _ in range(route_count)] if route_count else None
    flights = []
    for index in range(count):
        lat, lon, to_lat, to_lon = rng.choice(routes) if routes else route()
        row = {'flight_id': f'{prefix}{index:06d}', 'origin': f'{lat:.5f},{lon:.5f}',
               'destination': f'{to_lat:.5f},{to_lon:.5f}',
               'mass_kg': f'{rng.uniform(*mass_kg):.1f}', 'mach': f'{rng.uniform(*mach):.4f}'}
        if models is not None:
            row['earth_models'] = models
        flights.append(row)
    return flights


def write_flights(path: Union[str, Path], rows: Sequence[Mapping[str, object]],
                  columns: Optional[Iterable[str]] = None) -> Path:
    """
    Write rows (mappings of column to text) to a .csv or .parquet file; return the path.

    ``columns`` (default: every key of the rows) are the columns written, in order.
    """
    path = Path(path)
    columns = list(columns or dict.fromkeys(name for row in rows for name in row))
    if path.suffix == '.parquet':
        import pyarrow as pa
        import pyarrow.parquet as pq
        table = pa.table({name: pa.array([row.get(name) for row in rows], pa.string())
                          for name in columns})
        pq.write_table(table, path)
        return path
    with path.open('w', newline='', encoding='utf-8') as stream:
        writer = csv.DictWriter(stream, fieldnames=columns, restval='', extrasaction='ignore')
        writer.writeheader()
        writer.writerows(rows)
    return path
