"""Error measures of the dam-break validation runs against experiment (seed study sec. 2.6); the
wedge's are in ``validation.metrics``.

MARIN gauges
    water height at each gauge against Kleefsman et al. (2005) (experiment with the box;
    ``reference_data.kleefsman_heights``), only for t <= ``DamBreak.comparable_until()``; the
    SPH series is interpolated at the experiment's sample times; errors on the nondimensional
    axis h/H (H = 0.55 m, the column height).
surge front
    martin-moyce preset: Z = x_front/a against T = t sqrt(2 g/a) of Martin & Moyce (1952, Fig. 3,
    n^2 = 2, a = 2.25 in and 1.125 in) and Koshizuka & Oka (1996, experiment and MPS), at the
    references' own points with 0 < T <= T_wall (the front reaching the far wall); relative
    error (Z_sph - Z_ref)/Z_ref, as in tests/cases/test_dam_break.py.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..io.files import read_csv
from ..theory import reference_data as ref


def marin_metrics(case, run_dir) -> dict:
    d = read_csv(Path(run_dir) / "gauges.csv")
    exp = ref.kleefsman_heights()
    H = case.column_height
    g = case.scheme.gravity
    windows = case.comparable_until()
    out, series = {}, {}
    for x in case.gauges_x:
        col = f"h_x{x:g}"
        tw = windows.get(col, 0.0)
        name = f"gauge_x{x:g}"
        if tw <= 0 or x not in exp.heights:
            out[f"{name}.comparable_until_s"] = 0.0
            continue
        sel = (exp.t <= min(tw, d["t"][-1])) & np.isfinite(exp.heights[x])
        h_sph = np.interp(exp.t[sel], d["t"], d[col])
        err = (h_sph - exp.heights[x][sel]) / H
        out[f"{name}.comparable_until_s"] = tw
        out[f"{name}.comparable_until_T"] = tw * math.sqrt(g / H)
        out[f"{name}.compared_until_s"] = float(min(tw, d["t"][-1]))  # less while a run is in progress
        out[f"{name}.rms_error_over_H"] = float(np.sqrt(np.mean(err ** 2))) if err.size else None
        out[f"{name}.max_error_over_H"] = float(np.max(np.abs(err))) if err.size else None
        out[f"{name}.mean_error_over_H"] = float(np.mean(err)) if err.size else None
        series[name] = {"t": d["t"], "h": d[col], "t_exp": exp.t, "h_exp": exp.heights[x], "window": tw}
    return {"metrics": out, "series": series}


FRONT_REFS = {
    "mm2.25in": lambda: ref.martin_moyce_front(2.25),
    "mm1.125in": lambda: ref.martin_moyce_front(1.125),
    "ko_exp": lambda: ref.koshizuka_oka_front("exp"),
    "ko_mps": lambda: ref.koshizuka_oka_front("mps"),
}


def front_series(case, run_dir):
    d = read_csv(Path(run_dir) / "front.csv")
    a = case.column_width
    T = d["t"] * math.sqrt(2 * case.scheme.gravity / a)
    Z = d["x_front"] / a
    hit = Z >= (case.tank_length - 1.5 * case.dx) / a
    T_wall = float(T[np.argmax(hit)]) if hit.any() else float(T[-1])
    return T, Z, T_wall


def front_metrics(case, run_dir) -> dict:
    T, Z, T_wall = front_series(case, run_dir)
    out = {"front_T_wall": T_wall}
    for key, load in FRONT_REFS.items():
        s = load()
        m = (s.x > 0) & (s.x <= T_wall)
        if not m.any():
            out[f"front_{key}.n_points"] = 0
            continue
        rel = (np.interp(s.x[m], T, Z) - s.y[m]) / s.y[m]
        out[f"front_{key}.n_points"] = int(m.sum())
        out[f"front_{key}.rms_rel_error"] = float(np.sqrt(np.mean(rel ** 2)))
        out[f"front_{key}.max_rel_error"] = float(np.max(np.abs(rel)))
        out[f"front_{key}.mean_rel_error"] = float(np.mean(rel))
    mm = [out.get(f"front_{k}.max_rel_error") for k in ("mm2.25in", "mm1.125in")]
    mm = [v for v in mm if v is not None]
    out["front_max_rel_error"] = max(mm) if mm else None
    rms = [out.get(f"front_{k}.rms_rel_error") for k in ("mm2.25in", "mm1.125in")]
    rms = [v for v in rms if v is not None]
    out["front_rms_rel_error"] = max(rms) if rms else None
    return {"metrics": out, "series": {"T": T, "Z": Z, "T_wall": T_wall}}


def reference_front_gap() -> float:
    """How far Koshizuka & Oka's MPS front runs ahead of the experiments (max relative
    difference at the experiments' points): the spread between inviscid simulation and
    experiment in the reference data themselves (as in tests/cases/test_dam_break.py)."""
    mps = ref.koshizuka_oka_front("mps")
    gaps = []
    for key in ("mm2.25in", "mm1.125in", "ko_exp"):
        s = FRONT_REFS[key]()
        m = (s.x > 0) & (s.x <= mps.x.max())
        gaps.append(float(np.max((np.interp(s.x[m], mps.x, mps.y) - s.y[m]) / s.y[m])))
    return max(gaps)
