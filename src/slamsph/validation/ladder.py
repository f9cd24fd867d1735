"""The scheme ladder of the body-pressure study (issue 19): each candidate scheme on the 30 and 45
deg wedges at the main resolution, against every body-pressure metric, with its particle-steps
per second; the 2 cm probe signal of each beside the DualSPHysics figures of issue 5; and the
issue's targets for the default scheme.

Every metric is taken from single snapshots and raw probe samples (``metrics.wedge_metrics``):
the cp profile's maximum, its height and the RMS error as the mean (and worst) over the
snapshots; the probe's raw peak and its noise about a 1 ms moving average (the average only
defines the noise, it is not the reported signal).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from .document import _pct
from .options import LADDER, TARGET_LABEL, TARGET_TAG

#: the ladder's columns: (flat key of a wedge run, label, format)
LADDER_METRICS = [
    ("cp_max_rel_error_mean", "cp_max error, mean of snapshots", "pct"),
    ("cp_max_rel_error_abs_mean", "cp_max error, mean magnitude", "pct"),
    ("cp_max_rel_error", "cp_max error, worst snapshot", "pct"),
    ("zeta_at_cp_max_rel_error_abs_mean", "height of cp_max error, mean magnitude (maximum off the apex)", "pct"),
    ("zeta_at_cp_max_err_over_root_abs_mean", "height of cp_max error / root, mean magnitude", "pct"),
    ("rms_cp_error_over_cpmax_mean", "RMS cp error / cp_max, mean", "pct"),
    ("probe_s0.02.peak_cp_raw", "2 cm probe raw peak cp", "num"),
    ("probe_s0.02.peak_raw_rel_error", "2 cm probe raw peak error", "pct"),
    ("probe_s0.02.noise_over_cpmax", "2 cm probe noise / cp_max", "pct"),
    ("wetted_rel_error", "spray root error (turnover point)", "pct"),
    ("wetted_rel_error_thickness", "root by thickness, error", "pct"),
    ("cs_after_4ms_rel_error", "force coeff. error, fit over tau >= 4 ms (an average in time)", "pct"),
    ("cs_after_4ms_samples_rms_rel_error", "force coeff. error, RMS of the raw samples (tau >= 4 ms)", "pct"),
    ("cs_after_4ms_samples_worst_rel_error", "force coeff. error, worst raw sample (tau >= 4 ms)", "pct"),
    ("particle_steps_per_second", "M particle-steps/s (as run)", "rate"),
]


@dataclass(frozen=True)
class Target:
    """One target of issue 19: the flat key of a metric of the default scheme's run, the limit of
    |value|, and what it means."""

    key: str
    limit: float
    text: str


def pressure_targets(angles) -> list[Target]:
    """The targets of issue 19 on the targets' rung's runs at the main resolution (``TARGET_TAG``:
    the default scheme in the similarity solution's conditions)."""
    out = []
    for beta in angles:
        p = f"ladder.{TARGET_TAG}.wedge{beta:g}"
        ref = "the published 6.927 (Zhao & Faltinsen 1993)" if beta == 30 else "slamsph.theory.similarity"
        out += [
            Target(f"{p}.cp_max_rel_error_abs_mean", 0.03,
                   f"{beta:g} deg: cp_max within 3% of {ref}, mean magnitude over the snapshots"),
            Target(f"{p}.cp_max_rel_error", 0.05, f"{beta:g} deg: cp_max within 5%, worst snapshot"),
            Target(f"{p}.zeta_at_cp_max_rel_error_abs_mean" if beta == 30 else
                   f"{p}.zeta_at_cp_max_err_over_root_abs_mean",
                   0.03, f"{beta:g} deg: height of cp_max within 3% " + (
                       "of the published one, mean magnitude over the snapshots" if beta == 30 else
                       "(the maximum is at the apex: error over the spray root), mean magnitude over the snapshots")),
            Target(f"{p}.rms_cp_error_over_cpmax_mean", 0.05,
                   f"{beta:g} deg: RMS cp error over the wetted face <= 5% of cp_max, mean over the snapshots"),
            Target(f"{p}.probe_s0.02.peak_raw_rel_error", 0.10, f"{beta:g} deg: 2 cm probe raw peak within 10% of cp_max"),
            Target(f"{p}.probe_s0.02.noise_over_cpmax", 0.05,
                   f"{beta:g} deg: 2 cm probe noise (std about its 1 ms moving average) <= 5% of cp_max"),
            Target(f"{p}.wetted_rel_error", 0.05, f"{beta:g} deg: spray root within 5% (the free surface's turnover point, as the "
                   "theory defines it; mean of z/(V tau) over the comparison span)"),
            Target(f"{p}.cs_after_4ms_rel_error", 0.03, f"{beta:g} deg: force coefficient within 3% (tau >= 4 ms; a least-squares "
                   "fit in time, the raw samples' errors are in the ladder)"),
        ]
    return out


def add_ladder(plan, *, dx: float, dx_tag: str, wedge_case, unbounded_tank, angles=(30.0, 45.0),
               quick: bool = False) -> None:
    """Add every rung's wedge runs at ``dx`` (named ``dx_tag`` in the keys) to the plan
    (``plan.ladder``: [(tag, label, {beta: key})]); a rung whose runs the plan already has (the
    seed's main runs) reuses them; a rung run in the similarity solution's unbounded water
    (``Rung.unbounded``) gets the tank ``unbounded_tank(beta, scheme)``. Quick mode runs four
    rungs only: the seed, the previous default, the default and the targets' rung."""
    for rung in LADDER:
        if quick and rung.tag not in ("seed", "fourtakas", "default", TARGET_TAG):  # the rest: full mode only
            continue
        keys = {}
        for beta in angles:
            tank = unbounded_tank(beta, rung.scheme) if rung.unbounded else {}
            keys[beta] = plan.add(f"ladder_{rung.tag}_wedge{beta:g}_dx{dx_tag}",
                                  wedge_case(beta, dx, scheme=rung.scheme, pressure_readout=rung.readout, **tank),
                                  f"wedge {beta:g} deg, dx = {dx * 1000:g} mm, {rung.label}")
        plan.ladder.append((rung.tag, rung.label, keys))


def collect_ladder(plan, records, flat, wedge) -> None:
    """flat[ladder.<tag>.wedge<beta>.<metric>] of every rung (``wedge(key, beta)``: the run's
    wedge metrics or None)."""
    for tag, _, keys in plan.ladder:
        for beta, key in keys.items():
            w = wedge(key, beta)
            p = f"ladder.{tag}.wedge{beta:g}"
            for k, _, _ in LADDER_METRICS:
                if k == "particle_steps_per_second":
                    flat[f"{p}.{k}"] = (records[key].get("summary") or {}).get(k)
                else:
                    flat[f"{p}.{k}"] = w["metrics"].get(k) if w else None


def _fmt(kind, v):
    if v is None:
        return "n/a"
    if kind == "pct":
        return _pct(v)
    if kind == "rate":
        return f"{v / 1e6:.2f}"
    return f"{v:.2f}"


def ladder_section(d, plan, flat, records, figures, target_rows) -> None:
    """The report's body-pressure section: the issue 19 targets, the ladder and its figures."""
    if not plan.ladder:
        return
    angles = sorted(next(iter(plan.ladder))[2])
    d.h(2, "Body pressure: the scheme ladder (issue 19)")
    d.p("Every candidate scheme on both wedges at the main resolution. All figures come from single "
        "snapshots of the pressure distribution and from the raw probe samples (no average over snapshots "
        "or in time): the cp_max error and the RMS cp error are the mean over the snapshots (and the worst); "
        "the probe noise is the standard deviation of the raw cp about its own 1 ms moving average, over "
        "the theory's cp_max. cp_max is compared with the published value where there is one (30 deg: "
        "6.927, Zhao & Faltinsen 1993), with slamsph.theory.similarity otherwise (45 deg). Particle-steps "
        "per second are the runs' own step-loop rates, as run (several validation runs share the machine: "
        "the cost comparison of the schemes is benchmarks/pressure_ladder_bench.py, side by side). "
        "The face pressure is read as each rung's label says: the default from the wall model's reaction "
        "per face length (the package default), every other rung from the fluid's pressure 1 dx outside "
        "the face, as they were measured (slamsph.surface); the rung 'default scheme, fluid read-out' "
        "separates the read-out from the scheme.")
    if target_rows:
        d.p("The targets are read on the default scheme without gravity: the similarity solution has none. "
            "With gravity the buoyancy of the displaced water, rho g A, adds 1-3% of the theory's force "
            "Cs rho V^3 tau at 45 deg over the comparison span, and the hydrostatic rho g (depth) to the face "
            "pressure near the apex (cp 0.1-0.2 at the later times); the rung 'default' beside it is the same "
            "scheme with gravity, as a user's run of the seed's case has it.")
        d.h(3, f"Targets of issue 19, read on the rung '{TARGET_LABEL}'")
        d.table(["metric", "value", "target", "status", "what"], target_rows)
    for beta in angles:
        header = ["scheme"] + [label for _, label, _ in LADDER_METRICS]
        rows = []
        for tag, label, keys in plan.ladder:
            p = f"ladder.{tag}.wedge{beta:g}"
            rows.append([label] + [_fmt(kind, flat.get(f"{p}.{k}")) for k, _, kind in LADDER_METRICS])
        d.h(3, f"{beta:g} deg")
        d.table(header, rows)
        if f"ladder_probes{beta:g}" in figures:
            d.img(figures[f"ladder_probes{beta:g}"], f"2 cm probe of each scheme, {beta:g} deg")


#: DualSPHysics 5.4 on the 30 deg wedge at dx = 2 mm, as reported in issue 5 (run by the
#: project's CEO): the raw peak, the peak after a 1 ms moving average, and the swing
DUALSPHYSICS_30 = {"peak_raw": 13.0, "peak_1ms": 8.6, "swing": 5.0}


def _no_signal_title(label, key, plan, records) -> str:
    """A panel's title where a rung has no probe signal: why (a run that went unstable, and
    when), or that it has not run."""
    s = ((records or {}).get(key) or {}).get("summary") or {}
    if s.get("status") == "unstable" and s.get("t_end") is not None:
        tau = (s["t_end"] - plan.runs[key].case.impact_time()) * 1e3
        return f"{label}:\nwent unstable at tau = {tau:.1f} ms (not compared)"
    return f"{label}: no run"


def fig_ladder_probes(fig_dir, plan, detail, beta, records=None):
    """The raw 2 cm probe signal of every rung (one panel each) with the theory; for 30 deg the
    DualSPHysics figures of issue 5 as reference lines (no time series of it is available).
    ``records``: the runs' records, for the reason a panel is empty."""
    import matplotlib.pyplot as plt

    from .figures import _save

    rungs = [(label, keys[beta]) for _, label, keys in plan.ladder if beta in keys]
    if not rungs:
        return None
    n = len(rungs)
    ncol = 2 if n > 1 else 1
    nrow = math.ceil(n / ncol)
    fig, axes = plt.subplots(nrow, ncol, figsize=(6.2 * ncol, 2.6 * nrow), sharex=True, sharey=True,
                             constrained_layout=True, squeeze=False)
    for ax in axes.ravel()[n:]:
        ax.set_visible(False)
    for ax, (label, key) in zip(axes.ravel(), rungs):
        w = detail["wedge"].get(key)
        s = (w or {}).get("probes", {}).get("probe_s0.02")
        if s is None:
            ax.set_title(_no_signal_title(label, key, plan, records), fontsize=8)
            continue
        ti = plan.runs[key].case.impact_time()
        ax.plot((s["t"] - ti) * 1e3, s["cp_raw"], "-", color="C0", lw=0.6, label="slamsph, raw samples")
        ax.plot((s["t"] - ti) * 1e3, s["cp_theory"], "k--", lw=1.2, label="similarity solution")
        if beta == 30.0:
            ax.axhline(DUALSPHYSICS_30["peak_raw"], color="C3", ls=":", lw=1,
                       label="DualSPHysics 5.4, dx = 2 mm: raw peak 13.0 (issue 5)")
            ax.axhline(DUALSPHYSICS_30["peak_1ms"], color="C1", ls=":", lw=1,
                       label="DualSPHysics: peak of the 1 ms average 8.6 (swings +-5)")
        ax.set_title(label, fontsize=8)
        ax.grid(True, alpha=0.3)
    case = plan.runs[rungs[0][1]].case
    for ax in axes[-1, :]:
        ax.set_xlabel("tau = t - t_impact (ms)")
    for ax in axes[:, 0]:
        ax.set_ylabel("cp at s = 2 cm")
    axes[0, 0].set_ylim(-2, max(14.0, 2.2 * 6.9 if beta == 30 else 6.0))
    axes[0, 0].legend(fontsize=6, loc="upper right")
    fig.suptitle(f"wedge {beta:g} deg, V = {case.velocity:g} m/s, dx = {case.dx * 1000:g} mm: the probe 2 cm "
                 "from the apex, raw samples of every step, by scheme", fontsize=9)
    return _save(fig, fig_dir / f"ladder_probes_wedge{beta:g}.png")


def target_rows(flat, angles, status) -> tuple[list, dict]:
    """The targets' table rows and their JSON (``status(value, limit)`` gives PASS/FAIL)."""
    rows, out = [], {}
    for t in pressure_targets(angles):
        v = flat.get(t.key)
        st = status(v, t.limit)
        out[t.key] = {"value": v, "limit_abs": t.limit, "status": st, "target": t.text}
        rows.append([t.key, _pct(v), f"|x| <= {100 * t.limit:g}%", st, t.text])
    return rows, out

