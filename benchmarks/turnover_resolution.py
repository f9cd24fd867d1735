"""How the spray root's turnover scan (``slamsph.spray_root.spray_root_turnover``) depends on its
line spacing dn and point spacing ds: reads the particle frames of a wedge run (a run with
``output.frame_dt``, e.g. ``slamsph run wedge --set symmetric=true --dx 0.0016 --set
output.frame_dt=0.001``) and prints, per frame, the turnover's error against the similarity
solution's spray root for several (dn, ds, halvings), and the finest (dx/4, dx/4) as the
reference. An independent reimplementation (scipy KD-tree, the cubic spline's fill fraction
of the fluid) of the scan's definition, so it also checks it.

    python benchmarks/turnover_resolution.py RUN_FOLDER
"""

from __future__ import annotations

import math
import sys

import numpy as np
from scipy.spatial import cKDTree

from slamsph.casefile import loads_saved_case
from slamsph.io.files import read_csv
from slamsph.io.vtk import read_frame, read_pvd
from slamsph.theory import similarity

#: dn, ds (in dx), halvings, and whether the two lines dn/2 either side of the nearest are read
#: too (the first: the scan's; the last: the finest, the reference)
SETTINGS = ((1.0, 2.0, 2, True), (1.0, 2.0, 2, False), (0.5, 2.0, 2, False), (0.5, 0.5, 0, False),
            (1.0, 0.5, 0, False), (0.25, 0.25, 0, False))


def cubic_w(r, h):
    q = r / h
    a = 10.0 / (7.0 * math.pi * h * h)
    return a * np.where(q < 1, 1 - 1.5 * q ** 2 + 0.75 * q ** 3, np.where(q < 2, 0.25 * (2 - q) ** 3, 0.0))


def nearest_crossing(fill, depth, n_lo, s_max, dn, ds, halvings, halves):
    """The turnover scan's definition: on lines n = depth, depth - dn, ... >= n_lo (and with
    ``halves`` the two dn/2 either side of the nearest), the first crossing of fill 1/2 from
    s = 0 on points ds apart, halved ``halvings`` times; the nearest."""
    lines = [depth - k * dn for k in range(int((depth - n_lo) / dn) + 1)]
    best, best_n = _nearest_of(fill, lines, s_max, ds, halvings, s_max)
    if halves and best_n is not None:
        near = [n for n in (best_n + 0.5 * dn, best_n - 0.5 * dn) if n_lo <= n <= depth]
        best = min(best, _nearest_of(fill, near, s_max, ds, halvings, best)[0])
    return best


def _nearest_of(fill, lines, s_max, ds, halvings, best):
    best_n = None
    i_max = int(math.ceil(s_max / ds))
    for n in lines:
        s_prev = f_prev = 0.0
        for i in range(i_max + 1):
            if i > 0 and s_prev >= best:
                break
            s = min(i * ds, s_max)
            f = fill(s, n)
            if f < 0.5:
                if i > 0:
                    for _ in range(halvings):
                        sm = 0.5 * (s_prev + s)
                        fm = fill(sm, n)
                        s, f, s_prev, f_prev = (sm, fm, s_prev, f_prev) if fm < 0.5 else (s, f, sm, fm)
                    c = s_prev + (f_prev - 0.5) / (f_prev - f) * (s - s_prev)
                    if c < best:
                        best, best_n = c, n
                break
            s_prev, f_prev = s, f
    return best, best_n


def main(run: str) -> None:
    case = loads_saved_case(open(f"{run}/config.toml").read())
    b = math.radians(case.deadrise)
    cb, sb = math.cos(b), math.sin(b)
    dx, h = case.dx, case.scheme.h_factor * case.dx
    root = similarity.solve(case.deadrise).zeta_spray_root
    motion = read_csv(f"{run}/motion.csv")
    face_len = 0.5 * case.breadth / cb
    print(f"# {run}: wedge {case.deadrise:g} deg, dx = {dx * 1000:g} mm; error of the turnover's z/(V tau) against "
          f"the similarity solution's {root:.4g}, per frame, for (dn, ds, halvings) in dx")
    print("t, V tau/dx, " + ", ".join(f"({a:g}, {c:g}, {k}{', halves' if v else ''})" for a, c, k, v in SETTINGS))
    for t, path in read_pvd(f"{run}/frames.pvd"):
        vtau = case.velocity * (t - case.impact_time())
        if vtau < 6 * dx:
            continue
        d = read_frame(path)
        f = d["kind"] == 0
        xf, yf, vf = d["x"][f], d["y"][f], (d["mass"] / d["density"])[f]
        tree = cKDTree(np.column_stack([xf, yf]))
        ya = float(np.interp(t, motion["t"], motion["y_apex"]))
        xa = case.x_centre

        def fill(s, n):
            qx, qy = xa + n * sb + s * cb, ya - n * cb + s * sb
            j = tree.query_ball_point([qx, qy], 2 * h)
            return float(np.sum(vf[j] * cubic_w(np.hypot(qx - xf[j], qy - yf[j]), h))) if j else 0.0

        errs = [nearest_crossing(fill, case.depth - ya, 1.5 * dx, face_len, a * dx, c * dx, k, v) * sb / vtau / root - 1
                for a, c, k, v in SETTINGS]
        print(f"{t:.4f}, {vtau / dx:.1f}, " + ", ".join(f"{100 * e:+.2f}%" for e in errs), flush=True)


if __name__ == "__main__":
    main(sys.argv[1])
