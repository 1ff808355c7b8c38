"""A belt: a block whose particles carry a velocity and stay put (`walls: - block: {velocity}`).

Transient Couette flow (Morris, Fox & Zhu 1997, section 5.1) with the moving plate as a belt
instead of a moving body: plate z = 0 fixed (a tank's bottom), plate z = L = 1 mm three rows of a
block at V0 = 2.5e-5 m/s (its first row on z = L), periodic in x, nu = 1e-6, laminar viscosity,
dx = L/20, c0 = 1e-3 m/s, as config/verification/couette.yaml. The series is exact; the
tolerances are the verification suite's for the moving-body plate (L2 error of u(z) 3 % of V0,
mid-channel 2 %): the fluid sees the same velocity field of the plate, so a belt must do as well.
A belt that carries no velocity leaves the channel at rest (L2 error 1/sqrt(3) = 58 % of V0 at
steady state); one that moved its particles would carry them out of the period.
"""

import numpy as np

from sphcore import state as S
from sphcore.solver import Simulation
from sphcore.study.verification import couette_series
from sphcore.study.verification.channels import centre_layers

L, NU, V0, DX = 1e-3, 1e-6, 2.5e-5, 5e-5
LX = 10 * DX
CHECK_TIMES = (0.0225, 0.1125, 1.0125)


def belt_couette(make_case, velocity=(V0, 0.0)):
    inner = [[0.0, 0.5 * DX], [LX, L - 0.5 * DX]]
    return make_case({
        "name": "couette-belt", "dx": DX, "gravity": [0.0, 0.0], "rho0": 1000.0, "eos": {"c0": 1e-3},
        "viscosity": {"model": "laminar", "nu": NU}, "density_filter": {"model": "none"},
        "time": {"end": 1.0125, "snapshot_every": 1.0, "probe_every": 1.0},
        "periodic_x": True, "domain": [[0.0, 0.5 * DX], [LX, L - 0.5 * DX]], "fluid": [{"box": inner}],
        "walls": [{"tank": {"box": inner, "layers": 3, "open_top": True}},
                  {"block": {"box": [[0.0, L - 0.5 * DX], [LX, L + 2.5 * DX]],
                             "velocity": list(velocity)}}]})


def test_belt_particles_carry_the_velocity_and_do_not_move(make_case):
    sim = Simulation.from_case(belt_couette(make_case))
    belt = sim.I[S.KIND] == S.WALL
    belt &= sim.F[S.Z] > L - 0.75 * DX
    assert belt.sum() == 30, f"{belt.sum()} belt particles (3 rows of 10 expected)"
    ids = np.sort(sim.I[S.PID][belt])
    x0 = {int(p): (x, z) for p, x, z in zip(sim.I[S.PID][belt], sim.F[S.X][belt], sim.F[S.Z][belt])}
    sim.advance(0.01)
    belt = np.isin(sim.I[S.PID], ids)
    assert np.all(sim.F[S.U][belt] == V0) and np.all(sim.F[S.W][belt] == 0.0), \
        f"belt u {sim.F[S.U][belt].min():.3e} .. {sim.F[S.U][belt].max():.3e} (expected {V0:g})"
    moved = max(abs(x - x0[int(p)][0]) + abs(z - x0[int(p)][1])
                for p, x, z in zip(sim.I[S.PID][belt], sim.F[S.X][belt], sim.F[S.Z][belt]))
    assert moved == 0.0, f"a belt particle moved by {moved:.3e} m"


def test_couette_flow_under_a_belt_follows_the_series(make_case):
    sim = Simulation.from_case(belt_couette(make_case))
    sim.F[S.RHO][:] = 1000.0
    for t in CHECK_TIMES:
        sim.advance(t)
        fl = sim.I[S.KIND] == S.FLUID
        z, u = sim.F[S.Z][fl], sim.F[S.U][fl]
        exact = couette_series(z, sim.t, L, NU, V0)
        l2 = np.sqrt(np.mean((u - exact) ** 2)) / V0
        mid = centre_layers(z, L, DX)
        mid_err = (u[mid].mean() - exact[mid].mean()) / V0
        print(f"belt Couette, t = {sim.t:.4f} s: L2 error {l2:.4f} V0, mid-channel {mid_err:+.4f} V0")
        assert l2 < 0.03, f"t = {t} s: L2 error of u(z) {l2:.4f} V0 (tolerance 0.03)"
        assert abs(mid_err) < 0.02, f"t = {t} s: u(L/2) off by {mid_err:+.4f} V0 (tolerance 0.02)"
