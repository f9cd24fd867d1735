"""What ``slamsph validate`` runs: the cases of issue 5 at quick (coarse) or full (seed study)
resolution.

Every run is a ``RunSpec``: a folder name (``key``), a fully configured case and a label. Runs
that the studies share (the 30 deg wedge at the main resolution is also a point of the
resolution study and the baseline of the sensitivity study) appear once.

Wedge output times
    The cp profile is compared at ``WEDGE_FRACTIONS`` = 30, 45, 60, 75, 90 % of the time at which
    Wagner's spray root (z = (pi/2) V tau, Wagner 1932) reaches the knuckle, so the spray root
    stays below the knuckle at all of them (the similarity solution's root, the turnover point at
    zeta = 1.524 / 1.446 for 30 / 45 deg, is lower than Wagner's pi/2). Around each nominal time the case writes
    ``2 * WEDGE_AVG_HALF + 1`` snapshots ``WEDGE_AVG_SPACING * tau`` apart (rounded to 0.1 ms, the
    resolution of the snapshot file names), averaged in the similarity variable zeta = z/(V tau)
    by ``metrics.wedge_profile`` to take out the particle noise of dynamic boundaries.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

from ..cases import DamBreak, SectionEntry, WedgeEntry
from ..cases.entry import echo_free_reach
from ..signals import CS_WINDOW
from ..config import SchemeConfig
from ..theory.similarity import DEFAULT_RESOLUTION
from .options import CANDIDATE_LABEL, CANDIDATE_SCHEME, FLUID_READOUT, SEED_SCHEME
from .times import WEDGE_AVG_HALF, WEDGE_AVG_SPACING, WEDGE_FRACTIONS  # noqa: F401 (the plan's names)
from .times import dx_tag as _dx_tag
from .times import r4 as _r4

#: resolution of the similarity solver used as the reference (slamsph.theory.similarity): its
#: default, at which every output is within ~1e-3 of the finest mesh (30 deg: cp_max 6.8945,
#: zeta_at_cp_max 1.4250, spray root 1.5239, force 14.019; benchmarks/theory_convergence.py)
THEORY_RESOLUTION = DEFAULT_RESOLUTION
#: the theory's own uncertainty is taken as the spread between these resolutions (half and full:
#: an upper bound, the error at the full one being ~4x smaller at the observed order ~2)
THEORY_SPREAD_RESOLUTIONS = (0.5 * DEFAULT_RESOLUTION, DEFAULT_RESOLUTION)

MM_A = 0.146  # Koshizuka & Oka (1996) column width (m), the martin-moyce preset


@dataclass(frozen=True)
class RunSpec:
    key: str
    case: object
    label: str


@dataclass
class Plan:
    mode: str
    runs: dict = field(default_factory=dict)          # key -> RunSpec
    wedge_main: dict = field(default_factory=dict)    # deadrise -> key
    wedge_res: dict = field(default_factory=dict)     # deadrise -> [(dx, key)], coarse to fine
    wedge_sens: list = field(default_factory=list)    # [(label, key, tag)], baseline first
    sens_deadrise: float = 30.0
    marin: list = field(default_factory=list)         # [(dx, key)]
    martin_moyce: list = field(default_factory=list)  # [(dx, key)]
    cylinder: list = field(default_factory=list)      # [(dx, key)], coarse to fine
    mm_sens: list = field(default_factory=list)       # [(label, key, tag)]: the options on the dam break
    drop: list = field(default_factory=list)          # [(dx, key)]: free-fall drop of the 30 deg wedge
    wedge_candidate: dict = field(default_factory=dict)  # deadrise -> key: candidate default scheme
    ladder: list = field(default_factory=list)        # [(tag, label, {deadrise: key})]: issue 19's schemes
    default_res: dict = field(default_factory=dict)   # deadrise -> [(dx, key)]: the default scheme, refined
    cylinder_default: list = field(default_factory=list)  # [(dx, key)]: the cylinder with the default scheme
    still_water: list = field(default_factory=list)   # [(wall, key)]: still water, default scheme, each wall
    dam_break_default: list = field(default_factory=list)  # [(label, tag, key)]: MARIN / Buchner, both defaults
    asymmetric: dict = field(default_factory=dict)    # name -> [(dx, key)]: issue 22 (validation.asymmetric)
    notes: list = field(default_factory=list)

    def add(self, key: str, case, label: str) -> str:
        """Add a run; a run with the same configuration already in the plan is reused."""
        for k, spec in self.runs.items():
            if spec.case == case:
                return k
        if key in self.runs:
            raise ValueError(f"duplicate run key {key!r} with a different configuration")
        self.runs[key] = RunSpec(key, case, label)
        return key


def wagner_knuckle_tau(deadrise: float, velocity: float = 2.0, breadth: float = 0.2) -> float:
    """tau at which Wagner's spray root z = (pi/2) V tau reaches the knuckle height."""
    return 0.5 * breadth * math.tan(math.radians(deadrise)) / (0.5 * math.pi * velocity)


def wedge_time_groups(deadrise: float, velocity: float = 2.0, breadth: float = 0.2,
                      gap: float = 0.01) -> list[dict]:
    """Nominal comparison times and the snapshot times averaged around each (all in s, on the
    0.1 ms grid of the snapshot file names)."""
    ti = gap / velocity
    tk = wagner_knuckle_tau(deadrise, velocity, breadth)
    groups = []
    for f in WEDGE_FRACTIONS:
        tau = f * tk
        d = max(1e-4, _r4(WEDGE_AVG_SPACING * tau))
        t_nom = _r4(ti + tau)
        times = [_r4(t_nom + j * d) for j in range(-WEDGE_AVG_HALF, WEDGE_AVG_HALF + 1)]
        groups.append({"fraction": f, "t": t_nom, "tau": t_nom - ti, "times": times})
    return groups


def wedge_case(deadrise: float, dx: float, scheme: SchemeConfig | None = None, **kw) -> WedgeEntry:
    groups = wedge_time_groups(deadrise)
    times = sorted({t for g in groups for t in g["times"]})
    t_end = _r4(times[-1] + 5e-4)
    fields = dict(deadrise=deadrise, dx=dx, t_end=t_end, symmetric=True,
                  distribution_times=tuple(times), pressure_readout=FLUID_READOUT)
    fields.update(kw)
    fields["scheme"] = scheme if scheme is not None else SEED_SCHEME
    return WedgeEntry(**fields)


def unbounded_tank(deadrise: float, scheme: SchemeConfig) -> dict:
    """The tank fields (tank_width, depth, tank_height) of a wedge in the similarity solution's
    unbounded water: the impact's acoustic echo from the side walls and the floor comes back
    after the last comparison snapshot (``echo_free_half_width``), with the seed's air above the
    water. c0 does not depend on dx."""
    c = wedge_case(deadrise, 0.01, scheme=scheme)
    return echo_free_tank(c, max(c.distribution_times) - c.impact_time(), headroom=c.tank_height - c.depth)


def marin_case(dx: float) -> DamBreak:
    """MARIN dam break (Kleefsman et al. 2005), run until the last gauge's comparable window ends."""
    c = dataclasses.replace(DamBreak.from_preset("marin", dx=dx), scheme=SEED_SCHEME)
    t_end = max(c.comparable_until().values()) + 0.05
    return dataclasses.replace(c, t_end=round(min(c.t_end, t_end), 3))


#: the cylinder's tank's height above the water (m), where the cylinder starts (the section
#: case's default tank's)
CYLINDER_HEADROOM = 0.3


def echo_free_half_width(c0: float, t_window: float) -> float:
    """The tank's half-width and depth (m, ``cases.entry.echo_free_reach`` rounded up to 5 cm, at
    least 0.5 m) that keep the impact's pressure wave, reflected by the side walls and the floor,
    away from the body until ``t_window`` (s) after the impact. In weakly compressible
    SPH c0 is about 10 x the flow's speed, not water's 1480 m/s: in the 1 m x 0.5 m tank the echo
    returned 2 x 0.5 m / 60 m/s = 17 ms after the cylinder's impact (s/D = 0.17) and put bumps of
    +50-100% on Cs at s/D = 0.17, 0.24 and 0.4 (dx = 4 mm, default scheme; gone in a tank 3 m x
    1.5 m deep, where the mean error against Campbell & Weynberg over s/D = 0.05-0.4 fell from
    +48% to +38%)."""
    return max(0.5, round(math.ceil(echo_free_reach(c0, t_window) / 0.05 - 1e-9) * 0.05, 2))


def echo_free_tank(case, t_window: float, *, headroom: float) -> dict:
    """The tank fields (tank_width, depth, tank_height) of an entry ``case`` on the tank's centre
    line whose impact's echo comes back after ``t_window`` (s) after the impact
    (``echo_free_half_width``), ``headroom`` (m) of air above the water."""
    c0 = case.speed_of_sound()
    half = echo_free_half_width(c0, t_window)
    fields = dict(tank_width=2.0 * half, depth=half, tank_height=round(half + headroom, 4))
    if dataclasses.replace(case, **fields).speed_of_sound() != c0:  # mach_factor x max(speed, sqrt(g depth))
        raise ValueError("the case's c0 depends on its tank's depth: size the tank for its own c0")
    return fields


def cylinder_case(dx: float) -> SectionEntry:
    """Circular cylinder, D = 0.2 m, entering at a constant 2 m/s (half domain), until the keel is
    0.45 D deep: Cs(s/D) against Campbell & Weynberg (1980) and the modified Logvinovich model
    (``slamsph.theory.cylinder``), over s/D <= CS_WINDOW[1] free of the tank's acoustic echo
    (``echo_free_half_width``), without gravity: both references are of the hydrodynamic force
    alone, and the buoyancy of the displaced water, which a run with gravity adds, is 0.07 of Cs
    at s/D = 0.15 and 0.29 at 0.4 (``theory.cylinder.buoyancy_cs``; C&W's fit is 0.82 there)."""
    c = SectionEntry(shape="cylinder", radius=0.1, dx=dx, symmetric=True, velocity=2.0, gap=0.01,
                     scheme=dataclasses.replace(SEED_SCHEME, gravity=0.0), pressure_readout=FLUID_READOUT)
    c = dataclasses.replace(c, **echo_free_tank(c, CS_WINDOW[1] * 2.0 * c.radius / c.velocity,
                                                headroom=CYLINDER_HEADROOM))
    return dataclasses.replace(c, t_end=_r4(c.impact_time() + 0.45 * 0.2 / 2.0))


def martin_moyce_case(dx: float) -> DamBreak:
    return dataclasses.replace(DamBreak.from_preset("martin-moyce", dx=dx), scheme=SEED_SCHEME)


#: resolutions (m) of each mode
MODES = {
    # quick: a pipeline check in a few minutes on 2 cores; coarse, so the targets are not expected
    "quick": dict(wedge_dx=0.007, res_dx=(0.014, 0.007, 0.0035), sens_dx=0.014,
                  marin_dx=(0.04, 0.03), mm_dx=(MM_A / 20,), res_angles=(30.0,), cyl_dx=(0.01,),
                  drop_dx=(0.014,), cand_dx=0.014,  # the candidate only checked for running
                  ladder_dx=0.007, default_res_dx=(0.014, 0.007), default_res_angles=(30.0,),
                  still_dx=0.04, still_t=0.5, dam_default_dx=0.04),
    # full: the seed study's resolutions: wedge dx = 1.6 mm (about 200,000 particles in the full
    # domain; run here on the half domain with a mirror plane, which gives the same result:
    # tests/cases/test_wedge.py), MARIN dx = 3.7 and 2.75 mm (about 52,000 and 94,000 particles)
    "full": dict(wedge_dx=0.0016, res_dx=(0.0064, 0.0032, 0.0016), sens_dx=0.0032,
                 marin_dx=(0.0037, 0.00275), mm_dx=(MM_A / 40, MM_A / 80), res_angles=(30.0, 45.0),
                 cyl_dx=(0.004, 0.002), drop_dx=(0.0032,),
                 # issue 19: the ladder at the seed's resolution, the default refined to 0.8 mm,
                 # still water for 2 s with each wall, the dam breaks with both defaults
                 ladder_dx=0.0016, default_res_dx=(0.0032, 0.0016, 0.0008), default_res_angles=(30.0, 45.0),
                 still_dx=0.01, still_t=2.0, dam_default_dx=0.01),
}


def build_plan(mode: str = "quick") -> Plan:
    if mode not in MODES:
        raise ValueError(f"mode = {mode!r}; choose one of {list(MODES)}")
    m = MODES[mode]
    plan = Plan(mode)
    base = SEED_SCHEME
    for beta in (30.0, 45.0):
        key = plan.add(f"wedge{beta:g}_dx{_dx_tag(m['wedge_dx'])}", wedge_case(beta, m["wedge_dx"]),
                       f"wedge {beta:g} deg, V = 2 m/s, dx = {m['wedge_dx'] * 1000:g} mm")
        plan.wedge_main[beta] = key
    cand_dx = m.get("cand_dx", m["wedge_dx"])
    for beta in (30.0, 45.0):
        plan.wedge_candidate[beta] = plan.add(
            f"cand_wedge{beta:g}_dx{_dx_tag(cand_dx)}", wedge_case(beta, cand_dx, scheme=CANDIDATE_SCHEME),
            f"wedge {beta:g} deg, dx = {cand_dx * 1000:g} mm, {CANDIDATE_LABEL}")
    for beta in m["res_angles"]:
        plan.wedge_res[beta] = []
        for dx in m["res_dx"]:
            key = plan.add(f"wedge{beta:g}_dx{_dx_tag(dx)}", wedge_case(beta, dx),
                           f"wedge {beta:g} deg, dx = {dx * 1000:g} mm")
            plan.wedge_res[beta].append((dx, key))
    beta, dx = plan.sens_deadrise, m["sens_dx"]
    ref = wedge_case(beta, dx)
    c0_ref = ref.speed_of_sound()
    variants = [
        ("baseline: MLS filter, c0 = %.3g m/s" % c0_ref, base),
        ("c0 x 2 = %.3g m/s" % (2 * c0_ref), dataclasses.replace(base, c0=2 * c0_ref)),
        ("Shepard filter", dataclasses.replace(base, density_filter="shepard")),
        ("no density filter", dataclasses.replace(base, density_filter="none")),
        ("delta-SPH diffusion (Molteni), no filter",
         dataclasses.replace(base, density_filter="none", diffusion="molteni")),
        ("Fourtakas diffusion, no filter",
         dataclasses.replace(base, density_filter="none", diffusion="fourtakas")),
        ("symplectic integrator", dataclasses.replace(base, integrator="symplectic")),
        ("particle shifting (Fickian, A = 2)", dataclasses.replace(base, shifting="fickian")),
        ("Adami wall pressure", dataclasses.replace(base, wall="adami")),
        ("Adami wall + Fourtakas diffusion, no filter",
         dataclasses.replace(base, wall="adami", density_filter="none", diffusion="fourtakas")),
    ]
    tags = ["base", "c0x2", "shepard", "nofilter", "molteni", "fourtakas", "symplectic", "shifting",
            "adami", "adami_fourtakas"]
    for (label, scheme), tag in zip(variants, tags):
        key = plan.add(f"sens_wedge{beta:g}_dx{_dx_tag(dx)}_{tag}", wedge_case(beta, dx, scheme=scheme),
                       f"wedge {beta:g} deg, dx = {dx * 1000:g} mm, {label}")
        plan.wedge_sens.append((label, key, tag))
    for dx in m["marin_dx"]:
        key = plan.add(f"marin_dx{_dx_tag(dx)}", marin_case(dx), f"MARIN dam break, dx = {dx * 1000:g} mm")
        plan.marin.append((dx, key))
    for dx in m["mm_dx"]:
        key = plan.add(f"martin_moyce_dx{_dx_tag(dx)}", martin_moyce_case(dx),
                       f"Martin & Moyce dam break, a = {MM_A:g} m, dx = a/{MM_A / dx:.0f}")
        plan.martin_moyce.append((dx, key))
    # the same scheme options on the dam break (Martin & Moyce surge front) at the coarser
    # Martin & Moyce resolution of the mode; "c0 x 2" doubles the dam break's own c0
    mm_dx = m["mm_dx"][0]
    mm_c0 = martin_moyce_case(mm_dx).speed_of_sound()
    for (label, scheme), tag in zip(variants, tags):
        if tag == "c0x2":
            scheme = dataclasses.replace(scheme, c0=2 * mm_c0)
        case = dataclasses.replace(martin_moyce_case(mm_dx), scheme=scheme)
        what = {"base": "baseline", "c0x2": f"c0 x 2 = {2 * mm_c0:.3g} m/s"}.get(tag, label)
        key = plan.add(f"sens_martin_moyce_dx{_dx_tag(mm_dx)}_{tag}", case,
                       f"Martin & Moyce, dx = a/{MM_A / mm_dx:.0f}, {what}")
        plan.mm_sens.append((label, key, tag))
    for dx in m["cyl_dx"]:
        key = plan.add(f"cylinder_dx{_dx_tag(dx)}", cylinder_case(dx),
                       f"cylinder D = 0.2 m, V = 2 m/s, dx = {dx * 1000:g} mm, without gravity")
        plan.cylinder.append((dx, key))
    add_pressure_study(plan, m)
    from .drop import drop_case

    for dx in m["drop_dx"]:
        key = plan.add(f"drop30_dx{_dx_tag(dx)}", drop_case(dx),
                       f"free-fall drop, wedge 30 deg, dx = {dx * 1000:g} mm")
        plan.drop.append((dx, key))
    from .asymmetric import add_asymmetric

    add_asymmetric(plan)
    return plan


def add_pressure_study(plan: Plan, m: dict) -> None:
    """The runs of the body-pressure study (issue 19): the scheme ladder on both wedges, the
    default scheme refined, the cylinder with it, still water with each wall model, and the MARIN
    and Buchner dam breaks with the previous and the new default."""
    from ..cases import StillWater
    from .ladder import add_ladder
    from .options import DEFAULT_READOUT, DEFAULT_SCHEME, PREVIOUS_DEFAULT, TARGET_SCHEME

    quick = plan.mode == "quick"
    add_ladder(plan, dx=m["ladder_dx"], dx_tag=_dx_tag(m["ladder_dx"]), wedge_case=wedge_case,
               unbounded_tank=unbounded_tank, quick=quick)
    for beta in m["default_res_angles"]:
        plan.default_res[beta] = [
            (dx, plan.add(f"default_g0_wedge{beta:g}_dx{_dx_tag(dx)}",
                          wedge_case(beta, dx, scheme=TARGET_SCHEME, pressure_readout=DEFAULT_READOUT,
                                     **unbounded_tank(beta, TARGET_SCHEME)),
                          f"wedge {beta:g} deg, dx = {dx * 1000:g} mm, default scheme without gravity, "
                          "echo-free tank"))
            for dx in m["default_res_dx"]]
    for dx in m["cyl_dx"]:
        case = dataclasses.replace(cylinder_case(dx), scheme=TARGET_SCHEME,
                                   pressure_readout=SectionEntry.pressure_readout)  # the package's read-out
        plan.cylinder_default.append((dx, plan.add(f"default_cylinder_dx{_dx_tag(dx)}", case,
                                                   f"cylinder D = 0.2 m, dx = {dx * 1000:g} mm, default scheme "
                                                   "without gravity")))
    for wall in ("dynamic", "adami"):
        scheme = dataclasses.replace(DEFAULT_SCHEME, wall=wall)
        case = StillWater(dx=m["still_dx"], t_end=m["still_t"], scheme=scheme)
        plan.still_water.append((wall, plan.add(f"still_water_{wall}_dx{_dx_tag(m['still_dx'])}", case,
                                                f"still water {m['still_t']:g} s, default scheme, {wall} wall")))
    dx = m["dam_default_dx"]
    labels = {"previous": "previous default scheme (Fourtakas)", "default": "default scheme"}
    for tag, scheme in (("previous", PREVIOUS_DEFAULT), ("default", DEFAULT_SCHEME)):
        marin = dataclasses.replace(marin_case(dx), scheme=scheme)
        plan.dam_break_default.append(("marin", tag, plan.add(
            f"marin_{tag}_dx{_dx_tag(dx)}", marin, f"MARIN dam break, dx = {dx * 1000:g} mm, {labels[tag]}")))
        buchner = DamBreak.from_preset("buchner", dx=dx, scheme=scheme)
        plan.dam_break_default.append(("buchner", tag, plan.add(
            f"buchner_{tag}_dx{_dx_tag(dx)}", buchner, f"Buchner dam break, dx = {dx * 1000:g} mm, {labels[tag]}")))
