# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Run a script twice, with the numba kernels compiled and interpreted: the tests' check of a kernel.

numba compiles the package's kernels at import unless ``NUMBA_DISABLE_JIT=1``, so the two runs
must be separate interpreters. The script reads its argument (``sys.argv[1]``) and prints one
JSON array of numbers; :func:`compiled_and_interpreted` returns both runs' arrays.
``KERNEL_SCRIPT`` is the start such a script shares: the imports of the kernel's pieces, the
RouteRequest of its argument (``request``), the configured ``settings`` and the ``out`` list.
"""

import json
import os
import subprocess
import sys
from typing import Tuple, TYPE_CHECKING

if TYPE_CHECKING:
    import numpy as np

KERNEL_SCRIPT = r"""
import json, sys
import numpy as np
from cruise_planner.config import load_planner_defaults
from cruise_planner.fleet import load_aircraft
from cruise_planner.physics import PlannerSettings, RouteRequest
from cruise_planner.physics import layout as L
from cruise_planner.physics.guidance import evaluate
from cruise_planner.physics.packing import initial_state, kernel_parameters
request = RouteRequest(**json.loads(sys.argv[1]))
settings = PlannerSettings.from_parameters(load_planner_defaults())
out = []
"""


def compiled_and_interpreted(script: str, argument: str) -> Tuple['np.ndarray', ...]:
    """Return (compiled, interpreted): the script's printed JSON as numpy arrays, per run."""
    import numpy as np
    results = []
    for disable in ('0', '1'):
        env = dict(os.environ, NUMBA_DISABLE_JIT=disable)
        output = subprocess.run([sys.executable, '-c', script, argument], env=env,
                                check=True, capture_output=True, text=True).stdout
        results.append(np.array(json.loads(output)))
    return tuple(results)
