"""Water entry of any rigid 2D section: a circular cylinder, or a polygon read from a CSV of
offsets (a real ship section), at an imposed constant speed, heeled (``heel``), oblique
(``horizontal_velocity``), rolling, following a velocity table (a sign change pulls it out
again: water exit), or free (``cases.entry.EntryMotion``).

The section (``slamsph.sections``) is filled with ``layers`` layers of dynamic boundary particles
parallel to its surface at the run's dx; its keel starts ``gap`` above the still water on the
tank's centre line. Probes are placed by arc length from the keel along the starboard side.

Measurements (files in the run folder):
  probes.csv    t, tau, p_s<s> (Pa): the pressure on the surface at arc length s from the keel,
                read as ``pressure_readout`` says (default: the body's reaction per length;
                or the fluid's Shepard pressure ``probe_offset`` outside it), over
                ``probe_footprint``, NaN while dry; moving with the body;
                in a full run also p_left_s<s>, at arc length s from the keel along the port
                (left) side
  force.csv     t, tau, Fz (N/m, up positive; the whole section in a half-domain run),
                s_over_D (keel penetration over the breadth D), Cs = Fz / (0.5 rho V^2 D)
                with V the current speed (the cylinder's slamming coefficient); in a full run
                also Fx (N/m) and Mz (N m/m, counter-clockwise, about the centre of gravity)
  motion.csv    t, tau, y_apex (keel height, m), penetration, V, a (downward positive), Fz;
                in a full run also x_apex, U, roll_deg, roll_rate_deg_s, Fx, Mz
  wetted.csv    t, tau, s_wet_right (m: the wetted arc length from the keel along the
                starboard side, where the water touches it: ``surface.wetted``),
                separated_right (1 where, once the keel is a spacing deep, the side is dry next
                to the keel: the flow has separated there, else 0); in a full run the same for
                the port side (_left)
  pressure_distribution_t<time>.csv   s (m from the keel), p_right (starboard), p_left (port,
                in a full run), NaN where dry, at ``distribution_times``
For a cylinder the plots and ``summary.json`` compare Cs(s/D) with von Karman (1929), Wagner
(1932) and Campbell & Weynberg (1980) (``slamsph.theory.cylinder``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import ClassVar

import numpy as np

from ..bodies import BodySet, RigidBody, rotate
from ..config import ConfigError, _check_choice, _check_positive, toml_value
from ..geometry import block, tank_walls, wall_layers
from ..io.files import read_csv
from ..surface import READOUTS, body_force_now, body_moment_now, surface_pressure
from ..signals import CS_MLM_WINDOW, CS_WINDOW, probe_peaks, smoothed_cs
from ..state import BODY, FLUID, WALL
from .base import Case, Setup, join_particles
from .entry import BodyMotionRecord, EntryMotion, probe_columns


@dataclass(frozen=True)
class SectionEntry(EntryMotion, Case):
    """Rigid section entering calm water; lengths in m, speeds in m/s, times in s.

    The fields of its motion in three degrees of freedom (heel, horizontal_velocity, roll_rate,
    the velocity table, inertia, free_horizontal, cog) are those of ``cases.entry.EntryMotion``;
    a section's |heel| must stay below 90 deg.

    shape            "cylinder" (of ``radius``) or "polygon" (read from ``section_file``)
    radius           cylinder radius (m), > 0
    section_file     CSV of the section: columns z,half_breadth (offsets: half-breadths at
                     heights above the keel, closed by a flat deck) or x,y (a closed polygon)
    tank_width       inner width of the tank (m); the section enters on its centre line
    tank_height      inner height of the tank (m)
    depth            still-water depth (m), at least 10 dx
    gap              keel height above the still water at t = 0 (m), >= 0 (heeled, the whole
                     section must start above the water)
    velocity         entry speed (m/s, downward positive); with motion = "free", the speed at t = 0
    motion           "imposed" (constant velocity) or "free" (gravity and the fluid force; needs mass)
    mass             mass per unit width (kg/m), for motion = "free"
    probes_s         probe positions: arc length from the keel along the starboard side (m)
    probe_offset     distance of the probe points outside the surface, into the fluid (m); 0 = 1 dx
    probe_footprint  sensor size (m along the surface, like a transducer's diameter) over which a
                     probe averages the pressure, its dry part at 0 (``slamsph.surface``); 0 = a point
    pressure_readout  how the probes and distributions read the pressure on the surface:
                     "reaction" (the wall model's force on the body per length of surface) or
                     "fluid" (the fluid's Shepard pressure ``probe_offset`` outside it;
                     ``slamsph.surface``)
    symmetric        simulate the half x >= centre line with a mirror plane (the section must be
                     symmetric; forces are reported for the whole section)
    distribution_times  times (s) at which the pressure along each side is written
                     (pressure_distribution_t<time>.csv); empty = none
    """

    name: ClassVar[str] = "section"
    #: runs before the reaction read-out (issue 19) read the fluid's pressure next to the face
    FORMER_DEFAULTS: ClassVar[dict] = {"pressure_readout": "fluid"}

    dx: float = 0.004
    t_end: float = 0.055
    shape: str = "cylinder"
    radius: float = 0.1
    section_file: str = ""
    tank_width: float = 1.0
    tank_height: float = 0.8
    depth: float = 0.5
    gap: float = 0.01
    velocity: float = 2.0
    motion: str = "imposed"
    mass: float = 0.0
    probes_s: tuple[float, ...] = (0.0, 0.05)
    probe_offset: float = 0.0
    probe_footprint: float = 0.0
    pressure_readout: str = "reaction"
    symmetric: bool = False
    distribution_times: tuple[float, ...] = ()

    # -- validation -------------------------------------------------------------------------
    def validate(self):
        super().validate()
        if self.shape not in ("cylinder", "polygon"):
            raise ConfigError(f'shape = {toml_value(self.shape)}; choose "cylinder" or "polygon"')
        if self.shape == "cylinder":
            _check_positive("radius", self.radius)
        elif not self.section_file:
            raise ConfigError("shape = 'polygon' needs section_file = \"PATH.csv\" (z,half_breadth or x,y)")
        for f in ("tank_width", "tank_height", "depth"):
            _check_positive(f, getattr(self, f))
        _check_positive("gap", self.gap, allow_zero=True)
        if isinstance(self.heel, (int, float)) and not abs(self.heel) < 90.0:
            raise ConfigError(f"heel = {self.heel} deg must be in (-90, 90): a section heeled further "
                              "would enter deck first")
        _check_positive("probe_offset", self.probe_offset, allow_zero=True)
        _check_positive("probe_footprint", self.probe_footprint, allow_zero=True)
        _check_choice("pressure_readout", self.pressure_readout, READOUTS)
        self.validate_motion()
        sec = self.section
        if sec.breadth >= self.tank_width - 4 * self.dx:
            raise ConfigError(f"the section ({sec.breadth:.3g} m wide) does not fit in tank_width = {self.tank_width} m")
        top = float(self.outline_at(0.0)[:, 1].max())
        if top > self.tank_height:
            raise ConfigError(f"the section (top at {top:.3g} m) does not fit below tank_height = "
                              f"{self.tank_height} m")
        if self.depth / self.dx < 10:
            raise ConfigError(f"dx = {self.dx} m puts {self.depth / self.dx:.1f} particles across depth; at least 10")
        if sec.perimeter / self.dx < 24:
            raise ConfigError(f"dx = {self.dx} m puts {sec.perimeter / self.dx:.0f} particles around the section; "
                              "at least 24 are needed")
        for s in self.probes_s:
            if not 0.0 <= s <= 0.5 * sec.perimeter:
                raise ConfigError(f"probes_s contains {s} m, outside the starboard side (0, {0.5 * sec.perimeter:.4g}) m")
        if self.symmetric and not sec.symmetric(1e-6):
            raise ConfigError("symmetric = true needs a section symmetric about its axis")
        if self.impact_time() >= self.t_end:
            raise ConfigError(f"t_end = {self.t_end} s ends before the impact at t = {self.impact_time():.4g} s")
        return self

    # -- geometry and motion ------------------------------------------------------------------
    @cached_property
    def section(self):
        from .. import sections

        if self.shape == "cylinder":
            return sections.cylinder(self.radius, dx=min(self.dx, self.radius / 8))
        path = Path(self.section_file)
        return sections.load_csv(path)

    @property
    def breadth(self) -> float:
        """D of Cs = F / (0.5 rho V^2 D): 2 radius for a cylinder, the largest width otherwise."""
        return 2.0 * self.radius if self.shape == "cylinder" else self.section.breadth

    def mlm_profile(self):
        """The section's shape (m) for the modified Logvinovich model (``theory.mlm``), or None
        where the model does not apply: it is of a symmetric section entering upright, straight
        down, at a constant speed."""
        from ..theory import cylinder, mlm

        moving_otherwise = self.heel or self.roll_rate or self.horizontal_velocity or self.velocity_table_t
        if self.motion != "imposed" or moving_otherwise:
            return None
        if self.shape == "cylinder":
            return cylinder.profile(self.radius)
        x, y = self.section.starboard_profile()
        return mlm.polyline(x, y) if self.section.symmetric() and x.size >= 2 else None

    @property
    def x_centre(self) -> float:
        return 0.5 * self.tank_width

    def outline(self) -> np.ndarray:
        return np.column_stack([self.section.x, self.section.y])

    def default_cog(self) -> tuple[float, float]:
        """The centroid of the section's area."""
        return self.section.centroid

    def expected_speed(self):
        """3 V (+ the horizontal speed): the flow near the intersection of a blunt body is
        faster than the body."""
        u = max([abs(self.horizontal_velocity)] + [abs(w) for w in self.velocity_table_u])
        return 3.0 * max(self.velocity, self.impact_speed()) + u

    def reference_depth(self):
        return self.depth

    @property
    def offset(self) -> float:
        return self.probe_offset if self.probe_offset > 0 else self.dx

    def surface_points(self, sim, s=None):
        """Points of the surface at arc lengths s (default: the probes') where the section is now,
        and the outward unit normals there: (px, py, nx, ny); s < 0 runs from the keel along the
        port side."""
        x, y, _, _ = self.kinematics(sim)
        th = self.angle_now(sim)
        px, py, nx, ny = self.section.at(np.asarray(self.probes_s if s is None else s, float))
        if th != 0.0:
            px, py = rotate(th, px, py)
            nx, ny = rotate(th, nx, ny)
        return x + px, y + py, nx, ny

    # -- building -----------------------------------------------------------------------------
    def build(self, c0):
        layers = wall_layers(self.scheme.h_factor)
        xm = self.x_centre
        fluid = block(xm if self.symmetric else 0.0, self.tank_width, 0.0, self.depth, self.dx)
        walls = tank_walls(self.tank_width, self.tank_height, self.dx, layers)
        body = self.section.boundary_particles(self.dx, layers)
        mirror = None
        if self.symmetric:
            walls, body, mirror = self.half_domain(walls, body)
        motion = self.body_motion()
        body_p = self.particles_from(self.placed(body), BODY, surface=self.depth,
                                     c0=c0, body=np.zeros(body.n, np.int32), x_ref=body.x, y_ref=body.y,
                                     nx_ref=body.nx, ny_ref=body.ny)
        parts = join_particles(self.particles_from(fluid, FLUID, surface=self.depth, c0=c0),
                               self.particles_from(walls, WALL, surface=self.depth, c0=c0), body_p)
        x_lo = xm if self.symmetric else 0.0
        return Setup(parts, (x_lo, self.tank_width, 0.0, self.tank_height),
                     BodySet([RigidBody(self.shape, 0, motion)]), mirror)

    # -- measurements -------------------------------------------------------------------------
    def time_columns(self):
        return ["t", "tau"]

    def time_values(self, t):
        return [t, self.tau(t)]

    def measurements(self):
        return {"probes.csv": [SectionProbes(self)], "force.csv": [SectionForce(self)],
                "motion.csv": [BodyMotionRecord(self)], "wetted.csv": [SectionWetted(self)]}

    def step_hooks(self):
        return [SectionSnapshots(self)] if self.distribution_times else []

    def side_points(self, sim, side: float):
        """``points_at(s)`` of one side (1: starboard, -1: port) where the section is now; its
        ``key`` (the section, side and pose) names those points in ``surface.step_memo``."""
        x, y, _, _ = self.kinematics(sim)
        return _SidePoints(self, sim, side, key=(id(self), side, x, y, self.angle_now(sim)))

    def sides(self) -> list[tuple[str, float]]:
        return [("right", 1.0)] if self.symmetric else [("right", 1.0), ("left", -1.0)]

    def sides_pressure(self, sim, s_list, *, footprint: float = 0.0) -> list[np.ndarray]:
        """The pressure (Pa) at arc lengths ``s_list[k]`` from the keel of each side k (port:
        clockwise; s_max half the perimeter), read as ``pressure_readout`` says."""
        half = 0.5 * self.section.perimeter
        sides = [(self.side_points(sim, sign), half) for _, sign in self.sides()]
        return surface_pressure(sim, sides, s_list, readout=self.pressure_readout, offset=self.offset,
                                footprint=footprint)

    def geometry(self):
        sec = self.section
        return {"shape": self.shape, "breadth": sec.breadth, "section_height": sec.height,
                "perimeter": sec.perimeter, "tank_width": self.tank_width, "tank_height": self.tank_height,
                "depth": self.depth, "gap": self.gap, "velocity": self.velocity, "motion": self.motion,
                "heel": self.heel, "horizontal_velocity": self.horizontal_velocity,
                "roll_rate": self.roll_rate, "inertia": self.inertia, "cog": list(self.cog_body),
                "moment_about": "the centre of gravity cog",
                "mass": self.mass, "impact_time": self.impact_time(), "acoustic_echo_t": self.acoustic_echo_time(), "probe_offset": self.offset,
                "probe_footprint": self.probe_footprint, "pressure_readout": self.pressure_readout}

    def summary_extra(self, run_dir, sim):
        pr = read_csv(Path(run_dir) / "probes.csv")
        out = probe_peaks(pr["t"], pr, 0.5 * self.scheme.rho0 * self.impact_speed() ** 2)
        if self.shape == "cylinder" and self.mlm_profile() is not None:  # upright, straight down, constant speed
            out.update(cylinder_cs_metrics(self, run_dir))
        return out

    def plots(self, run_dir):
        from ..report.section import section_plots

        return section_plots(self, run_dir)


def cylinder_cs_metrics(case, run_dir) -> dict:
    """Cs against Campbell & Weynberg (1980) over ``CS_WINDOW`` of s/D and against the modified
    Logvinovich model (Korobkin 2004) over ``CS_MLM_WINDOW``: mean and RMS relative error of the
    1 ms-averaged Cs, and the mean Cs itself over ``CS_WINDOW``."""
    from ..theory.cylinder import campbell_weynberg, mlm

    sd, cs = smoothed_cs(run_dir)
    out = {}
    for tag, ref, (lo, hi) in (("cw", campbell_weynberg, CS_WINDOW), ("mlm", mlm, CS_MLM_WINDOW)):
        sel = (sd >= lo) & (sd <= hi) & np.isfinite(cs)
        rel = cs[sel] / ref(sd[sel]) - 1.0 if sel.sum() >= 3 else None
        out[f"cs_{tag}_mean_rel_error"] = None if rel is None else float(np.mean(rel))
        out[f"cs_{tag}_rms_rel_error"] = None if rel is None else float(np.sqrt(np.mean(rel ** 2)))
        if tag == "cw" and rel is not None:
            out.update(cs_mean_window=float(np.mean(cs[sel])), cs_window_s_over_D=list(CS_WINDOW))
    out["cs_mlm_window_s_over_D"] = list(CS_MLM_WINDOW)
    return out


class SectionProbes:
    """p_s<s> on the starboard side; in a full run p_left_s<s> on the port side too."""

    def __init__(self, case: SectionEntry):
        self.case = case
        self.columns = probe_columns(case)

    def sample(self, sim):
        c = self.case
        s = np.asarray(c.probes_s, float)
        ps = c.sides_pressure(sim, [s] * len(c.sides()), footprint=c.probe_footprint)
        return [float(v) for p in ps for v in p]


class SectionForce:
    """Fz, s/D, Cs; in a full run also Fx and Mz (about the centre of gravity)."""

    columns = ["Fz", "s_over_D", "Cs"]

    def __init__(self, case: SectionEntry):
        self.case = case
        self.columns = list(self.columns) + ([] if case.symmetric else ["Fx", "Mz"])

    def sample(self, sim):
        c = self.case
        fx, fz = body_force_now(sim)
        if c.symmetric:
            fz *= 2.0
        _, y, _, v = c.kinematics(sim)
        pen = c.depth - y
        speed = -v
        cs = fz / (0.5 * c.scheme.rho0 * speed * speed * c.breadth) if speed > 0 and pen > 0 else float("nan")
        row = [fz, pen / c.breadth, cs]
        if not c.symmetric:
            row += [fx, body_moment_now(sim, *c.cog_now(sim))]
        return row


class SectionWetted:
    """The wetted arc length from the keel of each side and whether it is dry at the keel."""

    def __init__(self, case: SectionEntry):
        self.case = case
        self.columns = []
        for side, _ in case.sides():
            self.columns += [f"s_wet_{side}", f"separated_{side}"]

    def sample(self, sim):
        from ..surface import wetted

        c = self.case
        half = 0.5 * c.section.perimeter
        s = np.arange(0.5 * sim.dx, half, 0.5 * sim.dx)
        deep = c.depth - c.kinematics(sim)[1] > sim.dx
        row = []
        for _, sign in c.sides():
            wet = wetted(sim, c.side_points(sim, sign), s, s_max=half)
            dry = np.nonzero(~wet)[0]
            row.append(float(s[dry[0] - 1]) if dry.size and dry[0] > 0 else (0.0 if dry.size else half))
            row.append(float(not wet[0]) if deep else float("nan"))
        return row


class SectionSnapshots:
    """The pressure along each side at the case's distribution times."""

    def __init__(self, case: SectionEntry):
        self.case = case
        self.pending = sorted(case.distribution_times)

    def start(self, sim, run_dir):
        self.pending = [t for t in sorted(self.case.distribution_times) if t > sim.t + 1e-12]

    def after_step(self, sim, run_dir):
        from ..io.files import CsvLog

        c = self.case
        half = 0.5 * c.section.perimeter
        while self.pending and sim.t >= self.pending[0] - 1e-12:
            t_req = self.pending.pop(0)
            sim.update_cells()
            s = np.linspace(0.0, half, 100)
            ps = c.sides_pressure(sim, [s] * len(c.sides()))
            cols = {f"p_{side}": p for (side, _), p in zip(c.sides(), ps)}
            with CsvLog(Path(run_dir) / f"pressure_distribution_t{t_req:.4f}.csv", ["s", *cols]) as log:
                for k in range(s.size):
                    log.write([s[k], *[v[k] for v in cols.values()]])

    def finish(self, sim, run_dir):
        pass


class _SidePoints:
    """``points_at(s)`` of one side of a section (``SectionEntry.side_points``)."""

    __slots__ = ("case", "sim", "side", "key")

    def __init__(self, case, sim, side: float, *, key):
        self.case, self.sim, self.side, self.key = case, sim, side, key

    def __call__(self, ss):
        return self.case.surface_points(self.sim, self.side * np.asarray(ss, float))
