"""A running simulation: particles, compiled scheme, neighbour grid, bodies and the step loop."""

from __future__ import annotations

import math
import time
import numpy as np
from numba import njit

from .backends import cpu_update
from .bodies import BodySet
from .config import SchemeConfig
from .integrators import INTEGRATORS
from .neighbors import CellGrid, CellList, VerletList
from .physics.eos import tait_b
from .physics.timestep import step_from_maxima, time_step
from .scheme import build_scheme, wall_normal_dissipation
from .state import BODY, FLUID, OUT, Particles, take_into
from .workspace import Workspace


class InstabilityError(RuntimeError):
    """The run went unstable; the message names the step, time, quantity and particle."""


@njit(cache=True)
def _body_force(m, kind, fbx, fby):
    """The sum in one thread: the same bits whatever the number of threads (a threaded sum
    adds the threads' partial sums in another order), and no thread pool to wake between steps
    (the measurements ask for it twice a sample; microseconds at 10^5 particles)."""
    fx = 0.0
    fy = 0.0
    for i in range(m.shape[0]):
        if kind[i] == FLUID:
            fx -= m[i] * fbx[i]
            fy -= m[i] * fby[i]
    return fx, fy


@njit(cache=True)
def _body_moment(x, y, m, kind, fbx, fby, fbm, cx, cy):
    """In one thread, as ``_body_force``: the same bits whatever the number of threads."""
    mz = 0.0
    for i in range(m.shape[0]):
        if kind[i] == FLUID:
            mz -= m[i] * ((x[i] - cx) * fby[i] - (y[i] - cy) * fbx[i] - fbm[i])
    return mz


@njit(cache=True)
def _first_non_finite(x, y, u, v, rho, n):
    """Index of the first of the first n (real) particles with a non-finite position, velocity
    or density; -1 if none."""
    for i in range(n):
        if not (np.isfinite(x[i]) and np.isfinite(y[i]) and np.isfinite(u[i])
                and np.isfinite(v[i]) and np.isfinite(rho[i])):
            return i
    return -1


@njit(cache=True)
def _retire(x, y, u, v, rho, p, kind, n, xmin, xmax, ymin, ymax, rho_lo, rho_hi, park_x, park_y, rho0):
    """Retire the FLUID particles (of the first n) outside [xmin, xmax] x [ymin, ymax] or with a
    density outside [rho_lo, rho_hi]: kind OUT, at rest at (park_x, park_y) with rho0 and p = 0.
    Returns (left, dense, first, x, y, rho): how many left the domain, how many had their
    density out of range, the index of the first retired (-1 if none) and its position and
    density before it was parked (nan if none). Non-finite values are left for the finite check
    to report."""
    left = 0
    dense = 0
    first = -1
    xf = np.nan
    yf = np.nan
    rf = np.nan
    for i in range(n):
        if kind[i] != FLUID:
            continue
        outside = x[i] < xmin or x[i] > xmax or y[i] < ymin or y[i] > ymax
        bad_rho = rho[i] < rho_lo or rho[i] > rho_hi
        if not (outside or bad_rho):
            continue
        if outside:
            left += 1
        else:
            dense += 1
        if first < 0:
            first = i
            xf = x[i]
            yf = y[i]
            rf = rho[i]
        kind[i] = OUT
        x[i] = park_x
        y[i] = park_y
        u[i] = 0.0
        v[i] = 0.0
        rho[i] = rho0
        p[i] = 0.0
    return left, dense, first, xf, yf, rf


class Simulation:
    """Particles advanced by a scheme and an integrator.

    dx      particle spacing (m); h = scheme.h_factor * dx
    c0      speed of sound (m/s)
    domain  (xmin, xmax, ymin, ymax) box the fluid stays in (m); a fluid particle more than 2h
            outside it, or with rho/rho0 beyond ``density_ratio_limit`` (or its inverse), is
            retired as OUT (``slamsph.state``), and the run stops as unstable when more than
            ``max_out_fraction`` of the fluid particles are out (0: at the first)
    """

    def __init__(
        self,
        particles: Particles,
        scheme_config: SchemeConfig,
        *,
        dx: float,
        c0: float,
        domain: tuple[float, float, float, float],
        bodies: BodySet | None = None,
        integrator=None,
        density_ratio_limit: float = 1.3,
        max_out_fraction: float = 0.0,
        dt_floor_factor: float = 1e-4,
        mirror=None,
    ):
        self.particles = particles
        self.config = scheme_config.validate()
        self.scheme = build_scheme(scheme_config, dx=dx, c0=c0,
                                   bodies=bool(np.any(particles.kind == BODY)))
        self.dx = dx
        self.c0 = c0
        self.h = scheme_config.h_factor * dx
        self.rho0 = scheme_config.rho0
        self.gamma = scheme_config.gamma
        self.b = tait_b(c0, self.rho0, self.gamma)
        self.params = self.scheme.params(dx=dx, c0=c0)
        self.domain = domain
        self.bodies = bodies if bodies is not None else BodySet()
        #: the world wall normals of turned bodies (BodySet.wall_normals), if the scheme reads them
        self._normal_scratch: dict | None = {} if wall_normal_dissipation(scheme_config) else None
        self.integrator = integrator or INTEGRATORS[self.config.integrator]()
        self.density_ratio_limit = density_ratio_limit
        self.max_out_fraction = max_out_fraction
        self.first_out = None  # when and which particle was first retired in this session
        self.out_left = 0  # particles retired in this session: left the domain
        self.out_density = 0  # ... had a density ratio beyond the limit
        self.t = 0.0
        self.step_count = 0
        self.n_real = particles.n  # particles past n_real are mirror ghosts
        self.mirror = mirror
        self._list_to_restore = None  # (x, y) of a checkpoint's list, built at the next evaluation
        self._lagged = self.scheme.sps_lagged
        self.work = self._allocate(particles.n)
        self._scratch = {}  # the spare array of the re-sort (state.take_into)
        xmin, xmax, ymin, ymax = domain
        margin = 4 * self.h
        support = self.scheme.kernel.support * self.h
        # the CPU passes read a stored neighbour list with a skin (cells of support + skin)
        self.neighbours = None
        skin = 0.0
        if self.scheme.listed:
            skin = self.config.neighbour_skin * self.h
            self.neighbours = VerletList.allocate(particles.n, support=support, skin=skin,
                                                  tiny=1e-6 * self.h)
        self.grid = CellGrid.covering(xmin - margin, xmax + margin, ymin - margin, ymax + margin,
                                      support + skin)
        self.cells = CellList.allocate(self.grid, particles.n)
        g = self.grid  # retired particles wait beyond the grid's last cell (clamped into it)
        self._park = (g.xmin + (g.ncx + 1) * g.cell_size, g.ymin + (g.ncy + 1) * g.cell_size)
        passes = []
        if self.scheme.wall_pass is not None:
            passes.append(self._wall_pass)
        if self.scheme.gradient_pass is not None:
            passes.append(self._gradient_pass)
        if self.scheme.sps_pass is not None:
            passes.append(self._sps_pass)
        passes.append(self._rates_pass)
        self._passes = tuple(passes)
        self._filter = self._filter_pass if self.scheme.filter_pass is not None else None
        self.timings = {"neighbours": 0.0, "forces": 0.0, "integration": 0.0, "filter": 0.0}
        noop = lambda: None  # noqa: E731
        self.rebuild_ghosts = (lambda: mirror.rebuild(self)) if mirror is not None else noop
        # ghosts copy p but not p/rho^2 of their sources: recompute both after a refresh
        self.refresh_ghosts = ((lambda: (mirror.refresh(self), self.update_pressure()))
                               if mirror is not None else noop)
        self.bodies.start(self)
        self.rebuild_ghosts()
        particles = self.particles
        self.update_pressure()
        self.evaluate()
        self.bodies.after_evaluation(self)
        self.dt = self._next_dt()
        self.dt_floor = dt_floor_factor * self.dt
        if self.scheme.filter_pass is not None:  # compile it now, result discarded
            c = self.cells
            self.scheme.filter_pass(particles.x, particles.y, particles.rho, particles.m,
                                    particles.kind, c.cell_of, c.cell_start, c.order,
                                    self.grid.ncx, self.h, self.work.rho_filtered)
        for k in self.timings:  # compilation is not a phase of the run
            self.timings[k] = 0.0

    def _allocate(self, n: int) -> Workspace:
        return Workspace.allocate(n, lagged=self._lagged, filtered=self.scheme.filter_pass is not None,
                                  wall_velocity=self.scheme.wall_velocity,
                                  density_gradient=self.scheme.gradient_pass is not None)

    def _pair_velocity(self) -> tuple[np.ndarray, np.ndarray]:
        """The velocity the pair terms read: the particles' own, or with the adami wall the one
        its pass wrote (boundary particles' mirrored)."""
        if self.scheme.wall_velocity:
            return self.work.ue, self.work.ve
        return self.particles.u, self.particles.v

    # -- one force evaluation -------------------------------------------------------------
    def evaluate(self) -> None:
        p = self.particles
        t0 = time.perf_counter()
        nl = self.neighbours
        if nl is None:
            self.cells.build(p.x, p.y)
        elif not nl.valid_for(p.x, p.y):
            built, self._list_to_restore = self._list_to_restore, None
            if built is not None and built[0].shape[0] == p.n:  # a checkpoint's (with ghosts)
                self._build_neighbours(*built)
            else:
                self._resort()  # the list's build then reads the positions in memory order
                p = self.particles
                self._build_neighbours(p.x, p.y)
        t1 = time.perf_counter()
        for run_pass in self._passes:
            run_pass()
        t2 = time.perf_counter()
        self.timings["neighbours"] += t1 - t0
        self.timings["forces"] += t2 - t1

    def _wall_pass(self) -> None:
        p, w, c, b = self.particles, self.work, self.cells, self.bodies
        self.scheme.wall_pass(p.x, p.y, p.u, p.v, p.rho, p.p, w.pr, p.kind, p.body, b.kinematics,
                              c.cell_of, c.cell_start, c.order, self.grid.ncx, self.params,
                              w.ue, w.ve)

    def _gradient_pass(self) -> None:
        p, w, c = self.particles, self.work, self.cells
        self.scheme.gradient_pass(p.x, p.y, p.rho, p.m, p.kind, c.cell_of, c.cell_start, c.order,
                                  self.grid.ncx, self.h, w.grx, w.gry)

    def _neighbour_args(self) -> tuple:
        """The neighbourhood arguments of the rates and SPS passes: the stored list (CPU) or
        the cell list (CUDA)."""
        nl = self.neighbours
        if nl is not None:
            return nl.start, nl.index
        c = self.cells
        return c.cell_of, c.cell_start, c.order, self.grid.ncx

    def _sps_pass(self) -> None:
        p, w = self.particles, self.work
        self.scheme.sps_pass(p.x, p.y, *self._pair_velocity(), p.rho, p.m, p.kind,
                             *self._neighbour_args(), self.params, w.txx, w.txy, w.tyy)

    def _wall_normals(self) -> tuple[np.ndarray, np.ndarray]:
        """The boundary particles' wall normals as the rates pass reads them (world frame)."""
        p = self.particles
        if self._normal_scratch is None:  # not read: the particles' own arrays, unturned
            return p.nx_ref, p.ny_ref
        return self.bodies.wall_normals(p, self._normal_scratch)

    def _rates_pass(self) -> None:
        p, w = self.particles, self.work
        self.scheme.rates(p.x, p.y, *self._pair_velocity(), p.rho, w.pr, p.m, p.kind, w.txx, w.txy,
                          w.tyy, w.grx, w.gry, *self._wall_normals(),
                          *self._neighbour_args(), self.params,
                          w.drho, w.ax, w.ay, w.xu, w.xv, w.vsig, w.fbx, w.fby,
                          w.fbm, w.nxx, w.nxy, w.nyy)
        if self._lagged:  # the stress just computed is the one the next evaluation reads
            w.txx, w.nxx = w.nxx, w.txx
            w.txy, w.nxy = w.nxy, w.txy
            w.tyy, w.nyy = w.nyy, w.tyy

    def update_pressure(self) -> None:
        """p (Tait) and p/rho^2 of every particle from its density (boundaries: rho >= rho0)."""
        p = self.particles
        cpu_update.update_pressure(p.rho, p.p, self.work.pr, p.kind, self.rho0, self.b, self.gamma)

    def _filter_pass(self) -> None:
        p, w, c = self.particles, self.work, self.cells
        c.build(p.x, p.y)
        self.scheme.filter_pass(p.x, p.y, p.rho, p.m, p.kind, c.cell_of, c.cell_start, c.order,
                                self.grid.ncx, self.h, w.rho_filtered)
        p.rho[:] = w.rho_filtered

    def _shift(self, dt: float) -> None:
        """Particle shifting after the step (``slamsph.physics.shifting``). The shifts go into
        x0/y0, the integrator's saved state, which is free until the next predictor overwrites it."""
        p, w, c, cfg = self.particles, self.work, self.cells, self.config
        c.build(p.x, p.y)
        if cfg.shifting == "delta-plus":  # -CFL Ma (2h)^2, Ma of the fastest fluid particle
            f = p.kind[:self.n_real] == FLUID
            umax = float(np.sqrt(np.max(p.u[:self.n_real][f] ** 2 + p.v[:self.n_real][f] ** 2))) if f.any() else 0.0
            scale = -cfg.cfl * umax / self.c0 * (2.0 * self.h) ** 2
        else:  # -A h dt |u_i| (|u_i| in the pass)
            scale = -cfg.shift_coef * self.h * dt
        self.scheme.shifting_pass(p.x, p.y, p.u, p.v, p.rho, p.m, p.kind, c.cell_of, c.cell_start,
                                  c.order, self.grid.ncx, self.h, self.dx, scale,
                                  cfg.shift_fs_threshold, w.x0, w.y0)
        n = self.n_real
        p.x[:n] += w.x0[:n]
        p.y[:n] += w.y0[:n]

    def _next_dt(self) -> float:
        w = self.work
        return time_step(w.ax, w.ay, w.vsig, self.particles.kind, self.h, self.c0,
                         self.config.cfl, self.params.nu0)

    # -- the step loop ---------------------------------------------------------------------
    def resize(self, n: int, *, ghost_sources: np.ndarray) -> None:
        """Resize the workspace and cell list to n particles after the ghosts changed: real
        particles keep their carried rates, ghosts take their sources' (mirrored)."""
        old = self.work
        nr = self.n_real
        new = self._allocate(n)
        for name in Workspace.CARRIED:
            getattr(new, name)[:nr] = getattr(old, name)[:nr]
        self.work = new
        self.mirror_work(ghost_sources)
        if self.cells.cell_of.shape[0] != n:
            self.cells = CellList.allocate(self.grid, n)
        if self.neighbours is not None:  # the ghosts changed
            self.neighbours.invalidate()

    def mirror_work(self, ghost_sources: np.ndarray) -> None:
        """Give the ghosts (particles n_real, n_real + 1, ...) their sources' carried rates,
        mirrored."""
        from .symmetry import ODD_WORK

        odd = set(ODD_WORK) | {"txy"}  # tau_xy changes sign under the mirror x -> -x
        nr = self.n_real
        for name in Workspace.CARRIED:
            a = getattr(self.work, name)
            a[nr:] = -a[ghost_sources] if name in odd else a[ghost_sources]

    def step(self) -> float:
        """Advance one time step; returns the dt used."""
        self.rebuild_ghosts()
        dt = self.dt
        inside = self.timings["neighbours"] + self.timings["forces"]
        t0 = time.perf_counter()
        # the filter sees the corrector's densities before the boundary clamp of the EOS
        filtered = self._filter is not None and (self.step_count + 1) % self.config.filter_every == 0
        maxima = self.integrator.step(self, dt, not filtered)
        self.t += dt
        self.step_count += 1
        t1 = time.perf_counter()
        if filtered:
            self._filter()
            self.update_pressure()
        if self.scheme.shifting_pass is not None:
            self._shift(dt)
        t2 = time.perf_counter()
        if maxima is None:
            self.dt = self._next_dt()
        else:  # (max |a|^2, max vsig) over the rates of this step's evaluation
            self.dt = step_from_maxima(maxima[0], maxima[1], self.h, self.c0, self.config.cfl,
                                       self.params.nu0)
        if self.neighbours is None and self.step_count % self.config.resort_every == 0:
            self._resort()
        t3 = time.perf_counter()
        inside = self.timings["neighbours"] + self.timings["forces"] - inside
        self.timings["integration"] += (t1 - t0) - inside + (t3 - t2)
        self.timings["filter"] += t2 - t1
        return dt

    def _resort(self) -> None:
        """Reorder particles (and the workspace) by cell for memory locality. Without
        ghosts this allocates nothing: each array is gathered through one spare array
        (``state.take_into``).

        With a neighbour list (CPU) this runs at every build of the list, which can come in the
        middle of a step (at the evaluation), so every workspace array is reordered, the
        integrator's saved state included; otherwise every ``resort_every`` steps, between
        steps, with the cells of the last evaluation."""
        names = Workspace.CARRIED
        if self.neighbours is not None:
            self.cells.build(self.particles.x, self.particles.y)
            self.neighbours.invalidate()
            names = Workspace.SAVED + Workspace.CARRIED
        order = self.cells.order  # overwritten only by the next binning
        if self.n_real < order.size:
            order = order[order < self.n_real]
            if self.mirror is not None:  # the ghosts' sources, by their new indices
                new_index = np.empty(order.size, np.int64)
                new_index[order] = np.arange(order.size)
                self.mirror.renumber(new_index)
            if order.size < self.particles.n:  # the ghosts keep their places
                order = np.concatenate([order, np.arange(order.size, self.particles.n)])
        scratch = self._scratch
        self.particles.take(order, scratch)
        w = self.work
        for name in names:
            setattr(w, name, take_into(getattr(w, name), order, scratch))

    def update_cells(self) -> None:
        """Make the cell list fit for lookups at the current positions (probes, interpolation:
        particles within the support of a point are in its 3x3 cells). While the neighbour list
        is valid the cells need no rebuild: every binning since the list's build (which bins too)
        is of positions within skin/2 of the list's, so within a skin of the current ones, and
        the cells are of support + skin."""
        p = self.particles
        nl = self.neighbours
        if nl is None or not nl.valid_for(p.x, p.y, threads=False):  # between steps: no thread pool
            self.cells.build(p.x, p.y)

    def restore_neighbours(self, x_built: np.ndarray, y_built: np.ndarray) -> None:
        """Rebuild the neighbour list exactly as it was built at positions (x_built, y_built)
        of the particles (ghosts included), in their current order (a checkpoint's): they are
        only reordered at the list's builds, so this is the list of the run that wrote it (the
        same pairs in the same order: a bitwise-identical continuation). With mirror ghosts
        (not in a checkpoint: rebuilt at the next step, in the saved order of their sources)
        the list is built at the next evaluation."""
        nl = self.neighbours
        if nl is None:
            return
        self._list_to_restore = (x_built, y_built)
        if x_built.shape[0] == self.particles.n:
            self._build_neighbours(x_built, y_built)
            self._list_to_restore = None

    def _build_neighbours(self, x: np.ndarray, y: np.ndarray) -> None:
        """Bin the particles at positions x, y and build the neighbour list from those cells."""
        self.cells.build(x, y)
        self.neighbours.build(x, y, self.cells)

    def check(self) -> None:
        """Retire as OUT the fluid particles that left the domain (by more than 2h) or whose
        density ratio rho/rho0 left [1/limit, limit] (spray torn apart; DualSPHysics excludes
        such particles the same way, its RhopOut); raise InstabilityError if more than
        max_out_fraction of the fluid is out, if a value is non-finite, or if dt collapsed
        below its floor."""
        p = self.particles
        n = self.n_real
        xmin, xmax, ymin, ymax = self.domain
        m = 2 * self.h
        where = f"at step {self.step_count}, t = {self.t:.6g} s"
        i = _first_non_finite(p.x, p.y, p.u, p.v, p.rho, n)
        if i >= 0:
            raise InstabilityError(f"non-finite value {where}: particle {i} "
                                   f"(x={p.x[i]}, y={p.y[i]}, u={p.u[i]}, v={p.v[i]}, rho={p.rho[i]})")
        lim = self.density_ratio_limit
        left, dense, i, x_out, y_out, rho_out = _retire(
            p.x, p.y, p.u, p.v, p.rho, p.p, p.kind, n, xmin - m, xmax + m, ymin - m, ymax + m,
            self.rho0 / lim, self.rho0 * lim, self._park[0], self._park[1], self.rho0)
        if left or dense:
            self.out_left += left
            self.out_density += dense
            what = (f"particle {i} at (x, y) = ({x_out:.4g}, {y_out:.4g}) with rho/rho0 = "
                    f"{rho_out / self.rho0:.4g}")
            if self.first_out is None:
                self.first_out = {"t": self.t, "step": self.step_count, "particle": what}
            n_out = self.out_count()
            n_fluid = n_out + int(np.count_nonzero(p.kind[:n] == FLUID))
            if n_out > self.max_out_fraction * n_fluid:
                raise InstabilityError(
                    f"{n_out} of {n_fluid} fluid particles are out, more than max_out_fraction = "
                    f"{self.max_out_fraction:g} ({left} left the domain and {dense} had a density ratio "
                    f"beyond the limit {lim} {where}; the first: {what})")
        if not math.isfinite(self.dt) or self.dt < self.dt_floor:
            raise InstabilityError(f"time step dt = {self.dt:.3g} s fell below its floor {self.dt_floor:.3g} s {where}")

    # -- measurements ----------------------------------------------------------------------
    def out_count(self) -> int:
        """Number of fluid particles retired as OUT (they left the domain or their density range)."""
        return int(np.count_nonzero(self.particles.kind[:self.n_real] == OUT))

    def body_force(self) -> tuple[float, float]:
        """(Fx, Fy) per unit width exerted by the fluid on all BODY particles (last evaluation)."""
        w = self.work
        n = self.n_real
        return _body_force(self.particles.m[:n], self.particles.kind[:n], w.fbx[:n], w.fby[:n])

    def body_moment(self, cx: float, cy: float) -> float:
        """Moment (N m per unit width, counter-clockwise positive) about the point (cx, cy) of
        the forces the fluid exerts on all BODY particles (last evaluation): the moment of the
        reactions of the pair forces at the body particles, exact for non-central pair forces
        too (``backends.cpu.make_rates_loop``, fbm)."""
        w = self.work
        n = self.n_real
        p = self.particles
        return _body_moment(p.x[:n], p.y[:n], p.m[:n], p.kind[:n], w.fbx[:n], w.fby[:n], w.fbm[:n],
                            float(cx), float(cy))
