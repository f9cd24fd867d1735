"""Records of the validation runs: which finished, and their metrics (or why there are none)."""

from __future__ import annotations

import traceback
from pathlib import Path

from ..version import short


def _case(plan, key):
    return plan.runs[key].case


def _ok(records, key):
    r = records.get(key, {})
    s = r.get("summary")
    return s is not None and s.get("status") == "completed"


def _partial_until(records, key, csv_name):
    """Last time (s) in ``csv_name`` of a run that is not finished but has a checkpoint (a long run
    in progress, resumable), or None."""
    run_dir = Path(records.get(key, {}).get("run_dir", ""))
    if not ((run_dir / "checkpoint.npz").exists() and (run_dir / csv_name).exists()):
        return None
    from ..io.files import read_csv

    t = read_csv(run_dir / csv_name).get("t")
    return float(t[-1]) if t is not None and t.size > 1 else None


def _run_metrics(plan, records, key, fn, problems, log=None, partial_csv=None):
    """``fn(case, run_dir)`` of a completed run, or None with the reason added to ``problems``
    (and the traceback to ``log`` when the metrics fail). With ``partial_csv``, a run still in
    progress (checkpointed, not finished) is measured on what it has written so far, and the
    result says until when (``partial_until_s``)."""
    until = None
    if not _ok(records, key):
        until = _partial_until(records, key, partial_csv) if partial_csv else None
        if until is None:
            problems.append(f"{key}: no completed run ({records.get(key, {}).get('error', 'missing')})")
            return None
        problems.append(f"{key}: not finished; measured on its output until t = {until:.3f} s")
    try:
        r = fn(_case(plan, key), records[key]["run_dir"])
        if until is not None:
            r["metrics"]["partial_until_s"] = until
        return r
    except Exception as exc:
        problems.append(f"{key}: metrics failed: {exc}")
        if log is not None:
            log(traceback.format_exc())
        return None


def _run_wall(s: dict):
    """Wall time (s) of a run over all its sessions (a resumed run) where its checkpoints recorded
    it, else of its last session."""
    total = s.get("wall_time_total_s")
    return total if total is not None else s.get("wall_time_s")


def _run_wall_text(s: dict):
    """The runs table's cell: says when only the last session of a resumed run is known."""
    if s.get("wall_time_total_s") is None and s.get("resumed_from_step"):
        w = s.get("wall_time_s")
        return f"{w:.0f} (last session only)" if w is not None else None
    return _run_wall(s)


def _run_code_text(s: dict) -> str:
    """The commits a run's sessions ran, in order and without repeats ('not recorded' for
    sessions before runs recorded it)."""
    out = []
    for info in s.get("code_sessions") or [None]:
        t = short(info)
        if not out or out[-1] != t:
            out.append(t)
    return " + ".join(out)
