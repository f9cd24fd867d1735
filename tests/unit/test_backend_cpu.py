"""CPU backend speed work: the steps allocate nothing, the thread count does not change the
answers, the fused EOS matches the stand-alone one, and the lagged SPS stress (one neighbour
pass per evaluation) stays close to the seed's two-pass scheme."""

from __future__ import annotations

import dataclasses
import tracemalloc

import numba
import numpy as np
import pytest

from slamsph.cases import DamBreak
from slamsph.physics.eos import tait_pressure
from slamsph.simulation import Simulation
from slamsph.state import FLUID


def make_sim(dx=0.02, **scheme):
    case = DamBreak.from_preset("marin", dx=dx)
    if scheme:
        case = dataclasses.replace(case, scheme=dataclasses.replace(case.scheme, **scheme))
    c0 = case.speed_of_sound()
    s = case.build(c0)
    return Simulation(s.particles, case.scheme, dx=case.dx, c0=c0, domain=s.domain)


def test_steps_allocate_no_arrays():
    sim = make_sim(resort_every=5, filter_every=4)
    for _ in range(12):  # compile everything, make the re-sort's spare arrays
        sim.step()
    n_bytes = sim.particles.n * 8
    tracemalloc.start()
    tracemalloc.reset_peak()
    base = tracemalloc.get_traced_memory()[0]
    for _ in range(20):  # 4 re-sorts, 5 filters
        sim.step()
    peak = tracemalloc.get_traced_memory()[1] - base
    tracemalloc.stop()
    assert peak < n_bytes, f"steps allocated {peak} B (one float array is {n_bytes} B)"


def test_the_neighbour_list_changes_no_answer():
    """The passes over the stored neighbour list, reused while no particle moved by half the
    skin, give the answers of a list rebuilt at every evaluation (skin 0) to round-off: with a
    thin skin (0.02 h, rebuilt when the collapse has moved a particle by 0.01 h: the criterion
    acts) and a thick one (0.5 h: many pairs beyond the support, masked)."""
    steps = 40
    runs = {}
    for skin in (0.0, 0.02, 0.5):
        sim = make_sim(neighbour_skin=skin)
        for _ in range(steps):
            sim.step()
        p = sim.particles
        o = np.argsort(p.pid)
        runs[skin] = (sim.neighbours.builds, {k: getattr(p, k)[o] for k in ("x", "y", "u", "v", "rho")})
    assert runs[0.0][0] == steps + 1  # at every evaluation (the first at the start)
    assert 2 <= runs[0.02][0] <= steps // 4
    assert runs[0.5][0] <= runs[0.02][0]
    for skin in (0.02, 0.5):
        for k, a in runs[0.0][1].items():
            b = runs[skin][1][k]
            scale = 1.0 if k in ("x", "y") else np.abs(a).max()
            assert np.abs(a - b).max() / scale < 1e-10, (skin, k)


def test_pressure_and_ratio_follow_the_density():
    sim = make_sim()
    for _ in range(5):
        sim.step()
    p, w = sim.particles, sim.work
    expect = tait_pressure(p.rho, sim.rho0, sim.b, sim.gamma)
    assert np.allclose(p.p, expect, rtol=1e-13, atol=1e-9)
    assert np.allclose(w.pr, p.p / p.rho ** 2, rtol=1e-13, atol=1e-15)
    assert np.all(p.rho[p.kind != FLUID] >= sim.rho0)


def test_thread_count_does_not_change_the_answers():
    if numba.config.NUMBA_NUM_THREADS < 2:
        pytest.skip("one thread only")
    out = []
    for t in (1, 2):
        numba.set_num_threads(t)
        sim = make_sim()
        for _ in range(10):
            sim.step()
        out.append(sim.particles.copy())
    numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
    for f in ("x", "y", "u", "v", "rho"):
        assert np.array_equal(getattr(out[0], f), getattr(out[1], f)), f


def test_lagged_sps_stays_close_to_the_two_pass_scheme():
    """The lagged stress is one step old; over 100 steps of a dam break the velocities differ
    by a small fraction of the flow speed (measured: ~1e-6 relative; bound 1e-3)."""
    a = make_sim(sps_gradient="current")
    b = make_sim(sps_gradient="lagged")
    assert len(a._passes) == 2 and len(b._passes) == 1
    for _ in range(100):
        a.step()
        b.step()
    ia = np.argsort(a.particles.pid)
    ib = np.argsort(b.particles.pid)
    ua = np.hypot(a.particles.u, a.particles.v)[ia]
    ub = np.hypot(b.particles.u, b.particles.v)[ib]
    rel = np.max(np.abs(ua - ub)) / np.max(ua)
    assert rel < 1e-3, rel
    # the stress itself is the same to first order
    fa = a.particles.kind[ia] == FLUID
    ta = a.work.txx[ia][fa]
    tb = b.work.txx[ib][fa]
    assert np.max(np.abs(ta - tb)) <= 0.05 * np.max(np.abs(ta)) + 1e-12


def test_the_bit_pattern_maximum_is_the_float_maximum():
    """The pair loops take max_j mu_ij (mu >= 0) over the int64 bit patterns of the values
    (``backends.simd``): the same number, exactly, for zeros, subnormals, ordinary values and
    +inf; and a NaN comes out as the maximum instead of vanishing."""
    from numba import njit

    from slamsph.backends.simd import as_bits, from_bits

    @njit
    def bit_max(a):
        best = 0
        for v in a:
            best = max(best, as_bits(abs(v)))
        return from_bits(best)

    rng = np.random.default_rng(5)
    for a in (rng.exponential(1.0, 1000), np.array([0.0, 5e-324, 1e-310, 2.5, 1e300]),
              rng.uniform(0, 1, 17) * 10.0 ** rng.integers(-300, 300, 17), np.array([0.0])):
        assert bit_max(a) == np.max(np.abs(a))
    assert bit_max(np.array([1.0, np.inf, 3.0])) == np.inf
    assert np.isnan(bit_max(np.array([1.0, np.nan, np.inf])))
    assert bit_max(np.array([-4.0, 2.0])) == 4.0  # the loops pass abs(); signs are dropped


def test_the_pair_loops_are_vectorised():
    """The per-particle pair sums of the rates and SPS passes compile to SIMD loops (AVX2
    gathers or wider); a scalar loop here means a term added a branch or a call LLVM cannot
    vectorise (a power, a float max, a ZeroDivisionError check), a 1.4x loss (issue 6)."""
    import re

    sim = make_sim(sps_gradient="current")  # both passes (the default, lagged, has one)
    sim.step()
    checked = 0
    for loop in (sim.scheme.rates, sim.scheme.sps_pass):
        py = loop.py_func
        inner = dict(zip(py.__code__.co_freevars, [c.cell_contents for c in py.__closure__]))
        for name in ("fluid_sums", "gradient_sums"):
            if name in inner:
                asm = "\n".join(inner[name].inspect_asm().values())
                if not re.search(r"\bvgather|\bvmulpd\s+%[yz]mm", asm):
                    pytest.fail(f"{name} is not vectorised")
                checked += 1
    assert checked == 2


def test_probes_may_use_the_cells_of_the_neighbour_list():
    """While the neighbour list is valid the cells of its build serve lookups at the current
    positions (``Simulation.update_cells`` skips the binning): with every particle moved by just
    under half the skin, the same interpolated values as with cells binned now, at points all
    over the fluid and its surface."""
    from slamsph.probes import interpolate_fluid

    sim = make_sim(neighbour_skin=0.5)
    p = sim.particles
    rng = np.random.default_rng(7)
    ang = rng.uniform(0.0, 2.0 * np.pi, p.n)
    step = 0.499 * sim.neighbours.skin
    p.x += step * np.cos(ang)
    p.y += step * np.sin(ang)
    assert sim.neighbours.valid_for(p.x, p.y)
    fl = p.kind == FLUID
    gx, gy = np.meshgrid(np.linspace(p.x[fl].min() - 0.1, p.x[fl].max() + 0.1, 60),
                         np.linspace(p.y[fl].min() - 0.1, p.y[fl].max() + 0.1, 40))
    px, py = gx.ravel(), gy.ravel()
    sim.update_cells()
    kept = sim.cells.cell_of.copy()
    fill_kept, p_kept = interpolate_fluid(sim, px, py, p.p)
    sim.cells.build(p.x, p.y)
    assert np.count_nonzero(sim.cells.cell_of != kept) > 50  # particles changed cells
    fill_now, p_now = interpolate_fluid(sim, px, py, p.p)
    assert np.count_nonzero(fill_now > 0.4) > 100  # points in the water
    assert np.allclose(fill_kept, fill_now, rtol=1e-12, atol=1e-14)
    assert np.allclose(p_kept, p_now, rtol=1e-12, atol=1e-9, equal_nan=True)
