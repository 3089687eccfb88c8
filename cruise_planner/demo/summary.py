# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The demo's summary: the content of ``summary.json`` and the tables of ``summary.md``.

summary.json holds every number unchanged from the responses (all compared pairs);
summary.md has per case a table of the models and one of the pairs of ``cases.SHOWN_PAIRS``,
and the wind's effect.
"""

import array
import math
import os

from cruise_planner.demo.cases import CASES, MODELS, SHOWN_PAIRS, wind_of

#: Summary fields shown in the table: (key, header, unit conversion, format).
TABLE_COLUMNS = (
    ('flight_time_s', 'flight time [s]', 1.0, '{:.1f}'),
    ('fuel_burned_kg', 'fuel [kg]', 1.0, '{:.1f}'),
    ('ground_distance_m', 'ground distance [km]', 1e-3, '{:.3f}'),
    ('great_circle_distance_m', 'great circle [km]', 1e-3, '{:.3f}'),
    ('arrival_miss_m', 'arrival miss [m]', 1.0, '{:.3f}'),
    ('max_abs_cross_track_m', 'max cross-track [m]', 1.0, '{:.3f}'),
    ('mean_bank_angle_rad', 'mean bank [deg]', 180.0 / math.pi, '{:+.4f}'),
)
COMPARISON_COLUMNS = (
    ('flight_time_difference_s', 'flight time [s]', 1.0, '{:+.2f}'),
    ('fuel_difference_kg', 'fuel [kg]', 1.0, '{:+.2f}'),
    ('arrival_separation_m', 'arrival separation [m]', 1.0, '{:.1f}'),
    ('max_track_separation_m', 'max track separation [m]', 1.0, '{:.1f}'),
    ('max_bank_difference_rad', 'max bank difference [deg]', 180.0 / math.pi, '{:+.4f}'),
)


def message_to_dict(message):
    """Convert a ROS message to JSON-ready dicts, lists and numbers (arrays as lists)."""
    if hasattr(message, 'get_fields_and_field_types'):
        return {name: message_to_dict(getattr(message, name))
                for name in message.get_fields_and_field_types()}
    if isinstance(message, array.array):
        return message.tolist()
    if isinstance(message, (list, tuple)):
        return [message_to_dict(item) for item in message]
    if hasattr(message, 'tolist'):  # numpy arrays and scalars
        return message.tolist()
    return message


def pair_name(comparison):
    """Return the row name of a comparison: ``other - reference``."""
    return f"{comparison['other_model']} - {comparison['reference_model']}"


def summary_data(responses, figures, out_dir, bag_dir, csvs, timings):
    """Build summary.json's content: every number taken unchanged from the responses."""
    cases = {}
    for route_id, response in responses.items():
        models = {}
        for summary in response.summaries:
            entry = message_to_dict(summary)
            entry.pop('header', None)
            entry['mean_bank_deg'] = math.degrees(summary.mean_bank_angle_rad)
            entry['max_abs_bank_deg'] = math.degrees(summary.max_abs_bank_angle_rad)
            models[summary.earth_model] = entry
        comparisons = [message_to_dict(c) for c in response.comparisons]
        for comparison in comparisons:
            comparison['max_bank_difference_deg'] = math.degrees(
                comparison['max_bank_difference_rad'])
        wind = wind_of(route_id)
        cases[route_id] = {'wind_mps': {'x_east': wind[0], 'y_north': wind[1]},
                           'models': models, 'comparisons': comparisons}
    calm, windy = (cases[route_id]['models'] for route_id, _ in CASES)
    wind_effect = {name: {
        'flight_time_difference_s': windy[name]['flight_time_s'] - calm[name]['flight_time_s'],
        'fuel_difference_kg': windy[name]['fuel_burned_kg'] - calm[name]['fuel_burned_kg']}
        for name in calm if name in windy}
    return {'cases': cases, 'wind_effect': wind_effect,
            'wind_case': 'constant westerly jet-stream wind: 40 m/s toward the east '
                         '(wind_mps.x = +40), mostly a headwind on Zagreb-London',
            'shown_pairs': {pair_name({'reference_model': reference, 'other_model': other}):
                            meaning for (reference, other), meaning in SHOWN_PAIRS.items()},
            'files': {'bag': os.path.relpath(bag_dir, out_dir),
                      'csv': [os.path.relpath(p, out_dir) for p in csvs],
                      'figures': [os.path.relpath(p, out_dir) for p in figures]},
            'timings_s': timings}


def _table(rows, columns, first_header):
    header = [first_header] + [title for _, title, _, _ in columns]
    lines = [header] + [[name] + [fmt.format(values[key] * scale)
                                  for key, _, scale, fmt in columns]
                        for name, values in rows]
    widths = [max(len(line[i]) for line in lines) for i in range(len(header))]
    out = ['| ' + ' | '.join(cell.ljust(widths[i]) if i == 0 else cell.rjust(widths[i])
                             for i, cell in enumerate(line)) + ' |' for line in lines]
    out.insert(1, '|' + '|'.join('-' * (w + 1) + (':' if i else '-')
                                 for i, w in enumerate(widths)) + '|')
    return '\n'.join(out)


def summary_markdown(data):
    """summary.md: per case a table per model, the compared pairs; the wind's effect."""
    lines = ['# cruise_planner demo: Zagreb-London through the ROS nodes', '',
             f'Earth models: {", ".join(MODELS)}. The differences compare two pairs:']
    lines += [f'- `{name}`: {meaning}.' for name, meaning in data['shown_pairs'].items()]
    lines.append('')
    for route_id, case in data['cases'].items():
        first = next(iter(case['models'].values()))
        wind = case['wind_mps']
        wind_text = ('no wind' if not wind['x_east'] and not wind['y_north'] else
                     f"constant wind x = {wind['x_east']:+g} m/s (east), "
                     f"y = {wind['y_north']:+g} m/s (north)")
        lines += [f'## {route_id}: {first["aircraft"].upper()}, '
                  f'{first["cruise_altitude_m"]:g} m, Mach {first["mach"]:g}, '
                  f'{first["initial_mass_kg"]:g} kg, {wind_text}', '',
                  _table(case['models'].items(), TABLE_COLUMNS, 'model'), '']
        shown = {pair_name(c): c for c in case['comparisons']}
        rows = [(name, shown[name]) for name in data['shown_pairs'] if name in shown]
        if rows:
            lines += ['Differences between the models (other minus reference):', '',
                      _table(rows, COMPARISON_COLUMNS, 'models'), '']
    lines += ['## Effect of the wind (wind case minus no wind)', '',
              '| model | flight time [s] | fuel [kg] |', '|---|---:|---:|']
    for name, effect in data['wind_effect'].items():
        lines.append(f"| {name} | {effect['flight_time_difference_s']:+.1f} | "
                     f"{effect['fuel_difference_kg']:+.1f} |")
    lines += ['', f"Wind case: {data['wind_case']}.", '',
              'Figures: ' + ', '.join(f'`{p}`' for p in data['files']['figures']), '',
              f"Bag: `{data['files']['bag']}`; CSVs: "
              + ', '.join(f'`{p}`' for p in data['files']['csv']), '']
    return '\n'.join(lines)
