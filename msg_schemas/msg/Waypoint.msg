# A waypoint of a PlanRoute request, flown in order between origin and destination.
#
# Conventions: SI units, the unit in every field name; 0 means "keep" (the level and Mach of
# the leg before).

# Name of the waypoint, or the point itself when position is (0, 0): an airport code (ICAO
# "LOWW" or IATA "VIE"), "LAT,LON" in decimal degrees, or ICAO field-15 coordinates
# ("46N010E", "4630N01030E").
string id
# Position: latitude/longitude in degrees; altitude ignored. (0, 0): resolve id.
GeoPoint position
# New cruise altitude from this waypoint on [m] (a step climb or descent); 0 keeps the level.
float64 altitude_m
# New cruise Mach number from this waypoint on [-]; 0 keeps the Mach.
float64 mach
