"""In-process A/B of the rates pass: another checkout's (its whole package: loops, terms,
kernels, scheme) against this one's, on the same arrays (the dam-break bench case after 3
steps), interleaved, so the host's drift between runs (up to 2x here) cancels.

    git worktree add /tmp/base <commit>
    python benchmarks/ab_loops.py --old-src /tmp/base/src [--rounds 6] [--threads 2 1] [--case dam-break]

The other checkout's ``slamsph`` is copied to a temporary folder as ``slamsph_old`` (its
imports are relative), so both versions live in one process, each with its own physics terms
(the terms' signatures change between versions). Prints the largest relative difference of
the outputs and the best wall time of 6 passes per round and thread count.

Session 8 (AMD EPYC Zen 3, 2 cores), default scheme, dam break, 2 threads, against each
previous commit: one division for four reciprocals 7-10%, one accumulator for du/dy + dv/dx
7-15%, unsigned loop positions 10-16% (bitwise the same sums).
"""

from __future__ import annotations

import argparse
import importlib
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numba
import numpy as np

from slamsph.bench import build_case, case_simulation


def load_old(src: Path):
    """The other checkout's package, imported as ``slamsph_old``."""
    tmp = Path(tempfile.mkdtemp(prefix="slamsph_ab_"))
    shutil.copytree(src / "slamsph", tmp / "slamsph_old")
    sys.path.insert(0, str(tmp))
    return {name: importlib.import_module(f"slamsph_old.{name}")
            for name in ("scheme", "kernels", "backends.cpu")}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--old-src", required=True, type=Path, help="the other checkout's src folder")
    ap.add_argument("--rounds", type=int, default=6)
    ap.add_argument("--threads", type=int, nargs="+", default=[2, 1])
    ap.add_argument("--case", default="dam-break")
    ap.add_argument("--set", action="append", default=[], help="NAME=VALUE, as for slamsph bench")
    args = ap.parse_args()

    old = load_old(args.old_src)
    case = build_case(args.case, overrides=args.set)
    c0 = case.speed_of_sound()
    sim = case_simulation(case, steps=3)
    p, w, nl = sim.particles, sim.work, sim.neighbours
    has_bodies = bool((p.kind == 2).any())
    # the old scheme's own loop for the same configuration (its terms, its kernel functions)
    old_scheme = old["scheme"].build_scheme(case.scheme, dx=case.dx, c0=c0, bodies=has_bodies)
    old_params = old["scheme"].StepParams(*sim.params)
    base = (p.x, p.y, p.u, p.v, p.rho, w.pr, p.m, p.kind, w.txx, w.txy, w.tyy, nl.start, nl.index)
    outs = {v: [np.zeros(p.n) for _ in range(12)] for v in ("old", "new")}
    # the old loop with the wall normals after the density gradient (since 37c26a9), or as of
    # 4fe6879 (the density-gradient arrays, the body-moment share fbm, no wall normals)
    old_normals = (p.nx_ref, p.ny_ref) if old_scheme.rates.py_func.__code__.co_argcount == 30 else ()
    calls = {"old": lambda: old_scheme.rates(*base[:11], w.grx, w.gry, *old_normals, *base[11:], old_params,
                                             *outs["old"]),
             "new": lambda: sim.scheme.rates(*base[:11], w.grx, w.gry, p.nx_ref, p.ny_ref, *base[11:],
                                             sim.params, *outs["new"])}
    for call in calls.values():
        call()
    diff = max(float(np.abs(a - b).max() / max(np.abs(a).max(), 1e-300))
               for a, b in zip(outs["old"], outs["new"]))
    print(f"{args.case}, {p.n} particles: largest difference of the outputs / their largest value: {diff:.2e}")
    for rnd in range(args.rounds):
        for threads in args.threads:
            numba.set_num_threads(threads)
            row = []
            for name, call in calls.items():
                best = float("inf")
                for _ in range(6):
                    t0 = time.perf_counter()
                    call()
                    best = min(best, time.perf_counter() - t0)
                row.append(f"{name} {best * 1e3:6.2f} ms")
            print(f"  round {rnd + 1}, {threads} thread(s): " + "  ".join(row))


if __name__ == "__main__":
    main()
