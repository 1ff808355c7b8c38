"""Initial conditions beyond boxes: a cosine free surface and a background pressure."""

import numpy as np

from sphcore import state as S
from sphcore.case import parse_case
from sphcore.solver import Simulation

WAVE = """
name: slosh
dx: 0.02
time: {end: 0.1, snapshot_every: 0.1, probe_every: 0.1}
fluid:
  - box: [[0.0, 0.0], [1.0, 0.5]]
    wave: {amplitude: 0.05, wavelength: 2.0}
walls:
  - tank: {box: [[0.0, 0.0], [1.0, 0.8]]}
"""


def test_cosine_surface_fills_below_the_wave():
    sim = Simulation.from_case(parse_case(WAVE))
    fl = sim.I[S.KIND] == S.FLUID
    x, z = sim.F[S.X][fl], sim.F[S.Z][fl]
    eta = 0.5 + 0.05 * np.cos(np.pi * x)
    assert np.all(z < eta) and np.all(z > eta - 1.0)
    # the top particle of each column lies within dx below the surface
    for xc in np.unique(x):
        top = z[x == xc].max()
        assert 0.0 < 0.5 + 0.05 * np.cos(np.pi * xc) - top <= 0.02 + 1e-12
    # hydrostatic density from the local surface: the left column (crest) is denser at the bed
    left, right = fl & (sim.F[S.X] < 0.02), fl & (sim.F[S.X] > 0.98)
    bed = sim.F[S.Z] < 0.02
    assert sim.F[S.RHO][left & bed].mean() > sim.F[S.RHO][right & bed].mean()


def test_background_pressure_enters_the_eos():
    text = WAVE.replace("name: slosh", "name: pb\neos: {c0: 20.0, background_pressure: 5000.0}")
    sim = Simulation.from_case(parse_case(text))
    from sphcore.forces import update_eos
    update_eos(sim.F, sim.prm)
    rho = sim.F[S.RHO]
    b = 20.0 ** 2 * 1000.0 / 7.0
    expected = (b * ((rho / 1000.0) ** 7 - 1.0) + 5000.0) / rho ** 2
    assert np.allclose(sim.F[S.PRHO2], expected, rtol=1e-12)
