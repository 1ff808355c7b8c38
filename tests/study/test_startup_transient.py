"""The start-up transient of linear theory (sphcore.study.waves.startup_transient): hand values,
its defining property c_g = U, and the near wake of a pressure patch started at t = 0."""
import math

import numpy as np
import pytest

from sphcore.study.waves import startup_transient

G = 9.81


def test_deep_water_hand_values():
    """k = g / (4 U^2), Omega = g / (4 U), period 8 pi U / g (c_g = sqrt(g/k) / 2 = U)."""
    u = 1.5
    k, omega, period = startup_transient(u, 1e4, G)
    assert k == pytest.approx(G / (4 * u * u), rel=1e-9)
    assert omega == pytest.approx(G / (4 * u), rel=1e-9)
    assert period == pytest.approx(8 * math.pi * u / G, rel=1e-9)


def test_group_velocity_equals_the_speed():
    """At finite depth (the Fr_T = 2.5 flume: U = 1.7509 m/s, H = 0.65 m) d omega / dk = U, by
    central differences of omega^2 = g k tanh kH (not the closed form the function uses)."""
    u, depth = 1.750892629489313, 0.65
    k, omega, period = startup_transient(u, depth, G)
    om = lambda q: math.sqrt(G * q * math.tanh(q * depth))
    d = 1e-6
    assert (om(k + d) - om(k - d)) / (2 * d) == pytest.approx(u, rel=1e-8)
    assert omega == pytest.approx(om(k) - u * k, rel=1e-12)
    assert period == pytest.approx(9.003, abs=1e-3)  # twice the deep-water 4.48 s


def test_none_at_or_above_the_long_wave_speed():
    assert all(math.isnan(v) for v in startup_transient(3.0, 0.5, G))  # U > sqrt(gH) = 2.21


def test_pressure_patch_started_from_rest_oscillates_at_the_period():
    """Linear potential flow of depth H: a surface pressure rho g T on a 0.5 m patch towed at U
    from t = 0 (Duhamel per wavenumber, eta_tt + omega^2 eta = -omega^2 p / (rho g)). One metre
    behind the patch, after the wave train's front has passed (t > 10 s), the elevation oscillates
    about its mean with the period of `startup_transient` (stationary phase: exact as t -> inf;
    0.12 % from the zero crossings of 10-60 s), and its amplitude decays as t^-1/2."""
    u, depth, length, behind = 1.750892629489313, 0.65, 0.5, 1.0
    dk, dt, end = 0.02, 0.01, 60.0
    k = np.arange(dk, 15.0, dk)
    w = np.sqrt(G * k * np.tanh(k * depth))
    # p / (rho g T) transformed: the patch [-L, 0] behind the bow, edges smoothed over 2 cm
    patch = (1 - np.exp(-1j * k * length)) / (1j * k) * np.exp(-0.5 * (0.02 * k) ** 2)
    n = int(round(end / dt))
    t = dt * np.arange(1, n + 1)
    # a = int_0^t e^{i (w - k U) s} ds, b = int_0^t e^{-i (w + k U) s} ds (midpoint rule)
    a, b = np.zeros_like(patch), np.zeros_like(patch)
    ea, eb = np.exp(1j * (w - k * u) * dt), np.exp(-1j * (w + k * u) * dt)
    pa, pb = ea ** 0.5 * dt, eb ** 0.5 * dt
    eta = np.empty(n)
    for i in range(n):
        a += pa
        b += pb
        pa *= ea
        pb *= eb
        hat = -(w * patch / 2j) * (np.exp(1j * w * t[i]) * b - np.exp(-1j * w * t[i]) * a)
        eta[i] = (hat * np.exp(1j * k * (u * t[i] - length - behind))).real.sum() * dk / math.pi
    late = t > 10.0
    e, tt = eta[late] - eta[late].mean(), t[late]
    cross = np.flatnonzero(np.diff(np.sign(e)) != 0)
    measured = 2 * (tt[cross[-1]] - tt[cross[0]]) / (len(cross) - 1)
    assert len(cross) >= 9
    assert measured == pytest.approx(startup_transient(u, depth, G)[2], rel=0.01)
    amp = np.array([np.abs(e[i:j]).max() for i, j in zip(cross[:-1], cross[1:])])
    mid = 0.5 * (tt[cross[:-1]] + tt[cross[1:]])
    scaled = amp * np.sqrt(mid)  # constant for a t^-1/2 decay (1.08-1.28 here), amp 0.33 -> 0.14
    assert amp[-1] < 0.5 * amp[0] and scaled.max() / scaled.min() < 1.25


def test_plan_window_of_whole_transient_periods():
    """fr_t.window_transient_periods = n stretches each Fr_T window to n periods (never shortens
    it) and leaves its start; the default 0 leaves the plan as it was."""
    from pathlib import Path

    from sphcore.study import transom
    from sphcore.study.config import load_config
    from sphcore.study.cost import transient_period

    config = load_config(Path(__file__).resolve().parents[2] / "config/flume.yaml")
    base = {k: transom.plan_case(s) for k, s in transom.study_cases(config).items()}
    config["fr_t"]["window_transient_periods"] = 1.0
    for name, spec in transom.study_cases(config).items():
        p, q = transom.plan_case(spec), base[name]
        assert p.window_start_s == q.window_start_s
        if p.family != "fr_t":
            assert p == q
            continue
        assert p.window_s == pytest.approx(max(q.window_s, transient_period(p)), rel=1e-12)
    assert transient_period(base["FrT2.50"]) == pytest.approx(9.003, abs=1e-3)
    assert base["FrT2.50"].window_s < 0.1 * transient_period(base["FrT2.50"])
