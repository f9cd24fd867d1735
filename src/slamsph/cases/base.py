"""What every case shares: the declarative case object and what it builds."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import ClassVar

import numpy as np

from ..bodies import BodySet
from ..config import ConfigError, OutputConfig, SchemeConfig, _check_positive, toml_value
from ..physics.eos import hydrostatic_density, tait_b
from ..state import Particles, concatenate, make_particles


@dataclass
class Setup:
    """Particles and surroundings a case builds."""

    particles: Particles
    domain: tuple[float, float, float, float]
    bodies: BodySet = field(default_factory=BodySet)
    mirror: object = None  # a slamsph.symmetry.MirrorPlane for half-domain runs


@dataclass(frozen=True)
class Case:
    """Base of all cases: resolution, duration, scheme and output options.

    dx      particle spacing (m), > 0
    t_end   simulated time (s), > 0
    scheme  the numerical scheme (table [scheme])
    output  what the run writes and how often (table [output])
    max_out_fraction  fluid particles that leave the domain (spray over an open tank's walls) are
            retired (``slamsph.state.OUT``) and counted in the summary; the run stops as
            unstable when more than this fraction of the fluid is out, in [0, 1); 0 = stop at
            the first, as a particle leaving a closed tank is a leak
    """

    name: ClassVar[str] = "case"
    #: fields whose default has changed, with the value a configuration that slamsph wrote
    #: before the field existed stands for (the behaviour of the code that wrote it;
    #: ``casefile.loads_saved_case``)
    FORMER_DEFAULTS: ClassVar[dict] = {}

    dx: float = 0.01
    t_end: float = 1.0
    scheme: SchemeConfig = field(default_factory=SchemeConfig)
    output: OutputConfig = field(default_factory=OutputConfig)
    max_out_fraction: float = 0.001

    # -- to be provided by each case ----------------------------------------------------
    def expected_speed(self) -> float:
        """Largest flow speed expected (m/s), for the speed of sound."""
        raise NotImplementedError

    def reference_depth(self) -> float:
        """Characteristic water depth H (m), for the sqrt(g H) floor of the expected speed."""
        raise NotImplementedError

    def build(self, c0: float) -> Setup:
        raise NotImplementedError

    def measurements(self) -> dict[str, list]:
        """CSV file name -> list of measurements (``slamsph.probes``) sampled into it."""
        return {}

    def geometry(self) -> dict:
        return {}

    def time_columns(self) -> list[str]:
        return ["t"]

    def time_values(self, t: float) -> list[float]:
        return [t]

    def plots(self, run_dir) -> list:
        return []

    # -- shared -------------------------------------------------------------------------
    def validate(self) -> "Case":
        _check_positive("dx", self.dx)
        _check_positive("t_end", self.t_end)
        if not isinstance(self.scheme, SchemeConfig):
            raise ConfigError("scheme must be a SchemeConfig")
        self.scheme.validate()
        if not isinstance(self.output, OutputConfig):
            raise ConfigError("output must be an OutputConfig")
        self.output.validate()
        f = self.max_out_fraction
        if isinstance(f, bool) or not isinstance(f, (int, float)) or not (0.0 <= f < 1.0):
            raise ConfigError(f"max_out_fraction = {toml_value(f)} must be a number in [0, 1) (the fraction of "
                              f"the fluid particles allowed to leave the domain)")
        try:
            c0 = self.speed_of_sound()
        except (ValueError, ArithmeticError):
            c0 = 1.0  # invalid geometry: the case's own checks (after this) name the field
        if not (math.isfinite(c0) and c0 > 0):
            raise ConfigError(f"the speed of sound c0 = {c0!r} m/s (scheme.mach_factor x max(expected "
                              f"speed, sqrt(g H))) must be finite and > 0; set scheme.c0 > 0")
        return self

    def speed_of_sound(self) -> float:
        """c0: scheme.c0 if set, else mach_factor x max(expected speed, sqrt(g H))."""
        if self.scheme.c0 is not None:
            return float(self.scheme.c0)
        v = max(self.expected_speed(), math.sqrt(self.scheme.gravity * self.reference_depth()))
        return self.scheme.mach_factor * v

    # -- helpers for building -----------------------------------------------------------
    def hydrostatic(self, y: np.ndarray, surface: float, c0: float) -> np.ndarray:
        s = self.scheme
        return hydrostatic_density(surface - y, rho0=s.rho0, g=s.gravity,
                                   b=tait_b(c0, s.rho0, s.gamma), gamma=s.gamma)

    def particles_from(self, lattice, kind: int, *, surface: float, c0: float, **kw) -> Particles:
        """Particles on a lattice with hydrostatic density below ``surface`` (rho0 above it for
        boundaries) and mass = density x lattice area, so that a kernel sum of mass returns the
        hydrostatic density (needed for the density filters); the lattice's wall normals as the
        particles' nx_ref, ny_ref unless ``kw`` gives them (a body's, in its own frame)."""
        rho = self.hydrostatic(lattice.y, surface, c0)
        if lattice.nx is not None and "nx_ref" not in kw:
            kw = dict(kw, nx_ref=lattice.nx, ny_ref=lattice.ny)
        return make_particles(lattice.x, lattice.y, rho=rho, m=rho * lattice.area,
                              kind=np.full(lattice.n, kind), **kw)


def join_particles(*parts: Particles) -> Particles:
    return concatenate([p for p in parts if p.n > 0])
