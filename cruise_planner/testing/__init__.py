# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The one harness of the demo, the tests, the benchmarks and the load tool.

- :mod:`~cruise_planner.testing.domains`: claim a free ROS_DOMAIN_ID under a file lock;
- :mod:`~cruise_planner.testing.environment`: the environment of a node process (domain,
  localhost discovery, RMW, this venv on AMENT_PREFIX_PATH and PATH, log folder);
- :mod:`~cruise_planner.testing.processes`: a node process (start a console script, wait
  until ready, stop by signal, exit code, its log);
- :mod:`~cruise_planner.testing.client`: a PlanRoute client (service and action) with the one
  handshake, and the lifecycle calls (change_state, get_state) of a managed planner;
- :mod:`~cruise_planner.testing.diagnostics`: a /diagnostics subscriber (statuses by name, with
  their stamps);
- :mod:`~cruise_planner.testing.load_clients`: load-test clients in spawned processes;
- :mod:`~cruise_planner.testing.dask_cluster`: a Dask scheduler and workers as processes on
  127.0.0.1 (batch tests and benchmarks);
- :mod:`~cruise_planner.testing.flights`: flights files of random routes for the batch;
- :mod:`~cruise_planner.testing.reference`: independent reference formulas (haversine);
- :mod:`~cruise_planner.testing.modules`: import a helper module beside a test file;
- :mod:`~cruise_planner.testing.interpreted`: run a script with the kernels compiled and
  interpreted (the kernels' equality tests).

Importing this package, ``domains``, ``environment``, ``processes``, ``reference``, ``modules``,
``dask_cluster`` or ``flights`` loads no ROS library; ``client`` and ``diagnostics`` import
rclpy and the messages.
"""
