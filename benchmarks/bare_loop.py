"""Bare-loop ceiling: one neighbour pass with only the density rate and the pressure gradient
(cubic spline, h = 1.3 dx, support 2h), particles on a jittered square lattice sorted by cell,
gather form over the cell list (numba prange). This is the rough upper bound of one neighbour
pass per step that the issue quotes (8 M particle-evaluations/s on 2 threads); the ratio of
slamsph's own passes to it is measured here, on the same machine and at the same time.

Three traversals are timed:
  cells-2h  cells of side 2h, 3 rows x 3 cells (3 contiguous ranges), a test per candidate
  cells-h   cells of side h, 5 rows x 5 cells (5 contiguous ranges): fewer candidates
            (25 h^2 instead of 36 h^2 of area) but more, shorter ranges
  compact   cells of side 2h; each particle's neighbours first compacted by a branch-free scan,
            then summed in a loop LLVM vectorises (slamsph's passes in session 5)
  listed    the same vectorised sums over a stored neighbour list with a skin of 0.25 h
            (``slamsph.neighbors.VerletList``, built once, outside the timing: it is reused over
            steps; slamsph's passes since session 6). Its build is timed on its own
            ("list-build": cell binning + count + fill, at the skin's radius)

    python benchmarks/bare_loop.py [--n 90000] [--threads 1 2] [--repeat 20] [--json]

Prints particle-evaluations per second (one particle's full neighbour sum = one evaluation)
and, for each thread count, wall time and CPU time per pass (CPU time: the time the threads
were actually running, meaningful on a loaded machine). Machine load is printed beside it.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import time

import numba
import numpy as np
from numba import njit, prange

from slamsph.kernels import cubic_dwdr
from slamsph.neighbors import bin_particles


def make_pass(reach):
    """Bare pass over cells of side support*h/reach: rows c-reach..c+reach, each a range."""

    @njit(parallel=True, fastmath=False)
    def bare(x, y, u, v, rho, p, m, cell_of, cell_start, order, ncx, h, drho, ax, ay):
        n = x.shape[0]
        support2 = (2.0 * h) ** 2
        last = cell_start.shape[0] - 1
        for i in prange(n):
            xi = x[i]
            yi = y[i]
            ui = u[i]
            vi = v[i]
            pri = p[i] / (rho[i] * rho[i])
            c = cell_of[i]
            d = 0.0
            axi = 0.0
            ayi = 0.0
            for dyc in range(-reach, reach + 1):
                row = c + dyc * ncx
                lo = max(row - reach, 0)
                hi = min(row + reach + 1, last)
                for k in range(cell_start[lo], cell_start[hi]):
                    j = order[k]
                    dx = xi - x[j]
                    dy = yi - y[j]
                    r2 = dx * dx + dy * dy
                    if r2 >= support2 or r2 < 1e-12 * h * h:
                        continue
                    dd, fx, fy = pair_terms(j, dx, dy, ui, vi, pri, u, v, rho, p, m, h)
                    d += dd
                    axi += fx
                    ayi += fy
            drho[i] = d
            ax[i] = axi
            ay[i] = ayi

    return bare


def make_compact_pass():
    """The same two terms, as slamsph's passes run them: compacted neighbours, vectorised sums."""
    from slamsph.neighbors import chunk_capacity, neighbours_within

    chunk = 64

    @njit(parallel=True)
    def bare(x, y, u, v, rho, p, m, cell_of, cell_start, order, ncx, h, drho, ax, ay):
        n = x.shape[0]
        support2 = (2.0 * h) ** 2
        for c in prange((n + chunk - 1) // chunk):
            lo = c * chunk
            hi = min(lo + chunk, n)
            nbr = np.empty(chunk_capacity(lo, hi, cell_of, cell_start, ncx), np.uint32)
            for i in range(lo, hi):
                cnt = neighbours_within(x[i], y[i], cell_of[i], x, y, cell_start, order, ncx,
                                        support2, 1e-12 * h * h, nbr)
                drho[i], ax[i], ay[i] = pair_sums(i, nbr, 0, cnt, x, y, u, v, rho, p, m, h)

    return bare


def make_listed_pass():
    """The two terms summed over a stored neighbour list (start, index)."""

    @njit(parallel=True)
    def bare(x, y, u, v, rho, p, m, start, index, h, drho, ax, ay):
        for i in prange(x.shape[0]):
            drho[i], ax[i], ay[i] = pair_sums(i, index, start[i], start[i + 1], x, y, u, v, rho, p, m, h)

    return bare


@njit(fastmath={"reassoc", "nsz", "contract", "arcp", "nnan"}, error_model="numpy")
def pair_sums(i, nbr, lo, hi, x, y, u, v, rho, p, m, h):
    """Continuity and pressure gradient of particle i over nbr[lo:hi] (vectorised by LLVM;
    pairs beyond the support get the kernel's zero)."""
    xi = x[i]
    yi = y[i]
    ui = u[i]
    vi = v[i]
    pri = p[i] / (rho[i] * rho[i])
    d = 0.0
    axi = 0.0
    ayi = 0.0
    for t in range(lo, hi):
        j = nbr[t]
        dd, fx, fy = pair_terms(j, xi - x[j], yi - y[j], ui, vi, pri, u, v, rho, p, m, h)
        d += dd
        axi += fx
        ayi += fy
    return d, axi, ayi


@njit(inline="always")
def pair_terms(j, dx, dy, ui, vi, pri, u, v, rho, p, m, h):
    """One pair's continuity and pressure-gradient shares (every traversal sums these)."""
    r = math.sqrt(dx * dx + dy * dy)
    fw = cubic_dwdr(r, h) / r
    gx = fw * dx
    gy = fw * dy
    s = m[j] * (pri + p[j] / (rho[j] * rho[j]))
    return m[j] * ((ui - u[j]) * gx + (vi - v[j]) * gy), -s * gx, -s * gy


def setup(n_target: int, dx: float = 0.0028, seed: int = 0):
    side = int(round(math.sqrt(n_target)))
    g = (np.arange(side) + 0.5) * dx
    xx, yy = np.meshgrid(g, g)
    rng = np.random.default_rng(seed)
    x = (xx.ravel() + 0.05 * dx * rng.standard_normal(side * side)).copy()
    y = (yy.ravel() + 0.05 * dx * rng.standard_normal(side * side)).copy()
    n = x.size
    rho = 1000.0 * (1 + 0.001 * rng.standard_normal(n))
    p = 10.0 * (rho - 1000.0) * 100.0
    u = 0.01 * rng.standard_normal(n)
    v = 0.01 * rng.standard_normal(n)
    m = np.full(n, 1000.0 * dx * dx)
    return x, y, u, v, rho, p, m, 1.3 * dx


SKIN = 0.25  # of the listed traversal, in h (slamsph's default scheme.neighbour_skin)


def run(n_target=90_000, threads=(1, 2), repeat=20, reaches=(1, 2, "compact", "listed")):
    x, y, u, v, rho, p, m, h = setup(n_target)
    n = x.size
    out = []
    for reach in reaches:
        compact = reach == "compact"
        listed = reach == "listed"
        if compact or listed:
            reach = 1
        cell = (2.0 + SKIN) * h if listed else 2.0 * h / reach  # listed: sorted by the list's cells
        x0, y0 = x.min() - 2 * cell, y.min() - 2 * cell
        ncx = int(math.ceil((x.max() - x0) / cell)) + 3
        ncy = int(math.ceil((y.max() - y0) / cell)) + 3
        cell_of = np.empty(n, np.int64)
        cell_start = np.zeros(ncx * ncy + 1, np.int64)
        order = np.empty(n, np.int64)
        counts = np.zeros(ncx * ncy, np.int64)
        bin_particles(x, y, x0, y0, 1.0 / cell, ncx, ncy, cell_of, cell_start, order, counts)
        # sort the arrays by cell (as slamsph's re-sort does), then bin again
        xs, ys, us, vs, rs, ps, ms = (a[order].copy() for a in (x, y, u, v, rho, p, m))
        bin_particles(xs, ys, x0, y0, 1.0 / cell, ncx, ncy, cell_of, cell_start, order, counts)
        drho, ax, ay = np.zeros(n), np.zeros(n), np.zeros(n)
        bare = make_compact_pass() if compact else make_pass(reach)
        args = (xs, ys, us, vs, rs, ps, ms, cell_of, cell_start, order, ncx, h, drho, ax, ay)
        if listed:
            build, args = listed_setup(xs, ys, h, SKIN)
            args = (xs, ys, us, vs, rs, ps, ms, *args, h, drho, ax, ay)
            bare = make_listed_pass()
            out += time_threads(build, (), "list-build", threads, repeat, n)
        name = "compact" if compact else "listed" if listed else (
            "cells-2h" if reach == 1 else f"cells-{2 / reach:g}h")
        out += time_threads(bare, args, name, threads, repeat, n)
    return out


def listed_setup(x, y, h, skin):
    """(a function building the list, (start, index) of the built list) at skin * h."""
    from slamsph.neighbors import CellGrid, CellList, VerletList

    radius = (2.0 + skin) * h
    grid = CellGrid.covering(x.min(), x.max(), y.min(), y.max(), radius)
    cells = CellList.allocate(grid, x.size)
    nl = VerletList.allocate(x.size, support=2.0 * h, skin=skin * h, tiny=1e-6 * h)

    def build():
        cells.build(x, y)
        nl.build(x, y, cells)

    build()
    return build, (nl.start, nl.index)


def time_threads(fn, args, name, threads, repeat, n):
    out = []
    for t in threads:
        numba.set_num_threads(t)
        fn(*args)  # compile / warm
        w0, c0 = time.perf_counter(), time.process_time()
        for _ in range(repeat):
            fn(*args)
        wall = (time.perf_counter() - w0) / repeat
        cpu = (time.process_time() - c0) / repeat
        out.append({
            "traversal": name, "threads": t, "particles": n, "wall_s_per_pass": wall, "cpu_s_per_pass": cpu,
            "particle_evaluations_per_second": n / wall,
            "per_thread_cpu_evaluations_per_second": n / (cpu / t) / t if cpu > 0 else None,
        })
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--n", type=int, default=90_000)
    ap.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    ap.add_argument("--repeat", type=int, default=20)
    ap.add_argument("--json", action="store_true")
    a = ap.parse_args(argv)
    res = run(a.n, tuple(a.threads), a.repeat)
    load = os.getloadavg()[0]
    if a.json:
        print(json.dumps({"load_1min": load, "numba": numba.__version__, "results": res}))
        return
    print(f"bare loop (continuity + pressure gradient), numba {numba.__version__}, load {load:.2f}")
    for r in res:
        print(f"  {r['traversal']:10s} {r['threads']} thr  {r['particles']} particles  "
              f"{r['particle_evaluations_per_second'] / 1e6:6.2f} M evaluations/s  "
              f"(wall {r['wall_s_per_pass'] * 1e3:.2f} ms, cpu {r['cpu_s_per_pass'] * 1e3:.2f} ms per pass)")


if __name__ == "__main__":
    main()
