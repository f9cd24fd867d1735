"""``slamsph validate [--quick] [--out DIR] [--only PREFIX ...] [--report-only] [--workers N]
[--threads N]``."""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path


def register(subparsers) -> argparse.ArgumentParser:
    p = subparsers.add_parser(
        "validate", help="run the validation cases and write a report (report.md, metrics.json)",
        description="Run the validation cases (wedge entry 30/45 deg against the similarity solution, a "
                    "resolution study, a sensitivity study to c0 and the density treatment, the MARIN and "
                    "Martin & Moyce dam breaks against experiments), then write DIR/report.md, "
                    "DIR/report.html, DIR/metrics.json and DIR/figures/*.png. Resumable: a run folder "
                    "DIR/runs/<key> holding summary.json is not run again.")
    p.add_argument("--out", type=Path, default=None,
                   help="output folder (default runs/validate-quick or runs/validate)")
    p.add_argument("--quick", action="store_true",
                   help="coarse resolutions: the same pipeline in a few minutes (CI)")
    p.add_argument("--only", nargs="*", metavar="PREFIX",
                   help="run only the runs whose key starts with one of these (e.g. wedge30 marin)")
    p.add_argument("--report-only", action="store_true", help="run nothing; rewrite the report from DIR/runs")
    p.add_argument("--workers", type=int, default=1,
                   help="runs at a time, each in its own process (default 1)")
    p.add_argument("--threads", type=int,
                   help="numba threads per run (default: all cores, shared among the --workers)")
    p.add_argument("--verbose", action="store_true", help="progress output of every run")
    p.add_argument("--list", action="store_true", help="print the plan (keys and labels) and exit")
    p.set_defaults(func=cmd_validate)
    return p


def _check_args(args, plan, out: Path) -> None:
    """ConfigError (exit 2) for flags that would run nothing or write a report of nothing."""
    import numba

    from ..config import ConfigError
    from ..io.files import writable_folder

    if args.workers < 1:
        raise ConfigError(f"--workers {args.workers} must be >= 1")
    if args.threads is not None and not 1 <= args.threads <= numba.config.NUMBA_NUM_THREADS:
        raise ConfigError(f"--threads {args.threads} must be from 1 to {numba.config.NUMBA_NUM_THREADS}")
    if args.only is not None:
        if not args.only:
            raise ConfigError("--only needs at least one prefix of a run key (see --list)")
        for prefix in args.only:
            if not any(key.startswith(prefix) for key in plan.runs):
                raise ConfigError(f"--only {prefix}: no run of the {plan.mode} plan starts with it "
                                  f"(the keys: slamsph validate{' --quick' if args.quick else ''} --list)")
    if args.report_only and not any((out / "runs" / key / "summary.json").exists() for key in plan.runs):
        raise ConfigError(f"--report-only: {out} holds no run of the {plan.mode} plan ({out / 'runs'}/<key>/"
                          f"summary.json); check --out{'' if args.quick else ' (and --quick)'}")
    writable_folder(out, what="--out folder")


def cmd_validate(args) -> int:
    from .plan import build_plan

    plan = build_plan("quick" if args.quick else "full")
    if args.list:
        for key, spec in plan.runs.items():
            print(f"{key:40s} {spec.label}")
        return 0
    out = args.out or Path("runs") / ("validate-quick" if args.quick else "validate")
    _check_args(args, plan, out)
    if args.threads:
        import numba

        numba.set_num_threads(args.threads)
    from ..interrupts import RunInterrupted
    from .pipeline import run_validation

    try:
        res = run_validation(out, quick=args.quick, quiet=not args.verbose, only=args.only,
                             report_only=args.report_only, log=lambda s: print(s, flush=True),
                             workers=args.workers, threads=args.threads)
    except RunInterrupted as exc:  # the run in progress has its checkpoint: the same command continues
        again = ["slamsph", "validate", "--out", str(out)] + (["--quick"] if args.quick else [])
        if args.only:
            again += ["--only", *args.only]
        if args.workers > 1:
            again += ["--workers", str(args.workers)]
        if args.threads:
            again += ["--threads", str(args.threads)]
        exc.resume_command = " ".join(shlex.quote(a) for a in again)
        raise
    for key, t in res["targets"].items():
        v = t["value"]
        print(f"  {t['status']:6s} {key} = {'n/a' if v is None else f'{100 * v:+.1f}%'} (limit {100 * t['limit_abs']:g}%)")
    for p in res["problems"]:
        print(f"  problem: {p}", file=sys.stderr)
    print(f"report: {out / 'report.md'}")
    return 0
