"""Each term of sphcore.terms against its equation evaluated by hand on one pair, and the fused
pair loop (forces.interact) against the sum of the hand values on three particles.

The pair: i at the origin, j at (h, 0) with h = 1 (q = 1). For the cubic spline
F = (dW/dr)/r = alpha (-3 + 9q/4)/h^2 = -3 alpha / 4, alpha = 10 / (7 pi h^2), so
nabla_i W_ij = r_ij F = (-1, 0) F = (3 alpha / 4, 0).
"""

import math

import numpy as np
import pytest

from sphcore import state as S
from sphcore import terms
from sphcore.forces import interact, update_eos
from sphcore.neighbours import SORTED_F_ROWS, counting_sort, make_grid
from sphcore.solver import parameters

ALPHA = 10.0 / (7.0 * math.pi)
F_Q1 = -0.75 * ALPHA
GRAD_W = np.array([0.75 * ALPHA, 0.0])   # nabla_i W_ij
R_IJ = np.array([-1.0, 0.0])
M, RHO_I, RHO_J = 2.0, 1000.0, 1010.0
ETA2 = 0.01
INV_RE = 1.0 / (1.0 + ETA2)


def approx(x):
    return pytest.approx(x, rel=1e-14, abs=1e-300)


def test_continuity_rate():
    u_ij = np.array([0.0, 0.0]) - np.array([1.0, 0.0])      # j moves away from i
    expected = M * u_ij @ GRAD_W                           # paper Eq. 6
    assert expected < 0.0                                  # separating: density falls
    assert terms.continuity_rate(M, u_ij @ R_IJ, F_Q1) == approx(expected)


def test_pressure_acceleration():
    p_i, p_j = 500.0, 800.0
    a, b = p_i / RHO_I ** 2, p_j / RHO_J ** 2
    expected = -M * (a + b) * GRAD_W                       # paper Eq. 7
    got = -np.array(terms.pressure_acceleration(M * F_Q1, a, b, *R_IJ))
    assert got == approx(expected)
    assert got[0] < 0.0                                    # pushed away from j


def test_laminar_viscosity():
    nu = 1e-6
    u_ij = np.array([-1.0, 0.5])
    expected = M * 4.0 * nu * (R_IJ @ GRAD_W) * u_ij / ((RHO_I + RHO_J) * (1.0 + ETA2))
    got = terms.laminar_viscosity(M * F_Q1, nu, 1.0, INV_RE / (RHO_I + RHO_J), *u_ij)
    assert np.array(got) == approx(expected)
    assert got[0] > 0.0 and got[1] < 0.0                   # i dragged along with j


def test_artificial_viscosity():
    alpha, h, c_i, c_j = 0.01, 1.0, 30.0, 31.0
    u_ij = np.array([1.0, 0.0])                            # approaching: u_ij . r_ij < 0
    mu = h * (u_ij @ R_IJ) / (1.0 + ETA2)
    pi_ij = -alpha * 0.5 * (c_i + c_j) * mu / (0.5 * (RHO_I + RHO_J))   # Monaghan (1992)
    expected = -M * pi_ij * GRAD_W
    got = -np.array(terms.artificial_viscosity(M * F_Q1, alpha, c_i, c_j, h, u_ij @ R_IJ,
                                               INV_RE / (RHO_I + RHO_J), *R_IJ))
    assert got == approx(expected)
    assert got[0] < 0.0                                    # braked


def test_sps_stress_divergence():
    tau_i = np.array([[3.0, 1.0], [1.0, -2.0]])            # tau / rho^2 of each particle
    tau_j = np.array([[0.5, -4.0], [-4.0, 1.5]])
    expected = M * (tau_i + tau_j) @ GRAD_W                # paper Eq. 16
    got = terms.sps_stress_divergence(M * F_Q1, tau_i[0, 0], tau_i[0, 1], tau_i[1, 1],
                                      tau_j[0, 0], tau_j[0, 1], tau_j[1, 1], *R_IJ)
    assert np.array(got) == approx(expected)


def test_velocity_gradient():
    u_i, u_j = np.array([0.2, -0.1]), np.array([1.2, 0.4])
    v_j = M / RHO_J
    expected = v_j * np.outer(u_j - u_i, GRAD_W)           # d u_a / d x_b
    got = terms.velocity_gradient(v_j * F_Q1, *(u_i - u_j), *R_IJ)
    assert np.array(got) == approx(expected.ravel())


def test_sps_stress_of_a_simple_shear():
    s, cs, ci, delta = 4.0, 0.12, 0.0066, 0.02 / math.sqrt(2.0)
    # u = s z: S_xz = s / 2, |S| = sqrt(2 S_ab S_ab) = s, nu_t = (C_s Delta)^2 s
    nu_t = (cs * delta) ** 2 * s
    iso = 2.0 / 3.0 * ci * delta ** 2 * s ** 2
    got = terms.sps_stress(0.0, s, 0.0, 0.0, (cs * delta) ** 2, ci * delta ** 2)
    assert got == approx((-iso, nu_t * s, -iso))


def test_density_diffusion_and_hydrostatic_part():
    ddt = 0.1 * 1.0 * 30.0                                 # delta h c0
    psi = 2.0 * (RHO_J - RHO_I) * (-R_IJ) / 1.0            # Molteni & Colagrossi (2009)
    expected = ddt * (psi @ GRAD_W) * M / RHO_J
    got = -terms.density_diffusion(ddt, RHO_J - RHO_I, M * F_Q1, 1.0 / RHO_J)
    assert got == approx(expected)
    assert got > 0.0                                       # denser neighbour raises rho_i
    # i 2h = 0.052 m above j, c0 = 10 m/s (a slow case, the largest x): x = rho0 g dz / B = 0.036
    rho0, g, gamma, dz = 1000.0, 9.81, 7.0, 0.052
    b = 10.0 ** 2 * rho0 / gamma
    expected_h = rho0 * (1.0 + rho0 * g * dz / b) ** (1.0 / gamma) - rho0
    got_h = terms.hydrostatic_density_difference(rho0, rho0 * g / b, gamma, dz)
    assert got_h > 0.0 and abs(got_h - expected_h) < 1e-6 * rho0     # series to x^3


def test_convective_dt_term():
    u_ij = np.array([1.0, 2.0])
    assert terms.convective_dt_term(1.0, u_ij @ R_IJ, INV_RE) == approx(1.0 / (1.0 + ETA2))


def test_pair_loop_sums_the_terms(make_case):
    """Three fluid particles, laminar + SPS with no stress yet, delta-SPH (Molteni): the pair loop
    gives each particle the sum of the hand-evaluated terms over its two neighbours."""
    dx = 1.0 / 1.3                                          # h = 1
    case = make_case({"name": "three", "dx": dx, "gravity": [0.0, -9.81], "eos": {"c0": 30.0},
                      "viscosity": {"model": "laminar_sps", "nu": 1e-3},
                      "density_diffusion": {"model": "molteni", "delta": 0.1},
                      "time": {"end": 1.0, "snapshot_every": 1.0, "probe_every": 1.0},
                      "domain": [[-5.0, -5.0], [5.0, 5.0]],
                      "fluid": [{"box": [[0.0, 0.0], [dx, dx]]}]})
    prm, iprm = parameters(case, 30.0)
    pos = np.array([[0.0, 0.0], [1.0, 0.0], [0.3, 0.9]])
    vel = np.array([[0.0, 0.0], [1.0, 0.2], [-0.4, 0.1]])
    rho = np.array([1000.0, 1010.0, 995.0])
    F, I = S.allocate(3)
    F[S.X], F[S.Z], F[S.U], F[S.W], F[S.RHO] = pos[:, 0], pos[:, 1], vel[:, 0], vel[:, 1], rho
    I[S.KIND] = S.FLUID
    I[S.PID] = np.arange(3)
    g, gi = make_grid(-5.0, 5.0, -5.0, 5.0, prm[S.P_H], prm[S.P_MARGIN], False, False)
    cell_start = np.zeros(gi[0] * gi[1] + 1, dtype=np.int32)
    work = (np.zeros(3, dtype=np.int32), np.zeros(3), np.zeros(3, dtype=np.int32))
    counting_sort(F, I, g, gi, cell_start, *work, SORTED_F_ROWS, 1)
    update_eos(F, prm)
    interact(F, I, cell_start, g, gi, prm, iprm)
    order = I[S.PID]
    pos, vel, rho = pos[order], vel[order], rho[order]
    m, nu, ddt = prm[S.P_M], 1e-3, 0.1 * 1.0 * 30.0
    b = prm[S.P_B]
    p = b * ((rho / 1000.0) ** 7 - 1.0)
    for i in range(3):
        acc, drho = np.array([0.0, -9.81]), 0.0
        for j in range(3):
            r_ij = pos[i] - pos[j]
            r = np.hypot(*r_ij)
            if j == i or r >= 2.0:
                continue
            q = r
            fac = ALPHA * ((-3.0 + 2.25 * q) if q <= 1.0 else -0.75 * (2.0 - q) ** 2 / q)
            grad = r_ij * fac
            u_ij = vel[i] - vel[j]
            drho += m * u_ij @ grad
            drho += ddt * 2.0 * (rho[j] - rho[i]) * (-r_ij @ grad) / r ** 2 * m / rho[j]
            acc -= m * (p[i] / rho[i] ** 2 + p[j] / rho[j] ** 2) * grad
            acc += m * 4.0 * nu * (r_ij @ grad) * u_ij / ((rho[i] + rho[j]) * (r * r + ETA2))
        assert F[S.DRHO, i] == pytest.approx(drho, rel=1e-12)
        assert F[S.AX, i] == pytest.approx(acc[0], rel=1e-12)
        assert F[S.AZ, i] == pytest.approx(acc[1], rel=1e-12)
