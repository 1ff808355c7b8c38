"""Tait equation of state (paper Eq. 14): exact values, c^2 = dP/drho, hydrostatic consistency."""

import math

import numpy as np
import pytest

from sphcore.eos import hydrostatic_density, sound_speed_c0, tait_b, tait_pressure, tait_sound_speed

RHO0, GAMMA, C0, G = 1000.0, 7.0, 22.147, 9.81
B = tait_b(C0, RHO0, GAMMA)


def test_b():
    assert B == pytest.approx(C0 ** 2 * RHO0 / GAMMA, rel=1e-15), f"B = {B}, expected c0^2 rho0 / gamma"


def test_pressure_values():
    p0 = tait_pressure(RHO0, RHO0, B, GAMMA)
    assert p0 == 0.0, f"P(rho0) = {p0!r} (must be exactly 0)"
    for ratio in (1.01, 0.99, 1.05):
        p = tait_pressure(ratio * RHO0, RHO0, B, GAMMA)
        ref = B * (ratio ** 7 - 1.0)
        assert p == pytest.approx(ref, rel=1e-12), f"P({ratio} rho0) = {p}, expected B ({ratio}^7 - 1) = {ref}"
    # linearised: P ~ c0^2 (rho - rho0) for small changes
    p = tait_pressure(1.0001 * RHO0, RHO0, B, GAMMA)
    lin = C0 ** 2 * 0.0001 * RHO0
    assert abs(p / lin - 1.0) < 5e-4, f"P(1.0001 rho0) / (c0^2 drho) = {p / lin:.6f} (tolerance 5e-4)"


def test_sound_speed():
    c = tait_sound_speed(RHO0, RHO0, C0, GAMMA)
    assert c == pytest.approx(C0, rel=1e-15), f"c(rho0) = {c}, expected c0 = {C0}"
    c = tait_sound_speed(1.01 * RHO0, RHO0, C0, GAMMA)
    assert c == pytest.approx(C0 * 1.01 ** 3, rel=1e-14), f"c(1.01 rho0) = {c}, expected c0 1.01^3"
    for ratio in (0.98, 1.0, 1.03):  # c^2 = dP/drho
        rho, d = ratio * RHO0, 1e-4
        dp = (tait_pressure(rho + d, RHO0, B, GAMMA) - tait_pressure(rho - d, RHO0, B, GAMMA)) / (2 * d)
        c2 = tait_sound_speed(rho, RHO0, C0, GAMMA) ** 2
        assert dp / c2 == pytest.approx(1.0, abs=1e-6), f"dP/drho / c^2 = {dp / c2:.8f} at {ratio} rho0"


def test_hydrostatic_density():
    for depth in (0.0, 0.01, 0.5, 2.0):
        rho = hydrostatic_density(depth, RHO0, B, GAMMA, G)
        p = tait_pressure(rho, RHO0, B, GAMMA)
        ref = RHO0 * G * depth
        assert abs(p - ref) <= 1e-9 * max(ref, 1.0), f"P(rho_h({depth} m)) = {p} Pa, expected rho0 g depth = {ref}"
    # small depth: rho ~ rho0 (1 + g depth / c0^2)
    # (second-order term 3 (g d / c0^2)^2 = 1.2e-7 at d = 1 cm)
    rho = hydrostatic_density(0.01, RHO0, B, GAMMA, G)
    ref = RHO0 * (1.0 + G * 0.01 / C0 ** 2)
    assert abs(rho - ref) / RHO0 < 1e-6, f"rho_h(0.01 m) = {rho}, linearised {ref}"
    arr = hydrostatic_density(np.array([0.0, 1.0]), RHO0, B, GAMMA, G)  # used on arrays by the solver
    assert arr[0] == RHO0 and arr[1] == pytest.approx(hydrostatic_density(1.0, RHO0, B, GAMMA, G)), f"array form gives {arr}"


def test_sound_speed_rule():
    c0 = sound_speed_c0(10.0, G, 2.0, 0.0)
    assert c0 == pytest.approx(10.0 * math.sqrt(G * 2.0), rel=1e-15), f"c0 = {c0}, expected 10 sqrt(g H)"
    c0 = sound_speed_c0(10.0, G, 0.1, 3.0)
    assert c0 == pytest.approx(30.0, rel=1e-15), f"c0 = {c0}, expected 10 U_max = 30 (U_max > sqrt(g H))"


def test_pressure_power_paths_agree():
    """gamma = 7 is four multiplications (eos.tait_power), any other gamma a pow call: both give
    B ((rho/rho0)^gamma - 1), for scalars and for arrays (the snapshot writer's)."""
    ratios = np.array([0.7, 0.99, 1.0, 1.02, 1.3])
    for gamma in (7.0, 7.5, 1.4):
        b = tait_b(C0, RHO0, gamma)
        ref = b * (ratios ** gamma - 1.0)
        got = tait_pressure(ratios * RHO0, RHO0, b, gamma)
        assert np.allclose(got, ref, rtol=1e-13, atol=1e-9), f"gamma {gamma}: {got} against {ref}"
        for r, p in zip(ratios, ref):
            assert tait_pressure(r * RHO0, RHO0, b, gamma) == pytest.approx(p, rel=1e-13, abs=1e-9)
