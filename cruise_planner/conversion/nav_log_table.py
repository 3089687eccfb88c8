# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The navigation log as a readable fixed-width table (the command line, the demo).

:func:`format_nav_log` takes one model's log: ``physics.navlog.NavLogEntry`` objects or their
JSON form (``plan --json``'s ``models.<model>.nav_log``); a NavLog message's legs convert with
``conversion.plot_data.nav_log_from_message``. With the legs' airways (given, or the JSON form's
``airway``) an ``airway`` column follows ``to`` (DCT for a direct leg). ``FL`` is the leg's
commanded altitude as a flight level (its ISA pressure altitude, ``physics.flight_levels``).
"""

import math
from typing import Iterable, Optional, Sequence

from cruise_planner.physics.flight_levels import altitude_flight_level
from cruise_planner.physics.flight_levels import flight_level_text

#: (header, key of the JSON form, format) of each column.
COLUMNS = (
    ('from', 'from', '{}'), ('to', 'to', '{}'),
    ('dist [km]', 'distance_m', lambda v: f'{v / 1000:.1f}'),
    ('course [deg]', 'initial_course_deg', '{:.1f}'),
    ('alt [m]', 'altitude_m', '{:.0f}'),
    ('FL', 'altitude_m', lambda v: flight_level_text(altitude_flight_level(v))),
    ('Mach', 'mach', '{:.3f}'),
    ('time [min]', 'time_s', lambda v: f'{v / 60:.1f}'),
    ('elapsed [min]', 'elapsed_s', lambda v: f'{v / 60:.1f}'),
    ('fuel [kg]', 'fuel_kg', '{:.0f}'), ('total [kg]', 'fuel_total_kg', '{:.0f}'),
    ('mass [kg]', 'mass_end_kg', '{:.0f}'), ('GS [m/s]', 'mean_ground_speed_mps', '{:.1f}'),
    ('wind [m/s]', 'mean_wind_component_mps', '{:+.1f}'),
    ('passed [m]', 'passed_within_m', '{:.0f}'),
)


def _mapping(entry):
    return entry if isinstance(entry, dict) else entry.as_dict()


def _cell(form, value):
    if callable(form):
        return form(value)
    if isinstance(value, float) and not math.isfinite(value):
        return '-'
    return form.format(value)


def format_nav_log(entries: Iterable, airways: Optional[Sequence[str]] = None) -> str:
    """Return the navigation log of one model as a table: a header row, one row per leg."""
    legs = [_mapping(entry) for entry in entries]
    if airways is None and legs and all('airway' in leg for leg in legs):
        airways = [leg['airway'] for leg in legs]
    columns: tuple = COLUMNS
    if airways is not None:
        legs = [dict(leg, airway=airway or 'DCT') for leg, airway in zip(legs, airways)]
        columns = COLUMNS[:2] + (('airway', 'airway', '{}'),) + COLUMNS[2:]
    rows = [tuple(header for header, _, _ in columns)]
    for data in legs:
        rows.append(tuple(_cell(form, data[key]) for _, key, form in columns))
    widths = [max(len(row[i]) for row in rows) for i in range(len(columns))]
    text_columns = 3 if airways is not None else 2
    return '\n'.join('  '.join(cell.ljust(width) if index < text_columns else cell.rjust(width)
                               for index, (cell, width) in enumerate(zip(row, widths))).rstrip()
                     for row in rows)
