# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark 2: the plan through the ROS service, from a separate client process (round trip).

``planner_node`` runs as its own process (console script, config/planner.yaml) on a ROS
domain of its own with localhost discovery; this process is the client. Round trip: from
``call_async`` to the response in hand (the client spins until the future completes), for
an empty request (the node's defaults: Zagreb-London, both models) and for each model alone.
The in-process ``plan`` of the same requests is timed in this process, interleaved, for the
service overhead. Serialisation share: rclpy.serialization serialize_message and
deserialize_message of the actual response (CDR), timed here, over the round trip.

Where a round trip goes: the node logs each request's callback time ("OK in X ms": plan,
response messages, publishing the topics); the filling of the response messages
(convert.fill_result) and the publishing of the topics are timed here in-process; the rest
of the round trip (round trip minus callback) is the executors' dispatch and the transport.
"""

import re

import benchlib

REPEATS = 60
WARMUP = 10
_CALLBACK_LINE = re.compile(r'\]: service route_id=.* models=([a-z_,]+): OK in ([0-9.]+) ms')


def callback_times_ms(log_text):
    """Return the node's logged service callback times (ms), in order, with their models."""
    return [(m.group(1), float(m.group(2))) for m in _CALLBACK_LINE.finditer(log_text)]


def run(profile=False):
    """Measure; return the results dict."""
    import time

    from cruise_planner.config import load_planner_defaults
    from cruise_planner.physics import PlannerSettings
    from cruise_planner.conversion import messages as convert
    from cruise_planner.physics import plan
    from cruise_planner_msgs.srv import PlanRoute
    from rclpy.serialization import deserialize_message
    from rclpy.serialization import serialize_message
    started = time.monotonic()
    with benchlib.planner_session('planner_service.log', 'bench_client',
                                  {'RCUTILS_LOGGING_BUFFERED_STREAM': '0'}) as (
            node, client, domain_id):
        ready_s = time.monotonic() - started
        aircraft = benchlib.aircraft()
        settings = PlannerSettings.from_parameters(load_planner_defaults())
        cases = {}
        for name, models in (('flat', ['flat']), ('rotating_sphere', ['rotating_sphere']),
                             ('both', [])):
            request = PlanRoute.Request()
            request.earth_models = models
            local = benchlib.zagreb_london_request(tuple(models) or ('flat', 'rotating_sphere'))
            cases[name] = (request, local)
        last = {}
        for name, (request, local) in cases.items():
            for _ in range(WARMUP):
                last[name] = client.call(request)
                plan(local, aircraft, settings)
            if not last[name].success:
                raise RuntimeError(f'{name}: {last[name].message}')
        round_trip = {name: [] for name in cases}
        in_process = {name: [] for name in cases}
        for _ in range(REPEATS):
            for name, (request, local) in cases.items():
                t0 = time.perf_counter()
                last[name] = client.call(request)
                t1 = time.perf_counter()
                plan(local, aircraft, settings)
                t2 = time.perf_counter()
                round_trip[name].append(t1 - t0)
                in_process[name].append(t2 - t1)
        node.stop()   # its log is complete once it has exited
        logged = callback_times_ms(node.output())
        timed = logged[len(cases) * WARMUP:len(cases) * (WARMUP + REPEATS)]
        callback = {name: [] for name in cases}
        for k, (_, ms) in enumerate(timed):
            callback[list(cases)[k % len(cases)]].append(ms)
        outside = {name: [trip * 1e3 - ms for trip, ms in zip(round_trip[name], callback[name])]
                   for name in cases}
        header = convert.make_header(frame_id='route_enu')
        local_plan = plan(cases['both'][1], aircraft, settings)
        fill = benchlib.time_calls(lambda: convert.fill_result(
            PlanRoute.Response(), local_plan, header), REPEATS)
        response = last['both']
        serialized = serialize_message(response)
        ser, deser = [], []
        for _ in range(REPEATS):
            t0 = time.perf_counter()
            serialize_message(response)
            t1 = time.perf_counter()
            deserialize_message(serialized, PlanRoute.Response)
            t2 = time.perf_counter()
            ser.append(t1 - t0)
            deser.append(t2 - t1)
        trip_ms = {k: benchlib.scaled(benchlib.stats(v), 1e3) for k, v in round_trip.items()}
        local_ms = {k: benchlib.scaled(benchlib.stats(v), 1e3) for k, v in in_process.items()}
        ser_ms = benchlib.scaled(benchlib.stats(ser), 1e3)
        deser_ms = benchlib.scaled(benchlib.stats(deser), 1e3)
        results = {
            'domain_id': domain_id, 'node_ready_s': ready_s, 'repeats': REPEATS,
            'round_trip_ms': trip_ms, 'in_process_ms': local_ms,
            'round_trip_over_in_process': {k: trip_ms[k]['median'] / local_ms[k]['median']
                                           for k in trip_ms},
            'node_callback_ms': {k: benchlib.stats(v) for k, v in callback.items() if v},
            'outside_callback_ms': {k: benchlib.stats(v) for k, v in outside.items() if v},
            'fill_response_ms': benchlib.scaled(benchlib.stats(fill), 1e3),
            'response_bytes': len(serialized),
            'samples_per_model': [len(t.time_s) for t in response.trajectories],
            'serialize_ms': ser_ms, 'deserialize_ms': deser_ms,
            'serialization_share_pct': (ser_ms['median'] + deser_ms['median'])
            / trip_ms['both']['median'] * 100.0,
        }
        met = benchlib.target_met('2', trip_ms['both']['median'])
        if profile or not met:
            results['profile_node_work_in_process'] = benchlib.profile_text(
                lambda: convert.fill_result(PlanRoute.Response(), plan(
                    cases['both'][1], aircraft, settings), header), repeats=200)
        return results


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
