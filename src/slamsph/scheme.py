"""The scheme: resolves the options once into the fixed list of terms and passes of one
force evaluation (the step loop never looks at option names again).

``build_scheme(config)`` picks the njit terms (kernel, viscosity, SPS, diffusion, density
filter, wall treatment) and returns a ``Scheme`` whose ``passes`` run in order at every
evaluation: the wall pass (only with ``wall = 'adami'``: boundary pressures from the fluid), the SPS velocity-gradient pass (only when SPS is on with ``sps_gradient = 'current'``) and the
fused rates pass (with 'lagged' the rates pass also sums the velocity gradient and writes the
stress the next evaluation reads).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from typing import Callable, NamedTuple

from .backends import cpu, cpu_cells
from .config import ConfigError, SchemeConfig
from .kernels import Kernel, get_kernel
from .physics import continuity, filters, momentum, riemann, turbulence, xsph


class StepParams(NamedTuple):
    """Numbers the compiled loops read (a numba-typed named tuple of floats)."""

    h: float
    eta2: float
    c0: float
    nu0: float
    alpha: float
    delta: float
    eps_xsph: float
    gx: float
    gy: float
    cs: float
    ci: float
    dl: float
    rho0: float
    inv_b: float      # 1 / B of the Tait equation (B = c0^2 rho0 / gamma)
    inv_gamma: float
    riemann_eta: float  # limiter coefficient of the Riemann pressure term


VISCOSITY_TERMS = {
    "laminar": momentum.laminar_viscosity,
    "artificial": momentum.artificial_viscosity,
    "none": momentum.no_viscosity,
}
DIFFUSION_TERMS = {"none": continuity.no_diffusion, "molteni": continuity.molteni_diffusion,
                   "fourtakas": continuity.fourtakas_diffusion_exact,
                   "riemann": riemann.riemann_diffusion, "antuono": continuity.antuono_diffusion}
PRESSURE_TERMS = {"standard": momentum.pressure_term, "riemann": riemann.riemann_pressure,
                  "tic": momentum.tic_pressure_term}
FILTER_TERMS = {"mls": filters.mls_density, "shepard": filters.shepard_density}


@dataclass(frozen=True)
class Scheme:
    """Compiled passes of one force evaluation, and the density filter (None: no filter)."""

    config: SchemeConfig
    kernel: Kernel
    rates: Callable
    sps_pass: Callable | None
    filter_pass: Callable | None
    sps_lagged: bool = False
    shifting_pass: Callable | None = None
    wall_pass: Callable | None = None
    #: the rates and SPS passes take a stored neighbour list (start, index: the CPU backend,
    #: ``neighbors.VerletList``) instead of the cell list (cell_of, cell_start, order, ncx)
    listed: bool = False
    #: the wall pass writes the velocity the pair terms read (``Workspace.ue``, ``ve``)
    wall_velocity: bool = False
    #: the renormalised density gradient pass of the antuono diffusion (before the rates)
    gradient_pass: Callable | None = None

    def params(self, *, dx: float, c0: float) -> StepParams:
        cfg = self.config
        h = cfg.h_factor * dx
        return StepParams(
            h=h, eta2=0.01 * h * h, c0=c0,
            nu0=cfg.nu0 if cfg.viscosity == "laminar" else 0.0,
            alpha=cfg.alpha, delta=cfg.delta, eps_xsph=cfg.xsph_eps,
            gx=0.0, gy=-cfg.gravity, cs=cfg.cs, ci=cfg.ci, dl=dx,
            rho0=cfg.rho0, inv_b=cfg.gamma / (c0 * c0 * cfg.rho0), inv_gamma=1.0 / cfg.gamma,
            riemann_eta=cfg.riemann_eta,
        )

    @property
    def terms(self) -> list[str]:
        """Human-readable list of the terms this scheme evaluates."""
        cfg = self.config
        pressure = {"standard": "pressure gradient",
                    "riemann": f"Riemann interface pressure (eta={cfg.riemann_eta:g}"
                               + (", wall-normal at walls)" if cfg.riemann_wall == "normal" else ")"),
                    "tic": "pressure gradient with tensile-instability control"}[cfg.pressure]
        out = [f"kernel={cfg.kernel}", "continuity", pressure, "gravity"]
        if cfg.backend != "cpu":
            out.insert(0, f"backend={cfg.backend}")
        if cfg.viscosity != "none":
            out.append(f"{cfg.viscosity} viscosity")
        if cfg.sps:
            out.append("SPS turbulence" + (" (lagged stress)" if cfg.sps_gradient == "lagged" else ""))
        if cfg.xsph_eps > 0:
            out.append(f"XSPH eps={cfg.xsph_eps}")
        if cfg.diffusion == "riemann":
            out.append("density diffusion (Riemann interface velocity)")
        elif cfg.diffusion == "antuono":
            out.append(f"density diffusion (renormalised gradient, Antuono et al. 2010, delta={cfg.delta})")
        elif cfg.diffusion != "none":
            out.append(f"density diffusion ({cfg.diffusion}, delta={cfg.delta})")
        if cfg.density_filter != "none":
            out.append(f"{cfg.density_filter} filter every {cfg.filter_every}")
        if cfg.shifting == "fickian":
            out.append(f"fickian particle shifting (A={cfg.shift_coef}"
                       + (", tangential at the free surface)" if cfg.shift_surface == "tangential" else ")"))
        elif cfg.shifting == "delta-plus":
            out.append("delta-plus particle shifting (Sun et al. 2017, tangential near the free surface)")
        if cfg.wall != "dynamic":
            out.append(f"{cfg.wall} wall pressure" + (f", {cfg.wall_velocity} wall velocity"
                                                      if cfg.wall_velocity != "wall" else ""))
        if cfg.integrator != "predictor-corrector":
            out.append(f"{cfg.integrator} integrator")
        return out


def hydrostatic_x_max(config: SchemeConfig, *, dx: float, c0: float) -> float:
    """The largest |x| = gamma g |y_i - y_j| / c0^2 of the Fourtakas term within a kernel
    support (``slamsph.physics.continuity``)."""
    h = config.h_factor * dx
    return config.gamma * abs(config.gravity) * get_kernel(config.kernel).support * h / (c0 * c0)


def diffusion_term(config: SchemeConfig, *, dx: float | None = None, c0: float | None = None):
    """The njit density-diffusion term: Fourtakas's in a series form where the run's x_max
    (known only with dx and c0) allows it: to x^4 within continuity.SHORT_SERIES_LIMIT, to x^8
    within continuity.SERIES_LIMIT, else with the power."""
    if config.diffusion == "riemann" and config.wall == "dynamic":
        return riemann.riemann_diffusion_fluid
    if config.diffusion == "fourtakas" and dx is not None and c0 is not None:
        x_max = hydrostatic_x_max(config, dx=dx, c0=c0)
        if x_max <= continuity.SHORT_SERIES_LIMIT:
            return continuity.fourtakas_diffusion_short
        if x_max <= continuity.SERIES_LIMIT:
            return continuity.fourtakas_diffusion
    return DIFFUSION_TERMS[config.diffusion]


def wall_normal_dissipation(config: SchemeConfig) -> bool:
    """Whether the Riemann dissipation at walls is the wall-normal form (``riemann_wall``)."""
    return config.pressure == "riemann" and config.riemann_wall == "normal"


def pressure_term(config: SchemeConfig):
    """The njit pressure term; with the wall-normal Riemann dissipation its pair dissipation
    stays between fluid particles (``physics.riemann``)."""
    if wall_normal_dissipation(config):
        return riemann.riemann_pressure_fluid
    return PRESSURE_TERMS[config.pressure]


def wall_term(config: SchemeConfig):
    """The njit wall term of the rates pass: the Riemann dissipation along the wall normal, or
    none."""
    if wall_normal_dissipation(config):
        return riemann.riemann_wall_dissipation
    return riemann.no_wall_term


@lru_cache(maxsize=None)
def build_scheme(config: SchemeConfig, *, dx: float | None = None, c0: float | None = None,
                 bodies: bool = True) -> Scheme:
    """The compiled loops of ``config``; with the run's dx and c0 a term may take a cheaper exact
    form (see ``diffusion_term``); ``bodies`` False (a run without body particles) leaves the
    body-force share out of the rates pass."""
    config.validate()
    kernel = get_kernel(config.kernel)
    sps = turbulence.sps_term if config.sps else turbulence.no_sps
    lagged = config.sps and config.sps_gradient == "lagged"
    if config.backend == "cuda":  # the same terms, compiled for the GPU (filter stays on the CPU)
        from .backends import cuda as backend
    else:
        backend = cpu
    rates = backend.make_rates_loop(
        kernel.fw_ir, kernel.w, kernel.support,
        VISCOSITY_TERMS[config.viscosity], sps, diffusion_term(config, dx=dx, c0=c0),
        xsph.xsph_term if config.xsph_eps > 0 else xsph.no_xsph,
        turbulence.velocity_gradient_term if lagged else None,
        bodies, pressure_term(config), wall_term(config),
    )
    sps_pass = backend.make_sps_loop(kernel.fw, kernel.support) if config.sps and not lagged else None
    filt = (
        cpu_cells.make_filter_loop(kernel.w, kernel.support, FILTER_TERMS[config.density_filter])
        if config.density_filter != "none"
        else None
    )
    shift = (cpu_cells.make_shifting_loop(kernel.w, kernel.fw, kernel.support, config.shifting == "delta-plus",
                                          config.shift_surface == "tangential")
             if config.shifting != "none" else None)
    wall = None
    if config.wall == "adami":
        from .physics import walls

        velocity = {"wall": None, "free-slip": walls.free_slip_velocity,
                    "no-slip": walls.no_slip_velocity}[config.wall_velocity]
        wall = cpu_cells.make_wall_loop(kernel.w, kernel.support, velocity)
    gradient = (cpu_cells.make_density_gradient_loop(kernel.fw, kernel.support)
                if config.diffusion == "antuono" else None)
    return Scheme(config, kernel, rates, sps_pass, filt, lagged, shift, wall, listed=backend is cpu,
                  wall_velocity=wall is not None and config.wall_velocity != "wall",
                  gradient_pass=gradient)


def check_backend_available(config: SchemeConfig) -> None:
    """ConfigError when ``config.backend`` cannot run here (cuda without a CUDA device), so a
    run says so before it writes anything."""
    if config.backend == "cuda":
        from .backends import cuda

        if not cuda.available():
            raise ConfigError('scheme.backend = "cuda": no CUDA device was found (numba.cuda.is_available() '
                              'is false: no NVIDIA GPU or driver); use --backend cpu')
