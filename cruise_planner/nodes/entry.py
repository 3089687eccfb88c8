# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Console entry points of the nodes: the stop signals are caught before anything is imported.

``planner_node`` and ``logger_node`` in setup.py point here; each installs the stop-signal
handlers (``stop_signals``) and only then imports its node module, whose imports take seconds.
"""

import sys

from cruise_planner.nodes import stop_signals


def planner_main(args=None):
    """Run the planner node (console script ``planner_node``)."""
    stop_signals.install()
    from cruise_planner.nodes.planner_node import main
    return main(args)


def logger_main(args=None):
    """Run the logger node (console script ``logger_node``)."""
    stop_signals.install()
    from cruise_planner.nodes.logger_node import main
    return main(args)


if __name__ == '__main__':
    sys.exit(planner_main() if sys.argv[1:2] != ['logger'] else logger_main(sys.argv[2:]))
