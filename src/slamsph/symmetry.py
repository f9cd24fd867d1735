"""A symmetry (mirror) plane x = x_m: only the half x >= x_m is simulated.

Before every step the particles within ``band`` (the kernel support) of the plane are
mirrored into ghost particles appended after the real ones (kept in place, and only given their
sources' state, while the set of sources is unchanged, so that the stored neighbour list stays
valid; renumbered when the real particles are reordered), and refreshed after the predictor: position x' = 2 x_m - x,
velocity u' = -u, the same v, density, pressure, mass and kind (a body particle's ghost keeps
its body and a mirrored x_ref and wall normal, so the imposed motion places it on the mirror side). Ghosts take
part in every sum as neighbours, never in the integration of the real particles (their own
updates are overwritten at the next refresh). A real fluid particle that crosses the plane is
reflected back. This is the mirror boundary of e.g. Monaghan (1994) / Libersky et al. (1993);
it halves the particle count of a symmetric problem.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numba import njit

from .state import ARRAY_NAMES, FLUID

#: arrays that change sign under the mirror
ODD = ("u", "x_ref", "nx_ref")
#: workspace arrays that change sign under the mirror (x-components, and the shear stress txy)
ODD_WORK = ("ax", "xu", "fbx", "fbm", "txy")  # fbm: a moment changes sign too


@njit(cache=True)
def _reflect_crossers(x, u, kind, n_real, xm):
    for i in range(n_real):
        if kind[i] == FLUID and x[i] < xm:
            x[i] = 2.0 * xm - x[i]
            u[i] = -u[i]


@njit(cache=True)
def _refresh(x, y, u, v, rho, p, src, n_real, xm):
    """The ghosts' state from their sources, mirrored. In one thread: a few thousand ghosts at
    most, fewer than a parallel region pays for (and on a shared machine every parallel region
    can wait a scheduler time slice for a descheduled thread: issue 23)."""
    for k in range(src.shape[0]):
        i = src[k]
        g = n_real + k
        x[g] = 2.0 * xm - x[i]
        y[g] = y[i]
        u[g] = -u[i]
        v[g] = v[i]
        rho[g] = rho[i]
        p[g] = p[i]


@dataclass
class MirrorPlane:
    """Symmetry plane at x = ``x`` with ghosts taken from a band of width ``band`` (m)."""

    x: float
    band: float

    def __post_init__(self):
        self.n_real = None
        self.sources = np.empty(0, np.int64)

    def rebuild(self, sim) -> None:
        """Reflect crossers and choose the ghost sources. When they are the ghosts' sources
        already, the ghosts keep their places (in the order of ``sources``) and are given their
        sources' state in place: no array changes size, so the neighbour list stays valid.
        Otherwise the old ghosts are dropped and new ones appended."""
        p = sim.particles
        n_real = sim.n_real
        _reflect_crossers(p.x, p.u, p.kind, n_real, self.x)
        src = np.nonzero(p.x[:n_real] < self.x + self.band)[0]
        if self.sources.size == src.size and np.array_equal(np.sort(self.sources), src):
            src = self.sources  # the same set: keep the ghosts' order
            if p.n == n_real + src.size:
                for name in ARRAY_NAMES:
                    a = getattr(p, name)
                    a[n_real:] = self._ghost_values(name, a, src)
                sim.mirror_work(src)
                return
        if p.n != n_real:
            for name in ARRAY_NAMES:
                setattr(p, name, np.ascontiguousarray(getattr(p, name)[:n_real]))
        self.sources = src
        for name in ARRAY_NAMES:
            a = getattr(p, name)
            setattr(p, name, np.concatenate([a, self._ghost_values(name, a, src)]))
        sim.resize(n_real + src.size, ghost_sources=src)

    def _ghost_values(self, name: str, a: np.ndarray, src: np.ndarray) -> np.ndarray:
        """The ghosts' values of particle array ``name`` (a) from their sources."""
        if name == "x":
            return 2.0 * self.x - a[src]
        return -a[src] if name in ODD else a[src]

    def renumber(self, new_index: np.ndarray) -> None:
        """The real particles were reordered: particle i is now new_index[i]."""
        self.sources = new_index[self.sources]

    def refresh(self, sim) -> None:
        """Copy the current state of the sources into their ghosts."""
        p = sim.particles
        _refresh(p.x, p.y, p.u, p.v, p.rho, p.p, self.sources, sim.n_real, self.x)
