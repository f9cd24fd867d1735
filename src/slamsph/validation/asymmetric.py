"""The "asymmetric" section of ``slamsph validate`` (issue 22): heeled and oblique wedge entry
against the asymmetric similarity solution, a free roll drop, and a water exit.

Runs (the package's validation default scheme, ``options.DEFAULT_SCHEME``; full domain)
    * ``asym_heel10``: a 30 deg wedge (breadth 0.2 m) heeled 10 deg (its right face at 40 deg, its
      left at 20 deg), entering at V = 2 m/s vertically, and ``asym_heel10_u1`` the same with a
      horizontal speed U = +1 m/s (towards the steeper face), each at two resolutions (full mode
      4 and 2 mm; quick: 14 mm only, a check of the pipeline). The seed's tank (1 m wide, 0.5 m deep) is kept: in a tank of
      half the size the sound of the impact, reflected by the floor, would come back to the wedge
      (c0 ~ 100 m/s here: 2 x 0.25 m in 5 ms) before the last comparison time (12 ms after the
      impact); in this one it takes 10 ms (the reflection is weak, the SPH pressure being the
      fluid's own). The finer runs take minutes on one core (about 4.6e8 particle-steps).
    * ``asym_rolldrop``: the heeled wedge released at 2 m/s 1 cm above the water, free in x, y and
      roll (mass ``ROLL_MASS``, inertia ``ROLL_INERTIA`` about its centroid): the roll response.
    * ``exit_wedge30``: the 30 deg wedge (half domain: the flow stays symmetric) entering at 2 m/s,
      its speed reversed at a constant rate over ``EXIT_RAMP_S`` and pulled out at 2 m/s through
      the surface (a velocity table with a sign change).

Comparison times of the heeled wedges: those of the symmetric wedges (``times.WEDGE_FRACTIONS`` of
the time at which Wagner's spray root, z = (pi/2) V tau, reaches the knuckle), here the lower
knuckle (the flatter face's, 3.9 cm above the apex), each with ``2 * WEDGE_AVG_HALF`` neighbouring
snapshots; at every snapshot, on each
face, cp against the theory over the wetted face (apex to the theory's turnover point), and cp_max.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np

from .options import FLUID_READOUT
from .times import WEDGE_AVG_HALF, WEDGE_AVG_SPACING, WEDGE_FRACTIONS, dx_tag
from .times import r4 as _r4

#: the heeled wedges of the comparison: (key, heel deg, horizontal speed m/s, label)
ASYM_CASES = (("asym_heel10", 10.0, 0.0, "wedge 30 deg heeled 10 deg, V = 2 m/s"),
              ("asym_heel10_u1", 10.0, 1.0, "wedge 30 deg heeled 10 deg, V = 2 m/s, U = 1 m/s"))
SIDES = ("right", "left")
ASYM_DX = {"quick": (0.014,), "full": (0.004, 0.002)}
ASYM_DEADRISE = 30.0
ASYM_V = 2.0
ROLL_MASS = 20.0       # kg per metre of width (as the vertical drop, validation.drop)
ROLL_INERTIA = 0.05    # kg m^2 per metre: a radius of gyration of 5 cm
ROLL_T_AFTER = 0.025   # s after the impact
ROLL_DX = {"quick": 0.014, "full": 0.004}
EXIT_DX = {"quick": 0.014, "full": 0.004}
EXIT_ENTRY_S = 0.015   # s of entry at 2 m/s after the impact, then ...
EXIT_RAMP_S = 0.004    # ... the speed reversed at a constant rate, then pulled out at 2 m/s
EXIT_AFTER_S = 0.006   # s simulated after the apex has left the still-water level


def asym_time_groups(case) -> list[dict]:
    """Nominal comparison times (``WEDGE_FRACTIONS`` of the time Wagner's spray root takes to the lower
    knuckle) and the snapshots around each, on the 0.1 ms grid of the file names."""
    knuckle = float(case.outline_at(0.0)[1:, 1].min()) - (case.depth + case.gap)
    tk = knuckle / (0.5 * math.pi * case.velocity)
    ti = case.impact_time()
    groups = []
    for f in WEDGE_FRACTIONS:
        tau = f * tk
        d = max(1e-4, _r4(WEDGE_AVG_SPACING * tau))
        t_nom = _r4(ti + tau)
        groups.append({"fraction": f, "t": t_nom, "tau": t_nom - ti,
                       "times": [_r4(t_nom + j * d) for j in range(-WEDGE_AVG_HALF, WEDGE_AVG_HALF + 1)]})
    return groups


def heeled_case(heel: float, u: float, dx: float):
    from ..cases import WedgeEntry
    from .options import DEFAULT_SCHEME

    base = WedgeEntry(deadrise=ASYM_DEADRISE, pressure_readout=FLUID_READOUT, heel=heel, horizontal_velocity=u, velocity=ASYM_V, dx=dx,
                      n_face_points=80, scheme=DEFAULT_SCHEME)
    times = sorted({t for g in asym_time_groups(base) for t in g["times"]})
    return dataclasses.replace(base, distribution_times=tuple(times), t_end=_r4(times[-1] + 5e-4))


def roll_drop_case(dx: float):
    from ..cases import WedgeEntry
    from .options import DEFAULT_SCHEME

    c = WedgeEntry(deadrise=ASYM_DEADRISE, pressure_readout=FLUID_READOUT, heel=10.0, dx=dx, motion="free", mass=ROLL_MASS,
                   inertia=ROLL_INERTIA, free_horizontal=True, velocity=ASYM_V, scheme=DEFAULT_SCHEME)
    return dataclasses.replace(c, t_end=_r4(c.impact_time() + ROLL_T_AFTER))


def exit_case(dx: float):
    """The 30 deg wedge in, reversed and out: V = 2 m/s down until EXIT_ENTRY_S after the impact,
    to -2 m/s over EXIT_RAMP_S, then -2 m/s (up) until EXIT_AFTER_S after the apex has left."""
    from ..cases import WedgeEntry
    from .options import DEFAULT_SCHEME

    v = ASYM_V
    ti = 0.01 / v
    t0 = _r4(ti + EXIT_ENTRY_S)
    t1 = _r4(t0 + EXIT_RAMP_S)
    out = t1 + (t0 - ti)       # the ramp is antisymmetric (no net travel): out as fast as in
    return WedgeEntry(deadrise=ASYM_DEADRISE, pressure_readout=FLUID_READOUT, dx=dx, symmetric=True, velocity=v, gap=0.01,
                      velocity_table_t=(0.0, t0, t1), velocity_table_v=(v, v, -v),
                      t_end=_r4(out + EXIT_AFTER_S), distribution_times=(t0, _r4(0.5 * (t0 + t1)), t1),
                      scheme=DEFAULT_SCHEME)


def add_asymmetric(plan) -> None:
    """The runs of the section (module docstring) into ``plan.asymmetric``: {name: [(dx, key)]}."""
    mode = plan.mode
    for name, heel, u, label in ASYM_CASES:
        plan.asymmetric[name] = [
            (dx, plan.add(f"{name}_dx{dx_tag(dx)}", heeled_case(heel, u, dx), f"{label}, dx = {dx * 1000:g} mm"))
            for dx in ASYM_DX[mode]]
    dx = ROLL_DX[mode]
    plan.asymmetric["asym_rolldrop"] = [(dx, plan.add(
        f"asym_rolldrop_dx{dx_tag(dx)}", roll_drop_case(dx),
        f"free roll drop, wedge 30 deg heeled 10 deg, M = {ROLL_MASS:g} kg/m, I = {ROLL_INERTIA:g} kg m^2/m, "
        f"dx = {dx * 1000:g} mm"))]
    dx = EXIT_DX[mode]
    plan.asymmetric["exit_wedge30"] = [(dx, plan.add(
        f"exit_wedge30_dx{dx_tag(dx)}", exit_case(dx), f"water exit, wedge 30 deg, in and out at 2 m/s, "
        f"dx = {dx * 1000:g} mm"))]


# -- metrics ----------------------------------------------------------------------------------
#: the wetted band of a face compared (fractions of the theory's distance to the turnover point)
BAND = (0.1, 0.9)
#: the comparison times used, up to this fraction of the knuckle time: at 0.9 the SPH's water on
#: the flatter face has reached its knuckle (3.9 cm above the apex; ~10.5 ms after the impact at
#: 4 mm, before Wagner's root, the dynamic boundary touching the water ~1 dx early) and leaves the
#: face there, which the similarity flow (an infinite wedge) has not
COMPARE_FRACTION_MAX = 0.75


def theory_of(case):
    """The asymmetric similarity solution of a heeled / oblique imposed wedge (default
    resolution; ``slamsph.theory.asymmetric``)."""
    from ..theory import asymmetric

    return asymmetric.solve(case.deadrise, case.heel, case.horizontal_velocity / case.velocity)


def face_metrics(l: np.ndarray, cp: np.ndarray, sol, side: str) -> dict:
    """One snapshot's face against the theory: cp_max (SPH over l <= 1.1 l_root) and its relative
    error, the RMS of cp_sph - cp_theory over the band (dry points at 0) over the theory's cp_max,
    and the band's dry fraction."""
    lr = sol.l_root(side)
    ok = np.isfinite(cp) & (l <= 1.1 * lr)
    out = {"cp_max": None, "cp_max_rel_error": None, "rms_cp_error_over_cpmax": None, "dry_fraction": None}
    band = (l > BAND[0] * lr) & (l < BAND[1] * lr)
    if band.any():
        csph = np.where(np.isfinite(cp[band]), cp[band], 0.0)
        out["rms_cp_error_over_cpmax"] = float(np.sqrt(np.mean((csph - sol.cp(side, l[band])) ** 2)) / sol.cp_max(side))
        out["dry_fraction"] = float(np.mean(~np.isfinite(cp[band])))
    if ok.any():
        out["cp_max"] = float(np.max(cp[ok]))
        out["cp_max_rel_error"] = out["cp_max"] / sol.cp_max(side) - 1.0
    return out


def _worst_mean(values):
    v = [x for x in values if x is not None]
    return (max(v, key=abs), float(np.mean(v))) if v else (None, None)


def _fit(y, x):
    """Least-squares coefficient c of y = c x over the finite samples."""
    ok = np.isfinite(y) & np.isfinite(x)
    return float(np.sum(y[ok] * x[ok]) / np.sum(x[ok] ** 2)) if ok.sum() >= 3 else None


def heeled_metrics(case, run_dir) -> dict:
    """Profiles of both faces at every snapshot (worst and mean over them), the force and moment
    coefficients fitted over tau in [metrics.FORCE_AFTER_S, the last comparison time] (raw
    samples) and the leeward dryness, against the asymmetric similarity solution."""
    from ..io.files import read_csv
    from .metrics import FORCE_AFTER_S

    sol = theory_of(case)
    run_dir = Path(run_dir)
    groups = [g for g in asym_time_groups(case) if g["fraction"] <= COMPARE_FRACTION_MAX + 1e-9]
    per, profiles = [], []
    for g in groups:
        for t in g["times"]:
            path = run_dir / f"pressure_distribution_t{t:.4f}.csv"
            if not path.exists():
                continue
            d = read_csv(path)
            tau = t - case.impact_time()
            row = {"t": t, "tau": tau, "fraction": g["fraction"]}
            for side in SIDES:
                m = face_metrics(d["s_over_Vtau"], d[f"cp_{side}"], sol, side)
                row.update({f"{side}.{k}": v for k, v in m.items()})
                if t == g["t"]:
                    profiles.append({"t": t, "tau": tau, "side": side, "l": d["s_over_Vtau"], "cp": d[f"cp_{side}"]})
            per.append(row)
    flat = {"theory.force_x": sol.force_x, "theory.force_y": sol.force_y, "theory.moment_apex": sol.moment_apex}
    for side in SIDES:
        flat[f"theory.{side}.cp_max"] = sol.cp_max(side)
        flat[f"theory.{side}.zeta_root"] = sol.zeta_root(side)
        for k in ("cp_max_rel_error", "rms_cp_error_over_cpmax", "dry_fraction"):
            worst, mean = _worst_mean([r.get(f"{side}.{k}") for r in per])
            flat[f"{side}.{k}"], flat[f"{side}.{k}_mean"] = worst, mean
    flat["snapshots"] = len(per)
    tau_hi = max(g["tau"] for g in groups)
    f = read_csv(run_dir / "force.csv")
    sel = (f["tau"] >= FORCE_AFTER_S) & (f["tau"] <= tau_hi)
    tau = f["tau"][sel]
    rv3 = case.scheme.rho0 * case.velocity ** 3 * tau
    g_apex = np.array(case.cog_body)          # G - apex (heel constant: the imposed wedge does not roll)
    gx, gy = math.cos(case.theta0) * g_apex[0] - math.sin(case.theta0) * g_apex[1], \
        math.sin(case.theta0) * g_apex[0] + math.cos(case.theta0) * g_apex[1]
    m_apex = f["Mz"][sel] + (gx * f["Fz"][sel] - gy * f["Fx"][sel])   # M_A = M_G + (G - A) x F
    fits = {"force_x": _fit(f["Fx"][sel], rv3), "force_y": _fit(f["Fz"][sel], rv3),
            "moment_apex": _fit(m_apex, rv3 * case.velocity * tau)}
    for k, c in fits.items():
        th = getattr(sol, k)
        flat[f"{k}"] = c
        flat[f"{k}_rel_error"] = None if c is None else c / th - 1.0
    flat["force_x_error_over_force_y"] = None if fits["force_x"] is None else (fits["force_x"] - sol.force_x) / sol.force_y
    w = read_csv(run_dir / "wetted.csv")
    after = w["tau"] > 0
    for side in SIDES:
        col = w[f"separated_{side}"][after]
        flat[f"{side}.separated_fraction"] = float(np.nanmean(col)) if np.isfinite(col).any() else None
    return {"metrics": flat, "times": per, "profiles": profiles, "theory": sol, "tau_window": (FORCE_AFTER_S, tau_hi),
            "force": {"tau": f["tau"], "Fx": f["Fx"], "Fz": f["Fz"], "Mz": f["Mz"], "g": (gx, gy)}}


def roll_metrics(case, run_dir) -> dict:
    """The free roll drop: the SPH roll angle, speed and loads against the quasi-steady similarity
    model (``theory.roll``) at the end and at their extremes."""
    from ..io.files import read_csv
    from ..theory.roll import roll_drop

    d = read_csv(Path(run_dir) / "motion.csv")
    sel = d["tau"] >= 0.0
    ti = case.impact_time()
    th = roll_drop(case.deadrise, heel=case.pose(ti)[2] * 180.0 / math.pi, mass=case.mass,
                   inertia=case.inertia, cog=case.cog_body, impact_speed=case.impact_speed(),
                   t_end=case.t_end - ti, rho=case.scheme.rho0, gravity=case.scheme.gravity)
    tau = d["tau"][sel]
    roll, v = d["roll_deg"][sel], d["V"][sel]
    at = lambda y: np.interp(tau, th.t, y)  # noqa: E731
    # the comparison time: COMPARE_FRACTION_MAX of the time Wagner's root takes to the lower
    # knuckle at the impact speed; after the knuckle wets (~11 ms at 4 mm) the water leaves the
    # face there and the model (an infinite wedge) no longer applies
    knuckle = float(case.outline_at(0.0)[1:, 1].min()) - (case.depth + case.gap)
    tc = COMPARE_FRACTION_MAX * knuckle / (0.5 * math.pi * case.impact_speed())
    kc = int(np.searchsorted(tau, tc))
    win = (tau >= 0.004) & (tau <= tc)
    mz_sph, mz_model = float(np.mean(d["Mz"][sel][win])), float(np.mean(at(th.moment_g)[win]))
    flat = {"compare_tau_s": tc, "roll_compare_deg": float(roll[kc]), "roll_compare_model_deg": float(np.interp(tc, th.t, th.roll_deg)),
            "roll_change_compare_rel_error": float((roll[kc] - case.heel) / (np.interp(tc, th.t, th.roll_deg) - case.heel) - 1.0),
            "speed_compare": float(v[kc]), "speed_compare_model": float(np.interp(tc, th.t, th.velocity)),
            "moment_mean_rel_error": mz_sph / mz_model - 1.0,
            "roll_end_deg": float(roll[-1]), "roll_end_model_deg": float(th.roll_deg[-1]),
            "roll_change_rel_error": float((roll[-1] - case.heel) / (th.roll_deg[-1] - case.heel) - 1.0),
            "roll_max_diff_deg": float(np.max(np.abs(roll - at(th.roll_deg)))),
            "speed_end": float(v[-1]), "speed_end_model": float(th.velocity[-1]),
            "speed_max_diff_over_vi": float(np.max(np.abs(v - at(th.velocity))) / case.impact_speed()),
            "sway_end_m": float(d["x_apex"][sel][-1] - d["x_apex"][sel][0])}
    return {"metrics": flat, "series": {k: d[k][sel] for k in ("tau", "roll_deg", "roll_rate_deg_s", "V", "Fz", "Mz")},
            "model": th}


def exit_metrics(case, run_dir) -> dict:
    """The water exit: the SPH vertical force against the added-mass estimates
    (``theory.added_mass.wedge_force_estimates``) in each phase (entry at constant speed from
    metrics.FORCE_AFTER_S, the reversal, the pulling out): the means of the SPH force and of each
    estimate, and the SPH's extreme in the reversal beside the estimates'."""
    from ..io.files import read_csv
    from ..theory.added_mass import wedge_force_estimates
    from .metrics import FORCE_AFTER_S

    m = read_csv(Path(run_dir) / "motion.csv")
    est = wedge_force_estimates(case.deadrise, m["penetration"], m["V"], m["a"], rho=case.scheme.rho0,
                                gravity=case.scheme.gravity)
    t0, t1 = case.velocity_table_t[1], case.velocity_table_t[2]
    ti = case.impact_time()
    out_t = t1 + (t0 - ti)
    phases = {"entry": (m["t"] >= ti + FORCE_AFTER_S) & (m["t"] < t0), "reversal": (m["t"] >= t0) & (m["t"] <= t1),
              "exit": (m["t"] > t1) & (m["t"] <= out_t)}
    flat = {}
    for ph, sel in phases.items():
        if not sel.any():
            continue
        flat[f"{ph}.sph_mean"] = float(np.mean(m["Fz"][sel]))
        for k, e in est.items():
            flat[f"{ph}.{k}_mean"] = float(np.mean(e[sel]))
    pr = read_csv(Path(run_dir) / "probes.csv")
    col = f"p_s{case.probes_s[0]:g}"
    dry = (pr["t"] > t0) & ~np.isfinite(pr[col])
    flat["probe_dry_after_reversal_s"] = float(pr["t"][dry][0] - t0) if dry.any() else None
    during = (pr["t"] >= t0) & (pr["t"] <= t1) & np.isfinite(pr[col])
    flat["probe_min_pressure_reversal"] = float(np.min(pr[col][during])) if during.any() else None
    rev = phases["reversal"]
    if rev.any():
        flat["reversal.sph_min"] = float(np.min(m["Fz"][rev]))
        for k in ("momentum_geometric", "momentum_wagner"):
            flat[f"reversal.{k}_min"] = float(np.min(est[k][rev]))
    return {"metrics": flat, "series": {"t": m["t"], "Fz": m["Fz"], "V": m["V"], "penetration": m["penetration"]},
            "estimates": est, "phases": {"t0": t0, "t1": t1, "out": out_t, "impact": ti}}


def collect_asymmetric(plan, records, flat, detail, run_metrics) -> None:
    """flat[<key>.<metric>] (key = <name>_dx<tag>) of every run of the section and detail['asymmetric'][key]
    (``run_metrics(key, fn)`` gives ``fn(case, run_dir)`` of a completed run, or None)."""
    detail["asymmetric"] = {}
    fns = {"asym_rolldrop": roll_metrics, "exit_wedge30": exit_metrics}
    for name, items in plan.asymmetric.items():
        for dx, key in items:
            r = run_metrics(key, fns.get(name, heeled_metrics))
            detail["asymmetric"][key] = r
            for k, v in (r or {}).get("metrics", {}).items():
                flat[f"{key}.{k}"] = v
