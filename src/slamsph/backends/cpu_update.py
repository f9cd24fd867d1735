"""CPU backend, per-particle updates: the equation of state and the stages of the integrators
(``slamsph.integrators``), each fused with the Tait equation (and the time step's maxima) so that
a step runs few parallel regions. Boundary particles keep rho >= rho0 (dynamic boundaries).

Each update's loop is an inlined helper called twice: with the literal 7.0 where gamma is 7
(then the compiler drops the Tait equation's general power, ``physics.eos.tait_pressure``), or
with gamma. With one loop for both, LLVM evaluated the power for every particle along with the
three products (it if-converts the branch to vectorise the loop): on the AMD Zen 3 of session 8
the predictor took 1.5 ms instead of 0.34 on 2 threads (dam break, 91,654 particles).
"""

from __future__ import annotations

from numba import njit, prange

from ..physics.eos import tait_pressure
from ..state import FLUID


@njit(inline="always", cache=True)
def _store_density(i, r, rho, p, pr, rho_ref, b, gamma):
    """rho_i = r, with its Tait pressure p_i and p_i / rho_i^2 (the tail of every fused update)."""
    rho[i] = r
    pi = tait_pressure(r, rho_ref, b, gamma)
    p[i] = pi
    pr[i] = pi / (r * r)


@njit(inline="always", cache=True)
def _update_pressure_loop(rho, p, pr, kind, rho0, b, gamma):
    for i in prange(rho.shape[0]):
        r = rho[i]
        if kind[i] != FLUID and r < rho0:
            r = rho0
        _store_density(i, r, rho, p, pr, rho0, b, gamma)


@njit(parallel=True, cache=True)
def update_pressure(rho, p, pr, kind, rho0, b, gamma):
    """p = Tait(rho) and pr = p/rho^2 of every particle; boundary particles keep rho >= rho0
    (as ``slamsph.physics.eos.update_pressure``)."""
    if gamma == 7.0:
        _update_pressure_loop(rho, p, pr, kind, rho0, b, 7.0)
    else:
        _update_pressure_loop(rho, p, pr, kind, rho0, b, gamma)


@njit(inline="always", cache=True)
def _predict_loop(x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, dt,
                  rho_ref, b, gamma):
    half = 0.5 * dt
    for i in prange(x.shape[0]):
        x0[i] = x[i]
        y0[i] = y[i]
        u0[i] = u[i]
        v0[i] = v[i]
        rho0[i] = rho[i]
        r = rho0[i] + half * drho[i]
        if kind[i] == FLUID:
            ui = u0[i] + half * ax[i]
            vi = v0[i] + half * ay[i]
            u[i] = ui
            v[i] = vi
            x[i] = x0[i] + half * (ui + xu[i])
            y[i] = y0[i] + half * (vi + xv[i])
        elif r < rho_ref:
            r = rho_ref
        _store_density(i, r, rho, p, pr, rho_ref, b, gamma)


@njit(parallel=True, cache=True)
def predict(x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, dt,
            rho_ref, b, gamma):
    """Predictor half step (seed Eq. 10) fused with the equation of state at the half step."""
    if gamma == 7.0:
        _predict_loop(
            x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, dt, rho_ref,
            b, 7.0)
    else:
        _predict_loop(
            x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, dt, rho_ref,
            b, gamma)


@njit(inline="always", cache=True)
def _correct_loop(x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, vsig,
                  dt, rho_ref, b, gamma, eos):
    half = 0.5 * dt
    amax2 = 0.0
    smax = 0.0
    for i in prange(x.shape[0]):
        rs = rho0[i] + half * drho[i]
        r = 2.0 * rs - rho0[i]
        smax = max(smax, vsig[i])
        if kind[i] == FLUID:
            axi = ax[i]
            ayi = ay[i]
            amax2 = max(amax2, axi * axi + ayi * ayi)
            us = u0[i] + half * axi
            vs = v0[i] + half * ayi
            xs = x0[i] + half * (us + xu[i])
            ys = y0[i] + half * (vs + xv[i])
            u[i] = 2.0 * us - u0[i]
            v[i] = 2.0 * vs - v0[i]
            x[i] = 2.0 * xs - x0[i]
            y[i] = 2.0 * ys - y0[i]
        if not eos:
            rho[i] = r
            continue
        if kind[i] != FLUID and r < rho_ref:
            r = rho_ref
        _store_density(i, r, rho, p, pr, rho_ref, b, gamma)
    return amax2, smax


@njit(parallel=True, cache=True)
def correct(x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, vsig, dt,
            rho_ref, b, gamma, eos):
    """Corrector and final step (seed Eq. 12-13) fused with the equation of state (``eos``
    False: rho only, unclamped, for a density filter that runs before the pressure update);
    returns the time step's maxima over the rates it used: (max |a|^2 over fluid, max vsig)."""
    if gamma == 7.0:
        return _correct_loop(
            x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, vsig, dt,
            rho_ref, b, 7.0, eos)
    return _correct_loop(
        x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, vsig, dt, rho_ref,
        b, gamma, eos)


@njit(inline="always", cache=True)
def _symplectic_predict_loop(x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv,
                             drho, dt, rho_ref, b, gamma):
    half = 0.5 * dt
    for i in prange(x.shape[0]):
        x0[i] = x[i]
        y0[i] = y[i]
        u0[i] = u[i]
        v0[i] = v[i]
        rho0[i] = rho[i]
        r = rho0[i] + half * drho[i]
        if kind[i] == FLUID:
            x[i] = x0[i] + half * (u0[i] + xu[i])
            y[i] = y0[i] + half * (v0[i] + xv[i])
            u[i] = u0[i] + half * ax[i]
            v[i] = v0[i] + half * ay[i]
        elif r < rho_ref:
            r = rho_ref
        _store_density(i, r, rho, p, pr, rho_ref, b, gamma)


@njit(parallel=True, cache=True)
def symplectic_predict(x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, dt,
                       rho_ref, b, gamma):
    """Position-Verlet half step (drift): r^1/2 = r^n + dt/2 (v^n + xsph), v^1/2 = v^n + dt/2 f
    (v^1/2 only for the velocity-dependent forces of the evaluation), rho^1/2 = rho^n + dt/2 D;
    fused with the equation of state."""
    if gamma == 7.0:
        _symplectic_predict_loop(
            x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, dt, rho_ref,
            b, 7.0)
    else:
        _symplectic_predict_loop(
            x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, dt, rho_ref,
            b, gamma)


@njit(inline="always", cache=True)
def _symplectic_correct_loop(x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv,
                             drho, vsig, dt, rho_ref, b, gamma, eos):
    half = 0.5 * dt
    amax2 = 0.0
    smax = 0.0
    for i in prange(x.shape[0]):
        e = -drho[i] / rho[i] * dt
        r = rho0[i] * (2.0 - e) / (2.0 + e)
        smax = max(smax, vsig[i])
        if kind[i] == FLUID:
            axi = ax[i]
            ayi = ay[i]
            amax2 = max(amax2, axi * axi + ayi * ayi)
            un = u0[i] + dt * axi
            vn = v0[i] + dt * ayi
            x[i] = x[i] + half * (un + xu[i])
            y[i] = y[i] + half * (vn + xv[i])
            u[i] = un
            v[i] = vn
        if not eos:
            rho[i] = r
            continue
        if kind[i] != FLUID and r < rho_ref:
            r = rho_ref
        _store_density(i, r, rho, p, pr, rho_ref, b, gamma)
    return amax2, smax


@njit(parallel=True, cache=True)
def symplectic_correct(x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, vsig, dt,
                       rho_ref, b, gamma, eos):
    """Kick and second drift: v^n+1 = v^n + dt f^1/2, r^n+1 = r^1/2 + dt/2 (v^n+1 + xsph^1/2),
    rho^n+1 = rho^n (2 - e) / (2 + e) with e = -(D^1/2 / rho^1/2) dt (DualSPHysics' symplectic
    density update); ``eos`` and the returned maxima as in ``correct``."""
    if gamma == 7.0:
        return _symplectic_correct_loop(
            x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, vsig, dt,
            rho_ref, b, 7.0, eos)
    return _symplectic_correct_loop(
        x, y, u, v, rho, p, pr, kind, x0, y0, u0, v0, rho0, ax, ay, xu, xv, drho, vsig, dt, rho_ref,
        b, gamma, eos)
