# A geographic position on the WGS-84 ellipsoid (as geographic_msgs/GeoPoint).
# Latitude and longitude are in degrees (the one exception to radians, REP 103).

# Geodetic latitude [deg], positive north, -90..90.
float64 latitude
# Longitude [deg], positive east, -180..180.
float64 longitude
# Altitude above the reference surface [m].
float64 altitude
