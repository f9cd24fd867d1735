"""Momentum equation terms (seed Eq. 9).

Pressure gradient, symmetric form (Monaghan 1992, Eq. 3.3)::

    a_i += - sum_j m_j (p_i / rho_i^2 + p_j / rho_j^2) grad_i W_ij

Tensile-instability control (TIC; Sun, Colagrossi, Marrone, Antuono & Zhang 2018, "Multi-
resolution delta-plus-SPH with tensile instability control: towards high Reynolds number
flows", Comput. Phys. Commun. 224:63, their TIC switch of the pressure term): where the pressure
of particle i is negative the pair term takes the pressure difference instead of the sum::

    a_i += - sum_j m_j (p_j/rho_j^2 - p_i/rho_i^2) grad_i W_ij    (p_i < 0)

which removes the clumping of particles under tension (the sum form attracts them). The pair
force is then not antisymmetric (momentum is conserved only where p >= 0).

Laminar viscosity (Lo & Shao 2002, Appl. Ocean Res. 24:275, Eq. 11; seed Eq. 9, 3rd term)::

    a_i += sum_j m_j 4 nu0 (r_ij . grad_i W_ij) / ((rho_i + rho_j)(|r_ij|^2 + eta^2)) v_ij

Artificial viscosity (Monaghan 1992, Eq. 4.1-4.2), the alternative to laminar + SPS::

    a_i += - sum_j m_j Pi_ij grad_i W_ij,
    Pi_ij = -alpha c0 mu_ij / rho_bar_ij  if v_ij . r_ij < 0 else 0,
    mu_ij = h v_ij . r_ij / (|r_ij|^2 + eta^2)

with v_ij = v_i - v_j, r_ij = r_i - r_j, eta^2 = 0.01 h^2. Gravity is added per particle.

Per-particle and per-pair factors are computed once by the loops and passed in: ``pr`` holds
p/rho^2 of every particle (computed with the pressure); per pair ``ir2e`` = 1/(|r_ij|^2 + eta^2)
(shared by the viscosity, the density diffusion and the time step's signal speed), ``irs`` =
1/(rho_i + rho_j) (the viscosity and XSPH) and ``vj`` = m_j / rho_j (the density diffusion and
the velocity gradient): the CPU rates loop gets all three, and the kernel's 1/r, from one
division (``backends.cpu.pair_reciprocals``).
"""

from __future__ import annotations

from numba import njit


@njit(inline="always", cache=True)
def pressure_term(i, j, pr, rho, m, kind, du, dv, dx, dy, ir, vj, prm):
    """Scalar s with a_i += -s grad_i W_ij: s = m_j (p_i/rho_i^2 + p_j/rho_j^2), pr = p/rho^2.
    (The other arguments are those of every pressure term: ``physics.riemann.riemann_pressure``
    reads them; here they are unused and compiled away.)"""
    return m[j] * (pr[i] + pr[j])


@njit(inline="always", cache=True)
def tic_pressure_term(i, j, pr, rho, m, kind, du, dv, dx, dy, ir, vj, prm):
    """``pressure_term`` with tensile-instability control: s = m_j (p_j/rho_j^2 - p_i/rho_i^2)
    where p_i < 0 (module docstring)."""
    pri = pr[i]
    return m[j] * (pr[j] + (pri if pri >= 0.0 else -pri))


@njit(inline="always", cache=True)
def no_viscosity(i, j, rho, m, dx, dy, ir2e, irs, du, dv, gx, gy, prm):
    return 0.0, 0.0


@njit(inline="always", cache=True)
def laminar_viscosity(i, j, rho, m, dx, dy, ir2e, irs, du, dv, gx, gy, prm):
    """Lo & Shao (2002) laminar viscosity: returns its (ax, ay) contribution to particle i
    (irs = 1/(rho_i + rho_j))."""
    s = m[j] * 4.0 * prm.nu0 * (dx * gx + dy * gy) * ir2e * irs
    return s * du, s * dv


@njit(inline="always", cache=True)
def artificial_viscosity(i, j, rho, m, dx, dy, ir2e, irs, du, dv, gx, gy, prm):
    """Monaghan (1992) artificial viscosity: returns its (ax, ay) contribution to particle i
    (irs = 1/(rho_i + rho_j), so 1/rho_bar_ij = 2 irs)."""
    vr = du * dx + dv * dy
    if vr >= 0.0:
        return 0.0, 0.0
    mu = prm.h * vr * ir2e
    pi_ij = -prm.alpha * prm.c0 * mu * (2.0 * irs)
    return -m[j] * pi_ij * gx, -m[j] * pi_ij * gy
