"""Fickian particle shifting (Lind et al. 2012, J. Comput. Phys. 231:1499; Skillen et al. 2013,
CMAME 265:163): after each step fluid particles move by dr_i = -D_i grad C_i, D_i = A h |u_i| dt,
down the gradient of particle concentration, which keeps the particle distribution regular.

grad C_i = sum_j V_j nabla_i W_ij is gathered over all neighbours in the pair loop (`forces`),
together with div r_i = -sum_j V_j r_ij . nabla_i W_ij. Where div r_i < FREE_SURFACE_DIVERGENCE
the particle is at the free surface and the component of grad C along the surface normal (the
direction of the fluid-only concentration gradient) is removed, so that shifting slides surface
particles along the surface and never moves it.
"""

import math

from numba import njit, prange

from .state import FLUID, KIND, P_H, P_SHIFT_A, SHX, SHZ, U, W, X, Z

# div r is 2 inside a 2D fluid and about 1 at a flat surface; 1.5 as Lind et al. (2012)
FREE_SURFACE_DIVERGENCE = 1.5


@njit(cache=True, inline="always")
def surface_projected_gradient(gcx, gcz, nfx, nfz, div_r):
    """grad C, less its component along the normal (nfx, nfz) at a free-surface particle."""
    norm = math.sqrt(nfx * nfx + nfz * nfz)
    if div_r >= FREE_SURFACE_DIVERGENCE or norm == 0.0:
        return gcx, gcz
    nx, nz = nfx / norm, nfz / norm
    along = gcx * nx + gcz * nz
    return gcx - along * nx, gcz - along * nz


@njit(cache=True, parallel=True)
def shift_positions(F, I, dt, prm):
    """r_i -= A h |u_i| dt grad C_i for every fluid particle (grad C of the last evaluation)."""
    ah_dt = prm[P_SHIFT_A] * prm[P_H] * dt
    kind = I[KIND]
    for i in prange(F.shape[1]):
        if kind[i] == FLUID:
            d = ah_dt * math.sqrt(F[U, i] ** 2 + F[W, i] ** 2)
            F[X, i] -= d * F[SHX, i]
            F[Z, i] -= d * F[SHZ, i]
