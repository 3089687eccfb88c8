# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Run every benchmark, write out/bench/results.json and print one table and the targets.

Each bench script runs in its own process, one after the other (so that they do not disturb
each other, and the ROS ones get a fresh rclpy), and writes out/bench/<script>.json; this
collects them. Where a target is missed, the script has profiled its workload: the profile
is printed under the table (and stored in the JSON). The measured table of
docs/performance.md is then rewritten from the results (``performance_page``). ``make bench``
runs this.
"""

import json
import os
import platform
import subprocess
import sys
import time

import benchlib
import performance_page

SCRIPTS = ('bench_inprocess', 'bench_seed', 'bench_accuracy', 'bench_scaling',
           'bench_service', 'bench_memory', 'bench_batch', 'bench_recording',
           'bench_earth_models', 'bench_aircraft', 'bench_weather', 'bench_lifecycle',
           'bench_routes', 'bench_batch_dask', 'bench_optimal', 'bench_airways',
           'bench_whole_flight', 'bench_viewer', 'bench_integrators',
           'bench_batch_unique', 'bench_vertical')


def machine():
    """Return what the figures were measured on."""
    model = 'unknown'
    try:
        with open('/proc/cpuinfo', encoding='utf-8') as stream:
            for line in stream:
                if line.startswith('model name'):
                    model = line.split(':', 1)[1].strip()
                    break
    except OSError:
        pass
    import numba
    return {'nproc': os.cpu_count(), 'cpu_model': model, 'python': platform.python_version(),
            'numba': numba.__version__, 'kernel': platform.release(),
            'load_average_at_start': os.getloadavg()}


#: Seconds a script may take (TIMEOUT_S unless named): the unique schedule's four batches of
#: 20,000 flights on a LocalCluster each take minutes on a busy 2-core machine.
TIMEOUT_S = 600
TIMEOUTS_S = {'bench_batch_unique': 1800}


def run_script(name):
    """Run bench/<name>.py in its own process; return (its results, seconds)."""
    path = benchlib.OUT_DIR / f'{name}.json'
    if path.exists():
        path.unlink()
    started = time.monotonic()
    print(f'running {name} ...', flush=True)
    subprocess.run([sys.executable, str(benchlib.ROOT / 'bench' / f'{name}.py'),
                    '--json', str(path)], check=True, cwd=benchlib.ROOT,
                   timeout=TIMEOUTS_S.get(name, TIMEOUT_S))
    return json.loads(path.read_text()), time.monotonic() - started


def _fmt(value):
    if isinstance(value, str):
        return value
    if value == 0:
        return '0'
    magnitude = abs(value)
    if magnitude >= 1000:
        return f'{value:,.0f}'
    if magnitude >= 10:
        return f'{value:.1f}'
    if magnitude >= 0.01:
        return f'{value:.3g}' if magnitude < 1 else f'{value:.2f}'
    return f'{value:.1e}'


def _triple(*values):
    return ', '.join(_fmt(v) for v in values)


def table_rows(r):
    """Return the rows (id, quantity, median, min, max, unit) of the results r."""
    rows = []

    def figure(key, label, stats, unit):
        rows.append((key, label, stats['median'], stats['min'], stats['max'], unit))

    def single(key, label, value, unit):
        rows.append((key, label, value, '', '', unit))

    names = (('flat', 'flat'), ('rotating_sphere', 'rotating sphere'), ('both', 'both models'))
    p = r['bench_inprocess']
    for case, label in names:
        figure('1', f'in-process plan, {label}', p['plan_ms'][case], 'ms')
    s = r['bench_service']
    for case, label in names:
        figure('2', f'service round trip, {label}', s['round_trip_ms'][case], 'ms')
    figure('2', '  node callback (its log), both', s['node_callback_ms']['both'], 'ms')
    figure('2', '  round trip - callback, both', s['outside_callback_ms']['both'], 'ms')
    figure('2', '  serialize response (client)', s['serialize_ms'], 'ms')
    figure('2', '  deserialize response (client)', s['deserialize_ms'], 'ms')
    single('2', '  (de)serialisation share of round trip', s['serialization_share_pct'], '%')
    single('2', '  response size, both', s['response_bytes'], 'B')
    d = r['bench_seed']
    for case, label in names:
        figure('3', f'seed method (scalar RK4 1 s), {label}', d['seed_ms'][case], 'ms')
    for case, label in names:
        figure('3', f'  planner, same run, {label}', d['planner_ms'][case], 'ms')
    for case, label in names:
        single('3', f'  speed-up over seed, {label}', d['speedup'][case], 'x')
    figure('3', '  planner integration alone, both', d['planner_integration_only_ms'], 'ms')
    single('3', '    its share of the plan time', d['integration_share_of_plan_pct'], '%')
    single('3', '    speed-up over seed of it alone', d['speedup_integration_only'], 'x')
    figure('3', 'ctx: package kernels interpreted, both', d['interpreted_kernels_ms']['both'],
           'ms')
    single('3', 'ctx:   speed-up over them, both', d['interpreted_speedup']['both'], 'x')
    figure('3', 'ctx: planner at rk4_max_step_s 30, both', d['planner_30s_step_ms'], 'ms')
    single('3', 'ctx:   speed-up over seed, both', d['speedup_30s_step'], 'x')
    for model, diff in d['seed_minus_planner'].items():
        single('3', f'  seed - planner, {model} (arrival m, time s, fuel kg)',
               _triple(diff['arrival_m'], diff['flight_time_s'], diff['fuel_kg']), '')
    a = r['bench_accuracy']
    for model, m in a['models'].items():
        single('4', f'converged run {model}: rtol', m['converged_rtol'], '')
        for who in ('planner', 'seed_method', 'planner_30s_step'):
            e = m[who]
            single('4', f'  {who} error (arrival m, time s, fuel kg)',
                   _triple(e['arrival_m'], e['flight_time_s'], e['fuel_kg']), '')
    c = r['bench_scaling']
    for name, route in c['routes'].items():
        km = route['length_km']
        figure('5', f'{name} {km:,.0f} km: plan', route['plan_ms'], 'ms')
        figure('5', '  per 1000 km', route['ms_per_1000_km'], 'ms')
        figure('5', '  integration alone, per 1000 km', route['integration_ms_per_1000_km'],
               'ms')
        single('5', '  samples per model, Trajectory message bytes (both)',
               f'{route["samples_per_model"][0]}, {route["message_bytes"]:,}', '')
    single('5', 'spread of per-1000-km cost (max/min - 1)', c['per_1000_km_spread_pct'], '%')
    single('5', 'spread of it, integration alone', c['integration_per_1000_km_spread_pct'], '%')
    single('5', 'fit: fixed cost per plan', c['fit']['fixed_ms'], 'ms')
    single('5', 'fit: cost per 1000 km', c['fit']['ms_per_1000_km'], 'ms')
    b = r['bench_batch']
    figure('6', f'batch {b["plans"]} pairs, {b["workers"]} workers', b['parallel_plans_per_s'],
           'plans/s')
    figure('6', 'batch, single process', b['single_plans_per_s'], 'plans/s')
    single('6', '  parallel / single', b['parallel_over_single'], 'x')
    single('6', '  CPU cores obtained, parallel runs', b['cores_obtained_parallel'], '')
    single('6', '  CPU cores obtained, single runs', b['cores_obtained_single'], '')
    single('6', '  CPU time per plan (workers)', b['cpu_ms_per_plan'], 'ms')
    m = r['bench_memory']
    single('7', 'planner_node idle RSS (after start-up)', m['idle_rss_mb'], 'MB')
    figure('7', f'planner_node peak RSS, {m["length_km"]:,.0f} km at 1 s', m['peak_rss_mb'],
           'MB')
    single('7', '  RSS after each call', ', '.join(f'{v:.0f}' for v in m['rss_after_call_mb']),
           'MB')
    if 'import_floor_rss_mb' in m:
        single('7', '  import floor (fresh interpreter)', m['import_floor_rss_mb'], 'MB')
        single('7', '  traced Python peak, plan+fill+serialize',
               m['traced_python_peak_mb']['plan_fill_serialize'], 'MB')
    v = r.get('bench_viewer')
    if v is not None:
        single('V', 'viewer_node: service round trip added (publication)',
               v['publication_added_ms'], 'ms')
        figure('V', '  Foxglove client after a ROS subscriber, first Trajectory',
               v['client_after_ros_subscriber_ms'], 'ms')
        figure('V', '    of which the viewer forward and WebSocket hop',
               v['viewer_forward_and_websocket_ms'], 'ms')
        single('V', '  viewer_node RSS after the plans, peak',
               f'{v["viewer_rss_mb"]:.0f}, {v["viewer_peak_rss_mb"]:.0f}', 'MB')
    g = r['bench_recording']
    figure('R', 'bag split of one plan (6 messages), first splits', g['split_ms_first'], 'ms')
    figure('R', f'  the same with {g["splits_in_bag"]} splits in the bag',
           g['split_ms_at_size'], 'ms')
    figure('R', '  metadata.yaml rewrite alone at that size', g['metadata_rewrite_ms_at_size'],
           'ms')
    single('R', '  bytes per split, metadata bytes per split',
           f'{g["split_bytes"]:,}, {g["metadata_bytes_per_split"]:.0f}', '')
    figure('R', 'CSV of one trajectory', g['csv_ms_per_trajectory'], 'ms')
    for name, route in r['bench_earth_models']['routes'].items():
        for model, stats in route['plan_ms'].items():
            figure('8', f'{name}: plan, {model}', stats, 'ms')
        single('8', '  rotating_ellipsoid / rotating_sphere', route['ratio'], 'x')
        single('8', '  replay miss (flat, sphere, rotating_sphere)', _triple(
            *(route['replays'][m]['miss_m'] for m in ('flat', 'sphere', 'rotating_sphere'))),
            'm')
    for group, label in (('same_flight', '11000 m M0.78'), ('typical_cruise', 'own cruise')):
        f = r['bench_aircraft'][group]
        figure('9', f'plan Zagreb-London, b747, {label}', f['plan_ms']['b747'], 'ms')
        for name, ratio in f['ratio_to_b747'].items():
            figure('9', f'  {name}, {label}', f['plan_ms'][name], 'ms')
            single('9', f'    {name} / b747, same run', ratio, 'x')
    w = r['bench_weather']
    j, g = w['jet_stream'], w['global']
    for case, label in (('constant_wind', 'constant wind'), ('weather_field', 'jet stream')):
        figure('10', f'plan Zagreb-London, both, {label}', j['plan_ms'][case], 'ms')
    single('10', '  through the field / constant wind', j['plan_ratio'], 'x')
    single('10', '  integration alone, field / constant', j['integration_ratio'], 'x')
    for kind in ('grib2', 'netcdf'):
        figure('10', f'read 0.25 deg global field, 10 levels, {kind}', g['read_s'][kind], 's')
    single('10', '  packed field in memory', g['packed_mib'], 'MiB')
    single('10', f'  loads in {g["requests"]} cached requests', g['loads'], '')
    single('10', '  first request (reads the file)', g['first_request_s'], 's')
    figure('10', '  later requests (cached field)', g['cached_request_ms'], 'ms')
    life = r['bench_lifecycle']
    for name, stats in life['transition_ms'].items():
        figure('L', f'managed planner: {name} (change_state round trip)', stats, 'ms')
    figure('L', 'full planner: goal rejected (goal response)', life['goal_rejected_ms'], 'ms')
    figure('L', 'full planner: BUSY service answer', life['busy_answer_ms'], 'ms')
    single('L', 'deactivate while a plan runs (waits for it)',
           life['deactivate_with_a_running_plan_s'], 's')
    w = r['bench_routes']
    for case in ('route', 'direct'):
        figure('11', f'{case} {w["route_length_km"]:,.0f} km' + (
            f', {w["waypoints"]} waypoints' if case == 'route' else ''),
            w['plan_ms'][case], 'ms')
    single('11', '  route / direct', w['ratio'], 'x')
    k = r['bench_batch_dask']
    t = k['throughput']
    figure('12', f'batch {t["flights"]:,} flights, {t["model"]}, 2 workers',
           t['plans_per_s_2_workers'], 'plans/s')
    figure('12', '  the same, 1 worker', t['plans_per_s_1_worker'], 'plans/s')
    single('12', '  2 workers / 1 worker', k['scaling_1_to_2'], 'x')
    figure('12', '  CPU cores the workers got, 2 workers', t['worker_cores_2_workers'], '')
    figure('12', '  CPU cores the workers got, 1 worker', t['worker_cores_1_worker'], '')
    figure('12', '  CPU cores of the client (scheduler in it)', t['client_cores_2_workers'], '')
    figure('12', '  plans per second of worker CPU', t['plans_per_worker_cpu_s'], 'plans/s')
    figure('12', '  cluster start and warm-up, 2 workers', t['start_s_2_workers'], 's')
    for count, entry in k['memory'].items():
        single('12', f'peak RSS, all processes, {int(count):,} flights x 2 models',
               entry['peak_rss_mb'], 'MB')
    single('12', '  growth of the peak with the batch size', k['peak_rss_growth_pct'], '%')
    o = r['bench_optimal']
    for way, d in o['directions'].items():
        figure('13', f'least-time plan {o["route_km"]:,.0f} km {way}: search, track and great '
               'circle flown', d['whole_ms'], 'ms')
        figure('13', '  the search alone', d['search_ms'], 'ms')
        figure('13', '  the flight along the track', d['track_flight_ms'], 'ms')
        figure('13', '  the great-circle flight', d['great_circle_flight_ms'], 'ms')
        single('13', '  flown saving over the great circle', d['saving_s'], 's')
    for case, figures in o['opentop_s'].items():
        single('13', f'ctx: opentop {case}, level and Mach fixed, free (issue 17)',
               _triple(figures['fixed'], figures['free']), 's')
    n = r['bench_airways']
    figure('14', f'navdata ({n["points"]:,} points, {n["segments"]:,} segments) from its '
           'cache file', n['load_from_cache_s'], 's')
    figure('14', '  built from the X-Plane files', n['load_from_files_s'], 's')
    for pair, stats in n['search_ms'].items():
        figure('14', f'airway search {pair} ({n["searched"][pair]["nodes_expanded"]} nodes '
               'expanded)', stats, 'ms')
    figure('14', f'expansion of a {n["route_string_tokens"]}-token route string',
           n['expand_ms'], 'ms')
    for case in ('route_string', 'waypoints'):
        figure('14', f'plan LDZA-EGLL by {case.replace("_", " ")}', n['plan_ms'][case], 'ms')
    single('14', '  route string / waypoints', n['plan_ratio'], 'x')
    wf = r['bench_whole_flight']
    p = wf['plan']
    figure('22', f'complete plan LDZA-EGLL, {p["aircraft"]}, fuel plan, alternate',
           p['plan_ms']['complete'], 'ms')
    figure('22', '  cruise plan of the same route', p['plan_ms']['cruise'], 'ms')
    single('22', '  complete / cruise', p['ratio'], 'x')
    single('22', '  mass iterations of the complete plan', p['mass_iterations'], '')
    b = wf['batch']
    figure('22', f'batch chunk, {b["flights"]["complete"]} complete flights',
           b['plans_per_s']['complete'], 'plans/s')
    figure('22', f'  {b["flights"]["cruise"]} cruise flights', b['plans_per_s']['cruise'],
           'plans/s')
    single('22', '  complete / cruise', b['ratio'], 'x')
    v = r['bench_vertical']
    figure('23', f'vertical plan {v["route_km"]:,.0f} km, complete, levels auto, cost',
           v['plan_ms']['whole'], 'ms')
    figure('23', "  of which the fixed level's plan", v['plan_ms']['fixed_level_plan'], 'ms')
    g = r['bench_integrators']
    for case, c in g['cases'].items():
        figure('26', f'integration {case}, rk4', c['integration_ms']['rk4'], 'ms')
        figure('26', '  dp54', c['integration_ms']['dp54'], 'ms')
        single('26', '  rk4 / dp54 time, right-hand sides',
               _triple(c['time_ratio'], c['evaluation_ratio']), 'x')
    for key in ('evaluate', 'derivative'):
        figure('26', f'one guidance.{key}', g['rhs_ns'][key], 'ns')
    u = r['bench_batch_unique']
    t = u['throughput']
    figure('26', f'batch {u["schedule"]["flights"]:,} unique city pairs, 2 workers, arrays',
           t['plans_per_s_arrays'], 'plans/s')
    figure('26', '  the same, every row one by one (before)', t['plans_per_s_per_row'],
           'plans/s')
    single('26', '  arrays / one by one', u['throughput_ratio'], 'x')
    figure('26', '  cluster start and warm-up', t['start_s_arrays'], 's')
    p = u['python_ms_per_flight']
    figure('26', f'Python per flight, chunk of {p["flights"]:,}, arrays', p['arrays'], 'ms')
    figure('26', '  the same, one by one', p['per_row'], 'ms')
    e = u['python_ms_per_flight_with_ellipsoid']
    single('26', '  with rotating-ellipsoid flights, arrays, one by one',
           _triple(e['arrays'], e['per_row']), 'ms')
    s = u['single_plan']
    figure('26', 'plan Zagreb-London, both models, Python around the kernels',
           s['python_around_ms'], 'ms')
    figure('26', '  the whole plan', s['plan_ms'], 'ms')
    return rows


def target_values(r):
    """Return {target key: measured value} for benchlib.TARGETS."""
    accuracy = r['bench_accuracy']['models'].values()
    return {
        '1': r['bench_inprocess']['plan_ms']['both']['median'],
        '2': r['bench_service']['round_trip_ms']['both']['median'],
        '3a': min(r['bench_seed']['speedup'].values()),
        '3b': max(m['planner']['arrival_m'] for m in accuracy),
        '5': r['bench_scaling']['per_1000_km_spread_pct'],
        '6': r['bench_batch']['parallel_plans_per_s']['median'],
        '7': r['bench_memory']['peak_rss_mb']['median'],
        '8': r['bench_earth_models']['worst_ratio'],
        '9': r['bench_aircraft']['worst_ratio'],
        '10a': r['bench_weather']['jet_stream']['plan_ratio'],
        '10b': r['bench_weather']['global']['loads'],
        '11': r['bench_routes']['ratio'],
        '12a': r['bench_batch_dask']['throughput']['plans_per_s_2_workers']['median'],
        '12b': r['bench_batch_dask']['peak_rss_mb'],
        '12c': r['bench_batch_dask']['scaling_1_to_2'],
        '13': r['bench_optimal']['worst_total_ms'],
        '14a': r['bench_airways']['load_from_cache_s']['median'],
        '14b': r['bench_airways']['load_from_files_s']['median'],
        '14c': r['bench_airways']['worst_search_ms'],
        '14d': r['bench_airways']['expand_ms']['median'],
        '14e': r['bench_airways']['plan_ratio'],
        '22a': r['bench_whole_flight']['plan']['ratio'],
        '22b': r['bench_whole_flight']['batch']['ratio'],
        '23': r['bench_vertical']['plan_ms']['whole']['median'],
        '26a': r['bench_integrators']['least_time_ratio'],
        '26b': r['bench_integrators']['rhs_ns']['derivative']['median'],
        '26c': r['bench_batch_unique']['throughput']['plans_per_s_arrays']['median'],
        '26d': r['bench_batch_unique']['python_ms_per_flight']['arrays']['median'],
        '26e': r['bench_batch_unique']['single_plan']['python_around_ms']['median'],
        'V': r['bench_viewer']['publication_added_ms'],
    }


def targets_of(results: dict) -> dict:
    """Return {target key: {target, description, value, met}} of the results."""
    values = target_values(results)
    return {key: {'target': f'{cmp} {limit:g} {unit}', 'description': text,
                  'value': values[key], 'met': benchlib.target_met(key, values[key])}
            for key, (text, cmp, limit, unit) in benchlib.TARGETS.items()}


def print_table(rows):
    """Print the rows as one fixed-width table."""
    header = ('#', 'quantity', 'median', 'min', 'max', 'unit')
    cells = [header]
    for k, q, a, b, c, u in rows:
        if isinstance(a, str):   # a list of values: shown after the quantity
            cells.append((k, f'{q}: {a}' + (f' {u}' if u else ''), '', '', '', ''))
        else:
            cells.append((k, q, _fmt(a), _fmt(b), _fmt(c), u))
    sized = [row for row in cells if row[2] != '' or row[5] != '']
    widths = [max(len(str(row[i])) for row in sized) for i in range(len(header))]
    for n, row in enumerate(cells):
        print('  '.join(str(v).rjust(w) if i in (2, 3, 4) else str(v).ljust(w)
                        for i, (v, w) in enumerate(zip(row, widths))).rstrip())
        if n == 0:
            print('  '.join('-' * w for w in widths))


PROFILES = {'1': [('bench_inprocess', 'profile')],
            '2': [('bench_service', 'profile_node_work_in_process')],
            '3a': [('bench_seed', 'profile_planner'), ('bench_seed', 'profile_seed')],
            '5': [('bench_scaling', 'profile_shortest'), ('bench_scaling', 'profile_longest')],
            '6': [('bench_batch', 'profile')],
            '8': [('bench_earth_models', 'profile')], '9': [('bench_aircraft', 'profile')],
            '10a': [('bench_weather', 'profile')], '11': [('bench_routes', 'profile')],
            '12a': [('bench_batch_dask', 'profile')],
            '13': [('bench_optimal', 'profile')], '14e': [('bench_airways', 'profile')],
            '22a': [('bench_whole_flight', 'profile_plan')],
            '22b': [('bench_whole_flight', 'profile_batch')],
            '26c': [('bench_batch_unique', 'profile_chunk')],
            '26e': [('bench_batch_unique', 'profile_single_plan')]}


def main():
    """Run everything, print the table and the targets, write results.json and the docs."""
    started = time.monotonic()
    benchlib.OUT_DIR.mkdir(parents=True, exist_ok=True)
    info = machine()
    results, durations = {}, {}
    for name in SCRIPTS:
        results[name], durations[name] = run_script(name)
    info['load_average_at_end'] = os.getloadavg()
    targets = targets_of(results)
    total_s = time.monotonic() - started
    print()
    print(f'cruise_planner benchmarks: {info["nproc"]} x {info["cpu_model"]}, Python '
          f'{info["python"]}, numba {info["numba"]}; load average at start '
          f'{info["load_average_at_start"][0]:.1f}, at end {info["load_average_at_end"][0]:.1f}'
          '; median (min, max) of repeated runs after warm-up')
    print()
    print_table(table_rows(results))
    print()
    print('Targets:')
    for key, t in targets.items():
        unit = benchlib.TARGETS[key][3]
        print(f'  ({key:>2}) {t["description"]}: {_fmt(t["value"])} {unit} (target '
              f'{t["target"]}): {"met" if t["met"] else "MISSED"}')
    worst = max(d['arrival_m'] for d in results['bench_seed']['seed_minus_planner'].values())
    print(f'  check: the seed-method baseline flies the same flight as the planner (arrival '
          f'{_fmt(worst)} m apart at most, limit 1 m): {"ok" if worst <= 1.0 else "FAILED"}')
    missed = [key for key, t in targets.items() if not t['met']]
    for key in missed:
        for script, field in PROFILES.get(key, []):
            text = results[script].get(field)
            if text:
                print(f'\nWhere the time goes, target ({key}), {script} {field}:')
                print(text.rstrip())
    if '7' in missed:
        m = results['bench_memory']
        print(f'\nWhat the memory is, target (7): import floor '
              f'{m.get("import_floor_rss_mb", float("nan")):.0f} MB (numpy, scipy, numba, '
              f'rclpy, messages), idle node {m["idle_rss_mb"]:.0f} MB, Python-level peak of '
              f'one plan + response + CDR traced in-process '
              f'{m.get("traced_python_peak_mb", {}).get("plan_fill_serialize", float("nan")):.0f}'
              f' MB; RSS after each call {m["rss_after_call_mb"]} MB (kept: transient-local '
              'topic history).')
    durations['total'] = time.monotonic() - started
    print(f'\nTotal benchmark time {total_s:.0f} s ('
          + ', '.join(f'{k.replace("bench_", "")} {v:.0f} s' for k, v in durations.items()
                      if k != 'total') + ')')
    out = {'machine': info, 'targets': targets, 'durations_s': durations, **results}
    (benchlib.OUT_DIR / 'results.json').write_text(json.dumps(out, indent=2) + '\n')
    print(f'Results: {benchlib.OUT_DIR / "results.json"}')
    print(f'Measured table: {performance_page.write_page(out)}')


if __name__ == '__main__':
    main()
