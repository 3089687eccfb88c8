# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The demo (``cruise-planner demo``, ``make demo``): Zagreb-London through the ROS nodes.

Steps, each printed as one line with the elapsed time (:mod:`.run`):

1. start ``planner_node`` and ``logger_node`` as separate processes with
   ``config/planner.yaml``, on a ROS_DOMAIN_ID of their own with localhost discovery; the
   logger records into ``OUT/bag`` (node logs in ``OUT/logs``);
2. wait for the service ``/cruise_planner/plan_route`` and for the logger's subscription;
3. call the service for the default route with all three Earth models (every other request
   field zero/empty: the node's defaults, i.e. Zagreb-London, B747, 11000 m, Mach 0.9), route
   id ``zagreb_london``; then again with a constant wind, route id ``zagreb_london_wind``;
4. wait until the logger has recorded both plans (a CSV per trajectory in ``OUT/bag/csv``);
5. stop both nodes with SIGINT and check their exit codes (they are always stopped, also
   when a step fails);
6. read the bag back and check it holds exactly the trajectories of the responses
   (:mod:`.recording`);
7. write ``OUT/figures/*.png`` (:mod:`.figures`), ``OUT/responses.json`` (the raw
   responses), ``OUT/summary.json`` and ``OUT/summary.md`` (:mod:`.summary`), and print the
   summary tables and the differences between the models.

Exit code 0 when every step worked; 1 with a one-line message naming the failed step; 2 for
bad options.
"""


class DemoError(RuntimeError):
    """A step of the demo failed; the message says which and why."""
