# One weather file of the planner's weather_dir and what it covers.
# Latitude and longitude in degrees (the one exception to radians, REP 103).

# The name to request it by (PlanRoute weather_id): its file name.
string weather_id
# "grib" or "netcdf"; empty when the file cannot be read.
string file_format
# File size [bytes].
uint64 size_bytes
# False when the file cannot be used; problem then says why.
bool readable
string problem
# Area: latitudes south to north [deg]; longitudes west to east [deg] in -180..180 (west >
# east when the area crosses the antimeridian; -180 and 180 for a global field).
float64 south_latitude_deg
float64 north_latitude_deg
float64 west_longitude_deg
float64 east_longitude_deg
# True when the field goes round the globe in longitude.
bool global_longitude
# Pressure levels [Pa], ascending.
float64[] pressure_levels_pa
# Valid times (UTC), ascending; a field with one time is steady (valid at any time).
builtin_interfaces/Time[] times
# True when the file has temperature (t); otherwise the ISA plus isa_deviation_k is used.
bool has_temperature
