# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
What the demo plans: the two cases, the three Earth models and the pairs it compares.

The wind case: a constant westerly of 40 m/s (air moving toward the east, wind_mps.x = +40),
a typical jet-stream wind at 11 km over Europe in winter. Zagreb-London flies west-north-west,
so it is mostly a headwind (about 33 m/s) with a crosswind from the south-west (about 22 m/s):
longer flight, more fuel, and a heading that differs from the course.

The models are requested explicitly, in this order; the planner compares every pair in
request order (the earlier one is the reference). The seed compares the model without
Coriolis with the one with it (its Figures 5.1-5.6); the demo shows that pair and the flat
plan against the rotating sphere.
"""

#: The wind case's constant wind (see the module docstring), m/s toward east and north.
WIND_EAST_MPS = 40.0
WIND_NORTH_MPS = 0.0
#: (route_id, figure file prefix) of the calm case and of the wind case.
CASES = (('zagreb_london', ''), ('zagreb_london_wind', 'wind_'))
WIND_CASE = 'zagreb_london_wind'
#: Earth models of every request, in request order.
MODELS = ('flat', 'sphere', 'rotating_sphere')
#: The compared pairs (reference, other) the tables show, and what each difference shows.
SHOWN_PAIRS = {
    ('flat', 'rotating_sphere'):
        "the Earth's curvature and rotation together (the flat plan flies one constant "
        'course, a rhumb line on the real Earth, and ends away from the destination)',
    ('sphere', 'rotating_sphere'):
        "the Earth's rotation alone, the seed's comparison without and with Coriolis (both "
        'hold the great circle; the rotating one banks against Coriolis, and its weight '
        'changes with its speed toward east or west: Eötvös)',
}


def wind_of(route_id):
    """Return the (east, north) wind of a case, m/s."""
    return (WIND_EAST_MPS, WIND_NORTH_MPS) if route_id == WIND_CASE else (0.0, 0.0)
