"""Smoothing kernels in 2D, as plain njit scalar functions of the distance r and smoothing length h.

Each kernel provides ``W(r, h)`` and ``dW/dr(r, h)`` (a scalar; the gradient is
``grad_i W_ij = dW/dr * (r_i - r_j) / r``) and a support radius factor: W vanishes for
r >= support * h.

Kernels
-------
cubic spline
    Monaghan & Lattanzio (1985), A&A 149:135; 2D normalisation alpha_D = 10 / (7 pi h^2), as in the
    seed study (Farsi et al., Eq. 4)::

        W = alpha_D * (1 - 1.5 q^2 + 0.75 q^3)   0 <= q < 1
            alpha_D * 0.25 (2 - q)^3            1 <= q < 2
            0                                   q >= 2,      q = r / h

Wendland C2
    Wendland (1995), Adv. Comput. Math. 4:389; in the form used by DualSPHysics (Crespo et al.
    2015, Comput. Phys. Commun. 187:204, Eq. 5) with 2D alpha_D = 7 / (4 pi h^2)::

        W = alpha_D * (1 - q/2)^4 (2 q + 1)      0 <= q < 2
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from numba import njit

CUBIC_SUPPORT = 2.0
WENDLAND_SUPPORT = 2.0


@njit(inline="always", cache=True)
def cubic_w(r, h):
    """Cubic spline W(r, h), 2D (Monaghan & Lattanzio 1985; seed Eq. 4). (q = r * (1/h): in a
    pair loop the same q as ``cubic_fw``'s, computed once, and no division per pair.)"""
    q = r * (1.0 / h)
    alpha = 10.0 / (7.0 * math.pi * h * h)
    if q < 1.0:
        return alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
    if q < 2.0:
        t = 2.0 - q
        return alpha * 0.25 * t * t * t
    return 0.0


@njit(inline="always", cache=True)
def cubic_dwdr(r, h):
    """dW/dr of the 2D cubic spline (derivative of seed Eq. 4 with respect to r)."""
    q = r / h
    alpha = 10.0 / (7.0 * math.pi * h * h)
    if q < 1.0:
        return alpha / h * (-3.0 * q + 2.25 * q * q)
    if q < 2.0:
        t = 2.0 - q
        return -alpha / h * 0.75 * t * t
    return 0.0


@njit(inline="always", cache=True)
def cubic_fw_ir(r, ir, h):
    """(dW/dr) / r of the 2D cubic spline, the factor of grad_i W_ij = fw (r_i - r_j), given
    ir = 1/r (the rates loop has it from its one division per pair,
    ``backends.cpu.pair_reciprocals``); the inner shell (q < 1) does not use it."""
    ih = 1.0 / h
    q = r * ih
    alpha = 10.0 / (7.0 * math.pi * h * h)
    if q < 1.0:
        return alpha * ih * ih * (-3.0 + 2.25 * q)
    if q < 2.0:
        t = 2.0 - q
        return -alpha * ih * 0.75 * t * t * ir
    return 0.0


@njit(inline="always", cache=True)
def cubic_fw(r, h):
    """``cubic_fw_ir`` computing 1/r itself, only where the outer shell (r >= h) needs it: no
    division in the inner shell, none by r = 0."""
    return cubic_fw_ir(r, 1.0 / r if r >= h else 0.0, h)


@njit(inline="always", cache=True)
def wendland_w(r, h):
    """Wendland C2 W(r, h), 2D, alpha_D = 7/(4 pi h^2) (Wendland 1995; Crespo et al. 2015 Eq. 5)."""
    q = r * (1.0 / h)
    if q >= 2.0:
        return 0.0
    alpha = 7.0 / (4.0 * math.pi * h * h)
    t = 1.0 - 0.5 * q
    return alpha * t * t * t * t * (2.0 * q + 1.0)


@njit(inline="always", cache=True)
def wendland_dwdr(r, h):
    """dW/dr of the 2D Wendland C2 kernel: alpha_D / h * (-5 q) (1 - q/2)^3."""
    q = r / h
    if q >= 2.0:
        return 0.0
    alpha = 7.0 / (4.0 * math.pi * h * h)
    t = 1.0 - 0.5 * q
    return -alpha / h * 5.0 * q * t * t * t


@njit(inline="always", cache=True)
def wendland_fw(r, h):
    """(dW/dr) / r of the Wendland C2 kernel: -5 alpha_D / h^2 (1 - q/2)^3 (no division by r)."""
    ih = 1.0 / h
    q = r * ih
    if q >= 2.0:
        return 0.0
    alpha = 7.0 / (4.0 * math.pi * h * h)
    t = 1.0 - 0.5 * q
    return -5.0 * alpha * ih * ih * t * t * t


@njit(inline="always", cache=True)
def wendland_fw_ir(r, ir, h):
    """``wendland_fw`` (which needs no 1/r) with the signature of ``cubic_fw_ir``."""
    return wendland_fw(r, h)


@dataclass(frozen=True)
class Kernel:
    """A kernel: its name, W, dW/dr (njit functions), support radius in units of h,
    fw(r, h) = (dW/dr)/r (the loops' gradient factor, cheaper than dwdr(r, h) / r) and
    fw_ir(r, ir, h), the same given ir = 1/r (the rates loops)."""

    name: str
    w: object
    dwdr: object
    support: float
    fw: object = None
    fw_ir: object = None


KERNELS = {
    "cubic": Kernel("cubic", cubic_w, cubic_dwdr, CUBIC_SUPPORT, cubic_fw, cubic_fw_ir),
    "wendland": Kernel("wendland", wendland_w, wendland_dwdr, WENDLAND_SUPPORT, wendland_fw,
                       wendland_fw_ir),
}


def get_kernel(name: str) -> Kernel:
    """Return the kernel named ``name`` ('cubic' or 'wendland'); ValueError otherwise."""
    try:
        return KERNELS[name]
    except KeyError:
        raise ValueError(
            f"scheme.kernel = {name!r} is not a known kernel; choose one of {sorted(KERNELS)}"
        ) from None
