# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The measured table of docs/performance.md (bench/performance_page.py) from fake results.

The results are made up, shaped as ``bench/run_all.py`` stores them in out/bench/results.json
(its own ``targets_of`` computes the targets), so no benchmark runs here.
"""

from pathlib import Path

from cruise_planner.testing.modules import import_beside
import pytest

BENCH_DIR = Path(__file__).resolve().parents[1] / 'bench'


@pytest.fixture(scope='module')
def page():
    return import_beside(BENCH_DIR / 'benchlib.py', 'performance_page')


@pytest.fixture(scope='module')
def run_all():
    import_beside(BENCH_DIR / 'benchlib.py', 'benchlib')
    import_beside(BENCH_DIR / 'benchlib.py', 'performance_page')
    return import_beside(BENCH_DIR / 'benchlib.py', 'run_all')


def stats(median, low=None, high=None):
    return {'median': median, 'min': median * 0.9 if low is None else low,
            'max': median * 1.2 if high is None else high, 'n': 10}


def errors(arrival_m, time_s, fuel_kg):
    return {'arrival_m': arrival_m, 'flight_time_s': time_s, 'fuel_kg': fuel_kg}


def fake_results():
    """Return results of every bench script with made-up figures (no targets yet)."""
    both = {'flat': stats(0.8), 'rotating_sphere': stats(0.9), 'both': stats(1.77, 1.69, 2.44)}
    routes = {name: {'length_km': km, 'ms_per_1000_km': stats(per_km),
                     'integration_ms_per_1000_km': stats(per_km / 2)}
              for name, km, per_km in (('rome_milan', 511.0, 2.13),
                                       ('athens_sydney', 15307.0, 0.98))}
    optimal = {'whole_ms': stats(27.3), 'search_ms': stats(14.2), 'track_flight_ms': stats(7.7),
               'great_circle_flight_ms': stats(3.9), 'saving_s': 837.0}
    return {
        'machine': {'nproc': 2, 'cpu_model': 'Test CPU', 'python': '3.11.7', 'numba': '0.68.1',
                    'load_average_at_start': [1.5, 1.0, 1.0],
                    'load_average_at_end': [2.6, 1.0, 1.0]},
        'durations_s': {'bench_inprocess': 5.0, 'bench_batch_dask': 170.0, 'total': 280.4},
        'bench_inprocess': {'plan_ms': both},
        'bench_service': {'round_trip_ms': {'both': stats(6.65, 5.78, 10.2)},
                          'serialization_share_pct': 3.4},
        'bench_seed': {'seed_ms': {'both': stats(209.0)},
                       'speedup': {'flat': 116.0, 'rotating_sphere': 131.0, 'both': 117.0},
                       'speedup_integration_only': 184.0,
                       'interpreted_kernels_ms': {'both': stats(1052.0)},
                       'interpreted_speedup': {'both': 591.0}},
        'bench_accuracy': {'models': {'flat': {'planner': errors(0.011, 1.5e-7, 1.2e-3),
                                               'seed_method': errors(1e-7, 0.0, 0.0)}}},
        'bench_scaling': {'routes': routes, 'per_1000_km_spread_pct': 117.0,
                          'fit': {'fixed_ms': 0.59, 'ms_per_1000_km': 0.94}},
        'bench_batch': {'parallel_plans_per_s': stats(411.0), 'single_plans_per_s': stats(204.0),
                        'parallel_over_single': 2.02, 'cpu_ms_per_plan': 4.86},
        'bench_memory': {'idle_rss_mb': 226.0, 'peak_rss_mb': stats(408.0)},
        'bench_earth_models': {'routes': {'zagreb_london': {
            'plan_ms': {'rotating_ellipsoid': stats(1.42), 'rotating_sphere': stats(0.98)},
            'ratio': 1.45}}, 'worst_ratio': 1.45},
        'bench_aircraft': {
            'same_flight': {'ratio_to_b747': {'a320': 1.07, 'b744': 1.09}},
            'typical_cruise': {'ratio_to_b747': {'a320': 1.21, 'b744': 1.11}},
            'worst_ratio': 1.09},
        'bench_weather': {
            'jet_stream': {'plan_ms': {'weather_field': stats(2.24),
                                       'constant_wind': stats(1.72)},
                           'plan_ratio': 1.30, 'integration_ratio': 1.36},
            'global': {'read_s': {'grib2': stats(2.3), 'netcdf': stats(0.8)}, 'loads': 1,
                       'cached_request_ms': stats(2.4)}},
        'bench_routes': {'plan_ms': {'route': stats(6.11), 'direct': stats(4.35)},
                         'ratio': 1.41},
        'bench_airways': {'points': 132370, 'segments': 76645,
                          'load_from_cache_s': stats(0.09), 'load_from_files_s': stats(2.27),
                          'search_ms': {'LDZA-EGLL': stats(4.2), 'LFPG-LEMD': stats(4.1)},
                          'searched': {'LDZA-EGLL': {'nodes_expanded': 94},
                                       'LFPG-LEMD': {'nodes_expanded': 46}},
                          'worst_search_ms': 4.2, 'route_string_tokens': 20,
                          'expand_ms': stats(1.06),
                          'plan_ms': {'route_string': stats(5.78), 'waypoints': stats(4.58)},
                          'plan_ratio': 1.26},
        'bench_batch_dask': {
            'throughput': {'plans_per_s_2_workers': stats(2002.0, 1977.0, 2020.0),
                           'plans_per_s_1_worker': stats(1024.0),
                           'worker_cores_2_workers': stats(1.89),
                           'worker_cores_1_worker': stats(1.04),
                           'plans_per_worker_cpu_s': stats(1016.0)},
            'scaling_1_to_2': 1.96, 'peak_rss_mb': 912.0, 'peak_rss_growth_pct': 1.4,
            'memory': {'100000': {'peak_rss_mb': 912.0}, '20000': {'peak_rss_mb': 900.0}}},
        'bench_optimal': {'directions': {'eastbound': optimal, 'westbound': optimal},
                          'worst_total_ms': 27.3,
                          'opentop_s': {'b744_new_york_london': {'fixed': 48.0,
                                                                 'free': 304.0}}},
        'bench_whole_flight': {
            'plan': {'plan_ms': {'complete': stats(21.0), 'cruise': stats(3.5)}, 'ratio': 6.0,
                     'mass_iterations': 3, 'aircraft': 'a320'},
            'batch': {'plans_per_s': {'complete': stats(40.0), 'cruise': stats(2000.0)},
                      'ratio': 0.02, 'flights': {'complete': 40, 'cruise': 1000}}},
        'bench_batch_unique': {
            'schedule': {'flights': 20000, 'model_plans': 30000,
                         'length_km': {'mean': 5200.0}},
            'throughput': {'plans_per_s_arrays': stats(5600.0, 5500.0, 5700.0),
                           'plans_per_s_per_row': stats(1400.0),
                           'start_s_arrays': stats(7.5)},
            'throughput_ratio': 4.0,
            'python_ms_per_flight': {'arrays': stats(0.04, 0.035, 0.045),
                                     'per_row': stats(0.6), 'flights': 1000},
            'python_ratio': 15.0,
            'python_ms_per_flight_with_ellipsoid': {'arrays': 0.15, 'per_row': 0.7},
            'single_plan': {'plan_ms': stats(2.2), 'integration_ms': stats(1.5),
                            'python_around_ms': stats(0.7)}},
        'bench_recording': {'messages_per_split': 6, 'split_bytes': 105_000,
                            'split_ms_first': stats(18.4), 'split_ms_at_size': stats(45.1),
                            'splits_in_bag': 500, 'metadata_rewrite_ms_at_size': stats(19.2),
                            'csv_ms_per_trajectory': stats(3.2)},
        'bench_vertical': {'route_km': 6190.4, 'aircraft': 'b744', 'cost_index': None,
                           'plan_ms': {'whole': stats(450.0, 400.0, 500.0),
                                       'fixed_level_plan': stats(80.0)},
                           'levels': [350, 370, 390], 'cost_kg': 73500.0,
                           'fixed_cost_kg': 81900.0},
        'bench_viewer': {'round_trip_ms_without_viewer': stats(12.5),
                         'round_trip_ms_with_viewer': stats(13.0),
                         'publication_added_ms': 0.5,
                         'client_after_ros_subscriber_ms': stats(5.4),
                         'viewer_forward_and_websocket_ms': stats(1.4),
                         'viewer_rss_mb': 91.0, 'viewer_peak_rss_mb': 92.0},
        'bench_integrators': {
            'cases': {'zagreb_london flat': {
                'integration_ms': {'rk4': stats(0.5), 'dp54': stats(0.1)},
                'evaluations': {'rk4': 680, 'dp54': 90}, 'time_ratio': 5.0,
                'evaluation_ratio': 7.6}},
            'least_time_ratio': 5.0, 'least_evaluation_ratio': 7.6,
            'rhs_ns': {'evaluate': stats(600.0), 'derivative': stats(520.0)}},
        'bench_lifecycle': {'transition_ms': {'configure': stats(22.4, 16.3, 98.5),
                                              'activate': stats(3.2)},
                            'goal_rejected_ms': stats(5.3, 3.2, 8.1),
                            'busy_answer_ms': stats(4.4),
                            'deactivate_with_a_running_plan_s': 0.98,
                            'running_plan_status': 4},
    }


def rows_of(table):
    """Return {key: [cells]} of the table's body rows."""
    rows = {}
    for line in table.splitlines():
        cells = [cell.strip() for cell in line.strip('|').split('|')]
        if line.startswith('| ') and cells[0] not in ('#', '---'):
            rows[cells[0]] = cells[1:]
    return rows


@pytest.fixture(scope='module')
def results(run_all):
    results = fake_results()
    results['targets'] = run_all.targets_of(results)
    return results


def test_every_row_is_rendered_with_its_figures_target_and_verdict(page, results):
    table = page.measured_table(results)
    rows = rows_of(table)
    assert list(rows) == list(page.ROWS)
    assert table.startswith('One `make bench` run (4 min 40 s; the longest script '
                            'bench_batch_dask 170 s) on 2 × Test CPU (nproc 2), Python 3.11.7, '
                            'numba 0.68.1, load average 1.5 at the start and 2.6 at the end:')
    what, measured, target, verdict = rows['1']
    assert what == 'in-process plan, both models, Zagreb-London'
    assert measured == '0.80 / 0.90 / **1.77 ms** (1.69-2.44)'
    assert (target, verdict) == ('≤ 5 ms', 'met')
    assert rows['2'][1] == '**6.65 ms** (5.78-10.2); (de)serialisation 3.4 %'
    assert rows['3a'][1].startswith('209.0 ms: planner **117×** faster (116× flat, 131×')
    assert rows['3a'][2:] == ['≥ 200×', 'missed']
    assert rows['3b'][1] == 'planner **11 mm**, 0.15 µs, 1.2 g; seed method 0.1 µm'
    assert rows['5'][1].startswith('511 → 15,307 km: 2.13 → 0.98 ms; fit: 0.59 ms fixed')
    assert rows['8'][1] == 'Zagreb-London 1.42 / 0.98 ms = **1.45×**'
    assert rows['9'][1] == ('the same flight: 1.07-**1.09×** (b744); each at its own cruise: '
                            '1.11-**1.21×** (a320)')
    assert rows['10b'][1:] == ['GRIB2 2.3 s, NetCDF 0.8 s; **loaded once**, later requests '
                               '2.4 ms', '≤ 1', 'met']
    assert rows['12a'][1].startswith('**2,002 plans/s** (1,977-2,020; the workers got 1.89')
    assert rows['12a'][2:] == ['≥ 2,000 plans/s', 'met']
    assert rows['12b'][1:3] == ['**912 MB** (20,000 flights: 900 MB, +1.4 %)', '≤ 2,048 MB']
    assert 'B744 New York-London 48 s fixed, 304 s free' in rows['13'][1]
    assert rows['14a'][1:] == ['**0.09 s** (0.08-0.11); 132,370 points, 76,645 airway segments',
                               '≤ 1 s', 'met']
    assert rows['14c'][1:3] == ['LDZA-EGLL 4.2, LFPG-LEMD 4.1 ms: **4.2 ms**', '≤ 50 ms']
    assert rows['14e'][1:] == ['5.78 / 4.58 ms = **1.26×**', '≤ 1.5×', 'met']
    assert rows['22a'][1:] == ['21.00 / 3.50 ms = **6.00×** (3 mass iterations, each flying '
                               'the trip and the alternate)', '≤ 4×', 'missed']
    assert rows['22b'][2:] == ['≥ 0.5×', 'missed']
    assert rows['23'][1:] == ["**450 ms** (400-500; the fixed level's plan for the comparison "
                              '80 ms of it); B744 6,190 km: FL350-FL370-FL390, 73,500 kg, '
                              '8,400 kg less than the fixed level', '≤ 300 ms', 'missed']
    assert rows['26a'][1:] == ['zagreb_london flat: 0.500 / 0.100 ms = 5.00×, right-hand sides '
                               '680 / 90; worst **5.00×**', '≥ 5×', 'met']
    assert rows['26b'][1:] == ['**520 ns** (468-624); guidance.evaluate (with the aux outputs) '
                               '600 ns', '≤ 1,000 ns', 'met']
    assert rows['26c'][1:] == ['**5,600 plans/s** (5,500-5,700; 30,000 model plans, 5,200 km '
                               'mean) = 4.00× the per-row path (1,400 plans/s, same run); '
                               'start-up 7.5 s apart', '≥ 5,000 plans/s', 'met']
    assert rows['26d'][1:] == ['**0.040 ms** (0.035-0.045); one by one 0.600 ms (15.00×); with '
                               'a seventh of the flights on the rotating ellipsoid 0.150 ms',
                               '≤ 0.1 ms', 'met']
    assert rows['26e'][2:] == ['≤ 0.4 ms', 'missed']
    assert rows['V'][1:] == ['13.00 / 12.50 ms: **0.50 ms** added; a Foxglove client gets the '
                             "first Trajectory 5.40 ms after a ROS subscriber (the viewer's "
                             'forward and WebSocket hop 1.40 ms of it); RSS 91 MB, peak 92 MB',
                             '≤ 1 ms', 'met']
    assert rows['R'][2:] == ['—', 'no target']
    assert rows['R'][1].startswith('a split of one plan (6 messages, 105 kB) 18.4 ms')
    assert rows['L'][1].endswith('when the plan had finished (it succeeded)')
    assert 'not measured' not in table


def test_a_benchmark_missing_from_the_results_reads_not_measured(page, results):
    partial = {key: value for key, value in results.items()
               if key in ('bench_inprocess', 'targets')}
    rows = rows_of(page.measured_table(partial))
    assert rows['1'][1:] == ['0.80 / 0.90 / **1.77 ms** (1.69-2.44)', '≤ 5 ms', 'met']
    assert rows['2'][1:] == ['not measured', '≤ 15 ms', '']
    assert rows['L'][1:] == ['not measured', '—', 'no target']
    assert page.measured_table({}).startswith('One `make bench` run:')


def test_the_table_replaces_only_the_text_between_the_markers(page, results, tmp_path):
    head = '# Performance\n\nHow it is measured.\n\n'
    tail = '\n\nWhat bounds the missed ones.\n'
    path = tmp_path / 'performance.md'
    path.write_text(f'{head}{page.BEGIN}\nan old table\n{page.END}{tail}', encoding='utf-8')
    page.write_page(results, path)
    text = path.read_text(encoding='utf-8')
    table = page.measured_table(results)
    assert text == f'{head}{page.BEGIN}\n{table}{page.END}{tail}'
    page.write_page(results, path)
    assert path.read_text(encoding='utf-8') == text
    with pytest.raises(ValueError, match='bench:begin'):
        page.replace_block('no markers here', table)
