# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The demo's checks of the logger's recording: everything answered is recorded, exactly.

:func:`wait_recorded` waits for the logger's CSVs (it writes each after its bag split);
:func:`check_bag` reads the bag back and compares it with the service responses.
"""

import os
from pathlib import Path
from typing import List, Mapping, Sequence, TYPE_CHECKING, Union

from cruise_planner.demo import DemoError
from cruise_planner.nodes.processes import wait_until

if TYPE_CHECKING:  # rclpy's message types, loaded with the node client
    from cruise_planner.nodes.processes import NodeProcess
    from cruise_planner_msgs.srv import PlanRoute


def expected_csvs(responses: Mapping[str, 'PlanRoute.Response']) -> List[str]:
    """CSV file names the logger writes for the responses' trajectories."""
    from cruise_planner.recording.csv_export import safe_file_stem
    return sorted(f'{safe_file_stem(t.route_id)}_{safe_file_stem(t.earth_model)}.csv'
                  for response in responses.values() for t in response.trajectories)


def wait_recorded(bag_dir: Union[str, 'os.PathLike[str]'],
                  responses: Mapping[str, 'PlanRoute.Response'],
                  processes: Sequence['NodeProcess'], timeout_s: float) -> List[Path]:
    """Wait until the logger has written a CSV per trajectory; return their paths."""
    wanted = expected_csvs(responses)
    csv_dir = Path(bag_dir) / 'csv'

    def missing() -> List[str]:
        present = {p.name for p in csv_dir.glob('*.csv')} if csv_dir.is_dir() else set()
        return [name for name in wanted if name not in present]
    wait_until(lambda: not missing(), timeout_s, processes,
               lambda: f'the logger to record {", ".join(missing())} in {csv_dir}',
               period_s=0.1)
    return [csv_dir / name for name in wanted]


def check_bag(bag_dir: Union[str, 'os.PathLike[str]'],
              responses: Mapping[str, 'PlanRoute.Response']) -> int:
    """Read the bag back; check it holds each response's trajectories and summaries exactly."""
    import numpy as np
    from cruise_planner.conversion import plot_data
    from cruise_planner.physics import TRAJECTORY_FIELDS
    sets = {s.prefix[:-1]: s for s in plot_data.load_bag(str(bag_dir))}
    for route_id, response in responses.items():
        if route_id not in sets:
            raise DemoError(f'the bag in {bag_dir} has no plan {route_id!r} '
                            f'(it has {", ".join(sets) or "none"})')
        recorded = sets[route_id].models
        for message in response.trajectories:
            if message.earth_model not in recorded:
                raise DemoError(f'the bag has no {message.earth_model} trajectory of {route_id}')
            trajectory, summary = recorded[message.earth_model]
            for name in TRAJECTORY_FIELDS:
                # equal_nan: an OpenAP type's elevator is NaN by design (no moment data).
                if not np.array_equal(getattr(trajectory, name), np.asarray(
                        getattr(message, name)), equal_nan=True):
                    raise DemoError(f"the bag's {route_id}/{message.earth_model} {name} "
                                    'differs from the service response')
            if summary is None:
                raise DemoError(f'the bag has no summary of {route_id}/{message.earth_model}')
    return sum(len(s.models) for s in sets.values())
