# One aircraft type the planner can plan with (cruise_planner_msgs/srv/ListAircraft).
# SI units with the unit in every field name; Mach has none.

# Id for PlanRoute's aircraft field (matched case-insensitively), e.g. "b747", "a320".
string id
# What it is, e.g. "Airbus A320".
string title
# Where its data come from: "seed" (config/aircraft/<id>.yaml) or "openap" (OpenAP 2.6.2).
string source
# Maximum take-off mass [kg].
float64 maximum_takeoff_mass_kg
# Operating empty mass [kg].
float64 operating_empty_mass_kg
# Mass at departure of a request with mass_kg = 0 [kg].
float64 reference_mass_kg
# Maximum operating Mach number [-]; above it a request is INFEASIBLE.
float64 maximum_operating_mach
# Ceiling [m]; above it a request is INFEASIBLE.
float64 ceiling_m
# Wing reference area [m^2].
float64 reference_area_m2
# Number of engines and the engine modelled.
uint8 engine_count
string engine
# Engines the type is offered with.
string[] engine_options
# Typical cruise: a request for this (non-default) aircraft with 0 altitude / Mach flies it.
float64 typical_cruise_altitude_m
float64 typical_cruise_mach
# Trajectory series this type's model cannot give (all NaN there), e.g. "elevator_rad".
string[] unavailable_series
# Where the type's data were missing and what is used instead.
string[] notes
