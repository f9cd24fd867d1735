"""Tait equation of state (Monaghan 1994, Eq. 3.3) and its inverse."""

import math

import numpy as np
import pytest

from slamsph.physics.eos import hydrostatic_density, tait_b, tait_density, tait_pressure


@pytest.mark.parametrize("rho", [990.0, 1000.0, 1003.7, 1050.0])
def test_inverse_round_trip(rho):
    b = tait_b(30.0, 1000.0, 7.0)
    p = tait_pressure(rho, 1000.0, b, 7.0)
    assert math.isclose(tait_density(p, 1000.0, b, 7.0), rho, rel_tol=1e-13)


def test_reference_state_and_sound_speed():
    c0, rho0 = 25.0, 1000.0
    b = tait_b(c0, rho0, 7.0)
    assert tait_pressure(rho0, rho0, b, 7.0) == 0.0
    eps = 1e-4
    dpdrho = (tait_pressure(rho0 + eps, rho0, b, 7.0) - tait_pressure(rho0 - eps, rho0, b, 7.0)) / (2 * eps)
    assert math.isclose(math.sqrt(dpdrho), c0, rel_tol=1e-6)


def test_hydrostatic_density_gives_rho_g_depth():
    b = tait_b(20.0, 1000.0, 7.0)
    depth = np.array([0.0, 0.1, 0.5])
    rho = hydrostatic_density(depth, rho0=1000.0, g=9.81, b=b, gamma=7.0)
    p = np.array([tait_pressure(r, 1000.0, b, 7.0) for r in rho])
    assert np.allclose(p, 1000.0 * 9.81 * depth, rtol=1e-12, atol=1e-9)


@pytest.mark.parametrize("gamma", [7.0, 5.0, 7.5])
def test_fused_updates_take_the_tait_equation_for_any_gamma(gamma):
    """The integrator's fused updates run one loop for gamma = 7 (three products) and another
    for any other gamma (the power): both give B((rho/rho0)^gamma - 1) and p/rho^2."""
    from slamsph.backends import cpu_update
    from slamsph.state import FLUID, WALL

    rng = np.random.default_rng(3)
    n = 257
    rho0, b = 1000.0, 2.5e5
    rho = rho0 * (1.0 + 0.02 * rng.standard_normal(n))
    kind = np.where(np.arange(n) % 5 == 0, WALL, FLUID).astype(np.int8)
    p = np.zeros(n)
    pr = np.zeros(n)
    cpu_update.update_pressure(rho, p, pr, kind, rho0, b, gamma)
    want_rho = np.where((kind != FLUID) & (rho < rho0), rho0, rho)
    want_p = b * ((want_rho / rho0) ** gamma - 1.0)
    np.testing.assert_allclose(rho, want_rho, rtol=0, atol=0)
    np.testing.assert_allclose(p, want_p, rtol=1e-12, atol=1e-9 * b)
    np.testing.assert_allclose(pr, want_p / want_rho**2, rtol=1e-12, atol=1e-15)
