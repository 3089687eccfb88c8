# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The bag writer without nodes: one bag per directory, continued, repaired, killed at random.

Every bag is read back with rosbags' AnyReader (the directory as one bag) and with the
``mcap`` reader (each split), and compared with the serialized bytes that were written.
"""

import hashlib
import os
from pathlib import Path
import random
import signal
import subprocess
import sys
import time

from cruise_planner import interface
from cruise_planner.recording.bag_writer import bag_qos, BagWriteError, BagWriter
from cruise_planner.recording.csv_export import float_sequence_fields
from cruise_planner.recording.typestore import build_typestore
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
import numpy as np
import pytest
from rosbags.highlevel import AnyReader
import yaml

TRAJECTORY_TYPE = interface.RECORDABLE_TOPICS[interface.TRAJECTORY_TOPIC]
HEADING_TYPE = interface.RECORDABLE_TOPICS[interface.HEADING_TOPIC]
ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope='module')
def typestore():
    """Return the typestore with the project's message definitions."""
    return build_typestore()


def plan_group(typestore, stamp_sec, samples=3):
    """Return one plan's messages [(topic, msgtype, t_ns, CDR bytes)]: trajectory, heading."""
    types = typestore.types
    header = types['std_msgs/msg/Header'](
        stamp=types['builtin_interfaces/msg/Time'](sec=stamp_sec, nanosec=0), frame_id='enu')
    group = []
    for offset, (short, msgtype) in enumerate(((interface.TRAJECTORY_TOPIC, TRAJECTORY_TYPE),
                                               (interface.HEADING_TOPIC, HEADING_TYPE))):
        arrays = {name: stamp_sec + np.arange(samples) + column / 100.0 for column, name in
                  enumerate(float_sequence_fields(typestore, msgtype))}
        message = types[msgtype](header=header, route_id=f'route{stamp_sec}',
                                 earth_model='flat', **arrays)
        data = bytes(typestore.serialize_cdr(message, msgtype))
        group.append((interface.planner_endpoint(short), msgtype, stamp_sec * 10**9 + offset,
                      data))
    return group


def new_writer(directory, typestore):
    """Return a BagWriter with the plan topics' QoS."""
    return BagWriter(directory, typestore, [bag_qos(interface.plan_topic_qos())])


def metadata(directory):
    """Return the bag's rosbag2_bagfile_information, read with PyYAML."""
    text = (Path(directory) / 'metadata.yaml').read_text(encoding='utf-8')
    return yaml.safe_load(text)['rosbag2_bagfile_information']


def read_any(directory):
    """Return every message of the directory as one bag: [(topic, msgtype, t_ns, bytes)]."""
    with AnyReader([Path(directory)]) as reader:
        return [(c.topic, c.msgtype, t, bytes(raw)) for c, t, raw in reader.messages()]


def digests(directory):
    """Return {split file name: sha256} of the MCAP files in directory."""
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest()
            for p in Path(directory).glob('*.mcap')}


def test_four_groups_make_one_bag_listing_every_split(typestore, tmp_path):
    directory = tmp_path / 'rec'
    writer = new_writer(directory, typestore)
    groups = [plan_group(typestore, 100 + i) for i in range(4)]
    for group in groups:
        writer.write_split(group)
    writer.close()
    info = metadata(directory)
    on_disk = sorted(p.name for p in directory.glob('*.mcap'))
    assert info['relative_file_paths'] == on_disk == [f'rec_{i}.mcap' for i in range(4)]
    assert [p.name for p in directory.rglob('metadata.yaml')] == ['metadata.yaml']
    assert (info['version'], info['storage_identifier'], info['ros_distro']) == (9, 'mcap',
                                                                                 'jazzy')
    assert [f['path'] for f in info['files']] == on_disk
    assert [f['message_count'] for f in info['files']] == [2, 2, 2, 2]
    assert info['message_count'] == 8
    times = [t for group in groups for _, _, t, _ in group]
    assert info['starting_time']['nanoseconds_since_epoch'] == min(times)
    assert info['duration']['nanoseconds'] == max(times) - min(times)
    assert {e['topic_metadata']['name']: e['message_count']
            for e in info['topics_with_message_count']} == {
                interface.TRAJECTORY_TOPIC_NAME: 4, interface.HEADING_TOPIC_NAME: 4}
    for entry in info['topics_with_message_count']:
        assert entry['topic_metadata']['type_description_hash'] == typestore.hash_rihs01(
            entry['topic_metadata']['type'])
    # The directory as one bag: every message, bytes as written, in order.
    assert read_any(directory) == [m for group in groups for m in group]
    assert not list(directory.glob('.incomplete-*'))


def test_each_split_decodes_with_the_mcap_reader_and_its_embedded_definitions(
        typestore, tmp_path):
    directory = tmp_path / 'rec'
    writer = new_writer(directory, typestore)
    groups = [plan_group(typestore, 200 + i, samples=5) for i in range(2)]
    for group in groups:
        writer.write_split(group)
    for name, group in zip(metadata(directory)['relative_file_paths'], groups):
        with open(directory / name, 'rb') as stream:
            reader = make_reader(stream, decoder_factories=[DecoderFactory()])
            decoded = list(reader.iter_decoded_messages())
        assert [(c.topic, s.name, s.encoding) for s, c, _, _ in decoded] == [
            (topic, msgtype, 'ros2msg') for topic, msgtype, _, _ in group]
        for (_, msgtype, t_ns, data), (_, _, record, message) in zip(group, decoded):
            expected = typestore.deserialize_cdr(data, msgtype)
            assert record.log_time == t_ns
            assert message.header.stamp.sec == expected.header.stamp.sec
            for field in float_sequence_fields(typestore, msgtype):
                assert list(getattr(message, field)) == getattr(expected, field).tolist()


def test_a_second_writer_continues_the_bag(typestore, tmp_path):
    directory = tmp_path / 'rec'
    first = new_writer(directory, typestore)
    groups = [plan_group(typestore, 300 + i) for i in range(4)]
    for group in groups[:2]:
        first.write_split(group)
    first.close()
    before = digests(directory)
    second = new_writer(directory, typestore)
    for group in groups[2:]:
        second.write_split(group)
    second.close()
    assert metadata(directory)['relative_file_paths'] == [f'rec_{i}.mcap' for i in range(4)]
    after = digests(directory)
    assert {name: after[name] for name in before} == before
    assert read_any(directory) == [m for group in groups for m in group]
    assert second.notes == []


def test_a_split_renamed_in_but_not_listed_is_listed_by_the_next_writer(typestore, tmp_path):
    """The state a kill between the rename and the metadata replace leaves behind."""
    directory = tmp_path / 'rec'
    writer = new_writer(directory, typestore)
    groups = [plan_group(typestore, 400 + i) for i in range(4)]
    writer.write_split(groups[0])
    writer.write_split(groups[1])
    listed_two = (directory / 'metadata.yaml').read_bytes()
    writer.write_split(groups[2])
    complete = metadata(directory)
    (directory / 'metadata.yaml').write_bytes(listed_two)
    assert read_any(directory) == groups[0] + groups[1]     # still one bag, without rec_2
    again = new_writer(directory, typestore)
    again.write_split(groups[3])
    assert any('rec_2.mcap' in note for note in again.notes), again.notes
    info = metadata(directory)
    assert info['relative_file_paths'] == [f'rec_{i}.mcap' for i in range(4)]
    assert info['files'][:3] == complete['files']
    assert info['topics_with_message_count'][0]['topic_metadata'] == \
        complete['topics_with_message_count'][0]['topic_metadata']
    assert read_any(directory) == [m for group in groups for m in group]


def test_a_dead_writers_staging_is_removed_and_the_bag_still_opens(typestore, tmp_path):
    directory = tmp_path / 'rec'
    writer = new_writer(directory, typestore)
    writer.write_split(plan_group(typestore, 500))
    dead = subprocess.run([sys.executable, '-c', 'import os; print(os.getpid())'],
                          capture_output=True, text=True, check=True)
    staging = directory / f'.incomplete-{dead.stdout.strip()}' / 'rec_1'
    staging.mkdir(parents=True)
    (staging / 'rec_1.mcap').write_bytes(b'\x89MCAP0\r\n' + b'\0' * 100)   # cut short
    assert read_any(directory) == plan_group(typestore, 500)
    again = new_writer(directory, typestore)
    again.write_split(plan_group(typestore, 501))
    assert not staging.parent.exists()
    assert read_any(directory) == plan_group(typestore, 500) + plan_group(typestore, 501)


@pytest.mark.parametrize('change', [{'version': 8}, {'storage_identifier': 'sqlite3'}])
def test_a_bag_of_another_kind_is_not_continued(typestore, tmp_path, change):
    directory = tmp_path / 'rec'
    new_writer(directory, typestore).write_split(plan_group(typestore, 600))
    info = dict(metadata(directory), **change)
    text = yaml.safe_dump({'rosbag2_bagfile_information': info})
    (directory / 'metadata.yaml').write_text(text, encoding='utf-8')
    before = digests(directory)
    with pytest.raises(BagWriteError, match=str(next(iter(change.values())))):
        new_writer(directory, typestore).write_split(plan_group(typestore, 601))
    assert digests(directory) == before
    assert (directory / 'metadata.yaml').read_text(encoding='utf-8') == text


def test_a_metadata_write_error_keeps_the_split_and_lists_it_later(typestore, tmp_path):
    directory = tmp_path / 'rec'
    directory.mkdir()
    blocker = directory / f'.metadata.yaml.{os.getpid()}.tmp'
    blocker.mkdir()                       # the temporary file cannot be written
    writer = new_writer(directory, typestore)
    groups = [plan_group(typestore, 700 + i) for i in range(2)]
    writer.write_split(groups[0])
    assert writer.metadata_pending and any('cannot replace' in n for n in writer.notes)
    assert not (directory / 'metadata.yaml').exists()
    blocker.rmdir()
    writer.write_split(groups[1])
    assert not writer.metadata_pending
    assert metadata(directory)['relative_file_paths'] == ['rec_0.mcap', 'rec_1.mcap']
    assert read_any(directory) == groups[0] + groups[1]          # each message once


# Writes groups (stamp = round * 1000 + i) into DIR until killed; prints i after each write.
_WRITER_LOOP = r"""
import sys
sys.path.insert(0, sys.argv[3])
from test_bag_writer import new_writer, plan_group
from cruise_planner.recording.typestore import build_typestore
typestore = build_typestore()
writer = new_writer(sys.argv[1], typestore)
base = int(sys.argv[2]) * 1000
print('ready', flush=True)
for i in range(1000):
    writer.write_split(plan_group(typestore, base + i, samples=200))
    print(i, flush=True)
"""


@pytest.mark.timeout(120)
def test_sigkill_at_random_moments_leaves_one_bag_with_every_completed_split(
        typestore, tmp_path):
    """Each round: a writer process killed at a random moment, then checked and continued."""
    directory = tmp_path / 'rec'
    rng = random.Random(20261215)
    completed = {}
    for round_ in range(1, 9):
        child = subprocess.Popen(
            [sys.executable, '-c', _WRITER_LOOP, str(directory), str(round_),
             str(Path(__file__).parent)], stdout=subprocess.PIPE, text=True, cwd=ROOT)
        assert child.stdout.readline().strip() == 'ready'
        # Kill after 0-3 completed writes, a random fraction into the next one: the wait is
        # counted in the writer's own lines and its measured write time, so a slow machine
        # shifts the kill moments with the writes instead of killing before the first.
        write_started = time.monotonic()
        write_s = None
        lines_read = rng.randint(0, 3)
        for _ in range(lines_read):
            child.stdout.readline()
            write_s, write_started = time.monotonic() - write_started, time.monotonic()
        time.sleep(rng.uniform(0.0, 1.0) * (write_s if write_s is not None else 0.05))
        assert child.poll() is None, 'the writer ended before the kill'
        child.send_signal(signal.SIGKILL)
        output = child.communicate(timeout=10)[0].split()
        completed[round_] = lines_read + len(output)
        if not (directory / 'metadata.yaml').exists():
            assert completed[round_] == 0 and round_ == 1
            continue
        listed = metadata(directory)['relative_file_paths']
        on_disk = sorted((p.name for p in directory.glob('*.mcap')),
                         key=lambda name: int(name[4:-5]))
        assert on_disk[:len(listed)] == listed and len(on_disk) - len(listed) <= 1
        stamps = [int.from_bytes(data[4:8], 'little')
                  for topic, _, _, data in read_any(directory)
                  if topic == interface.TRAJECTORY_TOPIC_NAME]
        for earlier in range(1, round_ + 1):
            mine = [s - earlier * 1000 for s in stamps if s // 1000 == earlier]
            # Every split that returned is in the bag, once and in order; of the one being
            # written at the kill, at most that one more.
            assert mine == list(range(len(mine))), (earlier, mine)
            assert completed[earlier] <= len(mine) <= completed[earlier] + 1, (earlier, mine)
    final = new_writer(directory, typestore)
    final.write_split(plan_group(typestore, 9000))
    assert metadata(directory)['relative_file_paths'] == sorted(
        (p.name for p in directory.glob('*.mcap')), key=lambda name: int(name[4:-5]))
    print(f'splits completed before each kill: {completed}')
