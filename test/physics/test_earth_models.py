# Copyright 2026 The cruise_planner authors
# SPDX-License-Identifier: Apache-2.0
"""
The Earth-model table: its constants against independent sources, and the one place read.

- The ellipsoid is geographiclib's WGS-84 (a, f); the spheres are the seed's 6371 km sphere;
  the rates are IERS's sidereal rate and WGS-84's defining one; gravity by kind.
- A plan's kernel parameters carry the table's index, radius, flattening and rate.
- No module of the package but the table chooses a model by comparing its name.
"""

from pathlib import Path
import re

from cruise_planner.physics import layout as L
from cruise_planner.physics.earth_models import earth_model, EARTH_MODELS, MODEL_NAMES
from cruise_planner.physics.earth_models import model_of, MODELS_BY_INDEX
from cruise_planner.physics.packing import kernel_parameters
from geographiclib.geodesic import Geodesic
import pytest

PACKAGE = Path(__file__).resolve().parents[2] / 'cruise_planner'


def test_the_ellipsoid_is_geographiclibs_wgs84_and_the_spheres_the_seeds():
    ellipsoid = earth_model('rotating_ellipsoid')
    assert (ellipsoid.radius_m, ellipsoid.flattening) == (Geodesic.WGS84.a, Geodesic.WGS84.f)
    for name in ('flat', 'sphere', 'rotating_sphere'):
        assert (earth_model(name).radius_m, earth_model(name).flattening) == (6371000.0, 0.0)


def test_rates_gravity_and_geometry_by_model():
    table = {name: (m.rotating, m.ellipsoidal, m.plane, m.rate_radps, m.gravity)
             for name, m in EARTH_MODELS.items()}
    assert table == {
        'flat': (False, False, True, 0.0, L.GRAVITY_CONSTANT),
        'sphere': (False, False, False, 0.0, L.GRAVITY_NORMAL),
        'rotating_sphere': (True, False, False, 7.2921159e-5, L.GRAVITY_NORMAL),
        'rotating_ellipsoid': (True, True, False, 7.292115e-5, L.GRAVITY_SOMIGLIANA)}
    assert [m.index for m in MODELS_BY_INDEX] == [
        L.MODEL_FLAT, L.MODEL_SPHERE, L.MODEL_ROTATING_SPHERE, L.MODEL_ROTATING_ELLIPSOID]
    assert MODEL_NAMES == tuple(m.name for m in MODELS_BY_INDEX)


@pytest.mark.parametrize('name', MODEL_NAMES)
def test_a_plans_parameters_carry_its_models_constants(name, zagreb_london, b747, settings):
    params, _ = kernel_parameters(zagreb_london, b747, name, settings)
    model = EARTH_MODELS[name]
    assert model_of(params) is model
    assert params[L.P_RADIUS] == model.radius_m
    assert params[L.P_FLATTENING] == model.flattening
    assert params[L.P_EARTH_RATE] == model.rate_radps
    assert params[L.P_GRAVITY_MODEL] == model.gravity


def test_no_module_but_the_table_chooses_a_model_by_its_name():
    """A model's name is compared only in earth_models.py (demo and plot tables name them)."""
    compared = re.compile(r"""[=!]= *['"](flat|sphere|rotating_sphere|rotating_ellipsoid)['"]"""
                          r"""|['"](flat|sphere|rotating_sphere|rotating_ellipsoid)['"] *"""
                          r"""(not )?in """)
    found = [f'{path.relative_to(PACKAGE)}:{number}'
             for path in PACKAGE.rglob('*.py') if path.name != 'earth_models.py'
             for number, line in enumerate(path.read_text().splitlines(), 1)
             if compared.search(line)]
    assert found == []
