"""Riemann-solver pair terms: the weakly compressible SPH of Zhang, Hu & Adams (2017, J. Comput.
Phys. 335:605-620, "A weakly compressible SPH method based on a low-dissipation Riemann
solver"), as two terms of the scheme: the momentum's interface pressure P* and the continuity
equation's dissipation from the interface velocity U*.

Between particles i (left) and j (right) a one-dimensional Riemann problem is posed along the
unit vector e_ij = (r_j - r_i) / r_ij, with the states U_L = v_i . e_ij, U_R = v_j . e_ij,
p_L = p_i, p_R = p_j. Its linearised (acoustic) solution, with the reference impedance
rho0 c0 (Zhang et al. 2017, Sec. 3, the linearised solver of Toro's textbook)::

    U* = (U_L + U_R)/2 + (p_L - p_R) / (2 rho0 c0)
    P* = (p_L + p_R)/2 + beta rho0 c0 (U_L - U_R) / 2

and their low-dissipation limiter (Sec. 3.2 there) takes the momentum's dissipation only where
the particles approach each other, in proportion to the approach speed::

    beta = min(eta max(U_L - U_R, 0) / c0, 1),   eta = 3 (``riemann_eta``)

The SPH equations with the interface state (Zhang et al. 2017, Sec. 2-3)::

    d rho_i / dt = 2 rho_i sum_j V_j (v_i - v*_ij) . grad_i W_ij,    v* = v_bar + (U* - U_bar) e_ij
    d v_i / dt   = -2 sum_j m_j P*_ij / (rho_i rho_j) grad_i W_ij

With P* = p_bar and v* = v_bar (no dissipation) these are the usual SPH continuity and momentum
equations (the momentum in its (p_i + p_j)/(rho_i rho_j) form). Here:

``riemann_pressure`` (the scheme's pressure term, ``pressure = 'riemann'``)
    s_ij = 2 V_j P*_ij / rho_i, with a_i += -s_ij grad_i W_ij; V_j = m_j / rho_j. The pair force
    m_i s_ij grad_i W_ij is antisymmetric (P* is symmetric in i, j), so momentum is conserved
    and the force on a body is the exact reaction (``Simulation.body_force``).
``riemann_diffusion`` (the scheme's density diffusion, ``diffusion = 'riemann'``)
    the part of the continuity equation that U* - U_bar adds::

        D_i = -2 rho_i sum_j V_j (U* - U_bar)(e_ij . grad_i W_ij)
            = rho_i / (rho0 c0) sum_j V_j dp_ij (r_ij . grad_i W_ij) / r_ij,    r_ij = r_i - r_j

    (r_ij . grad_i W_ij < 0: D_i pulls p_i toward its neighbours' pressures). The continuity
    term itself stays the scheme's m_j v_ij . grad_i W_ij (seed Eq. 7), which differs from
    Zhang's rho_i V_j v_ij . grad_i W_ij only by the density ratio rho_i / rho_j (below 1%
    here). One departure from Zhang et al., in the spirit of Fourtakas et al. (2019): the
    pressure jump is taken without its hydrostatic part, dp_ij = p_i - p_j - rho0 g_y (y_i -
    y_j), so that a hydrostatic column is an exact steady state of the diffusion (Zhang's
    dp = p_i - p_j diffuses the hydrostatic gradient wherever the kernel is truncated: at the
    free surface and, with dynamic boundaries, next to walls). The term acts on every pair
    (boundary particles carry the wall model's pressure: their own with dynamic boundaries,
    the fluid's extrapolated one with ``wall = 'adami'``).

**At walls** (``riemann_wall``). Zhang et al. (2017, Sec. 3.3) pose the fluid-wall Riemann problem
along the wall's normal n_w (unit, into the fluid), with the wall state mirrored, U_R = 2 u_w . n_w
- U_L, U_L = -v_i . n_w: the jump is twice the fluid's approach to the wall, and the dissipation
acts along n_w::

    U_L - U_R = -2 (v_i - v_w) . n_w,   beta_w = min(eta max(U_L - U_R, 0) / c0, 1)
    a_i += 2 V_w D_iw |grad_i W_iw| n_w / rho_i,   D_iw = beta_w rho0 c0 (U_L - U_R) / 2

(``riemann_wall_dissipation``; the mean pressure p_bar of the pair stays in the pair form, and a
wall pair gets no other dissipation: ``riemann_pressure_fluid``). ``riemann_wall = 'pair'`` treats
a boundary neighbour as fluid, along e_ij: fluid sliding *along* a wall then approaches the wall
particles ahead of it and leaves those behind, and the limiter dissipates only the approaching
pairs, a drag of order eta rho0 u_t^2 / 2 on the flow along the wall (the jet up a wedge face
runs at several times the entry speed) whose reaction pulls the body along the flow: measured on
the 45 deg wedge at dx = 1.6 / 0.8 mm, the body force 5.7 / 4.0% above the similarity
solution's (2.5 / 1.3% with the wall form), while the face pressure's own integral was within
1.2 / 0.3%. The wall form is not the default: on the wedges' pressure profiles it is no better
(30 deg, 1.6 mm: cp_max error 15% against 12%, its height 34% against 16%), and on dynamic
boundaries the MARIN dam break at dx = 10 mm loses particles next to the floor with it at
t = 1.06 s (density below 0.77 rho0), which the pair form does not (the Buchner dam break at
10 mm loses them with either form: at 1.11 s with this one, 1.48 s with the pair form).

The continuity dissipation is a density diffusion of coefficient delta_eff = r_ij / (2 h)
(0.25-1 over the kernel support) in the notation of Molteni & Colagrossi (2009): several times
the usual delta = 0.1, with no free parameter.
"""

from __future__ import annotations

from numba import njit

from ..state import FLUID


@njit(inline="always", cache=True)
def limited_dissipation(jump, prm):
    """beta rho0 c0 jump / 2 with beta = min(eta max(jump, 0) / c0, 1): the dissipative part of
    P* for the velocity jump U_L - U_R (Zhang et al. 2017, Sec. 3.2)."""
    beta = min(prm.riemann_eta * max(jump, 0.0) / prm.c0, 1.0)
    return 0.5 * beta * prm.rho0 * prm.c0 * jump


@njit(inline="always", cache=True)
def interface_pressure_term(p_i, p_j, rho_i, approach, vj, dissipate, prm):
    """2 V_j P* / rho_i with P* = (p_i + p_j)/2 + the limited dissipation of ``approach`` =
    U_L - U_R where ``dissipate`` (the mean pressure alone otherwise): the shared body of both
    pressure terms below (scalar arguments only, as ``riemann_density_flux``)."""
    dissipation = limited_dissipation(approach, prm)
    p_star = 0.5 * (p_i + p_j) + (dissipation if dissipate else 0.0)
    return 2.0 * vj * p_star / rho_i


@njit(inline="always", cache=True)
def riemann_pressure(i, j, pr, rho, m, kind, du, dv, dx, dy, ir, vj, prm):
    """s_ij = 2 V_j P*_ij / rho_i (a_i += -s_ij grad_i W_ij) with the limited interface pressure
    of Zhang et al. (2017) on every pair; pr = p / rho^2, du = u_i - u_j, (dx, dy) = r_i - r_j,
    ir = 1/r_ij, vj = m_j / rho_j."""
    rho_i = rho[i]
    rho_j = rho[j]
    approach = -(du * dx + dv * dy) * ir  # U_L - U_R = (v_i - v_j) . e_ij, e_ij = -r_ij / r
    return interface_pressure_term(pr[i] * rho_i * rho_i, pr[j] * rho_j * rho_j, rho_i, approach,
                                   vj, True, prm)


@njit(inline="always", cache=True)
def riemann_pressure_fluid(i, j, pr, rho, m, kind, du, dv, dx, dy, ir, vj, prm):
    """``riemann_pressure`` with the dissipation between fluid particles only: a boundary pair
    keeps the mean pressure, its dissipation is the wall form's (``riemann_wall_dissipation``)."""
    rho_i = rho[i]
    rho_j = rho[j]
    approach = -(du * dx + dv * dy) * ir
    return interface_pressure_term(pr[i] * rho_i * rho_i, pr[j] * rho_j * rho_j, rho_i, approach,
                                   vj, kind[j] == FLUID, prm)


@njit(inline="always", cache=True)
def riemann_wall_dissipation(i, j, kind, wnx, wny, rho, du, dv, fw, r, vj, prm):
    """(a_x, a_y) of the fluid-wall Riemann dissipation along the wall normal (module
    docstring, Zhang et al. 2017 Sec. 3.3): for a boundary neighbour j with unit normal
    (wnx[j], wny[j]) into the fluid, 2 V_j D |grad W| n_j / rho_i with the mirrored jump
    -2 (v_i - v_j) . n_j; (0, 0) for a fluid neighbour. fw = W'(r)/r (grad_i W = fw r_ij)."""
    nx = wnx[j]
    ny = wny[j]
    jump = -2.0 * (du * nx + dv * ny)
    coef = -2.0 * vj * limited_dissipation(jump, prm) * fw * r / rho[i]
    wall = kind[j] != FLUID
    return (coef * nx if wall else 0.0), (coef * ny if wall else 0.0)


@njit(inline="always", cache=True)
def no_wall_term(i, j, kind, wnx, wny, rho, du, dv, fw, r, vj, prm):
    """No wall term (``riemann_wall = 'pair'``, and every scheme without the Riemann pressure)."""
    return 0.0, 0.0


@njit(inline="always", cache=True)
def riemann_density_flux(rho_i, rho_j, p_i, p_j, dx, dy, ir, vj, gx, gy, prm):
    """rho_i V_j dp_ij (r_ij . grad_i W_ij) / (r_ij rho0 c0) with dp_ij = p_i - p_j - rho0 g_y
    (y_i - y_j): the pair flux of both diffusion terms below (scalar arguments only: the CUDA
    backend compiles the terms for the device, where a helper taking arrays fails)."""
    dp = p_i - p_j - prm.rho0 * prm.gy * dy
    return rho_i * vj * dp * (dx * gx + dy * gy) * ir / (prm.rho0 * prm.c0)


@njit(inline="always", cache=True)
def riemann_diffusion(i, j, rho, pr, m, kind, dx, dy, ir2e, ir, vj, gx, gy, grx, gry, prm):
    """The continuity equation's share of the interface velocity U* (Zhang et al. 2017), dp
    without its hydrostatic part (module docstring, ``riemann_density_flux``); every pair
    (boundary particles with the wall model's pressure)."""
    rho_i = rho[i]
    rho_j = rho[j]
    return riemann_density_flux(rho_i, rho_j, pr[i] * rho_i * rho_i, pr[j] * rho_j * rho_j,
                                dx, dy, ir, vj, gx, gy, prm)


@njit(inline="always", cache=True)
def riemann_diffusion_fluid(i, j, rho, pr, m, kind, dx, dy, ir2e, ir, vj, gx, gy, grx, gry, prm):
    """``riemann_diffusion`` between fluid particles only: with dynamic boundaries, whose
    density is their own and which get no diffusion back, a boundary pair would pump density
    into the fluid next to the wall (measured: the face pressure 67% above the theory's on the
    30 deg wedge at dx = 3.2 mm)."""
    rho_i = rho[i]
    rho_j = rho[j]
    d = riemann_density_flux(rho_i, rho_j, pr[i] * rho_i * rho_i, pr[j] * rho_j * rho_j,
                             dx, dy, ir, vj, gx, gy, prm)
    return d if kind[j] == FLUID else 0.0
