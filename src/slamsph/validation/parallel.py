"""Validation runs several at a time (``slamsph validate --workers N``): each run of the plan in
a worker process of its own (spawned: a fresh interpreter, not a fork of one whose numba threads
are running), ``threads`` numba threads each (default: the usable cores shared among the
workers, ``threads.threads_per_worker``, so that workers x threads never exceeds the cores:
issue 23). A worker compiles the loops of the schemes it runs (numba compiles per process).

Signals: an idle worker ignores SIGINT (a Ctrl-C reaches every process of the terminal's group);
a running one stops after its current step and writes its checkpoint (``runner.run_case``,
``interrupts.StopRequests``). The parent passes a SIGINT or SIGTERM it gets on to the workers
(as SIGINT: an idle worker ignores it), starts no further run, waits for the running ones to
save, and raises ``RunInterrupted`` for the first that stopped, so that the same command
continues the plan.
"""

from __future__ import annotations

import os
import signal
import threading
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass, field
from multiprocessing import get_context

from ..interrupts import RunInterrupted
from ..threads import threads_per_worker


#: in a worker: the parent's event that says "start no further run"
_stop_event = None


def _worker_start(threads: int, stop_event) -> None:
    import numba

    global _stop_event
    _stop_event = stop_event
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # a run takes SIGINT over while it lasts
    numba.set_num_threads(threads)


def _run(run_one, key, spec, run_dir, quiet):
    """``run_one(spec, run_dir, quiet=, log=)`` in a worker; an interruption comes back as data
    (``RunInterrupted`` does not survive pickling), a run not started after a stop as
    "skipped"."""
    if _stop_event is not None and _stop_event.is_set():
        return key, None, "skipped"
    try:
        return key, run_one(spec, run_dir, quiet=quiet, log=lambda s: print(s, flush=True)), None
    except RunInterrupted as exc:
        return key, None, (exc.signum, str(exc.run_dir), exc.step, exc.t)


@dataclass
class WorkerResults:
    """The records of the runs that ended, by key; the runs whose worker died (killed, out of
    memory), with the error."""

    records: dict = field(default_factory=dict)
    failed: dict = field(default_factory=dict)


def run_in_workers(todo: dict, run_one, *, workers: int, threads: int | None, quiet: bool,
                   log) -> WorkerResults:
    """The runs of ``todo`` ({key: (spec, run_dir)}), each made by ``run_one(spec, run_dir,
    quiet=, log=)`` (``pipeline.run_one``: a module-level function, pickled by its name),
    ``workers`` at a time (module docstring)."""
    per_run = threads_per_worker(workers, threads)
    log(f"[validate] {len(todo)} runs, {workers} at a time, {per_run} numba thread(s) each")
    results, stopped, signals = WorkerResults(), [], []
    context = get_context("spawn")
    stop = context.Event()
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context,
                               initializer=_worker_start, initargs=(per_run, stop))

    def forward(signum, frame):
        signals.append(signum)
        stop.set()
        for proc in list((getattr(pool, "_processes", None) or {}).values()):
            try:  # SIGINT: a running worker stops and saves, an idle one ignores it
                os.kill(proc.pid, signal.SIGINT)
            except OSError:
                pass

    main = threading.current_thread() is threading.main_thread()
    previous = {sig: signal.signal(sig, forward) for sig in (signal.SIGINT, signal.SIGTERM)} if main else {}
    try:
        keys = {pool.submit(_run, run_one, key, spec, run_dir, quiet): key for key, (spec, run_dir) in todo.items()}
        pending = set(keys)
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            if signals:
                for fut in pending:
                    fut.cancel()  # the runs not yet started
            for fut in done:
                if fut.cancelled():
                    continue
                try:
                    key, rec, interrupted = fut.result()
                except Exception as exc:  # the worker died
                    results.failed[keys[fut]] = f"worker process failed: {type(exc).__name__}: {exc}"
                    log(f"[validate] {keys[fut]}: {results.failed[keys[fut]]}")
                    continue
                if interrupted == "skipped":
                    continue
                if interrupted:
                    stopped.append(interrupted)
                else:
                    results.records[key] = rec
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    if stopped or signals:  # the signal this process got, else the one the first stopped run got
        plan_dir = str(next(iter(todo.values()))[1].parent)
        run_signum, run_dir, step, t = stopped[0] if stopped else (None, plan_dir, 0, 0.0)
        raise RunInterrupted(signals[0] if signals else run_signum, run_dir, step=step, t=t)
    return results
