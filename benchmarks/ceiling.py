"""The default rates pass against the bare-loop ceiling, interleaved on the same arrays: the
bare loop of ``benchmarks/bare_loop.py`` (density rate + pressure gradient only, cubic spline,
over the stored list) and the solver's whole rates pass (every default term), on the
dam-break bench case after 3 steps, best of 6 passes per round. The issue's target: the solver's
pass at least half as fast as the bare one per neighbour pass. Run apart, the two come from
different moments of a host whose speed swings up to 1.5x, so only this side-by-side ratio
means anything.

    python benchmarks/ceiling.py [--rounds 6] [--threads 2 1]
"""

from __future__ import annotations

import argparse
import time

import numba
import numpy as np

from bare_loop import make_listed_pass
from slamsph.bench import build_case, case_simulation


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rounds", type=int, default=6)
    ap.add_argument("--threads", type=int, nargs="+", default=[2, 1])
    args = ap.parse_args()
    sim = case_simulation(build_case("dam-break"), steps=3)
    p, w, nl = sim.particles, sim.work, sim.neighbours
    n = p.n
    bare = make_listed_pass()
    outs = [np.zeros(n) for _ in range(3)]
    rates_outs = [np.zeros(n) for _ in range(12)]
    calls = {
        "bare": lambda: bare(p.x, p.y, p.u, p.v, p.rho, p.p, p.m, nl.start, nl.index, sim.h, *outs),
        "default rates pass": lambda: sim.scheme.rates(
            p.x, p.y, p.u, p.v, p.rho, w.pr, p.m, p.kind, w.txx, w.txy, w.tyy, w.grx, w.gry, p.nx_ref, p.ny_ref,
            nl.start, nl.index,
            sim.params, *rates_outs),
    }
    for call in calls.values():
        call()
    print(f"dam break, {n} particles, {nl.start[-1] / n:.1f} listed pairs per particle; "
          f"terms: {', '.join(sim.scheme.terms)}")
    for rnd in range(args.rounds):
        for threads in args.threads:
            numba.set_num_threads(threads)
            best = {}
            for name, call in calls.items():
                best[name] = float("inf")
                for _ in range(6):
                    t0 = time.perf_counter()
                    call()
                    best[name] = min(best[name], time.perf_counter() - t0)
            ratio = best["bare"] / best["default rates pass"]
            print(f"  round {rnd + 1}, {threads} thread(s): bare {best['bare'] * 1e3:6.2f} ms "
                  f"({n / best['bare'] / 1e6:.2f} M evaluations/s), default "
                  f"{best['default rates pass'] * 1e3:6.2f} ms "
                  f"({n / best['default rates pass'] / 1e6:.2f} M): {ratio:.0%} of the bare speed")


if __name__ == "__main__":
    main()
