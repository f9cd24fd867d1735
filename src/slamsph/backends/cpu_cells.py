"""CPU backend, the passes that scan the cell list directly (the three contiguous cell ranges
of a particle's neighbourhood, ``slamsph.neighbors``) rather than the stored neighbour list of
the rates and SPS passes (``backends.cpu``): the wall model's extrapolation, the renormalised
density gradient, particle shifting and the density filters (not in the default scheme, or run
rarely), and the interpolation and contact test at arbitrary points that the probes use. Gather
form, as the pair passes: every particle or point sums its own neighbours, race-free.
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np
from numba import njit, prange

from ..neighbors import cell_index, row_range
from ..state import BODY, FLUID
from .jit_cache import cached


@lru_cache(maxsize=None)
def make_wall_loop(w_fn, support, velocity_fn=None):
    """Wall pass of the ``adami`` wall treatment (``slamsph.physics.walls``): the pressure,
    density and p/rho^2 of every boundary particle extrapolated from its fluid neighbours; body
    particles use their own rigid-body acceleration a_i = A + alpha z x (r_i - R) - omega^2
    (r_i - R), from their body's row of ``kin`` (``slamsph.bodies.KINEMATICS``: A, alpha, omega
    and the reference point R, indexed by ``body``), walls none. With
    ``velocity_fn`` (a mirrored wall velocity of ``physics.walls``) also the velocity the pair
    terms see (ue, ve): fluid particles their own, boundary particles velocity_fn's; without,
    ue, ve are not written. It writes boundary particles' p, rho, pr only and reads fluid ones
    only, so it is race-free."""
    from ..physics.walls import adami_wall_state

    mirror = velocity_fn is not None
    if velocity_fn is None:
        from ..physics.walls import free_slip_velocity as velocity_fn

    @njit(parallel=True)
    def wall_pass(x, y, u, v, rho, p, pr, kind, body, kin, cell_of, cell_start, order, ncx,
                  prm, ue, ve):
        n = x.shape[0]
        h = prm.h
        support2 = (support * h) ** 2
        for i in prange(n):
            if kind[i] == FLUID:
                if mirror:
                    ue[i] = u[i]
                    ve[i] = v[i]
                continue
            gax = prm.gx
            gay = prm.gy
            if kind[i] == BODY:
                b = body[i]
                rx = x[i] - kin[b, 4]
                ry = y[i] - kin[b, 5]
                w2 = kin[b, 3] * kin[b, 3]
                gax -= kin[b, 0] - kin[b, 2] * ry - w2 * rx
                gay -= kin[b, 1] + kin[b, 2] * rx - w2 * ry
            xi = x[i]
            yi = y[i]
            c = cell_of[i]
            sw = 0.0
            sp = 0.0
            srx = 0.0
            sry = 0.0
            su = 0.0
            sv = 0.0
            for dyc in range(-1, 2):
                start, stop = row_range(cell_start, c, dyc, ncx)
                for k in range(start, stop):
                    j = order[k]
                    if kind[j] != FLUID:
                        continue
                    dx = xi - x[j]
                    dy = yi - y[j]
                    r2 = dx * dx + dy * dy
                    if r2 >= support2:
                        continue
                    w = w_fn(math.sqrt(r2), h)
                    sw += w
                    sp += p[j] * w
                    srx += rho[j] * dx * w
                    sry += rho[j] * dy * w
                    su += u[j] * w
                    sv += v[j] * w
            pw, rw = adami_wall_state(sw, sp, srx, sry, gax, gay, prm.rho0, prm.inv_b, prm.inv_gamma)
            rho[i] = rw
            p[i] = pw
            pr[i] = pw / (rw * rw)
            if mirror:
                ue[i], ve[i] = velocity_fn(sw, su, sv, srx, sry, u[i], v[i])

    return cached(wall_pass)


@lru_cache(maxsize=None)
def make_density_gradient_loop(fw_fn, support):
    """The renormalised density gradient <grad rho>^L of every fluid particle (Antuono et al.
    2010; ``physics.continuity``), from its fluid neighbours in the cell list, for the
    ``antuono`` density diffusion; boundary particles get zero."""
    from ..physics.continuity import renormalised_gradient

    @njit(parallel=True)
    def gradient_pass(x, y, rho, m, kind, cell_of, cell_start, order, ncx, h, grx, gry):
        n = x.shape[0]
        support2 = (support * h) ** 2
        for i in prange(n):
            grx[i] = 0.0
            gry[i] = 0.0
            if kind[i] != FLUID:
                continue
            xi = x[i]
            yi = y[i]
            c = cell_of[i]
            b11 = 0.0
            b12 = 0.0
            b21 = 0.0
            b22 = 0.0
            sx = 0.0
            sy = 0.0
            for dyc in range(-1, 2):
                start, stop = row_range(cell_start, c, dyc, ncx)
                for k in range(start, stop):
                    j = order[k]
                    if j == i or kind[j] != FLUID:
                        continue
                    dx = xi - x[j]
                    dy = yi - y[j]
                    r2 = dx * dx + dy * dy
                    if r2 >= support2:
                        continue
                    vol = m[j] / rho[j]
                    fw = fw_fn(math.sqrt(r2), h) * vol
                    gx = fw * dx
                    gy = fw * dy
                    # (r_j - r_i) (x) grad_i W V_j, r_j - r_i = -(dx, dy)
                    b11 -= dx * gx
                    b12 -= dx * gy
                    b21 -= dy * gx
                    b22 -= dy * gy
                    drho = rho[j] - rho[i]
                    sx += drho * gx
                    sy += drho * gy
            grx[i], gry[i] = renormalised_gradient(b11, b12, b21, b22, sx, sy)

    return cached(gradient_pass)


@lru_cache(maxsize=None)
def make_shifting_loop(w_fn, fw_fn, support, delta_plus=False, surface_tangential=False):
    """Particle shifting (``slamsph.physics.shifting``): writes the shift of every fluid particle
    to (sx, sy) (zero for boundary and free-surface particles): Fickian (Lind et al. 2012,
    ``scale`` = -A h dt, times |u_i|) or, with ``delta_plus``, that of Sun et al. (2017)
    (``scale`` = -CFL Ma (2h)^2) with its free-surface treatment: a first pass flags the
    free-surface particles (div r below the threshold), the second projects the shift of a
    particle with a flagged neighbour on the surface's tangent. With ``surface_tangential``
    (Fickian only) a free-surface particle gets its shift's part tangent to the surface instead
    of none."""
    from ..physics.shifting import shift_weight, surface_projected

    @njit(parallel=True)
    def surface_pass(x, y, rho, m, kind, cell_of, cell_start, order, ncx, h, fs_threshold, surface):
        n = x.shape[0]
        support2 = (support * h) ** 2
        for i in prange(n):
            surface[i] = False
            if kind[i] != FLUID:
                continue
            xi = x[i]
            yi = y[i]
            c = cell_of[i]
            div = 0.0
            for dyc in range(-1, 2):
                start, stop = row_range(cell_start, c, dyc, ncx)
                for k in range(start, stop):
                    j = order[k]
                    dx = xi - x[j]
                    dy = yi - y[j]
                    r2 = dx * dx + dy * dy
                    if j == i or r2 >= support2:
                        continue
                    div -= m[j] / rho[j] * fw_fn(math.sqrt(r2), h) * r2
            surface[i] = div < fs_threshold

    @njit(parallel=True)
    def shift_pass(x, y, u, v, rho, m, kind, cell_of, cell_start, order, ncx, h, dx0, scale,
                   fs_threshold, surface, sx, sy):
        n = x.shape[0]
        support2 = (support * h) ** 2
        w_dx = w_fn(dx0, h)
        for i in prange(n):
            sx[i] = 0.0
            sy[i] = 0.0
            if kind[i] != FLUID:
                continue
            xi = x[i]
            yi = y[i]
            c = cell_of[i]
            cx = 0.0
            cy = 0.0
            nx = 0.0
            ny = 0.0
            div = 0.0
            near = False
            for dyc in range(-1, 2):
                start, stop = row_range(cell_start, c, dyc, ncx)
                for k in range(start, stop):
                    j = order[k]
                    if j == i:
                        continue
                    dx = xi - x[j]
                    dy = yi - y[j]
                    r2 = dx * dx + dy * dy
                    if r2 >= support2:
                        continue
                    r = math.sqrt(r2)
                    vol = m[j] / rho[j]
                    fw = fw_fn(r, h)
                    f = vol * fw * shift_weight(w_fn(r, h), w_dx)
                    cx += f * dx
                    cy += f * dy
                    nx -= vol * fw * dx
                    ny -= vol * fw * dy
                    div -= vol * fw * r2
                    if delta_plus and surface[j]:
                        near = True
            at_surface = div < fs_threshold
            if delta_plus:
                if not at_surface:
                    sx[i], sy[i] = surface_projected(scale * cx, scale * cy, nx, ny, near)
                continue
            if at_surface and not surface_tangential:
                continue
            speed = math.sqrt(u[i] * u[i] + v[i] * v[i])  # Fickian; at the surface along it only
            sx[i], sy[i] = surface_projected(scale * speed * cx, scale * speed * cy, nx, ny, at_surface)

    surface_pass, shift_pass = cached(surface_pass), cached(shift_pass)

    def shifting_pass(x, y, u, v, rho, m, kind, cell_of, cell_start, order, ncx, h, dx0, scale,
                      fs_threshold, sx, sy):
        surface = np.zeros(x.shape[0], np.bool_)
        if delta_plus:
            surface_pass(x, y, rho, m, kind, cell_of, cell_start, order, ncx, h, fs_threshold, surface)
        shift_pass(x, y, u, v, rho, m, kind, cell_of, cell_start, order, ncx, h, dx0, scale,
                   fs_threshold, surface, sx, sy)

    return shifting_pass


@lru_cache(maxsize=None)
def make_filter_loop(w_fn, support, density_fn):
    """Density filter pass (Shepard or MLS, ``slamsph.physics.filters``) on fluid particles;
    writes the filtered density to ``out`` (boundary particles copied unchanged)."""

    @njit(parallel=True)
    def filter_pass(x, y, rho, m, kind, cell_of, cell_start, order, ncx, h, out):
        n = x.shape[0]
        support2 = (support * h) ** 2
        for i in prange(n):
            if kind[i] != FLUID:
                out[i] = rho[i]
                continue
            xi = x[i]
            yi = y[i]
            c = cell_of[i]
            a00 = 0.0
            a01 = 0.0
            a02 = 0.0
            a11 = 0.0
            a12 = 0.0
            a22 = 0.0
            mw = 0.0
            mwx = 0.0
            mwy = 0.0
            for dyc in range(-1, 2):
                start, stop = row_range(cell_start, c, dyc, ncx)
                for k in range(start, stop):
                    j = order[k]
                    dx = xi - x[j]
                    dy = yi - y[j]
                    r2 = dx * dx + dy * dy
                    if r2 >= support2:
                        continue
                    w = w_fn(math.sqrt(r2), h)
                    vw = m[j] / rho[j] * w
                    a00 += vw
                    a01 += vw * dx
                    a02 += vw * dy
                    a11 += vw * dx * dx
                    a12 += vw * dx * dy
                    a22 += vw * dy * dy
                    mw += m[j] * w
                    mwx += m[j] * w * dx
                    mwy += m[j] * w * dy
            out[i] = density_fn(a00, a01, a02, a11, a12, a22, mw, mwx, mwy)

    return cached(filter_pass)


#: below this many points ``make_interpolation_loop`` runs its serial loop: a probe's few
#: points cost less than starting the thread pool (the answers are the same bit for bit, each
#: point's sums run over the same particles in the same order)
SERIAL_POINTS = 4096


@lru_cache(maxsize=None)
def _interpolation_sums_until(w_fn, support):
    """The sums at one point (qx, qy) of ``make_interpolation_loop``, (sum_j V_j W_j, sum_j V_j
    f_j W_j) over the FLUID particles j, and whether the first reached ``level`` (True: the sums
    stopped at the first particle where it did). The first sum's terms are non-negative and a
    rounded sum of such terms never falls, so whether the whole sum reaches ``level`` is known
    there, in fewer terms (the scans' test of a wet point, issue 23); where it does not, the sums
    are whole."""

    @njit(inline="always")
    def sums_until(qx, qy, x, y, f, m, rho, kind, cell_start, order, grid_x0, grid_y0,
                   inv_cell, ncx, ncy, h, support2, level):
        c = cell_index(qx, qy, grid_x0, grid_y0, inv_cell, ncx, ncy)
        a = 0.0
        b = 0.0
        for dyc in range(-1, 2):
            start, stop = row_range(cell_start, c, dyc, ncx)
            for kk in range(np.uint64(start), np.uint64(stop)):  # unsigned: no wraparound tests
                j = np.uint64(order[kk])
                if kind[j] != FLUID:
                    continue
                dx = qx - x[j]
                dy = qy - y[j]
                r2 = dx * dx + dy * dy
                if r2 >= support2:
                    continue
                wv = w_fn(math.sqrt(r2), h) * m[j] / rho[j]
                a += wv
                b += wv * f[j]
                if a >= level:
                    return a, b, True
        return a, b, False

    return sums_until


@lru_cache(maxsize=None)
def _interpolation_point(w_fn, support):
    """The sums at one point (qx, qy) of ``make_interpolation_loop``: (sum_j V_j W_j, sum_j V_j
    f_j W_j) over the FLUID particles j (``_interpolation_sums_until``, whole)."""
    sums_until = _interpolation_sums_until(w_fn, support)

    @njit(inline="always")
    def point(qx, qy, x, y, f, m, rho, kind, cell_start, order, grid_x0, grid_y0,
              inv_cell, ncx, ncy, h, support2):
        a, b, _ = sums_until(qx, qy, x, y, f, m, rho, kind, cell_start, order, grid_x0, grid_y0,
                             inv_cell, ncx, ncy, h, support2, np.inf)
        return a, b

    return point


@lru_cache(maxsize=None)
def make_interpolation_loop(w_fn, support):
    """Kernel interpolation of particle values at arbitrary points, from FLUID particles only.

    For each point k: ``vsum[k] = sum_j V_j W_kj`` (the fluid's kernel fill fraction, ~1 inside
    the fluid, ~0.5 at a free surface, 0 when dry) and ``fsum[k] = sum_j V_j f_j W_kj``; the
    Shepard-normalised value is fsum / vsum (Shepard 1968). V_j = m_j / rho_j. Fewer than
    ``SERIAL_POINTS`` points run in one thread, more in numba's threads."""
    point = _interpolation_point(w_fn, support)

    def loop(px, py, x, y, f, m, rho, kind, cell_start, order, grid_x0, grid_y0,
             inv_cell, ncx, ncy, h, vsum, fsum):
        support2 = (support * h) ** 2
        for k in prange(px.shape[0]):  # range where compiled without parallel=True
            vsum[k], fsum[k] = point(px[k], py[k], x, y, f, m, rho, kind, cell_start, order,
                                     grid_x0, grid_y0, inv_cell, ncx, ncy, h, support2)

    threaded = cached(njit(parallel=True)(loop))
    serial = cached(njit(loop))

    def interpolate(px, *args):
        return (serial if px.shape[0] < SERIAL_POINTS else threaded)(px, *args)

    return interpolate


@njit(inline="always")
def _touches(px, py, nx, ny, x, y, kind, cell_start, order, grid_x0, grid_y0, inv_cell, ncx, ncy,
             reach, half_width):
    """Whether a FLUID particle lies within ``reach`` of the point (px, py) along the unit
    outward normal (nx, ny) (0 < n < reach, outside the surface) and within ``half_width`` of it
    along the surface: the water touches the surface there."""
    c = cell_index(px, py, grid_x0, grid_y0, inv_cell, ncx, ncy)
    for dyc in range(-1, 2):
        start, stop = row_range(cell_start, c, dyc, ncx)
        for kk in range(start, stop):
            j = order[kk]
            if kind[j] != FLUID:
                continue
            dx = x[j] - px
            dy = y[j] - py
            dn = dx * nx + dy * ny
            dt = abs(dy * nx - dx * ny)
            if dn > 0.0 and dn < reach and dt < half_width:
                return True
    return False


@lru_cache(maxsize=None)
def make_contact_loop():
    """For each point k on a surface (unit outward normal (nx, ny)): whether the water touches
    the surface there (``_touches``). In one thread: a surface has a few hundred points at most,
    fewer than a parallel region pays for (on a machine that other work shares, far fewer:
    issue 23)."""

    @njit
    def touching(px, py, nx, ny, x, y, kind, cell_start, order, grid_x0, grid_y0, inv_cell, ncx,
                 ncy, reach, half_width, out):
        for k in range(px.shape[0]):
            out[k] = _touches(px[k], py[k], nx[k], ny[k], x, y, kind, cell_start, order, grid_x0,
                              grid_y0, inv_cell, ncx, ncy, reach, half_width)

    return cached(touching)


@lru_cache(maxsize=None)
def make_face_contact_count():
    """The contact test (``_touches``) at the points x0 + s t of a straight face (unit tangent t,
    unit outward normal n) at the arc lengths ``grid``, counted: [0, cumulative number of
    touching points], in one compiled call per face and step (issue 23)."""

    @njit
    def face_count(x0, y0, tx, ty, nx, ny, grid, x, y, kind, cell_start, order, grid_x0, grid_y0,
                   inv_cell, ncx, ncy, reach, half_width):
        out = np.zeros(grid.size + 1, np.int64)
        for k in range(grid.size):
            hit = _touches(x0 + grid[k] * tx, y0 + grid[k] * ty, nx, ny, x, y, kind, cell_start,
                           order, grid_x0, grid_y0, inv_cell, ncx, ncy, reach, half_width)
            out[k + 1] = out[k] + (1 if hit else 0)
        return out

    return cached(face_count)
