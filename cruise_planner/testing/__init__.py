# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The harness of the tests, the benchmarks and the load tool (the product never imports it).

The node processes, their environment and domain ids, and the PlanRoute client are product
code the demo runs too: :mod:`cruise_planner.nodes.processes`,
:mod:`cruise_planner.nodes.environment`, :mod:`cruise_planner.nodes.domains` and
:mod:`cruise_planner.nodes.planner_client`. Here:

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

Importing this package, ``reference``, ``modules``, ``dask_cluster`` or ``flights`` loads no
ROS library; ``diagnostics`` imports rclpy and the messages.
"""
