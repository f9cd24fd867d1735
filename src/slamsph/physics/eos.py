"""Tait equation of state (Monaghan 1994, J. Comput. Phys. 110:399, Eq. 3.3; Batchelor 1967)::

    p = B ((rho / rho0)^gamma - 1),   B = c0^2 rho0 / gamma,   gamma = 7

and its inverse rho = rho0 (1 + p / B)^(1/gamma). The speed of sound c0 is a numerical
parameter chosen so that the Mach number stays below about 0.1 (density varies ~1%).
"""

from __future__ import annotations

import numpy as np
from numba import njit, prange

from ..state import FLUID


@njit(inline="always", cache=True)
def tait_pressure(rho, rho0, b, gamma):
    """p = B ((rho/rho0)^gamma - 1)  (Monaghan 1994, Eq. 3.3). For gamma = 7 (the usual value)
    the power is three products (x^7 = (x^2)^2 x^2 x, within a few ulp of the power, 10x
    cheaper here: the integrator evaluates it for every particle twice a step)."""
    x = rho / rho0
    if gamma == 7.0:
        x2 = x * x
        return b * (x2 * x2 * x2 * x - 1.0)
    return b * (x ** gamma - 1.0)


@njit(inline="always", cache=True)
def tait_density(p, rho0, b, gamma):
    """Inverse of the Tait equation: rho = rho0 (1 + p/B)^(1/gamma)."""
    return rho0 * (1.0 + p / b) ** (1.0 / gamma)


def tait_b(c0: float, rho0: float, gamma: float) -> float:
    """B = c0^2 rho0 / gamma, so that c0 = sqrt(dp/drho) at rho = rho0."""
    return c0 * c0 * rho0 / gamma


@njit(parallel=True, cache=True)
def update_pressure(rho, p, kind, rho0, b, gamma):
    """Pressure of every particle from its density. Boundary particles (dynamic boundary,
    Dalrymple & Knio 2000) keep rho >= rho0, as in DualSPHysics (Crespo et al. 2015, Sec. 3.5),
    so that walls never pull fluid with a negative pressure."""
    for i in prange(rho.shape[0]):
        if kind[i] != FLUID and rho[i] < rho0:
            rho[i] = rho0
        p[i] = tait_pressure(rho[i], rho0, b, gamma)


def hydrostatic_density(depth: np.ndarray, *, rho0: float, g: float, b: float, gamma: float) -> np.ndarray:
    """Density giving the hydrostatic pressure rho0 g depth through the Tait equation (depth >= 0)."""
    p = rho0 * g * np.maximum(depth, 0.0)
    return rho0 * (1.0 + p / b) ** (1.0 / gamma)
