"""Rigid bodies made of dynamic boundary particles, moved by an imposed law or free, with three
degrees of freedom in the plane: the position (X, Y) of the body's reference point and its roll
angle theta (counter-clockwise positive, x to the right and y up).

A body's particles keep their position relative to the reference point in the body's frame
(``x_ref, y_ref`` in the particle arrays: their offsets at theta = 0); at every integrator stage
they are placed rigidly and given the rigid velocity::

    r_i = R + Q(theta) r_ref_i,   u_i = U - omega (y_i - Y),   v_i = V + omega (x_i - X)

(Q the rotation by theta). At theta = 0 and omega = 0 this is the pure translation of before,
bit for bit.

Free motion (``FreeMotion``): the centre of gravity G moves under gravity and the force of the
fluid, and the body rolls about G under the fluid's moment about G (with a moment of inertia),
integrated by the same predictor-corrector as the fluid (seed Eq. 10-13) so that body and fluid
advance together; for each of x, y, theta::

    predictor  U^1/2 = U^0 + dt/2 A^0,   X^1/2 = X^0 + dt/2 U^1/2
    (fluid evaluation with the body at X^1/2, U^1/2 -> F^1/2, M^1/2: the fluid's force and moment)
    corrector  A^1/2 = F^1/2 / M + g (alpha = M_G / I),   U^1 = U^0 + dt A^1/2,
               X^1 = X^0 + dt (U^0 + dt/2 A^1/2)

F is the reaction of the pair forces that the body's particles exert on the fluid
(``Simulation.body_force``) and M_G the moment of those reactions at the body particles about G
(``Simulation.body_moment``: exact for the non-central viscous and SPS pair forces too);
because the fluid's velocity update uses the same pair forces at the same stage, the momentum of
fluid plus body changes only by gravity and the walls, and with central pair forces their
angular momentum by the external torques only: exchanges that are exact to round-off
(tests/unit/test_free_body.py, tests/unit/test_free_rotation.py).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numba import njit

from .state import BODY


def rotate(theta: float, dx: float, dy: float) -> tuple[float, float]:
    """(dx, dy) turned counter-clockwise by theta (rad)."""
    c, s = math.cos(theta), math.sin(theta)
    return c * dx - s * dy, s * dx + c * dy


class ImposedMotion:
    """Base class: position X(t), Y(t) of the reference point, its velocity and acceleration,
    and the roll angle theta(t) about it (0 unless a subclass gives one)."""

    def position(self, t: float) -> tuple[float, float]:
        raise NotImplementedError

    def velocity(self, t: float) -> tuple[float, float]:
        raise NotImplementedError

    def acceleration(self, t: float) -> tuple[float, float]:
        """dU/dt, dV/dt (central difference of ``velocity``; subclasses give it exactly)."""
        e = 1e-6
        (u1, v1), (u0, v0) = self.velocity(t + e), self.velocity(max(t - e, 0.0))
        span = t + e - max(t - e, 0.0)
        return (u1 - u0) / span, (v1 - v0) / span

    def angle(self, t: float) -> float:
        return 0.0

    def angular_velocity(self, t: float) -> float:
        return 0.0

    def angular_acceleration(self, t: float) -> float:
        return 0.0


@dataclass(frozen=True)
class ConstantVelocity(ImposedMotion):
    """X = x0 + U t, Y = y0 + V t, theta = theta0 + omega t (rad, rad/s, about the reference
    point)."""

    x0: float
    y0: float
    u: float = 0.0
    v: float = 0.0
    theta0: float = 0.0
    omega: float = 0.0

    def position(self, t):
        return self.x0 + self.u * t, self.y0 + self.v * t

    def velocity(self, t):
        return self.u, self.v

    def acceleration(self, t):
        return 0.0, 0.0

    def angle(self, t):
        return self.theta0 + self.omega * t

    def angular_velocity(self, t):
        return self.omega


def _table_integral(ts: np.ndarray, vs: np.ndarray, t: float) -> float:
    """int_0^t of the table (ts, vs), linear in between and constant outside (trapezoids over
    the knots inside (0, t), exact for the piecewise-linear function)."""
    if t > 0:
        knots = np.concatenate(([0.0], ts[(ts > 0.0) & (ts < t)], [t]))
    else:
        knots = np.array([0.0, t])
    vk = np.interp(knots, ts, vs)
    return float(np.sum(0.5 * (vk[1:] + vk[:-1]) * np.diff(knots)))


def _table_slope(ts, vs, t: float) -> float:
    """The slope of the table's segment holding t (the later one at a knot); 0 outside."""
    if len(ts) < 2 or t < ts[0] or t >= ts[-1]:
        return 0.0
    k = int(np.searchsorted(ts, t, side="right")) - 1
    return (vs[k + 1] - vs[k]) / (ts[k + 1] - ts[k])


@dataclass(frozen=True)
class TabulatedVelocity(ImposedMotion):
    """Velocities given as a table at times t_k: vertical V_k, horizontal U_k and roll rate
    omega_k (rad/s; an empty ``u`` or ``omega`` is zero), linear in between and constant
    outside; the position and angle are their exact integrals, Y = y0 + int_0^t V dt,
    theta = theta0 + int_0^t omega dt. A table whose V changes sign pulls the body out of the
    water again (water exit)."""

    x0: float
    y0: float
    t: tuple[float, ...]
    v: tuple[float, ...]
    u: tuple[float, ...] = ()
    omega: tuple[float, ...] = ()
    theta0: float = 0.0

    def __post_init__(self):
        t = np.asarray(self.t, float)
        if t.ndim != 1 or t.size < 1 or np.any(np.diff(t) <= 0):
            raise ValueError("velocity table: times must be a strictly increasing list")
        for name in ("v", "u", "omega"):
            col = getattr(self, name)
            if (name == "v" or len(col)) and len(col) != t.size:
                raise ValueError(f"velocity table: t and {name} must have the same length")

    def _col(self, name):
        col = getattr(self, name)
        return np.asarray(col if len(col) else np.zeros(len(self.t)), float)

    def velocity(self, t):
        return float(np.interp(t, self.t, self._col("u"))), float(np.interp(t, self.t, self.v))

    def acceleration(self, t):
        return _table_slope(self.t, self._col("u"), t), _table_slope(self.t, self._col("v"), t)

    def position(self, t):
        ts = np.asarray(self.t, float)
        return (self.x0 + _table_integral(ts, self._col("u"), t),
                self.y0 + _table_integral(ts, self._col("v"), t))

    def angle(self, t):
        return self.theta0 + _table_integral(np.asarray(self.t, float), self._col("omega"), t)

    def angular_velocity(self, t):
        return float(np.interp(t, self.t, self._col("omega")))

    def angular_acceleration(self, t):
        return _table_slope(self.t, self._col("omega"), t)


#: the vertical table of before (its fields x0, y0, t, v come first)
TabulatedVerticalVelocity = TabulatedVelocity


class FreeMotion:
    """A body of mass ``mass`` (kg per metre of width) under gravity and the fluid force and
    moment: vertical only (``free_x`` False: X stays) or both directions, and rolling about its
    centre of gravity G when ``inertia`` > 0 (the moment of inertia about G, kg m^2 per metre of
    width; 0: the angle stays theta0).

    x0, y0          initial position of the reference point (m)
    u0, v0          initial velocity of G (m/s, up positive)
    theta0, omega0  initial roll angle (rad, counter-clockwise) and roll rate (rad/s)
    ref_offset      the reference point relative to G in the body's frame (m; at theta = 0):
                    G = reference point - Q(theta) ref_offset
    force_scale     multiplies the fluid force: 2 in a half-domain run with a mirror plane,
                    where the simulated half of the body carries half the force
    """

    free = True

    def __init__(self, x0: float, y0: float, *, mass: float, u0: float = 0.0, v0: float = 0.0,
                 gravity: float = 9.81, free_x: bool = False, force_scale: float = 1.0,
                 inertia: float = 0.0, theta0: float = 0.0, omega0: float = 0.0,
                 ref_offset: tuple[float, float] = (0.0, 0.0)):
        if not mass > 0:
            raise ValueError(f"free motion: mass = {mass} kg/m must be > 0")
        if not inertia >= 0:
            raise ValueError(f"free motion: inertia = {inertia} kg m^2/m must be >= 0")
        self.mass = float(mass)
        self.inertia = float(inertia)
        self.gravity = float(gravity)
        self.free_x = bool(free_x)
        self.force_scale = float(force_scale)
        self.offset = (float(ref_offset[0]), float(ref_offset[1]))
        ox, oy = rotate(theta0, *self.offset)
        self.x, self.y = float(x0) - ox, float(y0) - oy  # G
        self.u, self.v = float(u0), float(v0)
        self.theta = float(theta0)
        self.omega = float(omega0) if self.rolls else 0.0
        self.ax, self.ay, self.alpha = 0.0, -self.gravity, 0.0
        self.fx = self.fy = self.mz = 0.0  # fluid force and moment about G of the last evaluation
        self._saved = None

    @property
    def rolls(self) -> bool:
        return self.inertia > 0

    @property
    def centre(self) -> tuple[float, float]:
        """The centre of gravity G now (m)."""
        return self.x, self.y

    def accelerate(self, fx: float, fy: float, mz: float = 0.0) -> None:
        """Set the accelerations from the fluid force and its moment about G (of the simulated
        part of the body)."""
        s = self.force_scale
        self.fx, self.fy, self.mz = s * fx, s * fy, s * mz
        self.ax = self.fx / self.mass if self.free_x else 0.0
        self.ay = self.fy / self.mass - self.gravity
        self.alpha = self.mz / self.inertia if self.rolls else 0.0

    def predict(self, dt: float, scheme: str = "predictor-corrector") -> None:
        self._saved = (self.x, self.y, self.theta, self.u, self.v, self.omega)
        x0, y0, th0, u0, v0, w0 = self._saved
        if scheme == "symplectic":  # drift with U^n (then U^1/2 for the evaluation)
            self.x = x0 + 0.5 * dt * u0
            self.y = y0 + 0.5 * dt * v0
            self.theta = th0 + 0.5 * dt * w0
        self.u = u0 + 0.5 * dt * self.ax
        self.v = v0 + 0.5 * dt * self.ay
        self.omega = w0 + 0.5 * dt * self.alpha
        if scheme != "symplectic":
            self.x = x0 + 0.5 * dt * self.u
            self.y = y0 + 0.5 * dt * self.v
            self.theta = th0 + 0.5 * dt * self.omega

    def correct(self, dt: float, scheme: str = "predictor-corrector") -> None:
        x0, y0, th0, u0, v0, w0 = self._saved
        if scheme == "symplectic":  # kick with A^1/2, drift with U^n+1
            self.u = u0 + dt * self.ax
            self.v = v0 + dt * self.ay
            self.omega = w0 + dt * self.alpha
            self.x = self.x + 0.5 * dt * self.u
            self.y = self.y + 0.5 * dt * self.v
            self.theta = self.theta + 0.5 * dt * self.omega
            return
        us = u0 + 0.5 * dt * self.ax
        vs = v0 + 0.5 * dt * self.ay
        ws = w0 + 0.5 * dt * self.alpha
        self.x, self.y = 2.0 * (x0 + 0.5 * dt * us) - x0, 2.0 * (y0 + 0.5 * dt * vs) - y0
        self.theta = 2.0 * (th0 + 0.5 * dt * ws) - th0
        self.u, self.v, self.omega = 2.0 * us - u0, 2.0 * vs - v0, 2.0 * ws - w0

    _STATE = ("x", "y", "u", "v", "ax", "ay", "fx", "fy")
    _ROLL_STATE = ("theta", "omega", "alpha", "mz")  # absent from checkpoints before rotation

    def state(self) -> dict:
        return {k: getattr(self, k) for k in self._STATE + self._ROLL_STATE}

    def set_state(self, d: dict) -> None:
        for k in self._STATE:
            setattr(self, k, float(d[k]))
        for k in self._ROLL_STATE:
            if k in d:
                setattr(self, k, float(d[k]))

    def _arm(self) -> tuple[float, float]:
        """The reference point relative to G, in the fixed frame."""
        return rotate(self.theta, *self.offset)

    def position(self, t=None):
        ox, oy = self._arm()
        return self.x + ox, self.y + oy

    def velocity(self, t=None):
        ox, oy = self._arm()
        return self.u - self.omega * oy, self.v + self.omega * ox

    def acceleration(self, t=None):
        """The reference point's acceleration from the last fluid force and moment (A^0 at a
        predictor, A^1/2 after)."""
        ox, oy = self._arm()
        w2 = self.omega * self.omega
        return self.ax - self.alpha * oy - w2 * ox, self.ay + self.alpha * ox - w2 * oy

    def angle(self, t=None):
        return self.theta

    def angular_velocity(self, t=None):
        return self.omega

    def angular_acceleration(self, t=None):
        return self.alpha


@dataclass
class RigidBody:
    """A rigid body: its name, index (matching ``Particles.body``) and motion (imposed, or
    ``FreeMotion``)."""

    name: str
    index: int
    motion: object


@njit(cache=True)
def place_body_particles(x, y, u, v, kind, body, x_ref, y_ref, pose):
    """Rigid placement of every BODY particle of body b (module docstring); pose[b] = (X, Y,
    cos theta, sin theta, U, V, omega). In one thread: a scan with a few hundred body
    particles to move, run twice a step, cost 0.27 ms a call as a parallel region on a 22,000
    particle wedge (cProfile, issue 23), where a thread descheduled by other work holds it up."""
    for i in range(x.shape[0]):
        if kind[i] == BODY:
            b = body[i]
            c = pose[b, 2]
            s = pose[b, 3]
            w = pose[b, 6]
            xr = c * x_ref[i] - s * y_ref[i]
            yr = s * x_ref[i] + c * y_ref[i]
            x[i] = pose[b, 0] + xr
            y[i] = pose[b, 1] + yr
            u[i] = pose[b, 4] - w * yr
            v[i] = pose[b, 5] + w * xr


@njit(cache=True)
def rotate_body_normals(kind, body, nx_ref, ny_ref, pose, wnx, wny):
    """World wall normals (wnx, wny) of every boundary particle: a BODY particle's nx_ref,
    ny_ref turned by its body's angle (pose[b, 2:4] = cos, sin theta), a WALL particle's as
    they are. One thread, like ``place_body_particles``."""
    for i in range(kind.shape[0]):
        if kind[i] == BODY:
            b = body[i]
            c = pose[b, 2]
            s = pose[b, 3]
            wnx[i] = c * nx_ref[i] - s * ny_ref[i]
            wny[i] = s * nx_ref[i] + c * ny_ref[i]
        else:
            wnx[i] = nx_ref[i]
            wny[i] = ny_ref[i]


#: columns of ``BodySet.kinematics`` (read by the adami wall pass, ``backends.cpu_cells``)
KINEMATICS = ("ax", "ay", "alpha", "omega", "x", "y")


@dataclass
class BodySet:
    """All rigid bodies of a run, with scratch arrays for their poses and accelerations."""

    bodies: list[RigidBody] = field(default_factory=list)

    def __post_init__(self):
        n = max(len(self.bodies), 1)
        self._pose = np.zeros((n, 7))
        self._pose[:, 2] = 1.0
        #: per body at the last placement: the reference point's acceleration, the angular
        #: acceleration and velocity, the reference point (``KINEMATICS``; the adami wall reads it)
        self.kinematics = np.zeros((n, len(KINEMATICS)))

    @property
    def ax(self) -> np.ndarray:
        return self.kinematics[:, 0]

    @property
    def ay(self) -> np.ndarray:
        return self.kinematics[:, 1]

    @property
    def free(self) -> list:
        return [b for b in self.bodies if getattr(b.motion, "free", False)]

    def check(self) -> None:
        if len(self.free) > 1:
            raise ValueError("free motion is supported for one body per run (the fluid force is "
                             "summed over all body particles)")

    def start(self, sim) -> None:
        """Place the bodies at t = 0 (free ones at their initial state)."""
        self.check()
        self.place(sim.particles, sim.t)

    def after_evaluation(self, sim) -> None:
        """Give free bodies the fluid force (and moment about G) of the evaluation just done."""
        for b in self.free:
            m = b.motion
            mz = sim.body_moment(*m.centre) if m.rolls else 0.0
            m.accelerate(*sim.body_force(), mz)

    def predict(self, sim, dt: float, scheme: str = "predictor-corrector") -> None:
        for b in self.free:
            b.motion.predict(dt, scheme)
        self.place(sim.particles, sim.t + 0.5 * dt)

    def correct(self, sim, dt: float, scheme: str = "predictor-corrector") -> None:
        for b in self.free:
            b.motion.correct(dt, scheme)
        self.place(sim.particles, sim.t + dt)

    def checkpoint_state(self) -> list:
        return [b.motion.state() if getattr(b.motion, "free", False) else None for b in self.bodies]

    def restore_state(self, states: list, particles, t: float) -> None:
        for b, st in zip(self.bodies, states or []):
            if st is not None:
                b.motion.set_state(st)
        self.place(particles, t)

    def wall_normals(self, particles, scratch: dict) -> tuple[np.ndarray, np.ndarray]:
        """(wnx, wny): the wall normals of the particles in the world frame now (the bodies'
        turned by their angles at the last ``place``); the particles' own nx_ref, ny_ref while
        no body is turned. ``scratch`` (the caller's dict) keeps the arrays between calls."""
        if not self.bodies or not np.any(self._pose[:, 3]):
            return particles.nx_ref, particles.ny_ref
        n = particles.n
        wn = scratch.get("wall_normals")
        if wn is None or wn[0].shape[0] != n:
            wn = (np.empty(n), np.empty(n))
            scratch["wall_normals"] = wn
        rotate_body_normals(particles.kind, particles.body, particles.nx_ref, particles.ny_ref,
                            self._pose, *wn)
        return wn

    def place(self, particles, t: float) -> None:
        if not self.bodies:
            return
        for b in self.bodies:
            m, k = b.motion, b.index
            x, y = m.position(t)
            u, v = m.velocity(t)
            th = m.angle(t)
            w = m.angular_velocity(t)
            c, s = (1.0, 0.0) if th == 0.0 else (math.cos(th), math.sin(th))
            self._pose[k] = (x, y, c, s, u, v, w)
            ax, ay = m.acceleration(t)
            self.kinematics[k] = (ax, ay, m.angular_acceleration(t), w, x, y)
        place_body_particles(particles.x, particles.y, particles.u, particles.v, particles.kind,
                             particles.body, particles.x_ref, particles.y_ref, self._pose)
