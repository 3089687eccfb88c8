# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The kernel cache: keyed on the sources (no stale kernel can run), and filled by the warm-up.

- A changed kernel source selects another cache folder; a tiny package of two numba files
  shows the trap it closes: with one plain cache folder numba runs the stale inlined callee
  after the callee's file changed, with the source-keyed folder it runs the new one.
- ``cruise-planner warm-up`` (what ``make setup`` runs) leaves nothing to compile: a new
  process planning other requests of every kind the nodes and the batch serve finds every
  kernel in the cache (numba's own hit and miss counters, summed over every dispatcher).
"""

import json
import os
from pathlib import Path
import shutil
import subprocess
import sys
import textwrap

from cruise_planner.physics import kernel_cache
import pytest

ROOT = Path(__file__).resolve().parents[2]


def _copy_sources(destination):
    shutil.copytree(kernel_cache.PHYSICS_DIR, destination,
                    ignore=shutil.ignore_patterns('__pycache__'))
    return destination


def test_the_hash_follows_every_source_and_nothing_else(tmp_path):
    copy = _copy_sources(tmp_path / 'physics')
    original = kernel_cache.source_hash(copy)
    assert original == kernel_cache.source_hash(kernel_cache.PHYSICS_DIR)
    (copy / '__pycache__').mkdir(exist_ok=True)
    (copy / '__pycache__' / 'x.nbi').write_bytes(b'cache files are not sources')
    assert kernel_cache.source_hash(copy) == original
    layout = copy / 'layout.py'
    layout.write_text(layout.read_text() + '\n# a comment changes the sources too\n')
    assert kernel_cache.source_hash(copy) != original
    layout.rename(copy / 'layout_renamed.py')
    assert kernel_cache.source_hash(copy) not in (original, kernel_cache.source_hash(
        kernel_cache.PHYSICS_DIR))


def test_numba_caches_in_the_folder_of_the_sources_hash(tmp_path):
    code = ('import os, numba, cruise_planner.physics\n'
            'print(numba.config.CACHE_DIR); print(os.environ["NUMBA_CACHE_DIR"])')
    env = dict(os.environ, CRUISE_PLANNER_CACHE_DIR=str(tmp_path))
    lines = subprocess.run([sys.executable, '-c', code], env=env, check=True, text=True,
                           capture_output=True).stdout.split()
    expected = tmp_path / f'numba-{kernel_cache.source_hash()}'
    assert lines == [str(expected), str(expected)]


_CALLER = """
import numba
from stale_demo.callee import value
@numba.njit(cache=True)
def caller():
    return value() + 0.5
"""
_CALLEE = """
import numba
@numba.njit(cache=True)
def value():
    return {}
"""
_KEYED_INIT = """
from pathlib import Path
from cruise_planner.physics.kernel_cache import use_source_keyed_cache
use_source_keyed_cache(Path(__file__).parent)
"""


def _run_caller(folder, env):
    code = 'from stale_demo.caller import caller; print(caller())'
    return float(subprocess.run([sys.executable, '-c', code], cwd=folder, env=env,
                                check=True, text=True, capture_output=True).stdout)


@pytest.mark.parametrize('keyed', [False, True], ids=['one plain folder', 'source-keyed'])
def test_a_changed_callee_is_never_run_stale(tmp_path, keyed):
    package = tmp_path / 'stale_demo'
    package.mkdir()
    (package / '__init__.py').write_text(_KEYED_INIT if keyed else '')
    (package / 'caller.py').write_text(_CALLER)
    (package / 'callee.py').write_text(_CALLEE.format('1.0'))
    env = dict(os.environ, CRUISE_PLANNER_CACHE_DIR=str(tmp_path / 'keyed'),
               NUMBA_CACHE_DIR=str(tmp_path / 'plain'), PYTHONPATH=str(tmp_path))
    assert _run_caller(tmp_path, env) == 1.5
    (package / 'callee.py').write_text(_CALLEE.format('2.0'))   # caller.py is unchanged
    # numba checks only caller.py's stamp: in one plain folder it loads the stale machine code.
    assert _run_caller(tmp_path, env) == (2.5 if keyed else 1.5)


_PLAN_OTHER_REQUESTS = textwrap.dedent("""
    import json, sys
    import numba
    import pyarrow as pa
    from cruise_planner import fleet
    from cruise_planner.batch.worker import BatchContext, plan_chunk
    from cruise_planner.physics import plan
    from cruise_planner.resolver import RequestInputs, WaypointInput, resolve_inputs
    from cruise_planner.weather.reader import read_weather
    from cruise_planner.weather.synthetic import write_jet_stream_file

    context = BatchContext.from_config()
    def planned(inputs, weather=None):
        resolved = resolve_inputs(inputs, context.defaults, fleet.aircraft_named,
                                  (lambda name: weather) if weather else None)
        plan(resolved.request, resolved.aircraft, context.settings, weather=resolved.weather)
    models = ('flat', 'sphere', 'rotating_sphere', 'rotating_ellipsoid')
    for integrator in ('rk4', 'adaptive'):
        planned(RequestInputs(origin_point='EDDF', destination_point='LEMD',
                              earth_models=models, integrator=integrator))
    planned(RequestInputs(origin_point='EGLL', destination_point='LGAV',
                          via=(WaypointInput(text='LFPG'), WaypointInput(text='LIRF:11500')),
                          aircraft='a320', mass_kg=68000.0, mach=0.77, earth_models=models))
    weather = read_weather(write_jet_stream_file(sys.argv[1], resolution_deg=1.5,
                           area_deg=(20.0, 76.0, -90.0, 30.0), hours=(0.0, 12.0)), name='jet')
    for objective in ('great_circle', 'time', 'fuel'):
        planned(RequestInputs(origin_point='EGLL', destination_point='KBOS', weather_id='jet',
                              route_objective=objective,
                              earth_models=('rotating_sphere', 'rotating_ellipsoid')), weather)
    plan_chunk(pa.table({'flight_id': ['a', 'b'], 'origin': ['LDZA', 'EDDM'],
                         'destination': ['EGLL', 'LPPT'],
                         'earth_models': [','.join(models), 'rotating_sphere']}), context)
    hits = misses = 0
    compiled = []
    for name, module in list(sys.modules.items()):
        if not name.startswith('cruise_planner.'):
            continue
        for attribute in vars(module).values():
            if isinstance(attribute, numba.core.registry.CPUDispatcher) and \\
                    attribute._cache is not None and attribute.stats.cache_path:
                hits += sum(attribute.stats.cache_hits.values())
                missed = sum(attribute.stats.cache_misses.values())
                misses += missed
                if missed:
                    compiled.append(f'{name}.{attribute.__name__}')
    print(json.dumps({'hits': hits, 'misses': misses, 'compiled': sorted(set(compiled))}))
""")


@pytest.mark.timeout(900)
def test_after_the_warm_up_a_new_process_compiles_nothing(tmp_path):
    warm = subprocess.run([sys.executable, '-m', 'cruise_planner.cli', 'warm-up', '--quiet'],
                          cwd=ROOT, check=True, text=True, capture_output=True)
    assert str(kernel_cache.kernel_cache_dir()) in warm.stdout
    assert kernel_cache.is_warmed()
    counts = json.loads(subprocess.run(
        [sys.executable, '-c', _PLAN_OTHER_REQUESTS, str(tmp_path / 'jet.grib2')], cwd=ROOT,
        check=True, text=True, capture_output=True).stdout.splitlines()[-1])
    assert counts['hits'] > 20, counts                   # the kernels did come from the cache
    assert (counts['misses'], counts['compiled']) == (0, []), counts
