"""Nothing lost: checkpoints give a bitwise-identical continuation, a run killed with SIGKILL
resumes to complete, uncorrupted CSVs, and an unstable run keeps its outputs and its state."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from slamsph.cases import DamBreak, StillWater
from slamsph.cli import main
from slamsph.config import OutputConfig, SchemeConfig
from slamsph.io.checkpoint import CHECKPOINT, UNSTABLE_CHECKPOINT, load_checkpoint
from slamsph.io.files import read_csv
from slamsph.runner import run_case
from slamsph.state import ARRAY_NAMES

SRC = Path(__file__).resolve().parents[2] / "src"


def _case(**out):
    # martin-moyce column, dx = 1.5 cm: ~560 particles, the flow moves from the first step;
    # within 100 steps the arrays are resorted (every 10) and MLS-filtered (every 30)
    return DamBreak.from_preset("martin-moyce", dx=0.015,
                                output=OutputConfig(plots=False, frame_dt=0.005, **out))


def test_resume_is_bitwise_identical(tmp_path):
    case = _case()
    straight = run_case(case, tmp_path / "a", quiet=True, max_steps=200)
    half = run_case(case, tmp_path / "b", quiet=True, max_steps=100)
    assert half.summary["status"] == "stopped"
    ck = load_checkpoint(tmp_path / "b" / CHECKPOINT)
    assert ck.step_count == 100
    resumed = run_case(case, tmp_path / "b", quiet=True, max_steps=200, resume=True)
    a, b = straight.simulation, resumed.simulation
    for name in ARRAY_NAMES:
        assert np.array_equal(getattr(a.particles, name), getattr(b.particles, name)), name
    assert (a.t, a.step_count, a.dt) == (b.t, b.step_count, b.dt)
    for name in ("front.csv", "frames.pvd"):
        assert (tmp_path / "a" / name).read_text() == (tmp_path / "b" / name).read_text(), name
    assert resumed.summary["resumed_from_step"] == 100
    # the wall time counts both sessions: the first one's, as its checkpoint recorded it, and this one's
    first = ck.meta["wall_time_total_s"]
    assert 0 < first <= half.summary["wall_time_s"]
    s = resumed.summary
    assert s["wall_time_total_s"] == pytest.approx(first + s["wall_time_s"], rel=1e-9)
    # and the code of both sessions is recorded, in order (here the same checkout twice)
    assert len(ck.meta["code_sessions"]) == 1 and len(s["code_sessions"]) == 2
    assert s["code_sessions"][0] == ck.meta["code_sessions"][0] == s["code_sessions"][1]
    assert s["code_sessions"][1]["slamsph"] == s["slamsph_version"]


def _csv_is_complete(path, ncols):
    lines = path.read_text().splitlines()
    assert path.read_text().endswith("\n")
    rows = [ln.split(",") for ln in lines[1:]]
    assert all(len(r) == ncols for r in rows), "a row with missing columns"
    t = np.array([float(r[0]) for r in rows])
    assert np.all(np.diff(t) > 0), "times not strictly increasing (duplicates?)"
    return t


def test_sigkill_and_resume_gives_complete_csvs(tmp_path):
    run = tmp_path / "run"
    args = ["run", "dam-break", "--preset", "martin-moyce", "--dx", "0.015", "--t-end", "0.08",
            "--set", "output.checkpoint_every_steps=25", "--set", "output.frame_dt=0.01",
            "--no-plots", "--quiet", "--out", str(run)]
    env = dict(os.environ, PYTHONPATH=str(SRC))
    proc = subprocess.Popen([sys.executable, "-m", "slamsph.cli", *args], env=env,
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    deadline = time.monotonic() + 240
    try:
        while time.monotonic() < deadline:  # kill it once a checkpoint exists and it ran on
            ck = run / CHECKPOINT
            if ck.exists() and (run / "front.csv").exists():
                rows = len((run / "front.csv").read_text().splitlines()) - 1
                if rows > load_checkpoint(ck).meta["csv_rows"]["front.csv"] + 3:
                    break
            assert proc.poll() is None, proc.stderr.read().decode()
            time.sleep(0.05)
        else:
            pytest.fail("the run made no checkpoint in time")
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    killed_rows = len((run / "front.csv").read_text().splitlines()) - 1
    assert not (run / "summary.json").exists()
    assert main(["run", "--resume", str(run), "--quiet", "--no-plots"]) == 0
    s = json.loads((run / "summary.json").read_text())
    assert s["status"] == "completed" and s["resumed_from_step"] > 0
    t = _csv_is_complete(run / "front.csv", 2)
    assert t[-1] >= 0.08 - 1e-9 and len(t) == s["steps"] + 1  # probe_dt = 0: one row a step
    assert len(t) > killed_rows
    # the same as a run that was never interrupted
    ref = tmp_path / "ref"
    assert main([*args[:-1], str(ref)]) == 0
    assert (ref / "front.csv").read_text() == (run / "front.csv").read_text()
    assert (ref / "frames.pvd").read_text() == (run / "frames.pvd").read_text()


def test_unstable_run_keeps_outputs_and_state(tmp_path, capsys):
    # a speed of sound of 0.3 m/s cannot hold 0.5 m of water: the density ratio limit trips
    out = tmp_path / "bad"
    rc = main(["run", "still-water", "--dx", "0.05", "--t-end", "1", "--set", "scheme.c0=0.3",
               "--out", str(out), "--quiet", "--no-plots"])
    err = capsys.readouterr().err
    assert rc == 3
    assert "step" in err and "particle" in err and "t = " in err
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "unstable" and s["error"]
    ck = load_checkpoint(out / UNSTABLE_CHECKPOINT)
    assert ck.step_count == s["steps"] and ck.meta["status"] == "unstable"
    d = read_csv(out / "probes.csv")
    assert d["t"].size >= 2


def test_resume_refuses_other_physics_and_missing_checkpoint(tmp_path, capsys):
    assert main(["run", "--resume", str(tmp_path / "nothing"), "--quiet"]) == 2
    assert "config.toml" in capsys.readouterr().err
    scheme = SchemeConfig(viscosity="artificial", alpha=0.1, sps=False)
    case = StillWater(dx=0.05, t_end=0.01, scheme=scheme, output=OutputConfig(plots=False))
    run_case(case, tmp_path / "sw", quiet=True, max_steps=3)
    assert main(["run", "--resume", str(tmp_path / "sw"), "--set", "scheme.cfl=0.1", "--quiet"]) == 2
    assert "--set scheme.cfl cannot change on --resume" in capsys.readouterr().err
    assert main(["run", "--resume", str(tmp_path / "sw"), "--t-end", "0.02", "--quiet"]) == 0


def test_half_domain_wedge_resume_is_bitwise_identical(tmp_path):
    """The mirror ghosts are rebuilt from the real particles at every step, so a checkpoint of
    the real particles alone continues a half-domain wedge run exactly, CSVs included."""
    from slamsph.cases import WedgeEntry

    case = WedgeEntry(dx=0.01, t_end=0.02, symmetric=True, distribution_times=(0.0052,),
                      output=OutputConfig(plots=False))
    straight = run_case(case, tmp_path / "a", quiet=True, max_steps=120)
    run_case(case, tmp_path / "b", quiet=True, max_steps=60)
    resumed = run_case(case, tmp_path / "b", quiet=True, max_steps=120, resume=True)
    a, b = straight.simulation, resumed.simulation
    assert a.n_real == b.n_real and a.particles.n > a.n_real  # ghosts present
    for name in ARRAY_NAMES:
        assert np.array_equal(getattr(a.particles, name), getattr(b.particles, name)), name
    for name in ("probes.csv", "force.csv", "wetted.csv", "pressure_distribution_t0.0052.csv"):
        assert (tmp_path / "a" / name).read_text() == (tmp_path / "b" / name).read_text(), name


def test_checkpoint_without_wall_normals_resumes_them_from_the_case(tmp_path):
    """A checkpoint of an older slamsph has no wall normals (nx_ref, ny_ref): the resumed run
    takes them from the case's build, by particle id, and continues the run with the wall-normal
    Riemann dissipation, which reads them, bit for bit."""
    from slamsph.cases import WedgeEntry

    case = WedgeEntry(dx=0.01, t_end=0.02, symmetric=True, distribution_times=(0.0052,),
                      scheme=SchemeConfig(riemann_wall="normal"), output=OutputConfig(plots=False))
    straight = run_case(case, tmp_path / "a", quiet=True, max_steps=120)
    run_case(case, tmp_path / "b", quiet=True, max_steps=60)
    path = tmp_path / "b" / CHECKPOINT
    with np.load(path) as z:
        older = {k: z[k] for k in z.files if k not in ("p_nx_ref", "p_ny_ref")}
    np.savez(path, **older)
    assert "p_nx_ref" not in np.load(path).files
    resumed = run_case(case, tmp_path / "b", quiet=True, max_steps=120, resume=True)
    a, b = straight.simulation, resumed.simulation
    assert np.abs(b.particles.ny_ref[b.particles.kind != 0]).max() > 0.5  # normals, not NaN or 0
    for name in ARRAY_NAMES:
        assert np.array_equal(getattr(a.particles, name), getattr(b.particles, name)), name
    for name in ("force.csv", "pressure_distribution_t0.0052.csv"):
        assert (tmp_path / "a" / name).read_text() == (tmp_path / "b" / name).read_text(), name
