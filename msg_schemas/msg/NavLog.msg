# The navigation log of one planned flight under one Earth model: one entry per leg.
#
# Published on ~/nav_log (one message per requested model per plan) and returned in the
# PlanRoute response and action result. The last leg's elapsed_s is the summary's
# flight_time_s, its fuel_total_kg the summary's fuel_burned_kg.

std_msgs/Header header
# Route identifier.
string route_id
# Earth model: "flat", "sphere", "rotating_sphere" or "rotating_ellipsoid".
string earth_model
# The legs, origin to destination.
NavLogLeg[] legs
