"""Continuity equation and density diffusion.

Continuity (seed Eq. 7; Monaghan 1992, Annu. Rev. Astron. Astrophys. 30:543, Eq. 2.19)::

    d rho_i / dt = sum_j m_j (u_i - u_j) . grad_i W_ij

Density diffusion, delta-SPH (Molteni & Colagrossi 2009, Comput. Phys. Commun. 180:861, Eq. 9),
written with Brookshaw's Laplacian so that its sign is explicit::

    D_i = 2 delta h c0 sum_j (m_j / rho_j) (rho_i - rho_j) (r_ij . grad_i W_ij) / (|r_ij|^2 + eta^2)

(r_ij . grad_i W_ij < 0, so D_i pulls rho_i toward its neighbours), applied between fluid
particles only.

Fourtakas et al. (2019, Comput. Fluids 190:346, Eq. 10-11) remove the hydrostatic part of the
density difference, which Molteni's term otherwise diffuses (an error in the hydrostatic
pressure that grows with depth)::

    rho_i - rho_j  ->  (rho_i - rho_j) - rho_ij^H,
    rho_ij^H = rho0 ((1 + rho0 g (y_j - y_i) / B)^(1/gamma) - 1)

the density difference of the Tait equation's hydrostatic column between the heights of i and
j (B = c0^2 rho0 / gamma; with g = -gy here). Within a kernel support the argument's excess
x = rho0 g (y_j - y_i) / B is ~1e-3 at Mach 0.1 (x = gamma g dy / c0^2), so (1 + x)^(1/gamma) - 1
is summed as its Taylor series to x^3 there (relative error < 0.2 |x|^3, 2e-10 at |x| = 1e-3;
a power per pair cost ~15% of the force pass) and by the power beyond.
"""

from __future__ import annotations

from numba import njit

from ..state import FLUID


@njit(inline="always", cache=True)
def continuity_term(j, m, du, dv, gx, gy):
    """m_j (u_i - u_j) . grad_i W_ij  (seed Eq. 7)."""
    return m[j] * (du * gx + dv * gy)


@njit(inline="always", cache=True)
def no_diffusion(i, j, rho, m, kind, dx, dy, ir2e, gx, gy, prm):
    return 0.0


@njit(inline="always", cache=True)
def molteni_diffusion(i, j, rho, m, kind, dx, dy, ir2e, gx, gy, prm):
    """delta-SPH density diffusion (Molteni & Colagrossi 2009, Eq. 9), fluid pairs only;
    ir2e = 1/(|r_ij|^2 + eta^2)."""
    if kind[j] != FLUID:
        return 0.0
    return (
        2.0 * prm.delta * prm.h * prm.c0 * (m[j] / rho[j]) * (rho[i] - rho[j])
        * (dx * gx + dy * gy) * ir2e
    )


@njit(inline="always", cache=True)
def _hydrostatic_ratio_minus_one(x, a):
    """(1 + x)^a - 1 (0 where 1 + x <= 0): the Taylor series a x (1 + (a-1)/2 x (1 + (a-2)/3 x))
    for |x| < 1e-3 (relative error a(a-1)(a-2)(a-3)/24 x^4 / (a x) < 0.2 |x|^3 for a in (0, 1]),
    else the power."""
    if abs(x) < 1e-3:
        return a * x * (1.0 + 0.5 * (a - 1.0) * x * (1.0 + (a - 2.0) / 3.0 * x))
    if x <= -1.0:
        return 0.0
    return (1.0 + x) ** a - 1.0


@njit(inline="always", cache=True)
def fourtakas_diffusion(i, j, rho, m, kind, dx, dy, ir2e, gx, gy, prm):
    """Density diffusion without its hydrostatic part (Fourtakas et al. 2019, Eq. 10-11), fluid
    pairs only; dy = y_i - y_j, so rho0 g (y_j - y_i) = rho0 gy dy with gy = -g."""
    if kind[j] != FLUID:
        return 0.0
    rho_h = prm.rho0 * _hydrostatic_ratio_minus_one(prm.rho0 * prm.gy * dy * prm.inv_b, prm.inv_gamma)
    return (
        2.0 * prm.delta * prm.h * prm.c0 * (m[j] / rho[j]) * (rho[i] - rho[j] - rho_h)
        * (dx * gx + dy * gy) * ir2e
    )
