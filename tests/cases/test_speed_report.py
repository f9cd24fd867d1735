"""Speed as the user sees it (issue 21 item 11): the run prints the step loop's rate and the rate
by wall clock; the measurements' cheaper paths (serial interpolation for few points, the spray
root's scan that stops at the first thin column, the gauges' scan that stops at the surface)
give the same numbers bit for bit as their definitions. The cost itself is a
benchmark (benchmarks/probe_cost.py), not a timed test."""

import json

import numpy as np

from slamsph.backends import cpu_cells
from slamsph.bench import case_simulation
from slamsph.cases import WedgeEntry
from slamsph.cli import main
from slamsph.probes import interpolate_fluid


def test_run_prints_loop_and_wall_clock_rates(tmp_path, capsys):
    out = tmp_path / "sw"
    assert main(["run", "still-water", "--dx", "0.05", "--t-end", "0.01", "--quiet", "--out", str(out)]) == 0
    text = capsys.readouterr().out
    s = json.loads((out / "summary.json").read_text())
    loop, wall = s["particle_steps_per_second"], s["particle_steps_per_wall_second"]
    assert 0 < wall < loop  # the wall clock includes the set-up and the compilation
    assert f"{loop / 1e6:.2f} M particle-steps/s in the step loop" in text
    assert f"{wall / 1e6:.2f} M by wall clock" in text


def _wet_wedge():
    case = WedgeEntry(dx=0.012, t_end=0.02).validate()
    sim = case_simulation(case, steps=0)
    while sim.t < 0.012:
        sim.step()
    sim.update_cells()
    return case, sim


def test_serial_and_threaded_interpolation_agree_bit_for_bit(monkeypatch):
    case, sim = _wet_wedge()
    rng = np.random.default_rng(1)
    px = rng.uniform(0.3, 0.7, 3000)
    py = rng.uniform(0.3, 0.6, 3000)
    monkeypatch.setattr(cpu_cells, "SERIAL_POINTS", 10**9)
    serial = interpolate_fluid(sim, px, py, sim.particles.p)
    monkeypatch.setattr(cpu_cells, "SERIAL_POINTS", 0)
    threaded = interpolate_fluid(sim, px, py, sim.particles.p)
    for a, b in zip(serial, threaded):
        assert np.array_equal(a, b, equal_nan=True)
    assert np.isfinite(serial[1]).sum() > 100  # the points are in the water


def test_face_thickness_is_the_scan_point_by_point():
    from slamsph.spray_root import face_thickness

    case, sim = _wet_wedge()
    right, _ = case.faces_now(sim)
    s = np.arange(0.25 * case.dx, right.length, 0.5 * case.dx)
    got = face_thickness(sim, right, s, offset=case.offset, max_depth=4 * case.dx)
    depths = np.arange(0.0, 4 * case.dx, 0.5 * case.dx)
    want = np.zeros(s.size)
    for k in range(s.size):  # the definition: the first depth along the normal where the fill < 1/2
        fill = np.array([interpolate_fluid(sim, *right.points(s[k:k + 1], case.offset + d), sim.particles.p)[0][0]
                         for d in depths])
        dry = np.nonzero(fill < 0.5)[0]
        want[k] = 4 * case.dx if dry.size == 0 else depths[dry[0]]
    assert np.array_equal(got, want) and (got > 0).any() and (got < 4 * case.dx).any()


def test_spray_root_scan_is_the_first_thin_column_of_face_thickness():
    from slamsph.spray_root import face_thickness, spray_root

    case, sim = _wet_wedge()
    for face in case.faces_now(sim):
        s = np.arange(0.25 * case.dx, face.length, 0.5 * case.dx)
        for thick in (case.root_thick, 2 * case.dx, 5 * case.dx):
            got = spray_root(sim, face, offset=case.offset, root_thickness=thick)
            # the definition: the first face position whose thickness is below the threshold
            th = face_thickness(sim, face, s, offset=case.offset, max_depth=thick + case.dx)
            thin = np.nonzero(th < thick)[0]
            k = thin[0] if thin.size else -1
            want = face.length if k < 0 else (0.0 if k == 0 else s[k - 1] + 0.5 * (s[k] - s[k - 1]))
            assert got == want
        assert 0 < spray_root(sim, face, offset=case.offset, root_thickness=case.root_thick) < face.length


def test_gauge_scan_is_water_height_of_the_whole_column():
    from slamsph.cases import DamBreak
    from slamsph.probes import HeightGauges, water_height

    case = DamBreak.from_preset("marin", dx=0.03).validate()
    sim = case_simulation(case, steps=0)
    while sim.t < 0.4:
        sim.step()
    sim.update_cells()
    xs = [0.2, 0.6, 1.0, 1.5, 2.228, 2.7, 3.1]
    got = HeightGauges([f"h{x}" for x in xs], xs, 0.0, case.tank_height).sample(sim)
    step = sim.dx / 4.0
    ys = np.arange(0.0 + 0.5 * step, case.tank_height, step)  # HeightGauges' heights
    for xg, h in zip(xs, got):  # the definition: the fill fraction of the whole column
        fill, _ = interpolate_fluid(sim, np.full(ys.size, xg), ys, sim.particles.p)
        assert h == water_height(ys, fill, 0.0, 0.5)
    assert sum(h > 0 for h in got) >= 3 and sum(h == 0 for h in got) >= 1


def test_the_spray_root_is_zero_before_impact():
    """Before impact the thickness points, offset outside the face, are already in the water
    (the old reading: a root several mm up the face); the wetted length reads 0 until the apex
    reaches the calm water."""
    from slamsph.cases.wedge_outputs import WettedLength
    from slamsph.spray_root import spray_root

    case = WedgeEntry(dx=0.012, t_end=0.02).validate()
    sim = case_simulation(case, steps=0)
    while sim.t < 0.004:  # the apex 2 mm above the calm water (impact at 0.005 s)
        sim.step()
    sim.update_cells()
    right, _ = case.faces_now(sim)
    assert spray_root(sim, right, offset=case.offset, root_thickness=case.root_thick) > 0
    gauge = WettedLength(case)
    row = dict(zip(gauge.columns, gauge.sample(sim)))
    assert row["s_root"] == 0.0 and row["s_root_left"] == 0.0
    while sim.t < 0.008:  # after impact the root is read again
        sim.step()
    sim.update_cells()
    row = dict(zip(gauge.columns, gauge.sample(sim)))
    assert row["s_root"] > 0 and row["s_root_left"] > 0


def _turnover_by_definition(sim, face, depth):
    """The turnover point read line by line from s = 0 (``spray_root.spray_root_turnover``'s
    definition): on each line parallel to the face (dx apart, then the two dx/2 either side of
    the nearest), the first crossing of the fill fraction's 1/2 level on points 2 dx apart, the
    interval of the crossing halved twice (the fill at its middle), linear on what is left; the
    nearest over the lines; NaN where that is the farthest line."""
    from slamsph.spray_root import TURNOVER_NEAREST

    dx = sim.dx
    ds, dn = 2 * dx, dx
    n_lo, s_max = TURNOVER_NEAREST * dx, face.length
    i_max = int(np.ceil(s_max / ds))

    def fill(px, py, s):
        return interpolate_fluid(sim, px + s * face.tx, py + s * face.ty, sim.particles.p)[0]

    def crossing(n):
        px, py = face.x0 + n * face.nx, face.y0 + n * face.ny
        s = np.minimum(np.arange(i_max + 1) * ds, s_max)
        f = fill(px, py, s)
        dry = np.nonzero(f < 0.5)[0]
        if f[0] < 0.5 or dry.size == 0:
            return s_max
        j = dry[0]
        s0, f0, s1, f1 = s[j - 1], f[j - 1], s[j], f[j]
        for _ in range(2):
            sm = 0.5 * (s0 + s1)
            fm = fill(px, py, np.array([sm]))[0]
            if fm < 0.5:
                s1, f1 = sm, fm
            else:
                s0, f0 = sm, fm
        return s0 + (f0 - 0.5) / (f0 - f1) * (s1 - s0)

    lines = [depth - k * dn for k in range(int((depth - n_lo) / dn) + 1)]
    read = [(crossing(n), n) for n in lines]
    best = min((c for c in read if c[0] < s_max), default=(s_max, -1.0))
    if best[1] >= 0:
        halves = [n for n in (best[1] + 0.5 * dn, best[1] - 0.5 * dn) if n_lo <= n <= depth]
        best = min([best] + [c for c in ((crossing(n), n) for n in halves) if c[0] < best[0]])
    return (np.nan, np.nan) if best[1] == depth else best


def test_turnover_scan_is_its_definition_read_line_by_line():
    """The scan reads its lines in another order and stops each at the nearest crossing found
    so far; that is the same point as reading every line from s = 0 to its first crossing, bit
    for bit; the turnover lies on the face, off its ends, after impact; (0, 0) before impact,
    NaN while the apex is shallower than the nearest line."""
    from slamsph.spray_root import TURNOVER_NEAREST, spray_root_turnover

    case = WedgeEntry(dx=0.006, t_end=0.03).validate()
    sim = case_simulation(case, steps=0)
    while sim.t < 0.021:  # V tau = 32 mm: the root below the knuckle (57.7 mm above the apex)
        sim.step()
    sim.update_cells()
    depth = case.depth - case.kinematics(sim)[1]
    assert depth > 5 * case.dx
    for face in case.faces_now(sim):
        got = spray_root_turnover(sim, face, depth=depth)
        want = _turnover_by_definition(sim, face, depth)
        assert np.array_equal(got, want, equal_nan=True), (got, want)
        assert 0.0 < got[0] < face.length and TURNOVER_NEAREST * case.dx <= got[1] < depth
    assert spray_root_turnover(sim, face, depth=0.0) == (0.0, 0.0)  # before impact
    assert np.isnan(spray_root_turnover(sim, face, depth=TURNOVER_NEAREST * case.dx)).all()  # no line fits
