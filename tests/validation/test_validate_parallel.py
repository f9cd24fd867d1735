"""``slamsph validate --workers N`` (``slamsph.validation.parallel``): the runs of the plan in
worker processes, and a Ctrl-C that stops the running ones cleanly (checkpoint and summary
written, the same command continues) and starts no further run."""

import json
import os
import signal
import threading
import time
from types import SimpleNamespace

import pytest

from slamsph.cases import StillWater
from slamsph.interrupts import RunInterrupted
from slamsph.validation.parallel import run_in_workers
from slamsph.validation.pipeline import run_one


def _todo(tmp_path, t_end, n):
    case = StillWater(dx=0.05, t_end=t_end).validate()
    return {f"sw{k}": (SimpleNamespace(key=f"sw{k}", label=f"still water {k}", case=case), tmp_path / f"sw{k}")
            for k in range(n)}


def test_runs_in_workers_give_their_records(tmp_path):
    todo = _todo(tmp_path, 0.02, 3)
    done = run_in_workers(todo, run_one, workers=2, threads=1, quiet=True, log=print)
    records = done.records
    assert sorted(records) == sorted(todo) and not done.failed
    for key, rec in records.items():
        assert "error" not in rec and rec["summary"]["status"] == "completed"
        assert json.loads((tmp_path / key / "summary.json").read_text())["threads"] == 1


def test_ctrl_c_stops_the_running_runs_and_starts_no_other(tmp_path):
    todo = _todo(tmp_path, 30.0, 3)  # far longer than the test waits

    def interrupt_once_both_run():
        deadline = time.monotonic() + 240
        while time.monotonic() < deadline:  # the runs' step loops have written rows
            rows = [(tmp_path / k / "gauges.csv") for k in ("sw0", "sw1")]
            if all(p.exists() and len(p.read_text().splitlines()) > 3 for p in rows):
                break
            time.sleep(0.2)
        os.kill(os.getpid(), signal.SIGINT)

    threading.Thread(target=interrupt_once_both_run, daemon=True).start()
    with pytest.raises(RunInterrupted) as info:
        run_in_workers(todo, run_one, workers=2, threads=1, quiet=True, log=print)
    assert info.value.signum == signal.SIGINT
    for key in ("sw0", "sw1"):  # stopped after a step, with what a resume needs
        summary = json.loads((tmp_path / key / "summary.json").read_text())
        assert summary["status"] == "interrupted" and (tmp_path / key / "checkpoint.npz").exists()
    assert not (tmp_path / "sw2").exists()  # never started


def _die(spec, run_dir, *, quiet, log):
    os._exit(3)  # a worker killed mid-run (out of memory, kill -9)


def test_a_worker_that_dies_gives_its_run_an_error_not_a_hang(tmp_path):
    done = run_in_workers(_todo(tmp_path, 0.02, 2), _die, workers=2, threads=1, quiet=True, log=print)
    assert not done.records and sorted(done.failed) == ["sw0", "sw1"]
    assert all("worker process failed" in e for e in done.failed.values())
