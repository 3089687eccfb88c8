# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The Earth models, one table: each model's name, kernel index, geometry and constants.

Every place that chooses a model's constants or geometry reads :data:`EARTH_MODELS` (as
scipy's ``solve_ivp`` reads its ``METHODS``): the request checks a model's name once, against
this table, and from then on a name is a key of it. The numbers themselves have one home,
``physics.earth`` (the seed's sphere, IERS and WGS-84). The compiled kernels branch on the
model's ``index`` (``p[P_MODEL]``, the ``layout.MODEL_*`` values).

============================  ========  ===========  =======  ===========================
model                         rotating  ellipsoidal  plane    gravity
============================  ========  ===========  =======  ===========================
flat                          no        no           yes      one value (eq. 3.8 at start)
sphere                        no        no           no       eq. 3.8 normal gravity
rotating_sphere               yes       no           no       eq. 3.8 normal gravity
rotating_ellipsoid            yes       yes          no       WGS-84 Somigliana
============================  ========  ===========  =======  ===========================
"""

from dataclasses import dataclass
from typing import Dict, Tuple

from cruise_planner.physics import layout as L
from cruise_planner.physics.earth import EARTH_RADIUS_M
from cruise_planner.physics.earth import EARTH_RATE_RADPS
from cruise_planner.physics.earth import WGS84_EARTH_RATE_RADPS
from cruise_planner.physics.earth import WGS84_FLATTENING
from cruise_planner.physics.earth import WGS84_SEMI_MAJOR_AXIS_M
import numpy as np


@dataclass(frozen=True)
class EarthModel:
    """One Earth model of the planner: what it is and the constants it flies with."""

    name: str
    #: ``layout.MODEL_*``: the kernel's ``p[P_MODEL]``.
    index: int
    #: The Earth turns: Coriolis (and, with it, the transport) terms at ``rate_radps``.
    rotating: bool
    #: The WGS-84 ellipsoid: geodetic latitude, ellipsoidal height, geodesic legs.
    ellipsoidal: bool
    #: The flat model: positions dead-reckoned in the origin's azimuthal equidistant plane.
    plane: bool
    #: m, the sphere's radius, or the ellipsoid's semi-major axis a.
    radius_m: float
    #: The ellipsoid's flattening f (0.0 on the sphere and the plane).
    flattening: float
    #: rad/s, the Earth's rate the model turns at (0.0 when it does not turn).
    rate_radps: float
    #: ``layout.GRAVITY_*``: the model's gravity.
    gravity: int


#: Every model, by name, in the order of their kernel indices.
EARTH_MODELS: Dict[str, EarthModel] = {model.name: model for model in (
    EarthModel('flat', L.MODEL_FLAT, rotating=False, ellipsoidal=False, plane=True,
               radius_m=EARTH_RADIUS_M, flattening=0.0, rate_radps=0.0,
               gravity=L.GRAVITY_CONSTANT),
    EarthModel('sphere', L.MODEL_SPHERE, rotating=False, ellipsoidal=False, plane=False,
               radius_m=EARTH_RADIUS_M, flattening=0.0, rate_radps=0.0,
               gravity=L.GRAVITY_NORMAL),
    EarthModel('rotating_sphere', L.MODEL_ROTATING_SPHERE, rotating=True, ellipsoidal=False,
               plane=False, radius_m=EARTH_RADIUS_M, flattening=0.0,
               rate_radps=EARTH_RATE_RADPS, gravity=L.GRAVITY_NORMAL),
    EarthModel('rotating_ellipsoid', L.MODEL_ROTATING_ELLIPSOID, rotating=True,
               ellipsoidal=True, plane=False, radius_m=WGS84_SEMI_MAJOR_AXIS_M,
               flattening=WGS84_FLATTENING, rate_radps=WGS84_EARTH_RATE_RADPS,
               gravity=L.GRAVITY_SOMIGLIANA),
)}
#: The models' names, in the order of their kernel indices.
MODEL_NAMES: Tuple[str, ...] = tuple(EARTH_MODELS)
#: The models by kernel index (``MODELS_BY_INDEX[int(p[P_MODEL])]``).
MODELS_BY_INDEX: Tuple[EarthModel, ...] = tuple(EARTH_MODELS.values())
#: The most faithful model: every other model's plan is replayed in its world, and a route
#: search works in it when it is requested.
REFERENCE_MODEL = 'rotating_ellipsoid'
#: The models a route search may work in, the most faithful first (the plane has no weather
#: of its own: it reads the field where its dead reckoning takes it).
SEARCH_MODEL_ORDER = ('rotating_ellipsoid', 'rotating_sphere', 'sphere')

if [model.index for model in MODELS_BY_INDEX] != list(range(len(MODELS_BY_INDEX))):
    raise ValueError('EARTH_MODELS must list the models in the order of their kernel indices')


def earth_model(name: str) -> EarthModel:
    """Return the model of a name the request has checked (KeyError for any other)."""
    return EARTH_MODELS[name]


def model_of(params: np.ndarray) -> EarthModel:
    """Return the model of a kernel parameter vector ``p`` (its ``P_MODEL``)."""
    return MODELS_BY_INDEX[int(params[L.P_MODEL])]
