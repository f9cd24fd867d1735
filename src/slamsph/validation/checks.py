"""Checks of the body-pressure study (issue 19) beyond the wedges: still water with each wall
model, the Buchner dam break's wall pressure P1, the MARIN gauges and the cylinder, each with
the previous and the new default scheme, and the default's resolution study. Metrics from raw
samples (no time average), as the wedge metrics.

still water
    the bottom probe (a spacing above the middle of the floor) against rho0 g (H - y): the largest
    |p / p_hydrostatic - 1| over the run after 0.1 s (the start-up settling of the lattice); and
    the whole field at the end of the run (its checkpoint): the RMS over the fluid particles below
    the top two kernel radii of (p_i - rho0 g (H - y_i)) / (rho0 g H), the target's measure (the
    Shepard probe a spacing above the floor reads ~1% low with every scheme at these dx: it
    averages the fluid above it).
Buchner P1
    the wall pressure at P1 (y = 0.160 m, Buchner 2002, digitized by the TrixiParticles authors,
    ``reference_data.buchner_pressure``) against the experiment at its own points with
    T = t sqrt(g/H) in [2, 7] (the first impact at T ~ 2.5 and what follows): RMS and mean of
    (P_sph - P_exp) with P = p/(rho0 g H), the SPH raw samples interpolated at the experiment's times.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..io.files import read_csv
from . import dam_break_metrics as DM
from . import metrics as M

#: still water: the start-up settling of the lattice is not counted (s)
STILL_SETTLE_S = 0.1
#: Buchner P1: the window of T = t sqrt(g/H) compared
BUCHNER_WINDOW = (2.0, 7.0)
#: issue 19's limits: still water within 1% (the field's RMS), the cylinder within 15%
STILL_LIMIT = 0.01
CYLINDER_LIMIT = 0.15


def _pass(value, limit) -> str:
    if value is None:
        return "n/a"
    return "PASS" if abs(value) <= limit else "FAIL"


def still_water_metrics(case, run_dir) -> dict:
    d = read_csv(Path(run_dir) / "probes.csv")
    x, y = case.probe_point
    p_ref = case.scheme.rho0 * case.scheme.gravity * (case.depth - y)
    sel = (d["t"] >= STILL_SETTLE_S) & np.isfinite(d["p_bottom"])
    ratio = d["p_bottom"][sel] / p_ref - 1.0
    if ratio.size == 0:
        return {"hydrostatic_max_rel_error": None}
    out = {"hydrostatic_max_rel_error": float(np.max(np.abs(ratio))),
           "hydrostatic_mean_rel_error": float(np.mean(ratio)), "t_end": float(d["t"][-1])}
    from ..io.checkpoint import CHECKPOINT, load_checkpoint
    from ..state import FLUID

    ck = Path(run_dir) / CHECKPOINT
    if ck.exists():
        p = load_checkpoint(ck).particles
        rho_g = case.scheme.rho0 * case.scheme.gravity
        h = case.scheme.h_factor * case.dx
        f = (p.kind == FLUID) & (p.y < case.depth - 4 * h)
        dev = (p.p[f] - rho_g * (case.depth - p.y[f])) / (rho_g * case.depth)
        out["field_rms_rel_error_end"] = float(np.sqrt(np.mean(dev ** 2)))
    return out


def buchner_metrics(case, run_dir) -> dict:
    from ..theory import reference_data as ref

    d = read_csv(Path(run_dir) / "probes.csv")
    H = case.column_height
    g = case.scheme.gravity
    T = d["t"] * math.sqrt(g / H)
    P = d["p_P1"] / (case.scheme.rho0 * g * H)
    exp = ref.buchner_pressure("P1", "trixi")
    ok = np.isfinite(P)
    win = (exp.x >= BUCHNER_WINDOW[0]) & (exp.x <= min(BUCHNER_WINDOW[1], T[-1]))
    if win.sum() < 3 or ok.sum() < 3:
        return {"p1_rms_error": None, "p1_mean_error": None}
    p_sph = np.interp(exp.x[win], T[ok], P[ok])
    err = p_sph - exp.y[win]
    return {"p1_rms_error": float(np.sqrt(np.mean(err ** 2))), "p1_mean_error": float(np.mean(err)),
            "p1_peak_sph": float(np.max(P[ok & (T >= BUCHNER_WINDOW[0]) & (T <= BUCHNER_WINDOW[1])])),
            "p1_peak_exp": float(np.max(exp.y[win])), "points": int(win.sum())}


def collect_checks(plan, records, flat, problems, wedge, run_metrics) -> None:
    """flat[...] of the default's resolution study, the cylinder with the default, still water
    with each wall and the dam breaks with both defaults (``run_metrics(key, fn)``: a completed
    run's metrics or None)."""
    from ..cases.section_entry import cylinder_cs_metrics
    from .plan import _dx_tag

    RES_METRICS = M.RESOLUTION_METRICS
    for beta, items in plan.default_res.items():
        p = f"default_wedge{beta:g}_res"
        for dx, key in items:
            w = wedge(key, beta)
            for k in RES_METRICS:
                flat[f"{p}.dx{_dx_tag(dx)}.{k}"] = w["metrics"].get(k) if w else None
        dxs = [dx for dx, _ in items]
        for k in RES_METRICS:
            o = M.convergence_order(dxs, [flat[f"{p}.dx{_dx_tag(dx)}.{k}"] for dx in dxs])
            flat[f"{p}.{k}.order_fit"] = o["order_fit"]
            flat[f"{p}.{k}.order_richardson"] = o["order_richardson"]
            vals = [flat[f"{p}.dx{_dx_tag(dx)}.{k}"] for dx in dxs]
            flat[f"{p}.{k}.falls"] = (all(v is not None for v in vals)
                                     and all(abs(b) < abs(a) for a, b in zip(vals, vals[1:])))
    for dx, key in plan.cylinder_default:
        r = run_metrics(key, cylinder_cs_metrics)
        for k, v in (r or {}).items():
            flat[f"default_cylinder_dx{_dx_tag(dx)}.{k}"] = v
    for wall, key in plan.still_water:
        r = run_metrics(key, still_water_metrics)
        for k, v in (r or {}).items():
            flat[f"still_water_{wall}.{k}"] = v
    for kind, tag, key in plan.dam_break_default:
        if kind == "marin":
            r = run_metrics(key, DM.marin_metrics)
            r = (r or {}).get("metrics", {})
        else:
            r = run_metrics(key, buchner_metrics) or {}
        for k, v in r.items():
            flat[f"{kind}_{tag}.{k}"] = v


def checks_section(d, plan, flat, records, figures=None) -> None:
    """The report's tables of the default's resolution study, the cylinder with the default,
    still water with each wall model and the dam breaks with both defaults."""
    from .document import _pct
    from .plan import _dx_tag

    RES_METRICS = M.RESOLUTION_METRICS
    if plan.default_res:
        d.h(3, "The default scheme without gravity refined (issue 19: every error must fall)")
        for beta, items in plan.default_res.items():
            p = f"default_wedge{beta:g}_res"
            header = ["metric"] + [f"dx = {dx * 1000:g} mm" for dx, _ in items] + [
                "falls at each refinement", "order (fit)", "order (Richardson)"]
            rows = [[k] + [_pct(flat.get(f"{p}.dx{_dx_tag(dx)}.{k}")) for dx, _ in items]
                    + ["yes" if flat.get(f"{p}.{k}.falls") else "no", flat.get(f"{p}.{k}.order_fit"),
                       flat.get(f"{p}.{k}.order_richardson")] for k in RES_METRICS]
            d.p(f"{beta:g} deg (metrics from single snapshots and raw probe samples):")
            d.table(header, rows)
            if figures and f"root_region{beta:g}" in figures:
                d.img(figures[f"root_region{beta:g}"], f"free surface at the spray root, {beta:g} deg")
            if figures and f"penetration{beta:g}" in figures:
                spans = ", ".join(f"{lo:.0f}-{hi:.0f} (dx = {dx * 1000:g} mm)" for dx, (lo, hi) in
                                  _comparison_penetrations(plan, items))
                d.p("The same runs against the penetration in particle spacings, V tau / dx. The wedge at "
                    "constant speed without gravity (these runs have none) has no length scale but dx: where the runs of the "
                    "resolutions lie on each other, a run's departure from similarity is a function of "
                    "V tau / dx alone, and a finer dx moves the fixed comparison times further along that "
                    f"curve. The comparison snapshots lie at V tau / dx = {spans}.")
                d.img(figures[f"penetration{beta:g}"],
                      f"body force and spray root against V tau / dx, {beta:g} deg")
    if plan.cylinder_default:
        rows = []
        for dx, _ in plan.cylinder_default:
            q = f"default_cylinder_dx{_dx_tag(dx)}"
            rows.append([f"{dx * 1000:g} mm", flat.get(f"{q}.cs_mean_window"), _pct(flat.get(f"{q}.cs_cw_mean_rel_error")),
                         _pct(flat.get(f"{q}.cs_cw_rms_rel_error")),
                         _pass(flat.get(f"{q}.cs_cw_rms_rel_error"), CYLINDER_LIMIT),
                         _pct(flat.get(f"{q}.cs_mlm_mean_rel_error")), _pct(flat.get(f"{q}.cs_mlm_rms_rel_error"))])
        d.h(3, "Cylinder with the default scheme (target: Cs within 15% of Campbell & Weynberg 1980, "
               "as in DNV-RP-C205, over s/D = 0.05-0.4)")
        tank = plan.runs[plan.cylinder_default[0][1]].case
        d.p("Cs averaged over 1 ms (the force, not a pressure sample), without gravity (the fit is of the "
            "slamming force; buoyancy would add 0.07-0.29 to Cs over s/D = 0.15-0.4); the target holds where "
            "the RMS of its relative error over the window is within 15%. Beside it, the 2D modified Logvinovich "
            "model (Korobkin 2004) over s/D = 0.05-0.15, where it holds: no target, it tells how much of the "
            "difference from the experiments' fit a 2D potential flow has too. The tank is "
            f"{tank.tank_width:g} m wide and {tank.depth:g} m deep, so that the impact's pressure wave, "
            "which travels at c0, comes back from the side walls and the floor after the window "
            "(validation.plan.echo_free_half_width; in the 1 m x 0.5 m tank a section case has by default, its echo put bumps of "
            "+50-100% on Cs from s/D = 0.17).")
        d.table(["dx", "mean Cs", "mean rel. error vs C&W", "RMS rel. error vs C&W", "target",
                 "mean rel. error vs MLM", "RMS rel. error vs MLM"], rows)
    if plan.still_water:
        rows = [[wall, _pct(flat.get(f"still_water_{wall}.field_rms_rel_error_end")),
                 _pass(flat.get(f"still_water_{wall}.field_rms_rel_error_end"), STILL_LIMIT),
                 _pct(flat.get(f"still_water_{wall}.hydrostatic_max_rel_error")),
                 _pct(flat.get(f"still_water_{wall}.hydrostatic_mean_rel_error")),
                 flat.get(f"still_water_{wall}.t_end")] for wall, _ in plan.still_water]
        d.h(3, "Still water with the default scheme and each wall model (target: hydrostatic within 1%)")
        d.p(f"The field at the end: RMS of (p - rho0 g (H - y)) / (rho0 g H) over the fluid below the top "
            f"two kernel radii; the bottom probe against rho0 g (H - y), raw samples after {STILL_SETTLE_S:g} s "
            "(it reads ~1% low with every scheme: a Shepard average of the fluid above it).")
        d.table(["wall", "field RMS at t_end", "target", "bottom probe max |p/p_h - 1|",
                 "bottom probe mean", "t_end (s)"], rows)
    if plan.dam_break_default:
        d.h(3, "Dam breaks with the previous and the new default (target: no worse)")
        rows = []
        metrics = [("buchner", "p1_rms_error", f"P1 RMS error (p/(rho g H)), T in [{BUCHNER_WINDOW[0]:g}, "
                    f"{BUCHNER_WINDOW[1]:g}]")] + [
            ("marin", f"{g}.rms_error_over_H", f"{g} RMS error / H") for g in
            ("gauge_x0.992", "gauge_x1.488", "gauge_x2.638")]
        for kind, key, label in metrics:
            prev, new = flat.get(f"{kind}_previous.{key}"), flat.get(f"{kind}_default.{key}")
            status = "n/a" if prev is None or new is None else ("no worse" if new <= prev else "WORSE")
            rows.append([kind, label, prev, new, status])
        d.table(["case", "metric", "previous default (Fourtakas)", "default", "target: no worse"], rows)
        d.p("Buchner (2002) P1 digitized by the TrixiParticles authors (slamsph/data/reference/dam_break); "
            "MARIN gauges against Kleefsman et al. (2005), until each gauge's comparable time.")


def fig_root_region(fig_dir, plan, records, theories, beta):
    """The free surface next to the spray root in similarity coordinates (X, Y) = (x, y - the
    calm level)/(V tau), of the default scheme at each resolution of its study, at the last
    comparison time, beside the similarity solution's: where the pressure maximum of the theory
    lies (the turnover of the free surface), and how far the particles resolve it."""
    import math

    import matplotlib.pyplot as plt

    from ..io.files import read_csv
    from .figures import _save
    from .plan import wedge_time_groups

    items = plan.default_res.get(beta)
    if not items:
        return None
    sol = theories[beta]["solution"]
    fig, ax = plt.subplots(figsize=(7.5, 4.8), constrained_layout=True)
    ax.plot(sol.X, sol.Y, "k-", lw=2, label="similarity solution (slamsph.theory.similarity)")
    case = plan.runs[items[0][1]].case
    b = math.radians(beta)
    xs = np.linspace(0.0, 4.0, 50)
    ax.plot(xs, -1.0 + xs * math.tan(b), "g-", lw=1, label="wedge face")
    t = wedge_time_groups(beta, case.velocity, case.breadth, case.gap)[-1]["t"]
    for k, (dx, key) in enumerate(items):
        f = Path(records[key]["run_dir"]) / f"free_surface_t{t:.4f}.csv"
        if not f.exists():
            continue
        d = read_csv(f)
        vt = case.velocity * (t - case.impact_time())
        ax.plot((d["x"] - case.x_centre) / vt, (d["y"] - case.depth) / vt, ".", ms=2.5, color=f"C{k}",
                label=f"slamsph default scheme without gravity, dx = {dx * 1000:g} mm ({vt / dx:.0f} dx per V tau)")
    zr = theories[beta]["zeta_spray_root"]
    ax.set_xlim(0.6 * zr / math.tan(b), 1.6 * zr / math.tan(b))
    ax.set_ylim(-0.4, 1.2 * (zr - 1.0) + 0.5)
    ax.set_aspect("equal")
    ax.set_xlabel("X = x / (V tau)")
    ax.set_ylabel("Y = (y - calm level) / (V tau)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="lower right")
    ax.set_title(f"wedge {beta:g} deg, V = {case.velocity:g} m/s, t = {t:.4f} s: free surface at the spray root\n"
                 "(SPH: the column scan of the free surface, which stops at the face: the jet is not drawn)",
                 fontsize=8)
    return _save(fig, fig_dir / f"root_region_wedge{beta:g}.png")



def _comparison_penetrations(plan, items) -> list:
    """(dx, (first, last) V tau / dx of the comparison times) of each run of a resolution study."""
    from .plan import wedge_time_groups

    out = []
    for dx, key in items:
        case = plan.runs[key].case
        groups = wedge_time_groups(case.deadrise, case.velocity, case.breadth, case.gap)
        taus = [t - case.impact_time() for g in groups for t in g["times"]]
        out.append((dx, (case.velocity * min(taus) / dx, case.velocity * max(taus) / dx)))
    return out


def snapshot_errors_by_penetration(case, run_dir, th: dict) -> dict:
    """Every pressure snapshot of a wedge run on its own (``metrics.profile_metrics``): the
    penetration in particle spacings V tau / dx at its time, its cp_max error and its RMS cp
    error over cp_max (arrays in time order)."""
    rows = []
    for f in M.list_snapshots(run_dir):
        t = float(Path(f).stem.split("_t")[-1])
        cp, n = M.wedge_profile(run_dir, [t])
        m = M.profile_metrics(M.ZETA_GRID, cp, th) if n else {}
        if m.get("cp_max_rel_error") is not None:
            rows.append((case.velocity * (t - case.impact_time()) / case.dx, m["cp_max_rel_error"],
                         m["rms_cp_error_over_cpmax"]))
    a = np.array(rows, float).reshape(-1, 3)
    return {"penetration": a[:, 0], "cp_max_rel_error": a[:, 1], "rms_cp_error_over_cpmax": a[:, 2]}


def _draw_run_by_penetration(axes, case, run: Path, th: dict, color: str, label: str) -> None:
    """One run's curves on the four axes of ``fig_penetration_scaling``."""
    ax_cp, ax_rms, ax_f, ax_r = axes
    snaps = snapshot_errors_by_penetration(case, run, th)
    ax_cp.plot(snaps["penetration"], 100 * snaps["cp_max_rel_error"], "o", ms=3.5, color=color, label=label)
    ax_rms.plot(snaps["penetration"], 100 * snaps["rms_cp_error_over_cpmax"], "o", ms=3.5, color=color)
    f, w = read_csv(run / "force.csv"), read_csv(run / "wetted.csv")
    ok = f["tau"] > 0
    ax_f.plot(case.velocity * f["tau"][ok] / case.dx, f["Cs"][ok] / th["force_coefficient"], lw=0.7, color=color)
    ok = w["tau"] > 0
    pen = case.velocity * w["tau"][ok] / case.dx
    if "z_turnover_over_Vtau" in w:
        ax_r.plot(pen, w["z_turnover_over_Vtau"][ok] / th["zeta_spray_root"], lw=0.9, color=color)
    ax_r.plot(pen, w["z_root_over_Vtau"][ok] / th["zeta_spray_root"], lw=0.6, ls="--", color=color, alpha=0.6)


def fig_penetration_scaling(fig_dir, plan, records, theories, beta):
    """The default scheme at each resolution of its study, over the penetration in particle
    spacings V tau / dx: each pressure snapshot's cp_max error and RMS cp error (single
    snapshots), Cs = Fz/(rho V^3 tau) over the similarity solution's (raw samples of force.csv)
    and the spray root z/(V tau) over the theory's (wetted.csv: the turnover point where the run
    has it, and the root by thickness). A constant-speed wedge without gravity
    has no length scale but dx, so where the runs of all resolutions lie on each other a run's
    departure from similarity is a function of V tau / dx alone."""
    import matplotlib.pyplot as plt

    from .figures import _save

    items = plan.default_res.get(beta)
    if not items:
        return None
    th = theories[beta]
    fig, axes = plt.subplots(4, 1, figsize=(8, 10.5), sharex=True, constrained_layout=True)
    drawn = False
    for k, (dx, key) in enumerate(items):
        run = Path((records.get(key) or {}).get("run_dir", ""))
        if all((run / name).exists() for name in ("force.csv", "wetted.csv")):
            _draw_run_by_penetration(axes, plan.runs[key].case, run, th, f"C{k}", f"dx = {dx * 1000:g} mm")
            drawn = True
    if not drawn:
        plt.close(fig)
        return None
    ax_cp, ax_rms, ax_f, ax_r = axes
    for ax, lims in ((ax_cp, (-3.0, 3.0)), (ax_rms, (5.0,)), (ax_f, (0.97, 1.03)), (ax_r, (0.95, 1.05))):
        for lim in lims:
            ax.axhline(lim, color="k", lw=0.8, ls=":")
        ax.grid(True, alpha=0.3)
    ax_cp.axhline(0.0, color="k", lw=1)
    ax_f.axhline(1.0, color="k", lw=1)
    ax_r.axhline(1.0, color="k", lw=1)
    ax_cp.set_ylabel("cp_max error (%),\neach snapshot")
    ax_rms.set_ylabel("RMS cp error / cp_max (%),\neach snapshot")
    ax_f.set_ylabel("Cs / theory's\n(raw samples)")
    ax_r.set_ylabel("spray root z/(V tau)\n/ theory's")
    ax_r.text(0.99, 0.04, "solid: turnover point of the free surface; dashed: root by thickness (3 dx)",
              transform=ax_r.transAxes, ha="right", fontsize=7)
    ax_cp.set_ylim(-40, 40)
    ax_rms.set_ylim(0, 30)
    ax_f.set_ylim(0.6, 1.4)
    ax_r.set_ylim(0.6, 1.4)
    ax_cp.legend(fontsize=8)
    ax_r.set_xlabel("penetration V tau / dx (particle spacings)")
    ax_cp.set_title(f"wedge {beta:g} deg, default scheme without gravity, against the penetration in particle spacings "
                    f"(dotted: the targets of issue 19)\ncp_max: {th['cp_max_source'].split(', via')[0]}; force, root: "
                    "slamsph.theory.similarity", fontsize=8)
    return _save(fig, fig_dir / f"penetration_wedge{beta:g}.png")
