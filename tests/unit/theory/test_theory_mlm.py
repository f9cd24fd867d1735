"""The modified Logvinovich model of any symmetric profile (Korobkin 2004; slamsph.theory.mlm)."""

import math

import numpy as np
import pytest

from slamsph.theory import cylinder as cyl
from slamsph.theory import mlm
from slamsph.theory.wagner import wedge


@pytest.mark.parametrize("beta", [10.0, 30.0, 45.0])
def test_wedge_polyline_gives_the_wedge_mlm(beta):
    # the wedge's own MLM (theory.wagner: its cp in closed form, scipy's quad) against the
    # general profile's (Gauss-Legendre): Wagner's c = (pi/2) s / tan(beta), and the same force
    t = math.tan(math.radians(beta))
    prof = mlm.polyline([0.0, 1.0], [0.0, t])
    s = 0.3 * prof.last_depth
    c, dc = mlm.wagner_contact(prof, s)
    assert c == pytest.approx(0.5 * math.pi * s / t, rel=1e-12)
    assert dc == pytest.approx(0.5 * math.pi / t, rel=1e-12)
    assert mlm.force(prof, s) / s == pytest.approx(wedge(beta).force_coefficient("mlm"), rel=1e-9)
    cp = 2 * mlm.pressure(prof, np.array([0.3 * c, 0.6 * c]), s)
    assert cp == pytest.approx(wedge(beta).cp_of_s(np.array([0.3, 0.6]), model="mlm"), rel=1e-12)


def test_polyline_circle_approaches_the_circle():
    th = np.linspace(0.0, 0.5 * math.pi, 2001)
    prof = mlm.polyline(np.sin(th), 1.0 - np.cos(th))
    assert prof.last_depth == pytest.approx(2 * cyl.MLM_LAST_S_OVER_D, rel=1e-5)
    for sd in (0.05, 0.1):
        assert mlm.force(prof, 2 * sd) == pytest.approx(cyl.mlm(sd), rel=2e-3)


def test_flat_bottom_then_deadrise_and_bad_profiles():
    # a flat keel of half-width 0.1 then 20 deg: the contact starts beyond the flat part and the
    # force per depth is above the pure wedge's (the flat part adds to the added mass)
    t = math.tan(math.radians(20.0))
    flat = mlm.polyline([0.0, 0.1, 1.0], [0.0, 0.0, 0.9 * t])
    pure = mlm.polyline([0.0, 1.0], [0.0, t])
    s = 0.02
    assert mlm.wagner_contact(flat, s)[0] > 0.1
    assert mlm.force(flat, s) > mlm.force(pure, s)
    with pytest.raises(ValueError, match="Wagner's contact"):
        mlm.wagner_contact(pure, 1.01 * pure.last_depth)
    for x, y in (([0.0, 1.0, 0.5], [0.0, 0.1, 0.2]), ([0.0, 1.0], [0.0, -0.1]), ([0.1, 1.0], [0.0, 0.1])):
        with pytest.raises(ValueError):
            mlm.polyline(x, y)
