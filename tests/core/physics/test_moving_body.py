"""A body with prescribed motion (sphcore.motion) pushes fluid: a vertical piston, 3 particle
layers thick, starts at the left wall of a 1.6 m tank of still water 0.3 m deep (dx = 0.02)
and is towed in +x at V = 0.2 m/s after a 0.2 s cosine ramp.

Checks:
- kinematics: every body particle is at x_ref + d(t), z_ref, with velocity V s(t), where
  d(t) = V [t/2 - t_r/(2 pi) sin(pi t / t_r)] during the ramp and V (t - t_r/2) after it
  (written out here independently of sphcore.motion), to round-off, at every sample.
- the fluid just ahead moves with the piston. Long-wave (shallow-water) theory for a piston
  moving at V into water at rest: a simple wave runs ahead at ~sqrt(g h) = 1.7 m/s and the water
  between it and the piston moves uniformly at u = V (mass conservation at the impermeable face),
  its depth raised to h1 with sqrt(h1) = sqrt(h0) + V / (2 sqrt(g)). So the mean u of the fluid in
  a 0.1 m (5 dx) slab ahead of the face is V once the ramp's transient has passed (t >= 0.4 s; the
  far wall's reflection returns only after ~1.8 s). Tolerance: time average within 2 % of V, each
  sample within 5 % (SPH velocity noise over the ~70 particles of the slab, measured <= 2.1 %).
  A body that leaks fluid, or is moved by a wrong d(t), is off by far more.
- the force probe's x force on the piston, time-averaged, is the hydrostatic thrust of the raised
  water ahead, rho0 g h1^2 / 2 (the dry side pushes nothing), within 5 % (measured ~1 %).
"""

import math

import numpy as np
import pytest

from sphcore import state as S
from sphcore.geometry import build_particles
from sphcore.probes import body_forces
from sphcore.solver import Simulation

DX, H0, V, TR, LX, G = 0.02, 0.3, 0.2, 0.2, 1.6, 9.81
THICK = 3 * DX
T_END, T_STEADY, EVERY = 0.6, 0.4, 0.02


def displacement(t):
    if t < TR:
        return V * (0.5 * t - TR / (2.0 * math.pi) * math.sin(math.pi * t / TR))
    return V * (t - 0.5 * TR)


def speed(t):
    return V * (0.5 * (1.0 - math.cos(math.pi * t / TR)) if t < TR else 1.0)


@pytest.fixture(scope="module")
def piston(make_case):
    case = make_case({
        "name": "piston", "dx": DX, "viscosity": {"model": "laminar_sps"},
        "density_filter": {"model": "mls", "every": 30},
        "time": {"end": T_END, "snapshot_every": 0.1, "probe_every": EVERY},
        "fluid": [{"box": [[0.0, 0.0], [LX, H0]]}],
        "walls": [{"tank": {"box": [[0.0, 0.0], [LX, 0.5]], "layers": 3}}],
        "bodies": [{"name": "piston", "box": [[0.0, 0.0], [THICK, 0.45]], "layers": 3,
                    "motion": {"velocity": [V, 0.0], "ramp": TR}}],
        "probes": [{"name": "thrust", "kind": "force", "body": "piston"}]})
    p0 = build_particles(case)
    sim = Simulation.from_case(case)
    rows = []
    for k in range(1, round(T_END / EVERY) + 1):
        sim.advance(k * EVERY)
        t = sim.t
        pid = sim.I[S.PID]
        body = sim.I[S.KIND] == S.BODY
        d = displacement(t)
        pos_err = max(np.max(np.abs(sim.F[S.X][body] - (p0.x[pid[body]] + d))),
                      np.max(np.abs(sim.F[S.Z][body] - p0.z[pid[body]])))
        vel_err = max(np.max(np.abs(sim.F[S.U][body] - speed(t))), np.max(np.abs(sim.F[S.W][body])))
        face = THICK + d
        fl = sim.I[S.KIND] == S.FLUID
        slab = fl & (sim.F[S.X] > face) & (sim.F[S.X] < face + 0.1)
        fx = body_forces(sim.F, sim.I, 1, sim.prm[S.P_M])[0, 0]
        rows.append((t, pos_err, vel_err, sim.F[S.U][slab].mean(), slab.sum(), fx))
    return np.array(rows)


def test_body_follows_prescribed_motion(piston):
    pos, vel = piston[:, 1].max(), piston[:, 2].max()
    print(f"body: max |x - (x_ref + d(t))| = {pos:.2e} m, max |u - V s(t)| = {vel:.2e} m/s over {len(piston)} samples")
    assert pos <= 1e-12, f"body particle off its prescribed position by {pos:.2e} m (tolerance 1e-12)"
    assert vel <= 1e-12, f"body particle velocity off V s(t) by {vel:.2e} m/s (tolerance 1e-12)"


def test_fluid_ahead_moves_with_the_piston(piston):
    steady = piston[:, 0] >= T_STEADY - 1e-9
    ratio = piston[steady, 3] / V
    print(f"mean u ahead / V at t >= {T_STEADY}: {ratio} (mean {ratio.mean():.4f}, ~{piston[steady, 4].mean():.0f} particles)")
    assert abs(ratio.mean() - 1.0) < 0.02, f"time-averaged u ahead / V = {ratio.mean():.4f} (tolerance 2 %)"
    assert np.all(np.abs(ratio - 1.0) < 0.05), f"u ahead / V = {ratio} (tolerance 5 % per sample)"


def test_piston_thrust(piston):
    steady = piston[:, 0] >= T_STEADY - 1e-9
    h1 = (math.sqrt(H0) + V / (2.0 * math.sqrt(G))) ** 2
    ref = 0.5 * 1000.0 * G * h1 ** 2
    fx = -piston[steady, 5].mean()  # the fluid pushes the piston in -x
    print(f"piston thrust {fx:.1f} N/m, long-wave theory rho0 g h1^2 / 2 = {ref:.1f} N/m (h1 = {h1:.4f} m), "
          f"error {fx / ref - 1:+.4f}")
    assert abs(fx / ref - 1.0) < 0.05, f"thrust {fx:.1f} N/m vs {ref:.1f} N/m (tolerance 5 %)"
