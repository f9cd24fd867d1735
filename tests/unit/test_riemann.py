"""The Riemann-solver terms (Zhang, Hu & Adams 2017, J. Comput. Phys. 335:605): each pair term
against its formula written out here independently, the limiter's cases, and consistency of the
schemes on linear and hydrostatic fields."""

import math

import numpy as np
import pytest

from slamsph.cases import StillWater
from slamsph.config import ConfigError, SchemeConfig
from slamsph.kernels import get_kernel
from slamsph.physics.riemann import riemann_diffusion, riemann_diffusion_fluid, riemann_pressure
from slamsph.scheme import build_scheme
from slamsph.simulation import Simulation
from slamsph.state import FLUID, WALL

C0 = 20.0
RHO0 = 1000.0
NO_GRAD = np.zeros(0)  # the density-gradient arrays that only the Antuono term reads
KINDS = np.array([FLUID, FLUID], np.int8)  # a fluid pair


def _params(eta=3.0, gravity=9.81):
    scheme = build_scheme(SchemeConfig(c0=C0, riemann_eta=eta, gravity=gravity,
                                       diffusion="riemann", pressure="riemann"))
    return scheme.params(dx=0.01, c0=C0)


def _pair(pi, pj, rhoi, rhoj, vi, vj, ri, rj, mj=0.1):
    """Arrays of a two-particle system (i = 0, j = 1) and the pair geometry the loops pass."""
    rho = np.array([rhoi, rhoj])
    pr = np.array([pi, pj]) / rho ** 2
    m = np.array([0.1, mj])
    dx, dy = ri[0] - rj[0], ri[1] - rj[1]
    r = math.hypot(dx, dy)
    du, dv = vi[0] - vj[0], vi[1] - vj[1]
    return rho, pr, m, dx, dy, r, du, dv


def _reference_p_star(pi, pj, vi, vj, ri, rj, eta):
    """The linearised Riemann solution's P* along e = (r_j - r_i)/|r_j - r_i|, written out."""
    e = (np.asarray(rj) - np.asarray(ri)) / np.linalg.norm(np.subtract(rj, ri))
    ul, ur = float(np.dot(vi, e)), float(np.dot(vj, e))
    beta = min(eta * max(ul - ur, 0.0) / C0, 1.0)
    return 0.5 * (pi + pj) + 0.5 * beta * RHO0 * C0 * (ul - ur)


@pytest.mark.parametrize("vi, vj", [
    ((0.3, -0.2), (-0.1, 0.4)),   # approaching along e: dissipation, beta < 1
    ((-0.3, 0.0), (0.2, 0.1)),    # receding: beta = 0, P* = mean pressure
    ((40.0, 0.0), (-40.0, 0.0)),  # fast approach: beta capped at 1
])
def test_riemann_pressure_matches_the_interface_pressure(vi, vj):
    prm = _params()
    ri, rj = (0.0, 0.0), (0.008, -0.003)
    pi, pj, rhoi, rhoj = 1200.0, 800.0, 1001.0, 999.5
    rho, pr, m, dx, dy, r, du, dv = _pair(pi, pj, rhoi, rhoj, vi, vj, ri, rj)
    vol_j = m[1] / rho[1]
    s = riemann_pressure(0, 1, pr, rho, m, KINDS, du, dv, dx, dy, 1.0 / r, vol_j, prm)
    p_star = _reference_p_star(pi, pj, vi, vj, ri, rj, 3.0)
    # a_i = -2 m_j P* / (rho_i rho_j) grad W: s = 2 V_j P* / rho_i
    assert s == pytest.approx(2.0 * vol_j * p_star / rhoi, rel=1e-12)
    if vi[0] < 0:  # the receding pair: no dissipation at all
        assert p_star == pytest.approx(0.5 * (pi + pj), rel=1e-14)


def test_riemann_pressure_without_limiter_is_the_usual_symmetric_form():
    """eta = 0: P* = (p_i + p_j)/2, so the pair force is m_j (p_i + p_j)/(rho_i rho_j) grad W,
    which for equal densities is the standard m_j (p_i/rho_i^2 + p_j/rho_j^2) grad W."""
    prm = _params(eta=0.0)
    rho, pr, m, dx, dy, r, du, dv = _pair(1500.0, 300.0, 1000.0, 1000.0, (1.0, 0.0), (-1.0, 0.0),
                                          (0.0, 0.0), (0.01, 0.0))
    s = riemann_pressure(0, 1, pr, rho, m, KINDS, du, dv, dx, dy, 1.0 / r, m[1] / rho[1], prm)
    assert s == pytest.approx(m[1] * (pr[0] + pr[1]), rel=1e-12)


def test_riemann_diffusion_matches_its_formula_and_vanishes_on_hydrostatics():
    prm = _params()
    kern = get_kernel("cubic")
    h = prm.h
    ri, rj = (0.0, 0.0), (0.006, 0.009)
    rho, pr, m, dx, dy, r, du, dv = _pair(2000.0, 500.0, 1000.6, 999.8, (0, 0), (0, 0), ri, rj)
    fw = kern.fw(r, h)
    gx, gy = fw * dx, fw * dy
    kind = np.array([FLUID, FLUID], np.int8)
    vol_j = m[1] / rho[1]
    d = riemann_diffusion(0, 1, rho, pr, m, kind, dx, dy, 0.0, 1.0 / r, vol_j, gx, gy, NO_GRAD, NO_GRAD, prm)
    # 2 rho_i V_j (-(U* - U_bar)) e . grad W with U* - U_bar = dp / (2 rho0 c0), e = -r_ij / r,
    # dp without the hydrostatic difference rho0 g (y_j - y_i)
    e = -np.array([dx, dy]) / r
    dp = (2000.0 - 500.0) - RHO0 * 9.81 * (rj[1] - ri[1])
    expected = -2.0 * rho[0] * vol_j * dp / (2.0 * RHO0 * C0) * float(np.dot(e, [gx, gy]))
    assert d == pytest.approx(expected, rel=1e-12)
    assert d < 0  # the higher pressure of i is diffused away
    # a hydrostatic pair: no diffusion
    p_h = lambda y: RHO0 * 9.81 * (0.5 - y)  # noqa: E731
    ri_h, rj_h = (0.0, 0.2), (0.004, 0.208)
    rho, pr, m, dx_h, dy_h, r_h, _, _ = _pair(p_h(0.2), p_h(0.208), 1000.0, 1000.0, (0, 0), (0, 0),
                                              ri_h, rj_h)
    fw_h = kern.fw(r_h, h)
    d = riemann_diffusion(0, 1, rho, pr, m, kind, dx_h, dy_h, 0.0, 1.0 / r_h, m[1] / rho[1],
                          fw_h * dx_h, fw_h * dy_h, NO_GRAD, NO_GRAD, prm)
    assert abs(d) < 1e-12
    # with a boundary neighbour: the fluid-only variant (dynamic boundaries) leaves it out
    kind_b = np.array([FLUID, WALL], np.int8)
    rho, pr, m, dx, dy, r, du, dv = _pair(2000.0, 500.0, 1000.6, 999.8, (0, 0), (0, 0), ri, rj)
    args = (0, 1, rho, pr, m, kind_b, dx, dy, 0.0, 1.0 / r, m[1] / rho[1], gx, gy, NO_GRAD, NO_GRAD, prm)
    assert riemann_diffusion_fluid(*args) == 0.0
    assert riemann_diffusion(*args) == pytest.approx(expected, rel=1e-12)


def _still_water(scheme, dx=0.02, t_end=0.05):
    case = StillWater(dx=dx, t_end=t_end, scheme=scheme).validate()
    c0 = case.speed_of_sound()
    s = case.build(c0)
    return Simulation(s.particles, case.scheme, dx=case.dx, c0=c0, domain=s.domain), case


@pytest.mark.parametrize("pressure", ["standard", "riemann"])
def test_pressure_terms_give_the_gradient_of_a_linear_field(pressure):
    """On the initial lattice (at rest, uniform density), a pressure p = a x + b y gives every
    interior fluid particle the acceleration -grad p / rho0 (+ gravity) to within 2%."""
    scheme = SchemeConfig(pressure=pressure, diffusion="riemann" if pressure == "riemann" else "none",
                          sps=False, xsph_eps=0.0, viscosity="none", gravity=0.0, c0=20.0)
    sim, case = _still_water(scheme)
    p = sim.particles
    a, b = 3.0e3, -5.0e3
    p.rho[:] = sim.rho0
    p.p[:] = a * p.x + b * p.y + 1.0e4
    sim.work.pr[:] = p.p / p.rho ** 2
    sim.evaluate()  # (may reorder the particles: the masks come after it)
    p = sim.particles
    f = p.kind == FLUID
    support = 2.0 * sim.h
    inner = f & (p.x > support) & (p.x < case.tank_length - support) & (p.y > support) & \
        (p.y < case.depth - support)
    assert inner.sum() > 50
    np.testing.assert_allclose(sim.work.ax[inner], -a / sim.rho0, rtol=0.02)
    np.testing.assert_allclose(sim.work.ay[inner], -b / sim.rho0, rtol=0.02)
    if pressure == "riemann":  # the density diffusion of a linear field vanishes in the bulk
        assert np.max(np.abs(sim.work.drho[inner])) < 1e-6 * sim.rho0


def test_riemann_options_are_validated():
    with pytest.raises(ConfigError, match="scheme.pressure"):
        SchemeConfig(pressure="godunov").validate()
    with pytest.raises(ConfigError, match="scheme.riemann_eta"):
        SchemeConfig(riemann_eta=-1.0).validate()
    terms = " ".join(build_scheme(SchemeConfig(pressure="riemann", diffusion="riemann")).terms)
    assert "Riemann interface pressure" in terms and "Riemann interface velocity" in terms


def test_renormalised_density_gradient_is_exact_on_a_linear_field_and_its_diffusion_vanishes():
    """Antuono et al. (2010): <grad rho>^L reproduces a linear density field exactly, also at the
    free surface and next to walls where the kernel is truncated, so the delta-SPH term with it
    vanishes on a hydrostatic-like linear field there too (plain Molteni does not at the free
    surface)."""
    for diffusion in ("antuono", "molteni"):
        scheme = SchemeConfig(diffusion=diffusion, sps=False, xsph_eps=0.0, viscosity="none",
                              gravity=0.0, c0=20.0)
        sim, case = _still_water(scheme)
        p = sim.particles
        ax_, ay_ = 0.4, -2.0  # kg/m^4
        p.rho[:] = 1000.0 + ax_ * p.x + ay_ * p.y
        p.p[:] = 0.0
        sim.work.pr[:] = 0.0
        sim.evaluate()
        p = sim.particles
        f = p.kind == FLUID
        if diffusion == "antuono":
            np.testing.assert_allclose(sim.work.grx[f], ax_, rtol=1e-8)
            np.testing.assert_allclose(sim.work.gry[f], ay_, rtol=1e-8)
            assert np.max(np.abs(sim.work.drho[f])) < 1e-9
        else:  # the top rows see a one-sided kernel: Molteni's term diffuses there
            top = f & (p.y > case.depth - sim.h)
            assert np.max(np.abs(sim.work.drho[top])) > 1e-4


def test_tensile_instability_control_takes_the_pressure_difference_under_tension():
    """Sun et al. (2018): p_i >= 0 keeps the sum form, p_i < 0 the difference p_j - p_i (per
    rho^2), which repels particles of equal negative pressure less than the sum would attract."""
    from slamsph.physics.momentum import pressure_term, tic_pressure_term

    prm = _params()
    m = np.array([0.1, 0.12])
    rho = np.array([1000.0, 1000.0])
    args = (1.0, 1.0, 0.01, 0.0, 100.0, 0.1, prm)  # du, dv, dx, dy, ir, vj, prm (unused)
    for p_i, p_j in ((500.0, -200.0), (-300.0, 400.0), (-300.0, -300.0)):
        pr = np.array([p_i, p_j]) / rho ** 2
        s = tic_pressure_term(0, 1, pr, rho, m, KINDS, *args)
        if p_i >= 0:
            assert s == pressure_term(0, 1, pr, rho, m, KINDS, *args)
        else:
            assert s == pytest.approx(m[1] * (pr[1] - pr[0]), rel=1e-14)
    pr = np.full(2, -300.0) / rho ** 2  # equal tension: no force at all
    assert tic_pressure_term(0, 1, pr, rho, m, KINDS, *args) == 0.0


def test_named_schemes_and_the_default():
    """The package default is the Riemann solver on dynamic boundaries (issue 19's choice); the
    seed's scheme and the previous default are one flag away (--scheme seed | fourtakas)."""
    d = SchemeConfig()
    assert (d.pressure, d.diffusion, d.wall, d.density_filter) == ("riemann", "riemann", "dynamic", "none")
    assert SchemeConfig.named("default") == d
    seed = SchemeConfig.named("seed")
    assert (seed.pressure, seed.diffusion, seed.density_filter, seed.filter_every) == ("standard", "none", "mls", 30)
    four = SchemeConfig.named("fourtakas")
    assert (four.pressure, four.diffusion, four.density_filter) == ("standard", "fourtakas", "none")
    with pytest.raises(ConfigError, match="named scheme"):
        SchemeConfig.named("dualsphysics")


def test_run_scheme_flag(tmp_path):
    from slamsph.cli import build_parser
    from slamsph.cli import _load_case

    args = build_parser().parse_args(["run", "wedge", "--scheme", "seed", "--set", "scheme.xsph_eps=0.3"])
    case = _load_case(args)
    assert case.scheme == SchemeConfig.seed(xsph_eps=0.3)


@pytest.mark.parametrize("wall", ["dynamic", "adami"])
def test_still_water_stays_hydrostatic_with_the_default_scheme(wall):
    """The default scheme (Riemann solver) keeps a tank of still water hydrostatic with either
    wall model over 0.5 s (issue 19's check is 2 s, in the validation, at dx = 1 cm): the
    pressure field of the fluid within 1% of rho0 g H of rho0 g (H - y) (RMS over the particles
    below the top two kernel radii, where the kernel is whole), the bottom probe within 2% (the
    Shepard probe a spacing above the floor reads ~1% low with any scheme at this dx, seed and
    Fourtakas alike: it averages the fluid above it), and the water at rest."""
    from slamsph.probes import interpolate_fluid

    scheme = SchemeConfig(wall=wall)
    sim, case = _still_water(scheme, t_end=0.5)
    px, py = case.probe_point
    rho_g = scheme.rho0 * scheme.gravity
    p_ref = rho_g * (case.depth - py)
    ratios = []
    while sim.t < case.t_end:
        sim.step()
        if sim.step_count % 20 == 0 and sim.t > 0.1:
            sim.update_cells()
            _, pr = interpolate_fluid(sim, np.array([px]), np.array([py]), sim.particles.p)
            ratios.append(pr[0] / p_ref)
    ratios = np.array(ratios)
    assert ratios.size > 10
    assert np.all(np.abs(ratios - 1.0) < 0.02), (ratios.min(), ratios.max())
    p = sim.particles
    f = (p.kind == FLUID) & (p.y < case.depth - 4 * sim.h)
    dev = (p.p[f] - rho_g * (case.depth - p.y[f])) / (rho_g * case.depth)
    assert np.sqrt(np.mean(dev ** 2)) < 0.01, np.sqrt(np.mean(dev ** 2))
    speed = np.hypot(p.u[p.kind == FLUID], p.v[p.kind == FLUID])
    assert speed.max() < 0.02 * np.sqrt(scheme.gravity * case.depth), speed.max()
