"""How often the neighbour (Verlet) list is rebuilt over a whole dam-break collapse (MARIN
preset, default scheme). The displacement per step relative to h is about v/c0 x CFL, the same
at any dx, so a coarse run gives the rate at the bench's resolution too.

    python benchmarks/list_builds.py [--dx 0.02] [--t-end 1.2] [--skin 0.25]

Session 6 (dx = 0.02, skin 0.25 h): 56 steps per build up to t = 0.05 s, then 18, 11, 9, 8, 9,
11, 12 in the intervals ending at 0.1, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2 s; 10.2 over the run."""
import argparse
import dataclasses
import time

from slamsph.cases import DamBreak
from slamsph.simulation import Simulation

ap = argparse.ArgumentParser()
ap.add_argument("--dx", type=float, default=0.02)
ap.add_argument("--t-end", type=float, default=1.2)
ap.add_argument("--skin", type=float, default=None, help="scheme.neighbour_skin (default: the scheme's)")
a = ap.parse_args()
case = DamBreak.from_preset("marin", dx=a.dx)
if a.skin is not None:
    case = dataclasses.replace(case, scheme=dataclasses.replace(case.scheme, neighbour_skin=a.skin))
c0 = case.speed_of_sound()
s = case.build(c0)
sim = Simulation(s.particles, case.scheme, dx=case.dx, c0=c0, domain=s.domain, bodies=s.bodies)
marks = [m for m in (0.05, 0.1, 0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.6, 2.0) if m <= a.t_end]
last_b, last_s = sim.neighbours.builds, 0
t0 = time.time()
while sim.t < a.t_end:
    sim.step()
    sim.check()
    if marks and sim.t >= marks[0]:
        b = sim.neighbours.builds
        print(f"t = {sim.t:.3f} s  step {sim.step_count}  builds {b}  steps per build since the "
              f"last line {(sim.step_count - last_s) / max(b - last_b, 1):.1f}", flush=True)
        last_b, last_s = b, sim.step_count
        marks.pop(0)
print(f"{sim.step_count / sim.neighbours.builds:.1f} steps per build over the run "
      f"({sim.particles.n} particles, wall {time.time() - t0:.0f} s)")
