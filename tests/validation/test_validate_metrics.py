"""Unit checks of the validation metrics on synthetic data with known answers (no simulation),
and of the plan (output times, particle counts of the seed's resolutions)."""

import dataclasses
import math

import numpy as np
import pytest

from slamsph.io.files import CsvLog
from slamsph.theory import reference_data as ref
from slamsph.validation import dam_break_metrics as DM
from slamsph.validation import metrics as M
from slamsph.validation import plan as P


@pytest.fixture(scope="module")
def th30():
    return M.wedge_theory(30.0)


@pytest.fixture(scope="module")
def th45():
    return M.wedge_theory(45.0)


def test_moving_average_removes_alternating_noise():
    t = np.arange(0, 0.02, 1e-5)
    y = 3.0 + np.where(np.arange(t.size) % 2 == 0, 1.0, -1.0)
    y[:100] = np.nan  # dry at first
    tt, yy, avg, valid = M.moving_average(t, y, 1e-3)
    assert tt[0] == pytest.approx(1e-3)
    assert np.allclose(avg[valid], 3.0, atol=0.02)
    assert np.std(yy[valid] - avg[valid]) == pytest.approx(1.0, rel=0.01)
    # the window must fit inside the wet record
    assert not valid[0] and not valid[-1]


def test_profile_metrics_of_the_theory_itself_are_zero(th30):
    cp = th30["solution"].cp(M.ZETA_GRID)
    m = M.profile_metrics(M.ZETA_GRID, cp, th30)
    # grid spacing 0.005 in zeta: the grid maximum of the interpolated panel values is within
    # 1% of the parabola-refined cp_max and within one grid step... of its position
    assert abs(m["cp_max_rel_error"]) < 0.01
    assert abs(m["zeta_at_cp_max_rel_error"]) < 0.02
    assert m["rms_cp_error_over_cpmax"] < 1e-12
    assert m["dry_fraction_in_band"] == 0.0


def test_profile_metrics_scaled_and_shifted(th30):
    sol = th30["solution"]
    cp = 1.1 * sol.cp(M.ZETA_GRID)
    m = M.profile_metrics(M.ZETA_GRID, cp, th30)
    assert m["cp_max_rel_error"] == pytest.approx(0.1, abs=0.012)
    zr = th30["zeta_spray_root"]
    band = (M.ZETA_GRID > 0.1 * zr) & (M.ZETA_GRID < 0.9 * zr)
    expect = 0.1 * np.sqrt(np.mean(sol.cp(M.ZETA_GRID[band]) ** 2)) / th30["cp_max"]
    assert m["rms_cp_error_over_cpmax"] == pytest.approx(expect, rel=1e-9)
    # shifted in zeta by +0.1: the position error follows
    shifted = np.interp(M.ZETA_GRID - 0.1, M.ZETA_GRID, np.nan_to_num(sol.cp(M.ZETA_GRID)))
    m2 = M.profile_metrics(M.ZETA_GRID, shifted, th30)
    assert m2["zeta_at_cp_max_err_over_root"] * zr == pytest.approx(0.1, abs=0.02)
    # a dry band counts as cp = 0
    dry = sol.cp(M.ZETA_GRID).copy()
    dry[band] = np.nan
    m3 = M.profile_metrics(M.ZETA_GRID, dry, th30)
    assert m3["dry_fraction_in_band"] == 1.0
    assert m3["rms_cp_error_over_cpmax"] > 0.3


def test_apex_maximum_handling(th45):
    """45 deg: the theory's maximum is at the apex (slamsph.theory.similarity docstring), so no
    relative zeta error, but the error over the spray root and the apex-region cp are given."""
    assert th45["apex_maximum"] and th45["zeta_at_cp_max"] < 0.05
    m = M.profile_metrics(M.ZETA_GRID, th45["solution"].cp(M.ZETA_GRID), th45)
    assert m["zeta_at_cp_max_rel_error"] is None
    assert abs(m["zeta_at_cp_max_err_over_root"]) < 0.01
    assert abs(m["cp_apex_rel_error"]) < 1e-12


def _write_snapshot(path, z, cp):
    with CsvLog(path, ["s", "z", "p", "cp", "z_over_Vtau", "p_right", "p_left"]) as log:
        for a, b in zip(z, cp):
            log.write([a, a, 2000 * b, b, a, 2000 * b, np.nan])


def test_wedge_profile_averages_snapshots_in_zeta(tmp_path):
    z = np.linspace(0, 2, 41)
    _write_snapshot(tmp_path / "pressure_distribution_t0.0100.csv", z, 1.0 + 0 * z)
    _write_snapshot(tmp_path / "pressure_distribution_t0.0101.csv", z * 1.01, 3.0 + 0 * z)
    cp = np.where(z > 1.5, np.nan, 5.0)
    _write_snapshot(tmp_path / "pressure_distribution_t0.0102.csv", z, cp)
    avg, n = M.wedge_profile(tmp_path, [0.01, 0.0101, 0.0102, 0.0103])  # the last is missing
    assert n == 3

    def at(z):
        return avg[int(np.argmin(np.abs(M.ZETA_GRID - z)))]

    assert at(1.0) == pytest.approx(3.0)   # all three wet
    assert at(1.8) == pytest.approx(2.0)   # two of three wet (>= half)
    assert np.isnan(at(2.4))               # beyond every snapshot


def test_profile_metrics_come_from_single_snapshots(tmp_path, th30):
    """Issue 19: snapshots 20% above and below the theory, alternately, average to the theory
    itself; the metrics must say 20%, as a user reading any one of them sees, not 0."""
    sol = th30["solution"]
    z = np.linspace(0.0, 1.5, 301)
    times = [0.0100, 0.0101, 0.0102, 0.0103]
    for k, t in enumerate(times):
        _write_snapshot(tmp_path / f"pressure_distribution_t{t:.4f}.csv", z,
                        (1.2 if k % 2 == 0 else 0.8) * np.nan_to_num(sol.cp(z)))
    groups = [{"fraction": 0.5, "t": 0.0101, "tau": 0.005, "times": times}]
    flat, per_time, profiles = M.snapshot_metrics(tmp_path, groups, th30)
    assert flat["snapshots"] == 4
    # the averaged profile is the theory (the figure's line)...
    avg = M.profile_metrics(M.ZETA_GRID, profiles[0], th30)
    assert abs(avg["cp_max_rel_error"]) < 0.02 and avg["rms_cp_error_over_cpmax"] < 0.01
    # ... the snapshots are 20% off: cp_max +20% and -20% (worst and mean of the two signs)
    assert abs(flat["cp_max_rel_error"]) == pytest.approx(0.2, abs=0.02)
    assert flat["cp_max_rel_error_mean"] == pytest.approx(0.0, abs=0.02)  # signed: they cancel
    assert flat["cp_max_rel_error_abs_mean"] == pytest.approx(0.2, abs=0.02)  # the targets' figure
    assert flat["rms_cp_error_over_cpmax_mean"] > 0.1
    assert per_time[0]["rms_cp_error_over_cpmax"] == pytest.approx(flat["rms_cp_error_over_cpmax_mean"])


def test_convergence_order_of_a_known_sequence():
    dx = [0.004, 0.002, 0.001]
    o = M.convergence_order(dx, [3 * d ** 2 for d in dx])
    assert o["order_fit"] == pytest.approx(2.0)
    assert o["order_richardson"] == pytest.approx(2.0)
    o = M.convergence_order(dx, [0.1, -0.2, 0.05])  # not converging: no Richardson order
    assert o["order_richardson"] is None


class _FakeMM:
    column_width = 0.146
    column_height = 0.292
    tank_length = 4 * 0.146
    dx = 0.146 / 40

    class scheme:
        gravity = 9.81


def test_front_metrics_zero_against_its_own_reference(tmp_path):
    s = ref.martin_moyce_front(2.25)
    a, g = _FakeMM.column_width, 9.81
    T = np.union1d(np.linspace(0, 3.2, 200), s.x[s.x < 3.2])  # the reference's own points
    Z = np.interp(T, s.x, s.y)
    Z = np.minimum(Z, 4.0)
    with CsvLog(tmp_path / "front.csv", ["t", "x_front"]) as log:
        for tt, zz in zip(T / math.sqrt(2 * g / a), Z * a):
            log.write([tt, zz])
    m = DM.front_metrics(_FakeMM, tmp_path)["metrics"]
    assert m["front_mm2.25in.max_rel_error"] < 1e-9
    assert m["front_mm2.25in.n_points"] >= 3
    assert 2.5 < m["front_T_wall"] <= 3.2


def test_reference_front_gap_is_positive():
    """Koshizuka & Oka's MPS runs ahead of the experiments (as in tests/cases/test_dam_break.py)."""
    assert 0.0 < DM.reference_front_gap() < 0.5


def test_wedge_times_keep_the_spray_root_below_the_knuckle(th30, th45):
    for beta, th in ((30.0, th30), (45.0, th45)):
        groups = P.wedge_time_groups(beta)
        assert len(groups) >= 5
        all_t = [t for g in groups for t in g["times"]]
        assert len(set(f"{t:.4f}" for t in all_t)) == len(all_t)  # distinct snapshot file names
        hk = 0.1 * math.tan(math.radians(beta))
        for g in groups:
            tau_max = max(g["times"]) - 0.005
            assert max(th["zeta_spray_root"], math.pi / 2) * 2.0 * tau_max < hk
        case = P.wedge_case(beta, 0.007)
        assert set(case.output_times()) == set(all_t)


def test_plan_contents():
    from slamsph.validation.options import LADDER

    q = P.build_plan("quick")
    f = P.build_plan("full")
    for plan in (q, f):
        assert set(plan.wedge_main) == {30.0, 45.0}
        for items in plan.wedge_res.values():
            dxs = [dx for dx, _ in items]
            assert len(dxs) >= 3 and all(abs(a / b - 2) < 1e-9 for a, b in zip(dxs, dxs[1:]))
        assert len(plan.wedge_sens) == 10
        schemes = [plan.runs[k].case.scheme for _, k, _ in plan.wedge_sens]
        assert {s.density_filter for s in schemes} == {"mls", "shepard", "none"}
        assert {s.diffusion for s in schemes} == {"none", "molteni", "fourtakas"}
        assert {s.integrator for s in schemes} == {"predictor-corrector", "symplectic"}
        assert {s.shifting for s in schemes} == {"none", "fickian"}
        assert len({s.c0 for s in schemes}) == 2
        assert {s.wall for s in schemes} == {"dynamic", "adami"}
        # the same options on the dam break; its baseline is the Martin & Moyce run itself
        assert [t for _, _, t in plan.mm_sens] == [t for _, _, t in plan.wedge_sens]
        assert plan.mm_sens[0][1] == plan.martin_moyce[0][1]
        mm = [plan.runs[k].case.scheme for _, k, _ in plan.mm_sens]
        assert [a.c0 is None for a in mm] == [s.c0 is None for s in schemes]
        assert plan.cylinder and all(plan.runs[k].case.shape == "cylinder" for _, k in plan.cylinder)
        # every run but the option variants uses the seed's scheme, whatever the package default
        from slamsph.validation.options import CANDIDATE_SCHEME, SEED_SCHEME

        from slamsph.validation.options import DEFAULT_SCHEME, LADDER, PREVIOUS_DEFAULT

        study = ({k for _, _, keys in plan.ladder for k in keys.values()}
                 | {k for items in plan.default_res.values() for _, k in items}
                 | {k for _, k in plan.cylinder_default + plan.still_water}
                 | {k for _, _, k in plan.dam_break_default}
                 | {k for items in plan.asymmetric.values() for _, k in items})  # issue 22: the default
        variants = ({k for _, k, _ in plan.wedge_sens + plan.mm_sens} | set(plan.wedge_candidate.values())
                    | study)
        cylinders = {k for _, k in plan.cylinder}   # the seed's scheme without gravity (its references have none)
        assert all(plan.runs[k].case.scheme == dataclasses.replace(SEED_SCHEME, gravity=0.0) for k in cylinders)
        assert all(plan.runs[k].case.scheme == SEED_SCHEME for k in plan.runs if k not in variants | cylinders)
        # issue 19's study: every rung's scheme on both wedges; the default refined (halving), the
        # cylinder, still water with both walls and the dam breaks with the default scheme
        rungs = {r.tag: r.scheme for r in LADDER}
        for tag, _, keys in plan.ladder:
            assert set(keys) == {30.0, 45.0}
            assert all(plan.runs[k].case.scheme == rungs[tag] for k in keys.values())
        assert {t for t, _, _ in plan.ladder} >= {"seed", "fourtakas", "default", "default_g0"}
        for items in plan.default_res.values():
            dxs = [dx for dx, _ in items]
            assert len(dxs) >= 2 and all(abs(a / b - 2) < 1e-9 for a, b in zip(dxs, dxs[1:]))
            # the targets' conditions: the default scheme without gravity, as the similarity solution
            assert all(plan.runs[k].case.scheme == dataclasses.replace(DEFAULT_SCHEME, gravity=0.0)
                       for _, k in items)
            assert items[1][1] in {k for t, _, ks in plan.ladder if t == "default_g0" for k in ks.values()}
        assert [w for w, _ in plan.still_water] == ["dynamic", "adami"]
        assert all(plan.runs[k].case.scheme.wall == w for w, k in plan.still_water)
        assert {(kind, tag) for kind, tag, _ in plan.dam_break_default} == {
            (a, b) for a in ("marin", "buchner") for b in ("previous", "default")}
        assert all(plan.runs[k].case.scheme == (DEFAULT_SCHEME if tag == "default" else PREVIOUS_DEFAULT)
                   for _, tag, k in plan.dam_break_default)
        assert [plan.runs[k].case.scheme for k in plan.wedge_candidate.values()] == [CANDIDATE_SCHEME] * 2
        assert [plan.runs[k].case.motion for _, k in plan.drop] == ["free"]
    assert [dx for dx, _ in f.marin] == [0.0037, 0.00275]
    assert f.runs[f.wedge_main[30.0]].case.dx == 0.0016
    assert len(f.ladder) == len(LADDER) and all(f.runs[k].case.dx == 0.0016 for _, _, ks in f.ladder
                                                 for k in ks.values())
    assert [dx for dx, _ in f.default_res[30.0]] == [0.0032, 0.0016, 0.0008]


def test_seed_particle_counts_of_the_marin_resolutions():
    """Seed study sec. 2.6: about 52,000 and 94,000 particles (README: 52,356 and 94,045)."""
    f = P.build_plan("full")
    counts = []
    for dx, key in f.marin:
        case = f.runs[key].case
        counts.append(case.build(case.speed_of_sound()).particles.n)
    assert abs(counts[0] / 52356 - 1) < 0.03, counts
    assert abs(counts[1] / 94045 - 1) < 0.03, counts


def test_an_empty_ladder_panel_says_why():
    """A rung whose run went unstable says when, in its panel's title; one not run says so."""
    from types import SimpleNamespace

    from slamsph.validation.ladder import _no_signal_title

    case = SimpleNamespace(impact_time=lambda: 0.005)
    plan = SimpleNamespace(runs={"k": SimpleNamespace(case=case)})
    records = {"k": {"summary": {"status": "unstable", "t_end": 0.0114}}}
    assert "went unstable at tau = 6.4 ms" in _no_signal_title("rung", "k", plan, records)
    assert _no_signal_title("rung", "k", plan, {}) == "rung: no run"


def _fake_wedge_run(run, th, *, dx, times, scale):
    """A run folder with the files the penetration figure reads: snapshots of the theory's cp
    times ``scale``, and force.csv / wetted.csv at the theory's values."""
    sol = th["solution"]
    z = np.linspace(0.0, 1.5, 301)
    for t in times:
        _write_snapshot(run / f"pressure_distribution_t{t:.4f}.csv", z, scale * np.nan_to_num(sol.cp(z)))
    taus = np.linspace(0.001, 0.02, 20)
    with CsvLog(run / "force.csv", ["t", "tau", "Fz", "Fz_pressure", "Cs"]) as log:
        for tau in taus:
            log.write([tau + 0.005, tau, 1.0, 1.0, th["force_coefficient"]])
    with CsvLog(run / "wetted.csv", ["t", "tau", "s_root", "x_root", "z_root", "z_root_over_Vtau", "s_turnover",
                                     "n_turnover", "z_turnover", "z_turnover_over_Vtau"]) as log:
        for tau in taus:
            log.write([tau + 0.005, tau, 0.0, 0.0, 0.0, 1.1 * th["zeta_spray_root"], 0.0, 0.0, 0.0,
                       th["zeta_spray_root"]])


def test_snapshot_errors_by_penetration_and_their_figure(tmp_path, th30):
    """Each snapshot on its own, at its penetration V tau / dx (tau from the impact time): the
    theory's own profile scaled by 1.1 has a cp_max error of +10% at every snapshot; the figure
    of the resolution study is drawn from such run folders."""
    from types import SimpleNamespace

    from slamsph.validation.checks import fig_penetration_scaling, snapshot_errors_by_penetration

    case = SimpleNamespace(velocity=2.0, dx=0.002, deadrise=30.0, breadth=0.2, gap=0.01,
                           impact_time=lambda: 0.005)
    times = [0.0100, 0.0150]
    runs = {}
    for name, scale in (("a", 1.1), ("b", 1.0)):
        runs[name] = tmp_path / name
        runs[name].mkdir()
        _fake_wedge_run(runs[name], th30, dx=case.dx, times=times, scale=scale)
    e = snapshot_errors_by_penetration(case, runs["a"], th30)
    np.testing.assert_allclose(e["penetration"], [2.0 * 0.005 / 0.002, 2.0 * 0.010 / 0.002])
    np.testing.assert_allclose(e["cp_max_rel_error"], [0.1, 0.1], atol=0.01)
    assert np.all(e["rms_cp_error_over_cpmax"] > 0.02)
    assert np.all(snapshot_errors_by_penetration(case, runs["b"], th30)["rms_cp_error_over_cpmax"] < 0.01)
    plan = SimpleNamespace(default_res={30.0: [(0.002, "a"), (0.001, "b")]},
                           runs={k: SimpleNamespace(case=case) for k in runs})
    records = {k: {"run_dir": str(v)} for k, v in runs.items()}
    (tmp_path / "fig").mkdir()
    w = M.wetted_metrics(case, runs["a"], th30, 0.004, 0.02)  # the turnover is the spray root
    assert abs(w["wetted_rel_error"]) < 1e-12 and w["wetted_rel_error_thickness"] == pytest.approx(0.1)
    out = fig_penetration_scaling(tmp_path / "fig", plan, records, {30.0: th30}, 30.0)
    assert out is not None and (tmp_path / "fig" / "penetration_wedge30.png").stat().st_size > 10_000
    assert fig_penetration_scaling(tmp_path / "fig", plan, {}, {30.0: th30}, 30.0) is None  # no runs


def test_cylinder_tank_keeps_the_echo_out_of_the_window():
    """The impact's pressure wave travels at c0 to the tank's side walls and floor and back: in
    the validation's cylinder tank it returns after the Campbell & Weynberg window ends
    (s/D = CS_WINDOW[1]), at every resolution (``plan.echo_free_half_width``)."""
    from slamsph.signals import CS_WINDOW

    assert P.echo_free_half_width(60.0, 0.04) == 1.45  # 60 x 0.04 / (2 x 0.85) = 1.41, to 5 cm
    assert P.echo_free_half_width(10.0, 0.01) == 0.5  # never smaller than the seed's tank
    for dx in (0.01, 0.004, 0.002):
        c = P.cylinder_case(dx)
        window = CS_WINDOW[1] * 2.0 * c.radius / c.velocity  # s after the impact
        c0 = c.speed_of_sound()
        # the echo's front, measured at 0.88 of 2 x depth / c0 (``cases.entry.ECHO_FRONT``), still late
        assert 0.85 * 2.0 * c.depth / c0 > window and 0.85 * 2.0 * (0.5 * c.tank_width) / c0 > window
        assert c.tank_height - c.depth == pytest.approx(P.CYLINDER_HEADROOM)
        c.validate()


def test_cylinder_runs_without_gravity():
    """The cylinder's references, Campbell & Weynberg's fit of the slamming force and the 2D
    modified Logvinovich model (Korobkin 2004), hold no buoyancy: the validation's cylinders, the
    seed's and the default's, run without gravity, the default's with the targets' scheme."""
    from slamsph.cases import SectionEntry
    from slamsph.validation.options import TARGET_SCHEME

    plan = P.build_plan("full")
    assert plan.cylinder and plan.cylinder_default
    for _, key in plan.cylinder + plan.cylinder_default:
        assert plan.runs[key].case.scheme.gravity == 0.0
    for _, key in plan.cylinder_default:
        assert plan.runs[key].case.scheme == TARGET_SCHEME
        # its probes read as a user's run reads them (a probe dry until the water reaches it)
        assert plan.runs[key].case.pressure_readout == SectionEntry.pressure_readout == "reaction"


def test_targets_rung_runs_without_gravity_in_an_echo_free_tank():
    """Issue 19's targets are read in the similarity solution's conditions: no gravity, and a tank
    whose walls and floor send the impact's echo back after the last comparison snapshot
    (``plan.unbounded_tank``); the refinement study runs the same way."""
    from slamsph.validation.options import LADDER, TARGET_TAG

    plan = P.build_plan("full")
    rung = next(r for r in LADDER if r.tag == TARGET_TAG)
    assert rung.scheme.gravity == 0.0 and rung.unbounded
    keys = next(ks for t, _, ks in plan.ladder if t == TARGET_TAG)
    refined = {k for items in plan.default_res.values() for _, k in items}
    for beta, key in keys.items():
        assert key in refined  # the refinement's main point is the rung's run
    for key in refined | set(keys.values()):
        c = plan.runs[key].case
        window = max(c.distribution_times) - c.impact_time()
        c0 = c.speed_of_sound()
        assert c.scheme.gravity == 0.0
        # the echo's front, measured at 0.87-0.92 of 2 x depth / c0 in the seed's tank at 30 deg
        assert 0.85 * 2.0 * c.depth / c0 > window and 0.85 * c.tank_width / c0 > window
        assert c.tank_height - c.depth == pytest.approx(1.0 - 0.5)  # the seed's air above the water


def test_force_metrics_give_the_raw_samples_errors_beside_the_fit(tmp_path, th30):
    """A force that swings +-10% about the theory's F = C rho V^3 tau (C: the similarity
    solution's force coefficient, ``theory.similarity``): the fit over whole periods is the
    theory's, the raw samples' RMS error is 0.1/sqrt(2) and the worst is 0.1 (signed)."""
    case = P.wedge_case(30.0, 0.01)
    c = th30["force_coefficient"]
    tau = np.linspace(0.0, 0.02, 4001)
    scale = case.scheme.rho0 * case.velocity ** 3 * tau
    swing = 0.1 * np.sin(2 * np.pi * tau / 0.004)
    fz = c * scale * (1.0 + swing)
    _write_force_csv(tmp_path, tau, fz)
    m = M.force_metrics(case, tmp_path, th30, 0.004, 0.02)
    assert abs(m["cs_rel_error"]) < 0.01  # the fit averages the swing out
    assert m["cs_samples_rms_rel_error"] == pytest.approx(0.1 / math.sqrt(2), rel=0.01)
    assert abs(m["cs_samples_worst_rel_error"]) == pytest.approx(0.1, rel=1e-3)
    # a steady 5% excess: the samples' errors equal the fit's
    _write_force_csv(tmp_path, tau, 1.05 * c * scale)
    m = M.force_metrics(case, tmp_path, th30, 0.004, 0.02)
    assert m["cs_rel_error"] == pytest.approx(0.05, abs=1e-9)
    assert m["cs_samples_rms_rel_error"] == pytest.approx(0.05, abs=1e-9)
    assert m["cs_samples_worst_rel_error"] == pytest.approx(0.05, abs=1e-9)


def _write_force_csv(folder, tau, fz):
    """force.csv of a run with the vertical force fz at the times tau after impact (the other
    columns as a run writes them; Cs is not read by the metrics)."""
    rows = ["t,tau,Fz,Fz_pressure,Cs"] + [f"{t + 0.005:.10g},{t:.10g},{f:.12g},{f:.12g},nan"
                                          for t, f in zip(tau.tolist(), fz.tolist())]
    (folder / "force.csv").write_text("\n".join(rows) + "\n")
