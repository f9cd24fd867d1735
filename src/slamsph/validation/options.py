"""The candidate default scheme at the seed's resolution (issue 9): the 30 and 45 deg wedges at
the main dx with the option set that the sensitivity study (at twice the dx, 30 deg only) found
best, beside the main runs with the seed's scheme, so that a change of default rests on the
seed's resolution and both angles."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

from ..cases import WedgeEntry
from ..config import SchemeConfig

#: the seed study's scheme, pinned: the validation runs keep it whatever the package default is
SEED_SCHEME = SchemeConfig.seed()
#: the candidate: Fourtakas et al. (2019) density diffusion instead of the MLS filter. It won on
#: both angles at dx = 1.6 mm and is the package default since (``SchemeConfig``)
CANDIDATE_SCHEME = dataclasses.replace(SEED_SCHEME, density_filter="none", diffusion="fourtakas")
CANDIDATE_LABEL = "Fourtakas diffusion, no filter"
#: the package default before the body-pressure study (issue 19), pinned
PREVIOUS_DEFAULT = SchemeConfig.named("fourtakas")
assert PREVIOUS_DEFAULT == CANDIDATE_SCHEME


#: the read-out of the runs measured before the reaction read-out became the default (issue 19):
#: the seed, candidate, sensitivity, resolution, cylinder, drop and asymmetric runs and the
#: ladder's other rungs keep it, so that their runs stand as measured; the default scheme's runs
#: (the ladder's 'default' rung, its refinement) take the package default
FLUID_READOUT = "fluid"


@dataclass(frozen=True)
class Rung:
    """A scheme of the body-pressure ladder (``validation.ladder``): tag, label, the scheme, the
    face-pressure read-out of its runs (``WedgeEntry.pressure_readout``), and whether its wedges
    run in a tank wide and deep enough that the impact's acoustic echo comes back after the last
    comparison time (``plan.unbounded_tank``: the similarity solution's water has no walls)."""

    tag: str
    label: str
    scheme: SchemeConfig
    readout: str = FLUID_READOUT
    unbounded: bool = False


#: the ladder's rung on which the targets of issue 19 are read (``validation.ladder``)
TARGET_TAG = "default_g0"
#: the package's default read-out of the pressure on a body (``slamsph.surface``)
DEFAULT_READOUT = WedgeEntry.pressure_readout
#: the body-pressure ladder (issue 19): the seed, the previous default, each new option and
#: their useful combinations; the rung tagged 'default' is the package default
LADDER = (
    Rung("seed", "seed: MLS filter, dynamic boundaries", SEED_SCHEME),
    Rung("fourtakas", "previous default: Fourtakas diffusion", PREVIOUS_DEFAULT),
    Rung("default", "default: Riemann solver (Zhang et al. 2017), dynamic boundaries, reaction read-out",
         SchemeConfig(), DEFAULT_READOUT),
    # the similarity solution has no gravity and no walls: with gravity, the buoyancy of the
    # displaced water adds 1-3% to the 45 deg force over the comparison span (rho g A against
    # Cs rho V^3 tau), and rho g y to the face pressure; in the seed's tank the impact's pressure
    # wave, at c0, comes back from the walls and the floor before the last comparison time (+1-4%
    # on the 30 deg force from tau = 17 ms at 3.2 mm). The targets of issue 19 are read on this
    # rung, in the theory's conditions
    Rung(TARGET_TAG, "default scheme without gravity, echo-free tank (the similarity solution's "
         "conditions: the targets)", dataclasses.replace(SchemeConfig(), gravity=0.0), DEFAULT_READOUT,
         unbounded=True),
    Rung("default_fluid", "default scheme, fluid read-out (the default before the reaction read-out)",
         SchemeConfig()),
    Rung("riemann_wall_normal", "default scheme, Riemann dissipation along the wall normal at walls "
         "(Zhang et al. 2017, Sec. 3.3)", SchemeConfig(riemann_wall="normal"), DEFAULT_READOUT),
    Rung("riemann_adami", "Riemann solver, Adami wall pressure",
         SchemeConfig.seed(density_filter="none", diffusion="riemann", pressure="riemann", wall="adami")),
    Rung("riemann_adami_fs", "Riemann solver, Adami wall, free-slip mirrored velocity",
         SchemeConfig.seed(density_filter="none", diffusion="riemann", pressure="riemann", wall="adami",
                           wall_velocity="free-slip")),
    Rung("fourtakas_rp", "Fourtakas diffusion + Riemann interface pressure",
         SchemeConfig.seed(density_filter="none", diffusion="fourtakas", pressure="riemann")),
    Rung("antuono_rp", "renormalised delta-SPH (Antuono) + Riemann interface pressure",
         SchemeConfig.seed(density_filter="none", diffusion="antuono", pressure="riemann")),
    # Sun et al. (2017, 2018): renormalised delta-SPH, artificial viscosity (instead of the seed's
    # laminar + SPS), delta-plus shifting, tensile-instability control
    Rung("delta_plus", "delta-plus-SPH: renormalised delta-SPH, art. viscosity 0.02, shifting, TIC",
         SchemeConfig.seed(density_filter="none", diffusion="antuono", pressure="tic", shifting="delta-plus",
                           viscosity="artificial", alpha=0.02, sps=False)),
    Rung("delta_plus_notic", "delta-plus-SPH without TIC",
         SchemeConfig.seed(density_filter="none", diffusion="antuono", shifting="delta-plus",
                           viscosity="artificial", alpha=0.02, sps=False)),
)
DEFAULT_LABEL = next(r.label for r in LADDER if r.tag == "default")
#: the package default scheme (the ladder's rung 'default')
DEFAULT_SCHEME = next(r.scheme for r in LADDER if r.tag == "default")
#: the default scheme in the similarity solution's conditions (no gravity): the targets' rung and
#: its refinement
TARGET_SCHEME = next(r.scheme for r in LADDER if r.tag == TARGET_TAG)
TARGET_LABEL = next(r.label for r in LADDER if r.tag == TARGET_TAG)
assert dataclasses.replace(TARGET_SCHEME, gravity=DEFAULT_SCHEME.gravity) == DEFAULT_SCHEME


def scheme_label(scheme: SchemeConfig) -> str:
    """The ladder's name of a scheme, or a short list of the options that set it apart."""
    for r in LADDER:
        if r.scheme == scheme:
            return r.label
    seed = SchemeConfig.seed()
    diff = [f"{f.name}={getattr(scheme, f.name)}" for f in dataclasses.fields(scheme)
            if getattr(scheme, f.name) != getattr(seed, f.name) and f.name not in ("c0", "backend")]
    return "seed scheme" + (" with " + ", ".join(diff) if diff else "")


#: worst-of-the-five-times metrics (the targets' form) shown besides the sensitivity metrics
WORST_METRICS = ("cp_max_rel_error", "rms_cp_error_over_cpmax", "zeta_at_cp_max_err_over_root")


def collect_candidates(plan, flat, wedge, metrics) -> None:
    """flat[wedge<beta>_candidate.<metric>] for each candidate run (``wedge(key, beta)`` gives the
    run's wedge metrics or None)."""
    for beta, key in plan.wedge_candidate.items():
        w = wedge(key, beta)
        for k in (*WORST_METRICS, *metrics):
            flat[f"wedge{beta:g}_candidate.{k}"] = w["metrics"].get(k) if w else None


def candidate_section(d, plan, flat, metrics, formatter) -> None:
    """The comparison table; ``formatter(metric)`` gives the cell format of a metric's values."""
    if not plan.wedge_candidate:
        return
    angles = sorted(plan.wedge_candidate)
    cand_dx = {plan.runs[k].case.dx for k in plan.wedge_candidate.values()}
    main_dx = {plan.runs[plan.wedge_main[b]].case.dx for b in angles}
    d.h(3, f"Candidate default at the main resolution: {CANDIDATE_LABEL}")
    if cand_dx == main_dx:
        d.p("The seed's scheme (MLS filter, the main runs above) against the candidate, same dx, both angles. "
            "A default changes only if the candidate is better here on the cp and probe metrics.")
    else:  # quick mode: the candidate runs coarser, only to check that this part of the report works
        d.p(f"Quick mode: the candidate runs at dx = {', '.join(f'{x * 1000:g}' for x in sorted(cand_dx))} mm, "
            f"the main runs at {', '.join(f'{x * 1000:g}' for x in sorted(main_dx))} mm: not a like-for-like comparison.")
    header = ["metric"]
    for beta in angles:
        header += [f"{beta:g} deg seed scheme", f"{beta:g} deg candidate"]
    rows = []
    for k in (*WORST_METRICS, *metrics):
        row = [k]
        fmt = formatter(k)
        for beta in angles:
            row += [fmt(flat.get(f"wedge{beta:g}.{k}")), fmt(flat.get(f"wedge{beta:g}_candidate.{k}"))]
        rows.append(row)
    d.table(header, rows)
