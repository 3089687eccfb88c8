# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
`cruise-planner batch` on Dask, as a person runs it: a local cluster, a real one, faults.

One flights file of long flights (so that a run lasts long enough to interrupt) with a few
bad rows. The local-cluster run is interrupted by a terminal's Ctrl-C (SIGINT to the whole
process group) and resumed, once for the module; its results are the reference of the run
on a real cluster (``dask scheduler`` and two ``dask worker`` processes on 127.0.0.1) and of
the run that loses a worker mid-batch. Rows are compared with ``cruise-planner plan --json``.
"""

import json
import os
from pathlib import Path
import signal

from cruise_planner import cli
from cruise_planner.batch import runner
from cruise_planner.batch.output import read_results
from cruise_planner.nodes.processes import NodeProcess
from cruise_planner.nodes.processes import wait_until
from cruise_planner.testing.dask_cluster import DaskCluster
from cruise_planner.testing.dask_cluster import free_port
from cruise_planner.testing.flights import random_flights
from cruise_planner.testing.flights import write_flights
import pytest

pytestmark = pytest.mark.timeout(300)

FLIGHTS = 400
CHUNK = '10'
#: Flights that must fail, by id, and the field their message names.
BAD_ROWS = {
    'bad_code': ({'origin': 'ZZZZ9'}, 'origin'),
    'bad_mass': ({'mass_kg': 'nan'}, 'mass_kg'),
    'bad_mach': ({'mach': '0.99'}, 'mach'),
    'bad_ends': ({'destination': None}, 'destination'),
}
RUN_TIMEOUT_S = 240.0
PARTS_BEFORE_A_FAULT = 3


def flights_rows():
    """Long flights (5000-7000 km, heavy B747s, west-bound), with the bad rows among them."""
    rows = random_flights(FLIGHTS, seed=15, min_km=5000.0, max_km=7000.0,
                          mass_kg=(330000.0, 380000.0), course_deg=(250.0, 290.0))
    for position, (flight_id, (changes, _)) in enumerate(BAD_ROWS.items()):
        row = dict(rows[100 * position + 7], flight_id=flight_id)
        for column, value in changes.items():
            row[column] = row['origin'] if value is None else value
        rows.insert(100 * position + 8, row)
    return rows


def start_batch(log_dir, name, *arguments):
    """Start `cruise-planner batch` as a process (its own session, as a terminal's job)."""
    return NodeProcess(['cruise-planner', 'batch', *map(str, arguments)],
                       dict(os.environ), Path(log_dir) / f'{name}.log', name)


def parts(out):
    """Return {part file name: modification time} of a results directory."""
    if not os.path.isdir(out):
        return {}
    return {name: os.stat(os.path.join(out, name)).st_mtime_ns for name in os.listdir(out)
            if name.startswith('part-')}


def wait_for_parts(process, out, count):
    """Wait until the batch has written count parts (failing if it ends first)."""
    wait_until(lambda: len(parts(out)) >= count, RUN_TIMEOUT_S, [process],
               f'{count} parts in {out}', period_s=0.01)


def rows_by_key(out):
    """Return the results as {(flight_id, earth_model): row}, the timing left out; unique."""
    rows = read_results(str(out)).drop_columns(['compute_time_s']).to_pylist()
    keyed = {(row['flight_id'], row['earth_model']): row for row in rows}
    assert len(keyed) == len(rows), 'a flight and model is in the results twice'
    return keyed


@pytest.fixture(scope='module')
def workdir(tmp_path_factory):
    return tmp_path_factory.mktemp('batch_cluster')


@pytest.fixture(scope='module')
def flights_file(workdir):
    return write_flights(workdir / 'flights.csv', flights_rows())


@pytest.fixture(scope='module')
def local_run(workdir, flights_file):
    """Run on a local cluster, interrupt it after a few parts, resume it to the end."""
    out = workdir / 'local.parquet'
    first = start_batch(workdir, 'local-first', flights_file, '--out', out,
                        '--chunk-size', CHUNK)
    try:
        wait_for_parts(first, out, PARTS_BEFORE_A_FAULT)
        os.killpg(first.pid, signal.SIGINT)
        first_code = first.wait(60.0)
    finally:
        first.stop()
    kept = parts(out)
    kept_ids = {key[0] for key in rows_by_key(out)}
    resumed = start_batch(workdir, 'local-resume', flights_file, '--out', out, '--resume',
                          '--chunk-size', CHUNK)
    try:
        resume_code = resumed.wait(RUN_TIMEOUT_S)
    finally:
        resumed.stop()
    return {'out': out, 'first_code': first_code, 'first_output': first.output(),
            'kept_parts': kept, 'kept_ids': kept_ids, 'resume_code': resume_code,
            'resume_output': resumed.output(), 'rows': rows_by_key(out)}


def test_ctrl_c_keeps_the_parts_and_resume_plans_only_the_rest(local_run):
    total = FLIGHTS + len(BAD_ROWS)
    assert local_run['first_code'] == runner.EXIT_INTERRUPTED, local_run['first_output']
    assert 'rerun with --resume' in local_run['first_output']
    assert 'Traceback' not in local_run['first_output']
    kept_ids = local_run['kept_ids']
    assert 0 < len(kept_ids) < total
    assert local_run['resume_code'] == 0, local_run['resume_output']
    assert (f'{len(kept_ids)} of {total} flights are in {local_run["out"]} already: planning '
            f'the other {total - len(kept_ids)}') in local_run['resume_output']
    after = parts(local_run['out'])
    assert all(after[name] == mtime for name, mtime in local_run['kept_parts'].items())
    new_ids = set()
    for name in set(after) - set(local_run['kept_parts']):
        new_ids |= set(read_results(os.path.join(local_run['out'], name))
                       .column('flight_id').to_pylist())
    assert not new_ids & kept_ids
    assert new_ids | kept_ids == {row['flight_id'] for row in flights_rows()}


def test_every_flight_once_bad_rows_flagged_others_planned(local_run, capsys):
    rows = local_run['rows']
    models = ('flat', 'rotating_sphere')
    assert set(rows) == {(row['flight_id'], model) for row in flights_rows()
                         for model in models}
    for flight_id, (_, column) in BAD_ROWS.items():
        for model in models:
            row = rows[(flight_id, model)]
            assert not row['success'] and row['error'].startswith(f'{column}: '), row['error']
    good = [row for key, row in rows.items() if key[0] not in BAD_ROWS]
    assert all(row['success'] and row['error'] is None for row in good)
    # Sampled flights against `cruise-planner plan --json` with the same options.
    for row in flights_rows()[::150]:
        code = cli.main(['plan', '--json', f'--origin={row["origin"]}',
                         f'--destination={row["destination"]}', '--mass-kg', row['mass_kg'],
                         '--mach', row['mach']])
        data = json.loads(capsys.readouterr().out)
        assert code == 0
        for model, entry in data['models'].items():
            mine = rows[(row['flight_id'], model)]
            for key, value in entry['summary'].items():
                if key == 'compute_time_s':
                    continue
                if isinstance(value, float):
                    assert mine[key] == pytest.approx(value, rel=1e-9, abs=1e-12), key
                else:
                    assert mine[key] == value, key


@pytest.fixture(scope='module')
def cluster(workdir):
    with DaskCluster(workdir / 'cluster', workers=2) as running:
        yield running


def test_a_real_cluster_gives_the_same_parquet(workdir, flights_file, local_run, cluster):
    out = workdir / 'cluster.parquet'
    batch = start_batch(workdir, 'cluster-run', flights_file, '--out', out, '--scheduler',
                        cluster.address, '--workers', '2')
    try:
        assert batch.wait(RUN_TIMEOUT_S) == 0, batch.output()
    finally:
        batch.stop()
    assert f'on the cluster at {cluster.address} (2 worker threads)' in batch.output()
    assert rows_by_key(out) == local_run['rows']


def test_a_worker_lost_mid_batch_costs_no_row(workdir, flights_file, local_run):
    out = workdir / 'lost.parquet'
    with DaskCluster(workdir / 'lost_cluster', workers=2) as lossy:
        batch = start_batch(workdir, 'lost-run', flights_file, '--out', out, '--scheduler',
                            lossy.address, '--workers', '2', '--chunk-size', CHUNK)
        try:
            wait_for_parts(batch, out, PARTS_BEFORE_A_FAULT)
            assert lossy.kill_worker(0) == -signal.SIGKILL
            written_at_the_loss = len(parts(out))
            assert batch.wait(RUN_TIMEOUT_S) == 0, batch.output()
        finally:
            batch.stop()
    assert len(parts(out)) > written_at_the_loss
    assert rows_by_key(out) == local_run['rows']


def test_an_unreachable_scheduler_is_exit_2(workdir, flights_file, monkeypatch, capsys):
    monkeypatch.setattr(runner, 'CONNECT_TIMEOUT_S', 1.0)
    address = f'tcp://127.0.0.1:{free_port()}'
    code = cli.main(['batch', str(flights_file), '--out', str(workdir / 'none.parquet'),
                     '--scheduler', address])
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f'cruise-planner: error: --scheduler {address}: '
                                               'cannot connect')
