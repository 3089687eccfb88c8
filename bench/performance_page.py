# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Write the measured table of docs/performance.md from the results of ``make bench``.

:func:`measured_table` renders the results dict of ``run_all.py`` (out/bench/results.json)
as Markdown: the machine and run, then one row per target of ``benchlib.TARGETS`` with the
headline figures of its workload, the target and whether it was met, and the two benchmarks
without a target (recording, managed planner). :func:`write_page` puts it between the
``<!-- bench:begin -->`` and ``<!-- bench:end -->`` lines of the page and leaves the
hand-written text around them alone. A benchmark missing from the results (run alone, or
failed) reads "not measured" in its row.

``run_all.py`` calls :func:`write_page` after each run; ``python bench/performance_page.py
[RESULTS_JSON]`` rewrites the page from a results file without running anything.
"""

import json
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
PAGE = ROOT / 'docs' / 'performance.md'
RESULTS = ROOT / 'out' / 'bench' / 'results.json'
BEGIN = '<!-- bench:begin -->'
END = '<!-- bench:end -->'

#: Rows without a target: (key, what).
UNTARGETED = (('R', 'recording: the bag writer of the logger in process, Zagreb-London plans'),
              ('L', 'managed planner: lifecycle transitions and admission, through ROS'))
#: opentop's cases (bench_optimal.OPENTOP_S) as the table names them.
OPENTOP_CASES = {'a320_zagreb_london': 'A320 Zagreb-London',
                 'b744_new_york_london': 'B744 New York-London'}
_COMPARISONS = {'<=': '≤', '>=': '≥'}


def _n(value: float, decimals: int = 2) -> str:
    """Return value with thousands separators and the given decimals."""
    return f'{value:,.{decimals}f}'


def _x(ratio: float) -> str:
    """Return a ratio as the table writes it: 117×, 1.45×."""
    return f'{ratio:,.0f}×' if ratio >= 100 else f'{ratio:.2f}×'


def _range(stats: dict, decimals: int = 2) -> str:
    """Return 'min-max' of a stats dict."""
    return f'{_n(stats["min"], decimals)}-{_n(stats["max"], decimals)}'


def _pair(stats_a: dict, stats_b: dict, decimals: int = 2) -> str:
    """Return 'a / b' of two medians."""
    return f'{_n(stats_a["median"], decimals)} / {_n(stats_b["median"], decimals)}'


def _row_1(r):
    p = r['bench_inprocess']['plan_ms']
    return (f'{_pair(p["flat"], p["rotating_sphere"])} / **{_n(p["both"]["median"])} ms** '
            f'({_range(p["both"])})')


def _row_2(r):
    s = r['bench_service']
    trip = s['round_trip_ms']['both']
    top = 1 if trip['max'] >= 10 else 2
    return (f'**{_n(trip["median"])} ms** ({_n(trip["min"])}-{_n(trip["max"], top)}); '
            f'(de)serialisation {_n(s["serialization_share_pct"], 1)} %')


def _row_3a(r):
    d = r['bench_seed']
    speedup = d['speedup']
    return (f'{_n(d["seed_ms"]["both"]["median"], 1)} ms: planner **{_x(speedup["both"])}** '
            f'faster ({_x(speedup["flat"])} flat, {_x(speedup["rotating_sphere"])} rotating; '
            f'integration alone {_x(d["speedup_integration_only"])}; against the same kernels '
            'run by the interpreter, '
            f'{_n(d["interpreted_kernels_ms"]["both"]["median"], 0)} ms, '
            f'{_x(d["interpreted_speedup"]["both"])})')


def _row_3b(r):
    models = r['bench_accuracy']['models'].values()

    def worst(who, field):
        return max(abs(m[who][field]) for m in models)
    return (f'planner **{_n(worst("planner", "arrival_m") * 1e3, 0)} mm**, '
            f'{_n(worst("planner", "flight_time_s") * 1e6)} µs, '
            f'{_n(worst("planner", "fuel_kg") * 1e3, 1)} g; '
            f'seed method {_n(worst("seed_method", "arrival_m") * 1e6, 1)} µm')


def _row_5(r):
    c = r['bench_scaling']
    routes = list(c['routes'].values())
    first, last = routes[0], routes[-1]
    return (f'{_n(first["length_km"], 0)} → {_n(last["length_km"], 0)} km: '
            f'{_n(first["ms_per_1000_km"]["median"])} → '
            f'{_n(last["ms_per_1000_km"]["median"])} ms; fit: {_n(c["fit"]["fixed_ms"])} ms '
            f'fixed + {_n(c["fit"]["ms_per_1000_km"])} ms per 1,000 km; integration alone '
            f'{_n(first["integration_ms_per_1000_km"]["median"])} → '
            f'{_n(last["integration_ms_per_1000_km"]["median"])} ms; spread '
            f'**{_n(c["per_1000_km_spread_pct"], 0)} %**')


def _row_6(r):
    b = r['bench_batch']
    return (f'**{_n(b["parallel_plans_per_s"]["median"], 0)} plans/s** (single process '
            f'{_n(b["single_plans_per_s"]["median"], 0)}/s, {_x(b["parallel_over_single"])}; '
            f'{_n(b["cpu_ms_per_plan"])} ms of CPU a plan)')


def _row_7(r):
    m = r['bench_memory']
    return (f'idle {_n(m["idle_rss_mb"], 0)} MB, peak **{_n(m["peak_rss_mb"]["median"], 0)} '
            'MB**')


def _row_8(r):
    parts = []
    for name, route in r['bench_earth_models']['routes'].items():
        p = route['plan_ms']
        label = name.replace('_', '-').title()
        parts.append(f'{label} {_pair(p["rotating_ellipsoid"], p["rotating_sphere"])} ms = '
                     f'**{_x(route["ratio"])}**')
    return '; '.join(parts)


def _row_9(r):
    parts = []
    for group, label in (('same_flight', 'the same flight'),
                         ('typical_cruise', 'each at its own cruise')):
        ratios = r['bench_aircraft'][group]['ratio_to_b747']
        worst = max(ratios, key=ratios.get)
        parts.append(f'{label}: {_n(min(ratios.values()))}-**{_x(ratios[worst])}** ({worst})')
    return '; '.join(parts)


def _row_10a(r):
    j = r['bench_weather']['jet_stream']
    p = j['plan_ms']
    return (f'{_pair(p["weather_field"], p["constant_wind"])} ms: **{_x(j["plan_ratio"])}** '
            f'(integration alone {_x(j["integration_ratio"])})')


def _row_10b(r):
    g = r['bench_weather']['global']
    loads = 'once' if g['loads'] == 1 else f'{g["loads"]} times'
    return (f'GRIB2 {_n(g["read_s"]["grib2"]["median"], 1)} s, NetCDF '
            f'{_n(g["read_s"]["netcdf"]["median"], 1)} s; **loaded {loads}**, later requests '
            f'{_n(g["cached_request_ms"]["median"], 1)} ms')


def _row_11(r):
    w = r['bench_routes']
    return (f'{_pair(w["plan_ms"]["route"], w["plan_ms"]["direct"])} ms = '
            f'**{_x(w["ratio"])}**')


def _row_12a(r):
    t = r['bench_batch_dask']['throughput']
    rate = t['plans_per_s_2_workers']
    return (f'**{_n(rate["median"], 0)} plans/s** ({_range(rate, 0)}; the workers got '
            f'{_n(t["worker_cores_2_workers"]["median"])} cores); '
            f'{_n(t["plans_per_worker_cpu_s"]["median"], 0)} plans per worker CPU second')


def _row_12b(r):
    k = r['bench_batch_dask']
    counts = sorted(k['memory'], key=int)
    smaller = ', '.join(f'{int(c):,} flights: {_n(k["memory"][c]["peak_rss_mb"], 0)} MB'
                        for c in counts[:-1])
    return (f'**{_n(k["peak_rss_mb"], 0)} MB** ({smaller}, '
            f'{k["peak_rss_growth_pct"]:+.1f} %)')


def _row_12c(r):
    k = r['bench_batch_dask']
    t = k['throughput']
    return (f'**{_x(k["scaling_1_to_2"])}** '
            f'({_pair(t["plans_per_s_2_workers"], t["plans_per_s_1_worker"], 0)} plans/s; the '
            f'workers got {_pair(t["worker_cores_2_workers"], t["worker_cores_1_worker"])} '
            'cores)')


def _row_13(r):
    o = r['bench_optimal']
    east, west = o['directions']['eastbound'], o['directions']['westbound']
    low = min(d['whole_ms']['min'] for d in (east, west))
    high = max(d['whole_ms']['max'] for d in (east, west))
    opentop = '; '.join(
        f'{OPENTOP_CASES.get(case, case)} {s["fixed"]:g} s fixed, {s["free"]:g} s free'
        for case, s in o['opentop_s'].items())
    return (f'east / west **{_pair(east["whole_ms"], west["whole_ms"], 1)} ms** '
            f'({_n(low, 1)}-{_n(high, 1)}): search '
            f'{_pair(east["search_ms"], west["search_ms"], 1)} ms, track flight '
            f'{_pair(east["track_flight_ms"], west["track_flight_ms"], 1)} ms, great-circle '
            f'flight {_pair(east["great_circle_flight_ms"], west["great_circle_flight_ms"], 1)}'
            f' ms; flown saving {_n(east["saving_s"], 0)} / {_n(west["saving_s"], 0)} s. '
            f'opentop (OpenAP, calm air, issue 17; level and Mach): {opentop}')


def _row_14a(r):
    n = r['bench_airways']
    return (f'**{_n(n["load_from_cache_s"]["median"])} s** ({_range(n["load_from_cache_s"])}); '
            f'{n["points"]:,} points, {n["segments"]:,} airway segments')


def _row_14b(r):
    n = r['bench_airways']
    return f'**{_n(n["load_from_files_s"]["median"])} s** ({_range(n["load_from_files_s"])})'


def _row_14c(r):
    n = r['bench_airways']
    pairs = ', '.join(f'{pair} {_n(stats["median"], 1)}' for pair, stats in
                      n['search_ms'].items())
    return f'{pairs} ms: **{_n(n["worst_search_ms"], 1)} ms**'


def _row_14d(r):
    n = r['bench_airways']
    return (f'{n["route_string_tokens"]} tokens: **{_n(n["expand_ms"]["median"])} ms** '
            f'({_range(n["expand_ms"])})')


def _row_14e(r):
    n = r['bench_airways']
    return (f'{_pair(n["plan_ms"]["route_string"], n["plan_ms"]["waypoints"])} ms = '
            f'**{_x(n["plan_ratio"])}**')


def _row_r(r):
    g = r['bench_recording']
    return (f'a split of one plan ({g["messages_per_split"]} messages, '
            f'{g["split_bytes"] / 1e3:,.0f} kB) '
            f'{_n(g["split_ms_first"]["median"], 1)} ms, '
            f'{_n(g["split_ms_at_size"]["median"], 1)} ms once the bag holds '
            f'{g["splits_in_bag"]} splits (the metadata.yaml rewrite, '
            f'{_n(g["metadata_rewrite_ms_at_size"]["median"], 1)} ms of it); the CSV of one '
            f'trajectory {_n(g["csv_ms_per_trajectory"]["median"], 1)} ms')


def _row_l(r):
    life = r['bench_lifecycle']
    t = life['transition_ms']
    first, *others = t
    rest = ', '.join(f'{name} {_n(t[name]["median"], 1)} ms' for name in others)
    # 4 is action_msgs/GoalStatus SUCCEEDED.
    status = 'it succeeded' if life.get('running_plan_status') == 4 else (
        f'goal status {life.get("running_plan_status")}')
    return (f'`change_state` round trip: {first} {_n(t[first]["median"], 1)} ms '
            f'({_range(t[first], 1)}; it includes the warm-up plan), {rest}; a full planner '
            f'rejects a goal in {_n(life["goal_rejected_ms"]["median"], 1)} ms '
            f'({_range(life["goal_rejected_ms"], 1)}, the goal response) and answers the '
            f'service BUSY in {_n(life["busy_answer_ms"]["median"], 1)} ms; deactivate with a '
            f'plan running returned after {_n(life["deactivate_with_a_running_plan_s"])} s, '
            f'when the plan had finished ({status})')


def _row_22a(r):
    p = r['bench_whole_flight']['plan']
    return (f'{_pair(p["plan_ms"]["complete"], p["plan_ms"]["cruise"])} ms = '
            f'**{_x(p["ratio"])}** ({p["mass_iterations"]} mass iterations, each flying the '
            'trip and the alternate)')


def _row_22b(r):
    b = r['bench_whole_flight']['batch']
    rates = b['plans_per_s']
    return (f'{_pair(rates["complete"], rates["cruise"], 0)} plans/s = '
            f'**{_x(b["ratio"])}** (one process, `plan_chunk`)')


def _row_23(r):
    v = r['bench_vertical']
    levels = '-'.join(f'FL{level:.0f}' for level in v['levels'])
    fixed = v['fixed_cost_kg']
    saved = ('' if fixed is None
             else f', {_n(fixed - v["cost_kg"], 0)} kg less than the fixed level')
    whole = v['plan_ms']['whole']
    return (f'**{_n(whole["median"], 0)} ms** ({_range(whole, 0)}; '
            "the fixed level's plan for the comparison "
            f'{_n(v["plan_ms"]["fixed_level_plan"]["median"], 0)} ms of it); '
            f'{v["aircraft"].upper()} {_n(v["route_km"], 0)} km: {levels}, '
            f'{_n(v["cost_kg"], 0)} kg{saved}')


def _row_26a(r):
    cases = r['bench_integrators']['cases']
    parts = [f'{case}: {_pair(c["integration_ms"]["rk4"], c["integration_ms"]["dp54"], 3)} ms '
             f'= {_x(c["time_ratio"])}, right-hand sides {c["evaluations"]["rk4"]:,} / '
             f'{c["evaluations"]["dp54"]:,}' for case, c in cases.items()]
    return '; '.join(parts) + f'; worst **{_x(r["bench_integrators"]["least_time_ratio"])}**'


def _row_26b(r):
    g = r['bench_integrators']
    return (f'**{_n(g["rhs_ns"]["derivative"]["median"], 0)} ns** '
            f'({_range(g["rhs_ns"]["derivative"], 0)}); guidance.evaluate (with the aux '
            f'outputs) {_n(g["rhs_ns"]["evaluate"]["median"], 0)} ns')


def _row_26c(r):
    u = r['bench_batch_unique']
    t = u['throughput']
    rate = t['plans_per_s_arrays']
    return (f'**{_n(rate["median"], 0)} plans/s** ({_range(rate, 0)}; '
            f'{u["schedule"]["model_plans"]:,} model plans, '
            f'{u["schedule"]["length_km"]["mean"]:,.0f} km mean) = '
            f'{_x(u["throughput_ratio"])} the per-row path '
            f'({_n(t["plans_per_s_per_row"]["median"], 0)} plans/s, same run); start-up '
            f'{_n(t["start_s_arrays"]["median"], 1)} s apart')


def _row_26d(r):
    u = r['bench_batch_unique']
    p = u['python_ms_per_flight']
    e = u['python_ms_per_flight_with_ellipsoid']
    return (f'**{_n(p["arrays"]["median"], 3)} ms** ({_range(p["arrays"], 3)}); one by one '
            f'{_n(p["per_row"]["median"], 3)} ms ({_x(u["python_ratio"])}); with a seventh '
            f'of the flights on the rotating ellipsoid {_n(e["arrays"], 3)} ms')


def _row_26e(r):
    s = r['bench_batch_unique']['single_plan']
    return (f'**{_n(s["python_around_ms"]["median"])} ms** '
            f'({_range(s["python_around_ms"])}) of a {_n(s["plan_ms"]["median"])} ms plan '
            f'(integration {_n(s["integration_ms"]["median"])} ms)')


def _row_v(r):
    v = r['bench_viewer']
    return (f'{_pair(v["round_trip_ms_with_viewer"], v["round_trip_ms_without_viewer"])} ms: '
            f'**{_n(v["publication_added_ms"])} ms** added; a Foxglove client gets the first '
            f'Trajectory {_n(v["client_after_ros_subscriber_ms"]["median"])} ms after a ROS '
            f"subscriber (the viewer's forward and WebSocket hop "
            f'{_n(v["viewer_forward_and_websocket_ms"]["median"])} ms of it); RSS '
            f'{v["viewer_rss_mb"]:.0f} MB, peak {v["viewer_peak_rss_mb"]:.0f} MB')


#: Row key -> (the bench script it reads, its renderer).
ROWS = {'1': ('bench_inprocess', _row_1), '2': ('bench_service', _row_2),
        '3a': ('bench_seed', _row_3a), '3b': ('bench_accuracy', _row_3b),
        '5': ('bench_scaling', _row_5), '6': ('bench_batch', _row_6),
        '7': ('bench_memory', _row_7), '8': ('bench_earth_models', _row_8),
        '9': ('bench_aircraft', _row_9), '10a': ('bench_weather', _row_10a),
        '10b': ('bench_weather', _row_10b), '11': ('bench_routes', _row_11),
        '12a': ('bench_batch_dask', _row_12a), '12b': ('bench_batch_dask', _row_12b),
        '12c': ('bench_batch_dask', _row_12c), '13': ('bench_optimal', _row_13),
        '14a': ('bench_airways', _row_14a), '14b': ('bench_airways', _row_14b),
        '14c': ('bench_airways', _row_14c), '14d': ('bench_airways', _row_14d),
        '14e': ('bench_airways', _row_14e),
        '22a': ('bench_whole_flight', _row_22a), '22b': ('bench_whole_flight', _row_22b),
        '23': ('bench_vertical', _row_23),
        '26a': ('bench_integrators', _row_26a), '26b': ('bench_integrators', _row_26b),
        '26c': ('bench_batch_unique', _row_26c), '26d': ('bench_batch_unique', _row_26d),
        '26e': ('bench_batch_unique', _row_26e), 'V': ('bench_viewer', _row_v),
        'R': ('bench_recording', _row_r), 'L': ('bench_lifecycle', _row_l)}


def _target_text(target: dict) -> str:
    """Return a target as the table writes it, e.g. '≤ 5 ms', '≥ 200×'."""
    comparison, limit, *unit = target['target'].split(' ')
    unit = ' '.join(unit)
    limit = f'{float(limit):,g}'
    symbol = _COMPARISONS.get(comparison, comparison)
    if unit == 'x':
        return f'{symbol} {limit}×'
    return f'{symbol} {limit} {unit}'.rstrip()


def _machine_line(results: dict) -> str:
    """Return the sentence naming the run: its length, machine, versions and load."""
    info = results.get('machine', {})
    durations = results.get('durations_s', {})
    parts = []
    if 'total' in durations:
        minutes, seconds = divmod(round(durations['total']), 60)
        parts.append(f'One `make bench` run ({minutes} min {seconds} s')
        longest = max((k for k in durations if k != 'total'), key=durations.get, default=None)
        if longest:
            parts[-1] += (f'; the longest script {longest} '
                          f'{durations[longest]:.0f} s')
        parts[-1] += ')'
    else:
        parts.append('One `make bench` run')
    if info:
        start, end = info['load_average_at_start'][0], info['load_average_at_end'][0]
        parts.append(f'on {info["nproc"]} × {info["cpu_model"]} (nproc {info["nproc"]}), '
                     f'Python {info["python"]}, numba {info["numba"]}, load average '
                     f'{start:.1f} at the start and {end:.1f} at the end')
    return ' '.join(parts) + ':'


def measured_table(results: dict) -> str:
    """Return the Markdown block of the results dict of run_all.py: a line and the table."""
    targets = results.get('targets', {})
    lines = [_machine_line(results), '',
             '| # | what | median (min-max) | target | |', '|---|---|---|---|---|']
    whats = {key: t['description'] for key, t in targets.items()}
    whats.update(UNTARGETED)
    for key, (script, render) in ROWS.items():
        measured = render(results) if script in results else 'not measured'
        target = targets.get(key)
        if target is None:
            target_text, verdict = '—', 'no target' if key in dict(UNTARGETED) else ''
        else:
            target_text = _target_text(target)
            verdict = ('met' if target['met'] else 'missed') if script in results else ''
        lines.append(f'| {key} | {whats.get(key, "")} | {measured} | {target_text} | '
                     f'{verdict} |')
    return '\n'.join(lines) + '\n'


def replace_block(page: str, block: str) -> str:
    """Return page with the text between its BEGIN and END lines replaced by block."""
    start, end = page.find(BEGIN), page.find(END)
    if start < 0 or end < start:
        raise ValueError(f'the page has no {BEGIN} ... {END} block')
    head = page[:start + len(BEGIN)]
    return head + '\n' + block.rstrip('\n') + '\n' + page[end:]


def write_page(results: dict, page: pathlib.Path = PAGE) -> pathlib.Path:
    """Write the measured table of results into page between its markers; return page."""
    page = pathlib.Path(page)
    page.write_text(replace_block(page.read_text(encoding='utf-8'), measured_table(results)),
                    encoding='utf-8')
    return page


def main(argv: list) -> int:
    """Rewrite docs/performance.md from a results file (default out/bench/results.json)."""
    path = pathlib.Path(argv[0]) if argv else RESULTS
    print(f'Wrote {write_page(json.loads(path.read_text()))} from {path}')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
