# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
One rosbag2 bag per recording directory: closed MCAP split files and one metadata.yaml.

The layout is rosbag2's own for a split bag, so ``ros2 bag info DIR``, rosbags' AnyReader
and the ``mcap`` reader open the directory as one bag::

    DIR/
        metadata.yaml   version 9, storage mcap, ros_distro jazzy; every split in
                        relative_file_paths and files; topics with counts and offered QoS
        DIR_0.mcap      one closed MCAP file per part written, the message definitions
        DIR_1.mcap      embedded as ros2msg schemas
        ...

Contract, for a SIGKILL at any moment: a part is written by rosbags into
``DIR/.incomplete-<pid>/`` and closed, then its MCAP file is renamed into DIR (complete or
absent); then metadata.yaml is written to a temporary file and ``os.replace``d (the old list
or the new one, never half of one). So DIR always opens as a bag with every part listed
before. A split renamed in but not yet listed (a kill between the two steps) is listed by the
next BagWriter on DIR, from the split itself.

Continuing: a BagWriter on a directory that holds a bag of this layout continues it (new splits
after the highest index; the earlier splits are never rewritten). A metadata.yaml of another
kind (version, storage) is refused with :class:`BagWriteError`. One writer per directory at a
time; a BagWriter is used by one thread.
"""

import json
import os
from pathlib import Path
import re
import shutil
from typing import Any, Iterable, Sequence, Tuple, Union

from rosbags.interfaces import (Qos, QosDurability, QosHistory, QosLiveliness, QosReliability,
                                QosTime)
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.rosbag2.errors import WriterError
from rosbags.typesys.store import Typestore
import yaml

METADATA_FILE = 'metadata.yaml'
BAG_VERSION = 9
STORAGE = 'mcap'
ROS_DISTRO = 'jazzy'
STAGING_PREFIX = '.incomplete-'
_YAML_DUMPER = getattr(yaml, 'CSafeDumper', yaml.SafeDumper)
_YAML_LOADER = getattr(yaml, 'CSafeLoader', yaml.SafeLoader)

#: A message to record: (topic, message type, receive time [ns], serialized CDR bytes).
Message = Tuple[str, str, int, bytes]


class BagWriteError(Exception):
    """The bag cannot be written: rosbags refused, or DIR holds a bag of another kind."""


def bag_qos(profile: Any) -> Qos:
    """Convert an rclpy QoS profile (or one with the same attributes) to rosbags' form."""
    return Qos(history=QosHistory(int(profile.history)), depth=int(profile.depth),
               reliability=QosReliability(int(profile.reliability)),
               durability=QosDurability(int(profile.durability)),
               deadline=QosTime(0, 0), lifespan=QosTime(0, 0),
               liveliness=QosLiveliness.AUTOMATIC, liveliness_lease_duration=QosTime(0, 0),
               avoid_ros_namespace_conventions=False)


def read_metadata(directory: Union[str, Path]) -> dict:
    """Return the ``rosbag2_bagfile_information`` of DIR/metadata.yaml (OSError if none)."""
    path = Path(directory) / METADATA_FILE
    with open(path, encoding='utf-8') as stream:
        try:
            data = yaml.load(stream, Loader=_YAML_LOADER)
        except yaml.YAMLError as error:
            raise BagWriteError(f'{path}: not YAML: {error}') from None
    if not isinstance(data, dict) or not isinstance(
            data.get('rosbag2_bagfile_information'), dict):
        raise BagWriteError(f'{path}: not rosbag2 metadata')
    return data['rosbag2_bagfile_information']


def _topic_key(entry):
    meta = entry['topic_metadata']
    return (meta['name'], meta['type'], meta.get('type_description_hash', ''),
            meta['serialization_format'],
            json.dumps(meta.get('offered_qos_profiles'), sort_keys=True))


def split_metadata(path: Union[str, Path]) -> dict:
    """
    Return the single-file ``rosbag2_bagfile_information`` stored inside a closed MCAP split.

    rosbags (like rosbag2) stores a split's own metadata in an MCAP metadata record named
    ``rosbag2``; it is how an unlisted split is listed again.
    """
    from mcap.exceptions import McapError
    from mcap.reader import make_reader
    try:
        with open(path, 'rb') as stream:
            records = [m for m in make_reader(stream).iter_metadata() if m.name == 'rosbag2']
        info = yaml.load(records[0].metadata['serialized_metadata'], Loader=_YAML_LOADER)
    except (McapError, IndexError, KeyError, yaml.YAMLError) as error:
        raise BagWriteError(f'{path}: no rosbag2 metadata in the MCAP file ({error})') from None
    if not isinstance(info, dict) or len(info.get('files') or []) != 1:
        raise BagWriteError(f'{path}: the MCAP file does not describe one split')
    return info


class BagWriter:
    """Writes groups of messages as MCAP splits of the one bag in ``directory``."""

    def __init__(self, directory, typestore: Typestore, offered_qos: Sequence[Qos]):
        """Remember where and how to write; the directory is read at the first write."""
        self.directory = Path(os.path.abspath(directory))
        self.typestore = typestore
        self.offered_qos = list(offered_qos)
        self.staging = self.directory / f'{STAGING_PREFIX}{os.getpid()}'
        self.metadata_pending = False
        #: What the first write found and repaired (for the caller to log).
        self.notes: list = []
        self._loaded = False
        self._files: list = []
        self._topics: dict = {}
        self._next_index = 0
        self._pattern = re.compile(rf'^{re.escape(self.directory.name)}_(\d+)\.mcap$')

    @property
    def split_paths(self) -> list:
        """Return the paths of the splits listed in the bag (in order)."""
        return [self.directory / entry['path'] for entry in self._files]

    def write_split(self, messages: Iterable[Message]) -> Path:
        """
        Write messages as one new closed split, rename it in, rewrite metadata.yaml.

        Returns the split's path. OSError or BagWriteError before the rename: nothing of this
        group is in the bag. A metadata.yaml that cannot be replaced after the rename does not
        raise: the split stays counted, ``metadata_pending`` is set and the next write or
        :meth:`flush_metadata` writes it (the next BagWriter on DIR lists it too).
        """
        self._load()
        name = f'{self.directory.name}_{self._next_index}'
        staged = self.staging / name
        if staged.exists():
            shutil.rmtree(staged)
        self.staging.mkdir(parents=True, exist_ok=True)
        try:
            self._write_rosbags(staged, messages)
            info = read_metadata(staged)
            final = self.directory / f'{name}.mcap'
            os.rename(staged / f'{name}.mcap', final)
        finally:
            shutil.rmtree(staged, ignore_errors=True)
        self._next_index += 1
        self._add_split(info, final.name)
        self.metadata_pending = True
        try:
            self.flush_metadata()
        except OSError as error:
            self.notes.append(f'cannot replace {self.directory / METADATA_FILE}: {error}; '
                              'kept and retried')
        return final

    def _write_rosbags(self, path, messages):
        try:
            writer = Writer(path, version=BAG_VERSION, storage_plugin=StoragePlugin.MCAP)
        except WriterError as error:
            raise BagWriteError(f'{path}: {error}') from None
        try:
            writer.open()
            connections = {}
            for topic, msgtype, timestamp_ns, data in messages:
                if (topic, msgtype) not in connections:
                    connections[topic, msgtype] = writer.add_connection(
                        topic, msgtype, typestore=self.typestore,
                        offered_qos_profiles=self.offered_qos)
                writer.write(connections[topic, msgtype], timestamp_ns, data)
            writer.close()
        except WriterError as error:
            writer.abort()
            raise BagWriteError(f'{path}: {error}') from None
        except BaseException:
            writer.abort()
            raise

    def flush_metadata(self) -> None:
        """Write metadata.yaml if a split is not yet in it (atomically: temporary + replace)."""
        if not self.metadata_pending:
            return
        text = yaml.dump({'rosbag2_bagfile_information': self.metadata()}, Dumper=_YAML_DUMPER,
                         default_flow_style=False, sort_keys=False)
        tmp = self.directory / f'.{METADATA_FILE}.{os.getpid()}.tmp'
        tmp.write_text(text, encoding='utf-8')
        os.replace(tmp, self.directory / METADATA_FILE)
        self.metadata_pending = False

    def metadata(self) -> dict:
        """Return the bag's ``rosbag2_bagfile_information`` as it is to be written."""
        starts = [f['starting_time']['nanoseconds_since_epoch'] for f in self._files
                  if f['message_count']]
        ends = [f['starting_time']['nanoseconds_since_epoch'] + f['duration']['nanoseconds']
                for f in self._files if f['message_count']]
        start = min(starts) if starts else 0
        return {
            'version': BAG_VERSION,
            'storage_identifier': STORAGE,
            'duration': {'nanoseconds': max(ends) - start if ends else 0},
            'starting_time': {'nanoseconds_since_epoch': start},
            'message_count': sum(f['message_count'] for f in self._files),
            'topics_with_message_count': list(self._topics.values()),
            'compression_format': '',
            'compression_mode': '',
            'relative_file_paths': [f['path'] for f in self._files],
            'files': self._files,
            'custom_data': {},
            'ros_distro': ROS_DISTRO,
        }

    def close(self) -> None:
        """Write a pending metadata.yaml and remove the (empty) staging directory."""
        try:
            self.flush_metadata()
        finally:
            try:
                self.staging.rmdir()
            except OSError:
                pass

    # Reading what is there -------------------------------------------------------------

    def _add_split(self, info, file_name):
        (entry,) = info['files']
        self._files.append(dict(entry, path=file_name))
        for topic in info['topics_with_message_count']:
            key = _topic_key(topic)
            if key in self._topics:
                self._topics[key]['message_count'] += topic['message_count']
            else:
                self._topics[key] = {'topic_metadata': dict(topic['topic_metadata']),
                                     'message_count': topic['message_count']}

    def _load(self):
        """Once: take over the bag already in the directory, list unlisted splits, tidy up."""
        if self._loaded:
            return
        self.directory.mkdir(parents=True, exist_ok=True)
        self._files, self._topics = [], {}
        splits = self._split_indices()
        listed = self._take_over_metadata()
        for index in sorted(splits):
            path = splits[index]
            if path.name in listed:
                continue
            try:
                info = split_metadata(path)
            except (BagWriteError, OSError) as error:
                self.notes.append(f'{path}: not a readable split ({error}); left unlisted')
                continue
            self._add_split(info, path.name)
            self.metadata_pending = True
            self.notes.append(f'{path}: complete but not listed (a writer was killed); '
                              'listed now')
        self._next_index = max(splits, default=-1) + 1
        self._remove_stale_staging()
        self._loaded = True
        self.flush_metadata()

    def _take_over_metadata(self):
        """Take the files and topics of an existing metadata.yaml; return the names listed."""
        if not (self.directory / METADATA_FILE).exists():
            return set()
        info = read_metadata(self.directory)
        if (info.get('version'), info.get('storage_identifier')) != (BAG_VERSION, STORAGE):
            raise BagWriteError(
                f'{self.directory / METADATA_FILE}: a bag of version {info.get("version")} / '
                f'storage {info.get("storage_identifier")!r}, not {BAG_VERSION} / '
                f'{STORAGE!r}: not continued; choose another output_dir')
        files = info.get('files') or []
        present = [entry for entry in files if (self.directory / entry['path']).is_file()]
        if len(present) == len(files):
            self._files = [dict(entry) for entry in files]
            self._topics = {_topic_key(t): t for t in info.get('topics_with_message_count') or []}
        else:
            # Someone removed a split: count the topics again from the splits still there.
            for entry in files:
                if entry not in present:
                    self.notes.append(f'{self.directory / entry["path"]}: listed but missing; '
                                      'dropped from the metadata')
            for entry in present:
                self._add_split(split_metadata(self.directory / entry['path']),
                                entry['path'])
            self.metadata_pending = True
        return {entry['path'] for entry in present}

    def _split_indices(self):
        found = {}
        for entry in self.directory.iterdir():
            match = self._pattern.match(entry.name)
            if match and entry.is_file():
                found[int(match.group(1))] = entry
        return found

    def _remove_stale_staging(self):
        for entry in self.directory.glob(f'{STAGING_PREFIX}*'):
            pid = entry.name[len(STAGING_PREFIX):]
            if entry != self.staging and pid.isdigit() and not _process_alive(int(pid)):
                shutil.rmtree(entry, ignore_errors=True)


def _process_alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True
