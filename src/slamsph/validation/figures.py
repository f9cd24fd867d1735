"""Figures of the validation report (matplotlib, Agg backend via ``slamsph.report.style``)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from . import dam_break_metrics as DM
from . import metrics as M
from .plan import WEDGE_FRACTIONS, _dx_tag

def _scheme_label(scheme) -> str:
    """A short name of a run's scheme for figure titles (the ladder's names, ``options``)."""
    from .options import scheme_label

    return scheme_label(scheme)


# -- figures -------------------------------------------------------------------------------------
def _fig_wedge_profiles(fig_dir, beta, case, w, th):
    import matplotlib.pyplot as plt

    n = len(w["times"])
    fig, axes = plt.subplots(1, n, figsize=(3.2 * n, 3.6), sharey=True, constrained_layout=True, squeeze=False)
    sol = th["solution"]
    zz = np.linspace(0, sol.zeta_cut, 400)
    zr = th["zeta_spray_root"]
    from .plan import wedge_time_groups

    groups = wedge_time_groups(beta, case.velocity, case.breadth, case.gap)
    for ax, m, cp, g in zip(axes[0], w["times"], w["profiles"], groups):
        for t in g["times"]:
            pth = M._snapshot_path(Path(w.get("run_dir", "")), t) if "run_dir" in w else None
            if pth is not None and pth.exists():
                from ..io.files import read_csv

                d = read_csv(pth)
                ax.plot(d["z_over_Vtau"], d["cp"], "-", color="0.6", lw=0.7,
                        label="slamsph, single snapshots (the metrics)" if t == g["times"][0] else None)
        ax.plot(M.ZETA_GRID, cp, "C0-", lw=1.5, alpha=0.8, label="their average in zeta (for the eye)")
        ax.plot(zz, sol.cp(zz), "k--", lw=1.5, label="similarity solution")
        ax.axvspan(0.1 * zr, 0.9 * zr, color="g", alpha=0.07, label="RMS band")
        ax.set_title(f"tau = {m['tau'] * 1e3:.1f} ms ({100 * m['fraction']:.0f}% of Wagner knuckle time)", fontsize=8)
        ax.set_xlabel("zeta = z/(V tau)")
        ax.set_xlim(0, 2.2)
        ax.grid(True, alpha=0.3)
    axes[0, 0].set_ylabel("cp = p/(0.5 rho V^2)")
    axes[0, 0].set_ylim(-1.5, 1.6 * th["cp_max"])
    axes[0, 0].legend(fontsize=6)
    fig.suptitle(f"wedge {beta:g} deg, V = {case.velocity:g} m/s, dx = {case.dx * 1000:g} mm, "
                 f"{_scheme_label(case.scheme)}: cp along the face, {len(groups[0]['times'])} snapshots "
                 "at each time (grey) and their average (blue)", fontsize=9)
    return _save(fig, fig_dir / f"wedge{beta:g}_cp_profiles.png")


def _fig_wedge_probes(fig_dir, beta, case, w):
    import matplotlib.pyplot as plt

    pr = w["probes"]
    fig, axes = plt.subplots(len(pr), 1, figsize=(7.5, 2.8 * len(pr)), constrained_layout=True, squeeze=False)
    for ax, (name, s) in zip(axes[:, 0], pr.items()):
        ax.plot(s["t"], s["cp_raw"], "-", color="0.7", lw=0.5, label="slamsph raw (every step)")
        ax.plot(s["t_wet"], s["cp_avg"], "C0-", lw=1.5, label="slamsph 1 ms moving average")
        ax.plot(s["t"], s["cp_theory"], "k--", lw=1.2, label="similarity solution at the probe's zeta")
        ax.set_ylabel(f"{name}: cp")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6)
    axes[-1, 0].set_xlabel("t (s)")
    fig.suptitle(f"wedge {beta:g} deg, dx = {case.dx * 1000:g} mm: probe pressure", fontsize=9)
    return _save(fig, fig_dir / f"wedge{beta:g}_probes.png")


def _fig_wedge_force(fig_dir, beta, case, run_dir, th, tau_window):
    import matplotlib.pyplot as plt

    from ..io.files import read_csv

    f = read_csv(Path(run_dir) / "force.csv")
    wt = read_csv(Path(run_dir) / "wetted.csv")
    fig, axes = plt.subplots(2, 1, figsize=(7.5, 6), sharex=True, constrained_layout=True)
    ax = axes[0]
    ax.plot(f["tau"] * 1e3, f["Cs"], "k-", lw=0.7, label="slamsph Cs = Fz/(rho V^3 tau)")
    with np.errstate(divide="ignore", invalid="ignore"):
        csp = f["Fz_pressure"] / (case.scheme.rho0 * case.velocity ** 3 * f["tau"])
    ax.plot(f["tau"] * 1e3, csp, "g-", lw=0.7, alpha=0.7, label="slamsph, integrated face pressure")
    ax.axhline(th["force_coefficient"], color="r", ls="--", label="similarity solution")
    for t in tau_window:
        ax.axvline(t * 1e3, color="gray", lw=0.5)
    ax.set_ylim(0, 2.5 * th["force_coefficient"])
    ax.set_ylabel("Cs")
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.3)
    ax = axes[1]
    if "z_turnover_over_Vtau" in wt:
        ax.plot(wt["tau"] * 1e3, wt["z_turnover_over_Vtau"], "k-", lw=0.9,
                label="slamsph spray root: turnover point of the free surface")
    ax.plot(wt["tau"] * 1e3, wt["z_root_over_Vtau"], "-", color="0.55", lw=0.7,
            label=f"slamsph root by thickness (water thinner than {case.root_thick * 1000:g} mm)")
    ax.axhline(th["zeta_spray_root"], color="r", ls="--", label="similarity solution (turnover point)")
    ax.axhline(0.5 * math.pi, color="b", ls=":", label="Wagner pi/2")
    for t in tau_window:
        ax.axvline(t * 1e3, color="gray", lw=0.5)
    ax.set_ylim(0, 2.5)
    ax.set_xlim(0, tau_window[1] * 1e3 * 1.1)
    ax.set_xlabel("tau (ms)")
    ax.set_ylabel("z_root / (V tau)")
    ax.legend(fontsize=7)
    ax.grid(True, alpha=0.3)
    fig.suptitle(f"wedge {beta:g} deg: slamming coefficient and wetted length (grey lines: comparison span)", fontsize=9)
    return _save(fig, fig_dir / f"wedge{beta:g}_force_wetted.png")


def _fig_resolution(fig_dir, beta, items, flat):
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5), constrained_layout=True)
    dxs = np.array([dx for dx, _ in items])
    from .report import RES_METRICS

    for k, name in enumerate(RES_METRICS):
        v = np.array([np.nan if flat.get(f"wedge{beta:g}_res.dx{_dx_tag(dx)}.{name}") is None
                      else abs(flat[f"wedge{beta:g}_res.dx{_dx_tag(dx)}.{name}"]) for dx in dxs])
        if np.any(np.isfinite(v)):
            ax.loglog(dxs * 1000, v, "o-", color=f"C{k}", label=name)
    x = dxs * 1000
    ax.loglog(x, 0.3 * (x / x[0]), "k:", lw=0.8, label="order 1")
    ax.loglog(x, 0.3 * (x / x[0]) ** 2, "k--", lw=0.8, label="order 2")
    ax.set_xlabel("dx (mm)")
    ax.set_ylabel("|error|")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=6)
    ax.set_title(f"wedge {beta:g} deg: resolution study")
    return _save(fig, fig_dir / f"wedge{beta:g}_resolution.png")


def _fig_sensitivity(fig_dir, plan, detail, th):
    import matplotlib.pyplot as plt

    if not any(detail["wedge"].get(key) for _, key, _ in plan.wedge_sens):
        return None
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    k_mid = len(WEDGE_FRACTIONS) // 2
    sol = th["solution"]
    for k, (label, key, _tag) in enumerate(plan.wedge_sens):
        w = detail["wedge"].get(key)
        if not w:
            continue
        axes[0].plot(M.ZETA_GRID, w["profiles"][k_mid], "-", color=f"C{k}", lw=1.2, label=label)
        s = w["probes"].get("probe_s0.02")
        if s is not None:
            axes[1].plot(s["t_wet"], s["cp_avg"], "-", color=f"C{k}", lw=1, label=label)
            if k == 0:
                axes[1].plot(s["t"], s["cp_theory"], "k--", lw=1.2, label="similarity solution")
    zz = np.linspace(0, sol.zeta_cut, 300)
    axes[0].plot(zz, sol.cp(zz), "k--", lw=1.5, label="similarity solution")
    axes[0].set_xlim(0, 2.2)
    axes[0].set_ylim(-1.5, 1.8 * th["cp_max"])
    axes[0].set_xlabel("zeta = z/(V tau)")
    axes[0].set_ylabel("cp (averaged in zeta)")
    axes[0].set_title(f"cp profile at {100 * WEDGE_FRACTIONS[k_mid]:.0f}% of the knuckle time", fontsize=9)
    axes[1].set_xlabel("t (s)")
    axes[1].set_ylabel("cp of the 2 cm probe, 1 ms average")
    for ax in axes:
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6)
    return _save(fig, fig_dir / f"wedge{plan.sens_deadrise:g}_sensitivity.png")


def _fig_marin(fig_dir, plan, detail):
    import matplotlib.pyplot as plt

    runs = [(dx, key) for dx, key in plan.marin if key in detail["marin"]]
    if not runs:
        return None
    names = list(detail["marin"][runs[0][1]]["series"])
    if not names:
        return None
    from .report import _case

    case = _case(plan, runs[0][1])
    H, g = case.column_height, case.scheme.gravity
    sc = math.sqrt(g / H)
    fig, axes = plt.subplots(len(names), 1, figsize=(8, 2.6 * len(names)), constrained_layout=True, squeeze=False)
    for ax, name in zip(axes[:, 0], names):
        s0 = detail["marin"][runs[0][1]]["series"][name]
        tw = s0["window"]
        sel = s0["t_exp"] <= tw * 1.4
        ax.plot(s0["t_exp"][sel] * sc, s0["h_exp"][sel] / H, "r.", ms=3, label="Kleefsman et al. (2005) experiment")
        for k, (dx, key) in enumerate(runs):
            s = detail["marin"][key]["series"][name]
            m = s["t"] <= tw * 1.4
            ax.plot(s["t"][m] * sc, s["h"][m] / H, "-", color=f"C{k}", lw=1, label=f"slamsph dx = {dx * 1000:g} mm")
        ax.axvline(tw * sc, color="g", lw=1, ls="--", label="end of comparable window")
        ax.set_ylabel(f"{name}: h/H")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=6)
    axes[-1, 0].set_xlabel("T = t sqrt(g/H)")
    fig.suptitle("MARIN dam break (no box): water heights", fontsize=9)
    return _save(fig, fig_dir / "dam_break_marin_gauges.png")


def _fig_front(fig_dir, plan, detail):
    import matplotlib.pyplot as plt

    runs = [(dx, key) for dx, key in plan.martin_moyce if key in detail["mm"]]
    if not runs:
        return None
    fig, ax = plt.subplots(figsize=(7, 4.5), constrained_layout=True)
    for mk, (key, load) in zip("os^v", DM.FRONT_REFS.items()):
        s = load()
        ax.plot(s.x, s.y, mk, mfc="none", label=s.source[:70])
    for k, (dx, key) in enumerate(runs):
        s = detail["mm"][key]["series"]
        m = s["T"] <= s["T_wall"]
        ax.plot(s["T"][m], s["Z"][m], "-", color=f"C{k}", lw=1.5, label=f"slamsph dx = a/{plan_mm_ratio(dx):.0f}")
    ax.set_xlim(0, 3.5)
    ax.set_ylim(0.8, 4.5)
    ax.set_xlabel("T = t sqrt(2 g / a)")
    ax.set_ylabel("Z = x_front / a")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=6)
    ax.set_title("Dam-break surge front until it reaches the wall (Z = 4)")
    return _save(fig, fig_dir / "dam_break_front.png")


def _fig_cylinder(fig_dir, plan, records):
    """Cs against s/D at every cylinder resolution, with the theories of slamsph.theory.cylinder."""
    from ..signals import CS_WINDOW, smoothed_cs
    from ..report.section import mlm_curve
    from ..report.style import new_figure
    from ..theory import cylinder as cyl

    done = [(dx, key, what, style) for items, what, style in ((plan.cylinder, "seed scheme", "--"),
                                                               (plan.cylinder_default, "default scheme", "-"))
            for dx, key in items if (records.get(key, {}).get("summary") or {}).get("status") == "completed"]
    if not done:
        return None
    fig, ax = new_figure(7.5, 4.8)
    colour = {dx: f"C{k}" for k, dx in enumerate(sorted({d for d, *_ in done}, reverse=True))}  # one a resolution
    for dx, key, what, style in done:
        sd, cs = smoothed_cs(Path(records[key]["run_dir"]))
        ax.plot(sd, cs, style, color=colour[dx], lw=1.3, label=f"slamsph, {what}, dx = {dx * 1000:g} mm (1 ms average)")
    s = np.linspace(0.0, 0.5, 300)
    ax.plot(s, cyl.campbell_weynberg(s), "k--", lw=1.5, label="Campbell & Weynberg (1980) fit")
    case = plan.runs[done[0][1]].case
    mlm_curve(ax, case.mlm_profile(), breadth=case.breadth)
    ax.plot(s, cyl.von_karman(s), "b:", lw=1.2, label="von Karman (1929)")
    ax.axhline(2 * math.pi, color="g", ls="-.", lw=1, label="Wagner (1932), s -> 0")
    ax.axvspan(*CS_WINDOW, color="y", alpha=0.12, label="compared with Campbell & Weynberg")
    ax.set_xlim(0, 0.5)
    ax.set_ylim(-1, 10)
    ax.set_xlabel("s / D")
    ax.set_ylabel("Cs = F / (0.5 rho V^2 D)")
    ax.set_title("Cylinder entry at 2 m/s, D = 0.2 m, without gravity")
    ax.legend(fontsize=7)
    return _save(fig, fig_dir / "cylinder_cs.png")


def plan_mm_ratio(dx):
    from .plan import MM_A

    return MM_A / dx


def _save(fig, path):
    from ..report.style import save

    return save(fig, path)
