"""Collect the metrics of the validation runs and write ``report.md``, ``report.html`` (the same
content in a hand-made HTML wrapper), ``metrics.json`` and the figures (PNG, ``figures/``)."""

from __future__ import annotations

import datetime as _dt
import math
import os
import platform
import traceback
from pathlib import Path


from .. import __version__
from ..io.files import atomic_write_json, atomic_write_text
from ..version import code_version
from . import dam_break_metrics as DM
from . import metrics as M
from .plan import MODES, WEDGE_AVG_HALF, WEDGE_AVG_SPACING, WEDGE_FRACTIONS, _dx_tag
from .dam_break_report import dam_break_section
from .document import Doc, _cell, _pct  # noqa: F401
from .sources import SOURCES
from .records import _case, _ok, _run_code_text, _run_metrics, _run_wall, _run_wall_text  # noqa: F401  (findings and figures import them from here)
from .findings import _findings, _tau_of  # noqa: F401
from .figures import (_fig_cylinder, _fig_front, _fig_marin, _fig_resolution, _fig_sensitivity, _fig_wedge_force,  # noqa: F401
                      _fig_wedge_probes, _fig_wedge_profiles, plan_mm_ratio)

#: issue 5 targets (at the seed study's resolution): (metric key, |value| limit, text)
TARGETS = [
    ("wedge30.cp_max_rel_error", 0.05, "cp_max within 5% of the similarity solution (worst of the 5 times)"),
    ("wedge45.cp_max_rel_error", 0.05, "cp_max within 5% of the similarity solution (worst of the 5 times)"),
    ("wedge30.zeta_at_cp_max_rel_error", 0.05, "position zeta of cp_max within 5% (worst time)"),
    ("wedge45.zeta_at_cp_max_err_over_root", 0.05,
     "position of cp_max: theory's maximum is at the apex (zeta ~ 0), so the absolute zeta error "
     "over zeta_spray_root, within 5% (worst time)"),
    ("wedge30.rms_cp_error_over_cpmax", 0.10, "RMS cp error over 0.1 < zeta/zeta_root < 0.9 under 10% of cp_max (worst time)"),
    ("wedge45.rms_cp_error_over_cpmax", 0.10, "RMS cp error over 0.1 < zeta/zeta_root < 0.9 under 10% of cp_max (worst time)"),
    ("wedge30.cs_rel_error", 0.10, "slamming coefficient within 10% of the similarity solution"),
    ("wedge45.cs_rel_error", 0.10, "slamming coefficient within 10% of the similarity solution"),
    ("dam_break_martin_moyce.front_max_rel_error", 0.05,
     "surge front within 5% of Martin & Moyce (1952) until it reaches the wall (worst of a = 2.25, 1.125 in)"),
]

RES_METRICS = M.RESOLUTION_METRICS
SENS_METRICS = ["cp_max_rel_error_abs_mean", "rms_cp_error_over_cpmax_mean", "cs_rel_error", "wetted_rel_error",
                "probe_s0.02.peak_cp_raw", "probe_s0.02.peak_cp_smoothed", "probe_s0.02.peak_rel_error",
                "probe_s0.02.noise_over_cpmax", "probe_s0.09.noise_over_cpmax"]





# -- metric collection -----------------------------------------------------------------------------
def collect(plan, records, log=print):
    """Flat metrics {case.metric: value} and the data the figures need."""
    flat, detail, problems = {}, {"wedge": {}, "res": {}, "sens": {}, "marin": {}, "mm": {}}, []
    theories = {}
    for beta in sorted({*plan.wedge_main, *plan.wedge_res, plan.sens_deadrise}):
        th = M.wedge_theory(beta)
        theories[beta] = th
        p = f"theory_wedge{beta:g}"
        for k in ("cp_max", "zeta_at_cp_max", "zeta_spray_root", "force_coefficient"):
            flat[f"{p}.{k}"] = th[k]
            flat[f"{p}.{k}_spread"] = th["spread"].get(k)
        flat[f"{p}.zeta_at_cp_max_solver"] = th["zeta_at_cp_max_solver"]
        flat[f"{p}.resolution"] = th["resolution"]

    def wedge(key, beta):
        if key not in detail["wedge"]:
            detail["wedge"][key] = _run_metrics(plan, records, key,
                                                lambda case, run_dir: M.wedge_metrics(case, run_dir, theories[beta]),
                                                problems, log)
        return detail["wedge"][key]

    for beta, key in plan.wedge_main.items():
        w = wedge(key, beta)
        if w:
            for k, v in w["metrics"].items():
                flat[f"wedge{beta:g}.{k}"] = v
    from .options import collect_candidates

    collect_candidates(plan, flat, wedge, SENS_METRICS)
    from .checks import collect_checks
    from .ladder import collect_ladder

    collect_ladder(plan, records, flat, wedge)
    collect_checks(plan, records, flat, problems, wedge,
                   lambda key, fn: _run_metrics(plan, records, key, fn, problems, log))
    for beta, items in plan.wedge_res.items():
        p = f"wedge{beta:g}_res"
        dxs = [dx for dx, _ in items]
        for dx, key in items:
            w = wedge(key, beta)
            for k in RES_METRICS:
                flat[f"{p}.dx{_dx_tag(dx)}.{k}"] = w["metrics"].get(k) if w else None
        for k in RES_METRICS:
            o = M.convergence_order(dxs, [flat[f"{p}.dx{_dx_tag(dx)}.{k}"] for dx in dxs])
            flat[f"{p}.{k}.order_fit"] = o["order_fit"]
            flat[f"{p}.{k}.order_richardson"] = o["order_richardson"]
        detail["res"][beta] = items
    p = f"wedge{plan.sens_deadrise:g}_sens"
    for label, key, tag in plan.wedge_sens:
        w = wedge(key, plan.sens_deadrise)
        for k in SENS_METRICS:
            flat[f"{p}.{tag}.{k}"] = w["metrics"].get(k) if w else None
    for group, items, fn, name in (("marin", plan.marin, DM.marin_metrics, "dam_break_marin"),
                                    ("mm", plan.martin_moyce, DM.front_metrics, "dam_break_martin_moyce")):
        for dx, key in items:
            r = _run_metrics(plan, records, key, fn, problems,
                             partial_csv="gauges.csv" if group == "marin" else None)
            if r is None:
                continue
            detail[group][key] = r
            r["metrics"]["out_particles"] = (records[key].get("summary") or {}).get("out_particles")
            for k, v in r["metrics"].items():
                flat[f"{name}_dx{_dx_tag(dx)}.{k}"] = v
        if items and items[-1][1] in detail[group]:  # finest resolution: the headline
            for k, v in detail[group][items[-1][1]]["metrics"].items():
                flat[f"{name}.{k}"] = v
    flat["dam_break_martin_moyce.reference_mps_vs_experiment_gap"] = DM.reference_front_gap()
    for label, key, tag in plan.mm_sens:
        r = _run_metrics(plan, records, key, DM.front_metrics, problems)
        if r is None:
            continue
        r = r["metrics"]
        for k in ("front_max_rel_error", "front_rms_rel_error", "front_ko_mps.max_rel_error"):
            flat[f"dam_break_sens.{tag}.{k}"] = r.get(k)
    from ..cases.section_entry import cylinder_cs_metrics

    detail["cylinder"] = {}
    for dx, key in plan.cylinder:
        r = _run_metrics(plan, records, key, cylinder_cs_metrics, problems)
        if r is None:
            continue
        detail["cylinder"][key] = r
        for k, v in r.items():
            flat[f"cylinder_dx{_dx_tag(dx)}.{k}"] = v
    if plan.cylinder and plan.cylinder[-1][1] in detail["cylinder"]:
        for k, v in detail["cylinder"][plan.cylinder[-1][1]].items():
            flat[f"cylinder.{k}"] = v
    from .drop import drop_metrics

    detail["drop"] = {}
    for dx, key in plan.drop:
        cf = theories[30.0]["force_coefficient"] if 30.0 in theories else None
        r = _run_metrics(plan, records, key, lambda case, run_dir: drop_metrics(case, run_dir, cf), problems, log)
        detail["drop"][key] = r
        for k, v in (r or {}).get("metrics", {}).items():
            flat[f"drop30_dx{_dx_tag(dx)}.{k}"] = v
    if plan.drop and detail["drop"].get(plan.drop[-1][1]):
        for k, v in detail["drop"][plan.drop[-1][1]]["metrics"].items():
            flat[f"drop30.{k}"] = v
    from .asymmetric import collect_asymmetric

    collect_asymmetric(plan, records, flat, detail, lambda key, fn: _run_metrics(plan, records, key, fn, problems, log))
    for key, r in records.items():
        s = r.get("summary") or {}
        flat[f"run.{key}.wall_time_s"] = _run_wall(s)
        flat[f"run.{key}.particles"] = s.get("particles")
        flat[f"run.{key}.steps"] = s.get("steps")
        flat[f"run.{key}.c0"] = s.get("c0")
        flat[f"run.{key}.dx"] = plan.runs[key].case.dx
        flat[f"run.{key}.t_end"] = plan.runs[key].case.t_end
    return flat, detail, theories, problems


# -- the report ----------------------------------------------------------------------------------
def _status(v, limit):
    if v is None:
        return "n/a (no value)"
    return "PASS" if abs(v) <= limit else "FAIL"


def write_report(out, plan, records, *, pipeline_wall_s: float, log=print) -> dict:
    out = Path(out)
    fig_dir = out / "figures"
    fig_dir.mkdir(parents=True, exist_ok=True)
    from ..report import style  # noqa: F401  (Agg backend)

    flat, detail, theories, problems = collect(plan, records, log=log)
    figures = {}

    def fig(name, fn):
        try:
            p = fn()
            if p is not None:
                figures[name] = os.path.relpath(p, out)
        except Exception as exc:
            problems.append(f"figure {name} failed: {exc}")
            log(traceback.format_exc())

    for beta, key in plan.wedge_main.items():
        w = detail["wedge"].get(key)
        if w:
            w["run_dir"] = records[key]["run_dir"]
            case = _case(plan, key)
            fig(f"wedge{beta:g}_cp", lambda: _fig_wedge_profiles(fig_dir, beta, case, w, theories[beta]))
            fig(f"wedge{beta:g}_probes", lambda: _fig_wedge_probes(fig_dir, beta, case, w))
            fig(f"wedge{beta:g}_force", lambda: _fig_wedge_force(fig_dir, beta, case, records[key]["run_dir"],
                                                               theories[beta], w["tau_window"]))
    for beta, items in plan.wedge_res.items():
        fig(f"wedge{beta:g}_res", lambda: _fig_resolution(fig_dir, beta, items, flat))
    fig("sensitivity", lambda: _fig_sensitivity(fig_dir, plan, detail, theories[plan.sens_deadrise]))
    from .ladder import fig_ladder_probes

    from .checks import fig_penetration_scaling, fig_root_region

    for beta in sorted({b for _, _, keys in plan.ladder for b in keys}):
        fig(f"ladder_probes{beta:g}", lambda: fig_ladder_probes(fig_dir, plan, detail, beta, records))
        fig(f"root_region{beta:g}", lambda: fig_root_region(fig_dir, plan, records, theories, beta))
        fig(f"penetration{beta:g}", lambda: fig_penetration_scaling(fig_dir, plan, records, theories, beta))
    fig("marin", lambda: _fig_marin(fig_dir, plan, detail))
    fig("front", lambda: _fig_front(fig_dir, plan, detail))
    fig("cylinder", lambda: _fig_cylinder(fig_dir, plan, records))
    from .drop import fig_drop

    fig("drop", lambda: fig_drop(fig_dir, plan, detail["drop"]))
    from .asymmetric_report import asymmetric_figures

    asymmetric_figures(fig, fig_dir, plan, detail)

    version = code_version()
    now = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
    run_wall = sum(_run_wall(r.get("summary") or {}) or 0.0 for r in records.values())
    meta = {
        "mode": plan.mode, "created_utc": now, "code_version": version,
        "pipeline_wall_s": pipeline_wall_s, "sum_of_run_wall_s": run_wall,
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "python": platform.python_version(),
                    "numba_threads": os.environ.get("NUMBA_NUM_THREADS")},
        "resolutions": MODES[plan.mode],
        "wedge_times": {"fractions_of_wagner_knuckle_time": list(WEDGE_FRACTIONS),
                        "snapshots_per_time": 2 * WEDGE_AVG_HALF + 1, "snapshot_spacing_over_tau": WEDGE_AVG_SPACING},
        "problems": problems,
    }
    target_rows = []
    targets_json = {}
    for key, limit, text in TARGETS:
        v = flat.get(key)
        st = _status(v, limit)
        targets_json[key] = {"value": v, "limit_abs": limit, "status": st, "target": text}
        target_rows.append([key, _pct(v), f"|x| <= {100 * limit:g}%", st, text])

    from .ladder import target_rows as pressure_target_rows

    angles = sorted({b for _, _, keys in plan.ladder for b in keys})
    pressure_rows, pressure_json = pressure_target_rows(flat, angles, _status)
    targets_json.update(pressure_json)
    doc = build_doc(plan, records, flat, theories, figures, target_rows, meta, pressure_rows=pressure_rows)
    atomic_write_text(out / "report.md", doc.markdown())
    atomic_write_text(out / "report.html", doc.html(f"slamsph validation ({plan.mode})"))
    atomic_write_json(out / "metrics.json", {"meta": meta, "targets": targets_json, "metrics": flat})
    log(f"[validate] wrote {out / 'report.md'}, {out / 'report.html'}, {out / 'metrics.json'}")
    return {"metrics": flat, "targets": targets_json, "meta": meta, "problems": problems}


def _sens_format(metric):
    """Cell format of a sensitivity metric: peak cp values as they are, errors as percentages."""
    return (lambda x: x) if "peak_cp_raw" in metric or "peak_cp_smoothed" in metric else _pct


def build_doc(plan, records, flat, theories, figures, target_rows, meta, *, pressure_rows=None) -> Doc:
    d = Doc()
    quick = plan.mode == "quick"
    v = meta["code_version"]
    d.h(1, f"slamsph validation report ({plan.mode})")
    d.ul([
        f"command: slamsph validate{' --quick' if quick else ''} --out <DIR>",
        f"created (UTC): {meta['created_utc']}",
        f"code (when this report was written; each run's own commits are in the runs table): "
        f"slamsph {v['slamsph']}, git {v['git_branch']} {v['git_commit']}"
        + (" (uncommitted changes in tracked files)" if v["git_dirty"] else ""),
        f"machine: {meta['machine']['cpus']} CPUs, {meta['machine']['platform']}, Python {meta['machine']['python']}, "
        f"NUMBA_NUM_THREADS = {meta['machine']['numba_threads']}",
        f"pipeline wall time (this invocation, resumed runs count 0): {meta['pipeline_wall_s']:.0f} s; "
        f"sum of the runs' own wall times: {meta['sum_of_run_wall_s']:.0f} s (all sessions of a resumed run "
        f"where its checkpoints recorded them; the runs table marks those known for the last session only)",
    ])
    if quick:
        d.p("QUICK MODE: every run is far coarser than the seed study (see the run table). The targets of issue 5 "
            "apply at the seed's resolution; the pass/fail marks below are shown for the coarse runs only to "
            "exercise the pipeline and are not expected to pass.")
    if meta["problems"]:
        d.h(3, "Problems")
        d.ul(meta["problems"])

    findings = _findings(plan, flat, theories, records)
    if findings:
        d.h(2, "Findings")
        d.ul(findings)

    d.h(2, "Targets (issue 5)")
    d.p("Value = signed error; a target holds if |value| <= limit. Wedge values are the worst of the five "
        "comparison times (the mean over the times is in the wedge tables). References: " + SOURCES["similarity"]
        + "; " + SOURCES["martin_moyce"] + ".")
    d.table(["metric", "value", "target", "status", "what"], target_rows)

    d.h(2, "Reference values of the similarity solution")
    rows = []
    for beta, th in theories.items():
        rows.append([f"{beta:g}", th["cp_max"], th["zeta_at_cp_max"], th["zeta_at_cp_max_solver"],
                     th["zeta_spray_root"], th["force_coefficient"],
                     _pct(th["spread"]["cp_max"]), _pct(th["spread"]["zeta_spray_root"]),
                     _pct(th["spread"]["force_coefficient"]), "yes" if th["apex_maximum"] else "no"])
    first = theories[next(iter(theories))]
    d.p(f"slamsph.theory.similarity ({first['method_version']}) at resolution {first['resolution']:g}; "
        f"spread = (max - min) over resolutions {first['spread_resolutions']} relative to the value used: "
        "an upper bound of the theory's own discretisation error. The height zeta of cp_max compared with is "
        "the published one where there is one (" + "; ".join(
            f"{b:g} deg: {th['zeta_at_cp_max_source']}" for b, th in theories.items()) + "). The spray root is "
        "the turnover point of the free surface (where it is normal to the body; slamsph.theory.similarity). "
        "For 45 deg the maximum of cp is at the apex (stagnation of the relative flow).")
    d.table(["deadrise", "cp_max", "zeta_at_cp_max (compared)", "zeta_at_cp_max (solver)", "zeta_spray_root",
             "force coeff. F/(rho V^3 tau)", "spread cp_max", "spread zeta_root", "spread force",
             "apex maximum"], rows)

    d.h(2, "Wedge entry (seed study section 3)")
    d.p("Half domain with a mirror plane at the centre line (the same result as the full domain: "
        "tests/cases/test_wedge.py), V = 2 m/s, apex 1 cm above the water at t = 0. The cp profile at each of "
        f"five times ({', '.join(f'{100 * f:.0f}%' for f in WEDGE_FRACTIONS)} of the time at which Wagner's "
        "spray root (pi/2) V tau reaches the knuckle) is the average in zeta = z/(V tau) of "
        f"{2 * WEDGE_AVG_HALF + 1} snapshots {100 * WEDGE_AVG_SPACING:g}% of tau apart (rounded to 0.1 ms), "
        "to take out the particle noise of the dynamic boundary. cp is the total SPH pressure (with its "
        "hydrostatic part) over 0.5 rho V^2; the theory has no gravity. Probe histories are compared after a "
        "centred 1 ms moving average; the noise metric is the standard deviation of the raw cp around that "
        "average over the wetted time, over the theory's cp_max.")
    for beta, key in plan.wedge_main.items():
        case = _case(plan, key)
        p = f"wedge{beta:g}"
        d.h(3, f"{beta:g} deg, dx = {case.dx * 1000:g} mm ({(records[key].get('summary') or {}).get('particles', '?')} particles)")
        if f"{p}.cs" not in flat:
            d.p("no metrics (run missing or failed)")
            continue
        rows = []
        for k in range(len(WEDGE_FRACTIONS)):
            q = f"{p}.t{k + 1}"
            rows.append([k + 1, _tau_of(plan, beta, k), flat.get(f"{q}.cp_max"), _pct(flat.get(f"{q}.cp_max_rel_error")),
                         flat.get(f"{q}.zeta_at_cp_max"), _pct(flat.get(f"{q}.zeta_at_cp_max_err_over_root")),
                         _pct(flat.get(f"{q}.rms_cp_error_over_cpmax"))])
        rows.append(["mean", "", "", _pct(flat.get(f"{p}.cp_max_rel_error_mean")), "",
                     _pct(flat.get(f"{p}.zeta_at_cp_max_err_over_root_mean")),
                     _pct(flat.get(f"{p}.rms_cp_error_over_cpmax_mean"))])
        d.table(["time", "tau (ms)", "cp_max SPH", "cp_max error", "zeta at cp_max SPH",
                 "zeta error / zeta_root", "RMS cp error / cp_max"], rows)
        extra = [["slamming coefficient Cs (boundary force, fit over the comparison span)", flat.get(f"{p}.cs"),
                  theories[beta]["force_coefficient"], _pct(flat.get(f"{p}.cs_rel_error"))],
                 ["Cs from the integrated face pressure", flat.get(f"{p}.cs_pressure"),
                  theories[beta]["force_coefficient"], _pct(flat.get(f"{p}.cs_pressure_rel_error"))],
                 ["spray root z/(V tau) (turnover point of the free surface), mean over the span",
                  flat.get(f"{p}.zeta_root"), theories[beta]["zeta_spray_root"],
                  _pct(flat.get(f"{p}.wetted_rel_error"))],
                 ["  same against Wagner pi/2", flat.get(f"{p}.zeta_root"), 0.5 * math.pi,
                  _pct(flat.get(f"{p}.wetted_rel_error_wagner"))],
                 ["  root by thickness (the first point up the face where the water is thinner than "
                  "root_thickness)", flat.get(f"{p}.zeta_root_thickness"), theories[beta]["zeta_spray_root"],
                  _pct(flat.get(f"{p}.wetted_rel_error_thickness"))]]
        if flat.get(f"{p}.zeta_at_cp_max_rel_error") is not None:
            extra.append(["zeta at cp_max, relative error (worst time)", "", theories[beta]["zeta_at_cp_max"],
                          _pct(flat.get(f"{p}.zeta_at_cp_max_rel_error"))])
        if flat.get(f"{p}.cp_apex_rel_error") is not None:
            extra.append(["mean cp over 0 < zeta < 0.15 zeta_root (apex maximum), worst time", "", "",
                          _pct(flat.get(f"{p}.cp_apex_rel_error"))])
        d.table(["quantity", "SPH", "theory", "error"], extra)
        rows = []
        for s in case.probes_s:
            q = f"{p}.probe_s{s:g}"
            rows.append([f"{s * 100:g} cm", flat.get(f"{q}.peak_cp_raw"), flat.get(f"{q}.peak_cp_smoothed"),
                         flat.get(f"{q}.peak_cp_theory"), _pct(flat.get(f"{q}.peak_rel_error")),
                         _pct(flat.get(f"{q}.rms_error_over_cpmax")), _pct(flat.get(f"{q}.noise_over_cpmax"))])
        d.table(["probe", "peak cp raw", "peak cp 1 ms avg", "theory peak", "peak error (avg)",
                 "RMS error / cp_max (zeta <= 0.9 zeta_root)", "noise / cp_max"], rows)
        for name in (f"wedge{beta:g}_cp", f"wedge{beta:g}_probes", f"wedge{beta:g}_force"):
            if name in figures:
                d.img(figures[name], name.replace("_", " "))
    d.p("For scale (issue 5): DualSPHysics 5.4 on the 30 deg case at dx = 2 mm: the 2 cm probe swings by about "
        "+-5 in cp between saves 1 ms apart; peak cp 13.0 raw, 8.6 after a 1 ms moving average; cp profile at "
        "t = 0.0167 s peaks near 7 at z/(V tau) = 1.0-1.2 and goes negative in the jet.")

    d.h(2, "Resolution study of the wedge")
    for beta, items in plan.wedge_res.items():
        p = f"wedge{beta:g}_res"
        header = ["metric"] + [f"dx = {dx * 1000:g} mm" for dx, _ in items] + ["order (fit of log|e|)",
                                                                              "order (Richardson)"]
        rows = []
        for k in RES_METRICS:
            rows.append([k] + [_pct(flat.get(f"{p}.dx{_dx_tag(dx)}.{k}")) for dx, _ in items]
                        + [flat.get(f"{p}.{k}.order_fit"), flat.get(f"{p}.{k}.order_richardson")])
        rows.append(["particles"] + [(records[key].get("summary") or {}).get("particles") for _, key in items] + ["", ""])
        d.h(3, f"{beta:g} deg")
        d.table(header, rows)
        if f"wedge{beta:g}_res" in figures:
            d.img(figures[f"wedge{beta:g}_res"], f"wedge {beta:g} deg resolution study")
    d.p("order (fit): slope of log|error against theory| over log dx; order (Richardson): "
        "log(|e1 - e2| / |e2 - e3|) / log 2 from the three values alone (n/a when the differences do not shrink). "
        "An error that does not fall with dx, or changes sign, has no meaningful order.")

    from .checks import checks_section
    from .ladder import ladder_section

    ladder_section(d, plan, flat, records, figures, pressure_rows)
    checks_section(d, plan, flat, records, figures)

    d.h(2, f"Scheme options: sensitivity of the wedge ({plan.sens_deadrise:g} deg) and dam-break metrics")
    header = ["metric"] + [label for label, _, _ in plan.wedge_sens]
    rows = []
    p = f"wedge{plan.sens_deadrise:g}_sens"
    for k in SENS_METRICS:
        fmt = _sens_format(k)
        rows.append([k] + [fmt(flat.get(f"{p}.{tag}.{k}")) for _, _, tag in plan.wedge_sens])
    for k in ("front_max_rel_error", "front_rms_rel_error", "front_ko_mps.max_rel_error"):
        by_tag = {tag: flat.get(f"dam_break_sens.{tag}.{k}") for _, _, tag in plan.mm_sens}
        rows.append([f"dam break: {k}"] + [_pct(by_tag.get(tag)) for _, _, tag in plan.wedge_sens])
    d.table(header, rows)
    d.p("The dam-break rows are the Martin & Moyce surge front (error against Martin & Moyce 1952, and "
        "against Koshizuka & Oka's MPS) with the same scheme options, at the coarser Martin & Moyce "
        "resolution of this mode; the c0 x 2 column doubles that case's own c0.")
    if "sensitivity" in figures:
        d.img(figures["sensitivity"], "sensitivity study")
    from .options import candidate_section

    candidate_section(d, plan, flat, SENS_METRICS,
                      _sens_format)

    dam_break_section(d, plan, records, flat, figures)

    d.h(2, "Cylinder entry (issue 9)")
    tank = plan.runs[plan.cylinder[0][1]].case if plan.cylinder else None
    d.p("Circular cylinder, D = 0.2 m, entering calm water at a constant 2 m/s (half domain with a mirror plane"
        + (f", in a tank {tank.tank_width:g} m wide and {tank.depth:g} m deep, where the impact's acoustic echo "
           "comes back after the window: validation.plan.echo_free_half_width" if tank else "") + "). "
        "Cs = F / (0.5 rho V^2 D), the force averaged over 1 ms, against the empirical fit of Campbell & Weynberg "
        "(1980), Wolfson Unit Report 440 (as quoted in DNV-RP-C205 sec. 8.3), over s/D in [0.05, 0.4], and "
        "against the modified Logvinovich model (Korobkin 2004, Eur. J. Appl. Math. 15: a 2D potential-flow model, "
        "slamsph.theory.cylinder.mlm) over s/D in [0.05, 0.15], short of where Wagner's contact nears the "
        "equator and the model ends; von Karman (1929, NACA TN 321: pi at first contact) and Wagner (1932, "
        "ZAMM 12: 2 pi) are the first-instant limits, drawn in the figure. The runs have no gravity: both "
        "references are of the hydrodynamic force alone (the buoyancy of the displaced water would add 0.07 to "
        "Cs at s/D = 0.15 and 0.29 at 0.4). No target was set for this case: the numbers are reported.")
    rows = []
    for dx, key in plan.cylinder:
        q = f"cylinder_dx{_dx_tag(dx)}"
        rows.append([f"{dx * 1000:g} mm", (records[key].get("summary") or {}).get("particles"),
                     flat.get(f"{q}.cs_mean_window"), _pct(flat.get(f"{q}.cs_cw_mean_rel_error")),
                     _pct(flat.get(f"{q}.cs_cw_rms_rel_error")), _pct(flat.get(f"{q}.cs_mlm_mean_rel_error")),
                     _pct(flat.get(f"{q}.cs_mlm_rms_rel_error"))])
    d.table(["dx", "particles", "mean Cs in the window", "mean rel. error vs C&W", "RMS rel. error vs C&W",
             "mean rel. error vs MLM", "RMS rel. error vs MLM"], rows)
    if "cylinder" in figures:
        d.img(figures["cylinder"], "cylinder slamming coefficient")

    from .drop import drop_section

    drop_section(d, plan, records, flat, figures)
    from .asymmetric_report import asymmetric_section

    asymmetric_section(d, plan, flat, figures)

    d.h(2, "Runs")
    rows = []
    for key, r in records.items():
        s = r.get("summary") or {}
        c = plan.runs[key].case
        rows.append([key, r["label"], s.get("particles"), s.get("steps"), c.dx, c.t_end, s.get("c0"),
                     c.scheme.density_filter, c.scheme.diffusion, _run_wall_text(s), s.get("threads"),
                     s.get("status", r.get("error", "missing")), "resumed" if r.get("resumed") else "run now",
                     _run_code_text(s)])
    d.table(["key", "run", "particles", "steps", "dx (m)", "t_end (s)", "c0 (m/s)", "density filter", "diffusion",
             "wall (s)", "threads", "status", "", "code (per session)"], rows)
    d.h(3, "Configuration of every run (config.toml)")
    for key, r in records.items():
        p = Path(r["run_dir"]) / "config.toml"
        if p.exists():
            d.p(f"{key} ({r['run_dir']}):")
            d.code(p.read_text(encoding="utf-8"))
    return d
