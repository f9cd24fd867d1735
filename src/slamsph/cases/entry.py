"""What the water-entry cases (wedge, section) share: the body's motion in three degrees of
freedom (imposed, tabulated or free), its validation, the impact time and speed, the body's
current pose, the motion record and the half-domain set-up with a mirror plane.

A case using ``EntryMotion`` has, besides the fields declared here, ``motion`` ("imposed" |
"free"), ``mass``, ``velocity`` (entry speed, or the speed at t = 0 in free fall), ``gap``,
``depth``, ``symmetric``, ``tank_width`` and a ``scheme``; its body reference point (the
wedge's apex, the section's keel) starts ``gap`` above the still water on the tank's centre line
``x_centre``. The case gives ``outline()`` (the body's corner points relative to the reference
point, unheeled) and ``default_cog()``.

Angles: the roll angle theta is counter-clockwise positive (x to the right, y up); a body
heeled by ``heel`` has theta = heel at t = 0. Imposed and free roll turn about the centre of
gravity ``cog`` (fixed in the body), and the roll moment ``Mz`` is reported about it.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from ..bodies import ConstantVelocity, FreeMotion, ImposedMotion, TabulatedVelocity, rotate
from ..config import ConfigError, _check_positive, toml_value
from ..geometry import Lattice
from ..surface import body_force_now, body_moment_now

MOTIONS = ("imposed", "free")


def _check_finite(name, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(f"{name} = {value!r} must be a finite number")


@dataclass(frozen=True)
class Pivoted(ImposedMotion):
    """An imposed motion ``law`` of a centre C (position, velocity, angle) carried to a point
    fixed in the body at ``offset`` from C (in the body's frame at theta = 0): the reference
    point C + Q(theta) offset, so that the body rolls about C."""

    law: ImposedMotion
    offset: tuple[float, float]

    def _arm(self, t):
        return rotate(self.law.angle(t), *self.offset)

    def position(self, t):
        (x, y), (ox, oy) = self.law.position(t), self._arm(t)
        return x + ox, y + oy

    def velocity(self, t):
        (u, v), (ox, oy), w = self.law.velocity(t), self._arm(t), self.law.angular_velocity(t)
        return u - w * oy, v + w * ox

    def acceleration(self, t):
        (ax, ay), (ox, oy) = self.law.acceleration(t), self._arm(t)
        w, al = self.law.angular_velocity(t), self.law.angular_acceleration(t)
        return ax - al * oy - w * w * ox, ay + al * ox - w * w * oy

    def angle(self, t):
        return self.law.angle(t)

    def angular_velocity(self, t):
        return self.law.angular_velocity(t)

    def angular_acceleration(self, t):
        return self.law.angular_acceleration(t)


#: where the impact's acoustic echo's front is back at the body, as a fraction of the round trip
#: 2 L / c0 to the nearest of the tank's side walls and floor (``EntryMotion.acoustic_echo_time``):
#: measured at 0.88 for the cylinder (D = 0.2 m, 2.6 m x 1.3 m tank, dx = 4 mm) and 0.87-0.92
#: for the 30 deg wedge (the seed's 1 m x 0.5 m tank, dx = 3.2 mm), against the same runs in
#: larger tanks (issue 19)
ECHO_FRONT = 0.85


def echo_free_reach(c0: float, t_after_impact: float) -> float:
    """The half-width and depth (m) of a tank, the body on its centre line, from which the
    impact's pressure wave at c0 is not back at the body until ``t_after_impact`` (s) after the
    impact (``EntryMotion.acoustic_echo_time``, inverted)."""
    return c0 * max(t_after_impact, 0.0) / (2.0 * ECHO_FRONT)


@dataclass(frozen=True)
class EntryMotion:
    """The body's motion in three degrees of freedom (fields shared by the entry cases).

    heel                  roll angle of the body at t = 0 (deg), counter-clockwise positive (x to
                          the right, y up), turned about the apex / keel: heeled by heel > 0 a
                          wedge's right face is steeper (deadrise + heel) and its left face
                          flatter (deadrise - heel)
    horizontal_velocity   horizontal speed of the body (m/s, +x to the right): oblique entry; with
                          motion = "free", its speed at t = 0
    roll_rate             imposed roll rate (deg/s, counter-clockwise) about the centre of gravity
                          ``cog``; with motion = "free", the roll rate at t = 0 (needs inertia)
    velocity_table_t      times (s) of a table of the body's velocity instead of the constant
                          speeds, strictly increasing (linear in between, constant outside); a
                          sign change of the vertical speed pulls the body out again (water exit)
    velocity_table_v      vertical speeds (m/s, downward positive) of that table
    velocity_table_u      horizontal speeds (m/s, +x) of that table; empty: 0
    velocity_table_roll   roll rates (deg/s, counter-clockwise, about ``cog``) of that table;
                          empty: 0
    inertia               motion = "free": moment of inertia about the centre of gravity (kg m^2 per
                          metre of width); > 0: the body rolls freely about ``cog`` under the
                          fluid's moment; 0: its roll angle stays ``heel``
    free_horizontal       motion = "free": the body also moves sideways under the horizontal fluid
                          force (false: its horizontal speed stays horizontal_velocity)
    cog                   centre of gravity [x, y] (m) relative to the apex / keel in the unheeled
                          body; empty: the case's default (wedge: on its axis at 2/3 of its
                          height; section: the centroid of its area). Roll turns about it and the
                          roll moment Mz is reported about it
    """

    heel: float = 0.0
    horizontal_velocity: float = 0.0
    roll_rate: float = 0.0
    velocity_table_t: tuple[float, ...] = ()
    velocity_table_v: tuple[float, ...] = ()
    velocity_table_u: tuple[float, ...] = ()
    velocity_table_roll: tuple[float, ...] = ()
    inertia: float = 0.0
    free_horizontal: bool = False
    cog: tuple[float, ...] = ()

    # -- to be provided by the case ---------------------------------------------------------
    def outline(self) -> np.ndarray:
        """(k, 2) corner points of the body relative to its reference point, unheeled."""
        raise NotImplementedError

    def default_cog(self) -> tuple[float, float]:
        raise NotImplementedError

    # -- validation ---------------------------------------------------------------------------
    def validate_motion(self) -> None:
        if self.motion not in MOTIONS:
            raise ConfigError(f'motion = {toml_value(self.motion)}; choose "imposed" or "free"')
        for f in ("heel", "horizontal_velocity", "roll_rate"):
            _check_finite(f, getattr(self, f))
        _check_positive("inertia", self.inertia, allow_zero=True)
        if len(self.cog) not in (0, 2):
            raise ConfigError(f"cog = {list(self.cog)} must be empty or [x, y] (m)")
        self._validate_table()
        if self.free:
            _check_positive("velocity", self.velocity, allow_zero=True)
            if not self.mass > 0:
                raise ConfigError(f'motion = "free" needs mass > 0 (kg per metre of width); got mass = {toml_value(self.mass)}')
            if self.velocity == 0 and (self.gap == 0 or self.scheme.gravity == 0):
                raise ConfigError('motion = "free" with velocity = 0 never reaches the water '
                                  '(give velocity > 0, or gap > 0 with gravity)')
            if self.velocity_table_t:
                raise ConfigError('motion = "free" and a velocity table exclude each other')
            if self.roll_rate != 0 and self.inertia == 0:
                raise ConfigError(f'roll_rate = {self.roll_rate} deg/s with motion = "free" needs '
                                  "inertia > 0 (kg m^2/m): without it the body does not roll")
        else:
            if self.inertia > 0 or self.free_horizontal:
                name = "inertia" if self.inertia > 0 else "free_horizontal"
                raise ConfigError(f'{name} = {toml_value(getattr(self, name))} applies to motion = "free" only')
            _check_positive("velocity", self.velocity)
            if self.mass != 0:
                raise ConfigError(f"mass = {self.mass:g} kg/m is used only with motion = \"free\" (an imposed "
                                  f"motion ignores it): set motion = \"free\" or leave mass out")
        if self.velocity_table_t and (self.horizontal_velocity or self.roll_rate):
            name = "horizontal_velocity" if self.horizontal_velocity else "roll_rate"
            raise ConfigError(f"{name} = {getattr(self, name)} and velocity_table_t exclude each "
                              "other; give velocity_table_u / velocity_table_roll instead")
        if self.symmetric and self.asymmetric:
            raise ConfigError(f"symmetric = true (a half domain with a mirror plane) needs a flow "
                              f"symmetric about the centre line, but {self.asymmetric} makes it "
                              "asymmetric; set symmetric = false")
        self._validate_start()

    def _validate_table(self) -> None:
        t = self.velocity_table_t
        if len(t) != len(self.velocity_table_v):
            raise ConfigError("velocity_table_t and velocity_table_v must have the same length")
        for name in ("velocity_table_u", "velocity_table_roll"):
            col = getattr(self, name)
            if col and len(col) != len(t):
                raise ConfigError(f"{name} has {len(col)} values; velocity_table_t has {len(t)} "
                                  "(give one per time, or none)")
        if t and any(b <= a for a, b in zip(t, t[1:])):
            raise ConfigError("velocity_table_t must be strictly increasing")

    def _validate_start(self) -> None:
        """The body starts out of the water, and stays inside the tank until t_end."""
        low = self.lowest_point(0.0)
        if low < self.depth - 1e-12:
            what = f"gap = {self.gap} m" + (f" with heel = {self.heel} deg" if self.heel else "")
            raise ConfigError(f"{what} starts the body {self.depth - low:.4g} m inside the water "
                              f"(its lowest point below the still-water level {self.depth} m); "
                              "raise gap (or reduce heel)")
        moves = self.horizontal_velocity or any(self.velocity_table_u) or self.rolls
        if self.free or not moves:  # (the case checks that the body fits at t = 0)
            return
        margin = 4.0 * self.scheme.h_factor * self.dx
        for t in np.linspace(0.0, self.t_end, 41)[1:]:
            xs = self.outline_at(float(t))[:, 0]
            if xs.min() < margin or xs.max() > self.tank_width - margin:
                name = "velocity_table_u" if self.velocity_table_u else "horizontal_velocity"
                raise ConfigError(f"{name}: the body reaches the tank's side wall at t = {t:.4g} s "
                                  f"(within {margin:.3g} m of it, before t_end = {self.t_end} s); "
                                  "reduce it, t_end, or widen tank_width")

    @property
    def asymmetric(self) -> str:
        """The first field that makes the flow asymmetric ('' if none)."""
        for name in ("heel", "horizontal_velocity", "roll_rate", "velocity_table_u",
                     "velocity_table_roll", "inertia", "free_horizontal"):
            val = getattr(self, name)
            if (any(v != 0 for v in val) if isinstance(val, tuple) else bool(val)):
                return f"{name} = {list(val) if isinstance(val, tuple) else val}"
        return ""

    # -- motion -------------------------------------------------------------------------------
    @property
    def free(self) -> bool:
        return self.motion == "free"

    @property
    def cog_body(self) -> tuple[float, float]:
        """Centre of gravity relative to the reference point, unheeled (m)."""
        return (float(self.cog[0]), float(self.cog[1])) if self.cog else self.default_cog()

    @property
    def theta0(self) -> float:
        return math.radians(self.heel)

    @property
    def rolls(self) -> bool:
        """An imposed roll rate (constant or tabulated)."""
        return self.roll_rate != 0 or any(w != 0 for w in self.velocity_table_roll)

    def body_motion(self):
        """A new motion object of the body's reference point: imposed (a function of t) or free
        (a state advanced by the integrator; ``kinematics(sim)`` gives its current value). An
        imposed roll turns the body about its centre of gravity: the law is then G's, carried to
        the reference point (``Pivoted``)."""
        if self.free:
            return self.free_motion()
        x0, y0 = self.x_centre, self.depth + self.gap
        cx, cy = self.cog_body if self.rolls else (0.0, 0.0)
        if self.rolls:  # the law starts from G
            gx, gy = rotate(self.theta0, cx, cy)
            x0, y0 = x0 + gx, y0 + gy
        if self.velocity_table_t:
            law = TabulatedVelocity(x0, y0, tuple(self.velocity_table_t),
                                    tuple(-v for v in self.velocity_table_v),
                                    tuple(self.velocity_table_u),
                                    tuple(math.radians(w) for w in self.velocity_table_roll),
                                    theta0=self.theta0)
        else:
            law = ConstantVelocity(x0, y0, self.horizontal_velocity, -self.velocity,
                                   theta0=self.theta0, omega=math.radians(self.roll_rate))
        return Pivoted(law, (-cx, -cy)) if self.rolls else law

    def free_motion(self) -> FreeMotion:
        """The free body's motion object at t = 0 (a state the integrator advances); its state is
        that of G when it rolls, else of the reference point (the same motion, bit for bit as
        before rotation existed)."""
        cx, cy = self.cog_body if self.inertia > 0 else (0.0, 0.0)
        return FreeMotion(self.x_centre, self.depth + self.gap, mass=self.mass, v0=-self.velocity,
                          u0=self.horizontal_velocity, gravity=self.scheme.gravity,
                          free_x=self.free_horizontal, force_scale=2.0 if self.symmetric else 1.0,
                          inertia=self.inertia, theta0=self.theta0,
                          omega0=math.radians(self.roll_rate), ref_offset=(-cx, -cy))

    def pose(self, t: float) -> tuple[float, float, float]:
        """(x, y, theta) of the reference point at t: the imposed law, or for free motion its
        ballistic flight before contact (gravity only: valid up to the impact)."""
        if not self.free:
            m = self.body_motion()
            return (*m.position(t), m.angle(t))
        cx, cy = self.cog_body
        g0x, g0y = rotate(self.theta0, cx, cy)
        th = self.theta0 + (math.radians(self.roll_rate) * t if self.inertia > 0 else 0.0)
        gx = self.x_centre + g0x + self.horizontal_velocity * t
        gy = self.depth + self.gap + g0y - self.velocity * t - 0.5 * self.scheme.gravity * t * t
        ox, oy = rotate(th, -cx, -cy)
        return gx + ox, gy + oy, th

    def outline_at(self, t: float) -> np.ndarray:
        x, y, th = self.pose(t)
        c, s = math.cos(th), math.sin(th)
        pts = self.outline()
        return np.column_stack([x + c * pts[:, 0] - s * pts[:, 1], y + s * pts[:, 0] + c * pts[:, 1]])

    def lowest_point(self, t: float) -> float:
        return float(self.outline_at(t)[:, 1].min())

    def acoustic_echo_time(self) -> float:
        """t (s) from which the impact's pressure wave is back at the body from the tank's side
        walls or floor: impact_time + ECHO_FRONT x 2 L / c0, L the nearer of the water's depth
        and the side walls' distance from the body's start. Weakly compressible SPH carries the
        wave at c0, about 10 x the flow's speed (not water's 1480 m/s), so its echo is as strong
        as the tank is small: the loads after this time carry it (in the section case's default
        1 m x 0.5 m tank, bumps of +50-100% on a cylinder's Cs from s/D = 0.17). A tank whose
        half-width and depth exceed c0 (t - impact_time) / (2 ECHO_FRONT) keeps it out until t."""
        reach = min(self.depth, self.x_centre, self.tank_width - self.x_centre)
        return self.impact_time() + ECHO_FRONT * 2.0 * reach / self.speed_of_sound()

    def echo_free_reach(self) -> float:
        """The half-width and depth (m) of a tank that keeps the impact's echo from the body
        until t_end (``acoustic_echo_time``)."""
        return echo_free_reach(self.speed_of_sound(), self.t_end - self.impact_time())

    def impact_time(self) -> float:
        """t at which the body's lowest point reaches the still-water level (the air exerts no
        force before contact); computed once per case object (the measurements ask at every
        sample)."""
        return self._impact_time

    @functools.cached_property
    def _impact_time(self) -> float:
        if self.free and (self.roll_rate == 0 or self.inertia == 0):
            return self.free_impact_time()
        if not self.free and not self.velocity_table_t and self.roll_rate == 0:
            return self._gap_below() / self.velocity
        lo, hi = 0.0, max(self.t_end, 1e-6)
        scan = np.linspace(0.0, hi, 401)  # the first crossing (a table may take the body out again)
        below = [k for k, t in enumerate(scan) if self.lowest_point(float(t)) <= self.depth]
        if below:
            lo, hi = (float(scan[below[0] - 1]), float(scan[below[0]])) if below[0] else (0.0, 0.0)
        for _ in range(200 if not below else 0):
            if self.lowest_point(hi) <= self.depth:
                break
            lo, hi = hi, 2.0 * hi
        for _ in range(100):
            mid = 0.5 * (lo + hi)
            if self.lowest_point(mid) > self.depth:
                lo = mid
            else:
                hi = mid
        return 0.5 * (lo + hi)

    def _gap_below(self) -> float:
        """Height of the body's lowest point above the still water at t = 0 (gap unheeled)."""
        return self.gap if self.heel == 0 else self.lowest_point(0.0) - self.depth

    def free_impact_time(self) -> float:
        """gap = V0 t + g t^2 / 2 (gap: the lowest point's height above the water)."""
        g, v0 = self.scheme.gravity, self.velocity
        gap = self._gap_below()
        if g == 0:
            return gap / v0
        return (-v0 + math.sqrt(v0 * v0 + 2.0 * g * gap)) / g

    def free_impact_speed(self) -> float:
        """sqrt(V0^2 + 2 g gap)."""
        return math.sqrt(self.velocity ** 2 + 2.0 * self.scheme.gravity * self._gap_below())

    def speed(self, t: float) -> float:
        """Vertical entry speed (downward positive) of the imposed motion at t; the initial speed
        of a free one (its speed at t: ``kinematics(sim)``)."""
        if self.free:
            return self.velocity
        return -self.body_motion().velocity(t)[1]

    def impact_speed(self) -> float:
        """Vertical speed when the body reaches the still water (free fall: sqrt(V0^2 + 2 g gap))."""
        if self.free:
            return self.free_impact_speed()
        return self.speed(self.impact_time())

    def tau(self, t: float) -> float:
        return t - self.impact_time()

    def kinematics(self, sim) -> tuple[float, float, float, float]:
        """(x, y, u, v) of the body's reference point now, from the simulation's body."""
        m = sim.bodies.bodies[0].motion
        x, y = m.position(sim.t)
        u, v = m.velocity(sim.t)
        return x, y, u, v

    def angle_now(self, sim) -> float:
        """The body's roll angle theta now (rad)."""
        return sim.bodies.bodies[0].motion.angle(sim.t)

    def cog_now(self, sim) -> tuple[float, float]:
        """The centre of gravity now (m): the point the roll moment is taken about."""
        x, y, _, _ = self.kinematics(sim)
        ox, oy = rotate(self.angle_now(sim), *self.cog_body)
        return x + ox, y + oy

    def half_domain(self, walls: Lattice, body: Lattice):
        """(walls, body, mirror) of a half-domain run: the parts at x > centre line (the body's
        lattice is relative to its reference point, so x > 0) and the mirror plane."""
        from ..symmetry import MirrorPlane

        xm = self.x_centre
        walls = walls.subset(walls.x > xm)
        body = body.subset(body.x > 0)
        return walls, body, MirrorPlane(xm, self.scheme.h_factor * self.dx * 2.0 + self.dx)

    def placed(self, lattice: Lattice) -> Lattice:
        """The body lattice (relative to the reference point, unheeled) where it is at t = 0."""
        x0, y0, th = self.pose(0.0)
        c, s = math.cos(th), math.sin(th)
        turn = (lambda ax, ay: (None, None) if ax is None else (c * ax - s * ay, s * ax + c * ay))  # noqa: E731
        return Lattice(x0 + c * lattice.x - s * lattice.y, y0 + s * lattice.x + c * lattice.y,
                       lattice.area, *turn(lattice.nx, lattice.ny))


class BodyMotionRecord:
    """motion.csv: the body's reference-point height, penetration, speed and acceleration
    (downward positive) and the fluid force (the whole body's, as in force.csv); in a full
    (not half-domain) run also the reference point's x and horizontal speed, the roll angle and
    rate, and the horizontal force and roll moment about the centre of gravity."""

    columns = ["y_apex", "penetration", "V", "a", "Fz"]
    columns_3dof = ["x_apex", "U", "roll_deg", "roll_rate_deg_s", "Fx", "Mz"]

    def __init__(self, case):
        self.case = case
        self.columns = list(self.columns) + ([] if case.symmetric else list(self.columns_3dof))

    def sample(self, sim):
        c = self.case
        x, y, u, v = c.kinematics(sim)
        m = sim.bodies.bodies[0].motion
        free = getattr(m, "free", False)
        if free:
            a, fx, fz = -m.ay, m.fx, m.fy
        else:
            a = -m.acceleration(sim.t)[1]
            fx, fz = body_force_now(sim)
            fz *= 2.0 if c.symmetric else 1.0
        row = [y, c.depth - y, -v, a, fz]
        if not c.symmetric:  # the moment only where the row has it (a half-domain run has none)
            mz = m.mz if free and m.rolls else body_moment_now(sim, *c.cog_now(sim))
            row += [x, u, math.degrees(c.angle_now(sim)),
                    math.degrees(m.angular_velocity(sim.t)), fx, mz]
        return row


def probe_columns(case) -> list[str]:
    """p_s<s> of the probes on the right (starboard) side, and in a full run p_left_s<s> on the
    left (port) side."""
    cols = [f"p_s{s:g}" for s in case.probes_s]
    return cols + ([] if case.symmetric else [f"p_left_s{s:g}" for s in case.probes_s])
