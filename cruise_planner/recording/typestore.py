# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The message definitions a recording embeds: Jazzy's types plus those of cruise_planner_msgs.

The .msg files are read from ``<prefix>/share/cruise_planner_msgs/msg`` (the ament index first
when ``AMENT_PREFIX_PATH`` is set, else the prefix the generated Python package is installed
under: :func:`cruise_planner.share_dirs.package_share_dir`), so the logger needs no sourced
environment. The RIHS01 hashes rosbags computes from them equal rosidl's (a test checks).
"""

from pathlib import Path
from typing import Optional

from cruise_planner import interface
from cruise_planner.share_dirs import package_share_dir
from rosbags.typesys import get_types_from_msg, get_typestore, Stores
from rosbags.typesys.store import Typestore


class DefinitionsNotFound(FileNotFoundError):
    """The .msg files of cruise_planner_msgs are not installed where they can be found."""


def message_definition_dir() -> Path:
    """Return the folder of cruise_planner_msgs' .msg files; DefinitionsNotFound if none."""
    share = package_share_dir(interface.MSG_PACKAGE, 'msg')
    if share is None:
        raise DefinitionsNotFound(
            f'the {interface.MSG_PACKAGE} message definitions (share/{interface.MSG_PACKAGE}/'
            'msg/*.msg) are neither in the ament index nor beside the installed package')
    return share / 'msg'


def build_typestore(definition_dir: Optional[Path] = None) -> Typestore:
    """Return the Jazzy typestore with every recorded cruise_planner_msgs type registered."""
    folder = Path(definition_dir) if definition_dir is not None else message_definition_dir()
    typestore = get_typestore(Stores.ROS2_JAZZY)
    types = {}
    for name in interface.RECORDED_MESSAGE_NAMES:
        path = folder / f'{name}.msg'
        try:
            text = path.read_text(encoding='utf-8')
        except FileNotFoundError:
            raise DefinitionsNotFound(f'{path}: no such message definition') from None
        types.update(get_types_from_msg(text, f'{interface.MSG_PACKAGE}/msg/{name}'))
    typestore.register(types)
    return typestore
