# Parameters of the logger node (ros__parameters), e.g.
#   logger_node --ros-args --params-file config/logger.yaml
cruise_logger:
  ros__parameters:
    output_dir: ""                # empty: out/bags/<UTC timestamp> (relative to the working dir)
    # planner_node: the planner whose topics are recorded (default: the planner's own name)
    topics: [trajectory, heading, summary]   # any of these (or /<planner_node>/<name>), >= 1
    write_csv: true               # also csv/<route_id>_<earth_model>.csv per trajectory
