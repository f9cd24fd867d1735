"""Configuration: frozen dataclasses for the numerical scheme and the run, with validate().

``SchemeConfig`` is hashable: the compiled loops are cached on it (``slamsph.scheme``).
Case geometry lives in each case's own dataclass (``slamsph.cases``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

KERNELS = ("cubic", "wendland")
VISCOSITIES = ("laminar", "artificial", "none")
FILTERS = ("mls", "shepard", "none")
DIFFUSIONS = ("none", "molteni", "fourtakas", "riemann", "antuono")
PRESSURES = ("standard", "riemann", "tic")
INTEGRATOR_NAMES = ("predictor-corrector", "symplectic")
SHIFTINGS = ("none", "fickian", "delta-plus")
SHIFT_SURFACES = ("none", "tangential")
WALLS = ("dynamic", "adami")
RIEMANN_WALLS = ("pair", "normal")
WALL_VELOCITIES = ("wall", "free-slip", "no-slip")
SPS_GRADIENTS = ("current", "lagged")
BACKENDS = ("cpu", "cuda")
SCHEME_NAMES = ("default", "seed", "fourtakas")


class ConfigError(ValueError):
    """An invalid configuration value; the message names the field, the value and what is allowed."""


def toml_value(v) -> str:
    """``v`` as a TOML value, for messages about fields (``true``, ``"cubic"``, ``[1.0, 2.0]``);
    a value TOML cannot hold is shown as Python shows it; numpy scalars as their Python value."""
    if type(v).__module__ == "numpy" and hasattr(v, "item"):
        v = v.item()
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(float(v))
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return repr(v)


def _check_choice(name, value, allowed):
    if value not in allowed:
        raise ConfigError(f"{name} = {toml_value(value)} is not allowed; choose one of {toml_value(list(allowed))}")


def _check_positive(name, value, *, allow_zero=False):
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    if not ok or value < 0 or (value == 0 and not allow_zero):
        rng = "[0, inf)" if allow_zero else "(0, inf)"
        raise ConfigError(f"{name} = {toml_value(value)} must be a finite number in {rng}")


def _check_range(name, value, lo, hi, *, lo_open=True, hi_open=True):
    ok = isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)
    if ok:
        ok = (value > lo if lo_open else value >= lo) and (value < hi if hi_open else value <= hi)
    if not ok:
        lb = "(" if lo_open else "["
        rb = ")" if hi_open else "]"
        raise ConfigError(f"{name} = {toml_value(value)} must be in {lb}{lo}, {hi}{rb}")


@dataclass(frozen=True)
class SchemeConfig:
    """Options of the WCSPH scheme. Defaults are the seed study's scheme (Farsi et al.) except its
    density treatment: Fourtakas et al. (2019) density diffusion instead of the MLS filter, which
    the validation measured better on every cp and probe metric of both wedges at the seed's
    resolution (``slamsph validate``, issue 9). ``SchemeConfig.seed()`` is the seed's scheme
    exactly (MLS filter every 30 steps, no diffusion).

    kernel          'cubic' (seed Eq. 4) or 'wendland' (C2)
    h_factor        h = h_factor * dx, in [0.5, 3]. 1.3 is the 2D value used by SPHysics/DualSPHysics
                    (Crespo et al. 2015): about 21 neighbours with the cubic spline (support 2h),
                    enough for a consistent gradient without pairing instability.
    rho0            reference density (kg/m^3), > 0
    gamma           Tait exponent, in [1, 10]
    c0              speed of sound (m/s), > 0; unset: mach_factor x the case's largest expected speed
    mach_factor     c0 / largest expected speed when c0 is unset (> 0; 10 keeps density errors ~1%)
    viscosity       'laminar' (Lo & Shao 2002, nu0 in m^2/s), 'artificial' (Monaghan, alpha), 'none'
    nu0             kinematic viscosity of the laminar term (m^2/s), >= 0
    alpha           artificial viscosity coefficient (dimensionless), >= 0
    sps             Smagorinsky SPS turbulence on/off (Cs, CI; dl = dx)
    cs, ci          Smagorinsky constant Cs and the isotropic constant CI (dimensionless), >= 0
    xsph_eps        XSPH epsilon (seed Eq. 14), in [0, 1]; 0 switches it off
    sps_gradient    'lagged' (default): the velocity gradient is summed in the force pass and
                    its SPS stress used by the next force evaluation: one neighbour pass per
                    evaluation, the stress one evaluation (one step) old. DualSPHysics does the
                    same (its interaction writes the strain rate, ComputeSpsTau turns it into
                    tau/rho^2 after the interaction, and the next interaction reads that;
                    JSphCpu.cpp / JSphGpu.cpp, v5). 'current': the stress from the velocity
                    gradient of the same state, in a second neighbour pass before the forces
                    (about 1.3x slower). The seed study does not say which it used. The two
                    differ by ~1e-6 of the flow speed over 100 dam-break steps; in the
                    validation runs (wedges of 30 and 45 deg at dx = 1.6 and 3.2 mm, Martin &
                    Moyce at a/40 and a/80) the time-averaged errors moved by at most 0.44
                    percentage points, single-time and noise figures by up to 1.0
                    (benchmarks/results/sps_lagged_vs_current_validation.json)
    density_filter  'mls' (Colagrossi & Landrini 2003), 'shepard' or 'none', every filter_every steps
    filter_every    steps between density filter passes (integer >= 1)
    diffusion       'none', 'molteni' (delta-SPH, Molteni & Colagrossi 2009, coefficient delta),
                    'fourtakas' (the same without its hydrostatic part, Fourtakas et al. 2019),
                    'antuono' (with the renormalised density gradient, Antuono et al. 2010: the
                    delta-SPH of Marrone et al. 2011 and of delta-plus-SPH, Sun et al. 2017) or
                    'riemann' (the continuity equation's dissipation of the Riemann solver of
                    Zhang, Hu & Adams 2017: no coefficient; ``slamsph.physics.riemann``)
    delta           delta-SPH coefficient (dimensionless), >= 0
    pressure        the momentum equation's pressure term: 'standard' (Monaghan 1992, p_i/rho_i^2
                    + p_j/rho_j^2), 'riemann' (the interface pressure of the low-dissipation
                    Riemann solver of Zhang, Hu & Adams 2017, with its limiter) or 'tic' (the
                    standard term with the tensile-instability control of Sun et al. 2018:
                    p_j - p_i instead of p_j + p_i where p_i < 0; ``slamsph.physics.momentum``)
    riemann_eta     coefficient eta of that limiter (dimensionless), >= 0 (Zhang et al.: 3; 0:
                    no dissipation in the momentum equation)
    riemann_wall    with pressure = 'riemann', the dissipation between fluid and boundary
                    particles: 'normal' (Zhang et al. 2017's wall form: the Riemann problem
                    along the wall normal, with the wall state mirrored; no drag on flow along
                    the wall) or 'pair' (the default: a boundary neighbour treated as fluid,
                    along the pair line). 'normal' removes the body force's excess at 45 deg
                    but not the profiles' errors, and the MARIN dam break at dx = 10 mm loses
                    particles with it (issue 19's note); ``slamsph.physics.riemann``
    cfl             Courant number of the variable time step (Monaghan & Kos 1999), in (0, 1]
    resort_every    steps between reorderings of the particle arrays by cell (integer >= 1), on
                    the CUDA backend; on the CPU they are reordered at every build of the
                    neighbour list instead (about every 8-12 steps in a dam break)
    neighbour_skin  skin of the stored neighbour (Verlet) list as a fraction of h, in [0, 2]:
                    the CPU passes reuse a list of the pairs within the support + skin until a
                    particle has moved by half the skin (0: rebuilt at every evaluation). It
                    changes no answer beyond round-off, only the speed (``slamsph.neighbors``)
    gravity         magnitude of g (m/s^2), acting in -y, >= 0
    shifting        'none', 'fickian' (particle shifting, Lind et al. 2012, coefficient of
                    Skillen et al. 2013: delta r = -shift_coef h |u| dt grad C; not at the free
                    surface) or 'delta-plus' (Sun et al. 2017: delta r = -CFL Ma (2h)^2 grad C,
                    tangential near the free surface, none at it; ``slamsph.physics.shifting``)
    shift_coef      A of the shifting (dimensionless), >= 0 (DualSPHysics: 2)
    shift_fs_threshold  div r below which a particle counts as at the free surface and is not
                    shifted (2 in the bulk in 2D; DualSPHysics: 1.5)
    shift_surface   with shifting = 'fickian', the free-surface particles' shift: 'none' (the
                    default: not shifted) or 'tangential' (its part tangent to the surface, so
                    the surface's particles rearrange along it without leaving it;
                    ``slamsph.physics.shifting``)
    integrator      'predictor-corrector' (Monaghan 1989, the seed's) or 'symplectic' (position
                    Verlet, as in DualSPHysics; one force evaluation per step either way)
    wall            how boundary particles get their pressure: 'dynamic' (the seed's dynamic
                    boundary particles, Dalrymple & Knio 2001: continuity equation + Tait) or
                    'adami' (extrapolated from the fluid before each force evaluation, Adami, Hu &
                    Adams 2012; ``slamsph.physics.walls``)
    wall_velocity   with wall = 'adami', the velocity of the boundary particles in the pair terms
                    (continuity, viscosity, SPS, Riemann solver): 'wall' (the wall's own, as
                    dynamic boundaries), 'free-slip' (the fluid's mirrored about the wall in
                    the wall-normal direction) or 'no-slip' (2 u_wall minus the fluid's, Adami
                    et al. 2012 Eq. 22-23); ``slamsph.physics.walls``
    backend         where the neighbour passes run: 'cpu' (numba threads) or 'cuda' (numba.cuda,
                    needs a GPU; the same physics terms, ``slamsph.backends.cuda``)
    """

    kernel: str = "cubic"
    h_factor: float = 1.3
    rho0: float = 1000.0
    gamma: float = 7.0
    c0: float | None = None
    mach_factor: float = 10.0
    viscosity: str = "laminar"
    nu0: float = 1.0e-6
    alpha: float = 0.01
    sps: bool = True
    sps_gradient: str = "lagged"
    cs: float = 0.12
    ci: float = 0.0066
    xsph_eps: float = 0.5
    density_filter: str = "none"
    filter_every: int = 30
    diffusion: str = "riemann"
    delta: float = 0.1
    pressure: str = "riemann"
    riemann_eta: float = 3.0
    riemann_wall: str = "pair"
    cfl: float = 0.2
    resort_every: int = 10
    neighbour_skin: float = 0.25
    gravity: float = 9.81
    integrator: str = "predictor-corrector"
    shifting: str = "none"
    shift_coef: float = 2.0
    shift_fs_threshold: float = 1.5
    shift_surface: str = "none"
    wall: str = "dynamic"
    wall_velocity: str = "wall"
    backend: str = "cpu"

    @classmethod
    def seed(cls, **changes) -> "SchemeConfig":
        """The seed study's scheme (Farsi et al.), every option that it fixes pinned here so that a
        change of the package defaults does not move it: cubic spline, Tait, laminar viscosity +
        SPS, XSPH 0.5, predictor-corrector, dynamic boundaries, the standard pressure term, the MLS
        filter every 30 steps, no density diffusion, no shifting; with ``changes`` applied."""
        fields = dict(kernel="cubic", density_filter="mls", filter_every=30, diffusion="none",
                      pressure="standard", wall="dynamic", wall_velocity="wall", shifting="none",
                      viscosity="laminar", sps=True, xsph_eps=0.5, integrator="predictor-corrector")
        fields.update(changes)
        return cls(**fields)

    @classmethod
    def named(cls, name: str) -> "SchemeConfig":
        """A named scheme (``slamsph run --scheme NAME``): 'default' (the package default),
        'seed' (the seed study's, ``seed()``) or 'fourtakas' (the package default before the
        body-pressure study: the seed's with Fourtakas diffusion instead of the MLS filter)."""
        if name == "default":
            return cls()
        if name == "seed":
            return cls.seed()
        if name == "fourtakas":
            return cls.seed(density_filter="none", diffusion="fourtakas")
        raise ConfigError(f"scheme = {name!r} is not a named scheme; choose one of {list(SCHEME_NAMES)}")

    def validate(self) -> "SchemeConfig":
        _check_choice("scheme.kernel", self.kernel, KERNELS)
        _check_choice("scheme.viscosity", self.viscosity, VISCOSITIES)
        _check_choice("scheme.density_filter", self.density_filter, FILTERS)
        _check_choice("scheme.diffusion", self.diffusion, DIFFUSIONS)
        _check_choice("scheme.pressure", self.pressure, PRESSURES)
        _check_positive("scheme.riemann_eta", self.riemann_eta, allow_zero=True)
        _check_choice("scheme.riemann_wall", self.riemann_wall, RIEMANN_WALLS)
        _check_choice("scheme.sps_gradient", self.sps_gradient, SPS_GRADIENTS)
        _check_choice("scheme.backend", self.backend, BACKENDS)
        _check_choice("scheme.integrator", self.integrator, INTEGRATOR_NAMES)
        _check_choice("scheme.shifting", self.shifting, SHIFTINGS)
        _check_choice("scheme.shift_surface", self.shift_surface, SHIFT_SURFACES)
        if self.shift_surface != "none" and self.shifting != "fickian":
            raise ConfigError(f"scheme.shift_surface = {toml_value(self.shift_surface)} needs scheme.shifting = "
                              f"\"fickian\" (scheme.shifting = {toml_value(self.shifting)})")
        _check_choice("scheme.wall", self.wall, WALLS)
        _check_choice("scheme.wall_velocity", self.wall_velocity, WALL_VELOCITIES)
        _check_positive("scheme.shift_coef", self.shift_coef, allow_zero=True)
        _check_range("scheme.shift_fs_threshold", self.shift_fs_threshold, 0.0, 2.0, lo_open=False, hi_open=False)
        _check_range("scheme.h_factor", self.h_factor, 0.5, 3.0, lo_open=False, hi_open=False)
        _check_positive("scheme.rho0", self.rho0)
        _check_range("scheme.gamma", self.gamma, 1.0, 10.0, lo_open=False, hi_open=False)
        if self.c0 is not None:
            _check_positive("scheme.c0", self.c0)
        _check_positive("scheme.mach_factor", self.mach_factor)
        _check_positive("scheme.nu0", self.nu0, allow_zero=True)
        _check_positive("scheme.alpha", self.alpha, allow_zero=True)
        _check_positive("scheme.cs", self.cs, allow_zero=True)
        _check_positive("scheme.ci", self.ci, allow_zero=True)
        _check_range("scheme.xsph_eps", self.xsph_eps, 0.0, 1.0, lo_open=False, hi_open=False)
        _check_range("scheme.cfl", self.cfl, 0.0, 1.0, hi_open=False)
        _check_positive("scheme.delta", self.delta, allow_zero=True)
        _check_positive("scheme.gravity", self.gravity, allow_zero=True)
        _check_range("scheme.neighbour_skin", self.neighbour_skin, 0.0, 2.0, lo_open=False, hi_open=False)
        for name in ("filter_every", "resort_every"):
            val = getattr(self, name)
            if not isinstance(val, int) or isinstance(val, bool) or val < 1:
                raise ConfigError(f"scheme.{name} = {toml_value(val)} must be an integer >= 1")
        if not isinstance(self.sps, bool):
            raise ConfigError(f"scheme.sps = {toml_value(self.sps)} must be true or false")
        return self


@dataclass(frozen=True)
class OutputConfig:
    """What a run writes and how often (schedules in simulated seconds).

    probe_dt                interval of probe/gauge samples (s); 0 = every step
    frame_dt                interval of particle frames for ParaView (s, frames/*.vtu); 0 = no frames
    plots                   write PNG plots at the end
    checkpoint_every_steps  write a checkpoint every this many steps; 0 = not by steps
    checkpoint_every_s      write a checkpoint every this many wall-clock seconds (s); 0 = not by time
    """

    probe_dt: float = 0.0
    frame_dt: float = 0.0
    plots: bool = True
    checkpoint_every_steps: int = 0
    checkpoint_every_s: float = 120.0

    def validate(self) -> "OutputConfig":
        _check_positive("output.probe_dt", self.probe_dt, allow_zero=True)
        _check_positive("output.frame_dt", self.frame_dt, allow_zero=True)
        if not isinstance(self.plots, bool):
            raise ConfigError(f"output.plots = {toml_value(self.plots)} must be true or false")
        val = self.checkpoint_every_steps
        if not isinstance(val, int) or isinstance(val, bool) or val < 0:
            raise ConfigError(f"output.checkpoint_every_steps = {toml_value(val)} must be an integer >= 0 (0 = off)")
        _check_positive("output.checkpoint_every_s", self.checkpoint_every_s, allow_zero=True)
        return self


def field_names(cls) -> list[str]:
    return [f.name for f in fields(cls)]
