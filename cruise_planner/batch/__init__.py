# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Fleet-scale batch planning on Dask: ``cruise-planner batch FLIGHTS --out RESULTS.parquet``.

- :mod:`~cruise_planner.batch.flights`: the flights file (CSV or Parquet): its columns, the
  check of the whole file before any work, reading it in chunks, a row as RequestInputs;
- :mod:`~cruise_planner.batch.worker`: what a Dask worker runs: a chunk of rows planned in
  one compiled call (``physics.batch``), its result rows;
- :mod:`~cruise_planner.batch.output`: the results dataset (a Parquet directory written part
  by part), its schema, the flights already in it;
- :mod:`~cruise_planner.batch.progress`: the progress bar or lines;
- :mod:`~cruise_planner.batch.runner`: the client: the cluster, the submission of chunks, the
  writing of results as they complete, resume and Ctrl-C.

Importing this package loads nothing; ``runner`` imports dask.distributed.
"""
