# The planner's own choices for OpenAP's aircraft types (cruise_planner/openap_types.py).
# Everything else comes from OpenAP's data (openap 2.6.2 on PyPI, LGPL-3.0): MTOW, OEW, MMO,
# ceiling, wing, engines, drag polar, thrust and fuel-flow models.

# Reference (default) mass of a request that gives none: OEW + fraction x (MTOW - OEW).
# 0.4 is a mid-cruise mass of a medium-range flight (b744: 268 t; a320: 56.8 t; a359: 197 t).
# At it every type but c550 can cruise at OpenAP's typical altitude and Mach under OpenAP's
# own cruise thrust (a388 is the tightest: thrust required 0.97 x available at 12800 m,
# M0.85); the c550 (Citation II) needs more than its cruise thrust at M0.67, 11000 m at any
# mass, and cruises at M0.6. A request's mass_kg overrides it.
reference_mass_fraction: 0.4

# Airfoil efficiency eta (section lift slope / 2 pi) of the DATCOM (Helmbold-Polhamus) lift
# slope, used only for the reported angle of attack: 0.95 is the usual value (Raymer,
# Aircraft Design: A Conceptual Approach, eq. 12.6).
lift_slope_airfoil_efficiency: 0.95
