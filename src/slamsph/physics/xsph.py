"""XSPH position correction (Monaghan 1989, J. Comput. Phys. 82:1; seed Eq. 14)::

    dr_i/dt = v_i + eps sum_j (m_j / rho_bar_ij) (v_j - v_i) W_ij,   rho_bar_ij = (rho_i + rho_j)/2

summed over fluid neighbours; eps = 0.5 in the seed study (0 switches it off).
"""

from __future__ import annotations

from numba import njit

from ..state import FLUID


@njit(inline="always", cache=True)
def xsph_term(i, j, rho, m, kind, du, dv, w, irs):
    """(m_j / rho_bar_ij) (v_j - v_i) W_ij for a fluid neighbour j (du = u_i - u_j;
    irs = 1/(rho_i + rho_j), so 1/rho_bar_ij = 2 irs)."""
    if kind[j] != FLUID:
        return 0.0, 0.0
    s = -2.0 * m[j] * w * irs
    return s * du, s * dv


@njit(inline="always", cache=True)
def no_xsph(i, j, rho, m, kind, du, dv, w, irs):
    """XSPH off (eps = 0): the kernel value w is then unused and compiled away."""
    return 0.0, 0.0
