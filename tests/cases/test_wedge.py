"""Wedge entry (seed study sec. 3): smoke runs and a coarse physical check against Wagner's
theory (Wagner 1932: wetted half-width c = (pi/2) V tau / tan(beta), so the spray-root height
z_root = (pi/2) V tau is independent of the deadrise, and x_root scales as 1/tan(beta))."""

import math

import numpy as np
import pytest

from slamsph.cases import WedgeEntry
from slamsph.config import ConfigError
from slamsph.io.files import read_csv
from slamsph.runner import run_case
from slamsph.theory import similarity

COLUMNS = {  # a full run measures both faces (appended after the right face's columns)
    "probes.csv": ["t", "tau", "p_s0.02", "p_s0.09", "p_left_s0.02", "p_left_s0.09"],
    "force.csv": ["t", "tau", "Fz", "Fz_pressure", "Cs", "Fx", "Mz", "Fx_pressure", "Mz_pressure"],
    "wetted.csv": ["t", "tau", "s_root", "x_root", "z_root", "z_root_over_Vtau", "s_turnover", "n_turnover",
                   "z_turnover", "z_turnover_over_Vtau", "s_root_left", "z_root_left", "separated_right",
                   "separated_left", "s_turnover_left", "z_turnover_left"],
}


@pytest.mark.parametrize("deadrise", [30.0, 45.0])
def test_smoke_outputs_and_imposed_position(tmp_path, deadrise):
    case = WedgeEntry(deadrise=deadrise, dx=0.01, t_end=0.0055, distribution_times=(0.0052,))
    result = run_case(case, tmp_path / "run", quiet=True, plots=False)
    d = tmp_path / "run"
    for name, cols in COLUMNS.items():
        data = read_csv(d / name)
        assert list(data) == cols, name
        assert data["t"].size >= 2
        for c in ("t", "tau", "Fz"):
            if c in data:
                assert np.all(np.isfinite(data[c]))
    pd = read_csv(d / "pressure_distribution_t0.0052.csv")
    assert list(pd) == ["s", "z", "p", "cp", "z_over_Vtau", "p_right", "p_left", "z_right", "z_left",
                        "cp_right", "cp_left", "s_over_Vtau"]
    fs = read_csv(d / "free_surface_t0.0052.csv")
    assert fs["x"].size > 10 and np.all(np.diff(fs["x"]) > 0)
    # the wedge particles sit where the imposed motion puts them
    sim = result.simulation
    p = sim.particles
    body = p.kind == 2
    apex_y = case.depth + case.gap - case.velocity * sim.t
    assert np.allclose(p.y[body] - p.y_ref[body], apex_y, atol=1e-12)
    assert np.allclose(p.x[body] - p.x_ref[body], case.x_centre, atol=1e-12)
    assert np.allclose(p.v[body], -case.velocity)
    assert result.summary["body_particles"] == int(body.sum())


def _coarse_run(tmp_path, deadrise):
    case = WedgeEntry(deadrise=deadrise, dx=0.005, t_end=0.019, distribution_times=(0.015,))
    run_case(case, tmp_path / f"w{deadrise:g}", quiet=True, plots=False)
    return case, tmp_path / f"w{deadrise:g}"


@pytest.fixture(scope="module")
def coarse_runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("wedge")
    return {b: _coarse_run(tmp, b) for b in (30.0, 45.0)}


def test_dry_before_impact_then_force_grows(coarse_runs):
    for beta, (case, d) in coarse_runs.items():
        pr = read_csv(d / "probes.csv")
        fr = read_csv(d / "force.csv")
        ti = case.impact_time()
        early = pr["t"] < 0.5 * ti
        assert np.all(np.isnan(pr["p_s0.02"][early])) and np.all(np.isnan(pr["p_s0.09"][early]))
        peak = np.nanmax(fr["Fz"])
        assert peak > 0
        assert np.max(np.abs(fr["Fz"][fr["t"] < 0.5 * ti])) < 0.05 * peak
        # after impact the force is positive and grows: compare 1 ms windows at tau ~ 4 ms and ~12 ms
        tau = fr["tau"]
        a = np.mean(fr["Fz"][(tau > 0.003) & (tau < 0.005)])
        b = np.mean(fr["Fz"][(tau > 0.011) & (tau < 0.013)])
        assert a > 0 and b > 1.3 * a, (beta, a, b)
        assert np.isfinite(pr["p_s0.02"][pr["tau"] > 0.004]).all()  # the 2 cm probe is wet


def test_probes_are_dry_until_the_water_reaches_them_and_stay_wet(coarse_runs):
    """Issue 19: a probe reads NaN until the water touches the face there (never before the apex
    reaches the water), and once wet it stays wet through the entry (no flicker where the gap of
    the dynamic boundary widens for a moment)."""
    for beta, (case, d) in coarse_runs.items():
        pr = read_csv(d / "probes.csv")
        for col in ("p_s0.02", "p_s0.09"):
            wet = np.isfinite(pr[col])
            assert not wet[pr["t"] <= case.impact_time()].any(), (beta, col)
            if wet.any():
                first = int(np.argmax(wet))
                assert wet[first:].all(), (beta, col)
        assert np.isfinite(pr["p_s0.02"]).any()  # the 2 cm probe gets wet in both runs


def test_spray_root_follows_the_similarity_solution(coarse_runs):
    """The spray root z_root/(V tau), mean over tau = 8-14 ms, within 25% of the similarity
    solution's turnover point for each deadrise (Zhao & Faltinsen 1993, computed by
    ``slamsph.theory.similarity``: 1.524 at 30 deg, 1.446 at 45 deg), and x_root(30)/x_root(45)
    within 25% of the theory's ratio (1.83; Wagner's 1932 estimate, with z_root independent of
    the deadrise, gives tan 45 / tan 30 = 1.73). Coarse dx = 5 mm: the jet-root detection has a
    resolution of dx/2 along the face and the kernel smears the root over ~2h; measured with the
    default scheme -1.5% (30 deg) and -18% (45 deg, where the face wetted by then is ~5 dx)."""
    vals, theory = {}, {}
    for beta, (case, d) in coarse_runs.items():
        w = read_csv(d / "wetted.csv")
        sel = (w["tau"] > 0.008) & (w["tau"] < 0.014)
        vals[beta] = (np.mean(w["x_root"][sel]), np.mean(w["z_root_over_Vtau"][sel]))
        theory[beta] = similarity.solve(beta).zeta_spray_root
        assert abs(vals[beta][1] / theory[beta] - 1) < 0.25, (beta, vals[beta][1], theory[beta])
    ratio = vals[30.0][0] / vals[45.0][0]
    expect = (theory[30.0] / math.tan(math.radians(30))) / (theory[45.0] / math.tan(math.radians(45)))
    assert abs(ratio / expect - 1) < 0.25, (ratio, expect)


def test_boundary_force_matches_integrated_face_pressure(coarse_runs):
    """The reaction force on the body particles (reported as Fz) and the face pressure of the
    default read-out (the same reactions per face length, ``slamsph.surface``), integrated over
    both faces where they are wet, are two estimates of the same force. At dx = 5 mm the integral
    is 4-16% short of Fz (measured over tau = 4-14 ms, 30 and 45 deg): it keeps only the normal
    part of each load, and near the apex the loads point up, 45 deg off the face's normal (7% at
    45 deg, tau = 7.5 ms); and the wet rule drops the loads at the edge of the wetted face (6%).
    The test holds them within 25% of each other, and both growing with penetration."""
    for beta, (case, d) in coarse_runs.items():
        assert case.pressure_readout == "reaction"
        fr = read_csv(d / "force.csv")
        means = []
        for lo in (0.006, 0.010):
            sel = (fr["tau"] > lo) & (fr["tau"] < lo + 0.004)
            a, b = np.mean(fr["Fz"][sel]), np.mean(fr["Fz_pressure"][sel])
            assert abs(b / a - 1) < 0.25, (beta, lo, a, b)
            means.append((a, b))
        assert means[1][0] > means[0][0] and means[1][1] > means[0][1]


@pytest.mark.parametrize("kw, match", [
    (dict(deadrise=90.0), "deadrise"),
    (dict(deadrise=0.0), "deadrise"),
    (dict(velocity=-1.0), "velocity"),
    (dict(probes_s=(0.5,)), "probes_s"),
    (dict(dx=0.05), "particles along"),
    (dict(t_end=0.001), "impact"),
    (dict(breadth=2.0), "breadth"),
    (dict(face_inset=-0.1), "face_inset"),
    (dict(face_inset=1.5), "face_inset"),
])
def test_bad_wedge_input(kw, match):
    with pytest.raises(ConfigError, match=match):
        WedgeEntry(**kw).validate()


def test_tabulated_velocity_and_impact_time():
    case = WedgeEntry(velocity_table_t=(0.0, 0.01, 0.05), velocity_table_v=(1.0, 3.0, 3.0))
    case.validate()
    # apex moves 0.01 m: int_0^t V dt = t + 100 t^2 (t < 0.01) = 0.01 -> t = 0.00618
    assert math.isclose(case.impact_time(), (-1 + math.sqrt(1 + 4 * 100 * 0.01)) / 200, rel_tol=1e-6)
    assert math.isclose(case.speed(0.005), 2.0)


def test_half_domain_with_mirror_plane_matches_full_run(tmp_path):
    """A half-domain run with a symmetry plane at the centre line and the full run (both with
    the mirror-symmetric wedge lattice) give the same probe pressures: their 1 ms averages
    agree within 1% (measured: 1e-6 relative at dx = 5 mm, the two runs differ only by
    round-off in the order of the sums) and the same force."""
    res = {}
    for sym in (False, True):
        case = WedgeEntry(dx=0.005, t_end=0.0105, symmetric=sym, wedge_centreline=False,
                          distribution_times=(0.01,))
        r = run_case(case, tmp_path / f"s{int(sym)}", quiet=True, plots=False)
        res[sym] = (r, read_csv(tmp_path / f"s{int(sym)}" / "probes.csv"),
                    read_csv(tmp_path / f"s{int(sym)}" / "force.csv"))
    full, half = res[False], res[True]
    assert half[0].summary["particles"] < 0.55 * full[0].summary["particles"]
    assert half[0].summary["mirror_ghosts"] > 0
    for lo in (0.002, 0.003, 0.004):
        sel_f = (full[1]["tau"] > lo) & (full[1]["tau"] < lo + 0.001)
        sel_h = (half[1]["tau"] > lo) & (half[1]["tau"] < lo + 0.001)
        a = np.nanmean(full[1]["p_s0.02"][sel_f])
        b = np.nanmean(half[1]["p_s0.02"][sel_h])
        assert abs(b / a - 1) < 0.01, (lo, a, b)
        fa = np.mean(full[2]["Fz"][sel_f])
        fb = np.mean(half[2]["Fz"][sel_h])
        assert abs(fb / fa - 1) < 0.01, (lo, fa, fb)
