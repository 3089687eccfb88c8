# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 7: peak resident memory (RSS) of planner_node during a 15 000 km plan at 1 s.

A fresh ``planner_node`` process (config/planner.yaml) is asked over the service for
Athens - Sydney (ATH-SYD, 15 302 km; 13000 m, Mach 0.9, maximum take-off mass, as in the
scaling benchmark), both default models, at a 1 s sample interval (about 57 600 samples per
model). A thread samples the node's RSS with
psutil every millisecond from before the call until the response is in hand; the peak of
each call, over REPEATS calls, and the idle RSS after start-up (the warm-up plan done) are
reported in MB (10^6 bytes).

What the RSS is made of: the import floor (a fresh interpreter importing the node's module:
numpy, scipy, numba/llvmlite, rclpy, the messages), the RSS after each call (what stays:
the topics are transient local, keeping the last history_depth messages of each), and the
Python-level peak of one plan's work traced in this process (tracemalloc over plan,
convert.fill_result and serialize_message of the response: the node's copies).
"""

import subprocess
import sys

import benchlib

REPEATS = 3
SAMPLE_PERIOD_S = 0.001
_IMPORT_FLOOR = (
    'import psutil, cruise_planner.nodes.planner_node, cruise_planner.physics.planner\n'
    'print(psutil.Process().memory_info().rss)')


def import_floor_mb():
    """Return the RSS (MB) of a fresh interpreter that imported the node's module."""
    out = subprocess.run([sys.executable, '-c', _IMPORT_FLOOR], capture_output=True,
                         text=True, check=True, timeout=120).stdout
    return int(out.split()[-1]) / 1e6


def traced_plan_peak_mb(route_request):
    """Return the tracemalloc peak (MB) of plan + fill_result + serialising the response."""
    import tracemalloc

    from cruise_planner.config import load_planner_defaults
    from cruise_planner.physics import PlannerSettings
    from cruise_planner.conversion import messages as convert
    from cruise_planner.physics import plan
    from cruise_planner_msgs.srv import PlanRoute
    from rclpy.serialization import serialize_message
    aircraft = benchlib.aircraft()
    settings = PlannerSettings.from_parameters(load_planner_defaults())
    header = convert.make_header(frame_id='route_enu')
    tracemalloc.start()
    route_plan = plan(route_request, aircraft, settings)
    after_plan = tracemalloc.get_traced_memory()[1]
    response = convert.fill_result(PlanRoute.Response(), route_plan, header)
    data = serialize_message(response)
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    del data, response, route_plan
    return after_plan / 1e6, peak / 1e6


class RssSampler:
    """Samples a process's RSS in a background thread; peak() since the last reset."""

    def __init__(self, pid):
        """Start sampling pid."""
        import threading

        import psutil
        self._process = psutil.Process(pid)
        self._peak = 0
        self._samples = 0
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, daemon=True)
        self._thread.start()

    def _loop(self):
        while not self._stop.is_set():
            rss = self._process.memory_info().rss
            with self._lock:
                self._peak = max(self._peak, rss)
                self._samples += 1
            self._stop.wait(SAMPLE_PERIOD_S)

    def reset(self):
        """Start a new peak from the current RSS."""
        with self._lock:
            self._peak = self._process.memory_info().rss
            self._samples = 0

    def peak(self):
        """Return (peak RSS bytes, samples) since the last reset."""
        with self._lock:
            return self._peak, self._samples

    def close(self):
        """Stop sampling."""
        self._stop.set()
        self._thread.join(timeout=2.0)


def run(profile=False):
    """Measure; return the results dict."""
    import time

    from cruise_planner_msgs.srv import PlanRoute
    import psutil
    name, origin, destination = benchlib.scaling_routes()[-1]
    with benchlib.planner_session('planner_memory.log', 'bench_memory_client') as (
            node, client, _):
        time.sleep(1.0)
        idle_rss = psutil.Process(node.pid).memory_info().rss
        request = PlanRoute.Request()
        request.route_id = name
        (request.origin.latitude, request.origin.longitude) = origin
        (request.destination.latitude, request.destination.longitude) = destination
        request.mass_kg = benchlib.aircraft().maximum_takeoff_mass_kg
        request.cruise_altitude_m = benchlib.SCALING_CRUISE['cruise_altitude_m']
        request.mach = benchlib.SCALING_CRUISE['mach']
        request.sample_interval_s = 1.0
        sampler = RssSampler(node.pid)
        try:
            peaks, durations, samples, after = [], [], [], []
            for _ in range(REPEATS):
                sampler.reset()
                started = time.perf_counter()
                response = client.call(request, 120.0)
                durations.append(time.perf_counter() - started)
                time.sleep(0.2)   # the node frees its copies after the answer
                peak, count = sampler.peak()
                after.append(psutil.Process(node.pid).memory_info().rss)
                samples.append(count)
                peaks.append(peak)
                if not response.success:
                    raise RuntimeError(f'{name}: {response.message}')
        finally:
            sampler.close()
    samples_per_model = [len(t.time_s) for t in response.trajectories]
    del response
    results = {
        'route': name, 'length_km': benchlib.great_circle_km(origin, destination),
        'sample_interval_s': 1.0, 'samples_per_model': samples_per_model,
        'idle_rss_mb': idle_rss / 1e6,
        'peak_rss_mb': benchlib.scaled(benchlib.stats(peaks), 1e-6),
        'rss_samples_per_call': samples,
        'rss_after_call_mb': [v / 1e6 for v in after],
        'round_trip_s': benchlib.stats(durations),
    }
    results['peak_over_idle_mb'] = results['peak_rss_mb']['max'] - results['idle_rss_mb']
    if profile or not benchlib.target_met('7', results['peak_rss_mb']['median']):
        results['import_floor_rss_mb'] = import_floor_mb()
        local = benchlib.route_request(origin, destination, sample_interval_s=1.0,
                                       mass_kg=request.mass_kg, route_id=name,
                                       **benchlib.SCALING_CRUISE)
        plan_mb, total_mb = traced_plan_peak_mb(local)
        results['traced_python_peak_mb'] = {'plan': plan_mb,
                                            'plan_fill_serialize': total_mb}
    return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
