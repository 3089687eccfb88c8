# The wind-optimal track a route search made (PlanRoute route_objective "time" or "fuel") and
# what it saves against the great circle, both flown through the same weather field by the
# same equations of motion.
#
# route_objective: the objective planned ("great_circle" when the request asked for no search;
# then waypoints is empty and every figure below is 0).
string route_objective
# Earth model the track was searched in and whose flown plans are compared (the most faithful
# one requested: rotating_ellipsoid, else rotating_sphere, else sphere).
string earth_model
# The track's points between origin and destination, in order (id: ICAO field-15 position
# such as "5030N03339W"; altitude_m and mach 0: the cruise level). The trajectories, summaries
# and nav logs of the response are the plans flown along them.
Waypoint[] waypoints
# The great-circle plan through the same field [s], [kg].
float64 great_circle_time_s
float64 great_circle_fuel_kg
# Great circle minus track, in the earth_model's flown plans [s], [kg]; 0 without a field.
float64 saving_s
float64 saving_kg
