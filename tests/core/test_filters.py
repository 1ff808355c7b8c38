"""Density filters (paper Eq. 12-13): MLS reproduces a linear density field exactly, Shepard only
a constant one. Applied to a box of fluid on the dx lattice (no walls), with set densities."""

import numpy as np
import pytest

from sphcore import state as S
from sphcore.filters import filter_density
from sphcore.solver import Simulation

RHO0, DX = 1000.0, 0.02
A, B = 0.5, -0.3  # 1/m: rho = rho0 (1 + A x + B z) varies by 20 % over the box


def box_sim(make_case, model):
    case = make_case({"name": "filter", "dx": DX, "gravity": [0.0, 0.0], "eos": {"c0": 20.0},
                      "density_filter": {"model": model, "every": 30},
                      "time": {"end": 1.0, "snapshot_every": 1.0, "probe_every": 1.0},
                      "fluid": [{"box": [[0.0, 0.0], [0.4, 0.4]]}]})
    return Simulation.from_case(case)


def apply(sim, rho):
    sim.F[S.RHO] = rho
    sim.sort()
    fallbacks = filter_density(sim.F, sim.I, sim.cell_start, sim.g, sim.gi, sim.prm, sim.iprm)
    return sim.F[S.RHO].copy(), fallbacks


def interior(sim):
    """Particles with a full kernel support (2h) of fluid around them."""
    x, z, m = sim.F[S.X], sim.F[S.Z], 2.0 * sim.h
    return (x > m) & (x < 0.4 - m) & (z > m) & (z < 0.4 - m)


def test_mls_reproduces_linear_density(make_case):
    sim = box_sim(make_case, "mls")
    x, z = sim.F[S.X].copy(), sim.F[S.Z].copy()
    exact = RHO0 * (1.0 + A * x + B * z)
    rho, fallbacks = apply(sim, exact.copy())
    inner = interior(sim)
    err = np.max(np.abs(rho[inner] / exact[inner] - 1.0))
    print(f"MLS: interior max relative error {err:.2e} over {inner.sum()} particles, {fallbacks} fallbacks")
    assert inner.sum() > 100, f"only {inner.sum()} interior particles"
    assert err < 1e-10, f"MLS on rho0 (1 + {A} x + {B} z): interior max relative error {err:.2e} (tolerance 1e-10)"
    # MLS is exact wherever A_i is regular, also at the edges of the box (one-sided support)
    edge_err = np.max(np.abs(rho / exact - 1.0))
    print(f"MLS: whole-box max relative error {edge_err:.2e}")
    assert fallbacks > 0 or edge_err < 1e-10, f"MLS at the box edges: {edge_err:.2e} with no fallback (tolerance 1e-10)"


def test_shepard_constant_but_not_linear(make_case):
    sim = box_sim(make_case, "shepard")
    rho, fallbacks = apply(sim, np.full(sim.n, 1003.7))
    err_const = np.max(np.abs(rho / 1003.7 - 1.0))
    assert err_const < 1e-12, f"Shepard on a constant field: max relative error {err_const:.2e} (tolerance 1e-12)"
    x, z = sim.F[S.X].copy(), sim.F[S.Z].copy()
    exact = RHO0 * (1.0 + A * x + B * z)
    rho, _ = apply(sim, exact.copy())
    inner = interior(sim)
    err_in = np.max(np.abs(rho[inner] / exact[inner] - 1.0))
    err_all = np.max(np.abs(rho / exact - 1.0))
    print(f"Shepard on the linear field: interior max error {err_in:.2e}, whole box {err_all:.2e}")
    # interior: the harmonic-mean bias of sum m W / sum (m / rho_j) W, second order, ~ (A h)^2;
    # at the edges the one-sided support gives a first-order error ~ A h
    assert err_in > 1e-6, f"Shepard interior error {err_in:.2e}: should be >> the MLS round-off (1e-10)"
    assert err_all > 1e-3, f"Shepard edge error {err_all:.2e}: should be first order (> 1e-3)"
