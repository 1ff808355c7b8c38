"""Tait equation of state (Batchelor 1974; Monaghan 1994), paper Eq. 14.

P = B [(rho / rho0)^gamma - 1],  B = c0^2 rho0 / gamma,  c = c0 (rho / rho0)^((gamma - 1) / 2).
"""

import math

from numba import njit


def tait_b(c0, rho0, gamma):
    """B = c0^2 rho0 / gamma."""
    return c0 * c0 * rho0 / gamma


@njit(cache=True, inline="always")
def tait_power(x, gamma):
    """x^gamma; for gamma = 7 (water, the paper's) by four multiplications instead of a pow call."""
    if gamma == 7.0:
        x2 = x * x
        return x2 * x2 * x2 * x
    return x ** gamma


@njit(cache=True, inline="always")
def tait_pressure(rho, rho0, b, gamma):
    """P = B [(rho / rho0)^gamma - 1]."""
    return b * (tait_power(rho / rho0, gamma) - 1.0)


@njit(cache=True, inline="always")
def tait_sound_speed(rho, rho0, c0, gamma):
    """Local sound speed c = c0 (rho / rho0)^((gamma - 1) / 2)."""
    return c0 * (rho / rho0) ** (0.5 * (gamma - 1.0))


@njit(cache=True)
def hydrostatic_density(depth, rho0, b, gamma, g):
    """rho at `depth` below the free surface in equilibrium: rho0 [1 + rho0 g depth / B]^(1/gamma)."""
    return rho0 * (1.0 + rho0 * g * depth / b) ** (1.0 / gamma)


def sound_speed_c0(coef_sound, g, fluid_height, max_body_speed):
    """c0 = coef_sound * max(sqrt(g H), U_max) (Monaghan 1994; Mach <= 1/coef_sound)."""
    return coef_sound * max(math.sqrt(g * fluid_height), max_body_speed)
