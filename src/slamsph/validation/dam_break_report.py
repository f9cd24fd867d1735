"""The validation report's dam-break section (seed study sec. 2.6): the MARIN gauges against
Kleefsman et al. (2005) and the Martin & Moyce surge front, with their figures."""

from __future__ import annotations

from . import dam_break_metrics as DM
from .document import _pct
from .figures import plan_mm_ratio
from .plan import _dx_tag
from .records import _case
from .sources import SOURCES


def dam_break_section(d, plan, records, flat, figures) -> None:
    d.h(2, "Dam break (seed study section 2.6)")
    d.p("MARIN tank without the box: each gauge is compared with " + SOURCES["kleefsman"] + " only until "
        "DamBreak.comparable_until() (after that the box of the experiment can influence it); the gauge at "
        "x = 0.496 m lies beyond the box and is never comparable. Errors in h/H, H = 0.55 m. The tank is open: "
        "'out' counts the particles of the jets thrown over its walls, retired as they left (slamsph.state.OUT).")
    rows = []
    for dx, key in plan.marin:
        p = f"dam_break_marin_dx{_dx_tag(dx)}"
        case = _case(plan, key)
        for x in case.gauges_x:
            q = f"{p}.gauge_x{x:g}"
            if flat.get(f"{q}.rms_error_over_H") is None:
                continue
            partial = flat.get(f"{p}.partial_until_s")
            label = f"{dx * 1000:g} mm" + (f" (not finished: to t = {partial:.3f} s)" if partial is not None else "")
            rows.append([label, (records[key].get("summary") or {}).get("particles"),
                         flat.get(f"{p}.out_particles"), f"{x:g}",
                         flat.get(f"{q}.comparable_until_s"), flat.get(f"{q}.compared_until_s"),
                         flat.get(f"{q}.rms_error_over_H"), flat.get(f"{q}.max_error_over_H"),
                         flat.get(f"{q}.mean_error_over_H")])
    d.table(["dx", "particles", "out", "gauge x (m)", "comparable until t (s)", "compared until t (s)", "RMS error / H",
             "max error / H", "mean error / H"], rows)
    if "marin" in figures:
        d.img(figures["marin"], "MARIN gauges")
    d.p("Surge front (martin-moyce preset, a = 0.146 m, column 2a high in a 4a-long tank) against "
        + SOURCES["martin_moyce"] + " and " + SOURCES["koshizuka_oka"] + ", until the front reaches the wall. "
        f"Reference context: Koshizuka & Oka's own MPS front runs up to "
        f"{100 * flat['dam_break_martin_moyce.reference_mps_vs_experiment_gap']:.1f}% ahead of these experiments.")
    rows = []
    for dx, key in plan.martin_moyce:
        p = f"dam_break_martin_moyce_dx{_dx_tag(dx)}"
        for ref_key in DM.FRONT_REFS:
            q = f"{p}.front_{ref_key}"
            rows.append([f"a/{plan_mm_ratio(dx):.0f}", ref_key, flat.get(f"{q}.n_points"), _pct(flat.get(f"{q}.rms_rel_error")),
                         _pct(flat.get(f"{q}.max_rel_error")), _pct(flat.get(f"{q}.mean_rel_error")),
                         flat.get(f"{p}.front_T_wall")])
    d.table(["dx", "reference", "points", "RMS rel. error", "max rel. error", "mean rel. error", "T at the wall"], rows)
    if "front" in figures:
        d.img(figures["front"], "surge front")
