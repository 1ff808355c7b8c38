"""Velocity damping zones that absorb waves (Altomare et al. 2017, Coastal Eng. 127:37, as in
DualSPHysics), relaxing towards a target velocity so that a zone in a stream keeps its current.

After each step, every fluid particle at x in a zone with ramp x0 -> x1, rate beta and target
velocity u_t takes

    u <- u_t + (u - u_t) max(0, 1 - dt beta f^2),   f = clamp((x - x0) / (x1 - x0), 0, 1),

per velocity component: no damping at x0, the full rate from x1 on (the zone reaches to the end
of the domain). The quadratic ramp lets a wave enter without reflecting at a step in damping; a
ramp of a wavelength or more absorbs best (Altomare et al.). Zones overlap by applying each in
turn, in the case's order. The density and position are left alone. Parallel over particles,
each written by one thread: bitwise reproducible.

A zone with a `level` z_s holds the stream's flux instead of its velocity: its horizontal target
is u_t (z_s - z_b) / (z_top - z_b) in each column 2 dx wide, z_b and z_top its lowest and highest
fluid particle -/+ dx/2, so that a crest or trough that the zone holds passes the stream's
u_t (z_s - z_b), not u_t (z_top - z_b) (a target of u_t does: a flume behind it then settles at a
level that depends on where in the wave the zone takes hold, docs/verification.md). The columns'
extent comes from one serial pass over the particles, in their order: the same at any thread count.
"""

import math

import numpy as np
from numba import njit, prange

from .state import FLUID, KIND, U, W, X, Z

# columns of the zone table: ramp start and full-damping x, rate beta, target velocity, the
# level of a zone that holds the flux (NaN: it holds the velocity) and the case's dx
D_X0, D_X1, D_BETA, D_U, D_W, D_LEVEL, D_DX = range(7)
N_D_COLS = 7


def damping_table(case) -> np.ndarray:
    """(zones, N_D_COLS) float64 table of the case's damping zones (0 rows: none)."""
    rows = [(d.x[0], d.x[1], d.beta, d.velocity[0], d.velocity[1],
             math.nan if d.level is None else d.level, case.dx) for d in case.damping_zones]
    return np.array(rows, dtype=np.float64).reshape(len(rows), N_D_COLS)


@njit(cache=True, inline="always")
def damping_factor(x, x0, x1, beta, dt):
    """max(0, 1 - dt beta f^2), f the clamped ramp coordinate of x from x0 to x1."""
    f = min(max((x - x0) / (x1 - x0), 0.0), 1.0)
    return max(0.0, 1.0 - dt * beta * f * f)


@njit(cache=True)
def column_extents(F, I, x0, x1, width, dx):
    """(x_start, z_low, z_high) of the fluid inside a zone (f > 0) in columns `width` wide from
    x_start, dx/2 before its first particle (the edge of that particle's lattice cell): the lowest
    and highest particle of each (+inf / -inf where empty). Serial."""
    kind, x, z = I[KIND], F[X], F[Z]
    lo, hi = math.inf, -math.inf
    for i in range(F.shape[1]):
        if kind[i] == FLUID and (x[i] - x0) * (x1 - x0) > 0.0:
            lo = min(lo, x[i])
            hi = max(hi, x[i])
    lo -= 0.5 * dx
    n = int((hi - lo) / width) + 1 if hi >= lo else 0
    zlo, zhi = np.full(n, math.inf), np.full(n, -math.inf)
    for i in range(F.shape[1]):
        if kind[i] == FLUID and (x[i] - x0) * (x1 - x0) > 0.0:
            c = int((x[i] - lo) / width)
            zlo[c] = min(zlo[c], z[i])
            zhi[c] = max(zhi[c], z[i])
    return lo, zlo, zhi


@njit(cache=True, parallel=True)
def damp_velocities(F, I, table, dt):
    """Relax the fluid's velocity in every zone of `table` (damping_table) over a step dt."""
    if table.shape[0] == 0:
        return
    kind = I[KIND]
    for k in range(table.shape[0]):
        x0, x1, beta, level, dx = (table[k, D_X0], table[k, D_X1], table[k, D_BETA],
                                   table[k, D_LEVEL], table[k, D_DX])
        flux = level == level
        start, zlo, zhi = column_extents(F, I, x0, x1, 2.0 * dx, dx) if flux else \
            (0.0, np.empty(0), np.empty(0))
        for i in prange(F.shape[1]):
            if kind[i] != FLUID:
                continue
            r = damping_factor(F[X, i], x0, x1, beta, dt)
            if r < 1.0:
                ut = table[k, D_U]
                if flux:
                    c = int((F[X, i] - start) / (2.0 * dx))
                    bottom = zlo[c] - 0.5 * dx
                    ut *= (level - bottom) / (zhi[c] + 0.5 * dx - bottom)
                F[U, i] = ut + (F[U, i] - ut) * r
                F[W, i] = table[k, D_W] + (F[W, i] - table[k, D_W]) * r
