"""Run the validation plan into ``OUT/runs/<key>``, compute the metrics, write the report.

Resumable (and ``--report-only`` reports a finished run only where its configuration is the
plan's: "stale" otherwise): a run folder that already holds ``summary.json`` (a finished run, stable or not) is
not run again (unless the summary says the run was interrupted or stopped and its checkpoint is
there: then it continues), provided its ``config.toml`` is the configuration the plan asks for (otherwise
the pipeline stops and says so, rather than mixing configurations). A run folder without
``summary.json`` but with a checkpoint of the same configuration (an interrupted run: the
runner writes one every ``output.checkpoint_every_s`` of wall time) continues from that
checkpoint; without a usable checkpoint it starts again from t = 0.
"""

from __future__ import annotations

import json
import time
import traceback
from pathlib import Path

from ..config import ConfigError
from ..runner import has_checkpoint_of, run_case, same_configuration
from ..simulation import InstabilityError
from .plan import build_plan


def _same_config(run_dir: Path, case) -> bool:
    path = run_dir / "config.toml"
    return path.exists() and same_configuration(path.read_text(encoding="utf-8"), case)


def _record(spec, run_dir: Path, **fields) -> dict:
    """A run's record for the report: which run, where, and ``fields``."""
    return {"key": spec.key, "label": spec.label, "run_dir": str(run_dir), "case": spec.case.name, **fields}


def run_one(spec, run_dir: Path, *, quiet: bool, log) -> dict:
    """Run one spec unless its folder is complete; returns its record for the report."""
    summary_path = run_dir / "summary.json"
    rec = _record(spec, run_dir)
    if summary_path.exists():
        if not _same_config(run_dir, spec.case):
            raise ConfigError(f"run folder {run_dir} holds a finished run with a different configuration; "
                              f"remove it or validate into another --out")
        summary = json.loads(summary_path.read_text(encoding="utf-8"))
        if not (summary.get("status") in ("interrupted", "stopped") and has_checkpoint_of(run_dir, spec.case)):
            rec["summary"] = summary
            rec["resumed"] = True
            log(f"[validate] {spec.key}: already done (summary.json), skipped")
            return rec
    resume = has_checkpoint_of(run_dir, spec.case)
    log(f"[validate] {spec.key}: {'resuming from its checkpoint' if resume else 'running'} ({spec.label})")
    t0 = time.perf_counter()
    try:
        result = run_case(spec.case, run_dir, force=True, quiet=quiet, resume=resume)
        rec["summary"] = result.summary
    except InstabilityError as exc:
        rec["error"] = f"unstable: {exc}"
        if summary_path.exists():
            rec["summary"] = json.loads(summary_path.read_text(encoding="utf-8"))
    except Exception as exc:  # keep going: the report says which run failed and why
        rec["error"] = f"{type(exc).__name__}: {exc}"
        rec["traceback"] = traceback.format_exc()
    rec["resumed"] = False
    rec["resumed_from_checkpoint"] = resume
    rec["pipeline_wall_s"] = time.perf_counter() - t0
    s = rec.get("summary") or {}
    log(f"[validate] {spec.key}: {s.get('status', 'failed')}, {s.get('particles', '?')} particles, "
        f"{s.get('steps', '?')} steps, {rec['pipeline_wall_s']:.1f} s" + (f" ({rec['error']})" if "error" in rec else ""))
    return rec


def run_validation(out, *, quick: bool = False, quiet: bool = True, only: list[str] | None = None,
                   report_only: bool = False, log=print, workers: int = 1,
                   threads: int | None = None) -> dict:
    """Run (or resume) the plan and write OUT/report.md, report.html, metrics.json and figures.

    ``only``: run just the runs whose key starts with one of these prefixes (the report is still
    written from whatever run folders exist). ``report_only``: run nothing. ``workers`` > 1:
    that many runs at a time, each in its own process with ``threads`` numba threads (default:
    the cores shared among the workers; ``validation.parallel``).
    """
    from .report import write_report

    out = Path(out)
    plan = build_plan("quick" if quick else "full")
    (out / "runs").mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    records = {}
    todo = {}
    for key, spec in plan.runs.items():
        run_dir = out / "runs" / key
        selected = only is None or any(key.startswith(p) for p in only)
        if report_only or not selected:
            rec = _record(spec, run_dir, resumed=True)
            if (run_dir / "summary.json").exists() and not _same_config(run_dir, spec.case):
                rec["error"] = "stale: its folder holds a run of another configuration (not reported)"
            elif (run_dir / "summary.json").exists():
                rec["summary"] = json.loads((run_dir / "summary.json").read_text(encoding="utf-8"))
            else:
                rec["error"] = "not run"
            records[key] = rec
            continue
        todo[key] = (spec, run_dir)
    if workers > 1 and len(todo) > 1:
        from .parallel import run_in_workers

        done = run_in_workers(todo, run_one, workers=workers, threads=threads, quiet=quiet, log=log)
        records.update(done.records)
        for key, error in done.failed.items():
            records[key] = _record(*todo[key], resumed=False, error=error)
    else:
        for key, (spec, run_dir) in todo.items():
            records[key] = run_one(spec, run_dir, quiet=quiet, log=log)
    records = {key: records[key] for key in plan.runs}  # the plan's order, whatever finished first
    pipeline_s = time.perf_counter() - t0
    return write_report(out, plan, records, pipeline_wall_s=pipeline_s, log=log)
