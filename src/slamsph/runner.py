"""Run a case: build it, step it to t_end, sample its measurements on schedule, and write the
run folder (config.toml, the measurement CSVs, summary.json, plots, particle frames,
checkpoints). ``run_case(..., resume=True)`` continues a stopped run from its checkpoint."""

from __future__ import annotations

import dataclasses
import os
import time
from dataclasses import dataclass, field
from pathlib import Path

import numba

from . import __version__
from .io import checkpoint as ckpt_io
from .io.files import CsvLog, atomic_write_json, atomic_write_text
from .interrupts import RunInterrupted, StopRequests
from .io.toml import dumps as toml_dumps
from .progress import Progress
from .schedules import StepInterval, TimeInterval
from .simulation import InstabilityError, Simulation
from .state import BODY, FLUID, WALL
from . import threads as _threads
from .threads import ThreadTuner
from .version import code_version


class RunFolderExists(FileExistsError):
    """The run folder cannot be used: it holds a run (without --force), files slamsph did not
    write, or it is the working directory or above it (exit status 2)."""


class NothingToResume(Exception):
    """``--resume`` of a run that is complete at the t_end asked for (nothing is changed)."""


@dataclass
class RunResult:
    run_dir: Path
    summary: dict
    simulation: Simulation
    plots: list = field(default_factory=list)


def prepare_run_dir(out: str | Path, *, force: bool) -> Path:
    """The empty folder ``out`` for a new run. An existing, non-empty one is refused, or with
    ``force`` emptied of a slamsph run's own files (``io.run_folder``): never of anything else,
    never the working directory or a folder above it, never through a symbolic link."""
    from .io.files import writable_folder
    from .io.run_folder import ForeignFiles, clear_run_folder

    out = Path(out)
    if os.path.lexists(out):
        if out.is_symlink():
            raise RunFolderExists(f"run folder {out} is a symbolic link; give the folder itself "
                                  f"({out.resolve()}) or another --out")
        if not out.is_dir():
            raise RunFolderExists(f"run folder {out} exists and is not a folder; choose another --out")
        if any(out.iterdir()):
            if not force:
                raise RunFolderExists(f"run folder {out} exists and is not empty; pass --force to "
                                      f"replace the run in it")
            here = Path.cwd().resolve()
            if out.resolve() == here or out.resolve() in here.parents:
                raise RunFolderExists(f"--force never clears the working directory or a folder "
                                      f"above it (--out {out}); give a run folder below it")
            writable_folder(out, what="run folder")
            try:
                clear_run_folder(out)
            except ForeignFiles as exc:
                raise RunFolderExists(f"run folder {out} holds {exc.path}, which slamsph did not write; "
                                      f"--force replaces only a run's own files: move it or choose "
                                      f"another --out") from None
    return writable_folder(out, what="run folder")


def case_config_text(case) -> str:
    return f"# slamsph {__version__} resolved configuration\ncase = \"{case.name}\"\n" + toml_dumps(case)


class Recorder:
    """Samples a list of measurements into one CSV file."""

    def __init__(self, path: Path, case, measurements, *, truncate_to: int | None = None):
        self.case = case
        self.measurements = measurements
        cols = list(case.time_columns())
        for m in measurements:
            cols.extend(m.columns)
        self.log = CsvLog(path, cols, truncate_to=truncate_to)

    def sample(self, sim) -> None:
        row = list(self.case.time_values(sim.t))
        for m in self.measurements:
            row.extend(m.sample(sim))
        self.log.write(row)


def output_hooks(case) -> list:
    """Step hooks the output configuration asks for (particle frames)."""
    hooks = []
    if case.output.frame_dt > 0:
        from .io.vtk import FrameWriter

        hooks.append(FrameWriter(case.output.frame_dt))
    return hooks


def same_configuration(saved_text: str, case) -> bool:
    """Whether a saved configuration (a run folder's config.toml, a checkpoint's) describes
    ``case``: compared as case objects, so that a folder written before a field was added (and
    which therefore lacks it) still matches when the new field's default keeps the old behaviour,
    and reads as the old behaviour where the default has changed (``casefile.loads_saved_case``)."""
    from .casefile import loads_saved_case

    try:
        return loads_saved_case(saved_text) == case
    except Exception:  # unreadable, or a field this version does not know
        return False


def has_checkpoint_of(run_dir, case) -> bool:
    """True when ``run_dir`` holds a readable checkpoint of the configuration ``case``, so that
    ``run_case(..., resume=True)`` can continue it."""
    path = Path(run_dir) / ckpt_io.CHECKPOINT
    if not path.exists():
        return False
    try:
        return same_configuration(ckpt_io.load_checkpoint(path).meta.get("config") or "", case)
    except Exception:  # a damaged checkpoint: the caller starts again rather than fails
        return False


def check_resume_config(case, saved_text: str):
    """A resumed run may change t_end, output.* and max_out_fraction (a limit that stops the run,
    not physics), nothing that would change the physics; returns the saved case."""
    from .casefile import loads_saved_case
    from .config import ConfigError

    saved = loads_saved_case(saved_text, source="the checkpoint's configuration")
    if type(saved) is not type(case):
        raise ConfigError(f"case = {case.name!r} does not match the checkpoint's case {saved.name!r}")
    same = dataclasses.replace(case, t_end=saved.t_end, output=saved.output,
                               max_out_fraction=saved.max_out_fraction)
    if same != saved:
        diff = [f.name for f in dataclasses.fields(case) if getattr(same, f.name) != getattr(saved, f.name)]
        raise ConfigError(f"on --resume only t_end, output.* and max_out_fraction may change; {', '.join(diff)} differ "
                          f"from the checkpoint's configuration")
    return saved


def check_resume_time(case, saved, ckpt, run_dir) -> None:
    """A resumed run goes on from the checkpoint's time: a t_end it has reached is refused, and
    a complete run asked to go to its own t_end has nothing to do (NothingToResume)."""
    from .config import ConfigError

    if ckpt.t < case.t_end - 1e-12:
        return
    if ckpt.meta.get("status") == "completed" and case.t_end == saved.t_end:
        raise NothingToResume(f"the run in {run_dir} is complete (t = {ckpt.t:.6g} s, t_end = {case.t_end:g} s): "
                              f"nothing to resume; give --t-end T > {ckpt.t:.6g} to extend it")
    raise ConfigError(f"t_end = {case.t_end:g} s: the run in {run_dir} is already at t = {ckpt.t:.6g} s and a "
                      f"resumed run goes on from there; give --t-end T > {ckpt.t:.6g}")


def run_case(case, out: str | Path, *, force: bool = False, quiet: bool = False,
             max_steps: int | None = None, check_every: int = 20, plots: bool | None = None,
             resume: bool = False, should_stop=None, tune_threads: bool = True) -> RunResult:
    """Run ``case`` into the folder ``out``; returns the summary and the final simulation.

    ``tune_threads``: pick the thread count of the steps by timing them (``threads.ThreadTuner``:
    on a machine that other work shares, one thread can beat two); the answers do not depend on it.

    ``resume``: continue the run in ``out`` from its checkpoint (CSVs are cut back to the rows
    they had at the checkpoint and appended to). ``max_steps`` counts from step 0.
    SIGINT or SIGTERM (in the main thread), or ``should_stop()`` returning true (asked about
    once a second), ends the run after the current step: the checkpoint, the CSVs and
    summary.json (status "interrupted") are written, no plots, and ``RunInterrupted`` is raised.
    """
    from .io.files import writable_folder
    from .scheme import check_backend_available

    case.validate()
    check_backend_available(case.scheme)  # before anything is written
    ckpt = None
    if resume:
        run_dir = Path(out)
        ckpt = ckpt_io.load_checkpoint(run_dir / ckpt_io.CHECKPOINT)
        saved = check_resume_config(case, ckpt.meta["config"])
        check_resume_time(case, saved, ckpt, run_dir)
        writable_folder(run_dir, what="run folder")
    else:
        run_dir = prepare_run_dir(out, force=force)
    config_text = case_config_text(case)
    atomic_write_text(run_dir / "config.toml", config_text)
    t_start = time.perf_counter()
    c0 = case.speed_of_sound()
    setup = case.build(c0)
    sim = Simulation(setup.particles, case.scheme, dx=case.dx, c0=c0, domain=setup.domain,
                     bodies=setup.bodies, mirror=setup.mirror, max_out_fraction=case.max_out_fraction)
    rows = ckpt.meta["csv_rows"] if ckpt else {}
    recorders = {name: Recorder(run_dir / name, case, ms, truncate_to=rows.get(name) if ckpt else None)
                 for name, ms in case.measurements().items()}
    sched = TimeInterval(case.output.probe_dt)
    hooks = list(getattr(case, "step_hooks", lambda: [])()) + output_hooks(case)

    def sample():
        sim.update_cells()
        for r in recorders.values():
            r.sample(sim)

    # wall time of the sessions before this one (a resumed run), as far as checkpoints recorded it
    wall_before = float(ckpt.meta.get("wall_time_total_s") or 0.0) if ckpt else 0.0
    wall_known = ckpt is None or ckpt.meta.get("wall_time_total_s") is not None
    # the code of every session of the run (None for sessions before this was recorded)
    code_sessions = (list(ckpt.meta.get("code_sessions") or [None]) if ckpt else []) + [code_version()]

    def write_checkpoint(name=ckpt_io.CHECKPOINT, status="running"):
        for r in recorders.values():  # the rows the checkpoint counts are on disk before it
            r.log.sync()
        meta = {"config": config_text, "status": status, "slamsph_version": __version__,
                "wall_time_total_s": wall_before + time.perf_counter() - t_start,
                "code_sessions": code_sessions,
                "probe_next_time": sched.next_time,
                "csv_rows": {n: r.log.rows for n, r in recorders.items()},
                "hooks": [h.checkpoint_state() if hasattr(h, "checkpoint_state") else None
                          for h in hooks]}
        return ckpt_io.save_checkpoint(run_dir / name, sim, meta=meta)

    if ckpt is None:
        sample()
        sched.due(0.0)
        for hook in hooks:
            hook.start(sim, run_dir)
    else:
        ckpt_io.restore(sim, ckpt)
        sched.next_time = ckpt.meta["probe_next_time"]
        states = ckpt.meta.get("hooks", [])
        for k, hook in enumerate(hooks):
            state = states[k] if k < len(states) else None
            if state is not None and hasattr(hook, "resume"):
                hook.resume(sim, run_dir, state)
            else:
                hook.start(sim, run_dir)
    steps_start = sim.step_count
    progress = Progress(case.t_end, sim.particles.n, quiet=quiet, label=f"{case.name} ",
                        t_start=sim.t, steps_start=steps_start)
    checkpoints = ckpt_io.CheckpointSchedule(case.output.checkpoint_every_steps,
                                             case.output.checkpoint_every_s)
    checkpoint_bytes = None
    t_loop = time.perf_counter()
    status = "completed"
    error = None
    checker = StepInterval(check_every)
    signum = None
    stops = StopRequests(should_stop)
    # the threads set when the run starts are the most the tuner tries: a sweep's or a validation
    # worker's share of the cores (workers x threads <= cores, issue 23), or ``--threads``
    tuner = ThreadTuner(max_threads=numba.get_num_threads()) if tune_threads else None
    with stops:
        try:
            while (sim.t < case.t_end - 1e-12 and (max_steps is None or sim.step_count < max_steps)
                   and stops.requested is None):
                t_step = time.perf_counter()
                sim.step()
                if checker.due(sim.step_count):
                    sim.check()
                if sched.due(sim.t):
                    sample()
                for hook in hooks:
                    hook.after_step(sim, run_dir)
                if checkpoints.due(sim.step_count):
                    sim.check()  # never checkpoint a state that is already unstable
                    checkpoint_bytes = write_checkpoint()
                    checkpoints.done()
                progress.update(sim.t, sim.step_count, sim.dt)
                if tuner is not None:
                    tuner.step_done(time.perf_counter() - t_step)
            sim.check()
            reached = sim.t >= case.t_end - 1e-12
            signum = None if reached else stops.requested  # read once: a late signal changes nothing
            if signum is not None:
                status = "interrupted"
            elif not reached:
                status = "stopped"  # max_steps reached
            checkpoint_bytes = write_checkpoint(status=status)
        except InstabilityError as exc:
            status = "unstable"
            error = (f"{exc}; outputs so far are kept, the state at this step is in "
                     f"{run_dir / ckpt_io.UNSTABLE_CHECKPOINT}")
            write_checkpoint(ckpt_io.UNSTABLE_CHECKPOINT, status="unstable")
        finally:
            for r in recorders.values():
                r.log.close()
        progress.close(sim.t, sim.step_count, sim.dt)
        loop_time = time.perf_counter() - t_loop
        for hook in hooks:
            hook.finish(sim, run_dir)
        summary = _summary(case, sim, status=status, error=error, ckpt=ckpt, steps_start=steps_start,
                           code_sessions=code_sessions, checkpoint_bytes=checkpoint_bytes,
                           wall=time.perf_counter() - t_start, wall_before=wall_before,
                           wall_known=wall_known, loop_time=loop_time, c0=c0)
        if tuner is not None:
            summary["thread_tuning"] = tuner.summary()
        extra = getattr(case, "summary_extra", None)
        if extra is not None:
            summary.update(extra(run_dir, sim))
        atomic_write_json(run_dir / "summary.json", summary)
    if status == "interrupted":
        raise RunInterrupted(signum, run_dir, step=sim.step_count, t=sim.t)
    made = []
    want_plots = case.output.plots if plots is None else plots
    if want_plots:
        made = case.plots(run_dir)
    if status == "unstable":
        raise InstabilityError(error)
    return RunResult(run_dir, summary, sim, made)


def _threading_layer() -> str | None:
    try:
        return numba.threading_layer()
    except ValueError:  # no parallel region has run yet
        return _threads.SELECTED_LAYER


def _summary(case, sim, *, status, error, ckpt, steps_start, code_sessions, checkpoint_bytes, wall,
             wall_before, wall_known, loop_time, c0) -> dict:
    """summary.json of a run (the case's summary_extra is added by the caller)."""
    p = sim.particles
    n = sim.n_real
    kinds = p.kind[:n]
    return {
        "case": case.name,
        "status": status,
        "error": error,
        "slamsph_version": __version__,
        "code_sessions": code_sessions,
        "particles": n,
        "fluid_particles": int((kinds == FLUID).sum()),
        "wall_particles": int((kinds == WALL).sum()),
        "body_particles": int((kinds == BODY).sum()),
        "mirror_ghosts": p.n - n,
        "out_particles": sim.out_count(),
        "out_this_session": {"left_domain": sim.out_left, "density_out_of_range": sim.out_density,
                             "first": sim.first_out},
        "steps": sim.step_count,
        "resumed_from_step": steps_start if ckpt else None,
        "checkpoint_bytes": checkpoint_bytes,
        "t_end": sim.t,
        "wall_time_s": wall,
        # all sessions of a resumed run; None when an earlier checkpoint did not record its own
        "wall_time_total_s": (wall_before + wall) if wall_known else None,
        "loop_time_s": loop_time,
        # the step loop's rate (steps, measurements, output), and the rate by wall clock of this
        # session (with the set-up, compilation, checkpoints after the loop and summary)
        "particle_steps_per_second": (n * (sim.step_count - steps_start) / loop_time
                                      if loop_time > 0 else None),
        "particle_steps_per_wall_second": (n * (sim.step_count - steps_start) / wall if wall > 0 else None),
        "threads": numba.get_num_threads(),
        "threading_layer": _threading_layer(),
        "threading_layer_reason": _threads.SELECTION_REASON,
        "c0": c0,
        "h": sim.h,
        "dx": case.dx,
        "scheme_terms": sim.scheme.terms,
        "phase_seconds": dict(sim.timings),
        **case.geometry(),
    }
