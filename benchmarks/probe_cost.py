"""Cost of a run's measurements against the cost of a step: the 30 deg wedge at dx = 5 mm (the
README's main job), default schedule (output.probe_dt = 0: every measurement every step), in
the middle of the entry (where the probes, the spray root and the face pressure are wet); or
the half-domain wedge at the seed's dx = 1.6 mm (``--symmetric``), or the MARIN dam break
(``--case marin``: gauges, probes, surge front; at t = 0.5 s, the water across the tank).

    NUMBA_NUM_THREADS=2 python benchmarks/probe_cost.py [--case wedge|marin] [--dx 0.005]
        [--symmetric] [--steps 40] [--t 0.015]

Prints per step: the step itself (phases), the cell-list update before sampling, and each
measurement (probes, force, wetted length, motion), with the machine's load average; the issue
21 target is measurements <= 10% of a step. Interleaved: each repeat times a step and then one
sampling of the state it left, so a load that changes during the run affects both alike.
"""

from __future__ import annotations

import argparse
import os
import time

import numba

from slamsph.bench import case_simulation
from slamsph.cases import DamBreak, WedgeEntry


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", choices=("wedge", "marin"), default="wedge")
    ap.add_argument("--dx", type=float, default=0.005)
    ap.add_argument("--symmetric", action="store_true", help="wedge: the half domain")
    ap.add_argument("--steps", type=int, default=40, help="timed steps (each followed by a sampling)")
    ap.add_argument("--t", type=float, default=None,
                    help="simulated time to advance to first (s; default 0.015 wedge, 0.5 marin)")
    a = ap.parse_args()
    if a.case == "marin":
        case = DamBreak.from_preset("marin", dx=a.dx).validate()
        a.t = 0.5 if a.t is None else a.t
    else:
        case = WedgeEntry(dx=a.dx, symmetric=a.symmetric).validate()
        a.t = 0.015 if a.t is None else a.t
    sim = case_simulation(case)
    while sim.t < a.t:
        sim.step()
    measurements = [m for ms in case.measurements().values() for m in ms]
    sim.update_cells()
    for m in measurements:  # compile the interpolation loops outside the timing
        m.sample(sim)
    load0 = os.getloadavg()[0]
    t_step = t_cells = 0.0
    t_meas = {type(m).__name__: 0.0 for m in measurements}
    for _ in range(a.steps):
        t0 = time.perf_counter()
        sim.step()
        t1 = time.perf_counter()
        sim.update_cells()
        t2 = time.perf_counter()
        for m in measurements:
            tm = time.perf_counter()
            m.sample(sim)
            t_meas[type(m).__name__] += time.perf_counter() - tm
        t_step += t1 - t0
        t_cells += t2 - t1
    n = a.steps
    total = t_cells + sum(t_meas.values())
    what = "MARIN dam break" if a.case == "marin" else ("half " if a.symmetric else "") + "wedge 30 deg"
    print(f"{what}, dx = {a.dx * 1e3:g} mm, {sim.n_real} particles, t = {sim.t:.4f} s, "
          f"{numba.get_num_threads()} threads, load {load0:.2f} -> {os.getloadavg()[0]:.2f} "
          f"on {os.cpu_count()} cpus")
    print(f"  step          {1e3 * t_step / n:8.2f} ms")
    print(f"  cell update   {1e3 * t_cells / n:8.2f} ms")
    for name, t in t_meas.items():
        print(f"  {name:13s} {1e3 * t / n:8.2f} ms")
    print(f"  measurements  {1e3 * total / n:8.2f} ms = {100 * total / t_step:.1f}% of a step")


if __name__ == "__main__":
    main()
