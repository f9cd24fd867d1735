"""CPU backend: numba prange loops over particles, each summing over its neighbours: those of
the stored neighbour list (rates and SPS passes) or the three contiguous cell ranges of its
neighbourhood (the other passes; see ``slamsph.neighbors``). Gather form: every particle sums
its own interactions, so no atomics are needed and the loops are race-free.

The factories take the njit physics terms chosen by ``slamsph.scheme`` and return a compiled
loop; they are cached by the identity of those terms (in the process: numba's on-disk cache
cannot key closures over other compiled functions, so each process compiles them once).

Speed (issue 6): the rates and SPS passes read a stored neighbour list
(``slamsph.neighbors.VerletList``: the pairs within the support plus a skin, kept until a
particle has moved by half the skin, so it is built once every several steps and shared by both
passes and all evaluations in between). Per particle one loop over its listed neighbours sums
every pair term with no test per pair, which LLVM vectorises (4 pairs per AVX2 instruction,
gathers for the neighbour's values); pairs beyond the support get the kernel's zero, and the
signal speed, the one pair term without a kernel factor, is masked. That needs reassociation of
the sums (``PAIR_FASTMATH``: a round-off change, tested against the original scalar code's
answers in ``tests/unit/test_backend_golden.py``), numpy's error model (no ZeroDivisionError
check per division), the signal-speed maximum over integer bit patterns (``backends.simd``) and
terms without a call LLVM cannot vectorise (the Fourtakas term's power: ``physics.continuity``).
Dam break, default scheme, 1 thread (CPU time): the rates pass 88 ms (scalar, cells) -> 61
(vectorised, cells, session 5) -> 42 (list); the SPS pass 27 -> 20 ms.
Per pair the loops compute sqrt(r^2) once, the kernel gradient factor fw = (dW/dr)/r (in the
rates loop ``Kernel.fw_ir``, given 1/r), and 1/(r^2 + eta^2), 1/(rho_i + rho_j), m_j/rho_j and
1/r once for all terms, from one division (``pair_reciprocals``: the division unit bounds the
vectorised loop). Session 8 (AMD Zen 3, AVX2): the pair loops compile with LLVM's interleave
count 1 (``simd.PAIR_INTERLEAVE``: fewer spills), and run over unsigned positions, so that
numba emits no negative-index (wraparound) test per index (24 of the 250 instructions of a
vector iteration before). Per particle p/rho^2 (``pr``, with the pressure) and tau/rho^2 (with the SPS stress) are stored,
so the pair terms need no division by rho_j^2. Particles are processed in chunks of ``CHUNK``.
The wall, density-gradient, shifting, filter, interpolation and contact passes (not in the
default scheme, or run rarely) scan the cell list directly: ``slamsph.backends.cpu_cells``. The integrator's per-particle updates (fused with the equation of
state) are in ``slamsph.backends.cpu_update``.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from numba import njit, prange

from ..physics.continuity import continuity_term
from ..physics.momentum import pressure_term
from ..physics.riemann import no_wall_term
from ..physics.turbulence import sps_stress
from ..state import BODY, FLUID
from .jit_cache import cached
from .simd import as_bits, compiled_with_interleave, from_bits

#: particles per parallel work item
CHUNK = 64
#: floating-point flags of the pair loops: reassociation lets LLVM vectorise the sums over a
#: particle's neighbours (the order of the additions then differs from the scalar loop's, a
#: round-off change); without 'nnan' LLVM does not vectorise the loop (its selects, e.g. the
#: body-force share, then keep NaN semantics); the loops test no value for NaN, so a NaN still
#: propagates through the arithmetic to the run's checks (``Simulation.check``)
PAIR_FASTMATH = {"reassoc", "nsz", "contract", "arcp", "nnan"}
#: floor of a pair's distance in the rates loop, in units of h (r = 0 would make its
#: reciprocals, ``pair_reciprocals``, inf and NaN; the list leaves out pairs closer than 1e-6 h
#: at its build, but particles may come closer before the next)
R_FLOOR = 1e-12
@njit(inline="always", cache=True)
def pair_reciprocals(r2e, rho_i, rho_j, m_j, r):
    """(1/r2e, 1/(rho_i + rho_j), m_j/rho_j, 1/r) from one division: the reciprocal of the
    product of r2e, rho_i + rho_j, rho_j and r, times the other factors (a few ulp of the four
    divisions; r > 0). The division unit bounds the vectorised rates loop (one division less:
    6-10% of the pass, session 8), and this saves three."""
    rsum = rho_i + rho_j
    a = r2e * rsum
    b = rho_j * r
    q = 1.0 / (a * b)
    return q * rsum * b, q * r2e * b, q * a * r * m_j, q * a * rho_j


@lru_cache(maxsize=None)
def make_rates_loop(fw_fn, w_fn, support, viscosity, sps, diffusion, xsph, gradient, bodies=True,
                    pressure=pressure_term, wall=no_wall_term):
    """One fused neighbour pass: density rate, acceleration, XSPH velocity and signal speed
    (``fw_fn`` the kernel's fw_ir(r, 1/r, h), ``w_fn`` its W; ``pressure`` the pressure term,
    ``physics.momentum.pressure_term`` or ``physics.riemann.riemann_pressure``; ``wall`` the
    wall term, ``physics.riemann.riemann_wall_dissipation`` or the no-op, which reads the
    boundary particles' unit wall normals wnx, wny).

    drho_i  continuity (seed Eq. 7) + density diffusion (if chosen): all particles; boundary
            particles sum the continuity term only
    ax, ay  pressure gradient + viscosity + SPS stress + gravity (seed Eq. 9), fluid only
    xu, xv  XSPH correction eps * sum (seed Eq. 14), fluid only
    vsig    max_j |h v_ij . r_ij / (r_ij^2 + eta^2)| for the time step (Monaghan & Kos 1999)
    fbx, fby  the part of a fluid particle's acceleration due to BODY neighbours (pressure,
            viscosity, SPS); the force on the bodies is -sum_i m_i (fbx_i, fby_i), exactly the
            reaction of the antisymmetric pair forces. Summed only with ``bodies`` (a run
            with body particles); without, they are zero (a select and two sums less per pair).
    fbm     sum over the BODY neighbours j of (r_i - r_j) x f_ij = dx f_y - dy f_x (f_ij the
            pair's share of the acceleration): with it the moment of the reactions at the body
            particles about a point c is exact, -sum_i m_i ((r_i - c) x fb_i - fbm_i), also for
            the non-central pair forces (laminar viscosity, SPS; ``Simulation.body_moment``).
            Summed only with ``bodies``, like fbx, fby.
    nxx, nxy, nyy  with ``gradient`` = the velocity-gradient term (lagged SPS): the SPS stress
            tau/rho^2 from this pass's velocity gradient, read by the *next* pass (the stress
            read now is txx, txy, tyy); with the no-op term they are not written.
    """
    lagged = gradient is not None
    if gradient is None:
        from ..physics.turbulence import no_velocity_gradient as gradient

    @njit(fastmath=PAIR_FASTMATH, error_model="numpy")
    def boundary_sums(i, nbr, lo, hi, x, y, u, v, m, prm):
        """Continuity and signal speed of a boundary particle over its listed neighbours
        nbr[lo:hi] (pairs beyond the support have no kernel weight; the signal speed is masked)."""
        h = prm.h
        support2 = (support * h) ** 2
        tiny = R_FLOOR * h
        xi = x[i]
        yi = y[i]
        ui = u[i]
        vi = v[i]
        d = 0.0
        mubits = 0  # max_j mu_ij as its bit pattern (see slamsph.backends.simd)
        for t in range(np.uint64(lo), np.uint64(hi)):  # unsigned: no wraparound test per index
            j = nbr[t]
            dx = xi - x[j]
            dy = yi - y[j]
            r2 = dx * dx + dy * dy
            r = math.sqrt(r2)
            fw = fw_fn(r, 1.0 / max(r, tiny), h)
            du = ui - u[j]
            dv = vi - v[j]
            d += continuity_term(j, m, du, dv, fw * dx, fw * dy)
            mu = abs(h * (du * dx + dv * dy) / (r2 + prm.eta2))
            mubits = max(mubits, as_bits(mu if r2 < support2 else 0.0))
        return d, from_bits(mubits)

    @njit(fastmath=PAIR_FASTMATH, error_model="numpy")
    def fluid_sums(i, nbr, lo, hi, x, y, u, v, rho, pr, m, kind, txx, txy, tyy, grx, gry, wnx,
                   wny, prm, fbx, fby, fbm):
        """All pair sums of a fluid particle over its listed neighbours nbr[lo:hi] (one loop
        with no test per pair, which LLVM vectorises; pairs beyond the support have no kernel
        weight, the signal speed is masked). The body shares are stored in fbx[i], fby[i],
        fbm[i] here: returned with the other nine sums (a tuple of twelve), the loop ran 40%
        slower (issue 23, measured in one process against the eleven of the loop without fbm)."""
        h = prm.h
        eta2 = prm.eta2
        support2 = (support * h) ** 2
        tiny = R_FLOOR * h
        xi = x[i]
        yi = y[i]
        ui = u[i]
        vi = v[i]
        rhoi = rho[i]
        d = 0.0
        mubits = 0  # max_j mu_ij as its bit pattern (see slamsph.backends.simd)
        axi = 0.0
        ayi = 0.0
        xsu = 0.0
        xsv = 0.0
        bx = 0.0
        by = 0.0
        bm = 0.0
        g11 = 0.0
        g12 = 0.0  # du/dy + dv/dx: the stress needs only the gradient's symmetric part
        g22 = 0.0
        for t in range(np.uint64(lo), np.uint64(hi)):  # unsigned: no wraparound test per index
            j = nbr[t]
            dx = xi - x[j]
            dy = yi - y[j]
            r2 = dx * dx + dy * dy
            r = math.sqrt(r2)
            ir2e, irs, vj, ir = pair_reciprocals(r2 + eta2, rhoi, rho[j], m[j], max(r, tiny))
            fw = fw_fn(r, ir, h)
            gx = fw * dx
            gy = fw * dy
            du = ui - u[j]
            dv = vi - v[j]
            d += continuity_term(j, m, du, dv, gx, gy)
            d += diffusion(i, j, rho, pr, m, kind, dx, dy, ir2e, ir, vj, gx, gy, grx, gry, prm)
            mu = abs(h * (du * dx + dv * dy) * ir2e)
            mubits = max(mubits, as_bits(mu if r2 < support2 else 0.0))
            s = pressure(i, j, pr, rho, m, kind, du, dv, dx, dy, ir, vj, prm)
            wlx, wly = wall(i, j, kind, wnx, wny, rho, du, dv, fw, r, vj, prm)
            vx, vy = viscosity(i, j, rho, m, dx, dy, ir2e, irs, du, dv, gx, gy, prm)
            tx, ty = sps(i, j, txx, txy, tyy, m, gx, gy)
            fx = vx + tx + wlx - s * gx
            fy = vy + ty + wly - s * gy
            axi += fx
            ayi += fy
            if bodies:
                on_body = kind[j] == BODY
                bx += fx if on_body else 0.0
                by += fy if on_body else 0.0
                bm += (dx * fy - dy * fx) if on_body else 0.0
            wx, wy = xsph(i, j, rho, m, kind, du, dv, w_fn(r, h), irs)
            xsu += wx
            xsv += wy
            a1, a2, a3, a4 = gradient(vj, du, dv, gx, gy)
            g11 += a1
            g12 += a2 + a3
            g22 += a4
        fbx[i] = bx
        fby[i] = by
        fbm[i] = bm
        return d, from_bits(mubits), axi, ayi, xsu, xsv, g11, g12, g22

    @njit(parallel=True)
    def rates(x, y, u, v, rho, pr, m, kind, txx, txy, tyy, grx, gry, wnx, wny, start, nbr, prm,
              drho, ax, ay, xu, xv, vsig, fbx, fby, fbm, nxx, nxy, nyy):
        n = x.shape[0]
        for chunk in prange((n + CHUNK - 1) // CHUNK):
            for i in range(chunk * CHUNK, min(chunk * CHUNK + CHUNK, n)):
                lo = start[i]
                hi = start[i + 1]
                if kind[i] != FLUID:
                    drho[i], vsig[i] = boundary_sums(i, nbr, lo, hi, x, y, u, v, m, prm)
                    fbx[i] = 0.0
                    fby[i] = 0.0
                    fbm[i] = 0.0
                    ax[i] = 0.0
                    ay[i] = 0.0
                    xu[i] = 0.0
                    xv[i] = 0.0
                    if lagged:
                        nxx[i] = 0.0
                        nxy[i] = 0.0
                        nyy[i] = 0.0
                    continue
                (drho[i], vsig[i], axi, ayi, xsu, xsv,
                 g11, g12, g22) = fluid_sums(i, nbr, lo, hi, x, y, u, v, rho, pr, m, kind, txx,
                                             txy, tyy, grx, gry, wnx, wny, prm, fbx, fby,
                                             fbm)
                ax[i] = axi + prm.gx
                ay[i] = ayi + prm.gy
                xu[i] = prm.eps_xsph * xsu
                xv[i] = prm.eps_xsph * xsv
                if lagged:
                    sa, sb, sc = sps_stress(g11, g12, 0.0, g22, prm.cs, prm.ci, prm.dl)
                    irho = 1.0 / rho[i]
                    nxx[i] = sa * irho
                    nxy[i] = sb * irho
                    nyy[i] = sc * irho

    return compiled_with_interleave(cached(rates))


@lru_cache(maxsize=None)
def make_sps_loop(fw_fn, support):
    """Neighbour pass for the SPS stress: velocity gradient of each fluid particle, then
    tau/rho^2 (``slamsph.physics.turbulence``). Boundary particles get tau = 0."""
    from ..physics.turbulence import velocity_gradient_term

    @njit(fastmath=PAIR_FASTMATH, error_model="numpy")
    def gradient_sums(i, nbr, lo, hi, x, y, u, v, rho, m, prm):
        """Velocity gradient of particle i over its listed neighbours nbr[lo:hi] (vectorised
        loop; pairs beyond the support have no kernel weight)."""
        h = prm.h
        xi = x[i]
        yi = y[i]
        ui = u[i]
        vi = v[i]
        dudx = 0.0
        dudy = 0.0
        dvdx = 0.0
        dvdy = 0.0
        for t in range(np.uint64(lo), np.uint64(hi)):  # unsigned: no wraparound test per index
            j = nbr[t]
            dx = xi - x[j]
            dy = yi - y[j]
            fw = fw_fn(math.sqrt(dx * dx + dy * dy), h)
            a1, a2, a3, a4 = velocity_gradient_term(m[j] / rho[j], ui - u[j], vi - v[j], fw * dx, fw * dy)
            dudx += a1
            dudy += a2
            dvdx += a3
            dvdy += a4
        return dudx, dudy, dvdx, dvdy

    @njit(parallel=True)
    def sps_pass(x, y, u, v, rho, m, kind, start, nbr, prm, txx, txy, tyy):
        n = x.shape[0]
        for chunk in prange((n + CHUNK - 1) // CHUNK):
            for i in range(chunk * CHUNK, min(chunk * CHUNK + CHUNK, n)):
                if kind[i] != FLUID:
                    txx[i] = 0.0
                    txy[i] = 0.0
                    tyy[i] = 0.0
                    continue
                dudx, dudy, dvdx, dvdy = gradient_sums(i, nbr, start[i], start[i + 1], x, y, u,
                                                       v, rho, m, prm)
                a, b, cc = sps_stress(dudx, dudy, dvdx, dvdy, prm.cs, prm.ci, prm.dl)
                irho = 1.0 / rho[i]
                txx[i] = a * irho
                txy[i] = b * irho
                tyy[i] = cc * irho

    return compiled_with_interleave(cached(sps_pass))
