"""Particle shifting (slamsph.physics.shifting, Lind et al. 2012 with Skillen et al. 2013's
coefficient): it pushes particles of a disordered lattice back toward uniformity, leaves the
free surface and particles at rest alone, and moves positions only."""

import numpy as np

from slamsph.config import SchemeConfig
from slamsph.geometry import block
from slamsph.scheme import build_scheme
from slamsph.simulation import Simulation
from slamsph.state import FLUID, make_particles

DX = 0.01


def _perturbed(seed=1, amp=0.25, speed=1.0):
    lat = block(0.0, 0.3, 0.0, 0.3, DX)
    rng = np.random.default_rng(seed)
    d = amp * DX * rng.uniform(-1, 1, size=(2, lat.n))
    p = make_particles(lat.x + d[0], lat.y + d[1], rho=np.full(lat.n, 1000.0), m=np.full(lat.n, 0.1),
                       kind=np.full(lat.n, FLUID))
    p.u[:] = speed
    cfg = SchemeConfig(gravity=0.0, c0=20.0, shifting="fickian")
    sim = Simulation(p, cfg, dx=DX, c0=20.0, domain=(-1, 1, -1, 1))
    return sim, lat, d


def _shifts(sim, dt):
    p, c = sim.particles, sim.cells
    sx, sy = np.zeros(p.n), np.zeros(p.n)
    c.build(p.x, p.y)
    scale = -sim.config.shift_coef * sim.h * dt  # Fickian: -A h dt (times |u_i| in the pass)
    sim.scheme.shifting_pass(p.x, p.y, p.u, p.v, p.rho, p.m, p.kind, c.cell_of, c.cell_start, c.order,
                             sim.grid.ncx, sim.h, DX, scale, sim.config.shift_fs_threshold, sx, sy)
    return sx, sy


def test_shifting_reduces_disorder_and_spares_the_free_surface():
    sim, lat, d = _perturbed()
    p = sim.particles
    order = np.argsort(p.pid)            # back to lattice order
    dt = 2e-4
    sx, sy = _shifts(sim, dt)
    sx, sy = sx[order], sy[order]
    x0, y0 = lat.x, lat.y
    edge = (x0 < 2 * DX) | (x0 > 0.3 - 2 * DX) | (y0 < 2 * DX) | (y0 > 0.3 - 2 * DX)
    inner = (x0 > 4 * DX) & (x0 < 0.3 - 4 * DX) & (y0 > 4 * DX) & (y0 < 0.3 - 4 * DX)
    # the outermost particles are free-surface particles: not shifted (the div r test can miss
    # one that the perturbation pushed inwards: 1 of 116 here)
    outer = (x0 < DX) | (x0 > 0.3 - DX) | (y0 < DX) | (y0 > 0.3 - DX)
    assert np.mean((sx[outer] == 0) & (sy[outer] == 0)) > 0.95
    assert np.count_nonzero(sx[inner]) == inner.sum()
    # inside, shifts point back toward the lattice: they reduce the perturbation
    dot = sx[inner] * d[0][inner] + sy[inner] * d[1][inner]
    assert np.mean(dot) < 0
    before = np.sqrt(np.mean(d[0][inner] ** 2 + d[1][inner] ** 2))
    k = 0.5 * DX / np.max(np.hypot(sx, sy))       # a step of at most half a spacing
    after = np.sqrt(np.mean((d[0][inner] + k * sx[inner]) ** 2 + (d[1][inner] + k * sy[inner]) ** 2))
    assert after < 0.9 * before, (after, before)
    assert edge.sum() > 0


def test_no_shift_at_rest_and_positions_only():
    sim, _, _ = _perturbed(speed=0.0)
    sx, sy = _shifts(sim, 2e-4)
    assert np.all(sx == 0) and np.all(sy == 0)
    sim, _, _ = _perturbed()
    u = sim.particles.u.copy()
    x = sim.particles.x.copy()
    sim._shift(2e-4)
    assert np.array_equal(sim.particles.u, u)
    assert np.max(np.abs(sim.particles.x - x)) > 0


def test_delta_plus_shifting_moves_particles_near_the_surface_only_along_it():
    """Sun et al. (2017): near the free surface the shift is projected on the surface's tangent,
    so the particles under the top surface of a perturbed block are not pushed out through it,
    which the Fickian shift (full gradient, outward toward the lower concentration) does; in the
    bulk both shift back toward the lattice."""
    out = {}
    for kind in ("fickian", "delta-plus"):
        sim, lat, d = _perturbed(amp=0.05)  # mild disorder: the surface's pull dominates
        sim.config = SchemeConfig(gravity=0.0, c0=20.0, shifting=kind)
        sim.scheme = build_scheme(sim.config)
        p = sim.particles
        x_before, y_before = p.x.copy(), p.y.copy()
        sim._shift(2e-4)
        order = np.argsort(p.pid)
        sx = (p.x - x_before)[order]
        sy = (p.y - y_before)[order]
        y0 = lat.y
        band = (y0 > 0.3 - 2 * DX) & (y0 < 0.3 - DX) & (lat.x > 3 * DX) & (lat.x < 0.3 - 3 * DX)  # row 2
        inner = (lat.x > 4 * DX) & (lat.x < 0.3 - 4 * DX) & (lat.y > 4 * DX) & (lat.y < 0.3 - 6 * DX)
        mag = np.mean(np.hypot(sx[band], sy[band]))
        out[kind] = np.mean(sy[band]) / mag
        dot = sx[inner] * d[0][inner] + sy[inner] * d[1][inner]
        assert np.mean(dot) < 0, kind  # the bulk is shifted back toward the lattice
    assert out["fickian"] > 0.3, out  # pushed out through the surface
    assert abs(out["delta-plus"]) < 0.5 * out["fickian"], out


def test_tangential_surface_shift_moves_the_free_surface_along_itself():
    """shift_surface = 'tangential': a free-surface particle of a perturbed block gets its shift's
    part tangent to the surface. On the block's top surface (outward normal +y) the shifts are
    then horizontal: their vertical part is small against the horizontal one, while the plain
    Fickian shift leaves those particles unshifted; the bulk's shifts are the same either way."""
    shifts = {}
    for surface in ("none", "tangential"):
        sim, lat, d = _perturbed(amp=0.05)
        sim.config = SchemeConfig(gravity=0.0, c0=20.0, shifting="fickian", shift_surface=surface)
        sim.scheme = build_scheme(sim.config)
        order = np.argsort(sim.particles.pid)
        sx, sy = _shifts(sim, 2e-4)
        shifts[surface] = (sx[order], sy[order])
    top = (lat.y > 0.3 - DX) & (lat.x > 3 * DX) & (lat.x < 0.3 - 3 * DX)
    inner = (lat.x > 4 * DX) & (lat.x < 0.3 - 4 * DX) & (lat.y > 4 * DX) & (lat.y < 0.3 - 4 * DX)
    sx0, sy0 = shifts["none"]
    sx1, sy1 = shifts["tangential"]
    assert np.mean((sx0[top] == 0) & (sy0[top] == 0)) > 0.95  # the default spares the surface
    moved = np.hypot(sx1[top], sy1[top]) > 0
    assert moved.mean() > 0.9
    # along the surface: the normal (vertical) part is a small fraction of the shift
    assert np.mean(np.abs(sy1[top][moved])) < 0.2 * np.mean(np.abs(sx1[top][moved]))
    assert np.array_equal(sx0[inner], sx1[inner]) and np.array_equal(sy0[inner], sy1[inner])


def test_tangential_surface_shift_needs_fickian_shifting():
    import pytest

    from slamsph.config import ConfigError

    with pytest.raises(ConfigError, match="shift_surface"):
        SchemeConfig(shifting="delta-plus", shift_surface="tangential").validate()
    with pytest.raises(ConfigError, match="shift_surface"):
        SchemeConfig(shifting="fickian", shift_surface="normal").validate()
    SchemeConfig(shifting="fickian", shift_surface="tangential").validate()
