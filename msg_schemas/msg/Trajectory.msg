# One planned flight under one Earth model, as a struct of arrays.
#
# Every float64[] array below has the same length: one entry per sample, sample i of every
# array belongs to time_s[i].
# Conventions: SI units, the unit in every field name; angles in radians (REP 103) except
# latitude/longitude in degrees; course and heading measured from true north, clockwise
# positive (0 = north, pi/2 = east); bank angle positive right wing down; flight-path angle
# positive climbing. east_m/north_m are the local tangent-plane position relative to the origin.

std_msgs/Header header
# Route identifier (as in the request, or the default route's id).
string route_id
# Earth model used: "flat", "sphere", "rotating_sphere" or "rotating_ellipsoid".
string earth_model

# Time since departure [s].
float64[] time_s
# Geodetic latitude [deg], positive north.
float64[] latitude_deg
# Longitude [deg], positive east.
float64[] longitude_deg
# Altitude [m].
float64[] altitude_m
# Position east of the origin [m].
float64[] east_m
# Position north of the origin [m].
float64[] north_m
# True airspeed [m/s].
float64[] airspeed_mps
# Ground speed [m/s].
float64[] ground_speed_mps
# Mach number [-].
float64[] mach
# Flight-path angle [rad], positive climbing.
float64[] flight_path_angle_rad
# Course over ground [rad], from true north, clockwise.
float64[] course_rad
# Heading of the aircraft's nose [rad], from true north, clockwise.
float64[] heading_rad
# Bank angle [rad], positive right wing down.
float64[] bank_angle_rad
# Angle of attack [rad]; for OpenAP types from the zero-lift line, CL over an estimated lift
# slope (the PlanRoute response's message says so).
float64[] angle_of_attack_rad
# Elevator deflection [rad]; NaN where the aircraft model has no pitching-moment data
# (OpenAP types: see ListAircraft's unavailable_series and notes).
float64[] elevator_rad
# Lift coefficient [-].
float64[] lift_coefficient
# Drag coefficient [-].
float64[] drag_coefficient
# Thrust required (applied) [N].
float64[] thrust_n
# Thrust available at this flight condition [N].
float64[] thrust_available_n
# Fuel flow [kg/s].
float64[] fuel_flow_kgps
# Aircraft mass [kg].
float64[] mass_kg
# Ground distance flown since departure [m].
float64[] distance_m
# Cross-track deviation from the planned route [m].
float64[] cross_track_m
# Ground distance remaining to the destination [m].
float64[] distance_to_go_m
# Wind at the aircraft [m/s], toward east (the weather field's, or the constant wind).
float64[] wind_east_mps
# Wind at the aircraft [m/s], toward north.
float64[] wind_north_mps
# Air temperature at the aircraft [K] (the weather field's, or the ISA plus its deviation).
float64[] temperature_k
# True airspeed [m/s] (the same as airspeed_mps): Mach x the speed of sound at temperature_k.
float64[] true_airspeed_mps
