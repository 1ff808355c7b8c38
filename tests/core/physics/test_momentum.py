"""Momentum conservation in a doubly periodic box (no walls, no gravity).

Every pair force (pressure, Lo & Shao laminar, SPS stress, Monaghan artificial viscosity) is
antisymmetric and every particle has the same mass, so sum_i m u_i is constant up to the
round-off of the summation: a term evaluated differently from the two sides of a pair (a wrong
index, a one-sided SPS stress) breaks it at the level of that term, >> 1e-12. The velocity field
is a shear wave plus a uniform drift plus particle noise; its kinetic energy can only decrease
(viscosity and SPS dissipate; the noise feeds sound and heat, never the mean motion).
"""

import numpy as np
import pytest

from sphcore import state as S
from sphcore.solver import Simulation

L, DX = 0.2, 0.01
STEPS, CHUNK = 300, 50


@pytest.mark.parametrize("viscosity", [{"model": "laminar_sps", "nu": 1e-6}, {"model": "artificial", "alpha": 0.01}],
                         ids=["laminar_sps", "artificial"])
def test_momentum_conserved_and_energy_decays(make_case, viscosity):
    case = make_case({"name": "momentum", "dx": DX, "gravity": [0.0, 0.0], "eos": {"c0": 10.0},
                      "viscosity": viscosity, "density_filter": {"model": "mls", "every": 30},
                      "time": {"end": 1.0, "snapshot_every": 1.0, "probe_every": 1.0},
                      "periodic_x": True, "periodic_z": True, "domain": [[0.0, 0.0], [L, L]],
                      "fluid": [{"box": [[0.0, 0.0], [L, L]]}]})
    sim = Simulation.from_case(case)
    rng = np.random.default_rng(7)
    k = 2.0 * np.pi / L
    sim.F[S.U] = 0.3 + 0.5 * np.sin(k * sim.F[S.Z]) + 0.05 * rng.standard_normal(sim.n)
    sim.F[S.W] = -0.2 + 0.05 * rng.standard_normal(sim.n)
    m = sim.prm[S.P_M]

    def momentum():
        return np.array([m * sim.F[S.U].sum(), m * sim.F[S.W].sum()])

    def kinetic():
        return 0.5 * m * np.sum(sim.F[S.U] ** 2 + sim.F[S.W] ** 2)

    scale = m * np.hypot(sim.F[S.U], sim.F[S.W]).sum()
    p0, ke = momentum(), [kinetic()]
    drift = 0.0
    while sim.step < STEPS:
        sim.advance(np.inf, max_steps=CHUNK)
        drift = max(drift, np.max(np.abs(momentum() - p0)) / scale)
        ke.append(kinetic())
    ke = np.array(ke)
    print(f"{viscosity['model']}: {sim.step} steps to t = {sim.t:.4f} s, momentum drift {drift:.2e} "
          f"of sum m|u|, KE/KE0 = {ke[-1] / ke[0]:.5f}")
    assert sim.step == STEPS, f"{sim.step} steps taken, expected {STEPS}"
    assert drift < 1e-12, f"total momentum drift {drift:.2e} of sum m|u| (tolerance 1e-12)"
    rise = np.max(np.diff(ke) / ke[0])
    assert rise <= 1e-9, f"kinetic energy rose by {rise:.2e} KE0 between samples (must not rise)"
    assert ke[-1] < 0.999 * ke[0], f"KE/KE0 = {ke[-1] / ke[0]:.6f} after {STEPS} steps (must decrease)"
