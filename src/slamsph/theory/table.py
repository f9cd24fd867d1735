"""The similarity-solution table beside the published values and Wagner's theory.

:func:`rows` gives, per deadrise, this package's similarity solution
(:mod:`slamsph.theory.similarity`), the published values where they exist
(:func:`slamsph.theory.reference_data.similarity_published`: Zhao & Faltinsen 1993, Iafrati &
Battistin, the exact integral solution of Wang & Faltinsen 2017) with the relative differences,
and Wagner-type theory (:mod:`slamsph.theory.wagner`).  ``slamsph theory table`` prints it and
writes it as CSV.  Heights are over ``V tau``: ``zeta`` from the apex, ``eta = zeta - 1`` from the
calm-water level (the published tables give ``eta``).
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

from . import reference_data
from .similarity import DEFAULT_RESOLUTION, solve
from .wagner import wedge

ANGLES = (7.5, 10.0, 20.0, 30.0, 40.0, 45.0, 60.0)

#: (column, meaning) in the order of the CSV
COLUMNS = (
    ("beta_deg", "deadrise (deg)"),
    ("cp_max", "similarity solution: largest p/(0.5 rho V^2)"),
    ("zeta_at_cp_max", "its height above the apex over V tau (0: at the apex)"),
    ("eta_at_cp_max", "its height above the calm-water level over V tau"),
    ("force_coefficient", "F/(rho V^3 tau), both faces"),
    ("zeta_spray_root", "spray root (turnover point) above the apex over V tau"),
    ("jet_root_thickness", "distance of the turnover point from the body over V tau"),
    ("cp_max_ZF", "Zhao & Faltinsen (1993), via Iafrati & Battistin Table 1"),
    ("cp_max_rel_ZF", "cp_max / cp_max_ZF - 1"),
    ("eta_max_ZF", "Zhao & Faltinsen (1993): height of the maximum above the calm level"),
    ("eta_rel_ZF", "eta_at_cp_max / eta_max_ZF - 1"),
    ("cp_max_IB", "Iafrati & Battistin, Table 1"),
    ("eta_max_IB", "Iafrati & Battistin, Table 1"),
    ("cp_max_EIM", "exact integral solution (Wang & Faltinsen 2017, in Jain et al. 2022)"),
    ("cp_max_rel_EIM", "cp_max / cp_max_EIM - 1"),
    ("wagner_cp_max_zfa", "Wagner with the quadratic term (Zhao, Faltinsen & Aarsnes 1996), 1 + kappa^2"),
    ("wagner_zeta_at_cp_max_zfa", "its height above the apex"),
    ("wagner_force", "Wagner (1932) first order, pi^3/(4 tan^2 beta)"),
    ("wagner_zeta_spray_root", "Wagner (1932): pi/2"),
    ("resolution", "solver resolution"),
    ("seconds", "solver time when computed (s; cached solutions keep theirs)"),
)


def _rel(a, b):
    return a / b - 1.0 if math.isfinite(b) and b != 0.0 else math.nan


def row(deadrise: float, *, resolution: float = DEFAULT_RESOLUTION) -> dict:
    """One row of the table (keys: :data:`COLUMNS`; NaN where nothing is published)."""
    s = solve(deadrise, resolution=resolution)
    w = wedge(deadrise)
    pub = reference_data.similarity_published_row(deadrise) or {}
    get = lambda k: pub.get(k, math.nan)  # noqa: E731
    at_apex = s.zeta_at_cp_max == 0.0
    return {
        "beta_deg": float(deadrise), "cp_max": s.cp_max, "zeta_at_cp_max": s.zeta_at_cp_max,
        "eta_at_cp_max": s.eta_at_cp_max, "force_coefficient": s.force_coefficient,
        "zeta_spray_root": s.zeta_spray_root, "jet_root_thickness": s.jet_root_thickness,
        "cp_max_ZF": get("Cp_max_ZF"), "cp_max_rel_ZF": _rel(s.cp_max, get("Cp_max_ZF")),
        "eta_max_ZF": get("eta_max_ZF"),
        "eta_rel_ZF": math.nan if at_apex else _rel(s.eta_at_cp_max, get("eta_max_ZF")),
        "cp_max_IB": get("Cp_max_IB"), "eta_max_IB": get("eta_max_IB"),
        "cp_max_EIM": get("Cp_max_EIM"), "cp_max_rel_EIM": _rel(s.cp_max, get("Cp_max_EIM")),
        "wagner_cp_max_zfa": w.cp_max("zfa"), "wagner_zeta_at_cp_max_zfa": w.zeta_at_cp_max("zfa"),
        "wagner_force": w.force_coefficient(), "wagner_zeta_spray_root": w.zeta_spray_root,
        "resolution": s.resolution, "seconds": s.seconds,
    }


def rows(angles=ANGLES, *, resolution: float = DEFAULT_RESOLUTION) -> list[dict]:
    return [row(a, resolution=resolution) for a in angles]


def _f(v, fmt):
    return "-".rjust(int(fmt.split(".")[0])) if not math.isfinite(v) else format(v, fmt)


def _pct(v):
    return "-" if not math.isfinite(v) else f"{100 * v:+.2f}%"


def format_table(table: list[dict]) -> str:
    """The table as text, one line per deadrise."""
    head = (f"{'beta':>5} {'cp_max':>9} {'ZF':>8} {'diff':>7} {'EIM':>7} {'diff':>7} {'IB':>7}"
            f" | {'zeta_max':>8} {'eta_max':>8} {'ZF':>7} {'diff':>7} {'IB':>7}"
            f" | {'F/rhoV3t':>9} {'Wagner':>8} | {'root':>6} {'d_root':>6} | {'ZFA cp':>7}")
    lines = [
        "similarity solution of constant-speed wedge entry (slamsph.theory.similarity) beside the",
        "published values (ZF: Zhao & Faltinsen 1993; IB: Iafrati & Battistin; EIM: exact integral",
        "solution, Wang & Faltinsen 2017) and Wagner-type theory; zeta = z/(V tau) above the apex,",
        "eta = zeta - 1 above the calm-water level; zeta_max = 0: the maximum is at the apex",
        head, "-" * len(head)]
    for r in table:
        lines.append(
            f"{r['beta_deg']:5.1f} {r['cp_max']:9.4f} {_f(r['cp_max_ZF'], '8.3f')} {_pct(r['cp_max_rel_ZF']):>7}"
            f" {_f(r['cp_max_EIM'], '7.2f')} {_pct(r['cp_max_rel_EIM']):>7} {_f(r['cp_max_IB'], '7.2f')}"
            f" | {r['zeta_at_cp_max']:8.4f} {r['eta_at_cp_max']:8.4f} {_f(r['eta_max_ZF'], '7.4f')}"
            f" {_pct(r['eta_rel_ZF']):>7} {_f(r['eta_max_IB'], '7.4f')}"
            f" | {r['force_coefficient']:9.4f} {r['wagner_force']:8.3f}"
            f" | {r['zeta_spray_root']:6.4f} {r['jet_root_thickness']:6.4f} | {r['wagner_cp_max_zfa']:7.3f}")
    lines.append(f"Wagner's spray root: zeta = pi/2 = {math.pi / 2:.4f}; root: the turnover point "
                 "(slamsph.theory.similarity docstring); resolution "
                 f"{table[0]['resolution']:g}" if table else "")
    return "\n".join(lines)


#: the first line of similarity_table.csv, by which a rerun knows the file is its own
TABLE_HEADER = ("# similarity solution of constant-speed wedge entry without gravity "
                "(slamsph.theory.similarity) beside published values and Wagner-type theory")


def write_csv(table: list[dict], path: Path) -> Path:
    """Write the table as CSV with a ``#`` header naming the columns and sources."""
    from ..io.files import check_ours_or_absent

    path = check_ours_or_absent(path, TABLE_HEADER, what="the table")
    with open(path, "w", newline="", encoding="utf-8") as f:
        f.write(TABLE_HEADER + "\n")
        for name, meaning in COLUMNS:
            f.write(f"# {name}: {meaning}\n")
        w = csv.writer(f)
        w.writerow([c for c, _ in COLUMNS])
        for r in table:
            w.writerow(["" if not math.isfinite(r[c]) else f"{r[c]:.10g}" for c, _ in COLUMNS])
    return path
