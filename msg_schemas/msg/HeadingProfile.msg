# The attitude-related part of one planned flight, as a struct of arrays.
#
# Every float64[] array below has the same length, one entry per sample.
# Conventions: angles in radians (REP 103); course and heading from true north, clockwise
# positive; bank angle positive right wing down; flight-path angle positive climbing.

std_msgs/Header header
# Route identifier.
string route_id
# Earth model used: "flat", "sphere", "rotating_sphere" or "rotating_ellipsoid".
string earth_model

# Time since departure [s].
float64[] time_s
# Ground distance flown since departure [m].
float64[] distance_m
# Flight-path angle [rad], positive climbing.
float64[] flight_path_angle_rad
# Course over ground [rad], from true north, clockwise.
float64[] course_rad
# Heading of the aircraft's nose [rad], from true north, clockwise.
float64[] heading_rad
# Bank angle [rad], positive right wing down.
float64[] bank_angle_rad
