"""In-process A/B of the rates and SPS passes: another checkout's loops against this one's,
on the same arrays (the dam-break bench case after 3 steps), interleaved, so the VM's drift
between runs (up to 2x here) cancels.

    git worktree add /tmp/base <commit>
    python benchmarks/ab_loops.py THREADS --old /tmp/base/src/slamsph/backends/cpu.py [--set NAME=VALUE ...]

Prints the largest relative difference of every output and wall / CPU time per pass.
Session 5 (3505a1b scalar loops against the vectorised ones), dam break 91,654 particles,
default scheme: rates pass 88 -> 61 ms CPU on 1 thread, 33-41 -> 22-30 ms wall on 2 threads;
the SPS pass unchanged (its neighbour scan dominates). A loop whose signature takes the stored
neighbour list (``start``, ``nbr``: since session 6) is given this run's list, one that takes
the cell list gets the cells (built at the same positions); the list's build is not in its time
(it is reused over steps)."""
import importlib.util, sys, time, numpy as np, numba
from slamsph.bench import build_case
from slamsph.simulation import Simulation
import slamsph.backends.cpu as new
import argparse
ap = argparse.ArgumentParser()
ap.add_argument("threads", type=int)
ap.add_argument("--old", required=True, help="path of the other checkout's backends/cpu.py")
ap.add_argument("--set", action="append", default=[])
opts = ap.parse_args()
spec = importlib.util.spec_from_file_location("slamsph.backends.cpu_old", opts.old)
old = importlib.util.module_from_spec(spec); spec.loader.exec_module(old)
numba.set_num_threads(opts.threads)
case = build_case("dam-break", overrides=opts.set)
c0 = case.speed_of_sound(); setup = case.build(c0)
sim = Simulation(setup.particles, case.scheme, dx=case.dx, c0=c0, domain=setup.domain, bodies=setup.bodies, mirror=setup.mirror)
for _ in range(3): sim.step()
sch = sim.scheme
k = sch.kernel
cfg = case.scheme
from slamsph.scheme import VISCOSITY_TERMS, DIFFUSION_TERMS
from slamsph.physics import turbulence, xsph
kernel = k
lagged = cfg.sps and cfg.sps_gradient == "lagged"
args_f = (kernel.fw, kernel.w, kernel.support, VISCOSITY_TERMS[cfg.viscosity], turbulence.sps_term if cfg.sps else turbulence.no_sps,
          __import__("slamsph.scheme", fromlist=["x"]).diffusion_term(cfg, dx=case.dx, c0=c0), xsph.xsph_term if cfg.xsph_eps > 0 else xsph.no_xsph, turbulence.velocity_gradient_term if lagged else None)
loops = {"old": old.make_rates_loop(*args_f), "new": new.make_rates_loop(*args_f)}
p = sim.particles; w = sim.work
from slamsph.neighbors import CellGrid, CellList
# the cell loops get cells of the support (their own design), not the list's larger cells
grid = CellGrid.covering(p.x.min(), p.x.max(), p.y.min(), p.y.max(), k.support * sim.h)
c = CellList.allocate(grid, p.x.size)
c.build(p.x, p.y)
n = p.x.size
import inspect
nl = sim.neighbours
def nargs(f):
    listed = "start" in inspect.signature(f.py_func).parameters
    return (nl.start, nl.index) if listed else (c.cell_of, c.cell_start, c.order, grid.ncx)
def call(f, outs):
    f(p.x, p.y, p.u, p.v, p.rho, w.pr, p.m, p.kind, w.txx, w.txy, w.tyy, *nargs(f), sim.params, *outs)
def outs():
    return [np.zeros(n) for _ in range(11)]
res = {}
for name, f in loops.items():
    o = outs(); call(f, o); res[name] = o
names = ["drho", "ax", "ay", "xu", "xv", "vsig", "fbx", "fby"]
for a, b, nm in zip(res["new"], res["old"], names):
    sc = np.abs(b).max() or 1.0
    print(f"{nm}: max |new-old| / max|old| = {np.abs(a - b).max() / sc:.2e}")
for rep in range(3):
    for name, f in loops.items():
        o = res[name]
        t0 = time.perf_counter(); c0_ = time.process_time()
        for _ in range(10): call(f, o)
        dt = (time.perf_counter() - t0) / 10; dc = (time.process_time() - c0_) / 10
        print(f"{rep} {name}: {dt*1e3:.1f} ms wall  {dc*1e3:.1f} ms cpu per pass ({n} particles)")
sps = {"old": old.make_sps_loop(kernel.fw, kernel.support), "new": new.make_sps_loop(kernel.fw, kernel.support)}
so = {}
for name, f in sps.items():
    o = [np.zeros(n) for _ in range(3)]
    f(p.x, p.y, p.u, p.v, p.rho, p.m, p.kind, *nargs(f), sim.params, *o)
    so[name] = o
for a_, b_ in zip(so["new"], so["old"]):
    print(f"sps stress: max |new-old| / max|old| = {np.abs(a_ - b_).max() / (np.abs(b_).max() or 1.0):.2e}")
for rep in range(3):
    for name, f in sps.items():
        o = so[name]
        t0 = time.perf_counter(); c0_ = time.process_time()
        for _ in range(10):
            f(p.x, p.y, p.u, p.v, p.rho, p.m, p.kind, *nargs(f), sim.params, *o)
        dt = (time.perf_counter() - t0) / 10; dc = (time.process_time() - c0_) / 10
        print(f"{rep} sps {name}: {dt*1e3:.1f} ms wall  {dc*1e3:.1f} ms cpu per pass")
