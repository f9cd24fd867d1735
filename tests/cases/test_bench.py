"""Smoke test of the benchmark (issue 6): ``bench_case`` on a coarse still-water tank reports
the fields the issue names, and ``case_simulation`` (the benchmarks' starting state) advances
the steps it is asked for."""
import numba

from slamsph.bench import bench_case, build_case, case_simulation


def test_bench_case_reports_the_fields_the_issue_names():
    try:
        r = bench_case("still-water", steps=3, warmup=1, dx=0.02, threads=1)
    finally:
        numba.set_num_threads(numba.config.NUMBA_NUM_THREADS)
    assert r["steps"] == 3 and r["threads"] == 1
    assert r["particles"] > 1000
    assert r["particle_steps_per_second"] > 0
    assert {"neighbours", "forces", "integration", "probes", "output"} <= set(r["phase_seconds_per_step"])
    assert 0 < r["array_bytes_per_particle"] < 1000


def test_case_simulation_advances_the_steps_asked_for():
    sim = case_simulation(build_case("still-water", dx=0.02), steps=2)
    assert sim.step_count == 2
    sim.check()
