"""Velocity damping zones that absorb waves (Altomare et al. 2017, Coastal Eng. 127:37, as in
DualSPHysics), relaxing towards a target velocity so that a zone in a stream keeps its current.

After each step, every fluid particle at x in a zone with ramp x0 -> x1, rate beta and target
velocity u_t takes

    u <- u_t + (u - u_t) max(0, 1 - dt beta f^2),   f = clamp((x - x0) / (x1 - x0), 0, 1),

per velocity component: no damping at x0, the full rate from x1 on (the zone reaches to the end
of the domain). A zone with `components: vertical` relaxes w only, leaving a long wave's
horizontal velocity (u' = eta sqrt(g / H)) free to carry it across the zone while the orbital
motion of a shorter wave, whose w is as large as its u in deep water, is still damped. On a stream
at depth Froude number 0.7 a level excess left no faster so than with both components relaxed or
with no zone: the upstream transit at sqrt(g H) - U sets the pace (docs/verification.md, "Does the
damping zone hold the level back?"). The quadratic ramp lets a wave enter without reflecting at a step in damping; a
ramp of a wavelength or more absorbs best (Altomare et al.). Zones overlap by applying each in
turn, in the case's order. The density and position are left alone. Parallel over particles,
each written by one thread: bitwise reproducible.
"""

import numpy as np
from numba import njit, prange

from .registry import DAMPING_COMPONENTS
from .state import FLUID, KIND, U, W, X

# columns of the zone table: ramp start and full-damping x, rate beta, target velocity, whether u
# relaxes too (1.0) or w only (0.0)
D_X0, D_X1, D_BETA, D_U, D_W, D_DAMP_U = range(6)
N_D_COLS = 6


def damping_table(case) -> np.ndarray:
    """(zones, N_D_COLS) float64 table of the case's damping zones (0 rows: none)."""
    both = DAMPING_COMPONENTS.code("both")
    rows = [(d.x[0], d.x[1], d.beta, d.velocity[0], d.velocity[1],
             float(DAMPING_COMPONENTS.code(d.components) == both)) for d in case.damping_zones]
    return np.array(rows, dtype=np.float64).reshape(len(rows), N_D_COLS)


@njit(cache=True, inline="always")
def damping_factor(x, x0, x1, beta, dt):
    """max(0, 1 - dt beta f^2), f the clamped ramp coordinate of x from x0 to x1."""
    f = min(max((x - x0) / (x1 - x0), 0.0), 1.0)
    return max(0.0, 1.0 - dt * beta * f * f)


@njit(cache=True, parallel=True)
def damp_velocities(F, I, table, dt):
    """Relax the fluid's velocity in every zone of `table` (damping_table) over a step dt."""
    if table.shape[0] == 0:
        return
    kind = I[KIND]
    for i in prange(F.shape[1]):
        if kind[i] != FLUID:
            continue
        for k in range(table.shape[0]):
            r = damping_factor(F[X, i], table[k, D_X0], table[k, D_X1], table[k, D_BETA], dt)
            if r < 1.0:
                if table[k, D_DAMP_U] > 0.0:
                    F[U, i] = table[k, D_U] + (F[U, i] - table[k, D_U]) * r
                F[W, i] = table[k, D_W] + (F[W, i] - table[k, D_W]) * r
