"""Half-domain (mirror plane) wedge, 30 deg, dx = 2.5 mm (42,864 particles with ghosts): time
per step and per phase. Run it against another checkout for a before/after:

    python benchmarks/half_wedge.py [THREADS]
    PYTHONPATH=/tmp/base/src python benchmarks/half_wedge.py [THREADS]

Session 6, 1 thread: 59 / 55 ms a step at c2b573b (the scan in every pass), 36 / 37 ms with the
neighbour list kept across steps (ghosts refreshed in place)."""
import sys
import time

import numba

from slamsph.cases import WedgeEntry
from slamsph.simulation import Simulation

numba.set_num_threads(int(sys.argv[1]) if len(sys.argv) > 1 else 1)
case = WedgeEntry(dx=0.0025, symmetric=True)
c0 = case.speed_of_sound()
s = case.build(c0)
sim = Simulation(s.particles, case.scheme, dx=case.dx, c0=c0, domain=s.domain, bodies=s.bodies,
                 mirror=s.mirror)
for _ in range(5):  # compile, warm
    sim.step()
for k in sim.timings:
    sim.timings[k] = 0.0
steps = 30
t, c = time.perf_counter(), time.process_time()
for _ in range(steps):
    sim.step()
wall = (time.perf_counter() - t) / steps
cpu = (time.process_time() - c) / steps
print(f"{sim.particles.n} particles ({sim.n_real} real), {numba.get_num_threads()} threads: "
      f"{wall * 1e3:.1f} ms a step (CPU {cpu * 1e3:.1f}), {sim.n_real / wall / 1e6:.2f} M real "
      f"particle-steps/s;", {k: round(v / steps * 1e3, 1) for k, v in sim.timings.items()}, "ms")
