"""Key results of one finished run, as a flat dict for the sweep table.

From the run's ``summary.json``: particles, steps, wall time, the peak pressure coefficient of
every wedge probe and the peak slamming coefficient. Where a theory exists, the error against it:

- wedge entry (deadrise 10-80 deg): the slamming coefficient Cs = F / (rho V^3 tau), a
  least-squares fit of the vertical force to rho V^3 tau over the second half of the simulated
  penetration (before the spray root can reach the knuckle), against the similarity solution's
  force coefficient (``slamsph.theory.similarity``, Zhao & Faltinsen 1993); and the mean spray-root
  height z / (V tau) over the same window against the solution's root;
- cylinder (section case): its Cs against Campbell & Weynberg (1980) over s/D 0.05-0.4, as
  ``summary.json`` has it (``cases.section_entry.cylinder_cs_metrics``);
- dam break with a surge-front record: the largest relative error of the front against
  Martin & Moyce (1952), until the front reaches the wall (``validation.dam_break_metrics.front_metrics``).
"""

from __future__ import annotations

import json
import math
from pathlib import Path

RESULT_SUMMARY_KEYS = ("particles", "steps", "wall_time_s", "particle_steps_per_second")


def _theory_errors_wedge(case, run_dir: Path) -> dict:
    from ..theory import similarity
    from ..validation import metrics
    from ..validation.plan import THEORY_RESOLUTION, wagner_knuckle_tau

    lo, hi = similarity.DEADRISE_RANGE
    if not lo <= case.deadrise <= hi:
        return {}
    tau_end = case.t_end - case.impact_time()
    tau_hi = min(tau_end, 0.9 * wagner_knuckle_tau(case.deadrise, case.velocity, case.breadth))
    tau_lo = 0.5 * tau_hi
    if tau_hi <= 0:
        return {}
    sol = similarity.solve(case.deadrise, resolution=THEORY_RESOLUTION)
    th = {"force_coefficient": sol.force_coefficient, "zeta_spray_root": sol.zeta_spray_root}
    out = {"theory_cs": sol.force_coefficient}
    f = metrics.force_metrics(case, run_dir, th, tau_lo, tau_hi)
    out["cs"] = f.get("cs")
    out["cs_rel_error"] = f.get("cs_rel_error")
    if (run_dir / "wetted.csv").exists():
        w = metrics.wetted_metrics(case, run_dir, th, tau_lo, tau_hi)
        out["zeta_root"] = w.get("zeta_root")
        out["zeta_root_rel_error"] = w.get("wetted_rel_error")
    return out


def _theory_errors_dam_break(case, run_dir: Path) -> dict:
    from ..validation import dam_break_metrics as metrics

    if not (run_dir / "front.csv").exists():
        return {}
    m = metrics.front_metrics(case, run_dir)["metrics"]
    return {"front_max_rel_error": m.get("front_max_rel_error"),
            "front_rms_rel_error": m.get("front_rms_rel_error")}


def key_results(case, run_dir) -> dict:
    """The flat result dict of the run in ``run_dir`` (empty when it has no summary)."""
    run_dir = Path(run_dir)
    path = run_dir / "summary.json"
    if not path.exists():
        return {}
    s = json.loads(path.read_text(encoding="utf-8"))
    out = {k: s.get(k) for k in RESULT_SUMMARY_KEYS}
    out["t_reached"] = s.get("t_end")
    for k, v in s.items():
        # cs_cw_*: a cylinder's Cs against Campbell & Weynberg (1980), from the section case
        if k.startswith(("peak_cp_", "cs_cw_")) or k in ("peak_slamming_coefficient", "cs_mean_window"):
            out[k] = v
    if s.get("status") == "completed":
        try:
            if case.name == "wedge":
                out.update(_theory_errors_wedge(case, run_dir))
            elif case.name == "dam-break":
                out.update(_theory_errors_dam_break(case, run_dir))
        except Exception as exc:  # a result we cannot compute must not lose the run's others
            out["theory_error"] = f"{type(exc).__name__}: {exc}"
    return {k: (None if isinstance(v, float) and not math.isfinite(v) else v) for k, v in out.items()}
