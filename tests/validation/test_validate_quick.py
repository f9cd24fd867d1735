"""``slamsph validate --quick`` end to end: the whole pipeline at coarse resolutions into tmp_path.

In the default suite: measured 3 min 41 s wall (148 s of CPU) with one numba thread on the 2-core
development machine while other runs shared it (load average 5); it runs with ``--threads 1``
because on the oversubscribed machine two numba threads were much slower (the 45 deg, 7 mm wedge
run took 109 s with two threads against 9-18 s with one, in pipeline runs at similar load). If it
ever exceeds ~4 min in CI, mark both tests ``slow``. (All of tests/validation: 6 min 35 s wall
but 3 min 3 s of CPU at load average ~5, so about 3 min on a quiet 2-core machine.)

Bounds are loose on purpose: they catch a broken pipeline (a wrong normalisation, time origin,
sign or unit), not accuracy, which the coarse runs (dx = 7 mm, 5,700 particles; seed: 1.6 mm,
200,000) do not have. Each is about 2-4x what the quick runs gave when it was written. The
wedge profile metrics are single-snapshot figures (issue 19): "mean" is the signed mean over the
25 snapshots, "worst" the worst one. The seed's scheme (the "wedge30/45" runs) is far noisier at
7 mm than the default scheme (the ladder's "default" rung), so each has its own bounds. The
default's figures are of the reaction read-out (issue 19; with the fluid read-out they were
18 / 17%, -15 / +2%, -29 / -25% and +10 / +15%). The spray root is the turnover point of the
free surface (session 27; the root by thickness read -34 / -15%):

=============================================  =============  ===============
metric                                         quick gave     bound
=============================================  =============  ===============
wedge30/45 cs_rel_error (seed scheme)          +12.2 / +5.5%  |x| < 40%
wedge30/45 rms_cp_error_over_cpmax_mean        46 / 44%       < 100%
wedge30/45 cp_max_rel_error_mean               +67 / +48%     -50% .. +150%
wedge30/45 wetted_rel_error (turnover point)   +29 / +14%     |x| < 50%
default 30/45 rms_cp_error_over_cpmax_mean     20 / 19%       < 40%
default 30/45 cp_max_rel_error_mean            -11 / +20%     |x| < 40%
default 30/45 cp_max_rel_error (worst)         -32 / +55%     |x| < 70%
default 30/45 cs_after_4ms_rel_error           +10 / +15%     |x| < 40%
martin-moyce front vs K&O MPS, max             3.9%           < 10%
martin-moyce front vs M&M, mean                +13.5%         0 .. +30% (ahead, as every inviscid run)
MARIN gauge x = 2.638 m, RMS / H               0.017          < 0.05
cylinder Cs vs Campbell & Weynberg             mean +53%      0 .. +150% (dx = D/20: the coarse
                                                              run's Cs lies above the fit)
=============================================  =============  ===============
"""

import json

import pytest

from slamsph.cli import main


@pytest.fixture(scope="module")
def quick(tmp_path_factory):
    import numba

    out = tmp_path_factory.mktemp("validate") / "quick"
    threads = numba.get_num_threads()
    try:
        assert main(["validate", "--quick", "--workers", "2", "--threads", "1", "--out", str(out)]) == 0
    finally:
        numba.set_num_threads(threads)
    return out, json.loads((out / "metrics.json").read_text())


def test_report_and_metrics_exist(quick):
    out, m = quick
    text = (out / "report.md").read_text()
    assert (out / "report.html").exists()
    for name in ("wedge30_cp_profiles", "wedge45_probes", "wedge30_resolution", "wedge30_sensitivity",
                 "dam_break_marin_gauges", "dam_break_front", "cylinder_cs"):
        assert (out / "figures" / f"{name}.png").exists(), name
        assert f"figures/{name}.png" in text
    assert m["meta"]["mode"] == "quick" and not m["meta"]["problems"]
    for key in ("wedge30.cp_max_rel_error", "wedge45.zeta_at_cp_max_err_over_root",
                "dam_break_martin_moyce.front_max_rel_error", "wedge30_res.cs_rel_error.order_fit",
                "cylinder.cs_cw_rms_rel_error", "dam_break_sens.fourtakas.front_max_rel_error",
                "dam_break_sens.shifting.front_max_rel_error", "wedge30_sens.adami.probe_s0.02.noise_over_cpmax",
                "dam_break_sens.adami_fourtakas.front_max_rel_error", "drop30.speed_loss_rel_error",
                "drop30.speed_loss_rel_error_vs_wagner", "wedge45_candidate.cp_max_rel_error_abs_mean",
                "ladder.default.wedge45.rms_cp_error_over_cpmax_mean",
                "ladder.default_g0.wedge30.cs_after_4ms_rel_error", "ladder.seed.wedge30.probe_s0.02.noise_over_cpmax"):
        assert key in m["metrics"], key
    assert set(m["targets"]) >= {"wedge30.cp_max_rel_error", "wedge45.cs_rel_error"}
    # issue 19's targets are read on the default scheme without gravity, as the similarity solution
    issue19 = [k for k in m["targets"] if k.startswith("ladder.")]
    assert issue19 and all(k.startswith("ladder.default_g0.") for k in issue19)
    runs = [k for k in m["metrics"] if k.startswith("run.") and k.endswith(".particles")]
    # 17 + the 9 scheme options on the dam break (the baseline is shared) + the candidate-default
    # wedges (at 14 mm in quick mode; the 30 deg one is the sensitivity study's Fourtakas run)
    # + the free-fall drop = 28; + issue 19's: the ladder's fourtakas and default rungs on both
    # wedges (its seed rung is the wedge30/45 runs), the default scheme at 14 mm and on the
    # cylinder, still water with each wall, MARIN and Buchner with the previous and the default
    # scheme = 40; + issue 22's asymmetric section at 14 mm: the two heeled wedges (vertical and
    # oblique), the free roll drop and the water exit = 44; + the default without gravity on both
    # wedges (the targets' rung; the 14 mm point of the refinement is gravity-free too) = 46
    assert len(runs) == 40 + 4 + 2


def test_coarse_metrics_within_loose_bounds(quick):
    _, r = quick
    m = r["metrics"]
    assert abs(m["theory_wedge30.force_coefficient"] / 14.1 - 1) < 0.01  # issue 5: 14.1, converged
    for b in ("30", "45"):
        assert abs(m[f"wedge{b}.cs_rel_error"]) < 0.4
        assert m[f"wedge{b}.rms_cp_error_over_cpmax_mean"] < 1.0
        assert -0.5 < m[f"wedge{b}.cp_max_rel_error_mean"] < 1.5
        assert abs(m[f"wedge{b}.wetted_rel_error"]) < 0.5
        for rung in ("default", "default_g0"):
            d = f"ladder.{rung}.wedge{b}."
            assert m[d + "rms_cp_error_over_cpmax_mean"] < 0.4
            assert abs(m[d + "cp_max_rel_error_mean"]) < 0.4
            assert abs(m[d + "cp_max_rel_error"]) < 0.7
            assert abs(m[d + "cs_after_4ms_rel_error"]) < 0.4
    assert m["dam_break_martin_moyce.front_ko_mps.max_rel_error"] < 0.10
    assert 0.0 < m["dam_break_martin_moyce.front_mm2.25in.mean_rel_error"] < 0.30
    assert m["dam_break_marin.gauge_x2.638.rms_error_over_H"] < 0.05
    assert 0.0 < m["cylinder.cs_cw_mean_rel_error"] < 1.5
    assert 1.0 < m["cylinder.cs_mean_window"] < 5.15   # between C&W's tail and its s = 0 value
    # free fall at dx = 14 mm (7 particles across the half-breadth): the wedge feels the water a
    # kernel width early, so it loses more speed than the momentum theory says (measured +48%);
    # it must still lose some, and less than twice the theory's (slamsph.theory.drop)
    assert 0.0 < m["drop30.sph_speed_loss"] < 2.0 * (m["drop30.impact_speed"] - m["drop30.theory_speed_end"])
