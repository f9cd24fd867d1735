"""Particle state: a structure of arrays (float64), one entry per particle.

``kind`` tells fluid particles from boundary particles. Boundary particles are dynamic boundary
particles (Dalrymple & Knio 2000): they carry density and pressure like the fluid, but their
positions are fixed (``WALL``) or follow the imposed motion of a rigid body (``BODY``).
A fluid particle that leaves the domain (water thrown out of an open tank) is retired as ``OUT``:
it keeps its mass for the books but is parked, at rest, outside the neighbour grid, where it meets
only other retired particles, and every loop treats it as a boundary particle without fluid
neighbours (the "excluded" particles of DualSPHysics, Dominguez et al. 2022, Comp. Part. Mech. 9).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

FLUID = 0
WALL = 1
BODY = 2
OUT = 3

#: per-particle arrays, in the order they are stored and reordered
ARRAY_NAMES = ("x", "y", "u", "v", "rho", "p", "m", "kind", "body", "x_ref", "y_ref", "nx_ref",
               "ny_ref", "pid")
#: arrays an older checkpoint may lack (``io.checkpoint`` takes them from the case's build)
OPTIONAL_ARRAY_NAMES = ("nx_ref", "ny_ref")


@dataclass
class Particles:
    """Structure of arrays for all particles.

    x, y      position (m)
    u, v      velocity (m/s)
    rho       density (kg/m^3)
    p         pressure (Pa)
    m         mass per unit width (kg/m)
    kind      FLUID, WALL, BODY or OUT (int8)
    body      index of the rigid body a BODY particle belongs to, -1 otherwise (int32)
    x_ref, y_ref  position relative to the body's reference point (BODY particles; 0 otherwise)
    nx_ref, ny_ref  unit normal of the wall at a boundary particle, into the fluid: in the body's
              frame at theta = 0 for BODY particles (as x_ref, y_ref), fixed for WALL particles;
              0 for fluid (``geometry``; read by the wall-normal Riemann dissipation)
    pid       a stable particle id (int64): arrays are reordered by cell, ids follow the particles
    """

    x: np.ndarray
    y: np.ndarray
    u: np.ndarray
    v: np.ndarray
    rho: np.ndarray
    p: np.ndarray
    m: np.ndarray
    kind: np.ndarray
    body: np.ndarray
    x_ref: np.ndarray
    y_ref: np.ndarray
    nx_ref: np.ndarray
    ny_ref: np.ndarray
    pid: np.ndarray

    @property
    def n(self) -> int:
        return int(self.x.shape[0])

    def count(self, kind: int) -> int:
        return int(np.count_nonzero(self.kind == kind))

    def copy(self) -> "Particles":
        return Particles(**{name: getattr(self, name).copy() for name in ARRAY_NAMES})

    def take(self, order: np.ndarray, scratch: dict | None = None) -> None:
        """Reorder every array by the permutation ``order``. With ``scratch`` (a dict kept by
        the caller, holding one spare float64 array) nothing is allocated after the first call
        (see ``take_into``)."""
        for name in ARRAY_NAMES:
            a = getattr(self, name)
            if scratch is None:
                setattr(self, name, np.ascontiguousarray(a[order]))
            else:
                setattr(self, name, take_into(a, order, scratch))

    def as_dict(self) -> dict[str, np.ndarray]:
        return {name: getattr(self, name) for name in ARRAY_NAMES}


def take_into(a: np.ndarray, order: np.ndarray, scratch: dict) -> np.ndarray:
    """a[order] with one spare array of 8 bytes per particle (``scratch['spare']``, made once)
    for every dtype: a float64 array is gathered into the spare, which takes its place (a
    becomes the spare); a narrower one (int8, int32, int64) is gathered into a view of the
    spare's bytes and copied back into a. (One spare per dtype would cost 13 B/particle more.)"""
    spare = scratch.get("spare")
    if spare is None or spare.shape[0] != a.shape[0]:
        spare = np.empty(a.shape[0])
    if a.dtype == spare.dtype:
        np.take(a, order, out=spare, mode="clip")  # 'clip': unbuffered (order is a permutation)
        scratch["spare"] = a
        return spare
    if a.itemsize > spare.itemsize:
        raise TypeError(f"cannot reorder an array of {a.dtype} through a float64 spare")
    scratch["spare"] = spare
    tmp = spare.view(np.uint8)[: a.nbytes].view(a.dtype)
    np.take(a, order, out=tmp, mode="clip")
    a[:] = tmp
    return a


def make_particles(
    x: np.ndarray,
    y: np.ndarray,
    *,
    rho: np.ndarray,
    m: np.ndarray,
    kind: np.ndarray,
    body: np.ndarray | None = None,
    x_ref: np.ndarray | None = None,
    y_ref: np.ndarray | None = None,
    nx_ref: np.ndarray | None = None,
    ny_ref: np.ndarray | None = None,
) -> Particles:
    """Build a Particles object at rest (u = v = 0, p = 0) from positions, density, mass, kind."""
    n = x.shape[0]
    f64 = lambda a: np.ascontiguousarray(a, dtype=np.float64)  # noqa: E731
    return Particles(
        x=f64(x),
        y=f64(y),
        u=np.zeros(n),
        v=np.zeros(n),
        rho=f64(rho),
        p=np.zeros(n),
        m=f64(m),
        kind=np.ascontiguousarray(kind, dtype=np.int8),
        body=np.full(n, -1, dtype=np.int32) if body is None else np.ascontiguousarray(body, np.int32),
        x_ref=np.zeros(n) if x_ref is None else f64(x_ref),
        y_ref=np.zeros(n) if y_ref is None else f64(y_ref),
        nx_ref=np.zeros(n) if nx_ref is None else f64(nx_ref),
        ny_ref=np.zeros(n) if ny_ref is None else f64(ny_ref),
        pid=np.arange(n, dtype=np.int64),
    )


def concatenate(parts: list[Particles]) -> Particles:
    """Join several particle sets into one (ids renumbered 0..n-1)."""
    out = Particles(
        **{name: np.concatenate([getattr(p, name) for p in parts]) for name in ARRAY_NAMES}
    )
    out.pid[:] = np.arange(out.n)
    return out
