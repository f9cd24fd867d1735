"""Checkpoints: everything a run needs to continue bit for bit after it was stopped or killed.

A checkpoint is one ``.npz`` file (numpy's zip of arrays, no pickles) holding

* every particle array (``state.ARRAY_NAMES``, in their current, cell-sorted order: the order
  of the sums matters for a bitwise-identical continuation; a checkpoint of an older slamsph
  without the wall normals ``nx_ref``, ``ny_ref`` gets them from the case's build, by id),
* the integrator's carried workspace arrays (``Workspace.CARRIED``: the rates of the last
  evaluation that the next predictor step uses),
* the positions at which the neighbour list was last built (``nl_x_built``, ``nl_y_built``, of
  the real particles and any mirror ghosts; CPU runs) and the ghosts' sources in the ghosts'
  order (``mirror_sources``): the list is rebuilt from them as it was
  (``Simulation.restore_neighbours``); a checkpoint without them (older, or CUDA) rebuilds it at
  the next evaluation,
* the Simulation's ``t``, ``step_count``, ``dt`` and ``dt_floor`` as float64/int64 scalars,
* a JSON document ``meta``: the resolved configuration text, the schedules' next times, the
  number of rows of each CSV, the state of the step hooks (frame writer), the format version.

Everything else derives from these: the density-filter and resort counters from
``step_count``, the cell list and the non-carried workspace arrays are rebuilt by the next
evaluation. The file is written to a temporary name and renamed (``io.files.atomic_path``), so
a killed run always leaves the previous checkpoint or the new one, never half of one.
"""

from __future__ import annotations

import json
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..config import ConfigError
from ..state import ARRAY_NAMES, OPTIONAL_ARRAY_NAMES, Particles
from .files import atomic_path

#: the checkpoint a run resumes from
CHECKPOINT = "checkpoint.npz"
#: the state at the step where a run went unstable (for inspection; not resumed from)
UNSTABLE_CHECKPOINT = "checkpoint_unstable.npz"
FORMAT_VERSION = 1

CARRIED = ("drho", "ax", "ay", "xu", "xv", "fbx", "fby", "fbm", "txx", "txy", "tyy")  # == Workspace.CARRIED (checked below)
#: carried arrays a checkpoint written before they existed lacks: zeros (fbm, the body-moment
#: share, is only read by the moment measurement, after the next evaluation has written it)
OPTIONAL_CARRIED = ("fbm",)


class CheckpointError(ConfigError):
    """A checkpoint is missing, unreadable or does not fit the run it should continue."""


@dataclass
class Checkpoint:
    particles: Particles
    carried: dict[str, np.ndarray]
    t: float
    step_count: int
    dt: float
    dt_floor: float
    meta: dict


def save_checkpoint(path: str | Path, sim, *, meta: dict) -> int:
    """Write the state of ``sim`` and ``meta`` (JSON-able) to ``path`` atomically; returns
    the file size in bytes."""
    from ..workspace import Workspace

    assert tuple(Workspace.CARRIED) == CARRIED, "Workspace.CARRIED changed: update checkpoint.CARRIED"
    path = Path(path)
    n = sim.n_real  # mirror ghosts are rebuilt from the real particles at every step
    arrays = {f"p_{name}": getattr(sim.particles, name)[:n] for name in ARRAY_NAMES}
    arrays.update({f"w_{name}": getattr(sim.work, name)[:n] for name in CARRIED})
    nl = sim.neighbours
    if nl is not None and nl.fresh:  # all the list's particles, mirror ghosts included
        arrays["nl_x_built"] = nl.x_built
        arrays["nl_y_built"] = nl.y_built
    if sim.mirror is not None:  # the ghosts' order
        arrays["mirror_sources"] = sim.mirror.sources
    arrays["t"] = np.float64(sim.t)
    arrays["step_count"] = np.int64(sim.step_count)
    arrays["dt"] = np.float64(sim.dt)
    arrays["dt_floor"] = np.float64(sim.dt_floor)
    full_meta = {"format_version": FORMAT_VERSION, "bodies": sim.bodies.checkpoint_state(), **meta}
    arrays["meta"] = np.array(json.dumps(full_meta))
    with atomic_path(path, suffix=".npz") as tmp:
        with open(tmp, "wb") as fh:
            np.savez(fh, **arrays)
    return path.stat().st_size


def load_checkpoint(path: str | Path) -> Checkpoint:
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"no checkpoint {path}: the run folder has nothing to resume from")
    try:
        with np.load(path, allow_pickle=False) as z:
            data = {k: z[k] for k in z.files}
    except (OSError, ValueError, zipfile.BadZipFile, EOFError) as exc:
        raise CheckpointError(f"checkpoint {path} cannot be read: {exc}") from None
    missing = [k for k in [f"p_{n}" for n in ARRAY_NAMES if n not in OPTIONAL_ARRAY_NAMES]
               + [f"w_{n}" for n in CARRIED if n not in OPTIONAL_CARRIED]
               + ["t", "step_count", "dt", "dt_floor", "meta"] if k not in data]
    if missing:
        raise CheckpointError(f"checkpoint {path} lacks {missing}")
    meta = json.loads(str(data["meta"]))
    if meta.get("format_version") != FORMAT_VERSION:
        raise CheckpointError(f"checkpoint {path} has format version {meta.get('format_version')!r}; "
                              f"this slamsph reads version {FORMAT_VERSION}")
    n_saved = data["p_x"].shape[0]
    particles = Particles(**{n: np.ascontiguousarray(data[f"p_{n}"]) if f"p_{n}" in data
                             else np.full(n_saved, np.nan) for n in ARRAY_NAMES})
    carried = {n: np.ascontiguousarray(data[f"w_{n}"]) if f"w_{n}" in data else np.zeros(n_saved)
               for n in CARRIED}
    for k in ("nl_x_built", "nl_y_built", "mirror_sources"):  # optional (see the module's docstring)
        if k in data:
            carried[k] = np.ascontiguousarray(data[k])
    return Checkpoint(particles, carried, float(data["t"]), int(data["step_count"]),
                      float(data["dt"]), float(data["dt_floor"]), meta)


def restore(sim, ckpt: Checkpoint) -> None:
    """Put the checkpoint's state into ``sim``, a Simulation freshly built from the same case."""
    if ckpt.particles.n != sim.n_real:
        raise CheckpointError(f"checkpoint has {ckpt.particles.n} particles, the case builds "
                              f"{sim.n_real}: it belongs to another configuration")
    for name in OPTIONAL_ARRAY_NAMES:  # an older checkpoint: the case's build has them, by id
        saved = getattr(ckpt.particles, name)
        if np.isnan(saved).any():
            built = getattr(sim.particles, name)[: sim.n_real]
            by_id = np.empty_like(built)
            by_id[sim.particles.pid[: sim.n_real]] = built
            saved[:] = by_id[ckpt.particles.pid]
    sim.particles = ckpt.particles
    sim.resize(sim.n_real, ghost_sources=np.empty(0, np.int64))  # ghosts come back at the next step
    for name in CARRIED:
        setattr(sim.work, name, ckpt.carried[name].copy())
    sim.t = ckpt.t
    sim.step_count = ckpt.step_count
    sim.dt = ckpt.dt
    sim.dt_floor = ckpt.dt_floor
    sim.bodies.restore_state(ckpt.meta.get("bodies"), sim.particles, sim.t)
    if "mirror_sources" in ckpt.carried and sim.mirror is not None:
        sim.mirror.sources = ckpt.carried["mirror_sources"].copy()
    if "nl_x_built" in ckpt.carried:
        sim.restore_neighbours(ckpt.carried["nl_x_built"], ckpt.carried["nl_y_built"])


class CheckpointSchedule:
    """Due every ``every_steps`` steps and/or every ``every_s`` wall-clock seconds (0: off)."""

    def __init__(self, every_steps: int, every_s: float, *, clock=None):
        import time

        self.every_steps = every_steps
        self.every_s = every_s
        self.clock = clock or time.monotonic
        self.last = self.clock()

    def due(self, step: int) -> bool:
        if self.every_steps > 0 and step % self.every_steps == 0:
            return True
        return self.every_s > 0 and self.clock() - self.last >= self.every_s

    def done(self) -> None:
        self.last = self.clock()
