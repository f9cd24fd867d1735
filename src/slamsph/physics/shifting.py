"""Particle shifting against the clustering and voids of a disordered particle distribution.

Fickian shifting (Lind, Xu, Stansby & Rogers 2012, J. Comput. Phys. 231:1499, Eq. 19-23), with
the coefficient of Skillen et al. (2013, Comput. Methods Appl. Mech. Eng. 265:163) used by
DualSPHysics::

    grad C_i = sum_j (m_j / rho_j) (1 + R (W_ij / W(dx))^n) grad_i W_ij,   R = 0.2, n = 4
    delta r_i = -A h |u_i| dt grad C_i,                                     A = shift_coef

The (1 + R (W/W(dx))^n) factor is the anti-clustering term of Monaghan (2000). Near the free
surface the concentration gradient is not a sign of disorder, so particles there are not
shifted: a particle is at the free surface when div r_i = -sum_j (m_j / rho_j) r_ij . grad_i W_ij
(2 in the bulk in 2D) falls below ``shift_fs_threshold`` (DualSPHysics' ShiftTFS, 1.5 in 2D).
With ``shift_surface = 'tangential'`` a free-surface particle gets instead its shift's part
tangent to the surface, (I - n n) delta r_i with the outward normal n_i of the delta-plus
treatment below (our variant; measured on the 30 deg wedge at dx = 1.6 mm with
``WedgeEntry.face_inset = 0.7``, it halves the swing of the body force: the raw samples' RMS
error 5.0% against 11.1%, README "Body pressure"): the surface's particles rearrange along it,
so the water's top layer does not stay one chain of particles bunching at a wedge's spray root.
Boundary particles take part in the sums (they keep fluid particles from shifting into walls)
but do not move. Shifting moves positions only, so momentum is untouched.

delta-plus shifting (Sun, Colagrossi, Marrone & Zhang 2017, Comput. Methods Appl. Mech. Eng.
315:25, Eq. 10-12, the particle shifting of the delta-plus-SPH model): the same
anti-clustering gradient, with their magnitude and free-surface treatment::

    delta r_i = -CFL Ma (2 h)^2 grad C_i,   Ma = max_j |u_j| / c0

at the free surface (div r_i < ``shift_fs_threshold``) no shift; near it (a free-surface
particle within the kernel) only its component tangent to the surface, (I - n n) delta r_i
with n_i = -sum_j V_j grad_i W_ij / |...| the outward normal; in the bulk the whole shift.
(Sun et al. detect the free surface with the smallest eigenvalue of the renormalisation matrix
and its vicinity with a scan of the kernel; div r is the simpler indicator DualSPHysics uses,
its ShiftTFS, and the vicinity is found by a first pass that flags the free-surface particles:
a div-r band alone cannot tell the rows under a disordered surface from the bulk, where div r
scatters by +-0.15 around 2 for a 25% perturbation of the lattice.)
"""

from __future__ import annotations

import math

from numba import njit

SHIFT_R = 0.2
SHIFT_N = 4


@njit(inline="always", cache=True)
def shift_weight(w, w_dx):
    """1 + R (W_ij / W(dx))^n (Lind et al. 2012, Eq. 23; Monaghan 2000)."""
    q = w / w_dx
    return 1.0 + SHIFT_R * q ** SHIFT_N


@njit(inline="always", cache=True)
def surface_projected(sx, sy, nx, ny, near_surface):
    """The delta-plus free-surface treatment of a shift (sx, sy): whole in the bulk, its part
    tangent to the surface (normal to the unnormalised outward normal (nx, ny)) where a
    free-surface particle is within the kernel (module docstring)."""
    norm = math.sqrt(nx * nx + ny * ny)
    if not near_surface or norm <= 0.0:
        return sx, sy
    ux = nx / norm
    uy = ny / norm
    dn = sx * ux + sy * uy
    return sx - dn * ux, sy - dn * uy
