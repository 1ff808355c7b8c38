"""Transient plane Poiseuille flow (Morris, Fox & Zhu 1997; reference 4.2).

Plates at z = 0 and z = L = 1 mm, periodic in x, nu = 1e-6, body force F = 2e-4 m/s^2 along x
(the case's gravity vector), laminar viscosity (Lo & Shao; no SPS), no density filter,
dx = L / 20. With the dynamic boundary condition the no-slip plane is the first wall-particle
layer (the wall particles carry u = 0), so the tank's inner box is [dx/2, L - dx/2]: its first
wall layers lie on z = 0 and z = L, and 19 fluid rows lie between (z = dx .. L - dx).
c0 = 1e-3 m/s (Mach 0.025 on u_max = 2.5e-5 m/s): the viscous limit 0.125 h^2 / nu = 5.3e-4 s
sets dt (1900 steps to t = 1 s).

Compared with the series solution at t = 0.0225, 0.045, 0.1125, 0.225 s and at t = 1 s
(steady within 5e-5): L2 error over the particles below 3 % of u_max (measured 0.1 - 1.3 %; the
O(dx^2) error of the viscous operator and the wall representation grow towards steady state),
mid-channel speed within 2 % of u_max of the reference check values. A factor error in the
viscous term (e.g. 2 nu instead of 4 nu) doubles u_max; a slipping wall raises it by ~10 %.
"""

import numpy as np
import pytest

from sphcore import state as S
from sphcore.solver import Simulation
from sphcore.study.verification.channels import centre_layers

L, NU, FX, N = 1e-3, 1e-6, 2e-4, 20
DX = L / N
UMAX = FX * L * L / (8.0 * NU)
CHECKS = [(0.0225, 4.466e-6), (0.045, 8.469e-6), (0.1125, 1.650e-5), (0.225, 2.220e-5), (1.0, 2.500e-5)]


def series(z, t, terms=200):
    """Morris et al. (1997), in the sign convention of docs/verification.md (u > 0 for F > 0)."""
    u = FX / (2.0 * NU) * z * (L - z)
    for n in range(terms):
        k = 2 * n + 1
        u -= 4.0 * FX * L * L / (NU * np.pi ** 3 * k ** 3) * np.sin(k * np.pi * z / L) \
            * np.exp(-k * k * np.pi ** 2 * NU * t / (L * L))
    return u


def poiseuille_case(make_case):
    lx = 10 * DX
    inner = [[0.0, 0.5 * DX], [lx, L - 0.5 * DX]]
    return make_case({
        "name": "poiseuille", "dx": DX, "gravity": [FX, 0.0], "rho0": 1000.0, "eos": {"c0": 1e-3},
        "viscosity": {"model": "laminar", "nu": NU}, "density_filter": {"model": "none"},
        "time": {"end": 1.0, "snapshot_every": 1.0, "probe_every": 1.0},
        "periodic_x": True, "fluid": [{"box": inner}],
        "walls": [{"tank": {"box": inner, "layers": 3, "open_top": False}}]})


def test_series_check_values():
    """The series itself against the check values of docs/verification.md (mid-channel)."""
    for t, ref in CHECKS[:-1] + [(50.0, 2.5e-5)]:
        got = series(L / 2, t)
        assert abs(got / ref - 1.0) < 2e-4, f"series u(L/2, {t}) = {got:.5e}, README {ref:.4e}"


def test_initial_density_uniform_without_vertical_gravity(make_case):
    """With gravity along x only there is no hydrostatic stratification in z: the initial fluid
    density must be rho0 everywhere. (The solver builds it from |g| and the depth below the box
    top, giving rho up to 1.126 rho0 here and a spurious vertical pressure gradient as large as
    the driving force.)"""
    sim = Simulation.from_case(poiseuille_case(make_case))
    fl = sim.I[S.KIND] == S.FLUID
    rho = sim.F[S.RHO][fl]
    dev = np.max(np.abs(rho / 1000.0 - 1.0))
    assert dev < 1e-12, (f"initial fluid density {rho.min():.6g} .. {rho.max():.6g} kg/m^3 with gravity "
                         f"[{FX}, 0]: max |rho/rho0 - 1| = {dev:.3e} (tolerance 1e-12)")


def test_transient_poiseuille(make_case):
    sim = Simulation.from_case(poiseuille_case(make_case))
    # start from rest at rho0 (the density the solver should give with g_z = 0, test above)
    sim.F[S.RHO][:] = 1000.0
    results = []
    for t, ref_mid in CHECKS:
        sim.advance(t)
        fl = sim.I[S.KIND] == S.FLUID
        z, u = sim.F[S.Z][fl], sim.F[S.U][fl]
        exact = series(z, sim.t)
        l2 = np.sqrt(np.mean((u - exact) ** 2)) / UMAX
        mid = np.abs(z - L / 2) < 0.5 * DX  # the row at z = L/2 (10 dx)
        umid = u[mid].mean()
        # the check value is at the nominal t; shift it by the overshoot of the last step
        ref = ref_mid + (series(L / 2, sim.t) - series(L / 2, t))
        results.append((t, sim.t, l2, (umid - ref) / UMAX, np.abs(sim.F[S.W][fl]).max() / UMAX))
    for t, t_sim, l2, mid_err, wmax in results:
        print(f"t = {t:.4f} (sim {t_sim:.5f}) s: L2 error {l2:.4f} u_max, mid-channel error {mid_err:+.4f} u_max, "
              f"max |w| {wmax:.1e} u_max")
    for t, t_sim, l2, mid_err, wmax in results:
        assert l2 < 0.03, f"t = {t} s: L2 error of u(z) {l2:.4f} u_max (tolerance 0.03)"
        assert abs(mid_err) < 0.02, f"t = {t} s: u(L/2) off by {mid_err:+.4f} u_max (tolerance 0.02)"
        assert wmax < 0.01, f"t = {t} s: max |w| = {wmax:.2e} u_max (tolerance 0.01)"


def test_transient_poiseuille_modern_no_slip(make_case):
    """The modern scheme (Wendland C2 at h = 1.5 dx, mDBC with the no-slip velocity): its wall is
    the face, so the faces are the plates (fluid [0, L], 20 rows, two either side of L/2). With the
    walls' own zero velocity the Wendland kernel gave a steady u(L/2) 3.4 % high (the no-slip plane
    0.17 dx outside the plates); the mirror holds it within the same 2 % of the paper's test."""
    inner = [[0.0, 0.0], [10 * DX, L]]
    sim = Simulation.from_case(make_case({
        "name": "poiseuille-modern", "scheme": "modern", "dx": DX, "gravity": [FX, 0.0],
        "rho0": 1000.0, "eos": {"c0": 1e-3}, "viscosity": {"model": "laminar", "nu": NU},
        "time": {"end": 1.0, "snapshot_every": 1.0, "probe_every": 1.0},
        "periodic_x": True, "fluid": [{"box": inner}],
        "walls": [{"tank": {"box": inner, "layers": 3, "open_top": False}}]}))
    sim.F[S.RHO][:] = 1000.0
    for t in [c[0] for c in CHECKS]:
        sim.advance(t)
        fl = sim.I[S.KIND] == S.FLUID
        z, u = sim.F[S.Z][fl], sim.F[S.U][fl]
        mid = centre_layers(z, L, DX)                          # the rows at L/2 -+ dx/2
        l2 = np.sqrt(np.mean((u - series(z, sim.t)) ** 2)) / UMAX
        mid_err = (u[mid].mean() - series(z[mid], sim.t).mean()) / UMAX
        print(f"modern, t = {sim.t:.4f} s: L2 error {l2:.4f} u_max, mid-channel error {mid_err:+.4f} u_max")
        assert l2 < 0.03, f"t = {t} s: L2 error of u(z) {l2:.4f} u_max (tolerance 0.03)"
        assert abs(mid_err) < 0.02, f"t = {t} s: u(L/2) off by {mid_err:+.4f} u_max (tolerance 0.02)"


def test_free_slip_plates_leave_a_plug_that_accelerates_freely(make_case):
    """mDBC free slip (`boundary.velocity: free_slip`): the plates exert no shear, so the body
    force accelerates the whole channel as a plug, u = F t exactly (between no-slip plates the
    centre speed at t = 0.225 s is 0.49 F t, the series above). Measured: 4e-9 F t at 0.225 s."""
    inner = [[0.0, 0.0], [10 * DX, L]]
    sim = Simulation.from_case(make_case({
        "name": "plug", "scheme": "modern", "dx": DX, "gravity": [FX, 0.0],
        "boundary": {"model": "mdbc", "velocity": "free_slip"},
        "rho0": 1000.0, "eos": {"c0": 1e-3}, "viscosity": {"model": "laminar", "nu": NU},
        "time": {"end": 1.0, "snapshot_every": 1.0, "probe_every": 1.0},
        "periodic_x": True, "fluid": [{"box": inner}],
        "walls": [{"tank": {"box": inner, "layers": 3, "open_top": False}}]}))
    sim.F[S.RHO][:] = 1000.0
    for t in [c[0] for c in CHECKS[:4]]:
        sim.advance(t)
        fl = sim.I[S.KIND] == S.FLUID
        plug = FX * sim.t
        err = np.abs(sim.F[S.U][fl] - plug).max() / plug
        wmax = np.abs(sim.F[S.W][fl]).max() / plug
        print(f"free slip, t = {sim.t:.4f} s: max |u - F t| {err:.2e} F t, max |w| {wmax:.1e} F t")
        assert err < 1e-3, f"t = {t} s: the plug is sheared by {err:.2e} F t (tolerance 1e-3)"
        assert wmax < 1e-3, f"t = {t} s: max |w| = {wmax:.2e} F t (tolerance 1e-3)"
