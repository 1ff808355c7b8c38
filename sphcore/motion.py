"""Prescribed rigid motion of boundary bodies: towing at constant velocity after a smooth ramp.

Velocity v(t) = V s(t), s = (1 - cos(pi t / t_r)) / 2 for t < t_r, 1 after (zero acceleration at
both ends of the ramp); displacement d(t) = V [t/2 - t_r/(2 pi) sin(pi t / t_r)] for t < t_r,
V (t - t_r/2) after. `bodies` is float64 (n_bodies, 3): V_x, V_z, t_r.
"""

import math

from numba import njit, prange

from .state import BODY, BODY_INDEX, KIND, PID, U, W, X, Z


@njit(cache=True, inline="always")
def ramp_speed_factor(t, ramp):
    """s(t): 0 at t = 0, 1 from t = ramp on."""
    if t >= ramp:
        return 1.0
    if t <= 0.0:
        return 0.0
    return 0.5 * (1.0 - math.cos(math.pi * t / ramp))


@njit(cache=True, inline="always")
def ramp_distance_factor(t, ramp):
    """integral of s from 0 to t."""
    if t >= ramp:
        return t - 0.5 * ramp
    if t <= 0.0:
        return 0.0
    return 0.5 * t - ramp / (2.0 * math.pi) * math.sin(math.pi * t / ramp)


@njit(cache=True, inline="always")
def _nearest_image(new, old, period):
    """new shifted by a whole number of periods to lie nearest to old (0 period: no axis)."""
    if period > 0.0:
        return new - period * math.floor((new - old) / period + 0.5)
    return new


@njit(cache=True, parallel=True)
def move_bodies(F, I, bodies, body_ref, t, lx, lz):
    """Set the position and velocity of every body particle at time t.

    body_ref is (n_body_particles, 3): x, z at t = 0 and the particle id, in id order (body
    particles are the last ones generated), so particle id k is row k - body_ref[0, 2].
    On a periodic axis (period lx or lz > 0) the position is the image nearest to the current
    one, so that a body crossing the seam moves continuously between two cell sorts.
    """
    nb = bodies.shape[0]
    if nb == 0:
        return
    kind, body, pid = I[KIND], I[BODY_INDEX], I[PID]
    first = int(body_ref[0, 2])
    for i in prange(F.shape[1]):
        if kind[i] != BODY:
            continue
        b = body[i]
        k = pid[i] - first
        d = ramp_distance_factor(t, bodies[b, 2])
        s = ramp_speed_factor(t, bodies[b, 2])
        F[X, i] = _nearest_image(body_ref[k, 0] + bodies[b, 0] * d, F[X, i], lx)
        F[Z, i] = _nearest_image(body_ref[k, 1] + bodies[b, 1] * d, F[Z, i], lz)
        F[U, i] = bodies[b, 0] * s
        F[W, i] = bodies[b, 1] * s


def body_displacement(bodies, b, t):
    """d(t) of body b, (dx, dz)."""
    d = ramp_distance_factor(t, bodies[b, 2])
    return bodies[b, 0] * d, bodies[b, 1] * d
