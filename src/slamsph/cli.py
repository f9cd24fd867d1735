"""Command line: ``slamsph run | init | plot | animate | cases | bench | theory | validate``."""

from __future__ import annotations

import argparse
import errno
import sys
from pathlib import Path

from .config import ConfigError


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors (exit status 2), as every other bad input gets."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see '{self.prog} --help')\n")


def _add_run(sub):
    p = sub.add_parser("run", help="run a built-in case or a case file",
                       description="Run a case and write its run folder: config.toml (the resolved "
                                   "configuration), CSVs of probes/gauges/front, summary.json, PNG "
                                   "plots, particle frames (output.frame_dt) and checkpoints. Flags "
                                   "override the case file's fields. Exit status: 0 done, 2 bad "
                                   "input, 3 the run went unstable.",
                       epilog="examples: slamsph run dam-break --preset buchner --dx 0.01;  "
                              "slamsph init still-water > sw.toml && slamsph run sw.toml;  "
                              "slamsph run --resume runs/dam-break")
    p.add_argument("case", nargs="?",
                   help="built-in case name (see 'slamsph cases') or a case file NAME.toml "
                        "(see 'slamsph init'); optional with --resume")
    p.add_argument("--preset", help="case preset (dam-break: marin, buchner, martin-moyce); the "
                                    "case file's fields override the preset's")
    p.add_argument("--dx", type=float, help="particle spacing (m), > 0")
    p.add_argument("--t-end", type=float, help="simulated end time (s), > 0")
    p.add_argument("--deadrise", type=float, help="wedge: deadrise angle (deg), in (0, 90)")
    p.add_argument("--velocity", type=float, help="wedge: entry speed (m/s, downward positive)")
    p.add_argument("--motion", choices=["imposed", "free"],
                   help="wedge: imposed speed, or free fall under gravity and the fluid force")
    p.add_argument("--mass", type=float, help="wedge, --motion free: mass per unit width (kg/m)")
    p.add_argument("--heel", type=float,
                   help="wedge, section: roll angle at t = 0 (deg, counter-clockwise); a wedge's "
                        "|heel| must stay below its deadrise, a section's below 90 and the whole "
                        "section above the water (raise gap with --set)")
    p.add_argument("--horizontal-velocity", type=float, dest="horizontal_velocity",
                   help="wedge, section: horizontal speed (m/s, +x): oblique entry")
    p.add_argument("--v0", type=float, dest="v0",
                   help="wedge, --motion free: speed at t = 0 (m/s, downward positive); sets velocity")
    p.add_argument("--out", help="run folder (default runs/<case>)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override any field by dotted name, e.g. --set scheme.kernel=wendland, "
                        "--set output.frame_dt=0.01 (s), --set gauges_x=[0.5,1.0] (m); units as in "
                        "'slamsph init CASE'")
    p.add_argument("--resume", metavar="RUN_FOLDER",
                   help="continue the stopped or killed run in RUN_FOLDER from its checkpoint "
                        "(its config.toml; only --t-end and output.* may change)")
    p.add_argument("--max-steps", type=int, help="stop after this many steps in all (counted from "
                                                 "step 0); the run can be resumed")
    p.add_argument("--backend", choices=["cpu", "cuda"],
                   help="where the force loops run (scheme.backend; cuda needs a GPU)")
    p.add_argument("--scheme", choices=["default", "seed", "fourtakas"],
                   help="start from a named scheme: default (Riemann solver), seed (the seed study's: MLS "
                        "filter, no Riemann solver) or fourtakas (the previous default: Fourtakas "
                        "diffusion); --set scheme.NAME=VALUE changes it further")
    p.add_argument("--force", action="store_true", help="overwrite an existing run folder")
    p.add_argument("--quiet", action="store_true", help="no progress output")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    p.set_defaults(func=_cmd_run)


def _load_case(args):
    """The case the run command describes: a case file or a built-in name, then the flags."""
    from .casefile import load_case_file, loads_saved_case, looks_like_file
    from .cases import make_case
    from .overrides import apply_overrides, set_field

    fields = {}
    if args.dx is not None:
        fields["dx"] = args.dx
    if args.t_end is not None:
        fields["t_end"] = args.t_end
    for flag in ("deadrise", "velocity", "motion", "mass", "heel", "horizontal_velocity"):
        if getattr(args, flag, None) is not None:
            fields[flag] = getattr(args, flag)
    if getattr(args, "v0", None) is not None:
        if args.velocity is not None:
            raise ConfigError("give --v0 or --velocity, not both (--v0 sets velocity)")
        fields["velocity"] = args.v0
    if args.resume:
        _check_resume_flags(args)
    if args.case is None:
        if not args.resume:
            raise ConfigError("run: give a case name or a case file (or --resume RUN_FOLDER)")
        path = Path(args.resume) / "config.toml"
        if not path.is_file():
            raise ConfigError(f"--resume {args.resume}: not a run folder (no config.toml)")
        case = loads_saved_case(path.read_text(encoding="utf-8"), source=str(path))
    elif looks_like_file(args.case):
        case = load_case_file(args.case, preset=args.preset)
    else:
        case = make_case(args.case, preset=args.preset)
    for k, v in fields.items():
        case = set_field(case, k, v)
    if getattr(args, "scheme", None) is not None:
        if args.resume:
            raise ConfigError("--scheme cannot change the physics of a resumed run")
        import dataclasses

        from .config import SchemeConfig

        case = dataclasses.replace(case, scheme=dataclasses.replace(
            SchemeConfig.named(args.scheme), backend=case.scheme.backend))
    case = apply_overrides(case, args.set)
    if getattr(args, "backend", None) is not None:
        case = set_field(case, "scheme.backend", args.backend)
    return case.validate()


#: what a resumed run may change (the rest is the run's physics)
RESUMABLE = ("t_end", "output.", "max_out_fraction")


def _check_resume_flags(args) -> None:
    """--resume keeps the run's physics: a flag or --set that would change it is refused before
    the configuration is checked (whose own messages would not say why)."""
    for flag in ("dx", "deadrise", "velocity", "motion", "mass", "v0", "preset", "backend"):
        if getattr(args, flag, None) is not None:
            raise ConfigError(f"--{flag.replace('_', '-')} cannot change on --resume: the run's physics is "
                              f"fixed (only --t-end, --set output.NAME=... and --set max_out_fraction=... may change)")
    for pair in args.set:
        name = pair.split("=", 1)[0].strip()
        if not name.startswith(RESUMABLE):
            raise ConfigError(f"--set {name} cannot change on --resume: the run's physics is fixed (only "
                              f"--t-end, --set output.NAME=... and --set max_out_fraction=... may change)")


def _cmd_run(args) -> int:
    from .runner import NothingToResume, run_case

    if args.max_steps is not None and args.max_steps < 0:
        raise ConfigError(f"--max-steps = {args.max_steps} must be >= 0")
    case = _load_case(args)
    if args.resume:
        if args.out and Path(args.out) != Path(args.resume):
            raise ConfigError(f"--out {args.out} and --resume {args.resume}: a resumed run stays in its folder")
        out = Path(args.resume)
    else:
        out = Path(args.out) if args.out else Path("runs") / case.name
    try:
        result = run_case(case, out, force=args.force, quiet=args.quiet, max_steps=args.max_steps,
                          plots=False if args.no_plots else None, resume=bool(args.resume))
    except NothingToResume as exc:
        print(f"slamsph: {exc}")
        return 0
    s = result.summary
    print(f"{case.name}: {s['particles']} particles ({s['fluid_particles']} fluid), {s['steps']} steps, "
          f"t = {s['t_end']:.4g} s, c0 = {s['c0']:.3g} m/s")
    print(f"speed: {(s['particle_steps_per_second'] or 0) / 1e6:.2f} M particle-steps/s in the step loop "
          f"({s['loop_time_s']:.1f} s), {(s['particle_steps_per_wall_second'] or 0) / 1e6:.2f} M by wall "
          f"clock ({s['wall_time_s']:.1f} s with set-up, compilation and output)")
    echo = s.get("acoustic_echo_t")
    if echo is not None and s["t_end"] > echo:
        reach = case.echo_free_reach()
        print(f"note: from t = {echo:.4g} s the impact's pressure wave, carried at c0 = {s['c0']:.3g} m/s, is back "
              f"at the body from the tank's walls and floor: the loads after it carry its echo (a tank "
              f"{2 * reach:.3g} m wide and {reach:.3g} m deep keeps it out to t = {s['t_end']:.4g} s)")
    print(f"run folder: {result.run_dir}")
    if s["status"] == "stopped":
        print(f"stopped at step {s['steps']}; continue with: slamsph run --resume {result.run_dir}")
    for pth in result.plots:
        print(f"  plot: {pth}")
    return 0


def _add_init(sub):
    p = sub.add_parser("init", help="print a commented case file of all fields with defaults and units",
                       description="Print a case file (TOML) of every field of CASE with its default "
                                   "and units, to edit and run: slamsph init dam-break > my.toml; "
                                   "slamsph run my.toml")
    p.add_argument("case", help="built-in case name (see 'slamsph cases'), or 'sweep' for a sweep file")
    p.add_argument("--preset", help="start from this preset's values (dam-break: marin, buchner, "
                                    "martin-moyce)")
    p.set_defaults(func=_cmd_init)


def _cmd_init(args) -> int:
    from .casefile import template

    if args.case == "sweep":
        from .sweep.spec import TEMPLATE

        if args.preset:
            raise ConfigError("--preset applies to a case, not to 'init sweep'")
        sys.stdout.write(TEMPLATE)
        return 0
    sys.stdout.write(template(args.case, preset=args.preset))
    return 0


def _add_plot(sub):
    p = sub.add_parser("plot", help="redraw the plots of a finished run",
                       description="Rebuild the case from RUN_FOLDER/config.toml and redraw its PNG "
                                   "plots from the run's CSVs.")
    p.add_argument("run_folder", help="a run folder written by 'slamsph run'")
    p.set_defaults(func=_cmd_plot)


def _run_folder_case(folder: str):
    from .casefile import load_case_file

    run_dir = Path(folder)
    if not (run_dir / "config.toml").is_file():
        raise ConfigError(f"{run_dir} is not a run folder (no config.toml)")
    return run_dir, load_case_file(run_dir / "config.toml")


def _cmd_plot(args) -> int:
    from .io.files import writable_folder

    run_dir, case = _run_folder_case(args.run_folder)
    writable_folder(run_dir, what="run folder")
    made = case.plots(run_dir)
    if not made:
        print(f"{case.name}: no plots for this case (or no data in {run_dir})")
    for pth in made:
        print(f"plot: {pth}")
    return 0


def _add_animate(sub):
    p = sub.add_parser("animate", help="write a GIF or MP4 of a run's particle frames",
                       description="Animate the particle frames of RUN_FOLDER (written when the run "
                                   "had output.frame_dt > 0): fluid coloured by pressure (Pa).")
    p.add_argument("run_folder", help="a run folder with frames.pvd")
    p.add_argument("--out", help="animation file, .gif (default RUN_FOLDER/animation.gif) or .mp4 "
                                 "(needs ffmpeg)")
    p.add_argument("--fps", type=int, default=10, help="frames per second of the animation (default 10)")
    p.add_argument("--every", type=int, default=1, help="use every N-th particle frame (default 1)")
    p.set_defaults(func=_cmd_animate)


def _cmd_animate(args) -> int:
    from .report.animate import animate_run

    run_dir = Path(args.run_folder)
    if not run_dir.is_dir():
        raise ConfigError(f"{run_dir} is not a run folder")
    out = animate_run(run_dir, args.out, fps=args.fps, every=args.every)
    print(f"animation: {out}")
    return 0


def _add_cases(sub):
    p = sub.add_parser("cases", help="list the built-in cases")
    p.set_defaults(func=_cmd_cases)


def _cmd_cases(args) -> int:
    from .cases import CASES

    for name, cls in CASES.items():
        doc = (cls.__doc__ or "").strip().splitlines()[0].replace("``", "")
        print(f"{name:14s} {doc}")
        presets = getattr(cls, "presets", ())
        if presets:
            print(f"{'':14s} presets (--preset): {', '.join(presets)} (default {presets[0]})")
    print("slamsph init CASE prints a case's fields with defaults and units")
    return 0


def _add_bench(sub):
    from .bench import BENCH_DESCRIPTIONS

    cases = "; ".join(f"{k}: {v}" for k, v in BENCH_DESCRIPTIONS.items())
    p = sub.add_parser("bench", help="print particle-steps per second of a fixed case",
                       description=f"Benchmark a fixed case (JIT compilation excluded). Cases: {cases}.")
    p.add_argument("--case", help=f"one of {', '.join(BENCH_DESCRIPTIONS)} (default dam-break; not "
                                  f"with --scaling)")
    p.add_argument("--steps", type=int, default=100, help="timed steps (>= 1)")
    p.add_argument("--dx", type=float, help="override the particle spacing (m)")
    p.add_argument("--threads", type=int, help="numba threads, from 1 to the cores numba sees "
                                               "(default: all)")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE",
                   help="override a field, e.g. --set scheme.sps_gradient=current")
    p.add_argument("--probe-every", type=int, default=1,
                   help="sample the case's measurements every N steps (default 1, as a run)")
    p.add_argument("--backend", choices=["cpu", "cuda"], help="force backend (default: the scheme's, cpu)")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument("--scaling", action="store_true",
                   help="cost per particle-step vs N (still water, N = 1e4 .. 3e5): CSV + PNG in --out")
    p.add_argument("--large", action="store_true", help="with --scaling: add N = 1e6 (minutes)")
    p.add_argument("--out", default="benchmarks/results", help="with --scaling: output folder")
    from .bench import main as bench_main

    p.set_defaults(func=bench_main)


def build_parser() -> argparse.ArgumentParser:
    from . import __version__

    parser = Parser(prog="slamsph", description="2D WCSPH for water entry and violent free-surface flows.")
    parser.add_argument("--version", action="version", version=f"slamsph {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    _add_run(sub)
    _add_init(sub)
    _add_plot(sub)
    _add_animate(sub)
    _add_cases(sub)
    _add_bench(sub)
    try:
        from .theory.cli import register
    except ImportError:
        register = None
    if register is not None:
        register(sub)
    from .validation.cli import register as register_validate

    register_validate(sub)
    from .sweep.cli import register as register_sweep

    register_sweep(sub)
    return parser


_WRITE_ERRNOS = (errno.EROFS, errno.ENOSPC, errno.EDQUOT)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    from .interrupts import Interrupted
    from .runner import RunFolderExists
    from .simulation import InstabilityError

    try:
        return int(args.func(args) or 0)
    except (ConfigError, RunFolderExists) as exc:
        print(f"slamsph: error: {exc}", file=sys.stderr)
        return 2
    except InstabilityError as exc:
        print(f"slamsph: the run went unstable: {exc}", file=sys.stderr)
        return 3
    except OSError as exc:  # the machine's part: a folder one cannot write, a full disk
        if not (isinstance(exc, PermissionError) or exc.errno in _WRITE_ERRNOS):
            raise
        where = f" {exc.filename}" if exc.filename else ""
        print(f"slamsph: error: cannot write{where}: {exc.strerror}", file=sys.stderr)
        return 2
    except Interrupted as exc:
        print(f"slamsph: {exc}", file=sys.stderr)
        if exc.resume_command:
            print(f"continue with: {exc.resume_command}", file=sys.stderr, flush=True)
        return exc.exit_status
    except KeyboardInterrupt:
        print("\nslamsph: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
