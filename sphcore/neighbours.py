"""Cell-linked list (paper section 4.3): particles counting-sorted by cell, neighbours searched in
the block of cells that covers the kernel support 2h.

The block reaches 2h plus a margin so that the cells of one sort stay valid for a whole symplectic
step: the predictor moves a particle by dt/2 |u^n|, and the time step keeps that below margin/2
(`integrate.dt_limits`), so a pair within 2h at t^{n+1/2} was within 2h + margin at the sort.
Non-periodic axes clamp the cell index, so a particle outside the grid still finds every neighbour
(only the search gets slower). Periodic axes wrap positions into [lo, lo + L) at each sort.
"""

import math

import numpy as np
from numba import njit, prange

from .state import AX, AZ, CELL, DRHO, N_I_ROWS, PERSISTENT_F_ROWS, RHO0, U0, W0, X, Z

# the rates travel too: the force probe reads the bodies' AX, AZ after the final sort of a chunk,
# and the leapfrog reuses AX, AZ, DRHO in the next step; its sort between drift and final kick
# also carries the half-step velocity and density
SORTED_F_ROWS = np.array(PERSISTENT_F_ROWS + (AX, AZ, DRHO), dtype=np.int64)
LEAPFROG_SORTED_F_ROWS = np.array(PERSISTENT_F_ROWS + (AX, AZ, DRHO, U0, W0, RHO0), dtype=np.int64)

# neighbours are searched in the cells within REACH of a particle's cell; cells have side
# (2h + margin) / REACH, so the block covers the kernel support with less empty area than 3x3
REACH = 2
N_SEGMENTS = 2 * (2 * REACH + 1)

# grid parameter vector g (float64): origin, cell sides, periods
G_X0, G_Z0, G_CX, G_CZ, G_LX, G_LZ = 0, 1, 2, 3, 4, 5
# grid integer vector gi: cells per axis, periodic flags
GI_NCX, GI_NCZ, GI_PX, GI_PZ = 0, 1, 2, 3


def _axis(lo, hi, side, periodic, axis):
    """Cells along one axis: a periodic axis is tiled exactly by >= 2 REACH + 1 cells of side
    >= `side`."""
    length = hi - lo
    if periodic:
        n = int(math.floor(length / side))
        if n < 2 * REACH + 1:
            raise ValueError(f"the periodic {axis} extent {length:g} m must be at least "
                             f"{(2 * REACH + 1) / REACH:g} (2h + margin); enlarge it or refine dx")
        return n, length / n
    return max(int(math.ceil(length / side)), 1), side


def make_grid(xmin, xmax, zmin, zmax, h, margin, periodic_x, periodic_z):
    """Grid over [xmin, xmax] x [zmin, zmax] with cells of side >= (2h + margin) / REACH.

    On a periodic axis the bounds are the period. Returns (g, gi) parameter vectors.
    """
    side = (2.0 * h + margin) / REACH
    ncx, cx = _axis(xmin, xmax, side, periodic_x, "x")
    ncz, cz = _axis(zmin, zmax, side, periodic_z, "z")
    g = np.array([xmin, zmin, cx, cz, xmax - xmin, zmax - zmin], dtype=np.float64)
    gi = np.array([ncx, ncz, int(periodic_x), int(periodic_z)], dtype=np.int64)
    return g, gi


@njit(cache=True)
def cell_xz(x, z, g, gi):
    """Cell coordinates (clamped on non-periodic axes)."""
    cx = int(math.floor((x - g[G_X0]) / g[G_CX]))
    cz = int(math.floor((z - g[G_Z0]) / g[G_CZ]))
    cx = min(max(cx, 0), gi[GI_NCX] - 1)
    cz = min(max(cz, 0), gi[GI_NCZ] - 1)
    return cx, cz


@njit(cache=True, inline="always")
def wrapped(v, lo, length):
    """v brought into [lo, lo + length)."""
    return lo + (v - lo) % length if v < lo or v >= lo + length else v


@njit(cache=True, parallel=True)
def wrap_periodic(F, g, gi):
    """Bring positions on periodic axes back into [lo, lo + L)."""
    n = F.shape[1]
    if gi[GI_PX]:
        for i in prange(n):
            F[X, i] = wrapped(F[X, i], g[G_X0], g[G_LX])
    if gi[GI_PZ]:
        for i in prange(n):
            F[Z, i] = wrapped(F[Z, i], g[G_Z0], g[G_LZ])


@njit(cache=True, inline="always")
def _block(k, nblocks, n):
    """Range of block k of n items split into nblocks near-equal contiguous blocks."""
    return k * n // nblocks, (k + 1) * n // nblocks


@njit(cache=True, parallel=True)
def counting_sort(F, I, g, gi, cell_start, perm, fscratch, iscratch, rows, threads):
    """Wrap periodic positions, sort particles by cell (stable counting sort), fill cell_start.

    cell_start has ncells + 1 entries: the particles of cell c are cell_start[c]:cell_start[c+1].
    The float rows `rows` and every int row are permuted in place; I[CELL] holds each
    particle's cell. Parallel over `threads` contiguous blocks of particles (fewer for small n:
    at least 1024 particles a block): each block counts its cells,
    a scan over (cell, block) gives each block its first slot in every cell, and each block
    scatters its particles in order. A stable sort has one result, so the order does not depend
    on the number of blocks (threads).
    """
    wrap_periodic(F, g, gi)
    n = F.shape[1]
    ncx = gi[GI_NCX]
    ncell = ncx * gi[GI_NCZ]
    cells = I[CELL]
    nb = max(1, min(threads, n // 1024))
    counts = np.zeros((nb, ncell), dtype=np.int32)
    for k in prange(nb):
        i0, i1 = _block(k, nb, n)
        for i in range(i0, i1):
            cx, cz = cell_xz(F[X, i], F[Z, i], g, gi)
            c = cz * ncx + cx
            cells[i] = c
            counts[k, c] += 1
    # slot of block k in cell c: cells before c, then blocks before k in c (two-level scan)
    totals = np.zeros(nb + 1, dtype=np.int64)
    for k in prange(nb):
        c0, c1 = _block(k, nb, ncell)
        s = 0
        for c in range(c0, c1):
            for b in range(nb):
                s += counts[b, c]
        totals[k + 1] = s
    for k in range(nb):
        totals[k + 1] += totals[k]
    for k in prange(nb):
        c0, c1 = _block(k, nb, ncell)
        s = totals[k]
        for c in range(c0, c1):
            cell_start[c] = s
            for b in range(nb):
                m = counts[b, c]
                counts[b, c] = s
                s += m
    cell_start[ncell] = n
    for k in prange(nb):  # perm[new] = old
        i0, i1 = _block(k, nb, n)
        for i in range(i0, i1):
            c = cells[i]
            perm[counts[k, c]] = i
            counts[k, c] += 1
    _permute_rows(F, I, rows, perm, fscratch, iscratch)


@njit(cache=True, parallel=True)
def _permute_rows(F, I, rows, perm, fscratch, iscratch):
    n = F.shape[1]
    for r in rows:
        row = F[r]
        for k in prange(n):
            fscratch[k] = row[perm[k]]
        for k in prange(n):
            row[k] = fscratch[k]
    for r in range(N_I_ROWS):
        irow = I[r]
        for k in prange(n):
            iscratch[k] = irow[perm[k]]
        for k in prange(n):
            irow[k] = iscratch[k]


@njit(cache=True)
def block_capacity(cell_start):
    """At most this many particles lie in one block of (2 REACH + 1)^2 cells: the block's cells
    times the fullest cell's count."""
    fullest = 0
    for c in range(cell_start.size - 1):
        fullest = max(fullest, cell_start[c + 1] - cell_start[c])
    return (2 * REACH + 1) ** 2 * max(fullest, 1)


@njit(cache=True, inline="always")
def cell_coords(c, gi):
    """(cx, cz) of cell number c = cz * ncx + cx."""
    return c % gi[GI_NCX], c // gi[GI_NCX]


@njit(cache=True, inline="always")
def segment(seg, cx, cz, cell_start, g, gi):
    """Segment `seg` (0 .. N_SEGMENTS - 1) of the block of cells within REACH of cell (cx, cz).

    This and `separation` are the one neighbour iteration of every gather kernel:

        for seg in range(N_SEGMENTS):
            j0, j1, sx, sz = segment(seg, cx, cz, cell_start, g, gi)
            for j in range(j0, j1):
                dx, dz, r2 = separation(xi, zi, x[j], z[j], sx, sz)

    Each row cz - REACH .. cz + REACH gives a contiguous run of cells (seg even) and, on a
    periodic x axis at the seam, a contiguous run of wrapped cells (seg odd). Returns
    (j0, j1, sx, sz): particles j0..j1-1 (an empty range where the segment is outside the grid),
    whose positions are to be shifted by (sx, sz) (periodic images).
    """
    ncx, ncz = gi[GI_NCX], gi[GI_NCZ]
    row = cz + seg // 2 - REACH
    sz = 0.0
    if row < 0 or row >= ncz:
        if gi[GI_PZ] == 0:
            return 0, 0, 0.0, 0.0
        sz = -g[G_LZ] if row < 0 else g[G_LZ]
        row = row + ncz if row < 0 else row - ncz
    base = row * ncx
    lo, hi = cx - REACH, cx + REACH
    if seg % 2 == 0:
        lo, hi = max(lo, 0), min(hi, ncx - 1)
        return cell_start[base + lo], cell_start[base + hi + 1], 0.0, sz
    if gi[GI_PX] == 0:
        return 0, 0, 0.0, 0.0
    if lo < 0:
        return cell_start[base + ncx + lo], cell_start[base + ncx], -g[G_LX], sz
    if hi >= ncx:
        return cell_start[base], cell_start[base + hi - ncx + 1], g[G_LX], sz
    return 0, 0, 0.0, 0.0


@njit(cache=True, inline="always")
def separation(xi, zi, xj, zj, sx, sz):
    """r_ij of particle (or point) i and the periodic image (xj + sx, zj + sz): (dx, dz, r^2)."""
    dx = xi - xj - sx
    dz = zi - zj - sz
    return dx, dz, dx * dx + dz * dz
