"""Run a sweep on Dask (``dask.distributed``): a local cluster by default, or an existing one.

Local cluster: ``LocalCluster(n_workers = cores, threads_per_worker = 1, processes = True)``
(the cores this process may use, ``threads.usable_cores``, unless ``workers`` says otherwise)
and every task calls ``numba.set_num_threads(cores // workers)`` (at most ``numba_threads``),
so that the runs together never ask for more threads than there are cores: one busy thread too
many makes every parallel loop of a run wait for a descheduled thread (issue 23). The count is
not put in the workers' environment as NUMBA_NUM_THREADS: a worker imports numba (and may start
its thread pool, the compiled loops being loaded from the disk cache) before the nanny's
environment applies, and numba's next compilation then refused the changed variable
("Cannot set NUMBA_NUM_THREADS ... once the threads have been launched"). On an existing
cluster each task calls ``numba.set_num_threads(numba_threads)`` (default 1; with one worker
per node, pass ``numba_threads`` = cores per node).

Existing cluster (``scheduler = "tcp://HOST:PORT"``): the client connects to it and submits
the same tasks. The workers must have slamsph installed and must see ``out`` at the same path
(a shared file system), since every run writes its own folder there.

Resumable: before submitting, each point's folder is looked at: a finished run of the same
configuration is not run again (its results are read back from disk); a folder with a
checkpoint of the same configuration is continued from it by the worker; a folder holding a
run of a different configuration is reported as a failed point rather than overwritten.
``sweep.csv`` is rewritten (atomically) after every run that ends, so killing the sweep loses
at most the runs in progress, and those continue from their last checkpoint. Ctrl-C (or SIGTERM
to ``slamsph sweep``) loses less: the runs in progress are asked to stop (a Dask ``Event`` they
look at about once a second; the workers of the local cluster also turn their own Ctrl-C into
that request), each finishes its step and writes its checkpoint and CSVs, the table records them
as interrupted (waiting at most ``STOP_WAIT_S``), and the same command continues them.

Nothing to run (every point finished before, or invalid): no cluster is started; the table and
the plots are rewritten from the run folders.
"""

from __future__ import annotations

import json
import logging
import os
import time
import uuid
from dataclasses import dataclass, field
from pathlib import Path

from ..config import ConfigError
from ..io.files import atomic_write_json
from .progress import SweepProgress
from .table import write_table

#: status of a point in the table
PENDING, RUNNING = "pending", "running"
#: after Ctrl-C, how long the sweep waits for the runs in progress to write their checkpoints (s)
STOP_WAIT_S = 60.0


@dataclass
class SweepResult:
    out: Path
    rows: list
    table: Path
    plots: list = field(default_factory=list)
    submitted: int = 0  # runs handed to the cluster in this call (0: nothing to run)

    def count(self, status: str) -> int:
        return sum(1 for r in self.rows if r["status"] == status)


def _base_row(point) -> dict:
    return {"index": point.index, "key": point.key, **point.params, "status": PENDING, "error": None,
            "action": None, "wall_s": None}


def _prior_state(point, run_dir: Path):
    """(row updates, submit?) from what the point's folder already holds."""
    from ..runner import same_configuration
    from .results import key_results

    summary = run_dir / "summary.json"
    config = run_dir / "config.toml"
    if summary.exists():
        have = config.read_text(encoding="utf-8") if config.exists() else ""
        if not same_configuration(have, point.case):
            return {"status": "failed", "action": "none",
                    "error": f"{run_dir} holds a run of a different configuration; remove it or "
                             "sweep into another --out"}, False
        s = json.loads(summary.read_text(encoding="utf-8"))
        if s.get("status") == "completed":
            return {"status": "completed", "action": "skipped", "wall_s": s.get("wall_time_s"),
                    **key_results(point.case, run_dir)}, False
        if s.get("status") == "unstable":
            return {"status": "unstable", "action": "skipped", "error": s.get("error"),
                    **key_results(point.case, run_dir)}, False
    return {}, True


def _connect(scheduler: str | None, workers: int | None, timeout: float = 20.0,
             numba_threads: int | None = None):
    """(client, cluster or None, threads per run). A local cluster's workers share the usable
    cores: each gets ``threads.threads_per_worker`` numba threads (``numba_threads`` at most),
    so that workers x threads never exceeds the cores; on an existing cluster each run takes
    ``numba_threads`` (default 1), limited by its worker's NUMBA_NUM_THREADS."""
    from distributed import Client, LocalCluster

    if scheduler:
        try:
            return Client(scheduler, timeout=f"{timeout}s"), None, numba_threads or 1
        except (OSError, TimeoutError, ValueError) as exc:
            raise ConfigError(f"cannot reach the Dask scheduler at {scheduler}: {exc}") from None
    from ..threads import threads_per_worker, usable_cores

    n = workers or usable_cores()
    if n < 1:
        raise ConfigError(f"workers = {n} must be >= 1")
    threads = threads_per_worker(n, numba_threads)
    import dask

    # runs are long: hand a worker a new run only when it is free (no pre-assignment), so a
    # worker that finishes early is never left idle while another has a queue
    with dask.config.set({"distributed.scheduler.worker-saturation": 1.0}):
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.WARNING,
                               env={"OMP_NUM_THREADS": "1"})
    client = Client(cluster)
    from .stop import StopOnSigint

    client.register_plugin(StopOnSigint(), name="slamsph-stop-on-sigint")
    return client, cluster, threads


def _record(row: dict, fut, prog) -> None:
    """Put the record of a finished future into its table row."""
    try:
        rec = fut.result()
    except Exception as exc:  # the worker died (KilledWorker) or the task failed to start
        rec = {"status": "failed", "error": f"{type(exc).__name__}: {exc}"}
    row.update(status=rec.get("status", "failed"), error=rec.get("error"),
               action="resumed" if rec.get("resumed") else "ran", wall_s=rec.get("wall_s"))
    row.update(rec.get("results") or {})
    if rec.get("wall_s") is not None:
        prog.record_wall(rec["wall_s"])


def _stop_runs(client, futures, rows, event_name, prog, wait_s) -> None:
    """After Ctrl-C: ask the runs to stop, wait (at most ``wait_s``) for them to write their
    checkpoints, record them, cancel what is left."""
    from distributed import Event, wait

    try:
        Event(event_name, client=client).set()
        wait(list(futures), timeout=wait_s)
    except (KeyboardInterrupt, Exception):  # a second Ctrl-C, the timeout, a scheduler gone
        pass
    for fut, p in futures.items():
        row = rows[p.key]
        if row["status"] != PENDING:
            continue
        if fut.done():
            _record(row, fut, prog)
        else:
            fut.cancel()
            row.update(status="interrupted", error="interrupted before it wrote a checkpoint")


def run_sweep(sweep, out, *, scheduler: str | None = None, workers: int | None = None,
              client=None, numba_threads: int | None = None, progress: bool = True, plots: bool = True,
              stream=None, connect_timeout: float = 20.0) -> SweepResult:
    """Run every point of ``sweep`` (a ``spec.Sweep``) into ``out/<key>``; write
    ``out/sweep.csv``, ``out/sweep.json`` and the plots. ``client``: an existing
    ``distributed.Client`` (then ``scheduler`` and ``workers`` are ignored)."""
    from ..runner import case_config_text
    from .task import run_point

    out = Path(out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_json(out / "sweep.json", {
        "name": sweep.name, "mode": sweep.mode, "parameters": sweep.parameters,
        "vary": {k: list(v) for k, v in sweep.vary.items()}, "base_case": sweep.base_case.name,
        "points": [{"index": p.index, "key": p.key, "params": p.params, "error": p.error}
                   for p in sweep.points]})
    rows = {p.key: _base_row(p) for p in sweep.points}
    to_run = []
    for p in sweep.points:
        if p.error is not None:
            rows[p.key].update(status="failed", action="none", error=p.error)
            continue
        text = case_config_text(p.case)
        upd, submit = _prior_state(p, out / p.key)
        rows[p.key].update(upd)
        if submit:
            to_run.append((p, text))
    table = out / "sweep.csv"
    write_table(table, sweep.parameters, list(rows.values()))
    prog = SweepProgress(len(sweep.points), quiet=not progress, stream=stream)
    own = client is None
    cluster = None
    futures = {}
    stop_name = f"slamsph-stop-{sweep.name}-{uuid.uuid4().hex[:8]}"
    try:
        if to_run:
            if own:
                client, cluster, numba_threads = _connect(scheduler, workers, connect_timeout, numba_threads)
            for p, text in to_run:
                fut = client.submit(run_point, text, str(out / p.key), numba_threads=numba_threads or 1,
                                    stop_event=stop_name, key=f"{stop_name}-{p.key}", pure=False)
                futures[fut] = p
            prog.set_workers(sum(client.nthreads().values()))
        prog.update(rows.values(), running=0)
        if futures:
            _wait_for_runs(client, futures, rows, prog, lambda: write_table(table, sweep.parameters,
                                                                              list(rows.values())),
                           local=cluster is not None)
    except KeyboardInterrupt as exc:
        from ..interrupts import Interrupted

        if futures:
            _stop_runs(client, futures, rows, stop_name, prog, STOP_WAIT_S)
        write_table(table, sweep.parameters, list(rows.values()))
        prog.close(rows.values())
        stopped = sum(1 for r in rows.values() if r["status"] == "interrupted")
        raise Interrupted(f"sweep interrupted; {stopped} runs stopped (their checkpoints and CSVs are "
                          f"written), the table is {table}", getattr(exc, "signum", 2)) from None
    finally:
        if own and client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    write_table(table, sweep.parameters, list(rows.values()))
    prog.close(rows.values())
    made = []
    if plots:
        from .plots import sweep_plots
        made = sweep_plots(out, sweep.parameters, list(rows.values()), case=sweep.base_case)
    return SweepResult(out, list(rows.values()), table, made, submitted=len(futures))


def _wait_for_runs(client, futures, rows, prog, write, *, local: bool = False) -> None:
    """Record each run as it ends (the table rewritten each time), the display kept moving. On
    this machine's own cluster (``local``) a run that ends interrupted stops the sweep."""
    from distributed import as_completed

    pending = as_completed(list(futures), with_results=False)
    last_poll = 0.0
    while not pending.is_empty():
        # poll with a short timeout so the display keeps moving between finished runs
        batch = pending.next_batch(block=False)
        if not batch:
            time.sleep(0.2)
            if time.monotonic() - last_poll > 1.0:
                last_poll = time.monotonic()
                prog.update(rows.values(), running=_running(client, futures))
            continue
        for fut in batch:
            _record(rows[futures[fut].key], fut, prog)
            write()
        prog.update(rows.values(), running=_running(client, futures))
        if local and any(rows[futures[fut].key]["status"] == "interrupted" for fut in batch):
            # a run stopped by its own SIGINT (Ctrl-C reaches the whole process group): stop the
            # sweep as if this process had seen it, which it may not have (measured in CI: the
            # runs stopped, the sweep went on and exited 1 instead of 130)
            raise KeyboardInterrupt


def _running(client, futures) -> int:
    """How many of our tasks a worker is executing now (from the scheduler)."""
    try:
        processing = client.processing()
    except Exception:
        return 0
    ours = {f.key for f in futures if not f.done()}
    threads = client.nthreads()
    # a worker may hold more tasks than threads (queued on it): count at most one per thread
    return sum(min(threads.get(w, 1), sum(1 for k in keys if k in ours)) for w, keys in processing.items())
