"""``slamsph theory ...`` command line: ``slamsph theory wedge --deadrise 30 [--out DIR] [--no-plot]``,
``slamsph theory table [--angles 7.5 10 ...] [--resolution R] [--out DIR]``,
``slamsph theory cylinder [--s-over-d 0.05 0.1 ...] [--diameter D --speed V --gravity G] [--out DIR]``.

:func:`register` adds the ``theory`` subcommand to an argparse subparsers object; the main CLI
calls ``args.func(args)``, which returns an exit code.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import numpy as np

from .wagner import check_deadrise, wedge

__all__ = ["register", "run_wedge", "run_table", "run_cylinder"]


def register(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser("theory", help="analytic and semi-analytic reference solutions")
    sub = p.add_subparsers(dest="theory_command", required=True, help="which reference: wedge, table, cylinder")
    w = sub.add_parser("wedge", help="wedge entry: similarity solution and Wagner theory")
    w.add_argument("--deadrise", type=float, required=True, help="deadrise angle in degrees [7.5, 80]")
    w.add_argument("--out", type=Path, default=Path("."), help="output directory for the plot")
    w.add_argument("--no-plot", action="store_true", help="do not write the PNG")
    w.add_argument("--resolution", type=float, default=None, help="similarity solver resolution")
    w.set_defaults(func=run_wedge)
    _register_table(sub)
    _register_cylinder(sub)
    return p


#: the first line of cylinder_cs.csv, by which a rerun knows the file is its own
CYLINDER_HEADER = "# slamming coefficient of a circular cylinder at constant speed (slamsph theory cylinder)"
CYLINDER_COLUMNS = (
    ("s_over_D", "keel penetration s below the undisturbed surface over the diameter D"),
    ("von_karman", "von Karman (1929), NACA TN 321: pi (1 - 2 s/D)"),
    ("wagner", "Wagner (1932), ZAMM 12: 2 pi, leading order in s/R"),
    ("mlm", "modified Logvinovich model (Korobkin 2004, Eur. J. Appl. Math. 15), 2D, no gravity; "
            "it collapses from s/D = 0.15 to 0 at 0.18, where Wagner's contact reaches the equator, "
            "and is nan past it"),
    ("campbell_weynberg", "Campbell & Weynberg (1980) fit of drop tests, as in DNV-RP-C205 sec. 8.3"),
    ("buoyancy", "rho g A(s) of the displaced water as a Cs, at the given D, V and g (in none of the above)"),
)


def _register_cylinder(sub):
    c = sub.add_parser(
        "cylinder", help="circular cylinder at constant speed: Cs = F / (0.5 rho V^2 D) by s/D",
        description="Print the slamming coefficient of a circular cylinder entering calm water at a "
                    "constant speed by the classical models (von Karman, Wagner), the modified "
                    "Logvinovich model and the Campbell & Weynberg fit, with the buoyancy of the "
                    "displaced water as a Cs, and write it as OUT/cylinder_cs.csv. "
                    "Exit status: 0 done, 2 bad input.")
    c.add_argument("--s-over-d", type=float, nargs="+", metavar="S_D",
                   default=[0.02, 0.05, 0.075, 0.1, 0.125, 0.15, 0.2, 0.3, 0.4],
                   help="penetrations s/D, each in [0, 1] (default: %(default)s)")
    c.add_argument("--diameter", type=float, default=0.2, help="D (m) for the buoyancy column")
    c.add_argument("--speed", type=float, default=2.0, help="V (m/s) for the buoyancy column")
    c.add_argument("--gravity", type=float, default=9.81, help="g (m/s^2) for the buoyancy column, >= 0")
    c.add_argument("--out", type=Path, default=Path("."), help="folder for cylinder_cs.csv")
    c.set_defaults(func=run_cylinder)


def _check_cylinder_args(args):
    from ..config import ConfigError

    for name, v, lo in (("--diameter", args.diameter, 0.0), ("--speed", args.speed, 0.0)):
        if not (math.isfinite(v) and v > lo):
            raise ConfigError(f"{name} = {v!r} must be a positive number")
    if not (math.isfinite(args.gravity) and args.gravity >= 0.0):
        raise ConfigError(f"--gravity = {args.gravity!r} must be a number >= 0")
    bad = [v for v in args.s_over_d if not (math.isfinite(v) and 0.0 <= v <= 1.0)]
    if bad:
        raise ConfigError(f"--s-over-d = {bad[0]!r} is outside [0, 1]")


def run_cylinder(args) -> int:
    """``slamsph theory cylinder``: bad input is a ConfigError (exit 2, one line naming the flag)."""
    from ..io.files import atomic_write_text, check_ours_or_absent, writable_folder
    from . import cylinder as cyl

    _check_cylinder_args(args)
    path = check_ours_or_absent(writable_folder(args.out, what="--out folder") / "cylinder_cs.csv",
                                CYLINDER_HEADER, what="the table")
    s = np.asarray(args.s_over_d, float)
    cols = {"s_over_D": s, "von_karman": cyl.von_karman(s), "wagner": cyl.wagner(s), "mlm": cyl.mlm(s),
            "campbell_weynberg": cyl.campbell_weynberg(s),
            "buoyancy": cyl.buoyancy_cs(s, diameter=args.diameter, speed=args.speed, gravity=args.gravity)}
    print(f"circular cylinder at constant speed, Cs = F / (0.5 rho V^2 D); buoyancy at D = {args.diameter:g} m, "
          f"V = {args.speed:g} m/s, g = {args.gravity:g} m/s^2")
    print("  ".join(f"{n:>17}" for n, _ in CYLINDER_COLUMNS))
    for i in range(s.size):
        print("  ".join(f"{cols[n][i]:17.4f}" if np.isfinite(cols[n][i]) else f"{'-':>17}" for n, _ in CYLINDER_COLUMNS))
    lines = [CYLINDER_HEADER] + [f"# {n}: {m}" for n, m in CYLINDER_COLUMNS] + [",".join(n for n, _ in CYLINDER_COLUMNS)]
    lines += [",".join(f"{cols[n][i]:.10g}" for n, _ in CYLINDER_COLUMNS)
              for i in range(s.size)]
    atomic_write_text(path, "\n".join(lines) + "\n")
    print(f"wrote {path}")
    return 0


def _register_table(sub):
    from .table import ANGLES

    t = sub.add_parser(
        "table", help="similarity solution beside the published values and Wagner's, by deadrise",
        description="Print the wedge similarity solution (cp_max, its height above the apex and "
                    "the calm level, force coefficient, spray root) for a list of deadrise angles "
                    "beside the published values (Zhao & Faltinsen 1993, Iafrati & Battistin, the "
                    "exact integral solution) and Wagner's theory, and write it as "
                    "OUT/similarity_table.csv. Exit status: 0 done, 2 bad input.")
    t.add_argument("--angles", type=float, nargs="+", default=list(ANGLES), metavar="DEG",
                   help="deadrise angles in degrees, each in [7.5, 80] (default: %(default)s)")
    t.add_argument("--resolution", type=float, default=None,
                   help="similarity solver resolution in [0.5, 4] (default: the solver's)")
    t.add_argument("--out", type=Path, default=Path("."), help="folder for similarity_table.csv")
    t.set_defaults(func=run_table)


def run_table(args) -> int:
    """``slamsph theory table``: bad input is a ConfigError (exit 2, one line naming the flag)."""
    from ..config import ConfigError
    from ..io.files import check_ours_or_absent, writable_folder
    from .similarity import DEADRISE_RANGE, DEFAULT_RESOLUTION, check_resolution
    from .table import TABLE_HEADER, format_table, rows, write_csv

    try:
        lo, hi = DEADRISE_RANGE
        angles = [check_deadrise(a, lo=lo, hi=hi, inclusive=True, name="--angles") for a in args.angles]
        res = DEFAULT_RESOLUTION if args.resolution is None else check_resolution(args.resolution, name="--resolution")
    except ValueError as exc:
        raise ConfigError(str(exc)) from None
    out = writable_folder(args.out, what="--out folder")
    check_ours_or_absent(Path(out) / "similarity_table.csv", TABLE_HEADER, what="the table")
    table = rows(angles, resolution=res)
    print(format_table(table))
    path = write_csv(table, Path(out) / "similarity_table.csv")
    print(f"wrote {path}")
    return 0


def _check_args(args) -> tuple[float, float]:
    """(deadrise, resolution) of ``theory wedge``, or ConfigError (exit 2) naming the flag."""
    from ..config import ConfigError
    from .similarity import DEADRISE_RANGE, DEFAULT_RESOLUTION, check_resolution

    lo, hi = DEADRISE_RANGE
    try:
        deg = check_deadrise(args.deadrise, lo=lo, hi=hi, inclusive=True, name="--deadrise")
        res = (DEFAULT_RESOLUTION if getattr(args, "resolution", None) is None
               else check_resolution(args.resolution, name="--resolution"))
    except ValueError as exc:
        raise ConfigError(f"{exc} (the range of the similarity solution)") from None
    if not args.no_plot:
        from ..io.files import writable_folder

        writable_folder(args.out, what="--out folder")
    return deg, res


def run_wedge(args) -> int:
    from .similarity import solve

    deg, res = _check_args(args)
    s = solve(deg, resolution=res)
    w = wedge(deg)
    print(f"wedge deadrise {deg:g} deg, constant-speed entry, no gravity")
    print("similarity solution (slamsph.theory.similarity, BEM with jet cut):")
    print(f"  cp_max            = {s.cp_max:.4f}")
    print(f"  zeta_at_cp_max    = {s.zeta_at_cp_max:.4f}   (zeta = z/(V tau) above the apex)")
    print(f"  zeta_spray_root   = {s.zeta_spray_root:.4f}")
    print(f"  force_coefficient = {s.force_coefficient:.4f}   (F/(rho V^3 tau), both faces)")
    print("Wagner (1932) first order:")
    print("  cp_max            = inf (inverse square-root singularity at the spray root)")
    print(f"  zeta_spray_root   = pi/2 = {math.pi / 2:.4f}")
    print(f"  force_coefficient = pi^3/(4 tan^2 beta) = {w.force_coefficient():.4f}")
    print(f"Wagner with quadratic term (Zhao, Faltinsen & Aarsnes 1996): cp_max = {w.cp_max('zfa'):.4f}"
          f" at zeta = {w.zeta_at_cp_max('zfa'):.4f}, force_coefficient = {w.force_coefficient('zfa'):.4f}")
    print(f"modified Logvinovich (Korobkin 2004): cp_max = {w.cp_max('mlm'):.4f}"
          f" at zeta = {w.zeta_at_cp_max('mlm'):.4f}, force_coefficient = {w.force_coefficient('mlm'):.4f}")
    if not args.no_plot:
        path = plot_wedge(s, w, Path(args.out))
        print(f"wrote {path}")
    return 0


def plot_wedge(s, w, out: Path) -> Path:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out.mkdir(parents=True, exist_ok=True)
    z = np.linspace(0.0, math.pi / 2, 800)[:-1]
    fig, ax = plt.subplots(figsize=(6.0, 4.2))
    ax.plot(s.zeta_body, s.cp_body, "k-", lw=2,
            label="similarity solution (Dobrovol'skaya 1969; slamsph BEM)")
    ax.plot(z, w.cp(z), "C0--", label="Wagner 1932, first order")
    ax.plot(z, w.cp(z, model="zfa"), "C1-.", label="Zhao, Faltinsen & Aarsnes 1996")
    ax.plot(z, w.cp(z, model="mlm"), "C2:", label="modified Logvinovich, Korobkin 2004")
    ax.set_ylim(0.0, 1.5 * s.cp_max)
    ax.set_xlim(0.0, max(1.8, s.zeta_cut))
    ax.set_xlabel(r"$\zeta = z/(V\tau)$ above the apex")
    ax.set_ylabel(r"$c_p = p/(\frac{1}{2}\rho V^2)$")
    ax.set_title(f"wedge entry, deadrise {s.deadrise_deg:g} deg")
    ax.legend(fontsize=7)
    fig.tight_layout()
    path = out / f"theory_wedge_{s.deadrise_deg:g}.png"
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
