"""Kernel moments and symmetry (Monaghan 2005, Rep. Prog. Phys. 68:1703, Sec. 2: a kernel must
integrate to one and its gradient must be odd)."""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from slamsph.kernels import KERNELS, get_kernel

NAMES = sorted(KERNELS)


@pytest.mark.parametrize("name", NAMES)
def test_integral_is_one(name):
    k = get_kernel(name)
    h = 0.37
    val, _ = quad(lambda r: 2 * math.pi * r * k.w(r, h), 0, k.support * h, points=[h], limit=200)
    assert abs(val - 1.0) < 1e-10


@pytest.mark.parametrize("name, h_factor", [("cubic", 1.3), ("cubic", 2.0), ("wendland", 2.2)])
def test_lattice_sum_is_one(name, h_factor):
    """sum_j W(x_i - x_j) dx^2 = 1 to 1e-3 on a square lattice (the issue's criterion).

    Measured lattice-sum errors: cubic 1.3: -5e-5, 1.5: 3.4e-3, 2.0: -4e-5; Wendland C2 1.3:
    1.0e-2, 1.5: 5.1e-3, 2.0: 1.2e-3, 2.2: 8.5e-4 -- Wendland needs a larger h/dx for the same accuracy."""
    k = get_kernel(name)
    dx = 0.01
    h = h_factor * dx
    n = int(k.support * h_factor) + 2
    g = np.arange(-n, n + 1) * dx
    xx, yy = np.meshgrid(g, g)
    r = np.hypot(xx, yy).ravel()
    s = sum(k.w(float(ri), h) for ri in r) * dx * dx
    assert abs(s - 1.0) < 1e-3


@pytest.mark.parametrize("name, h_factor, tol", [("cubic", 1.3, 1.5e-2), ("cubic", 2.0, 1e-3),
                                                 ("wendland", 2.0, 1e-3)])
def test_lattice_gradient_moment(name, h_factor, tol):
    """sum_j (x_j - x_i) (dW/dx_i)_ij V_j = +1 (the SPH gradient of f = x, first-order
    consistency) and sum_j grad W = 0 by symmetry. Measured on the square lattice: cubic
    h = 1.3 dx: 1 + 1.05e-2 (the uncorrected SPH gradient is 1% off at the default h), h = 2 dx:
    1 - 9e-4; Wendland 1.3: 1 - 2.6e-2, 2.0: 1 - 8e-4."""
    k = get_kernel(name)
    dx = 0.01
    h = h_factor * dx
    g = np.arange(-8, 9) * dx
    xx, yy = np.meshgrid(g, g)
    xj, yj = xx.ravel(), yy.ravel()
    r = np.hypot(xj, yj)
    m = r > 0
    fw = np.array([k.dwdr(float(ri), h) / ri for ri in r[m]])
    gx = fw * (0 - xj[m])  # grad_i W_ij with x_i = 0
    gy = fw * (0 - yj[m])
    assert abs(np.sum(xj[m] * gx) * dx * dx - 1.0) < tol
    assert abs(np.sum(gx)) < 1e-9 and abs(np.sum(gy)) < 1e-9


@pytest.mark.parametrize("name", NAMES)
def test_gradient_is_odd_and_matches_derivative(name):
    k = get_kernel(name)
    h = 0.02
    rng = np.random.default_rng(1)
    for _ in range(50):
        dxy = rng.uniform(-2.2 * h, 2.2 * h, size=2)
        r = float(np.hypot(*dxy))
        if r == 0:
            continue
        gi = k.dwdr(r, h) / r * dxy  # grad_i W_ij, r_ij = dxy
        gj = k.dwdr(r, h) / r * (-dxy)  # grad_j W_ji
        assert np.allclose(gi, -gj, rtol=0, atol=0)
        eps = 1e-7 * h
        num = (k.w(r + eps, h) - k.w(r - eps, h)) / (2 * eps)
        assert abs(num - k.dwdr(r, h)) < 1e-5 * abs(k.w(0.0, h)) / h


@pytest.mark.parametrize("name", NAMES)
def test_compact_support_and_positivity(name):
    k = get_kernel(name)
    h = 0.01
    rs = np.linspace(0, 3 * h, 301)
    w = np.array([k.w(float(r), h) for r in rs])
    assert np.all(w >= 0)
    assert np.all(w[rs >= k.support * h] == 0)
    assert np.all(np.diff(w) <= 1e-12)  # monotone decreasing


def test_cubic_normalisation_constant_is_the_seed_one():
    """alpha_D = 10 / (7 pi h^2) (seed Eq. 4): W(0) = alpha_D."""
    k = get_kernel("cubic")
    h = 0.3
    assert math.isclose(k.w(0.0, h), 10 / (7 * math.pi * h * h), rel_tol=1e-14)


def test_unknown_kernel_is_a_clear_error():
    with pytest.raises(ValueError, match="kernel"):
        get_kernel("gaussian")


@pytest.mark.parametrize("name", ["cubic", "wendland"])
def test_gradient_factors_are_dwdr_over_r(name):
    """fw(r, h) and fw_ir(r, 1/r, h) (the loops' gradient factors) equal dW/dr / r over the
    support and beyond it, to a few ulp."""
    k = get_kernel(name)
    h = 0.013
    for r in np.linspace(1e-4 * h, 2.2 * h, 401):
        want = k.dwdr(r, h) / r
        for got in (k.fw(r, h), k.fw_ir(r, 1.0 / r, h)):
            assert abs(got - want) <= 1e-13 * abs(k.dwdr(0.5 * h, h) / (0.5 * h))


def test_cubic_gradient_factor_at_zero_distance_is_finite():
    """Two particles at one point (r = 0): the inner shell's limit, no division by zero, also
    under numba's Python error model (which raises ZeroDivisionError)."""
    from numba import njit

    cubic_fw = get_kernel("cubic").fw

    @njit  # numba's default error model: a division by zero would raise
    def fw(r, h):
        return cubic_fw(r, h)

    h = 0.01
    assert np.isfinite(fw(0.0, h))
    assert fw(0.0, h) == pytest.approx(cubic_fw(1e-9 * h, h), rel=1e-6)
