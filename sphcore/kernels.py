"""Smoothing kernels in 2D: W(r, h) and F(r, h) = (dW/dr) / r, so that nabla_i W_ij = r_ij F.

Both kernels have support 2h.
- Cubic spline (Monaghan & Lattanzio 1985), alpha_D = 10 / (7 pi h^2):
  W = alpha_D (1 - 1.5 q^2 + 0.75 q^3) for q <= 1, alpha_D 0.25 (2 - q)^3 for 1 <= q <= 2.
- Wendland C2 (Wendland 1995), alpha_D = 7 / (4 pi h^2): W = alpha_D (1 - q/2)^4 (2q + 1), q <= 2.
"""

import math

from numba import njit

from .registry import KERNEL

CUBIC_SPLINE, WENDLAND_C2 = KERNEL.code("cubic_spline"), KERNEL.code("wendland_c2")


@njit(cache=True, inline="always")
def kernel_alpha(kernel, h):
    """Normalisation alpha_D of the 2D kernel."""
    if kernel == CUBIC_SPLINE:
        return 10.0 / (7.0 * math.pi * h * h)
    return 7.0 / (4.0 * math.pi * h * h)


@njit(cache=True, inline="always")
def kernel_w(kernel, r, h, alpha):
    """W(r, h) of the chosen kernel (alpha = kernel_alpha(kernel, h))."""
    q = r / h
    if q >= 2.0:
        return 0.0
    if kernel == CUBIC_SPLINE:
        if q <= 1.0:
            return alpha * (1.0 - 1.5 * q * q + 0.75 * q * q * q)
        t = 2.0 - q
        return alpha * 0.25 * t * t * t
    t = 1.0 - 0.5 * q
    return alpha * t * t * t * t * (2.0 * q + 1.0)


@njit(cache=True, inline="always")
def kernel_f(kernel, r, h, alpha):
    """F = (dW/dr) / r, finite at r = 0 for both kernels; nabla_i W_ij = r_ij F."""
    q = r / h
    if q >= 2.0:
        return 0.0
    if kernel == CUBIC_SPLINE:
        if q <= 1.0:
            return alpha * (-3.0 + 2.25 * q) / (h * h)
        t = 2.0 - q
        return -0.75 * alpha * t * t / (h * r)
    t = 1.0 - 0.5 * q
    return -5.0 * alpha * t * t * t / (h * h)


@njit(cache=True, inline="always")
def kernel_f_reciprocal(kernel, r, h, alpha, d):
    """(F, 1/d) for 0 <= r < 2h and d > 0 with one division and no branch on r (SIMD loops):
    the cubic spline's outer piece F = -0.75 alpha (2 - q)^2 / (h r) takes 1/r from 1/(d r).
    r is floored at 1e-12 h for that division (a coincident pair takes the inner piece)."""
    q = r / h
    rr = max(r, 1e-12 * h)
    inv = 1.0 / (d * rr)
    if kernel == CUBIC_SPLINE:
        t = 2.0 - q
        inner = alpha * (-3.0 + 2.25 * q) / (h * h)
        outer = -0.75 * alpha * t * t * d * inv / h
        return inner if q <= 1.0 else outer, inv * rr
    t = 1.0 - 0.5 * q
    return -5.0 * alpha * t * t * t / (h * h), inv * rr
