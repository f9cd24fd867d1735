"""The wedge's boundary lattice (``geometry.wedge_body``) and its inset (``WedgeEntry.face_inset``)."""

import math

import numpy as np
import pytest

from slamsph.geometry import wedge_body


def _face_distance(lat, deadrise):
    """Distance of each particle inside the right face (the line through the apex at the
    deadrise angle), for the particles right of the centre line and below the lid."""
    b = math.radians(deadrise)
    return lat.x * math.sin(b) * -1.0 + lat.y * math.cos(b)


@pytest.mark.parametrize("deadrise", [30.0, 45.0])
@pytest.mark.parametrize("inset", [0.0, 0.4, 0.7])
def test_inset_moves_the_face_layers_inside(deadrise, inset):
    dx, layers = 0.004, 3
    lat = wedge_body(deadrise, 0.2, dx, layers, centreline=False, inset=inset)
    right = lat.x > 0
    d = _face_distance(lat, deadrise)[right] / dx
    # the first layer lies (0.5 + inset) dx inside the face, and no particle nearer
    assert d.min() == pytest.approx(0.5 + inset, abs=1e-9)
    first = np.abs(d - (0.5 + inset)) < 1e-6
    # ... along the whole face: from next to the apex up to the lid, which starts dx/2 below
    # the top (the layer's points are dx apart along the face, dx sin(beta) apart in height)
    b = math.radians(deadrise)
    along = (lat.x * math.cos(b) + lat.y * math.sin(b))[right][first]
    top = 0.1 * math.tan(b)
    y_max = lat.y[right][first].max()
    assert along.min() < 2 * dx
    assert top - 0.5 * dx - dx * math.sin(b) - 1e-12 < y_max <= top - 0.5 * dx + 1e-12
    # no two particles closer than half a spacing: the lid stays clear of the moved layers
    xy = np.column_stack([lat.x, lat.y])
    gaps = np.sqrt(((xy[:, None, :] - xy[None, :, :]) ** 2).sum(-1)) + np.eye(len(xy)) * dx
    assert gaps.min() > 0.5 * dx - 1e-12


def test_zero_inset_is_the_seed_lattice():
    """inset = 0 leaves the lattice as it was (first layer dx/2 inside the face)."""
    a = wedge_body(30.0, 0.2, 0.004, 3, centreline=True)
    b = wedge_body(30.0, 0.2, 0.004, 3, centreline=True, inset=0.0)
    assert np.array_equal(a.x, b.x) and np.array_equal(a.y, b.y)
    assert _face_distance(a, 30.0)[a.x > 0].min() / 0.004 == pytest.approx(0.5, abs=1e-9)
