"""Plots of a section entry: the slamming coefficient against s/D with the cylinder theories
(von Karman 1929, Wagner 1932, Campbell & Weynberg 1980: ``slamsph.theory.cylinder``), probe
pressures, and the motion of a free section."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..io.files import read_csv
from .style import new_figure, save
from .wedge import echo_line, impact_line


def run_title(case) -> str:
    """What every section plot's title says about the run: the section, speed (or the free
    fall), dx."""
    what = f"cylinder D = {case.breadth:g} m" if case.shape == "cylinder" else f"section {case.section.name}"
    how = (f"free fall M = {case.mass:g} kg/m, V0 = {case.velocity:g} m/s" if case.motion == "free"
           else f"V = {case.velocity:g} m/s")
    return f"{what}, {how}, dx = {case.dx * 1000:g} mm"


def _mlm_solid_depth(profile) -> float:
    """The keel depth (m) to which the model is drawn solid: the same share of its range as the
    cylinder's comparison (s/D to ``signals.CS_MLM_WINDOW[1]`` of its 0.18)."""
    from ..signals import CS_MLM_WINDOW
    from ..theory.cylinder import MLM_LAST_S_OVER_D

    return profile.last_depth * CS_MLM_WINDOW[1] / MLM_LAST_S_OVER_D


def mlm_curve(ax, profile, *, breadth: float) -> None:
    """Cs of the modified Logvinovich model (``theory.mlm``) of ``profile`` against s/D (D =
    ``breadth``): solid to ``_mlm_solid_depth``, dotted to the model's end, where the contact
    nears the profile's widest point and the force collapses."""
    from ..theory import mlm

    end = profile.last_depth / breadth
    s = np.linspace(1e-4 * end, end * (1 - 1e-4), 300)
    on = s <= _mlm_solid_depth(profile) / breadth
    cs = mlm.slamming_coefficient(profile, s, breadth)
    ax.plot(s[on], cs[on], "m-", lw=1.5, label="modified Logvinovich model (Korobkin 2004): 2D, no gravity")
    ax.plot(s[~on], cs[~on], "m:", lw=1, label="the model near its end (contact near the widest point)")


def cs_plot(case, run_dir: Path) -> Path | None:
    from ..signals import CS_WINDOW, smoothed_cs
    from ..theory import cylinder as cyl

    f = read_csv(run_dir / "force.csv")
    if f["t"].size < 3:
        return None
    fig, ax = new_figure(7.5, 4.8)
    ok = f["tau"] > 0
    ax.plot(f["s_over_D"][ok], f["Cs"][ok], "-", color="0.7", lw=0.6, label="slamsph Cs (every sample)")
    sd, cs = smoothed_cs(run_dir)
    ax.plot(sd, cs, "k-", lw=1.5, label="slamsph Cs, 1 ms moving average")
    profile = case.mlm_profile()
    if profile is not None:
        mlm_curve(ax, profile, breadth=case.breadth)
    if case.shape == "cylinder":
        s = np.linspace(0.0, max(0.5, float(np.nanmax(f["s_over_D"]))), 300)
        ax.plot(s, cyl.campbell_weynberg(s), "r--", lw=1.5, label="Campbell & Weynberg (1980) fit")
        if case.scheme.gravity > 0 and case.motion == "imposed":
            ax.plot(s, cyl.buoyancy_cs(s, diameter=2 * case.radius, speed=case.velocity, gravity=case.scheme.gravity),
                    "-", color="c", lw=1, label="buoyancy rho g A(s) as a Cs (in the run's force, not in the theories)")
        ax.plot(s, cyl.von_karman(s), "b:", lw=1.2, label="von Karman (1929): pi (1 - 2 s/D)")
        ax.axhline(2 * np.pi, color="g", ls="-.", lw=1, label="Wagner (1932): 2 pi (s -> 0)")
        ax.axvspan(*CS_WINDOW, color="y", alpha=0.12, label="window of the comparison")
    echo_line(ax, case, float(f["t"].max()), scale=lambda t: float(np.interp(t, f["t"], f["s_over_D"])))
    ax.set_xlim(0, None)
    ax.set_ylim(-1, 10)
    ax.set_xlabel("s / D   (keel penetration over breadth)")
    ax.set_ylabel("Cs = F / (0.5 rho V^2 D)")
    ax.set_title(f"Slamming coefficient, {run_title(case)}", fontsize=9)
    ax.legend(fontsize=7)
    return save(fig, run_dir / "slamming_coefficient.png")


def probe_plot(case, run_dir: Path) -> Path | None:
    d = read_csv(run_dir / "probes.csv")
    fig, ax = new_figure(7.5, 4.2)
    t = case.impact_time()
    t_max = float(d["t"].max()) if d["t"].size else None
    profile = case.mlm_profile()
    mlm_probes = profile is not None
    for k, s in enumerate(case.probes_s):
        ax.plot(d["t"], d[f"p_s{s:g}"] / 1e3, "-", lw=1, color=f"C{k}", label=f"probe s = {s * 100:g} cm from the keel")
        if mlm_probes:
            _mlm_probe_line(ax, case, profile, s, t_impact=t, t_end=t if t_max is None else t_max, color=f"C{k}")
    impact_line(ax, case, t_max)
    measured = np.array([np.nanmax(d[f"p_s{s:g}"], initial=0.0) for s in case.probes_s])
    if mlm_probes and measured.size and np.isfinite(measured).all() and measured.max() > 0:
        ax.set_ylim(top=1.3 * measured.max() / 1e3)   # the model's 1/sqrt(tau) at the keel's first contact
    ax.set_xlabel("t (s)")
    ax.set_ylabel("p (kPa)")
    ax.set_title(f"Probe pressures, {run_title(case)}", fontsize=9)
    ax.legend(fontsize=7)
    return save(fig, run_dir / "probes.png")


def _mlm_probe_line(ax, case, profile, s, *, t_impact, t_end, color) -> None:
    """The modified Logvinovich model's pressure at the probe s (m of arc from the keel) while it
    is positive, over the part of the model's range ``mlm_curve`` draws solid."""
    from ..theory import mlm

    x = float(case.section.at(np.array([s]))[0][0])
    if x > profile.x_max:
        return
    t_last = min(t_end, t_impact + _mlm_solid_depth(profile) / case.velocity)
    tt = np.linspace(t_impact, t_last, 600)
    p = mlm.probe_pressure(profile, x, tt - t_impact, speed=case.velocity, rho=case.scheme.rho0)
    ax.plot(tt, np.where(p >= 0, p, np.nan) / 1e3, "--", lw=1.2, color=color,
            label=f"s = {s * 100:g} cm: modified Logvinovich model (Korobkin 2004; 2D, no gravity; where positive)")


def section_plots(case, run_dir) -> list[Path]:
    run_dir = Path(run_dir)
    out = [p for p in (cs_plot(case, run_dir), probe_plot(case, run_dir)) if p is not None]
    if case.motion == "free":
        from .wedge import motion_plot

        p = motion_plot(case, run_dir)
        if p is not None:
            out.append(p)
    return out
