"""The Riemann solver's wall form (Zhang, Hu & Adams 2017, J. Comput. Phys. 335:605, Sec. 3.3:
the fluid-wall Riemann problem along the wall normal, the wall state mirrored) and the wall
normals it reads: each term against its formula written out here, and the drag that the pair
form puts on flow along a wall, which the wall form does not."""

import math

import numpy as np
import pytest

from slamsph.config import ConfigError, SchemeConfig
from slamsph.geometry import block, nearest_surface_normals, tank_walls, wedge_body
from slamsph.kernels import get_kernel
from slamsph.physics.riemann import (riemann_pressure, riemann_pressure_fluid,
                                     riemann_wall_dissipation)
from slamsph.scheme import build_scheme
from slamsph.sections import cylinder
from slamsph.simulation import Simulation
from slamsph.state import BODY, FLUID, WALL, concatenate, make_particles

C0 = 20.0
RHO0 = 1000.0


def _params(eta=3.0):
    return build_scheme(SchemeConfig(c0=C0, riemann_eta=eta, riemann_wall="normal")).params(
        dx=0.01, c0=C0)


def _pair_arrays(kind_j, vi, vj, n=(0.0, 1.0)):
    rho = np.array([1001.0, 1000.5])
    pr = np.array([1500.0, 700.0]) / rho ** 2
    m = np.array([0.1, 0.1])
    kind = np.array([FLUID, kind_j], np.int8)
    wnx = np.array([0.0, n[0]])
    wny = np.array([0.0, n[1]])
    du, dv = vi[0] - vj[0], vi[1] - vj[1]
    return rho, pr, m, kind, wnx, wny, du, dv


@pytest.mark.parametrize("vi, expect_dissipation", [
    ((0.3, -0.8), True),    # toward the wall (its normal is +y): dissipation along +y
    ((0.3, 0.8), False),    # away from it: none
    ((2.5, 0.0), False),    # along it, however fast: none (the pair form drags it)
    ((0.0, -40.0), True),   # fast approach: beta capped at 1
])
def test_wall_dissipation_matches_its_formula(vi, expect_dissipation):
    prm = _params()
    vw = (0.0, -0.2)  # the wall moves down at 0.2 m/s
    rho, pr, m, kind, wnx, wny, du, dv = _pair_arrays(WALL, vi, vw)
    kern = get_kernel("cubic")
    r = 0.009
    fw = kern.fw(r, prm.h)
    vj = m[1] / rho[1]
    ax, ay = riemann_wall_dissipation(0, 1, kind, wnx, wny, rho, du, dv, fw, r, vj, prm)
    # written out: U_L - U_R = -2 (v_i - v_w) . n, beta = min(eta max(jump, 0) / c0, 1),
    # D = beta rho0 c0 jump / 2, a_i = 2 V_w D |grad W| n / rho_i
    jump = -2.0 * ((vi[0] - vw[0]) * 0.0 + (vi[1] - vw[1]) * 1.0)
    beta = min(3.0 * max(jump, 0.0) / C0, 1.0)
    d = 0.5 * beta * RHO0 * C0 * jump
    grad = abs(kern.fw(r, prm.h)) * r
    assert ax == 0.0
    assert ay == pytest.approx(2.0 * vj * d * grad / rho[0], rel=1e-12)
    assert (ay > 0) == expect_dissipation
    if vi[1] == -40.0:
        assert beta == 1.0


def test_wall_dissipation_leaves_fluid_pairs_to_the_pair_form():
    prm = _params()
    rho, pr, m, kind, wnx, wny, du, dv = _pair_arrays(FLUID, (0.0, -1.0), (0.0, 1.0))
    fw = get_kernel("cubic").fw(0.008, prm.h)
    assert riemann_wall_dissipation(0, 1, kind, wnx, wny, rho, du, dv, fw, 0.008, 0.1, prm) == (0.0, 0.0)
    # and riemann_pressure_fluid: the pair form between fluid, the mean pressure with a wall
    dx, dy, ir = -0.006, 0.004, 1.0 / math.hypot(0.006, 0.004)
    args = (du, dv, dx, dy, ir, m[1] / rho[1], prm)
    fluid = riemann_pressure_fluid(0, 1, pr, rho, m, kind, *args)
    assert fluid == riemann_pressure(0, 1, pr, rho, m, kind, *args)
    kind[1] = BODY
    mean = 2.0 * (m[1] / rho[1]) * 0.5 * (pr[0] * rho[0] ** 2 + pr[1] * rho[1] ** 2) / rho[0]
    assert riemann_pressure_fluid(0, 1, pr, rho, m, kind, *args) == pytest.approx(mean, rel=1e-14)
    assert riemann_pressure(0, 1, pr, rho, m, kind, *args) > mean  # approaching: dissipation


def test_wall_normals_of_the_built_geometry():
    dx = 0.01
    walls = tank_walls(1.0, 0.5, dx, 3)
    assert np.allclose(np.hypot(walls.nx, walls.ny), 1.0)
    floor = (walls.x > 0) & (walls.x < 1.0)
    assert np.allclose(walls.nx[floor], 0.0) and np.allclose(walls.ny[floor], 1.0)
    left = (walls.x < 0) & (walls.y > 0)
    assert np.allclose(walls.nx[left], 1.0) and np.allclose(walls.ny[left], 0.0)
    corner = (walls.x < 0) & (walls.y < 0) & np.isclose(-walls.x, -walls.y)
    assert corner.sum() == 3 and np.allclose(walls.nx[corner], walls.ny[corner])
    # a 30 deg wedge: each face's particles get its outward normal (sin b, -cos b) mirrored on the
    # left; the centre line's straight down
    w = wedge_body(30.0, 0.2, dx, 3, centreline=True)
    b = math.radians(30.0)
    right = (w.x > 1e-9) & (w.y < 0.02)  # (the lid rows lie above 0.03)
    assert np.allclose(w.nx[right], math.sin(b)) and np.allclose(w.ny[right], -math.cos(b))
    centre = (np.abs(w.x) < 1e-12) & (w.y < 0.02)
    assert centre.any() and np.allclose(w.nx[centre], 0.0) and np.allclose(w.ny[centre], -1.0)
    assert np.allclose(np.hypot(w.nx, w.ny), 1.0)
    # a cylinder: radial, outward
    c = cylinder(0.1, dx=dx).boundary_particles(dx, 3)
    cx, cy = np.mean(c.x), np.mean(c.y)
    radial = np.column_stack([c.x - cx, c.y - cy])
    radial /= np.linalg.norm(radial, axis=1)[:, None]
    assert np.min(radial[:, 0] * c.nx + radial[:, 1] * c.ny) > 0.99
    # in chunks the same as at once (50 segments of a ring)
    a, b = np.linspace(0, 6, 50), np.linspace(0.12, 6.12, 50)
    ring = (cx + 0.1 * np.cos(a), cy + 0.1 * np.sin(a), cx + 0.1 * np.cos(b), cy + 0.1 * np.sin(b))
    whole = nearest_surface_normals(c.x, c.y, *ring)
    chunked = nearest_surface_normals(c.x, c.y, *ring, block=500)
    assert np.array_equal(whole[0], chunked[0]) and np.array_equal(whole[1], chunked[1])
    # a point on a segment has no direction
    nx, ny = nearest_surface_normals([0.5], [0.0], [0.0], [0.0], [1.0], [0.0])
    assert nx[0] == 0.0 and ny[0] == 0.0


def _sliding_layer(riemann_wall, u_slide):
    """Fluid 6 rows deep over a floor of WALL particles, at rest but for a uniform velocity
    u_slide along the floor; no gravity, viscosity, SPS or XSPH: the only shear the wall can
    put on the fluid is the pressure term's."""
    dx = 0.01
    fl = block(0.0, 0.3, 0.0, 0.06, dx)
    floor = block(-0.05, 0.35, -0.03, 0.0, dx)
    rho = np.full(fl.n, RHO0)
    fluid = make_particles(fl.x, fl.y, rho=rho, m=RHO0 * fl.area, kind=np.full(fl.n, FLUID))
    fluid.u[:] = u_slide
    wall = make_particles(floor.x, floor.y, rho=np.full(floor.n, RHO0), m=RHO0 * floor.area,
                          kind=np.full(floor.n, WALL), nx_ref=np.zeros(floor.n), ny_ref=np.ones(floor.n))
    scheme = SchemeConfig(c0=C0, gravity=0.0, viscosity="none", sps=False, xsph_eps=0.0,
                          riemann_wall=riemann_wall)
    sim = Simulation(concatenate([fluid, wall]), scheme, dx=dx, c0=C0,
                     domain=(-0.05, 0.35, -0.03, 0.1))
    sim.evaluate()
    p = sim.particles
    mid = (p.kind == FLUID) & (p.x > 0.05) & (p.x < 0.25) & (p.y < 0.02)  # away from the ends
    return sim.work.ax[mid], sim.work.ay[mid]


def test_pair_form_drags_flow_along_a_wall_and_the_wall_form_does_not():
    """Uniform flow along a flat floor at 2 m/s: the pair form's limiter dissipates only the
    wall pairs ahead of each fluid particle (they approach), a drag against the flow; the wall
    form sees no approach to the wall and gives none (to round-off), and at rest both agree."""
    ax_pair, _ = _sliding_layer("pair", 2.0)
    ax_wall, _ = _sliding_layer("normal", 2.0)
    assert np.all(ax_pair < -1.0)  # m/s^2: a drag on every fluid particle next to the floor
    assert np.max(np.abs(ax_wall)) < 1e-6 * np.max(np.abs(ax_pair))
    ax0, ay0 = _sliding_layer("pair", 0.0)
    ax1, ay1 = _sliding_layer("normal", 0.0)
    np.testing.assert_allclose(ay1, ay0, rtol=1e-12, atol=1e-12)


def test_riemann_wall_option_is_validated_and_named():
    with pytest.raises(ConfigError, match="scheme.riemann_wall"):
        SchemeConfig(riemann_wall="mirror").validate()
    terms = " ".join(build_scheme(SchemeConfig(riemann_wall="normal")).terms)
    assert "wall-normal at walls" in terms


def test_body_normals_turn_with_the_body():
    """A BODY particle's normal is kept in the body's frame (nx_ref, ny_ref) and turned by the
    body's angle for the rates pass; a WALL particle's stays as it is."""
    from slamsph.bodies import rotate_body_normals

    kind = np.array([BODY, WALL, FLUID], np.int8)
    body = np.array([0, -1, -1], np.int32)
    nx_ref = np.array([0.0, 1.0, 0.0])
    ny_ref = np.array([-1.0, 0.0, 0.0])
    th = math.radians(20.0)
    pose = np.array([[0.0, 0.0, math.cos(th), math.sin(th), 0.0, 0.0, 0.0]])
    wnx, wny = np.empty(3), np.empty(3)
    rotate_body_normals(kind, body, nx_ref, ny_ref, pose, wnx, wny)
    assert (wnx[0], wny[0]) == pytest.approx((math.sin(th), -math.cos(th)), rel=1e-15)
    assert (wnx[1], wny[1]) == (1.0, 0.0)


def test_a_heeled_wedge_reads_its_face_normals_turned():
    """A wedge heeled by 10 deg: the rates pass reads each face particle's normal turned by the
    heel, the normal of the face where it is."""
    from slamsph.bench import case_simulation
    from slamsph.cases import WedgeEntry

    case = WedgeEntry(dx=0.01, t_end=0.01, heel=10.0,
                      scheme=SchemeConfig(riemann_wall="normal")).validate()
    sim = case_simulation(case, steps=1)
    p = sim.particles
    wnx, wny = sim._wall_normals()
    th = math.radians(case.heel)
    b = math.radians(case.deadrise)
    face = (math.sin(b), -math.cos(b))
    body = (p.kind == BODY) & np.isclose(p.nx_ref, face[0]) & np.isclose(p.ny_ref, face[1])  # right face
    turned = (math.cos(th) * face[0] - math.sin(th) * face[1], math.sin(th) * face[0] + math.cos(th) * face[1])
    assert body.sum() > 5
    assert np.allclose(wnx[body], turned[0]) and np.allclose(wny[body], turned[1])
