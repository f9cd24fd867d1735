"""Wedge-entry plots: probe pressures, cp distributions against theory, free surface, force
and wetted length. Theory curves: Wagner (1932) and Zhao, Faltinsen & Aarsnes (1996) from
``slamsph.theory.wagner``; the similarity solution (Dobrovol'skaya 1969; Zhao & Faltinsen 1993)
from ``slamsph.theory.similarity`` where it can be computed."""

from __future__ import annotations

import glob
import math
import warnings
from pathlib import Path

import numpy as np

from ..io.files import read_csv
from ..theory import wagner
from .style import new_figure, save


def _similarity(deadrise):
    """The similarity solution at its default (converged) resolution, or None out of its range."""
    from ..theory import similarity

    lo, hi = similarity.DEADRISE_RANGE
    if not lo <= deadrise <= hi:
        return None
    try:
        return similarity.solve(deadrise)
    except Exception as exc:  # theory is optional for the plots: say so, don't fail the run
        warnings.warn(f"similarity solution unavailable for deadrise {deadrise}: {exc}")
        return None


def _wagner(deadrise):
    return wagner.wedge(deadrise)


def run_title(case) -> str:
    """What every wedge plot's title says about the run: deadrise, speed (or the free fall), dx."""
    how = (f"free fall M = {case.mass:g} kg/m, V0 = {case.velocity:g} m/s" if _free(case)
           else f"V = {case.velocity:g} m/s")
    half = ", half domain" if getattr(case, "symmetric", False) else ""
    return f"wedge {case.deadrise:g} deg, {how}, dx = {case.dx * 1e3:g} mm{half}"


def knuckle_times(case, run_dir: Path, sim_sol) -> dict:
    """t at which each theory's spray root reaches the knuckle (the chine), after which the
    theories of an infinite wedge no longer hold: {"Wagner": t, "similarity": t} (the second
    without a similarity solution left out; None when not reached in the run)."""
    roots = {"Wagner": 0.5 * math.pi}
    if sim_sol is not None:
        roots["similarity"] = sim_sol.zeta_spray_root
    m = _motion(run_dir)
    out = {}
    for name, zeta in roots.items():
        pen_k = case.wedge_height / zeta  # penetration at which z_root = zeta pen reaches the knuckle
        if m is not None and m["t"].size > 1:
            past = np.nonzero(m["penetration"] >= pen_k)[0]
            out[name] = float(m["t"][past[0]]) if past.size else None
        else:
            out[name] = case.impact_time() + pen_k / case.velocity
    return out


def _until(t, y, t_end):
    """y with NaN after t_end (a theory curve ended at its knuckle time)."""
    y = np.array(y, float)
    if t_end is not None:
        y[np.asarray(t) > t_end] = np.nan
    return y


def _free(case) -> bool:
    return getattr(case, "motion", "imposed") == "free"


def _motion(run_dir: Path):
    path = run_dir / "motion.csv"
    return read_csv(path) if path.exists() else None


def _quasi_steady_scale(case, run_dir: Path, t):
    """(rho V(t)^2 pen(t), pen(t)) at the times t: rho V^3 tau and V tau for a constant speed;
    the quasi-steady scaling of the similarity force and spray root for a varying one."""
    m = _motion(run_dir)
    if m is None or m["t"].size < 2:
        tau = np.clip(t - case.impact_time(), 0, None)
        return case.scheme.rho0 * case.velocity ** 3 * tau, case.velocity * tau
    pen = np.clip(np.interp(t, m["t"], m["penetration"]), 0, None)
    v = np.interp(t, m["t"], m["V"])
    return case.scheme.rho0 * v * v * pen, pen


def cp_plots(case, run_dir: Path, sim_sol) -> list[Path]:
    out = []
    files = sorted(glob.glob(str(run_dir / "pressure_distribution_t*.csv")))
    if not files:
        return out
    fig, ax = new_figure(7.5, 5)
    zeta = np.linspace(0.02, 1.6, 300)
    w = _wagner(case.deadrise)
    colors = ["C0", "C1", "C2", "C3", "C4", "C5", "C6"]
    for k, f in enumerate(files):
        d = read_csv(f)
        t = float(Path(f).stem.split("_t")[-1])
        ax.plot(d["z_over_Vtau"], d["cp"], "o-", ms=3, lw=1, color=colors[k % len(colors)],
                label=f"slamsph t = {t:.4f} s (tau = {case.tau(t) * 1e3:.1f} ms)")
    if sim_sol is not None:
        zz = np.linspace(0.0, sim_sol.zeta_cut, 600)
        ax.plot(zz, sim_sol.cp(zz), "k-", lw=2, label="similarity solution (slamsph.theory.similarity)")
    ax.plot(zeta, w.cp(zeta, model="zfa"), "k--", lw=1,
            label="Wagner + quadratic term (Zhao, Faltinsen & Aarsnes 1996)")
    ax.plot(zeta, w.cp(zeta, model="wagner"), ":", color="gray", lw=1, label="Wagner (1932) first order")
    ax.set_xlabel("z / (V tau)   (height above the apex over penetration)")
    ax.set_ylabel("cp = p / (0.5 rho V^2)")
    ax.set_xlim(0, 2.0)
    top = 1.5 * (sim_sol.cp_max if sim_sol is not None else np.nanmax([np.nanmax(read_csv(f)["cp"]) for f in files]))
    ax.set_ylim(-1, top if np.isfinite(top) else 10)
    how = "; cp and z/(V tau) with the instantaneous V and penetration" if _free(case) else ""
    ax.set_title(f"Pressure along the face, {run_title(case)}{how}", fontsize=9)
    ax.legend(fontsize=7)
    out.append(save(fig, run_dir / "cp_distribution.png"))
    return out


def probe_plot(case, run_dir: Path, sim_sol) -> Path | None:
    d = read_csv(run_dir / "probes.csv")
    fig, ax = new_figure(7.5, 4.5)
    if _free(case):  # no constant speed to scale by: pressures in kPa
        return _kpa_probes(case, run_dir, d, fig, ax, [("", "-")], f"Probe pressures, {run_title(case)}")
    rho_v2 = 0.5 * case.scheme.rho0 * case.velocity ** 2
    t_knuckle = knuckle_times(case, run_dir, sim_sol).get("similarity")
    for k, s in enumerate(case.probes_s):
        col = f"p_s{s:g}"
        ax.plot(d["t"], d[col] / rho_v2, "-", lw=1, color=f"C{k}", label=f"slamsph probe s = {s * 100:g} cm")
        if sim_sol is not None:
            tau = d["tau"]
            with np.errstate(divide="ignore", invalid="ignore"):
                zeta = s * math.sin(case.beta) / (case.velocity * tau)
            cp = np.where(tau > 0, sim_sol.cp(np.where(tau > 0, zeta, 0.0)), np.nan)
            ax.plot(d["t"], _until(d["t"], cp, t_knuckle), "--", color=f"C{k}", lw=1.5,
                    label=f"similarity solution at s = {s * 100:g} cm")
    if t_knuckle is not None and d["t"].size and t_knuckle <= d["t"].max():
        ax.axvline(t_knuckle, color="r", ls=":", lw=0.8,
                   label=f"similarity: knuckle wetted, t = {t_knuckle:.4g} s (theory ends)")
    impact_line(ax, case, float(d["t"].max()) if d["t"].size else None)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("cp = p / (0.5 rho V^2)")
    ax.set_title(f"Probe pressures, {run_title(case)}", fontsize=9)
    ax.legend(fontsize=7)
    return save(fig, run_dir / "probes.png")


def impact_line(ax, case, t_max: float | None = None) -> None:
    """The impact's time, and the tank's acoustic echo's where it comes before ``t_max``."""
    t = case.impact_time()
    point = "apex" if hasattr(case, "deadrise") else "keel"
    ax.axvline(t, color="gray", lw=0.8, ls=":", label=f"impact: the {point} reaches the water (t = {t:.4g} s)")
    echo_line(ax, case, t_max)


def echo_line(ax, case, t_max: float | None, *, scale=None) -> None:
    """A dashed line where the tank's acoustic echo is back at the body
    (``EntryMotion.acoustic_echo_time``), if before ``t_max``; ``scale(t)`` maps the time to the
    axis (s/D for a section's Cs)."""
    t = case.acoustic_echo_time()
    if t_max is None or t >= t_max:
        return
    x = scale(t) if scale else t
    ax.axvline(x, color="m", lw=0.8, ls="--", label=f"the tank's acoustic echo back at the body (t = {t:.4g} s)")


def free_surface_plot(case, run_dir: Path) -> Path | None:
    files = sorted(glob.glob(str(run_dir / "free_surface_t*.csv")))
    if not files:
        return None
    files = files[::max(1, len(files) // 6)]  # at most about six times: readable
    fig, ax = new_figure(8, 4.5)
    m = _motion(run_dir)
    for k, f in enumerate(files):
        t = float(Path(f).stem.split("_t")[-1])
        d = read_csv(f)
        ax.plot(d["x"], d["y"], "-", color=f"C{k}", lw=1, label=f"free surface t = {t:.4f} s")
        apex, theta = None, None
        if m is not None and m["t"].size:  # where the body was (a full run also records x and roll)
            x = float(np.interp(t, m["t"], m["x_apex"])) if "x_apex" in m else case.x_centre
            apex = (x, float(np.interp(t, m["t"], m["y_apex"])))
            theta = math.radians(float(np.interp(t, m["t"], m["roll_deg"]))) if "roll_deg" in m else None
        right, left = case.faces(t, apex=apex, theta=theta)
        L = case.face_length
        ax.plot([left.x0 + L * left.tx, right.x0, right.x0 + L * right.tx],
                [left.y0 + L * left.ty, right.y0, right.y0 + L * right.ty], color=f"C{k}", lw=2, alpha=0.6)
        for s in case.probes_s:
            px, py = right.points(np.array([s]), 0.0)
            ax.plot(px, py, "x", color=f"C{k}", ms=6)
            ax.axhline(py[0], color="b", ls="--", lw=0.4) if s == case.probes_s[-1] and k == len(files) - 1 else None
    ax.set_xlim(case.x_centre - 1.5 * case.breadth, case.x_centre + 1.5 * case.breadth)
    ax.set_ylim(case.depth - 0.6 * case.breadth, case.depth + case.wedge_height + 0.3 * case.breadth)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(f"Free surface and wedge, {run_title(case)}\n(x: probes; dashed: last probe's height at the "
                 f"last time)", fontsize=9)
    ax.legend(fontsize=6, loc="upper right")
    return save(fig, run_dir / "free_surface.png")


def force_wetted_plot(case, run_dir: Path, sim_sol) -> Path | None:
    f = read_csv(run_dir / "force.csv")
    w = read_csv(run_dir / "wetted.csv")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(7.5, 7), sharex=True, constrained_layout=True)
    knuckle = knuckle_times(case, run_dir, sim_sol)
    ax = axes[0]
    ax.plot(f["t"], f["Fz"], "k-", lw=1, label="slamsph Fz (boundary particles)")
    ax.plot(f["t"], f["Fz_pressure"], "g-", lw=0.8, alpha=0.7, label="slamsph Fz (face pressure integrated)")
    rv3tau, vtau = _quasi_steady_scale(case, run_dir, f["t"])
    qs = " (quasi-steady: rho V(t)^2 pen(t))" if _free(case) else ""
    wg = _wagner(case.deadrise)
    ax.plot(f["t"], _until(f["t"], wg.force_coefficient("wagner") * rv3tau, knuckle["Wagner"]), "b--", lw=1,
            label="Wagner (1932)" + qs)
    if sim_sol is not None:
        ax.plot(f["t"], _until(f["t"], sim_sol.force_coefficient * rv3tau, knuckle["similarity"]), "r--", lw=1,
                label="similarity solution" + qs)
    ax.set_ylabel("Fz (N/m)")
    ax.set_title(f"Vertical force and spray root, {run_title(case)}", fontsize=9)
    ax = axes[1]
    if "z_turnover" in w:
        ax.plot(w["t"], w["z_turnover"], "k-", lw=1, label="slamsph spray root: turnover point of the free surface")
    ax.plot(w["t"], w["z_root"], "-", color="0.55", lw=0.8,
            label=f"slamsph root by thickness (water thinner than {case.root_thick * 1000:g} mm)")
    _, vtau_w = _quasi_steady_scale(case, run_dir, w["t"])
    ax.plot(w["t"], _until(w["t"], 0.5 * math.pi * vtau_w, knuckle["Wagner"]), "b--", lw=1,
            label="Wagner z_root = (pi/2) V tau" + (" (V tau = penetration)" if _free(case) else ""))
    if sim_sol is not None:
        ax.plot(w["t"], _until(w["t"], sim_sol.zeta_spray_root * vtau_w, knuckle["similarity"]), "r--", lw=1,
                label="similarity solution (turnover point)")
    ax.axhline(case.wedge_height, color="gray", lw=0.5, label=f"knuckle height {case.wedge_height * 100:.3g} cm")
    for ax in axes:
        for (name, t), colour in zip(knuckle.items(), ("b", "r")):
            if t is not None and t <= f["t"].max():
                ax.axvline(t, color=colour, ls=":", lw=0.8,
                           label=f"{name}: knuckle wetted, t = {t:.4g} s (theory ends)")
        echo_line(ax, case, float(f["t"].max()) if f["t"].size else None)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    axes[1].set_xlabel("t (s)")
    axes[1].set_ylabel("z_root (m above the apex)")
    return save(fig, run_dir / "force_wetted.png")


def motion_panels(case, m, columns: dict):
    """(fig, axes): the motion.csv columns {name: axis label} against t, one panel each, with the
    impact time marked."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(columns), 1, figsize=(7.5, 2.5 * len(columns)), sharex=True,
                             constrained_layout=True)
    for ax, (col, label) in zip(axes, columns.items()):
        ax.plot(m["t"], m[col], "k-", lw=1)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        impact_line(ax, case)
    axes[-1].set_xlabel("t (s)")
    return fig, axes


def motion_plot(case, run_dir: Path) -> Path | None:
    """Speed, acceleration (downward positive) and penetration of the wedge (free fall)."""
    m = _motion(run_dir)
    if m is None or m["t"].size < 2:
        return None
    fig, axes = motion_panels(case, m, {"V": "V (m/s, down +)", "a": "a (m/s^2, down +)",
                                        "penetration": "penetration (m)"})
    axes[1].axhline(case.scheme.gravity, color="b", ls="--", lw=0.8, label="g (free fall in air)")
    axes[1].legend(fontsize=7)
    what = f"{case.deadrise:g} deg wedge" if hasattr(case, "deadrise") else case.shape
    axes[0].set_title(f"Free fall of the {what}, M = {case.mass:g} kg/m, V0 = {case.velocity:g} m/s, "
                      f"dx = {case.dx * 1e3:g} mm", fontsize=9)
    return save(fig, run_dir / "motion.png")


def wedge_plots(case, run_dir) -> list[Path]:
    run_dir = Path(run_dir)
    sol = _similarity(case.deadrise)
    out = cp_plots(case, run_dir, sol)
    extra = [lambda: motion_plot(case, run_dir)] if _free(case) else []
    for fn in [lambda: probe_plot(case, run_dir, sol), lambda: free_surface_plot(case, run_dir),
               lambda: force_wetted_plot(case, run_dir, sol)] + extra:
        p = fn()
        if p is not None:
            out.append(p)
    return out


def _kpa_probes(case, run_dir, d, fig, ax, faces, title):
    """Probe pressures in kPa against t; ``faces``: (column prefix after 'p_', line style)."""
    for k, s in enumerate(case.probes_s):
        for prefix, st in faces:
            col = f"p_{prefix}s{s:g}"
            if col in d:
                ax.plot(d["t"], d[col] / 1e3, st, lw=1, color=f"C{k}",
                        label=f"slamsph probe {prefix.replace('_', ' face, ')}s = {s * 100:g} cm")
    impact_line(ax, case)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("p (kPa)")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=7)
    return save(fig, run_dir / "probes.png")
