"""Fluid particles that leave the domain, or whose density ratio leaves the limit, are retired as
OUT (``slamsph.state``): parked at rest outside the neighbour grid, inert for the rest of the
fluid, counted; the run stops when more than ``max_out_fraction`` of the fluid is out, and a
non-finite particle is never retired."""

import dataclasses

import numpy as np
import pytest

from slamsph.cases import StillWater
from slamsph.config import ConfigError
from slamsph.runner import check_resume_config, case_config_text
from slamsph.simulation import InstabilityError, Simulation
from slamsph.state import FLUID, OUT, concatenate, make_particles

CASE = StillWater(dx=0.05, t_end=0.1)


def _sim(extra: int, *, max_out_fraction: float) -> Simulation:
    """Still water, plus ``extra`` fluid particles 1 m beyond the domain's right side."""
    c0 = CASE.speed_of_sound()
    s = CASE.build(c0)
    p = s.particles
    if extra:
        xmax = s.domain[1]
        far = make_particles(np.full(extra, xmax + 1.0), 0.2 + 0.1 * np.arange(extra),
                             rho=np.full(extra, 1000.0), m=np.full(extra, p.m[0]),
                             kind=np.full(extra, FLUID))
        far.pid[:] = p.pid.max() + 1 + np.arange(extra)
        far.u[:] = 3.0
        p = concatenate([p, far])
    return Simulation(p, CASE.scheme, dx=CASE.dx, c0=c0, domain=s.domain, max_out_fraction=max_out_fraction)


def test_retired_particles_are_parked_at_rest_and_counted():
    sim = _sim(3, max_out_fraction=0.05)
    n_fluid = sim.particles.count(FLUID)
    sim.check()
    p = sim.particles
    out = p.kind == OUT
    assert out.sum() == 3 and sim.out_count() == 3
    assert p.count(FLUID) == n_fluid - 3
    assert np.all(p.u[out] == 0) and np.all(p.v[out] == 0)
    # parked beyond the grid's last cell: no real particle within a kernel support of them
    xp, yp = p.x[out][0], p.y[out][0]
    g = sim.grid
    assert xp > g.xmin + g.ncx * g.cell_size and yp > g.ymin + g.ncy * g.cell_size
    assert sim.first_out["t"] == 0.0 and sim.out_left == 3 and sim.out_density == 0
    for _ in range(20):
        sim.step()
    sim.check()
    p = sim.particles
    out = p.kind == OUT
    assert np.all(p.x[out] == xp) and np.all(p.y[out] == yp) and np.all(p.u[out] == 0)
    assert np.all(np.isfinite(p.rho[out]))


def test_retired_particles_do_not_touch_the_fluid():
    with_out = _sim(3, max_out_fraction=0.05)
    with_out.check()
    plain = _sim(0, max_out_fraction=0.0)
    for _ in range(30):
        with_out.step()
        plain.step()
    a, b = with_out.particles, plain.particles
    ia = np.argsort(a.pid)[: b.n]  # the extra particles have the largest ids
    ib = np.argsort(b.pid)
    for name in ("x", "y", "u", "v", "rho"):
        np.testing.assert_allclose(getattr(a, name)[ia], getattr(b, name)[ib], rtol=1e-12, atol=1e-12,
                                   err_msg=name)


def test_more_out_than_the_limit_stops_the_run():
    sim = _sim(3, max_out_fraction=0.0)
    with pytest.raises(InstabilityError, match="3 of .* fluid particles are out.*3 left the domain"):
        sim.check()
    n = _sim(0, max_out_fraction=0.0).particles.count(FLUID)
    _sim(3, max_out_fraction=3.5 / n).check()  # 3 of n + 3 is within the limit
    with pytest.raises(InstabilityError, match="left the domain"):
        _sim(3, max_out_fraction=2.5 / n).check()


def test_a_particle_with_its_density_out_of_range_is_retired():
    sim = _sim(0, max_out_fraction=0.01)
    fluid = np.flatnonzero(sim.particles.kind == FLUID)
    a, b, c = fluid[:3]
    lim = sim.density_ratio_limit
    sim.particles.rho[a] = 0.99 * sim.rho0 / lim  # torn apart
    sim.particles.rho[b] = 1.01 * sim.rho0 * lim  # crushed
    sim.particles.rho[c] = 1.01 * sim.rho0 / lim  # within the limit
    sim.check()
    kind = sim.particles.kind
    assert kind[a] == OUT and kind[b] == OUT and kind[c] == FLUID
    assert sim.out_density == 2 and sim.out_left == 0
    sim = _sim(0, max_out_fraction=0.0)
    sim.particles.rho[a] = 0.99 * sim.rho0 / lim
    with pytest.raises(InstabilityError, match="1 had a density ratio beyond the limit"):
        sim.check()


def test_a_non_finite_particle_is_reported_not_retired():
    sim = _sim(0, max_out_fraction=0.5)
    sim.particles.x[5] = np.nan
    with pytest.raises(InstabilityError, match="non-finite"):
        sim.check()
    assert sim.out_count() == 0


@pytest.mark.parametrize("bad", [-0.1, 1.0, 2, "0.1", True])
def test_max_out_fraction_is_validated(bad):
    with pytest.raises(ConfigError, match="max_out_fraction"):
        dataclasses.replace(CASE, max_out_fraction=bad).validate()


def test_resume_may_change_max_out_fraction_only():
    saved = case_config_text(CASE)
    check_resume_config(dataclasses.replace(CASE, max_out_fraction=0.01), saved)
    with pytest.raises(ConfigError, match="dx"):
        check_resume_config(dataclasses.replace(CASE, dx=0.04), saved)
