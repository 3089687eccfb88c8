# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
Start the planner and the logger with the installed parameter files.

For users with a full ROS 2 Jazzy install (launch and launch_ros are not on PyPI):
    ros2 launch cruise_planner cruise_planner.launch.py [output_dir:=out/bags/run1]
"""

import os

from ament_index_python.packages import get_package_share_directory
from launch import LaunchDescription
from launch.actions import DeclareLaunchArgument
from launch.substitutions import LaunchConfiguration
from launch_ros.actions import Node


def generate_launch_description():
    """Describe the two nodes: planner_node and logger_node, with config/*.yaml."""
    config = os.path.join(get_package_share_directory('cruise_planner'), 'config')
    output_dir = LaunchConfiguration('output_dir')
    return LaunchDescription([
        DeclareLaunchArgument('output_dir', default_value='out/bags/launch',
                              description='directory of the logger bag and CSV files'),
        Node(package='cruise_planner', executable='planner_node', name='cruise_planner',
             parameters=[os.path.join(config, 'planner.yaml')], output='screen'),
        Node(package='cruise_planner', executable='logger_node', name='cruise_logger',
             parameters=[os.path.join(config, 'logger.yaml'), {'output_dir': output_dir}],
             output='screen'),
    ])
