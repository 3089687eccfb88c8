# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
A schedule of unique random city pairs between real airports, as a flights file's rows.

:func:`unique_city_pairs` draws, with a seeded RNG, pairs of airports of airportsdata's IATA
table (each also has an ICAO code), every unordered pair at most once, whose great circle
(the haversine on the 6371 km sphere, independent of the package's geodesy) is
``min_km``-``max_km`` long. Each flight gets an aircraft type that can fly that far (the seed
B747 and OpenAP's types, :data:`TYPE_RANGE_KM`), a take-off mass that carries the fuel, and
one of :data:`MODEL_MIXES` as its Earth models; its ends are written as IATA codes, ICAO codes
or ``LAT,LON`` text in turn, so that a schedule exercises every way of naming a point. Every
cell is text, as in a CSV. The benchmarks (``bench/bench_batch_unique.py``) and the batch
tests use it.
"""

import random
from typing import Dict, List, Optional, Sequence, Tuple

from cruise_planner.airports import IATA_CODE
from cruise_planner.airports import ICAO_CODE
from cruise_planner.physics.earth_models import earth_model
from cruise_planner.testing.reference import haversine_m

#: Range (km) of each type at its reference mass (OEW + 0.4 (MTOW - OEW)) and typical
#: cruise, rotating sphere, calm ISA: the longest multiple of 500 km planned without running
#: out of fuel (measured with ``cruise-planner plan``; the c550 cannot cruise at its typical
#: level and is left out).
TYPE_RANGE_KM = {
    'b747': 7000, 'a20n': 8500, 'a319': 5500, 'a320': 5000, 'a321': 5500, 'a332': 7500,
    'a333': 8500, 'a343': 7500, 'a359': 7000, 'a388': 9500, 'b38m': 6500, 'b734': 5500,
    'b737': 5000, 'b738': 5500, 'b739': 6000, 'b744': 7000, 'b748': 7500, 'b752': 5000,
    'b772': 5500, 'b77w': 6500, 'b788': 8500, 'b789': 7000, 'e190': 4000, 'e195': 4000,
    'e75l': 3500, 'glf6': 6000}
#: The fraction of (MTOW - OEW) a flight of d km carries as fuel and payload:
#: BASE_FRACTION + RANGE_SLOPE d / range; a type is used up to MAX_FRACTION, or the lower
#: limit of THRUST_FRACTION, above which its thrust does not hold CRUISE_ALTITUDE_M at its
#: typical Mach (measured as TYPE_RANGE_KM).
BASE_FRACTION = 0.15
RANGE_SLOPE = 0.55
MAX_FRACTION = 0.95
THRUST_FRACTION = {'a332': 0.9, 'a333': 0.8, 'a343': 0.7, 'a359': 0.58, 'a388': 0.65,
                   'b748': 0.9, 'b772': 0.55, 'b788': 0.8, 'b789': 0.85}
#: Every flight's cruise altitude, m (10000 m: the heavy flights' thrust suffices there).
CRUISE_ALTITUDE_M = 10000.0
#: Earth models of a flight, drawn in turn; a mix with the flat model only for a flight of at
#: most FLAT_MAX_KM between latitudes within FLAT_MAX_LATITUDE_DEG (its rhumb line flown on
#: the sphere must stay clear of the poles), the others' next in the list otherwise.
MODEL_MIXES = ('rotating_sphere', 'flat,rotating_sphere', 'sphere', 'flat',
               'sphere,rotating_sphere', 'rotating_ellipsoid', 'flat,sphere,rotating_sphere')
FLAT_MAX_KM = 3000.0
FLAT_MAX_LATITUDE_DEG = 55.0
#: How the ends are written, drawn in turn.
END_FORMS = ('iata', 'icao', 'coordinates')


def _airports():
    import airportsdata
    table = airportsdata.load('IATA')
    return [entry for code, entry in sorted(table.items())
            if IATA_CODE.match(code) and ICAO_CODE.match(entry['icao'])]


def _end(entry, form):
    if form == 'iata':
        return entry['iata']
    if form == 'icao':
        return entry['icao']
    return f'{entry["lat"]:.5f},{entry["lon"]:.5f}'


def _masses_kg():
    # OEW and MTOW of each type of the fleet.
    from cruise_planner import fleet
    masses = {}
    for name in TYPE_RANGE_KM:
        aircraft = fleet.aircraft_named(name)
        masses[name] = (aircraft.operating_empty_mass_kg, aircraft.maximum_takeoff_mass_kg)
    return masses


def _types_for(distance_km):
    return [name for name, range_km in TYPE_RANGE_KM.items()
            if BASE_FRACTION + RANGE_SLOPE * distance_km / range_km
            <= THRUST_FRACTION.get(name, MAX_FRACTION)]


def unique_city_pairs(count: int, seed: int, min_km: float = 500.0, max_km: float = 12000.0,
                      models: Sequence[str] = MODEL_MIXES, prefix: str = 'U',
                      latitude_limit_deg: Optional[float] = 70.0) -> List[Dict[str, str]]:
    """
    Return count flights between distinct airport pairs (dicts of text cells).

    Columns: flight_id, origin, destination, aircraft, cruise_altitude_m, mass_kg,
    earth_models. Airports above
    ``latitude_limit_deg`` (absolute) are not drawn (the flat model's validation refuses the
    polar routes; None: any).
    """
    rng = random.Random(seed)
    airports = [entry for entry in _airports()
                if latitude_limit_deg is None or abs(entry['lat']) <= latitude_limit_deg]
    masses = _masses_kg()
    seen = set()
    flights: List[Dict[str, str]] = []
    while len(flights) < count:
        a, b = rng.sample(airports, 2)
        key = tuple(sorted((a['iata'], b['iata'])))
        if key in seen:
            continue
        distance_km = haversine_m(a['lat'], a['lon'], b['lat'], b['lon']) / 1000.0
        types = _types_for(distance_km)
        if not (min_km <= distance_km <= max_km) or not types:
            continue
        seen.add(key)
        name = rng.choice(types)
        empty_kg, mtow_kg = masses[name]
        fraction = BASE_FRACTION + RANGE_SLOPE * distance_km / TYPE_RANGE_KM[name]
        index = len(flights)
        mix = index % len(models)
        flat_ok = (distance_km <= FLAT_MAX_KM
                   and max(abs(a['lat']), abs(b['lat'])) <= FLAT_MAX_LATITUDE_DEG)
        while not flat_ok and any(earth_model(name).plane for name in models[mix].split(',')):
            mix = (mix + 1) % len(models)
        flights.append({
            'flight_id': f'{prefix}{index:06d}',
            'origin': _end(a, END_FORMS[index % len(END_FORMS)]),
            'destination': _end(b, END_FORMS[(index // len(END_FORMS)) % len(END_FORMS)]),
            'aircraft': name, 'cruise_altitude_m': f'{CRUISE_ALTITUDE_M:.0f}',
            'mass_kg': f'{empty_kg + fraction * (mtow_kg - empty_kg):.1f}',
            'earth_models': models[mix]})
    return flights


def lengths_km(flights: Sequence[Dict[str, str]]) -> Tuple[float, float, float]:
    """Return (mean, min, max) great-circle length (km) of a schedule's flights."""
    import airportsdata
    tables = {'iata': airportsdata.load('IATA'), 'icao': airportsdata.load('ICAO')}

    def position(text):
        if ',' in text:
            lat, lon = text.split(',')
            return float(lat), float(lon)
        entry = tables['iata' if len(text) == 3 else 'icao'][text]
        return entry['lat'], entry['lon']
    lengths = [haversine_m(*position(f['origin']), *position(f['destination'])) / 1000.0
               for f in flights]
    return sum(lengths) / len(lengths), min(lengths), max(lengths)
