"""Linear wave theory and Froude scaling of the transom study: speeds from Froude numbers, the
finite-depth wave that travels at the towing speed (U^2 = (g/k) tanh kH, e.g. Lighthill 1978,
"Waves in fluids", section 3.2), its group velocity, the linear dry-transom profile and slope
(docs/design.md section 3), the arrival of the bow's start-up surge reflected off the fore
wall as a long wave at sqrt(g H), and the start-up transient that outlives the settling."""

from __future__ import annotations

import math

import numpy as np


def froude_speed(froude: float, length_m: float, g: float = 9.81) -> float:
    """U = Fr sqrt(g L) [m/s] for a Froude number based on the length L."""
    return float(froude) * math.sqrt(g * length_m)


def deep_water_wavelength(speed: float, g: float = 9.81) -> float:
    """lambda = 2 pi U^2 / g [m]: the deep-water wave whose phase speed is U."""
    return 2.0 * math.pi * speed**2 / g


def depth_for_depth_froude(speed: float, depth_froude: float, g: float = 9.81) -> float:
    """H = U^2 / (g Fr_H^2) [m], the depth at which U / sqrt(g H) = Fr_H."""
    return speed**2 / (g * depth_froude**2)


def depth_froude(speed: float, depth: float, g: float = 9.81) -> float:
    """Fr_H = U / sqrt(g H)."""
    return speed / math.sqrt(g * depth)


def finite_depth_wavenumber(speed: float, depth: float, g: float = 9.81) -> float:
    """k solving U^2 = (g/k) tanh(k H) (linear dispersion); NaN if U >= sqrt(g H) (no wave)."""
    fr2 = speed**2 / (g * depth)
    if fr2 >= 1.0:
        return math.nan
    # tanh(x)/x = fr2 for x = kH; tanh(x)/x decreases from 1 at 0, bisection on [0, 1/fr2 + 1]
    lo, hi = 1e-12, 1.0 / fr2 + 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if math.tanh(mid) / mid > fr2:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi) / depth


def reflection_arrival(bow_x0: float, body_length: float, speed: float, ramp: float,
                       depth: float, g: float = 9.81) -> float:
    """Time [s] at which the bow's start-up surge, reflected off the fore wall (x = 0), reaches
    the transom: inf if the long-wave speed c = sqrt(g H) is not above U (nothing runs ahead).

    The surge leaves the bow (x = bow_x0) at t = 0 at c, reflects at t1 = bow_x0 / c and meets
    the transom, at bow_x0 + L - U (t - ramp/2) after the ramp (sphcore.motion), when
    c (t - t1) equals that: t = (2 bow_x0 + L + U ramp/2) / (c + U). Valid for t >= ramp.
    """
    c = math.sqrt(g * depth)
    if c <= speed:
        return math.inf
    return (2.0 * bow_x0 + body_length + 0.5 * speed * ramp) / (c + speed)


def reflection_free_fore_margin(end: float, body_length: float, speed: float, ramp: float,
                                depth: float, g: float = 9.81) -> float:
    """The fore margin [m] (bow to fore wall at t_end) at which :func:`reflection_arrival` is
    t_end: ((c - U) t_end - L + U ramp/2) / 2, from bow_x0 = margin + U (t_end - ramp/2); 0 if
    c <= U."""
    c = math.sqrt(g * depth)
    return max(0.0, 0.5 * ((c - speed) * end - body_length + 0.5 * speed * ramp))


def group_velocity_ratio(kh: float) -> float:
    """n = c_g / c = (1 + 2kH / sinh(2kH)) / 2 (1/2 in deep water, 1 in shallow)."""
    if not math.isfinite(kh):
        return math.nan
    if kh > 20.0:
        return 0.5
    return 0.5 * (1.0 + 2.0 * kh / math.sinh(2.0 * kh))


def startup_transient(speed: float, depth: float, g: float = 9.81) -> tuple:
    """(k [1/m], Omega [rad/s], period 2 pi / Omega [s]) of the wave that a body started at t = 0
    leaves behind it longest: the one whose group velocity equals U, c_g(k) = U, so that its
    energy stays at the body (linear theory: stationary phase of the transient at a fixed
    distance behind the body, which decays only as t^-1/2). In the body's frame it oscillates at
    Omega = omega(k) - U k, omega^2 = g k tanh(kH). Deep water: k = g / (4 U^2), Omega = g / (4 U).
    c_g falls from sqrt(g H) at k -> 0, so there is none (NaNs) for U >= sqrt(g H): every
    transient is swept downstream (docs/verification.md, "The start-up transient")."""
    if speed >= math.sqrt(g * depth):
        return math.nan, math.nan, math.nan

    def group_velocity(k):
        return group_velocity_ratio(k * depth) * math.sqrt(g * math.tanh(k * depth) / k)

    lo, hi = 1e-9 / depth, 10.0 * g / speed**2  # c_g(hi) < c(hi) < U / 3: bracketed
    for _ in range(200):
        mid = math.sqrt(lo * hi)
        lo, hi = (mid, hi) if group_velocity(mid) > speed else (lo, mid)
    k = math.sqrt(lo * hi)
    omega = math.sqrt(g * k * math.tanh(k * depth)) - speed * k
    return k, omega, 2.0 * math.pi / omega


def linear_profile(xi, draft: float, speed: float, tau_rad: float = 0.0, g: float = 9.81):
    """Linear dry-transom wave, deep water: zeta = -T cos(k xi) - (tau/k) sin(k xi), k = g/U^2.

    zeta is about the still-water line, xi the distance behind the transom (docs/design.md
    section 3).
    """
    k = g / speed**2
    xi = np.asarray(xi, dtype=float)
    return -draft * np.cos(k * xi) - (tau_rad / k) * np.sin(k * xi)


def linear_wave_slope(froude_t):
    """S = H_w / lambda = 1 / (pi Fr_T^2) of the linear dry-transom wave (tau = 0)."""
    return 1.0 / (math.pi * np.asarray(froude_t, dtype=float) ** 2)
