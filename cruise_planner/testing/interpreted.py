# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Run a script twice, with the numba kernels compiled and interpreted: the tests' check of a kernel.

numba compiles the package's kernels at import unless ``NUMBA_DISABLE_JIT=1``, so the two runs
must be separate interpreters. The script reads its argument (``sys.argv[1]``) and prints one
JSON array of numbers; :func:`compiled_and_interpreted` returns both runs' arrays.
"""

import json
import os
import subprocess
import sys


def compiled_and_interpreted(script: str, argument: str):
    """Return (compiled, interpreted): the script's printed JSON as numpy arrays, per run."""
    import numpy as np
    results = []
    for disable in ('0', '1'):
        env = dict(os.environ, NUMBA_DISABLE_JIT=disable)
        output = subprocess.run([sys.executable, '-c', script, argument], env=env,
                                check=True, capture_output=True, text=True).stdout
        results.append(np.array(json.loads(output)))
    return tuple(results)
