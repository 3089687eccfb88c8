# Named routes. Coordinates as printed in the seed's Table 4.3 (degrees minutes seconds).
default_route: zagreb_london
routes:
  zagreb_london:
    origin:
      name: Zagreb
      latitude: "45 48 51 N"
      longitude: "15 58 40 E"
    destination:
      name: London
      latitude: "51 30 35 N"
      longitude: "0 07 05 W"
