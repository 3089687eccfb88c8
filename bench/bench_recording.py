# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Benchmark R: recording cost per plan, the bag writer in process (no nodes), as the bag grows.

One Zagreb-London plan (both models at the default 30 s samples; the six messages the logger
receives: trajectory, heading and summary of each, serialized as the planner publishes them)
is written as one split after another into one bag: the time of a split (rosbags' MCAP file,
the rename, metadata.yaml rewritten) over the first splits and after ``SPLITS`` of them, the
metadata rewrite alone at that size, the bytes per split and of the metadata, and the CSV of
one trajectory.
"""

import benchlib

SPLITS = 500
REPEATS = 20


def run(profile=False):
    """Measure; return the results dict."""
    import tempfile
    import time

    from cruise_planner import interface
    from cruise_planner.conversion import messages as convert
    from cruise_planner.physics import plan
    from cruise_planner.recording.bag_writer import bag_qos, BagWriter
    from cruise_planner.recording.csv_export import TrajectoryCsvExport
    from cruise_planner.recording.typestore import build_typestore
    from rclpy.serialization import serialize_message

    route_plan = plan(benchlib.zagreb_london_request(), benchlib.aircraft(), benchlib.settings())
    header = convert.make_header()
    group = []
    for result in route_plan.models:
        for key, msg in (
                ('trajectory', convert.trajectory_msg(result.trajectory, 'zagreb_london',
                                                      result.earth_model, header)),
                ('heading', convert.heading_msg(result.trajectory, 'zagreb_london',
                                                result.earth_model, header)),
                ('summary', convert.summary_msg(result.summary, 'zagreb_london', header))):
            group.append((interface.planner_endpoint(key), interface.RECORDABLE_TOPICS[key],
                          len(group), serialize_message(msg)))
    typestore = build_typestore()
    with tempfile.TemporaryDirectory() as folder:
        writer = BagWriter(f'{folder}/bag', typestore, [bag_qos(interface.plan_topic_qos())])
        durations = benchlib.time_calls(lambda: writer.write_split(group), REPEATS, warmup=1)
        metadata_path = writer.directory / 'metadata.yaml'
        metadata_bytes_small = metadata_path.stat().st_size
        small_count = len(writer.split_paths)
        for _ in range(SPLITS - small_count - REPEATS):
            writer.write_split(group)
        large = benchlib.time_calls(lambda: writer.write_split(group), REPEATS, warmup=0)

        def rewrite():
            writer.metadata_pending = True
            writer.flush_metadata()
        rewrites = benchlib.time_calls(rewrite, REPEATS)
        split_bytes = writer.split_paths[-1].stat().st_size
        metadata_bytes = metadata_path.stat().st_size
        splits = len(writer.split_paths)
        export = TrajectoryCsvExport(typestore)
        trajectory = group[0][3]
        csv_durations = benchlib.time_calls(
            lambda: export.write(f'{folder}/csv_out', trajectory), REPEATS)
        started = time.perf_counter()
        writer.close()
        close_s = time.perf_counter() - started
    return {
        'route': 'zagreb_london', 'messages_per_split': len(group),
        'samples_per_model': len(route_plan.models[0].trajectory),
        'message_bytes_per_split': sum(len(m[3]) for m in group),
        'split_ms_first': benchlib.scaled(benchlib.stats(durations), 1e3),
        'splits_in_bag': splits,
        'split_ms_at_size': benchlib.scaled(benchlib.stats(large), 1e3),
        'metadata_rewrite_ms_at_size': benchlib.scaled(benchlib.stats(rewrites), 1e3),
        'split_bytes': split_bytes, 'metadata_bytes': metadata_bytes,
        'metadata_bytes_per_split': (metadata_bytes - metadata_bytes_small)
        / (splits - small_count),
        'csv_ms_per_trajectory': benchlib.scaled(benchlib.stats(csv_durations), 1e3),
        'close_ms': close_s * 1e3,
    }


if __name__ == '__main__':
    benchlib.run_as_program(run, __doc__)
