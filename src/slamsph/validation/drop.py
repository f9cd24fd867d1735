"""Free-fall drop of a 30 deg wedge (issue 9) in ``slamsph validate``: the SPH body's speed and
the fluid force against the momentum theory of ``slamsph.theory.drop``.

The case: the seed's wedge (deadrise 30 deg, breadth 0.2 m, apex 1 cm above the water) released
at 2 m/s downward, mass ``DROP_MASS`` per metre of width (light enough that it loses about a
fifth of its speed before the spray root reaches the knuckle), free in the vertical, half
domain with a mirror plane. It runs until Wagner's theory (the most decelerating of the three)
puts 90% of the knuckle height at the spray root (z = (pi/2) zeta), so the water never leaves
the faces over the knuckle. No measured drop test could be found with numbers we could cite
(the drop tests of Zhao, Faltinsen & Aarsnes 1996 are known here only through figures of later
papers), so the reference is theory: Eq. (1) of ``slamsph.theory.drop`` with the added mass of
von Karman (1929), of Wagner (1932) and calibrated on the similarity solution's constant-speed
force (Zhao & Faltinsen 1993 flow, computed by ``slamsph.theory.similarity``), the last being
the expected one.

Metrics (times from the impact, until t_end): the relative error of the speed lost,
(V_i - V_sph(t_end)) / (V_i - V_th(t_end)) - 1, the largest speed difference over V_i, and the
RMS difference of the 1 ms-averaged force over the theory's largest force; all three against
each model (the similarity model's are the headline).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

DROP_MASS = 20.0      # kg per metre of width
DROP_V0 = 2.0         # m/s at release (1 cm above the water)
DROP_DEADRISE = 30.0
MODELS = ("similarity", "wagner", "von-karman")


def drop_case(dx: float):
    from ..cases import WedgeEntry
    from ..theory.drop import free_fall
    from .options import FLUID_READOUT, SEED_SCHEME

    c = WedgeEntry(deadrise=DROP_DEADRISE, pressure_readout=FLUID_READOUT, dx=dx, symmetric=True, motion="free", mass=DROP_MASS,
                   velocity=DROP_V0, scheme=SEED_SCHEME)
    zeta_end = 0.9 * c.wedge_height / (0.5 * math.pi)
    w = free_fall(DROP_DEADRISE, mass=DROP_MASS, impact_speed=c.free_impact_speed(), t_end=0.1,
                  model="wagner", rho=c.scheme.rho0, gravity=c.scheme.gravity, n=4001)
    t_hit = float(np.interp(zeta_end, w.zeta, w.t))
    return dataclasses.replace(c, t_end=round(c.impact_time() + t_hit, 4))


def theories(case, force_coefficient: float | None = None) -> dict:
    from ..theory.drop import free_fall

    out = {}
    t_end = case.t_end - case.impact_time()
    for model in MODELS:
        out[model] = free_fall(case.deadrise, mass=case.mass, impact_speed=case.free_impact_speed(),
                               t_end=t_end, model=model, rho=case.scheme.rho0, gravity=case.scheme.gravity,
                               force_coefficient=force_coefficient if model == "similarity" else None)
    return out


def _sph_series(run_dir):
    from ..io.files import read_csv
    from ..signals import moving_average

    d = read_csv(Path(run_dir) / "motion.csv")
    sel = d["tau"] > 0
    tau, v, fz = d["tau"][sel], d["V"][sel], d["Fz"][sel]
    fz_avg = moving_average(tau, fz)[2] if tau.size >= 3 else fz
    return tau, v, fz_avg


def drop_metrics(case, run_dir, force_coefficient: float | None = None) -> dict:
    tau, v, fz = _sph_series(run_dir)
    if tau.size < 3:
        return {"metrics": {}, "series": None}
    vi = case.free_impact_speed()
    th = theories(case, force_coefficient)
    metrics = {"impact_speed": vi, "mass": case.mass, "sph_speed_end": float(v[-1]),
               "sph_speed_loss": float(vi - v[-1])}
    for model, s in th.items():
        at = s.at(tau)
        tag = "" if model == "similarity" else f"_vs_{model.replace('-', '_')}"
        loss_th = vi - at["velocity"][-1]
        metrics[f"speed_loss_rel_error{tag}"] = float((vi - v[-1]) / loss_th - 1.0)
        metrics[f"speed_max_diff_over_vi{tag}"] = float(np.max(np.abs(v - at["velocity"])) / vi)
        ok = np.isfinite(fz)
        metrics[f"force_rms_diff_over_peak{tag}"] = float(
            np.sqrt(np.mean((fz[ok] - at["force"][ok]) ** 2)) / np.max(s.force))
        metrics[f"theory_speed_end{tag}"] = float(at["velocity"][-1])
    return {"metrics": metrics, "series": {"tau": tau, "V": v, "F": fz}, "theories": th}


def fig_drop(fig_dir, plan, detail):
    """V(t) and F(t) of every drop run with the theories its metrics were computed against."""
    import matplotlib.pyplot as plt

    from ..report.style import save

    done = [(dx, key) for dx, key in plan.drop if detail.get(key)]
    if not done:
        return None
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(11.0, 4.4), constrained_layout=True)
    a1.grid(True, alpha=0.3)
    a2.grid(True, alpha=0.3)
    case = plan.runs[done[-1][1]].case
    th = detail[done[-1][1]]["theories"]  # the same case at every dx: one set of curves
    styles = {"similarity": ("k--", "momentum theory, similarity added mass"),
              "wagner": ("g-.", "momentum theory, Wagner (1932)"),
              "von-karman": ("b:", "momentum theory, von Karman (1929)")}
    for model, s in th.items():
        st, label = styles[model]
        a1.plot(s.t * 1000, s.velocity, st, lw=1.3, label=label)
        a2.plot(s.t * 1000, s.force, st, lw=1.3, label=label)
    for k, (dx, key) in enumerate(done):
        s = detail[key]["series"]
        a1.plot(s["tau"] * 1000, s["V"], "-", color=f"C{k}", lw=1.4, label=f"slamsph dx = {dx * 1000:g} mm")
        a2.plot(s["tau"] * 1000, s["F"], "-", color=f"C{k}", lw=1.2, label=f"slamsph dx = {dx * 1000:g} mm (1 ms avg)")
    a1.set_xlabel("time after impact (ms)")
    a1.set_ylabel("V (m/s, down)")
    a2.set_xlabel("time after impact (ms)")
    a2.set_ylabel("vertical fluid force F (N/m)")
    a1.set_title(f"Free fall, wedge {case.deadrise:g} deg, M = {case.mass:g} kg/m")
    a2.set_title("fluid force on the wedge")
    a1.legend(fontsize=7)
    a2.legend(fontsize=7)
    return save(fig, Path(fig_dir) / "drop.png")


def drop_section(d, plan, records, flat, figures) -> None:
    if not plan.drop:
        return
    d.h(2, "Free-fall drop of a 30 deg wedge (issue 9)")
    d.p(f"Wedge 30 deg, breadth 0.2 m, mass {DROP_MASS:g} kg/m, released at {DROP_V0:g} m/s 1 cm above calm water, "
        "free in the vertical (coupled in the integrator, slamsph.bodies.FreeMotion). Reference: the momentum "
        "(added-mass) theory of von Karman (1929, NACA TM 321), (M + m_a) dV/dt = M g - V^2 dm_a/dzeta, with "
        "m_a = k zeta^2 from von Karman's and Wagner's (1932, ZAMM 12) wetted widths and calibrated on the similarity "
        "solution's constant-speed force (the expected one; slamsph.theory.drop). No measured drop test with citable "
        "numbers was found, so this is a comparison with theory, not experiment. No target set.")
    from .document import _pct
    from .plan import _dx_tag

    rows = []
    for dx, key in plan.drop:
        q = f"drop30_dx{_dx_tag(dx)}"
        rows.append([f"{dx * 1000:g} mm", (records.get(key, {}).get("summary") or {}).get("particles"),
                     flat.get(f"{q}.sph_speed_end"), flat.get(f"{q}.theory_speed_end"),
                     _pct(flat.get(f"{q}.speed_loss_rel_error")), _pct(flat.get(f"{q}.speed_loss_rel_error_vs_wagner")),
                     _pct(flat.get(f"{q}.speed_loss_rel_error_vs_von_karman")),
                     _pct(flat.get(f"{q}.force_rms_diff_over_peak"))])
    d.table(["dx", "particles", "V_end SPH (m/s)", "V_end theory (similarity)", "speed-loss error (similarity)",
             "vs Wagner", "vs von Karman", "force RMS diff / peak (similarity)"], rows)
    if "drop" in figures:
        d.img(figures["drop"], "free-fall drop")
