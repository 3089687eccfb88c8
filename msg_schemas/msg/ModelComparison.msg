# Differences between the flights planned under two Earth models for the same route.
# Signed differences are other_model minus reference_model. Angles in radians (REP 103).

# Earth model taken as the reference (e.g. "flat").
string reference_model
# Earth model compared against it (e.g. "rotating_sphere").
string other_model
# Flight time difference [s], other minus reference.
float64 flight_time_difference_s
# Fuel burned difference [kg], other minus reference.
float64 fuel_difference_kg
# Distance between the two arrival points [m].
float64 arrival_separation_m
# Largest separation between the two tracks [m].
float64 max_track_separation_m
# Largest bank angle difference [rad], other minus reference.
float64 max_bank_difference_rad
