"""CUDA backend (numba.cuda): the neighbour passes of one force evaluation on a GPU, one
thread per particle, with the *same* physics terms as the CPU backend: each njit term's
Python function (``.py_func``) is compiled once more with ``cuda.jit(device=True)``.

Selected with ``SchemeConfig.backend = 'cuda'`` (``slamsph run ... --backend cuda``,
``slamsph bench --backend cuda``). The loops returned here have the CPU loops' signatures and
take host (numpy) arrays: they copy the inputs to device buffers (allocated once per array
size and reused), launch the kernel and copy the outputs back into the given host arrays. The
particle state, the cell list (binned on the host), the integrator, the density filter and the
probes stay on the host, so results are those of the CPU backend to round-off (the GPU
contracts a*b+c into fused multiply-adds), which ``tests/unit/test_backend_cuda.py`` checks.
This first version pays two host<->device copies of ~15 arrays per evaluation; a
device-resident state (binning, integration and the filter on the GPU) is the next step.

The gather form needs no atomics; the kernels are launched with ``THREADS`` threads per block.
Without a GPU, numba's CUDA simulator (NUMBA_ENABLE_CUDASIM=1) runs the same kernel code in
Python, which the tests use on a tiny case.
"""

from __future__ import annotations

import math
from functools import lru_cache

from numba import cuda

from ..neighbors import row_range
from ..physics.continuity import continuity_term
from ..physics.momentum import pressure_term
from ..physics.riemann import no_wall_term
from ..physics.turbulence import no_velocity_gradient, sps_stress, velocity_gradient_term
from ..state import BODY, FLUID

THREADS = 128


@lru_cache(maxsize=None)
def device(fn):
    """The CUDA device version of an njit physics term (compiled from its Python function)."""
    return cuda.jit(device=True)(getattr(fn, "py_func", fn))


def available() -> bool:
    try:
        return bool(cuda.is_available())
    except Exception:  # noqa: BLE001 - no driver, no toolkit
        return False


class _Buffers:
    """Device arrays reused across calls, keyed by argument position (re-made on a new size)."""

    def __init__(self):
        self._d = {}

    def upload(self, k, a):
        d = self._d.get(k)
        if d is None or d.shape != a.shape or d.dtype != a.dtype:
            d = cuda.to_device(a)
            self._d[k] = d
        else:
            d.copy_to_device(a)
        return d

    def output(self, k, a):
        d = self._d.get(k)
        if d is None or d.shape != a.shape or d.dtype != a.dtype:
            d = cuda.device_array(a.shape, a.dtype)
            self._d[k] = d
        return d


def _launch(kernel, n, *args):
    blocks = max(1, (n + THREADS - 1) // THREADS)
    kernel[blocks, THREADS](*args)


@lru_cache(maxsize=None)
def make_rates_loop(fw_fn, w_fn, support, viscosity, sps, diffusion, xsph, gradient, bodies=True,
                    pressure=pressure_term, wall=no_wall_term):
    """GPU version of ``slamsph.backends.cpu.make_rates_loop`` (same arguments, same outputs;
    ``bodies`` is accepted and ignored: the body-force and body-moment shares are always
    summed here)."""
    lagged = gradient is not None
    fw_d = device(fw_fn)
    w_d = device(w_fn)
    visc_d = device(viscosity)
    sps_d = device(sps)
    diff_d = device(diffusion)
    xsph_d = device(xsph)
    grad_d = device(gradient if lagged else no_velocity_gradient)
    cont_d = device(continuity_term)
    pres_d = device(pressure)
    wall_d = device(wall)
    stress_d = device(sps_stress)
    range_d = device(row_range)

    @cuda.jit
    def kernel(x, y, u, v, rho, pr, m, kind, txx, txy, tyy, grx, gry, wnx, wny, cell_of, cell_start,
               order, ncx, prm, drho, ax, ay, xu, xv, vsig, fbx, fby, fbm, nxx, nxy, nyy):
        i = cuda.grid(1)
        n = x.shape[0]
        if i >= n:
            return
        h = prm.h
        eta2 = prm.eta2
        support2 = (support * h) ** 2
        tiny = 1e-12 * h * h
        xi = x[i]
        yi = y[i]
        ui = u[i]
        vi = v[i]
        c = cell_of[i]
        fluid_i = kind[i] == FLUID
        d = 0.0
        mumax = 0.0
        axi = 0.0
        ayi = 0.0
        xsu = 0.0
        xsv = 0.0
        bx = 0.0
        by = 0.0
        bm = 0.0
        g11 = 0.0
        g12 = 0.0
        g21 = 0.0
        g22 = 0.0
        for dyc in range(-1, 2):
            start, stop = range_d(cell_start, c, dyc, ncx)
            for k in range(start, stop):
                j = order[k]
                dx = xi - x[j]
                dy = yi - y[j]
                r2 = dx * dx + dy * dy
                if r2 >= support2 or r2 < tiny:
                    continue
                r = math.sqrt(r2)
                fw = fw_d(r, 1.0 / r, h)
                gx = fw * dx
                gy = fw * dy
                du = ui - u[j]
                dv = vi - v[j]
                d += cont_d(j, m, du, dv, gx, gy)
                if not fluid_i:
                    mu = abs(h * (du * dx + dv * dy) / (r2 + eta2))
                    if mu > mumax:
                        mumax = mu
                    continue
                ir2e = 1.0 / (r2 + eta2)
                irs = 1.0 / (rho[i] + rho[j])
                vj = m[j] / rho[j]
                d += diff_d(i, j, rho, pr, m, kind, dx, dy, ir2e, 1.0 / r, vj, gx, gy, grx, gry, prm)
                mu = abs(h * (du * dx + dv * dy) * ir2e)
                if mu > mumax:
                    mumax = mu
                s = pres_d(i, j, pr, rho, m, kind, du, dv, dx, dy, 1.0 / r, vj, prm)
                wlx, wly = wall_d(i, j, kind, wnx, wny, rho, du, dv, fw, r, vj, prm)
                vx, vy = visc_d(i, j, rho, m, dx, dy, ir2e, irs, du, dv, gx, gy, prm)
                tx, ty = sps_d(i, j, txx, txy, tyy, m, gx, gy)
                fx = vx + tx + wlx - s * gx
                fy = vy + ty + wly - s * gy
                axi += fx
                ayi += fy
                if kind[j] == BODY:
                    bx += fx
                    by += fy
                    bm += dx * fy - dy * fx
                wx, wy = xsph_d(i, j, rho, m, kind, du, dv, w_d(r, h), irs)
                xsu += wx
                xsv += wy
                a1, a2, a3, a4 = grad_d(vj, du, dv, gx, gy)
                g11 += a1
                g12 += a2
                g21 += a3
                g22 += a4
        drho[i] = d
        vsig[i] = mumax
        if fluid_i:
            fbx[i] = bx
            fby[i] = by
            fbm[i] = bm
            ax[i] = axi + prm.gx
            ay[i] = ayi + prm.gy
            xu[i] = prm.eps_xsph * xsu
            xv[i] = prm.eps_xsph * xsv
        else:
            fbx[i] = 0.0
            fby[i] = 0.0
            fbm[i] = 0.0
            ax[i] = 0.0
            ay[i] = 0.0
            xu[i] = 0.0
            xv[i] = 0.0
        if lagged:
            sa = 0.0
            sb = 0.0
            sc = 0.0
            if fluid_i:
                sa, sb, sc = stress_d(g11, g12, g21, g22, prm.cs, prm.ci, prm.dl)
                irho = 1.0 / rho[i]
                sa *= irho
                sb *= irho
                sc *= irho
            nxx[i] = sa
            nxy[i] = sb
            nyy[i] = sc

    buf = _Buffers()

    def rates(x, y, u, v, rho, pr, m, kind, txx, txy, tyy, grx, gry, wnx, wny, cell_of, cell_start,
              order, ncx, prm, drho, ax, ay, xu, xv, vsig, fbx, fby, fbm, nxx, nxy, nyy):
        ins = [buf.upload(k, a) for k, a in enumerate(
            (x, y, u, v, rho, pr, m, kind, txx, txy, tyy, grx, gry, wnx, wny, cell_of, cell_start,
             order))]
        host_out = (drho, ax, ay, xu, xv, vsig, fbx, fby, fbm, nxx, nxy, nyy)
        outs = [buf.output(100 + k, a) for k, a in enumerate(host_out)]
        _launch(kernel, x.shape[0], *ins, ncx, prm, *outs)
        for d, a in zip(outs, host_out):
            if a.size:
                d.copy_to_host(a)

    rates.kernel = kernel
    return rates


@lru_cache(maxsize=None)
def make_sps_loop(fw_fn, support):
    """GPU version of ``slamsph.backends.cpu.make_sps_loop``: tau/rho^2 of every particle."""
    fw_d = device(fw_fn)
    grad_d = device(velocity_gradient_term)
    stress_d = device(sps_stress)
    range_d = device(row_range)

    @cuda.jit
    def kernel(x, y, u, v, rho, m, kind, cell_of, cell_start, order, ncx, prm, txx, txy, tyy):
        i = cuda.grid(1)
        if i >= x.shape[0]:
            return
        if kind[i] != FLUID:
            txx[i] = 0.0
            txy[i] = 0.0
            tyy[i] = 0.0
            return
        h = prm.h
        support2 = (support * h) ** 2
        tiny = 1e-12 * h * h
        xi = x[i]
        yi = y[i]
        ui = u[i]
        vi = v[i]
        c = cell_of[i]
        dudx = 0.0
        dudy = 0.0
        dvdx = 0.0
        dvdy = 0.0
        for dyc in range(-1, 2):
            start, stop = range_d(cell_start, c, dyc, ncx)
            for k in range(start, stop):
                j = order[k]
                dx = xi - x[j]
                dy = yi - y[j]
                r2 = dx * dx + dy * dy
                if r2 >= support2 or r2 < tiny:
                    continue
                fw = fw_d(math.sqrt(r2), h)
                a1, a2, a3, a4 = grad_d(m[j] / rho[j], ui - u[j], vi - v[j], fw * dx, fw * dy)
                dudx += a1
                dudy += a2
                dvdx += a3
                dvdy += a4
        a, b, cc = stress_d(dudx, dudy, dvdx, dvdy, prm.cs, prm.ci, prm.dl)
        irho = 1.0 / rho[i]
        txx[i] = a * irho
        txy[i] = b * irho
        tyy[i] = cc * irho

    buf = _Buffers()

    def sps_pass(x, y, u, v, rho, m, kind, cell_of, cell_start, order, ncx, prm, txx, txy, tyy):
        ins = [buf.upload(k, a) for k, a in enumerate(
            (x, y, u, v, rho, m, kind, cell_of, cell_start, order))]
        host_out = (txx, txy, tyy)
        outs = [buf.output(100 + k, a) for k, a in enumerate(host_out)]
        _launch(kernel, x.shape[0], *ins, ncx, prm, *outs)
        for d, a in zip(outs, host_out):
            d.copy_to_host(a)

    sps_pass.kernel = kernel
    return sps_pass
