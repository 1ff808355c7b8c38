"""Cell grid and neighbour iteration (sphcore.neighbours): grid sizes, cell clamping, periodic wrap,
the stable counting sort, and the block of segments against a brute-force pair search."""

import math

import numpy as np
import pytest
from numba import njit

from sphcore import state as S
from sphcore.neighbours import (GI_NCX, GI_NCZ, N_SEGMENTS, REACH, SORTED_F_ROWS, block_capacity,
                                cell_coords, cell_xz, counting_sort, make_grid, segment,
                                separation, wrap_periodic)


def sorted_state(x, z, g, gi, blocks=2):
    """Packed arrays of particles at (x, z) (PID = input order, U = PID as a float marker),
    counting-sorted on the grid (g, gi); returns (F, I, cell_start)."""
    n = len(x)
    F, I = S.allocate(n)
    F[S.X], F[S.Z] = x, z
    F[S.U] = np.arange(n, dtype=float)
    I[S.PID] = np.arange(n)
    ncell = int(gi[GI_NCX] * gi[GI_NCZ])
    cell_start = np.zeros(ncell + 1, dtype=np.int32)
    counting_sort(F, I, g, gi, cell_start, np.zeros(n, dtype=np.int32), np.zeros(n),
                  np.zeros(n, dtype=np.int32), SORTED_F_ROWS, blocks)
    return F, I, cell_start


@njit  # no cache: a cached helper would not see edits to the inlined segment
def block_pairs(F, I, cell_start, g, gi, radius):
    """count[pid_i, pid_j] of the pairs within `radius` met by the segment iteration (each pair
    once from each side), and the separation dx, dz of each."""
    n = F.shape[1]
    count = np.zeros((n, n), dtype=np.int64)
    sep_x = np.zeros((n, n))
    sep_z = np.zeros((n, n))
    x, z, pid = F[S.X], F[S.Z], I[S.PID]
    r2max = radius * radius
    for i in range(n):
        cx, cz = cell_coords(I[S.CELL, i], gi)
        for seg in range(N_SEGMENTS):
            j0, j1, sx, sz = segment(seg, cx, cz, cell_start, g, gi)
            for j in range(j0, j1):
                if j == i:
                    continue
                dx, dz, r2 = separation(x[i], z[i], x[j], z[j], sx, sz)
                if r2 < r2max:
                    count[pid[i], pid[j]] += 1
                    sep_x[pid[i], pid[j]] = dx
                    sep_z[pid[i], pid[j]] = dz
    return count, sep_x, sep_z


def brute_pairs(x, z, radius, period_x=0.0, period_z=0.0):
    """All pairs within `radius` by the O(N^2) search, with the nearest periodic image."""
    dx = x[:, None] - x[None, :]
    dz = z[:, None] - z[None, :]
    if period_x:
        dx -= period_x * np.round(dx / period_x)
    if period_z:
        dz -= period_z * np.round(dz / period_z)
    within = dx * dx + dz * dz < radius * radius
    np.fill_diagonal(within, False)
    return within, dx, dz


# ---------------------------------------------------------------------------- grid
def test_make_grid_non_periodic_covers_the_box():
    h, margin = 0.1, 0.02
    side = (2 * h + margin) / REACH  # 0.11
    g, gi = make_grid(0.0, 1.0, -0.2, 0.3, h, margin, False, False)
    assert list(gi) == [math.ceil(1.0 / side), math.ceil(0.5 / side), 0, 0] == [10, 5, 0, 0]
    assert g == pytest.approx([0.0, -0.2, side, side, 1.0, 0.5])
    assert gi[GI_NCX] * g[2] >= 1.0 and gi[GI_NCZ] * g[3] >= 0.5  # the cells cover the box


def test_make_grid_periodic_tiles_the_period_exactly():
    h, margin = 0.1, 0.02
    g, gi = make_grid(0.0, 1.0, 0.0, 0.5, h, margin, True, False)
    assert gi[GI_NCX] == 9 and g[2] == pytest.approx(1.0 / 9)  # floor(1 / 0.11) cells, stretched
    assert g[2] >= (2 * h + margin) / REACH
    g, gi = make_grid(0.0, 1.0, 0.0, 0.6, h, margin, False, True)
    assert gi[GI_NCZ] == 5 and g[3] == pytest.approx(0.12) and list(gi[2:]) == [0, 1]


@pytest.mark.parametrize("px, pz", [(True, False), (False, True)])
def test_make_grid_refuses_a_period_shorter_than_the_block(px, pz):
    with pytest.raises(ValueError, match="periodic"):
        make_grid(0.0, 0.5, 0.0, 0.5, 0.1, 0.02, px, pz)  # 4 cells of 0.11 < 2 REACH + 1


def test_cell_xz_inside_and_clamped():
    g, gi = make_grid(0.0, 1.0, 0.0, 0.5, 0.1, 0.02, False, False)  # 10 x 5 cells of 0.11
    assert cell_xz(0.0, 0.0, g, gi) == (0, 0)
    assert cell_xz(0.23, 0.12, g, gi) == (2, 1)
    assert cell_xz(-3.0, 0.3, g, gi) == (0, 2)        # left of the grid: first column
    assert cell_xz(5.0, -1.0, g, gi) == (9, 0)        # right and below: last column, first row
    assert cell_xz(0.5, 9.0, g, gi) == (4, 4)         # above: top row


def test_cell_coords_inverts_the_cell_number():
    g, gi = make_grid(0.0, 1.0, 0.0, 0.5, 0.1, 0.02, False, False)
    for cx in range(gi[GI_NCX]):
        for cz in range(gi[GI_NCZ]):
            assert cell_coords(cz * gi[GI_NCX] + cx, gi) == (cx, cz)


def test_wrap_periodic_only_on_periodic_axes():
    g, gi = make_grid(-0.5, 0.5, 0.0, 1.0, 0.05, 0.0, True, False)
    F, _ = S.allocate(5)
    F[S.X] = [0.75, -0.75, 0.5, -0.5, 0.1]
    F[S.Z] = [-0.3, 1.7, 0.2, 0.3, 0.4]
    wrap_periodic(F, g, gi)
    assert F[S.X] == pytest.approx([-0.25, 0.25, -0.5, -0.5, 0.1])  # into [lo, lo + L)
    assert list(F[S.Z]) == [-0.3, 1.7, 0.2, 0.3, 0.4]                # z not periodic: untouched
    g, gi = make_grid(0.0, 1.0, 0.0, 1.0, 0.05, 0.0, False, True)
    wrap_periodic(F, g, gi)
    assert F[S.Z] == pytest.approx([0.7, 0.7, 0.2, 0.3, 0.4])
    assert F[S.X] == pytest.approx([-0.25, 0.25, -0.5, -0.5, 0.1])


# ---------------------------------------------------------------------------- counting sort
@pytest.mark.parametrize("n, blocks", [(500, 2), (6000, 1), (6000, 2), (6000, 5)])
def test_counting_sort_is_a_stable_sort_by_cell(n, blocks):
    """With one block or several (n >= 1024 a block): the one result of a stable sort."""
    rng = np.random.default_rng(3)
    g, gi = make_grid(0.0, 1.0, 0.0, 0.5, 0.05, 0.01, False, False)
    x, z = rng.uniform(-0.1, 1.1, n), rng.uniform(-0.1, 0.6, n)  # some outside: clamped
    F, I, cell_start = sorted_state(x, z, g, gi, blocks)
    ncx = gi[GI_NCX]
    expected_cell = np.array([cz * ncx + cx for cx, cz in (cell_xz(a, b, g, gi) for a, b in zip(x, z))])
    order = np.argsort(expected_cell, kind="stable")
    assert list(I[S.PID]) == list(order)                     # stable: ties keep the input order
    assert list(I[S.CELL]) == list(expected_cell[order])
    assert list(F[S.X]) == list(x[order]) and list(F[S.Z]) == list(z[order])
    assert list(F[S.U]) == list(order.astype(float))          # the other rows travel along
    counts = np.bincount(expected_cell, minlength=ncx * gi[GI_NCZ])
    assert cell_start[0] == 0 and cell_start[-1] == n
    assert list(np.diff(cell_start)) == list(counts)
    for c in range(len(counts)):
        assert np.all(I[S.CELL, cell_start[c]:cell_start[c + 1]] == c)


def test_counting_sort_wraps_periodic_positions_first():
    g, gi = make_grid(0.0, 1.0, 0.0, 1.0, 0.05, 0.0, True, True)
    F, I, _ = sorted_state(np.array([1.2, -0.1]), np.array([-0.3, 1.05]), g, gi)
    by_pid = np.argsort(I[S.PID])
    assert F[S.X, by_pid] == pytest.approx([0.2, 0.9])
    assert F[S.Z, by_pid] == pytest.approx([0.7, 0.05])


# ---------------------------------------------------------------------------- the block
GRIDS = {  # (xmin, xmax, zmin, zmax, h, margin, periodic_x, periodic_z)
    "walls": (0.0, 1.0, 0.0, 0.8, 0.05, 0.01, False, False),
    "periodic x": (0.0, 1.0, 0.0, 0.8, 0.05, 0.01, True, False),
    "periodic z": (0.0, 1.0, 0.0, 0.8, 0.05, 0.01, False, True),
    "periodic x and z": (0.0, 1.0, -0.4, 0.4, 0.05, 0.01, True, True),
    "smallest period": (0.0, 0.55, 0.0, 0.55, 0.1, 0.0, True, True),  # 5 x 5 cells: the block is all
}


def random_particles(spec, n, rng):
    xmin, xmax, zmin, zmax, _, _, px, pz = spec
    wx, wz = xmax - xmin, zmax - zmin
    # non-periodic axes: a few particles beyond the grid (clamped into the edge cells)
    x = rng.uniform(xmin, xmax, n) if px else rng.uniform(xmin - 0.05 * wx, xmax + 0.05 * wx, n)
    z = rng.uniform(zmin, zmax, n) if pz else rng.uniform(zmin - 0.05 * wz, zmax + 0.05 * wz, n)
    return x, z


@pytest.mark.parametrize("name", list(GRIDS))
@pytest.mark.parametrize("seed", [0, 1])
def test_segments_find_exactly_the_brute_force_pairs(name, seed):
    spec = GRIDS[name]
    xmin, xmax, zmin, zmax, h, margin, px, pz = spec
    rng = np.random.default_rng(seed)
    x, z = random_particles(spec, 400, rng)
    g, gi = make_grid(xmin, xmax, zmin, zmax, h, margin, px, pz)
    F, I, cell_start = sorted_state(x, z, g, gi)
    by_pid = np.argsort(I[S.PID])
    xs, zs = F[S.X, by_pid], F[S.Z, by_pid]  # wrapped positions, in input order
    count, sep_x, sep_z = block_pairs(F, I, cell_start, g, gi, 2 * h)
    within, dx, dz = brute_pairs(xs, zs, 2 * h, (xmax - xmin) * px, (zmax - zmin) * pz)
    assert within.sum() > 1000  # a real test: many pairs, across the seams too
    assert count.max() == 1, "a pair was met twice"
    missing, extra = np.argwhere(within & (count == 0)), np.argwhere(~within & (count > 0))
    assert len(missing) == 0 and len(extra) == 0, (missing[:5], extra[:5])
    assert sep_x[within] == pytest.approx(dx[within], abs=1e-12)  # the right periodic image
    assert sep_z[within] == pytest.approx(dz[within], abs=1e-12)
    if px or pz:  # some pairs are periodic images across a seam
        seam = (np.abs(xs[:, None] - xs[None, :]) > 2 * h) | (np.abs(zs[:, None] - zs[None, :]) > 2 * h)
        assert (within & seam).sum() > 0


@pytest.mark.parametrize("name", ["walls", "periodic x and z"])
def test_segments_still_find_the_pairs_after_moves_within_the_margin(name):
    """The block reaches 2h + margin: after the sort every particle may move by margin/2 (one
    step, see integrate.dt_limit) and the pairs within 2h are still met."""
    spec = GRIDS[name]
    xmin, xmax, zmin, zmax, h, margin, px, pz = spec
    rng = np.random.default_rng(7)
    x, z = random_particles(spec, 400, rng)
    g, gi = make_grid(xmin, xmax, zmin, zmax, h, margin, px, pz)
    F, I, cell_start = sorted_state(x, z, g, gi)
    angle = rng.uniform(0, 2 * np.pi, F.shape[1])
    F[S.X] += 0.499 * margin * np.cos(angle)
    F[S.Z] += 0.499 * margin * np.sin(angle)
    by_pid = np.argsort(I[S.PID])
    count, _, _ = block_pairs(F, I, cell_start, g, gi, 2 * h)
    within, _, _ = brute_pairs(F[S.X, by_pid], F[S.Z, by_pid], 2 * h,
                               (xmax - xmin) * px, (zmax - zmin) * pz)
    assert np.array_equal(count > 0, within) and count.max() == 1


def test_block_capacity_bounds_every_block():
    """The packed rows of `forces.interact` hold any block: (2 REACH + 1)^2 cells times the
    fullest cell, at least one particle a cell."""
    cell_start = np.array([0, 3, 3, 10, 12], dtype=np.int32)   # cells of 3, 0, 7, 2 particles
    assert block_capacity(cell_start) == (2 * REACH + 1) ** 2 * 7
    assert block_capacity(np.zeros(5, dtype=np.int32)) == (2 * REACH + 1) ** 2
