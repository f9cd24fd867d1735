"""Sub-Particle-Scale (SPS) turbulence, Smagorinsky eddy viscosity (Gotoh et al. 2001;
Dalrymple & Rogers 2006, Coast. Eng. 53:141, Eq. 9-11; seed Eq. 9, last term).

Velocity gradient of particle i (fluid), SPH first derivative::

    (d u_a / d x_b)_i = sum_j (m_j / rho_j) (u_a,j - u_a,i) (grad_i W_ij)_b

Strain rate S_ab = (du_a/dx_b + du_b/dx_a)/2, |S| = sqrt(2 S_ab S_ab), nu_t = (Cs dl)^2 |S|,
and the SPS stress per unit density (Favre-averaged eddy-viscosity closure)::

    tau_ab / rho = 2 nu_t S_ab - (2/3) nu_t S_kk delta_ab - (2/3) C_I dl^2 |S|^2 delta_ab

with Cs = 0.12, C_I = 0.0066, dl = the particle spacing. Its acceleration is::

    a_i += sum_j m_j (tau_i / rho_i^2 + tau_j / rho_j^2) . grad_i W_ij

Stored here is tau/rho^2 (``txx, txy, tyy``: tau/rho from ``sps_stress`` divided once by the
particle's density when it is stored), so the pair term needs no division.
"""

from __future__ import annotations

import math

from numba import njit


@njit(inline="always", cache=True)
def sps_stress(dudx, dudy, dvdx, dvdy, cs, ci, dl):
    """tau/rho components (xx, xy, yy) from the velocity gradient (Dalrymple & Rogers 2006, Eq. 10)."""
    sxx = dudx
    syy = dvdy
    sxy = 0.5 * (dudy + dvdx)
    s2 = 2.0 * (sxx * sxx + syy * syy + 2.0 * sxy * sxy)  # |S|^2 = 2 S_ab S_ab
    nut = (cs * dl) ** 2 * math.sqrt(s2)
    iso = -(2.0 / 3.0) * nut * (sxx + syy) - (2.0 / 3.0) * ci * dl * dl * s2
    return 2.0 * nut * sxx + iso, 2.0 * nut * sxy, 2.0 * nut * syy + iso


@njit(inline="always", cache=True)
def no_sps(i, j, txx, txy, tyy, m, gx, gy):
    return 0.0, 0.0


@njit(inline="always", cache=True)
def sps_term(i, j, txx, txy, tyy, m, gx, gy):
    """m_j (tau_i/rho_i^2 + tau_j/rho_j^2) . grad_i W_ij with tau/rho^2 stored (zero on boundaries)."""
    mj = m[j]
    axx = mj * (txx[i] + txx[j])
    axy = mj * (txy[i] + txy[j])
    ayy = mj * (tyy[i] + tyy[j])
    return axx * gx + axy * gy, axy * gx + ayy * gy


@njit(inline="always", cache=True)
def velocity_gradient_term(vj, du, dv, gx, gy):
    """(m_j/rho_j)(v_j - v_i) (x) grad_i W_ij: one pair's share of (du/dx, du/dy, dv/dx, dv/dy)_i
    (du = u_i - u_j, so the sign is flipped here; vj = m_j / rho_j, computed by the loop)."""
    return -vj * du * gx, -vj * du * gy, -vj * dv * gx, -vj * dv * gy


@njit(inline="always", cache=True)
def no_velocity_gradient(vj, du, dv, gx, gy):
    return 0.0, 0.0, 0.0, 0.0
