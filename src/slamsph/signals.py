"""Time signals of a run's measurements, shared by the cases (summary.json), the reports and the
validation: the centred moving average, the peak of a probe record that is robust to the
start-up transient of a probe that just got wet, and the section's smoothed slamming
coefficient. Below cases, report and validation; imports nothing of them.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .io.files import read_csv

#: window of the centred moving average of probe and force records (s)
MOVING_AVERAGE_S = 1e-3
#: Cs of a section is compared with Campbell & Weynberg over this range of s/D (after the first
#: instants, which a particle method cannot resolve, and before the section is half immersed)
CS_WINDOW = (0.05, 0.4)
#: and with the modified Logvinovich model (theory.cylinder.mlm) over this part of it, short of
#: s/D = 0.17-0.18, where Wagner's contact nears the equator and the model's positive pressure
#: vanishes (theory.cylinder.MLM_LAST_S_OVER_D)
CS_MLM_WINDOW = (0.05, 0.15)
#: the section's force is averaged over this window (s) before the comparison: dynamic
#: boundaries are noisy
CS_SMOOTHING_S = 1e-3
#: a probe's first samples after it gets wet are left out of its peak for this long (s): at
#: dx = 5 mm the 9 cm probe of the 30 deg wedge first reads 38-40 kPa (cp ~ 20), falling to
#: the 5-10 kPa that follow within 0.7 ms (the jet's first particles pressed against the face)
WET_SETTLE_S = 1e-3


def moving_average(t: np.ndarray, y: np.ndarray, window: float = MOVING_AVERAGE_S):
    """Centred moving average of the finite samples over ``window`` seconds (sample mean);
    returns (t, y, y_avg, valid) of the finite samples, ``valid`` where the whole window lies
    inside the record of finite samples."""
    t = np.asarray(t, float)
    y = np.asarray(y, float)
    ok = np.isfinite(y) & np.isfinite(t)
    t, y = t[ok], y[ok]
    if t.size == 0:
        return t, y, y.copy(), np.zeros(0, bool)
    cs = np.concatenate([[0.0], np.cumsum(y)])
    lo = np.searchsorted(t, t - 0.5 * window, side="left")
    hi = np.searchsorted(t, t + 0.5 * window, side="right")
    avg = (cs[hi] - cs[lo]) / np.maximum(hi - lo, 1)
    valid = (t - 0.5 * window >= t[0]) & (t + 0.5 * window <= t[-1])
    return t, y, avg, valid


@dataclass(frozen=True)
class Peak:
    """The peak of a probe record (``probe_peak``); value None when there is none."""

    value: float | None
    t: float | None
    raw_max: float | None   # the largest raw sample, start-up transient included
    raw_max_t: float | None
    wet_from: float | None  # the first wet sample


#: how ``probe_peak`` takes a peak, for summary.json
PEAK_METHOD = (f"peak_p_<probe>: the largest {MOVING_AVERAGE_S * 1e3:g} ms centred moving average of "
               f"the probe's wet samples, leaving out the first {WET_SETTLE_S * 1e3:g} ms after it first "
               f"reads wet (the start-up transient of a probe the jet reaches) and windows that run "
               f"past the record; null when too little is left; peak_p_raw_<probe>: the largest raw "
               f"sample, transient included; wet_from_<probe>: its first wet sample (s)")


def probe_peak(t: np.ndarray, p: np.ndarray, *, window: float = MOVING_AVERAGE_S,
               settle: float = WET_SETTLE_S) -> Peak:
    """The peak of the probe record p(t) (NaN while dry), robust to the start-up transient of a
    probe that just got wet (``PEAK_METHOD``)."""
    t = np.asarray(t, float)
    p = np.asarray(p, float)
    wet = np.isfinite(p) & np.isfinite(t)
    if not wet.any():
        return Peak(None, None, None, None, None)
    k_raw = int(np.argmax(np.where(wet, p, -np.inf)))
    raw = (float(p[k_raw]), float(t[k_raw]))
    t0 = float(t[wet][0])
    keep = wet & (t >= t0 + settle)
    tt, _, avg, valid = moving_average(t[keep], p[keep], window)
    if not valid.any():
        return Peak(None, None, *raw, t0)
    k = int(np.argmax(np.where(valid, avg, -np.inf)))
    return Peak(float(avg[k]), float(tt[k]), *raw, t0)


def probe_peaks(t: np.ndarray, columns: dict, scale: float) -> dict:
    """summary.json entries of the probe columns ``p_<name>`` (Pa): peak_p_<name>,
    peak_p_<name>_t, peak_cp_<name> (the peak over ``scale`` = 0.5 rho V^2; None where the scale
    is 0, a body that meets the water at rest), peak_p_raw_<name>, peak_p_raw_<name>_t,
    wet_from_<name>, and probe_peak_method."""
    out = {}
    for col, p in columns.items():
        if not col.startswith("p_"):
            continue
        pk = probe_peak(t, p)
        if pk.wet_from is None:
            continue
        name = col[2:]
        out[f"peak_{col}"] = pk.value
        out[f"peak_{col}_t"] = pk.t
        out[f"peak_cp_{name}"] = None if pk.value is None or not scale > 0 else pk.value / scale
        out[f"peak_p_raw_{name}"] = pk.raw_max
        out[f"peak_p_raw_{name}_t"] = pk.raw_max_t
        out[f"wet_from_{name}"] = pk.wet_from
    if out:
        out["probe_peak_method"] = PEAK_METHOD
    return out


def smoothed_cs(run_dir):
    """(s/D, Cs) of a section run from its force.csv, the force averaged over ``CS_SMOOTHING_S``."""
    f = read_csv(Path(run_dir) / "force.csv")
    ok = np.isfinite(f["Cs"]) & (f["tau"] > 0)
    t, cs, sd = f["t"][ok], f["Cs"][ok], f["s_over_D"][ok]
    if t.size < 3:
        return sd, cs
    _, _, avg, _ = moving_average(t, cs, CS_SMOOTHING_S)   # cs is finite here: same samples as t
    return sd, avg
