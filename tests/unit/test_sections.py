"""Body sections (slamsph.sections) and the cylinder slamming theory (slamsph.theory.cylinder)."""

import math

import numpy as np
import pytest

from slamsph.config import ConfigError
from slamsph.sections import cylinder, from_offsets, from_points, load_csv
from slamsph.theory import cylinder as cyl


def test_cylinder_geometry_and_arc_length_from_the_keel():
    c = cylinder(0.1)
    assert c.perimeter == pytest.approx(2 * math.pi * 0.1, rel=1e-4)
    assert c.area == pytest.approx(math.pi * 0.01, rel=1e-4)
    assert c.breadth == pytest.approx(0.2, rel=1e-6) and c.symmetric()
    x, y, nx, ny = c.at(np.array([0.0, 0.25 * c.perimeter, 0.5 * c.perimeter]))
    assert np.allclose(x, [0.0, 0.1, 0.0], atol=1e-6) and np.allclose(y, [0.0, 0.1, 0.2], atol=1e-6)
    assert np.allclose(nx, [0.0, 1.0, 0.0], atol=1e-2) and np.allclose(ny, [-1.0, 0.0, 1.0], atol=1e-2)


@pytest.mark.parametrize("dx", [0.01, 0.005])
def test_boundary_layers_parallel_to_the_surface_and_mirror_symmetric(dx):
    c = cylinder(0.1, dx=dx)
    lat = c.boundary_particles(dx, 3)
    r = np.hypot(lat.x, lat.y - 0.1)
    # every particle on one of the three rings (k + 1/2) dx inside the surface
    ring = np.round((0.1 - r) / dx - 0.5)
    assert set(np.unique(ring)) == {0.0, 1.0, 2.0}
    assert np.allclose(0.1 - r, (ring + 0.5) * dx, atol=1e-3 * dx)
    # spacing along each ring close to dx
    for k in range(3):
        n = np.sum(ring == k)
        assert 2 * math.pi * (0.1 - (k + 0.5) * dx) / n == pytest.approx(dx, rel=0.05)
    # mirror symmetric, nobody on the axis
    assert np.min(np.abs(lat.x)) > 0.1 * dx
    pts = {(round(a, 9), round(b, 9)) for a, b in zip(lat.x, lat.y)}
    assert all((round(-a, 9), round(b, 9)) in pts for a, b in zip(lat.x, lat.y))


def test_offsets_make_a_closed_symmetric_section():
    # a V-shaped bottom (30 deg deadrise) widening into vertical sides: 0.2 m wide, 0.15 m high
    z = [0.0, 0.1 * math.tan(math.radians(30)), 0.15]
    hb = [0.0, 0.1, 0.1]
    s = from_offsets(z, hb)
    assert s.symmetric() and s.breadth == pytest.approx(0.2)
    assert s.height == pytest.approx(0.15)
    assert s.x[0] == 0 and s.y[0] == 0 and s.area > 0
    face = 0.1 / math.cos(math.radians(30))
    x, y, nx, ny = s.at(np.array([0.5 * face]))
    assert x[0] == pytest.approx(0.05) and nx[0] == pytest.approx(math.sin(math.radians(30)))
    lat = s.boundary_particles(0.005, 3)
    assert np.all(s.contains(lat.x, lat.y))
    d = s.distance_to_surface(lat.x, lat.y)
    assert d.min() > 0.2 * 0.005 and d.max() < 3 * 0.005 + 1e-9
    # flat-bottomed section: starts on the axis
    box = from_offsets([0.0, 0.1], [0.05, 0.05])
    assert box.x[0] == 0.0 and box.symmetric() and box.area == pytest.approx(0.01)


def test_csv_forms_and_errors(tmp_path):
    (tmp_path / "off.csv").write_text("# a section\nz,half_breadth\n0,0\n0.05,0.08\n0.1,0.1\n")
    s = load_csv(tmp_path / "off.csv")
    assert s.symmetric() and s.breadth == pytest.approx(0.2)
    # a clockwise closed polygon is reoriented and starts at its lowest vertex
    (tmp_path / "poly.csv").write_text("x,y\n0,1\n1,1\n0.5,0\n0,1\n")
    p = load_csv(tmp_path / "poly.csv")
    assert p.area > 0 and (p.x[0], p.y[0]) == (0.0, 0.0)
    for text, msg in [("a,b\n1,2\n3,4\n", "header"), ("z,half_breadth\n0,0\n", "header and at least"),
                      ("z,half_breadth\n0.1,0\n0.0,0.1\n", "increasing"), ("x,y\n0,0\n1,1\n2,2\n", "no area")]:
        (tmp_path / "bad.csv").write_text(text)
        with pytest.raises(ConfigError, match=msg):
            load_csv(tmp_path / "bad.csv")
    with pytest.raises(ConfigError, match="does not exist"):
        load_csv(tmp_path / "missing.csv")
    with pytest.raises(ConfigError):
        from_points([0, 1], [0, 1])


def test_cylinder_slamming_theory():
    # first-instant values: von Karman pi, Wagner 2 pi; Campbell & Weynberg 5.15 at s = 0
    assert float(cyl.von_karman(0.0)) == pytest.approx(math.pi)
    assert float(cyl.wagner(0.0)) == pytest.approx(2 * math.pi)
    assert float(cyl.campbell_weynberg(0.0)) == pytest.approx(5.15)
    # von Karman from its definition: F = V^2 d(m_a)/ds, m_a = rho pi c^2 / 2, c^2 = 2 R s - s^2
    R, s, ds = 0.1, 0.03, 1e-7
    ma = lambda s: math.pi * (2 * R * s - s * s) / 2  # noqa: E731  (rho = 1)
    cs = (ma(s + ds) - ma(s - ds)) / (2 * ds) / (0.5 * 2 * R)
    assert float(cyl.von_karman(s / (2 * R))) == pytest.approx(cs, rel=1e-6)
    # C&W decreases from 5.15 towards its linear tail
    v = cyl.campbell_weynberg(np.array([0.0, 0.05, 0.2, 0.5]))
    assert np.all(np.diff(v) < 0)


def test_wagner_contact_of_the_circle():
    # Wagner (1932): int_0^{pi/2} f(c sin t) dt = (pi/2) s; c^2 -> 4 R s for a shallow keel
    # (the osculating parabola, Faltinsen 1990 sec. 9.2), below it beyond
    from scipy import integrate

    R = 0.1
    c, dc = cyl.wagner_contact(1e-6, R)
    assert c == pytest.approx(math.sqrt(4 * R * 1e-6), rel=1e-5)
    for s in (0.002, 0.01, 0.03):
        c, dc = cyl.wagner_contact(s, R)
        f = lambda t: R - math.sqrt(R * R - (c * math.sin(t)) ** 2)  # noqa: E731
        assert integrate.quad(f, 0, math.pi / 2)[0] == pytest.approx(math.pi / 2 * s, rel=1e-10)
        assert c < math.sqrt(4 * R * s)
        h = 1e-7   # dc/ds by a central difference of c(s)
        fd = (cyl.wagner_contact(s + h, R)[0] - cyl.wagner_contact(s - h, R)[0]) / (2 * h)
        assert dc == pytest.approx(fd, rel=1e-6)
    with pytest.raises(ValueError, match="Wagner's contact"):
        cyl.wagner_contact(2 * R * 0.19, R)   # past the equator's s/D = (1 - 2/pi)/2 = 0.18


def test_mlm_slamming_coefficient_of_the_circle():
    # Korobkin (2004) MLM: Cs -> Wagner's 2 pi as s -> 0; the force is the positive part of
    # mlm_pressure, integrated here again by adaptive quadrature in x
    from scipy import integrate, optimize

    assert cyl.mlm(1e-8) == pytest.approx(2 * math.pi, rel=2e-3)
    for sd in (0.02, 0.08, 0.14):
        s = 2 * sd   # R = 1
        c, dc = cyl.wagner_contact(s)
        p = lambda x: float(cyl.mlm_pressure(x, s))  # noqa: E731
        assert p(0.0) == pytest.approx(dc - 0.5, rel=1e-12)       # at the keel: c dc/ds / c - 1/2
        x_star = optimize.brentq(p, 0.0, c * (1 - 1e-12))
        force = 2 * integrate.quad(p, 0.0, x_star, limit=200)[0]  # F / (rho V^2 R) = Cs
        assert cyl.mlm(sd) == pytest.approx(force, rel=1e-6)
    v = cyl.mlm(np.array([0.0, 0.05, 0.1, 0.15, cyl.MLM_LAST_S_OVER_D + 1e-3]))
    assert np.isnan(v[0]) and np.isnan(v[-1])
    assert np.all(np.diff(v[1:4]) < 0)
    assert float(cyl.mlm(0.1)) < float(cyl.wagner(0.1))


def test_buoyancy_cs_is_the_displaced_segment_weight():
    # shoelace area of the circle's part below the undisturbed surface, s deep
    R, s, V, g = 0.1, 0.03, 2.0, 9.81
    t = np.linspace(-math.acos((R - s) / R), math.acos((R - s) / R), 20001)
    x, y = R * np.sin(t), R - R * np.cos(t)        # keel at y = 0, surface at y = s
    area = 0.5 * abs(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
    cs = float(cyl.buoyancy_cs(s / (2 * R), diameter=2 * R, speed=V, gravity=g))
    assert cs == pytest.approx(1000 * g * area / (0.5 * 1000 * V * V * 2 * R), rel=1e-6)
    assert float(cyl.buoyancy_cs(0.0, diameter=0.2, speed=2.0)) == 0.0


def test_mlm_probe_pressure_on_the_arc():
    # the model's pressure at a probe: rho V^2 mlm_pressure at x = R sin(arc / R) while wet
    from slamsph.theory import mlm

    R, V, rho = 0.1, 2.0, 1000.0
    prof = cyl.profile(R)
    tau = np.array([-1e-3, 0.0, 2e-3, 6e-3, 0.5 * R / V])
    keel = mlm.probe_pressure(prof, 0.0, tau, speed=V, rho=rho)
    assert np.isnan(keel[0]) and np.isnan(keel[1]) and np.isnan(keel[-1])  # before contact, past the end
    for t, p in zip(tau[2:4], keel[2:4]):
        c, dc = cyl.wagner_contact(V * t / R)        # lengths in R: dc/ds is the same
        assert p == pytest.approx(rho * V * V * (dc - 0.5), rel=1e-12)
    x = R * math.sin(0.05 / R)                       # 5 cm of arc from the keel
    p = mlm.probe_pressure(prof, x, tau[2:4], speed=V, rho=rho)
    wet = [cyl.wagner_contact(V * t, R)[0] > x for t in tau[2:4]]
    assert wet == [False, True] and np.isnan(p[0])   # dry at 2 ms: Wagner's contact is short of it
    assert p[1] == pytest.approx(rho * V * V * float(cyl.mlm_pressure(x / R, V * tau[3] / R)), rel=1e-12)
    assert cyl.mlm(0.1) == pytest.approx(float(mlm.slamming_coefficient(prof, 0.1, 2 * R)), rel=1e-9)


def test_starboard_profile_of_sections():
    from slamsph import sections

    sec = sections.from_offsets([0.0, 0.05, 0.1, 0.2], [0.02, 0.08, 0.1, 0.1])   # flat keel, then a wall
    x, y = sec.starboard_profile()
    assert list(x) == [0.0, 0.02, 0.08, 0.1] and list(y) == [0.0, 0.0, 0.05, 0.1]
    c = sections.cylinder(0.1)
    x, y = c.starboard_profile()
    assert x[-1] == pytest.approx(0.1) and y[-1] == pytest.approx(0.1)         # to the equator
