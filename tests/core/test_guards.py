"""Blow-up checks (sphcore.guards): first_bad_particle on hand-made states, and the one-line
diagnosis of Guard.check (which particle, where, when) on a small case."""

from types import SimpleNamespace

import numpy as np
import pytest

from sphcore import state as S
from sphcore.case import parse_case
from sphcore.guards import (BAD_DENSITY, BAD_DOMAIN, BAD_NONE, BAD_NONFINITE, BAD_WALL, Guard,
                            first_bad_particle, wall_regions)

DOMAIN = np.array([0.0, 1.0, 0.0, 1.0])          # xmin, xmax, zmin, zmax
WALLS = np.array([[0.4, 0.6, 0.0, 0.2]])         # one forbidden box
RHO0, BAND = 1000.0, 0.1


def sound_state():
    """Three fluid particles inside the domain, clear of the box, densities within the band, and a
    wall particle inside the box with a density far outside it (walls are not checked)."""
    F, I = S.allocate(4)
    I[S.KIND] = [S.FLUID, S.FLUID, S.FLUID, S.WALL]
    F[S.X] = [0.1, 0.4, 0.9, 0.5]
    F[S.Z] = [0.1, 0.1, 0.9, 0.1]                # particle 1 on the box's face: not inside
    F[S.RHO] = [1000.0, 1099.0, 901.0, 1500.0]
    return F, I


def check(F, I):
    reason, column = first_bad_particle(F, I, DOMAIN, WALLS, RHO0, BAND)
    return int(reason), int(column)


def test_sound_state_passes():
    assert check(*sound_state()) == (BAD_NONE, -1)


@pytest.mark.parametrize("row", [S.X, S.Z, S.U, S.W, S.RHO])
@pytest.mark.parametrize("value", [np.nan, np.inf, -np.inf])
def test_non_finite_values_are_found(row, value):
    F, I = sound_state()
    F[row, 2] = value
    assert check(F, I) == (BAD_NONFINITE, 2)


def test_non_finite_wall_particle_is_found_too():
    F, I = sound_state()
    F[S.U, 3] = np.nan
    assert check(F, I) == (BAD_NONFINITE, 3)


@pytest.mark.parametrize("x, z", [(1.01, 0.5), (-0.01, 0.5), (0.5, 1.2), (0.7, -1e-6)])
def test_fluid_out_of_the_domain(x, z):
    F, I = sound_state()
    F[S.X, 2], F[S.Z, 2] = x, z
    assert check(F, I) == (BAD_DOMAIN, 2)


def test_boundary_particles_may_leave_the_domain():
    F, I = sound_state()
    F[S.X, 3] = 5.0
    assert check(F, I) == (BAD_NONE, -1)


def test_fluid_inside_a_wall_box():
    F, I = sound_state()
    F[S.X, 1] = 0.41
    assert check(F, I) == (BAD_WALL, 1)


@pytest.mark.parametrize("rho", [1100.5, 899.5])
def test_density_outside_the_band(rho):
    F, I = sound_state()
    F[S.RHO, 0] = rho
    assert check(F, I) == (BAD_DENSITY, 0)


def test_the_first_bad_column_is_reported():
    F, I = sound_state()
    F[S.RHO, 2] = 2000.0
    F[S.X, 1] = 0.5           # inside the box, an earlier column
    assert check(F, I) == (BAD_WALL, 1)


# ---------------------------------------------------------------------------- Guard
CASE = """
name: guard-test
dx: 0.02
time: {end: 1.0, snapshot_every: 0.1, probe_every: 0.01}
checks: {density_band: 0.05, dt_min_ratio: 0.01}
fluid:
  - box: [[0.0, 0.0], [0.4, 0.3]]
walls:
  - tank: {box: [[0.0, 0.0], [1.0, 0.6]], layers: 3}
  - block: {box: [[0.6, 0.0], [0.8, 0.1]]}
"""


def fake_sim(t=0.25, step=40):
    """What Guard reads of a Simulation: case, F, I, prm, t, step, clock. Two fluid particles
    (PID 17 and 42: the diagnosis names the PID, not the column) and a wall particle."""
    F, I = S.allocate(3)
    I[S.KIND] = [S.FLUID, S.FLUID, S.WALL]
    I[S.PID] = [17, 42, 3]
    F[S.X] = [0.1, 0.3, -0.03]
    F[S.Z] = [0.1, 0.2, 0.1]
    F[S.RHO] = RHO0
    prm = np.zeros(S.N_PRM)
    prm[S.P_RHO0] = RHO0
    clock = np.zeros(S.N_CLOCK)
    clock[S.C_DT], clock[S.C_DT_FIRST] = 1e-4, 1e-4
    return SimpleNamespace(case=parse_case(CASE), F=F, I=I, prm=prm, t=t, step=step, clock=clock)


def test_wall_regions_are_the_layers_and_blocks_shrunk_by_half_dx():
    regions = wall_regions(parse_case(CASE))
    assert regions.shape == (len(parse_case(CASE).walls[0].wall_boxes(0.02)) + 1, 4)
    assert regions[-1] == pytest.approx([0.61, 0.79, 0.01, 0.09])   # the block
    bottom = regions[0]                                              # under the left wall
    assert bottom == pytest.approx([-0.05, -0.01, -0.05, -0.01])


def test_guard_passes_a_sound_state():
    assert Guard(fake_sim()).check() is None


@pytest.mark.parametrize("edit, what", [
    ({(S.RHO, 1): 1060.0}, "density 1060 kg/m^3 outside rho0 (1 +- 0.05)"),
    ({(S.X, 1): 0.7, (S.Z, 1): 0.05}, "fluid particle passed into a wall"),    # in the block
    ({(S.Z, 1): -0.03}, "fluid particle passed into a wall"),                  # in the bottom
    ({(S.X, 1): 50.0}, "fluid particle left the domain"),
    ({(S.W, 1): np.nan}, "non-finite position, velocity or density"),
])
def test_guard_names_the_particle_and_the_time(edit, what):
    sim = fake_sim(t=0.25, step=40)
    for (row, col), v in edit.items():
        sim.F[row, col] = v
    msg = Guard(sim).check()
    assert msg is not None and msg.startswith(what), msg
    assert "particle 42 at x = " in msg and "at t = 0.25 s, step 40" in msg
    assert "\n" not in msg


def test_guard_dt_collapse():
    sim = fake_sim(t=0.5, step=100)
    guard = Guard(sim)
    sim.clock[S.C_DT] = 0.011 * 1e-4                # above dt_min_ratio = 0.01 of the first dt
    assert guard.check() is None
    sim.clock[S.C_DT] = 0.009 * 1e-4
    msg = guard.check()
    assert msg == "time step collapsed: dt = 9.000e-07 s < 0.01 x the first dt 1.000e-04 s " \
                  "at t = 0.5 s, step 100"
    sim.step = 0                                     # before the first step dt is not judged
    assert guard.check() is None
