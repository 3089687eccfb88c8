# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Compile every kernel a plan can need into numba's cache, once (``cruise-planner warm-up``).

numba compiles a kernel on its first call and keeps the machine code in its cache folder
(:mod:`cruise_planner.physics.kernel_cache`, keyed on the kernel sources). On a cold cache a
node's first plan compiles for tens of seconds of CPU (minutes on a busy 2-core machine), so
``make setup`` runs this once after any change to the physics: every later process, node, test
or benchmark loads the compiled kernels in a fraction of a second.

The workloads are ordinary requests through the command line's own path, so they compile
exactly the specialisations users reach: the four Earth models with each integrator, a route
through waypoints with a level and Mach change, an OpenAP type, a plan through a (synthetic)
GRIB2 forecast with the least-time and least-fuel searches, a route string and the least-time
airway search (the A* kernel; it also writes the navigation database's cache file), and a batch
chunk (the batch kernel). A marker file in the cache folder says the warm-up finished.
"""

import contextlib
import io
import os
from pathlib import Path
import tempfile
import time
from typing import Callable, List, Optional, Sequence, Tuple, TYPE_CHECKING

if TYPE_CHECKING:
    import argparse

ALL_MODELS = 'flat,sphere,rotating_sphere,rotating_ellipsoid'


def _plan_workloads(weather_file: str) -> List[Tuple[str, List[str]]]:
    """Return (name, ``cruise-planner`` arguments) of the plans that reach every kernel."""
    jet = ['--origin', 'KJFK', '--destination', 'EDDF', '--weather', weather_file,
           '--models', 'rotating_sphere,rotating_ellipsoid']
    return [
        ('four models, rk4', ['plan', '--json', '--models', ALL_MODELS]),
        ('four models, adaptive', ['plan', '--json', '--models', ALL_MODELS,
                                   '--integrator', 'adaptive']),
        ('route with a step climb, dp54', ['plan', '--json', '--origin', 'LDZA',
                                           '--destination', 'EGLL', '--via', 'EDDF:12000:0.86',
                                           '--models', ALL_MODELS, '--integrator', 'dp54']),
        ('route with a step climb', ['plan', '--json', '--origin', 'LDZA', '--destination',
                                     'EGLL', '--via', 'LOWW', '--via', 'EDDF:12000:0.86',
                                     '--models', ALL_MODELS, '--wind-east-mps', '10']),
        ('OpenAP type', ['plan', '--json', '--aircraft', 'a320', '--mass-kg', '70000',
                         '--mach', '0.78', '--models', ALL_MODELS]),
        ('forecast, great circle', ['plan', '--json', *jet]),
        ('forecast, least time', ['plan', '--json', *jet, '--route-objective', 'time']),
        ('forecast, least fuel', ['plan', '--json', *jet, '--route-objective', 'fuel']),
        ('complete flights, fuel plan', ['plan', '--json', '--origin', 'LDZA', '--destination',
                                         'EGLL', '--profile', 'complete', '--payload-kg',
                                         '30000', '--alternate', 'EGKK', '--models',
                                         ALL_MODELS]),
        ('complete flight, OpenAP, adaptive', [
            'plan', '--json', '--origin', 'LDZA', '--destination', 'EGLL', '--aircraft', 'a320',
            '--profile', 'complete', '--payload-kg', '12000', '--alternate', 'EGKK',
            '--models', 'rotating_sphere', '--integrator', 'adaptive']),
        ('complete flight through the forecast', ['plan', '--json', *jet, '--profile',
                                                  'complete', '--aircraft', 'b744']),
        ('route string', ['plan', '--json', '--route', 'LDZA DCT TELSI UL608 TGO DCT EGLL',
                          '--models', 'rotating_ellipsoid']),
        ('forecast, least-time airways', [
            'plan', '--json', '--origin', 'LFPG', '--destination', 'EPWA', '--weather',
            weather_file, '--models', 'rotating_sphere', '--route-objective', 'airways_time']),
    ]


def _write_forecast(folder: str) -> str:
    """Write a small synthetic jet-stream GRIB2 file over the North Atlantic; its path."""
    from cruise_planner.weather.synthetic import COMPLETE_FLIGHT_LEVELS_HPA
    from cruise_planner.weather.synthetic import write_jet_stream_file
    return write_jet_stream_file(os.path.join(folder, 'warm_up_jet.grib2'), resolution_deg=2.0,
                                 area_deg=(20.0, 76.0, -90.0, 30.0), hours=(0.0, 12.0),
                                 levels_hpa=COMPLETE_FLIGHT_LEVELS_HPA)


def _run_cli(arguments: Sequence[str]) -> None:
    """Run ``cruise-planner ARGUMENTS`` in this process, its output discarded."""
    from cruise_planner import cli
    output = io.StringIO()
    with contextlib.redirect_stdout(output), contextlib.redirect_stderr(output):
        code = cli.main(list(arguments))
    if code != 0:
        raise RuntimeError(f'warm-up plan `cruise-planner {" ".join(arguments)}` failed '
                           f'(exit {code}): {output.getvalue().strip()[-400:]}')


def _warm_batch() -> None:
    """Plan one batch chunk (the batch kernel, every model)."""
    from cruise_planner.batch.worker import BatchContext
    from cruise_planner.batch.worker import warm_up as warm_batch_worker
    warm_batch_worker(BatchContext.from_config())


def warm_up(say: Optional[Callable[[str], None]] = None) -> Path:
    """Plan every workload once (compiling into the cache); return the cache folder."""
    from cruise_planner.physics.kernel_cache import kernel_cache_dir, prune_other_caches
    from cruise_planner.physics.kernel_cache import WARMED_MARKER
    say = say or (lambda text: None)
    started = time.perf_counter()
    with tempfile.TemporaryDirectory(prefix='cruise_planner_warm_up_') as folder:
        workloads = _plan_workloads(_write_forecast(folder))
        for name, arguments in workloads:
            step_started = time.perf_counter()
            _run_cli(arguments)
            say(f'  {name}: {time.perf_counter() - step_started:.1f} s')
    step_started = time.perf_counter()
    _warm_batch()
    say(f'  batch chunk: {time.perf_counter() - step_started:.1f} s')
    cache_dir = kernel_cache_dir()
    cache_dir.mkdir(parents=True, exist_ok=True)
    (cache_dir / WARMED_MARKER).write_text(f'{time.perf_counter() - started:.1f} s\n')
    for deleted in prune_other_caches():
        say(f'  removed the cache of older sources: {deleted}')
    return cache_dir


def add_arguments(parser: 'argparse.ArgumentParser') -> None:
    """Add the ``warm-up`` verb's arguments (none but --quiet)."""
    parser.add_argument('--quiet', action='store_true', help='print only the last line')


def main(arguments: 'argparse.Namespace') -> int:
    """Run the warm-up of ``cruise-planner warm-up``; print where the kernels are cached."""
    started = time.perf_counter()
    say = (lambda text: None) if arguments.quiet else print
    cache_dir = warm_up(say)
    print(f'kernels compiled into {cache_dir} in {time.perf_counter() - started:.1f} s')
    return 0
