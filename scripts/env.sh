# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
#
# The project's runtime environment, in one place. Source it (bash), do not run it:
#     . scripts/env.sh
# then `python`, `pytest`, `colcon`, `planner_node`, `cruise-planner` ... are the .venv ones
# (make setup creates .venv). The Makefile sources this file for `make test`.
#
# What is needed, as measured (rclpy 7.1.6 wheels, Fast DDS):
# - Nothing for rclpy itself or for cruise_planner_msgs: the ros-wheels-bootstrapper .pth in
#   the venv re-executes every venv Python once with LD_LIBRARY_PATH naming .venv/lib and the
#   wheels' ros_*.libs folders (guard variable _ROS_WHEELS_BOOTSTRAP_COMPLETE). Do not set that
#   guard yourself: libraries would then not be found.
# - AMENT_PREFIX_PATH: ament_index_python (get_package_share_directory, e.g. to find
#   share/cruise_planner/config) raises without it.
# - ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST: without it Fast DDS sends discovery multicast
#   (239.255.0.1) out of every interface; with it, only 127.0.0.1 (cross-process discovery
#   on this machine still works).
# - RMW_IMPLEMENTATION=rmw_fastrtps_cpp: the only RMW installed (and the default); set to be
#   explicit.
# A value already set in the environment is kept (ROS_DOMAIN_ID is left to the caller).

if [ -n "${BASH_SOURCE[0]:-}" ]; then
    _cruise_planner_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
else
    _cruise_planner_root="${CRUISE_PLANNER_ROOT:-$(pwd)}"
fi

if [ ! -x "$_cruise_planner_root/.venv/bin/python" ]; then
    echo "scripts/env.sh: $_cruise_planner_root/.venv is missing: run 'make setup' first" >&2
else
    export VIRTUAL_ENV="$_cruise_planner_root/.venv"
    case ":${PATH}:" in
        *":$VIRTUAL_ENV/bin:"*) ;;
        *) export PATH="$VIRTUAL_ENV/bin${PATH:+:$PATH}" ;;
    esac
    case ":${AMENT_PREFIX_PATH:-}:" in
        *":$VIRTUAL_ENV:"*) ;;
        *) export AMENT_PREFIX_PATH="$VIRTUAL_ENV${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}" ;;
    esac
    case ":${CMAKE_PREFIX_PATH:-}:" in
        *":$VIRTUAL_ENV:"*) ;;
        *) export CMAKE_PREFIX_PATH="$VIRTUAL_ENV${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}" ;;
    esac
    export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
    export ROS_AUTOMATIC_DISCOVERY_RANGE="${ROS_AUTOMATIC_DISCOVERY_RANGE:-LOCALHOST}"
    export CRUISE_PLANNER_ROOT="$_cruise_planner_root"
fi
unset _cruise_planner_root
