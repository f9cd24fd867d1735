"""Water entry of a rigid wedge at an imposed vertical speed (the seed study, sec. 3), heeled
(``heel``) and oblique (``horizontal_velocity``), rolling at an imposed rate or following a
velocity table (a sign change pulls it out again: water exit), or free (``motion = "free"``: a
body of ``mass`` (and ``inertia``) per unit width released at ``velocity``, driven by gravity and
the fluid's force and moment; ``slamsph.bodies.FreeMotion``).

Defaults are the seed's: tank 1 m x 1 m, still water 0.5 m deep, wedge of breadth 0.2 m and
deadrise 30 deg, apex on the tank's centre line 0.01 m above the surface at t = 0, entering at a
constant 2 m/s; pressure probes 2 cm and 9 cm from the apex along the right face.

Measurements (files in the run folder):
  probes.csv    t, tau, p_s<s> (Pa): the face pressure at arc length s along the right face,
                read as ``pressure_readout`` says (default: the body's reaction per face length;
                or the Shepard pressure of the fluid ``probe_offset`` outside the face),
                averaged over ``probe_footprint`` along it, NaN while dry (``slamsph.surface``);
                the probes move with the wedge; in a full run also p_left_s<s> at the same arc
                lengths on the left face
  force.csv     t, tau, Fz (N/m, up positive) from the boundary particles (reaction of the
                pair forces on the fluid), Fz_pressure (the face pressure integrated over
                both faces), Cs = Fz / (rho V^3 tau); in a full run also Fx (N/m, +x) and Mz
                (N m/m, counter-clockwise) about the centre of gravity ``cog``, and
                Fx_pressure, Mz_pressure from the integrated face pressure
  wetted.csv    t, tau, s_root (m along the right face), x_root, z_root (m above the apex),
                z_root / (V tau): the root by thickness, where the water on the face is first
                thinner than root_thickness (a point in the jet); s_turnover, n_turnover,
                z_turnover, z_turnover / (V tau): the spray root as the similarity solution
                defines it, the turnover point of the free surface (its foot on the face, and
                its distance from the face; NaN while the scan finds none; see
                ``slamsph.surface``); in a full run also s_root_left, z_root_left, and
                separated_right, separated_left: 1 where, once the apex is a spacing deep (NaN
                before), the face is dry next to the apex (the flow has separated from the apex
                and the face runs dry: its probes and distribution read NaN there), else 0, and
                s_turnover_left, z_turnover_left
  pressure_distribution_t<time>.csv   s, z, p, cp, z_over_Vtau (mean of both faces in a full
                run), p_right, p_left; in a full run also z_right, z_left (m above the apex,
                which differ with heel), cp_right, cp_left and s_over_Vtau
  free_surface_t<time>.csv            x, y of the free surface polyline
  motion.csv    t, tau, y_apex (m), penetration (m), V (m/s, downward positive), a (m/s^2,
                downward positive), Fz (N/m); in a full run also x_apex, U, roll_deg,
                roll_rate_deg_s, Fx, Mz (``cases.entry.BodyMotionRecord``)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import ClassVar

import numpy as np

from ..bodies import BodySet, RigidBody, rotate
from ..config import ConfigError, _check_choice, _check_positive, _check_range
from ..geometry import block, tank_walls, wall_layers, wedge_body
from ..io.files import read_csv
from ..signals import probe_peaks
from ..state import BODY, FLUID, WALL
from ..surface import READOUTS, Face
from .base import Case, Setup, join_particles
from .entry import BodyMotionRecord, EntryMotion
from .wedge_outputs import SnapshotWriter, WedgeForce, WedgeProbes, WettedLength


@dataclass(frozen=True)
class WedgeEntry(EntryMotion, Case):
    """Wedge entering calm water; lengths in m, speeds in m/s, times in s.

    The fields of its motion in three degrees of freedom (heel, horizontal_velocity, roll_rate,
    the velocity table, inertia, free_horizontal, cog) are those of ``cases.entry.EntryMotion``.

    deadrise            deadrise angle beta (deg), in (0, 90)
    breadth             wedge breadth at the knuckle (m), < tank_width
    tank_width          inner width of the tank (m), > 0; the wedge enters on its centre line
    tank_height         inner height of the tank (m), > 0
    depth               still-water depth (m), below tank_height, at least 10 dx
    gap                 apex height above the still water at t = 0 (m), >= 0
    velocity            constant entry speed (m/s, downward positive), > 0; with motion =
                        "free", the speed at t = 0 (>= 0)
    motion              "imposed" (velocity or the velocity table) or "free" (gravity and the
                        fluid force move the wedge vertically, and sideways with
                        free_horizontal; the fluid's moment rolls it with inertia > 0; needs mass)
    mass                mass of the wedge per unit width (kg/m), for motion = "free"
    probes_s            probe positions: arc length from the apex along the right face (m)
    probe_offset        distance of probe points outside the face, into the fluid (m); 0 = 1 dx
    probe_footprint     sensor size (m along the face, like a transducer's diameter) over which a
                        probe averages the pressure, its dry part at 0 (``slamsph.surface``);
                        0 = a point
    pressure_readout    how the probes, distributions and Fz_pressure read the pressure on the
                        face: "reaction" (the wall model's force on the body per face length,
                        smoothed along it) or "fluid" (the fluid's Shepard pressure
                        ``probe_offset`` outside it; ``slamsph.surface``)
    distribution_times  times of pressure distributions and free surfaces (s); empty = the
                        seed's time for 30/45 deg plus the times the Wagner spray root reaches
                        30, 50, 70 and 90% of the knuckle height
    root_thickness      fluid thickness below which the face counts as in the jet (m); 0 = 3 dx
    n_face_points       points along each face for pressure distributions
    symmetric           simulate the half x >= centre line with a mirror plane (half the
                        particles; forces are reported for the whole wedge, 2x the half)
    wedge_centreline    wedge lattice with particles on the centre line (False: mirror-
                        symmetric lattice, always used by symmetric runs)
    face_inset          the wedge's particles this many dx further inside its faces than the
                        usual half spacing, in [0, 1]; 0: the seed's lattice. A dynamic boundary
                        holds the fluid off: at 30 deg, dx = 1.6 mm, the first fluid layer sits
                        1.2 dx outside the face instead of 0.5 dx, so the body acts 0.7 dx larger
                        (the force starts 1 dx of travel before the apex reaches the water, and
                        is 10-30% high to tau = 6 ms). 0.7 takes that out (README, "Body
                        pressure"); the faces, probes and theory stay on the geometric face
    """

    name: ClassVar[str] = "wedge"
    #: runs before the reaction read-out (issue 19) read the fluid's pressure next to the face
    FORMER_DEFAULTS: ClassVar[dict] = {"pressure_readout": "fluid"}

    dx: float = 0.005
    t_end: float = 0.03
    deadrise: float = 30.0
    breadth: float = 0.2
    tank_width: float = 1.0
    tank_height: float = 1.0
    depth: float = 0.5
    gap: float = 0.01
    velocity: float = 2.0
    motion: str = "imposed"
    mass: float = 0.0
    probes_s: tuple[float, ...] = (0.02, 0.09)
    probe_offset: float = 0.0
    probe_footprint: float = 0.0
    pressure_readout: str = "reaction"
    distribution_times: tuple[float, ...] = ()
    root_thickness: float = 0.0
    n_face_points: int = 60
    symmetric: bool = False
    wedge_centreline: bool = True
    face_inset: float = 0.0

    # -- validation -----------------------------------------------------------------------
    def validate(self):
        super().validate()
        _check_range("deadrise", self.deadrise, 0.0, 90.0)
        for f in ("breadth", "tank_width", "tank_height", "depth"):
            _check_positive(f, getattr(self, f))
        _check_positive("gap", self.gap, allow_zero=True)
        hmax = min(self.deadrise, 90.0 - self.deadrise)
        if isinstance(self.heel, (int, float)) and not abs(self.heel) < hmax:
            why = ("the keel is no longer the lowest point" if abs(self.heel) >= self.deadrise
                   else "a face would be vertical or overhanging")
            raise ConfigError(f"heel = {self.heel} deg must be in (-{hmax:g}, {hmax:g}) for deadrise = "
                              f"{self.deadrise:g} deg: at |heel| >= {hmax:g} {why}")
        self.validate_motion()
        _check_positive("probe_offset", self.probe_offset, allow_zero=True)
        _check_positive("probe_footprint", self.probe_footprint, allow_zero=True)
        _check_positive("root_thickness", self.root_thickness, allow_zero=True)
        _check_range("face_inset", self.face_inset, 0.0, 1.0, lo_open=False, hi_open=False)
        _check_choice("pressure_readout", self.pressure_readout, READOUTS)
        if self.depth >= self.tank_height:
            raise ConfigError(f"depth = {self.depth} m must be below tank_height = {self.tank_height} m")
        if self.breadth >= self.tank_width:
            raise ConfigError(f"breadth = {self.breadth} m must be smaller than tank_width = {self.tank_width} m")
        top = float(self.outline_at(0.0)[:, 1].max())
        if top > self.tank_height:
            raise ConfigError(f"the wedge (top at {top:.3g} m) does not fit below tank_height = "
                              f"{self.tank_height} m")
        for s in self.probes_s:
            if not 0.0 < s < self.face_length:
                raise ConfigError(f"probes_s contains {s} m, outside the face (0, {self.face_length:.4g}) m")
        if self.face_length / self.dx < 8:
            raise ConfigError(f"dx = {self.dx} m puts {self.face_length / self.dx:.1f} particles along a "
                              f"wedge face; at least 8 are needed")
        if self.depth / self.dx < 10:
            raise ConfigError(f"dx = {self.dx} m puts {self.depth / self.dx:.1f} particles across "
                              f"depth = {self.depth} m; at least 10 are needed")
        if self.impact_time() >= self.t_end:
            raise ConfigError(f"t_end = {self.t_end} s ends before the impact at t = {self.impact_time():.4g} s")
        return self

    # -- geometry and motion ---------------------------------------------------------------
    @property
    def beta(self) -> float:
        return math.radians(self.deadrise)

    @property
    def wedge_height(self) -> float:
        return 0.5 * self.breadth * math.tan(self.beta)

    @property
    def face_length(self) -> float:
        return 0.5 * self.breadth / math.cos(self.beta)

    @property
    def x_centre(self) -> float:
        return 0.5 * self.tank_width

    def outline(self) -> np.ndarray:
        """Apex and knuckles relative to the apex, unheeled."""
        half, top = 0.5 * self.breadth, self.wedge_height
        return np.array([[0.0, 0.0], [half, top], [-half, top]])

    def default_cog(self) -> tuple[float, float]:
        """On the axis at 2/3 of the height (the centroid of the wedge's triangle)."""
        return 0.0, 2.0 * self.wedge_height / 3.0

    @property
    def face_deadrise(self) -> tuple[float, float]:
        """(right, left) deadrise angles of the faces at t = 0 (deg): deadrise +/- heel."""
        return self.deadrise + self.heel, self.deadrise - self.heel

    def penetration(self, t: float) -> float:
        """Apex depth below the still water at t, for an imposed motion."""
        return self.depth - self.body_motion().position(t)[1]

    def faces(self, t: float, apex: tuple[float, float] | None = None,
              theta: float | None = None) -> tuple[Face, Face]:
        """(right, left) faces at time t (imposed motion), or with the apex at ``apex`` and the
        roll angle ``theta`` (rad)."""
        if apex is None or theta is None:
            x, y, th = self.pose(t)
            apex = (x, y) if apex is None else apex
            theta = th if theta is None else theta
        xa, ya = apex
        out = []
        for side in (1.0, -1.0):  # right, left: tangent (+-cos b, sin b), normal (+-sin b, -cos b)
            tx, ty = rotate(theta, side * math.cos(self.beta), math.sin(self.beta))
            nx, ny = rotate(theta, side * math.sin(self.beta), -math.cos(self.beta))
            out.append(Face(xa, ya, tx, ty, nx, ny, self.face_length))
        return out[0], out[1]

    def faces_now(self, sim) -> tuple[Face, Face]:
        """(right, left) faces where the wedge is now in ``sim``."""
        x, y, _, _ = self.kinematics(sim)
        return self.faces(sim.t, apex=(x, y), theta=self.angle_now(sim))

    def expected_speed(self):
        """Wagner's speed of the contact point, dc/dt = (pi/2) V / tan(beta) (Wagner 1932), with
        the flatter face's deadrise (beta - |heel|), plus the horizontal speed, or V if larger:
        the fastest flow near the spray root that the pressure depends on."""
        v = max(self.velocity, max(self.velocity_table_v, default=0.0), self.impact_speed())
        u = max([abs(self.horizontal_velocity)] + [abs(w) for w in self.velocity_table_u])
        flat = math.radians(min(self.face_deadrise))
        return max(v, 0.5 * math.pi * v / math.tan(flat)) + u

    def reference_depth(self):
        return self.depth

    @property
    def offset(self) -> float:
        return self.probe_offset if self.probe_offset > 0 else self.dx

    @property
    def root_thick(self) -> float:
        return self.root_thickness if self.root_thickness > 0 else 3.0 * self.dx

    def output_times(self) -> list[float]:
        if self.distribution_times:
            return sorted(t for t in self.distribution_times if 0 < t <= self.t_end)
        ti = self.impact_time()
        v = self.impact_speed()
        times = [ti + f * self.wedge_height / (0.5 * math.pi * v) for f in (0.3, 0.5, 0.7, 0.9)]
        seed = {30.0: 0.0167, 45.0: 0.0262}.get(float(self.deadrise))
        if seed is not None:
            times.append(seed)
        return sorted({round(t, 6) for t in times if ti < t <= self.t_end})

    # -- building ---------------------------------------------------------------------------
    def build(self, c0):
        layers = wall_layers(self.scheme.h_factor)
        xm = self.x_centre
        fluid = block(xm if self.symmetric else 0.0, self.tank_width, 0.0, self.depth, self.dx)
        walls = tank_walls(self.tank_width, self.tank_height, self.dx, layers)
        wedge = wedge_body(self.deadrise, self.breadth, self.dx, layers,
                           centreline=self.wedge_centreline and not self.symmetric,
                           inset=self.face_inset)
        mirror = None
        if self.symmetric:
            walls, wedge, mirror = self.half_domain(walls, wedge)
        motion = self.body_motion()
        body = self.particles_from(
            self.placed(wedge), BODY, surface=self.depth, c0=c0,
            body=np.zeros(wedge.n, np.int32), x_ref=wedge.x, y_ref=wedge.y, nx_ref=wedge.nx,
            ny_ref=wedge.ny,
        )
        parts = join_particles(
            self.particles_from(fluid, FLUID, surface=self.depth, c0=c0),
            self.particles_from(walls, WALL, surface=self.depth, c0=c0),
            body,
        )
        bodies = BodySet([RigidBody("wedge", 0, motion)])
        x_lo = xm if self.symmetric else 0.0
        return Setup(parts, (x_lo, self.tank_width, 0.0, self.tank_height), bodies, mirror)

    # -- measurements -------------------------------------------------------------------------
    def time_columns(self):
        return ["t", "tau"]

    def time_values(self, t):
        return [t, self.tau(t)]

    def measurements(self):
        return {
            "probes.csv": [WedgeProbes(self)],
            "force.csv": [WedgeForce(self)],
            "wetted.csv": [WettedLength(self)],
            "motion.csv": [BodyMotionRecord(self)],
        }

    def step_hooks(self):
        return [SnapshotWriter(self)]

    def geometry(self):
        return {
            "tank_width": self.tank_width, "tank_height": self.tank_height, "depth": self.depth,
            "deadrise": self.deadrise, "breadth": self.breadth, "gap": self.gap,
            "velocity": self.velocity, "motion": self.motion, "mass": self.mass,
            "heel": self.heel, "horizontal_velocity": self.horizontal_velocity,
            "roll_rate": self.roll_rate, "inertia": self.inertia,
            "cog": list(self.cog_body), "moment_about": "the centre of gravity cog",
            "impact_time": self.impact_time(), "acoustic_echo_t": self.acoustic_echo_time(),
            "probe_offset": self.offset, "probe_footprint": self.probe_footprint,
            "pressure_readout": self.pressure_readout, "root_thickness": self.root_thick,
        }

    def summary_extra(self, run_dir, sim):
        pr = read_csv(Path(run_dir) / "probes.csv")
        out = probe_peaks(pr["t"], pr, 0.5 * self.scheme.rho0 * self.velocity ** 2)
        fr = read_csv(Path(run_dir) / "force.csv")
        if fr["Fz"].size:
            k = int(np.nanargmax(fr["Fz"]))
            out["peak_Fz"] = float(fr["Fz"][k])
            out["peak_Fz_t"] = float(fr["t"][k])
            cs = fr["Cs"][fr["tau"] > 0.1 * (self.t_end - self.impact_time())]
            out["peak_slamming_coefficient"] = float(np.nanmax(cs)) if cs.size and np.any(np.isfinite(cs)) else None
        return out

    def plots(self, run_dir):
        if self.asymmetric:  # heeled, oblique or rolling: each face, the asymmetric theory
            from ..report.asymmetric import asymmetric_plots

            return asymmetric_plots(self, run_dir)
        from ..report.wedge import wedge_plots

        return wedge_plots(self, run_dir)
