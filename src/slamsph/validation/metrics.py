"""Error measures of the validation runs against theory and experiment.

Wedge entry (seed study sec. 3), against the similarity solution of constant-speed wedge entry
without gravity (Dobrovol'skaya 1969; Zhao & Faltinsen 1993; solved by
``slamsph.theory.similarity`` at ``plan.THEORY_RESOLUTION``):

cp profile
    Each snapshot (the case's pressure_distribution_t*.csv, ``plan.wedge_time_groups``: five
    around each nominal time) is interpolated onto a grid of zeta = z/(V tau) (height above the
    apex over the penetration) and compared with the theory on its own, as a user reads it (the
    metrics of a time are the mean and worst of its snapshots, those of a run the mean and worst
    over all of them; the figures also draw the average of a time's snapshots, labelled so). On
    each snapshot: cp_max and its position zeta; the RMS of cp_sph - cp_theory over
    0.1 < zeta/zeta_spray_root < 0.9 (theory's spray root), divided by the theory's cp_max; a dry
    SPH point inside that band counts as cp = 0. The SPH cp is the total pressure (with
    hydrostatic part, as the case writes it) over 0.5 rho V^2; the theory has no gravity.
    cp_max is searched over the bulk of the wetted face, 0 <= zeta <= ``BULK_ROOT_FACTOR`` x the
    theory's zeta_spray_root (past the theory's peak, which lies next to the root): in the thin
    jet above the root the theory's pressure is ~0, while coarse SPH runs put large spurious
    pressures there (a jet a few particles thick pressed against the dynamic boundary); that
    jet maximum is reported on its own (``cp_max_jet``), not hidden.
    For deadrise >= ~45 deg the theory's maximum is at the apex (stagnation of the relative flow,
    see ``slamsph.theory.similarity``), zeta_at_cp_max ~ 0, where a relative error has no
    meaning: the position error is given for every angle as (zeta_sph - zeta_theory) /
    zeta_spray_root (``zeta_at_cp_max_err_over_root``), and the relative error
    (``zeta_at_cp_max_rel_error``) only where the theory's maximum lies away from the apex
    (zeta_at_cp_max > 0.1 zeta_spray_root); for an apex maximum the mean cp over
    0 < zeta < 0.15 zeta_spray_root is compared as well (``cp_apex_rel_error``). The reference
    height of the maximum is the published one where the table has the angle (30 deg: Zhao &
    Faltinsen 1993, ``wedge_theory``), the solver's otherwise.
probes
    cp of a probe at arc length s against the theory at the probe's zeta = s sin(beta)/(V tau),
    which falls as tau grows. The SPH history is smoothed by a centred 1 ms moving average (as
    done for DualSPHysics in the issue's reference numbers). peak_rel_error: the smoothed SPH
    peak against the theory's largest value, both while the probe lies in the bulk
    (zeta <= BULK_ROOT_FACTOR zeta_spray_root; the peak while the jet passes the probe is given
    as peak_cp_jet_smoothed); rms_error_over_cpmax: RMS
    of smoothed SPH minus theory where the probe is well inside the wetted face
    (zeta <= 0.9 zeta_spray_root), over the theory's cp_max.
    peak_raw_rel_error: the raw (unsmoothed) peak while the probe lies in the bulk against the
    theory's cp_max.
probe noise
    standard deviation of the raw cp around its own 1 ms moving average, over the wetted time
    (samples whose whole averaging window lies in the wet record), over the theory's cp_max.
slamming coefficient
    Cs = Fz/(rho V^3 tau) (force.csv, the boundary-particle force): least-squares fit of
    Fz = Cs rho V^3 tau over the span of the comparison times, against the theory's force
    coefficient; the same for the integrated face pressure (Fz_pressure); and the fit over
    tau >= 4 ms to the last comparison time (``cs_after_4ms``). A fit is an average in time:
    the raw samples' own errors, Fz/(rho V^3 tau) of each sample against the theory's
    coefficient, are given beside it (``cs_samples_rms_rel_error``, the RMS over the span,
    and ``cs_samples_worst_rel_error``, the sample farthest from the theory, signed).
wetted length
    mean of z_root/(V tau) (wetted.csv) over the span of the comparison times against the
    theory's zeta_spray_root and Wagner's pi/2 (Wagner 1932).

The dam break's measures are in ``validation.dam_break_metrics``.
"""

from __future__ import annotations

import glob
import math
from pathlib import Path

import numpy as np

from ..io.files import read_csv
from ..signals import MOVING_AVERAGE_S, moving_average
from ..theory import reference_data as ref

ZETA_GRID = np.linspace(0.0, 2.5, 501)
#: the metrics of a resolution study (their observed orders): magnitudes, single snapshots
RESOLUTION_METRICS = ["cp_max_rel_error_abs_mean", "zeta_at_cp_max_err_over_root_abs_mean",
                      "rms_cp_error_over_cpmax_mean", "cs_rel_error", "cs_pressure_rel_error",
                      "wetted_rel_error", "wetted_rel_error_thickness", "probe_s0.02.peak_raw_rel_error",
                      "probe_s0.02.noise_over_cpmax"]
#: the slamming coefficient is also fitted from this tau on (s; issue 19's "after 4 ms")
FORCE_AFTER_S = 4e-3
#: the bulk of the wetted face ends at this multiple of the theory's spray root (see above): 1.1 x
#: the turnover point is 1.68 / 1.59 at 30 / 45 deg, the heights that 1.25 x the maximum-curvature
#: root of the similarity solver's earlier versions gave
BULK_ROOT_FACTOR = 1.1


# -- theory --------------------------------------------------------------------------------------
def wedge_theory(deadrise: float) -> dict:
    """The similarity solution at the reference resolution and its spread over the resolutions
    in ``plan.THEORY_SPREAD_RESOLUTIONS`` (the theory's own uncertainty).

    ``cp_max`` and ``zeta_at_cp_max`` (the maximum and its height the SPH profile is compared
    with) are the published ones where the table has the angle (30 deg: Zhao & Faltinsen 1993,
    cp_max 6.927, eta 0.4243 above the calm level; ``reference_data.similarity_published``), the
    solver's otherwise (45 deg: the apex); ``*_solver`` keep the solver's and ``*_source`` say
    which."""
    from ..theory import similarity
    from .plan import THEORY_RESOLUTION, THEORY_SPREAD_RESOLUTIONS

    sol = similarity.solve(deadrise, resolution=THEORY_RESOLUTION)
    others = [similarity.solve(deadrise, resolution=r) for r in THEORY_SPREAD_RESOLUTIONS]

    def spread(attr):
        v = [getattr(s, attr) for s in others]
        return (max(v) - min(v)) / abs(getattr(sol, attr)) if getattr(sol, attr) else None

    apex = bool(sol.zeta_at_cp_max < 0.1 * sol.zeta_spray_root)
    pub = ref.similarity_published_row(deadrise)
    zeta_max, source = sol.zeta_at_cp_max, f"slamsph.theory.similarity ({sol.method_version})"
    cp_max, cp_source = sol.cp_max, source
    if pub is not None and not apex and math.isfinite(pub["eta_max_ZF"]):
        zeta_max = 1.0 + pub["eta_max_ZF"]
        source = ("Zhao & Faltinsen (1993), via Iafrati & Battistin Table 1 "
                  "(slamsph/data/reference/wedge/similarity_published.csv)")
    if pub is not None and math.isfinite(pub["Cp_max_ZF"]):
        cp_max, cp_source = pub["Cp_max_ZF"], ("Zhao & Faltinsen (1993), via Iafrati & Battistin Table 1 "
                                               "(slamsph/data/reference/wedge/similarity_published.csv)")
    return {
        "solution": sol,
        "resolution": THEORY_RESOLUTION,
        "cp_max": cp_max,
        "cp_max_solver": sol.cp_max,
        "cp_max_source": cp_source,
        "zeta_at_cp_max": zeta_max,
        "zeta_at_cp_max_solver": sol.zeta_at_cp_max,
        "zeta_at_cp_max_source": source,
        "zeta_spray_root": sol.zeta_spray_root,
        "force_coefficient": sol.force_coefficient,
        "apex_maximum": apex,
        "spread": {a: spread(a) for a in ("cp_max", "zeta_at_cp_max", "zeta_spray_root", "force_coefficient")},
        "spread_resolutions": list(THEORY_SPREAD_RESOLUTIONS),
        "method_version": sol.method_version,
    }


# -- helpers -------------------------------------------------------------------------------------
def _snapshot_path(run_dir: Path, t: float) -> Path:
    return Path(run_dir) / f"pressure_distribution_t{t:.4f}.csv"


def wedge_profile(run_dir, times, grid: np.ndarray = ZETA_GRID):
    """cp averaged in zeta over the snapshots at ``times``; returns (cp_avg, n_snapshots)."""
    rows = []
    for t in times:
        p = _snapshot_path(run_dir, t)
        if not p.exists():
            continue
        d = read_csv(p)
        z, cp = d["z_over_Vtau"], d["cp"]
        ok = np.isfinite(z) & np.isfinite(cp)
        row = np.full(grid.size, np.nan)
        if ok.sum() >= 2:
            zf, cf = z[ok], cp[ok]
            inside = (grid >= zf.min()) & (grid <= zf.max())
            row[inside] = np.interp(grid[inside], zf, cf)
        rows.append(row)
    if not rows:
        return np.full(grid.size, np.nan), 0
    a = np.vstack(rows)
    n_wet = np.sum(np.isfinite(a), axis=0)
    with np.errstate(invalid="ignore"):
        mean = np.nansum(a, axis=0) / np.maximum(n_wet, 1)
    mean[n_wet < 0.5 * len(rows)] = np.nan
    return mean, len(rows)


def profile_metrics(grid: np.ndarray, cp: np.ndarray, th: dict) -> dict:
    """Metrics of one (averaged) SPH cp profile against the theory (module docstring)."""
    sol = th["solution"]
    zr = th["zeta_spray_root"]
    out = {"cp_max": None, "zeta_at_cp_max": None, "cp_max_rel_error": None,
           "zeta_at_cp_max_rel_error": None, "zeta_at_cp_max_err_over_root": None,
           "rms_cp_error_over_cpmax": None, "dry_fraction_in_band": None, "cp_apex_rel_error": None}
    out["cp_max_jet"] = None
    jet = np.isfinite(cp) & (grid > BULK_ROOT_FACTOR * zr)
    if jet.any():
        out["cp_max_jet"] = float(np.max(cp[jet]))
    ok = np.isfinite(cp) & (grid <= BULK_ROOT_FACTOR * zr)
    if not ok.any():
        return out
    k = int(np.argmax(np.where(ok, cp, -np.inf)))
    out["cp_max"] = float(cp[k])
    out["zeta_at_cp_max"] = float(grid[k])
    out["cp_max_rel_error"] = float(cp[k] / th["cp_max"] - 1.0)
    out["zeta_at_cp_max_err_over_root"] = float((grid[k] - th["zeta_at_cp_max"]) / zr)
    if not th["apex_maximum"]:
        out["zeta_at_cp_max_rel_error"] = float(grid[k] / th["zeta_at_cp_max"] - 1.0)
    band = (grid > 0.1 * zr) & (grid < 0.9 * zr)
    cth = sol.cp(grid[band])
    csph = np.where(np.isfinite(cp[band]), cp[band], 0.0)
    out["rms_cp_error_over_cpmax"] = float(np.sqrt(np.mean((csph - cth) ** 2)) / th["cp_max"])
    out["dry_fraction_in_band"] = float(np.mean(~np.isfinite(cp[band])))
    if th["apex_maximum"]:
        apex = (grid > 0.0) & (grid < 0.15 * zr) & ok
        if apex.any():
            out["cp_apex_rel_error"] = float(np.mean(cp[apex]) / np.mean(sol.cp(grid[apex])) - 1.0)
    return out


def probe_metrics(case, run_dir, th: dict, tau_max: float) -> dict:
    """Per probe: peak (raw, smoothed), peak error, RMS error, noise (module docstring)."""
    sol = th["solution"]
    d = read_csv(Path(run_dir) / "probes.csv")
    q = 0.5 * case.scheme.rho0 * case.velocity ** 2
    out, series = {}, {}
    for s in case.probes_s:
        col = f"p_s{s:g}"
        name = f"probe_s{s:g}"
        keep = d["tau"] <= tau_max
        t_all, tau_all = d["t"][keep], d["tau"][keep]
        cp_all = d[col][keep] / q
        t, cp, avg, valid = moving_average(t_all, cp_all)
        tau = t - case.impact_time()
        with np.errstate(divide="ignore", invalid="ignore"):
            zeta = np.where(tau > 0, s * math.sin(case.beta) / (case.velocity * tau), np.inf)
        cth = np.full(t.size, np.nan)
        defined = np.isfinite(zeta) & (zeta <= sol.zeta_cut)
        cth[defined] = sol.cp(zeta[defined])
        # theory over the whole time span (also where the probe is still dry in SPH)
        with np.errstate(divide="ignore", invalid="ignore"):
            zeta_all = np.where(tau_all > 0, s * math.sin(case.beta) / (case.velocity * tau_all), np.inf)
        th_all = np.full(t_all.size, np.nan)
        dall = np.isfinite(zeta_all) & (zeta_all <= sol.zeta_cut)
        th_all[dall] = sol.cp(zeta_all[dall])
        m = {"peak_cp_raw": None, "peak_raw_rel_error": None, "peak_cp_smoothed": None, "peak_cp_theory": None,
             "peak_rel_error": None, "rms_error_over_cpmax": None, "noise_over_cpmax": None,
             "peak_cp_jet_smoothed": None, "wet_time_s": float(t[-1] - t[0]) if t.size else 0.0}
        zb = BULK_ROOT_FACTOR * th["zeta_spray_root"]
        bulk_all = zeta_all <= zb
        bulk = zeta <= zb
        if np.any(np.isfinite(th_all[bulk_all])):
            m["peak_cp_theory"] = float(np.nanmax(th_all[bulk_all]))
        if bulk.any():
            m["peak_cp_raw"] = float(np.max(cp[bulk]))
            m["peak_raw_rel_error"] = m["peak_cp_raw"] / th["cp_max"] - 1.0
        # an average counts as bulk when its whole window is (zeta falls with time)
        with np.errstate(divide="ignore", invalid="ignore"):
            tau_lo = tau - 0.5 * MOVING_AVERAGE_S
            zeta_lo = np.where(tau_lo > 0, s * math.sin(case.beta) / (case.velocity * tau_lo), np.inf)
        bulk_avg = valid & (zeta_lo <= zb)
        if (valid & ~bulk_avg).any():
            m["peak_cp_jet_smoothed"] = float(np.max(avg[valid & ~bulk_avg]))
        if bulk_avg.any():
            m["peak_cp_smoothed"] = float(np.max(avg[bulk_avg]))
            m["noise_over_cpmax"] = float(np.std(cp[valid] - avg[valid]) / th["cp_max"])
            if m["peak_cp_theory"] and m["peak_cp_smoothed"] is not None:
                m["peak_rel_error"] = m["peak_cp_smoothed"] / m["peak_cp_theory"] - 1.0
            inner = valid & defined & (zeta <= 0.9 * th["zeta_spray_root"])
            if inner.sum() >= 5:
                m["rms_error_over_cpmax"] = float(np.sqrt(np.mean((avg[inner] - cth[inner]) ** 2)) / th["cp_max"])
        out[name] = m
        series[name] = {"t": t_all, "cp_raw": cp_all, "t_wet": t, "cp_avg": np.where(valid, avg, np.nan),
                        "cp_theory": th_all}
    return out, series


def force_metrics(case, run_dir, th: dict, tau_lo: float, tau_hi: float) -> dict:
    """The force coefficient over tau_lo <= tau <= tau_hi (module docstring): the fit of each
    force column and, of the body's force (Fz), the raw samples' errors."""
    d = read_csv(Path(run_dir) / "force.csv")
    sel = (d["tau"] >= tau_lo) & (d["tau"] <= tau_hi)
    x = case.scheme.rho0 * case.velocity ** 3 * d["tau"][sel]
    out = {}
    for col, key in (("Fz", "cs"), ("Fz_pressure", "cs_pressure")):
        f = d[col][sel]
        ok = np.isfinite(f)
        if ok.sum() < 3:
            out[key] = out[f"{key}_rel_error"] = None
            continue
        c = float(np.sum(f[ok] * x[ok]) / np.sum(x[ok] ** 2))
        out[key] = c
        out[f"{key}_rel_error"] = c / th["force_coefficient"] - 1.0
    out.update(force_sample_errors(d["Fz"][sel], x, th["force_coefficient"]))
    return out


def force_sample_errors(force: np.ndarray, scale: np.ndarray, coefficient: float) -> dict:
    """The raw samples' errors of Fz/(rho V^3 tau) (``scale`` = rho V^3 tau > 0) against the
    theory's ``coefficient``: their RMS and the farthest one, signed (None: fewer than 3
    finite samples)."""
    ok = np.isfinite(force) & (scale > 0)
    if ok.sum() < 3:
        return {"cs_samples_rms_rel_error": None, "cs_samples_worst_rel_error": None}
    err = force[ok] / scale[ok] / coefficient - 1.0
    return {"cs_samples_rms_rel_error": float(np.sqrt(np.mean(err ** 2))),
            "cs_samples_worst_rel_error": float(err[np.argmax(np.abs(err))])}


def wetted_metrics(case, run_dir, th: dict, tau_lo: float, tau_hi: float) -> dict:
    """The spray root over the comparison span (wetted.csv): the turnover point of the free
    surface, as the similarity solution defines its spray root (z_turnover_over_Vtau, mean of
    the samples where the scan found one), against the theory's and Wagner's pi/2; and the
    thickness rule's root (z_root_over_Vtau: the first point up the face where the water is
    thinner than root_thickness, a point in the jet) against the theory's. A run written
    before wetted.csv had the turnover has no turnover figures."""
    d = read_csv(Path(run_dir) / "wetted.csv")
    span = (d["tau"] >= tau_lo) & (d["tau"] <= tau_hi)
    out = {"zeta_root": None, "wetted_rel_error": None, "wetted_rel_error_wagner": None,
           "zeta_root_thickness": None, "wetted_rel_error_thickness": None}
    if "z_turnover_over_Vtau" in d:
        sel = span & np.isfinite(d["z_turnover_over_Vtau"])
        if sel.any():
            z = float(np.mean(d["z_turnover_over_Vtau"][sel]))
            out.update(zeta_root=z, wetted_rel_error=z / th["zeta_spray_root"] - 1.0,
                       wetted_rel_error_wagner=z / (0.5 * math.pi) - 1.0)
    sel = span & np.isfinite(d["z_root_over_Vtau"])
    if sel.any():
        z = float(np.mean(d["z_root_over_Vtau"][sel]))
        out.update(zeta_root_thickness=z, wetted_rel_error_thickness=z / th["zeta_spray_root"] - 1.0)
    return out


#: per-snapshot profile metrics summarised over the snapshots (mean and worst)
SNAPSHOT_METRICS = ("cp_max_rel_error", "zeta_at_cp_max_rel_error", "zeta_at_cp_max_err_over_root",
                    "rms_cp_error_over_cpmax", "cp_apex_rel_error")


def _summary(ms: list[dict], key: str) -> tuple:
    """(worst by |value|, mean, mean of |value|) of ``key`` over the metric dicts that have it."""
    v = [m[key] for m in ms if m.get(key) is not None]
    if not v:
        return None, None, None
    return max(v, key=abs), float(np.mean(v)), float(np.mean(np.abs(v)))


def snapshot_metrics(run_dir, groups: list[dict], th: dict) -> tuple[dict, list, list]:
    """The profile metrics of every snapshot of every comparison time (``plan.wedge_time_groups``)
    on its own: (flat {metric: worst, metric_mean: mean, t<k>.metric: the time's mean, ...},
    per-time dicts with each metric's mean and worst over the time's snapshots, and the
    snapshot-averaged profile of each time for the figures)."""
    per_time, profiles, snapshots = [], [], []
    for g in groups:
        singles = []
        for t in g["times"]:
            cp, n = wedge_profile(run_dir, [t])
            if n:
                m = profile_metrics(ZETA_GRID, cp, th)
                m["t"] = t
                singles.append(m)
        snapshots.extend(singles)
        m = {"t": g["t"], "tau": g["tau"], "fraction": g["fraction"], "snapshots": len(singles)}
        for key in ("cp_max", "zeta_at_cp_max", "cp_max_jet", "dry_fraction_in_band", *SNAPSHOT_METRICS):
            worst, mean, _ = _summary(singles, key)
            m[key] = mean
            m[f"{key}_worst"] = worst
        per_time.append(m)
        profiles.append(wedge_profile(run_dir, g["times"])[0])
    flat = {"snapshots": len(snapshots)}
    for key in SNAPSHOT_METRICS:  # worst, mean (signed) and mean of the magnitude
        flat[key], flat[f"{key}_mean"], flat[f"{key}_abs_mean"] = _summary(snapshots, key)
    for k, m in enumerate(per_time):
        for key in ("cp_max", "zeta_at_cp_max", "cp_max_rel_error", "cp_max_rel_error_worst",
                    "zeta_at_cp_max_err_over_root", "rms_cp_error_over_cpmax",
                    "rms_cp_error_over_cpmax_worst", "cp_max_jet"):
            flat[f"t{k + 1}.{key}"] = m[key]
    return flat, per_time, profiles


def wedge_metrics(case, run_dir, th: dict) -> dict:
    """All wedge metrics of one run: {'metrics': flat dict, 'times': per-time dicts, 'profiles'
    (the snapshot-averaged profile of each time: for the figures only), 'probes' (series for
    plots)}.

    Every profile metric is taken from single snapshots, as a user reads them: each snapshot of
    each comparison time is compared with the theory on its own (``profile_metrics``); a time's
    row gives the mean and the worst of its snapshots, and the run's ``<metric>``,
    ``<metric>_mean`` and ``<metric>_abs_mean`` are the worst, the mean and the mean magnitude
    over all the snapshots (a signed mean lets errors of either sign cancel: the targets take the
    magnitude). The average of a time's
    snapshots in zeta (``wedge_profile``) is kept for the figures, labelled as an average."""
    from .plan import wedge_time_groups

    groups = wedge_time_groups(case.deadrise, case.velocity, case.breadth, case.gap)
    flat, per_time, profiles = snapshot_metrics(run_dir, groups, th)
    tau_lo, tau_hi = groups[0]["tau"], groups[-1]["tau"]
    pm, series = probe_metrics(case, run_dir, th, tau_max=tau_hi)
    for name, m in pm.items():
        for key, v in m.items():
            flat[f"{name}.{key}"] = v
    flat.update(force_metrics(case, run_dir, th, tau_lo, tau_hi))
    after = force_metrics(case, run_dir, th, FORCE_AFTER_S, tau_hi)
    flat["cs_after_4ms"], flat["cs_after_4ms_rel_error"] = after["cs"], after["cs_rel_error"]
    for key in ("cs_samples_rms_rel_error", "cs_samples_worst_rel_error"):
        flat[key.replace("cs_", "cs_after_4ms_", 1)] = after[key]
    flat.update(wetted_metrics(case, run_dir, th, tau_lo, tau_hi))
    return {"metrics": flat, "times": per_time, "profiles": profiles, "probes": series,
            "tau_window": (tau_lo, tau_hi)}


# -- convergence ---------------------------------------------------------------------------------
def convergence_order(dx, values):
    """Observed order of a sequence of errors against a reference at decreasing dx.

    order_fit: least-squares slope of log|e| against log dx (e = error against theory);
    order_richardson: log(|e1 - e2| / |e2 - e3|) / log(r) for three resolutions of constant
    ratio r (needs no reference; None unless the sequence is monotone with shrinking differences).
    """
    dx = np.asarray(dx, float)
    e = np.array([np.nan if v is None else v for v in values], float)
    out = {"order_fit": None, "order_richardson": None}
    ok = np.isfinite(e) & (np.abs(e) > 0)
    if ok.sum() >= 2:
        out["order_fit"] = float(np.polyfit(np.log(dx[ok]), np.log(np.abs(e[ok])), 1)[0])
    if e.size == 3 and np.all(np.isfinite(e)):
        r = dx[0] / dx[1]
        d1, d2 = abs(e[0] - e[1]), abs(e[1] - e[2])
        monotone = (e[0] - e[1]) * (e[1] - e[2]) > 0
        if monotone and d1 > d2 and abs(dx[1] / dx[2] - r) < 1e-6 * r:
            out["order_richardson"] = float(math.log(d1 / d2) / math.log(r))
    return out


def list_snapshots(run_dir) -> list[str]:
    return sorted(glob.glob(str(Path(run_dir) / "pressure_distribution_t*.csv")))
