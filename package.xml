<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>cruise_planner</name>
  <version>0.1.0</version>
  <description>
    Flight-planning service for airliner cruise flights: plans a route under several Earth
    models (flat, sphere, rotating sphere), serves it over a ROS 2 service and action,
    publishes and records the trajectories.
  </description>
  <maintainer email="maintainers@cruise-planner.example.org">cruise_planner maintainers</maintainer>
  <license>Apache-2.0</license>

  <exec_depend>rclpy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>builtin_interfaces</exec_depend>
  <exec_depend>action_msgs</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>lifecycle_msgs</exec_depend>
  <exec_depend>ament_index_python</exec_depend>
  <exec_depend>cruise_planner_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-geographiclib</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-psutil</exec_depend>
  <!-- numba (no rosdep key for Ubuntu 24.04), rosbags (the bag writer; no rosdep key) and
       openap (the aircraft types' data, LGPL-3.0; no rosdep key) come from pip:
       requirements.txt pins them. -->

  <test_depend>ament_copyright</test_depend>
  <test_depend>ament_flake8</test_depend>
  <test_depend>ament_pep257</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-hypothesis</test_depend>
  <!-- pytest-timeout: from pip (requirements.txt). -->

  <export>
    <build_type>ament_python</build_type>
  </export>
</package>
