"""Section entry (slamsph.cases.section_entry): a cylinder and a ship-like section from a CSV of
offsets, at coarse resolution (smoke + physics checks that could fail).

References: the cylinder's Cs against von Karman (1929, NACA TN 321), Wagner (1932, ZAMM 12) and
Campbell & Weynberg (1980, Wolfson Unit Report 440) is measured in ``slamsph validate`` (report
section "Cylinder entry"); here only its sense and order of magnitude."""

import json
import math

import numpy as np
import pytest

from slamsph.cases import SectionEntry
from slamsph.config import ConfigError
from slamsph.io.files import read_csv
from slamsph.runner import run_case


def test_cylinder_entry_smoke_and_slamming_coefficient(tmp_path):
    case = SectionEntry(dx=0.01, symmetric=True, t_end=0.035).validate()
    res = run_case(case, tmp_path / "cyl", quiet=True)
    s = res.summary
    assert s["status"] == "completed" and s["body_particles"] > 50
    f = read_csv(tmp_path / "cyl" / "force.csv")
    wet = (f["s_over_D"] > 0.05) & (f["s_over_D"] < 0.15)
    # the water pushes the cylinder up with a Cs of the order of the theories (pi .. 2 pi at s = 0,
    # Campbell & Weynberg 5.15 -> 2.6 at s/D = 0.1)
    assert np.all(f["Fz"][wet] > 0)
    assert 0.5 < np.median(f["Cs"][wet]) < 8.0
    m = read_csv(tmp_path / "cyl" / "motion.csv")
    np.testing.assert_allclose(m["V"], 2.0)
    np.testing.assert_allclose(f["s_over_D"], m["penetration"] / 0.2, rtol=1e-8, atol=1e-12)  # CSV digits
    # the keel probe (s = 0) is wet once the keel is under water, and sees the highest pressure first
    p = read_csv(tmp_path / "cyl" / "probes.csv")
    assert np.isfinite(p["p_s0"][m["penetration"] > 0.02]).all()
    assert s["peak_cp_s0"] > 1.0
    assert s["cs_cw_rms_rel_error"] is not None
    assert {"slamming_coefficient.png", "probes.png"} <= {q.name for q in res.plots}


def test_entry_from_rest_on_a_velocity_table_completes_its_summary(tmp_path):
    # the keel at the water at t = 0, the speed ramped from 0: cp has no scale at the impact
    # (0.5 rho V^2 = 0), which once crashed the summary after the run, leaving no summary.json
    case = SectionEntry(dx=0.02, symmetric=True, t_end=0.01, gap=0.0, velocity_table_t=(0.0, 0.004, 1.0),
                        velocity_table_v=(0.0, 2.0, 2.0)).validate()
    res = run_case(case, tmp_path / "ramp", quiet=True)
    s = json.loads((tmp_path / "ramp" / "summary.json").read_text())
    assert s["status"] == "completed" and s["impact_time"] == 0.0
    assert s.get("peak_cp_s0") is None and s["peak_p_s0"] is not None
    assert "cs_cw_mean_rel_error" not in s   # the references are of a constant-speed entry
    # the model of a constant-speed entry is not drawn for a ramp
    assert case.mlm_profile() is None and {"slamming_coefficient.png", "probes.png"} <= {q.name for q in res.plots}


def test_ship_section_from_offsets_and_free_fall(tmp_path):
    offsets = tmp_path / "section.csv"
    # a V-bottom (deadrise 20 deg at the keel) flaring to vertical sides, 0.24 m wide, 0.12 m high
    z = [0.0, 0.02, 0.04, 0.07, 0.12]
    hb = [0.0, 0.05, 0.085, 0.115, 0.12]
    offsets.write_text("z,half_breadth\n" + "\n".join(f"{a},{b}" for a, b in zip(z, hb)) + "\n")
    case = SectionEntry(shape="polygon", section_file=str(offsets), dx=0.01, symmetric=True, t_end=0.03,
                        motion="free", mass=30.0, probes_s=(0.0, 0.04)).validate()
    assert case.breadth == pytest.approx(0.24)
    res = run_case(case, tmp_path / "ship", quiet=True)
    assert res.summary["status"] == "completed"
    m = read_csv(tmp_path / "ship" / "motion.csv")
    assert m["V"][-1] < case.impact_speed()          # slowed by the water
    assert "motion.png" in {q.name for q in res.plots}
    saved = json.loads((tmp_path / "ship" / "summary.json").read_text())
    assert saved["shape"] == "polygon" and saved["breadth"] == pytest.approx(0.24)


def test_section_input_errors(tmp_path):
    with pytest.raises(ConfigError, match="section_file"):
        SectionEntry(shape="polygon").validate()
    with pytest.raises(ConfigError, match="shape"):
        SectionEntry(shape="sphere").validate()
    with pytest.raises(ConfigError, match="probes_s"):
        SectionEntry(probes_s=(1.0,)).validate()
    with pytest.raises(ConfigError, match="does not fit"):
        SectionEntry(radius=0.6).validate()
    with pytest.raises(ConfigError, match="mass"):
        SectionEntry(motion="free").validate()
    (tmp_path / "tri.csv").write_text("x,y\n0,0\n0.2,0.1\n-0.05,0.1\n")
    with pytest.raises(ConfigError, match="symmetric"):
        SectionEntry(shape="polygon", section_file=str(tmp_path / "tri.csv"), symmetric=True).validate()
    assert SectionEntry(radius=0.1).impact_time() == pytest.approx(0.005)
    assert math.isclose(SectionEntry().breadth, 0.2, rel_tol=1e-6)


def test_acoustic_echo_time_is_the_round_trip_to_the_nearest_wall_at_c0():
    """The impact's pressure wave travels at c0 to the tank's nearest side wall or floor and back,
    its front measured at ECHO_FRONT of the round trip (issue 19: a cylinder's Cs carries bumps
    of +50-100% after it in the default tank); a tank of ``echo_free_reach`` keeps it out."""
    import dataclasses

    from slamsph.cases import SectionEntry, WedgeEntry
    from slamsph.cases.entry import ECHO_FRONT

    c = SectionEntry(dx=0.01).validate()
    c0 = c.speed_of_sound()
    assert c.acoustic_echo_time() == pytest.approx(c.impact_time() + ECHO_FRONT * 2 * 0.5 / c0)
    deep = dataclasses.replace(c, depth=0.4, tank_height=0.7)  # the floor nearer than the walls
    assert deep.acoustic_echo_time() == pytest.approx(c.impact_time() + ECHO_FRONT * 2 * 0.4 / c0, rel=1e-3)
    w = WedgeEntry(dx=0.01).validate()
    reach = w.echo_free_reach()
    big = dataclasses.replace(w, tank_width=2 * reach, depth=reach, tank_height=reach + 0.5)
    assert big.acoustic_echo_time() == pytest.approx(w.t_end)
    assert w.acoustic_echo_time() < w.t_end  # the default wedge's run reads the echo at its end


def test_run_notes_the_echo_in_its_summary_and_output(tmp_path, capsys):
    from slamsph.cli import main

    out = tmp_path / "s"
    assert main(["run", "section", "--dx", "0.02", "--out", str(out), "--quiet", "--no-plots"]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert 0.005 < summary["acoustic_echo_t"] < summary["t_end"]
    assert f"from t = {summary['acoustic_echo_t']:.4g} s" in capsys.readouterr().out
