"""Cell-linked list against brute force on random clouds."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from slamsph.neighbors import CellGrid, CellList, count_neighbors, neighbor_pairs


def brute(x, y, radius):
    out = set()
    for i in range(x.size):
        d2 = (x - x[i]) ** 2 + (y - y[i]) ** 2
        for j in np.nonzero(d2 < radius * radius)[0]:
            if j != i:
                out.add((i, int(j)))
    return out


@settings(max_examples=40, deadline=None)
@given(
    n=st.integers(1, 120),
    seed=st.integers(0, 2**31 - 1),
    radius=st.floats(0.02, 0.4),
    spread=st.floats(0.05, 2.0),
)
def test_cell_list_finds_exactly_the_brute_force_pairs(n, seed, radius, spread):
    rng = np.random.default_rng(seed)
    x = rng.uniform(-spread, spread, n)
    y = rng.uniform(0, spread, n)
    grid = CellGrid.covering(x.min(), x.max(), y.min(), y.max(), radius)
    assert neighbor_pairs(x, y, radius, grid) == brute(x, y, radius)


def test_particles_outside_the_grid_are_clamped_and_still_found():
    x = np.array([0.0, 0.05, 5.0, 5.05])
    y = np.array([0.0, 0.0, 0.0, 0.0])
    grid = CellGrid.covering(0.0, 1.0, 0.0, 1.0, 0.1)  # the last two lie outside
    assert neighbor_pairs(x, y, 0.1, grid) == brute(x, y, 0.1)


def random_cells(seed, n, extent, cell):
    """n particles uniform in [0, extent]^2 and their cell list (cells of side ``cell``)."""
    rng = np.random.default_rng(seed)
    x = rng.uniform(0, extent, n)
    y = rng.uniform(0, extent, n)
    cl = CellList.allocate(CellGrid.covering(0, extent, 0, extent, cell), n)
    cl.build(x, y)
    return x, y, cl


def test_counting_sort_is_a_permutation_grouped_by_cell():
    x, y, cl = random_cells(3, 500, 1.0, 0.07)
    grid = cl.grid
    assert sorted(cl.order.tolist()) == list(range(500))
    cells = cl.cell_of[cl.order]
    assert np.all(np.diff(cells) >= 0)
    for c in np.unique(cells):
        members = cl.order[cl.cell_start[c]:cl.cell_start[c + 1]]
        assert np.all(cl.cell_of[members] == c)
    counts = np.zeros(x.size, np.int64)
    count_neighbors(x, y, 0.07, cl.cell_of, cl.cell_start, cl.order, grid.ncx, counts)
    bf = brute(x, y, 0.07)
    expect = np.bincount([i for i, _ in bf], minlength=x.size)
    assert np.array_equal(counts, expect)


@settings(max_examples=30, deadline=None)
@given(
    n=st.integers(1, 150),
    seed=st.integers(0, 2**31 - 1),
    radius=st.floats(0.02, 0.4),
    spread=st.floats(0.05, 2.0),
)
def test_the_compacted_neighbour_list_is_the_brute_force_set(n, seed, radius, spread):
    """``neighbours_within`` (the solver's branch-free candidate scan) writes exactly the
    brute-force neighbours of each particle, the particle itself excluded, into a buffer of
    ``chunk_capacity`` entries, which never overflows."""
    from numba import njit

    from slamsph.neighbors import chunk_capacity, neighbours_within

    @njit
    def lists(x, y, cell_of, cell_start, order, ncx, radius2, out, counts):
        n = x.shape[0]
        cap = chunk_capacity(0, n, cell_of, cell_start, ncx)
        for i in range(n):
            buf = np.full(cap, -1, np.int64)
            cnt = neighbours_within(x[i], y[i], cell_of[i], x, y, cell_start, order, ncx,
                                    radius2, 1e-30, buf)
            counts[i] = cnt
            out[i, :cnt] = buf[:cnt]
        return cap

    rng = np.random.default_rng(seed)
    x = rng.uniform(-spread, spread, n)
    y = rng.uniform(0, spread, n)
    grid = CellGrid.covering(x.min(), x.max(), y.min(), y.max(), radius)
    cl = CellList.allocate(grid, n)
    cl.build(x, y)
    out = np.full((n, n), -1, np.int64)
    counts = np.zeros(n, np.int64)
    cap = lists(x, y, cl.cell_of, cl.cell_start, cl.order, grid.ncx, radius * radius, out, counts)
    assert cap <= n
    got = {(i, int(j)) for i in range(n) for j in out[i, :counts[i]]}
    assert sum(counts) == len(got)  # no neighbour twice
    expect = {(i, j) for i, j in brute(x, y, radius)
              if (x[i] - x[j]) ** 2 + (y[i] - y[j]) ** 2 >= 1e-30}
    assert got == expect


@settings(max_examples=30, deadline=None)
@given(
    n=st.integers(1, 150),
    seed=st.integers(0, 2**31 - 1),
    radius=st.floats(0.02, 0.4),
    skin=st.floats(0.0, 0.2),
    spread=st.floats(0.05, 2.0),
    presorted=st.booleans(),
)
def test_the_verlet_list_holds_the_brute_force_pairs(n, seed, radius, skin, spread, presorted):
    """``VerletList.build`` stores exactly the pairs within support + skin, each once, whether the
    particles are in cell order (the direct scan) or not (through ``order``)."""
    from slamsph.neighbors import VerletList

    rng = np.random.default_rng(seed)
    x = rng.uniform(-spread, spread, n)
    y = rng.uniform(0, spread, n)
    grid = CellGrid.covering(x.min(), x.max(), y.min(), y.max(), radius + skin)
    cl = CellList.allocate(grid, n)
    cl.build(x, y)
    if presorted:  # put the particles in cell order: the build then scans them directly
        x, y = x[cl.order].copy(), y[cl.order].copy()
        cl.build(x, y)
        assert np.array_equal(cl.order, np.arange(n))
    nl = VerletList.allocate(n, support=radius, skin=skin, tiny=1e-15)
    nl.build(x, y, cl)
    got = [(i, int(j)) for i in range(n) for j in nl.index[nl.start[i]:nl.start[i + 1]]]
    assert len(got) == len(set(got))
    assert set(got) == brute(x, y, radius + skin)
    assert nl.valid_for(x, y)


def test_the_verlet_list_goes_stale_at_half_the_skin():
    """Valid while every particle has moved by at most skin / 2 (then no unlisted pair can be
    within the support: each of the two moved at most skin / 2); invalid beyond, after a
    reordering (``invalidate``) and for another particle count."""
    from slamsph.neighbors import VerletList

    rng = np.random.default_rng(3)
    x = rng.uniform(0, 1, 400)
    y = rng.uniform(0, 1, 400)
    support, skin = 0.08, 0.02
    grid = CellGrid.covering(0, 1, 0, 1, support + skin)
    cl = CellList.allocate(grid, x.size)
    cl.build(x, y)
    nl = VerletList.allocate(x.size, support=support, skin=skin, tiny=1e-15)
    assert not nl.valid_for(x, y)  # never built
    nl.build(x, y, cl)
    # move everything by just under skin / 2 in random directions: still valid, and complete
    ang = rng.uniform(0, 2 * np.pi, x.size)
    step = 0.499 * skin
    x2, y2 = x + step * np.cos(ang), y + step * np.sin(ang)
    assert nl.valid_for(x2, y2)
    listed = {(i, int(j)) for i in range(x.size) for j in nl.index[nl.start[i]:nl.start[i + 1]]}
    assert brute(x2, y2, support) <= listed
    x3 = x2.copy()
    x3[17] = x[17] + 0.501 * skin
    y3 = y2.copy()
    y3[17] = y[17]
    assert not nl.valid_for(x3, y3)
    nl.invalidate()
    assert not nl.valid_for(x, y)
    nl.build(x, y, cl)
    assert nl.valid_for(x, y) and not nl.valid_for(x[:-1], y[:-1])


def test_the_verlet_list_counts_again_in_int64_when_its_row_offsets_overflow():
    """The row offsets are int32 (4 B/particle); past their range the build counts again in
    int64. Shown with int8 offsets, whose range 400 close particles exceed."""
    from slamsph.neighbors import VerletList

    x, y, cl = random_cells(5, 400, 0.3, 0.1)
    nl = VerletList.allocate(x.size, support=0.08, skin=0.02, tiny=1e-15)
    assert nl.start.dtype == np.int32
    nl.start = nl.start.astype(np.int8)
    nl.build(x, y, cl)
    assert nl.start.dtype == np.int64 and nl.start[-1] > 127
    got = [(i, int(j)) for i in range(x.size) for j in nl.index[nl.start[i]:nl.start[i + 1]]]
    assert len(got) == len(set(got)) and set(got) == brute(x, y, 0.1)


def test_particles_are_reordered_through_one_spare_array():
    """``Particles.take`` with a scratch dict gives a[order] for every array, whatever its dtype,
    and keeps one spare float64 array (8 B/particle) for all of them."""
    from slamsph.state import ARRAY_NAMES, make_particles

    rng = np.random.default_rng(2)
    n = 57
    p = make_particles(rng.uniform(0, 1, n), rng.uniform(0, 1, n), rho=np.full(n, 1000.0),
                       m=rng.uniform(1, 2, n), kind=rng.integers(0, 3, n))
    p.pid[:] = rng.permutation(n)
    before = {k: getattr(p, k).copy() for k in ARRAY_NAMES}
    scratch = {}
    for _ in range(3):  # the float64 arrays swap with the spare, the others copy back
        order = rng.permutation(n)
        p.take(order, scratch)
        for k in ARRAY_NAMES:
            before[k] = before[k][order]
            assert getattr(p, k).dtype == before[k].dtype
            assert np.array_equal(getattr(p, k), before[k]), k
        assert list(scratch) == ["spare"] and scratch["spare"].shape == (n,)
        assert scratch["spare"].dtype == np.float64
