"""Open boundaries (sphcore.openbc): the table, the buffers at t = 0, one stage of the step on a few
particles, the refill between chunks, the flux probe on a uniform field, and the bad-input errors."""

import math

import numpy as np
import pytest

from sphcore import openbc as O
from sphcore import state as S
from sphcore.case import parse_case
from sphcore.eos import hydrostatic_density
from sphcore.neighbours import SORTED_F_ROWS, counting_sort, make_grid
from sphcore.probes import line_fluxes
from sphcore.solver import Simulation

DX = 0.02
STREAM = """
name: stream
dx: 0.02
time: {end: 0.1, snapshot_every: 0.05, probe_every: 0.01}
fluid:
  - {box: [[0.0, 0.0], [0.4, 0.1]], velocity: [1.0, 0.0]}
walls:
  - block: {box: [[-0.2, -0.06], [0.6, 0.0]]}
open_boundaries:
  - {name: inlet, kind: inflow, x: 0.0, z: [0.0, 0.1], velocity: [1.0, 0.0], layers: 3}
  - {name: outlet, kind: outflow, x: 0.4, z: [0.0, 0.3], layers: 3}
"""


def test_boundary_table_and_initial_buffers():
    case = parse_case(STREAM)
    table = O.boundary_table(case)
    assert table[0, :8].tolist() == [O.IN, 0.0, 0.0, 0.1, 1.0, 0.0, 3 * DX, 0.1]
    assert np.isnan(table[:, O.B_UMEAN]).all()                  # no mean velocity: a fixed level
    assert table[1, :7].tolist() == [O.OUT, 0.4, 0.0, 0.3, 0.0, 0.0, 3 * DX]
    assert np.isnan(table[1, O.B_LEVEL])                        # no level: extrapolated density
    level = parse_case(STREAM.replace("z: [0.0, 0.3], layers: 3}", "z: [0.0, 0.3], layers: 3, level: 0.1}"))
    assert O.boundary_table(level)[1, O.B_LEVEL] == 0.1
    x, z, kind, index, level = O.initial_buffers(case)
    inflow, outflow = kind == S.INFLOW, kind == S.OUTFLOW
    # inflow: 3 layers and a reserve of 3 more, 5 rows below its level 0.1
    assert inflow.sum() == 6 * 5 and np.allclose(np.unique(x[inflow]), -0.11 + DX * np.arange(6))
    # outflow: its 3 columns, rows below the fluid box's surface (0.1), not its z[1]
    assert outflow.sum() == 3 * 5 and np.allclose(np.unique(x[outflow]), [0.41, 0.43, 0.45])
    assert np.allclose(np.unique(z), 0.01 + DX * np.arange(5))
    assert set(index[inflow]) == {0} and set(index[outflow]) == {1} and np.all(level == 0.1)


# the stream under a lid: the inflow's level above its top row, wall layers on z[1] over its buffer
# and reserve (x in [-0.12, 0])
LIDDED = STREAM.replace("velocity: [1.0, 0.0], layers: 3}", "velocity: [1.0, 0.0], layers: 3, level: 0.15}") \
    .replace("  - block: {box: [[-0.2, -0.06], [0.6, 0.0]]}\n",
             "  - block: {box: [[-0.2, -0.06], [0.6, 0.0]]}\n  - block: {box: [[-0.12, 0.1], [0.0, 0.16]]}\n")


def test_inflow_under_a_lid_has_its_level_above_its_top_row():
    """An inflow `level` above z[1] (a stream under a plate): rows up to z[1], the hydrostatic
    density of the level, and a refill tops up the same rows."""
    case = parse_case(LIDDED)
    assert O.boundary_table(case)[0, O.B_LEVEL] == 0.15
    sim = Simulation.from_case(case)
    inflow = sim.I[S.KIND] == S.INFLOW
    assert np.allclose(np.unique(sim.F[S.Z, inflow]), 0.01 + DX * np.arange(5))
    rho = hydrostatic_density(0.15 - sim.F[S.Z, inflow], 1000.0, sim.prm[S.P_B], 7.0, 9.81)
    assert np.allclose(sim.F[S.RHO, inflow], rho)
    sim.F[S.X, inflow] += 2 * DX                     # the buffer moved by two columns
    x, z, _ = O.new_inflow_particles(sim.F, sim.I, sim.obc, DX)
    assert x.size == 2 * 5 and np.allclose(np.unique(z), 0.01 + DX * np.arange(5))


def test_simulation_ids_counts_and_buffer_values():
    sim = Simulation.from_case(parse_case(STREAM))
    c = sim.counts
    assert (c["fluid"], c["inflow"], c["outflow"]) == (20 * 5, 30, 15)
    assert sorted(sim.I[S.PID]) == list(range(sim.n)) and sim.clock[S.C_NEXT_ID] == sim.n
    inflow = sim.I[S.KIND] == S.INFLOW
    depth = 0.1 - sim.F[S.Z, inflow]
    assert np.allclose(sim.F[S.RHO, inflow], hydrostatic_density(depth, 1000.0, sim.prm[S.P_B], 7.0, 9.81))
    assert np.all(sim.F[S.U, inflow] == 1.0) and np.all(sim.F[S.W, inflow] == 0.0)


def _few(points, kinds, index, u=None, rho=None):
    """Sorted F, I and a grid for a few particles at points (x, z)."""
    n = len(points)
    F, I = S.allocate(n)
    F[S.X], F[S.Z] = np.array(points, dtype=float).T
    F[S.RHO] = 1000.0 if rho is None else rho
    if u is not None:
        F[S.U], F[S.W] = np.array(u, dtype=float).T
    I[S.KIND], I[S.BODY_INDEX], I[S.PID] = kinds, index, np.arange(n)
    h = 1.3 * DX
    g, gi = make_grid(-0.5, 1.0, -0.2, 0.5, h, 0.1 * h, False, False)
    ncell = int(gi[0] * gi[1])
    cell_start = np.zeros(ncell + 1, np.int32)
    counting_sort(F, I, g, gi, cell_start, np.zeros(n, np.int32), np.zeros(n), np.zeros(n, np.int32),
                  SORTED_F_ROWS, 1)
    prm = np.zeros(S.N_PRM)
    prm[S.P_H], prm[S.P_M], prm[S.P_RHO0], prm[S.P_GAMMA], prm[S.P_GZ] = h, 1000.0 * DX * DX, 1000.0, 7.0, -9.81
    prm[S.P_B] = 1000.0 * 20.0 ** 2 / 7.0
    from sphcore.kernels import kernel_alpha
    prm[S.P_KALPHA] = kernel_alpha(0, h)
    iprm = np.zeros(S.N_IPRM, dtype=np.int64)
    return F, I, cell_start, g, gi, prm, iprm


TABLE = np.array([[O.IN, 0.0, 0.0, 0.1, 2.0, 0.5, 0.06, 0.1, np.nan],
                  [O.OUT, 0.4, 0.0, 0.3, 0.0, 0.0, 0.06, np.nan, np.nan]])


def by_pid(F, I):
    order = np.argsort(I[S.PID])
    return F[:, order], I[:, order]


def test_stage_moves_inflow_sets_its_values_and_converts_only_at_the_end_of_a_step():
    # pid 0: inflow 1e-3 m before the line; 1: fluid past the outflow line; 2: fluid above its z[1]
    F, I, cs, g, gi, prm, iprm = _few([(-0.001, 0.05), (0.401, 0.05), (0.401, 0.35)],
                                      [S.INFLOW, S.FLUID, S.FLUID], [0, -1, -1])
    O.open_boundary_stage(F, I, TABLE, cs, g, gi, prm, iprm, 1e-4, False)
    F0, I0 = by_pid(F, I)
    assert F0[S.X, 0] == pytest.approx(-0.001 + 2e-4) and F0[S.Z, 0] == pytest.approx(0.05 + 5e-5)
    assert (F0[S.U, 0], F0[S.W, 0]) == (2.0, 0.5)
    assert F0[S.RHO, 0] == pytest.approx(1000.0 * (1 + 1000.0 * 9.81 * (0.1 - 0.05005) / prm[S.P_B]) ** (1 / 7))
    assert list(I0[S.KIND]) == [S.INFLOW, S.FLUID, S.FLUID]        # mid-step: no conversion
    for _ in range(5):
        O.open_boundary_stage(F, I, TABLE, cs, g, gi, prm, iprm, 1e-4, True)
    F1, I1 = by_pid(F, I)
    assert F1[S.X, 0] == pytest.approx(-0.001 + 12e-4)
    assert list(I1[S.KIND]) == [S.FLUID, S.OUTFLOW, S.FLUID] and list(I1[S.BODY_INDEX]) == [-1, 1, -1]


def test_outflow_particle_takes_the_fluid_values_at_its_mirror_node():
    # one fluid neighbour near the mirror node (0.38, 0.05) of the outflow particle at (0.42, 0.05):
    # the Shepard values are that particle's own
    F, I, cs, g, gi, prm, iprm = _few([(0.385, 0.05), (0.42, 0.05)], [S.FLUID, S.OUTFLOW], [-1, 1],
                                      u=[(0.8, -0.1), (0.0, 0.0)], rho=[1003.0, 1000.0])
    O.open_boundary_stage(F, I, TABLE, cs, g, gi, prm, iprm, 1e-3, False)
    F1, _ = by_pid(F, I)
    assert (F1[S.U, 1], F1[S.W, 1], F1[S.RHO, 1]) == pytest.approx((0.8, -0.1, 1003.0))
    assert (F1[S.X, 1], F1[S.Z, 1]) == pytest.approx((0.42 + 8e-4, 0.05 - 1e-4))
    # with a level the density is hydrostatic below it (the velocity still the mirror's)
    table = TABLE.copy()
    table[1, O.B_LEVEL] = 0.2
    O.open_boundary_stage(F, I, table, cs, g, gi, prm, iprm, 1e-3, False)
    F2, _ = by_pid(F, I)
    depth = 0.2 - F2[S.Z, 1]
    assert F2[S.RHO, 1] == pytest.approx(1000.0 * (1 + 1000.0 * 9.81 * depth / prm[S.P_B]) ** (1 / 7))
    assert F2[S.U, 1] == pytest.approx(0.8)


def test_radiating_outflow_level_follows_the_flux_of_its_buffer():
    # Flather (1976) in transport form: level z_s + (q_b - U H) / (sqrt(g H) + U), q_b = sum u dx^2
    # / (layers dx) the buffer's flux, H = z_s - z[0]; a full buffer, 3 columns of 10 rows (H =
    # 0.2 m), at U passes U H and holds z_s; 10 % faster, it raises its level by 0.1 U H / (c + U)
    table = TABLE.copy()
    table[1, O.B_LEVEL], table[1, O.B_UMEAN] = 0.2, 1.0
    column = [(x, 0.01 + DX * k) for x in (0.41, 0.43, 0.45) for k in range(10)]
    F, I, cs, g, gi, prm, iprm = _few(column, [S.OUTFLOW] * 30, [1] * 30, u=[(1.0, 0.0)] * 30)
    assert O.radiating_levels(F, I, table, prm)[1] == pytest.approx(0.2, abs=1e-15)
    F[S.U] = 1.1
    assert O.radiating_levels(F, I, table, prm)[1] == pytest.approx(0.2 + 0.02 / (math.sqrt(9.81 * 0.2) + 1.0))
    assert np.isnan(O.radiating_levels(F, I, TABLE, prm)).all()      # a fixed level: none
    # the stage: two buffer particles take their mirrors' u (1.1, 1.3), the buffer's flux 0.016
    # m^2/s (two particles, not a full column) sets the level, and their densities are hydrostatic
    # below it (rho0 above)
    F, I, cs, g, gi, prm, iprm = _few([(0.385, 0.05), (0.415, 0.05), (0.385, 0.15), (0.415, 0.15)],
                                      [S.FLUID, S.OUTFLOW, S.FLUID, S.OUTFLOW], [-1, 1, -1, 1],
                                      u=[(1.1, 0.0), (0.0, 0.0), (1.3, 0.0), (0.0, 0.0)])
    O.open_boundary_stage(F, I, table, cs, g, gi, prm, iprm, 1e-3, False)
    F1, _ = by_pid(F, I)
    assert (F1[S.U, 1], F1[S.U, 3]) == pytest.approx((1.1, 1.3))
    level = 0.2 + (2.4 * DX * DX / 0.06 - 0.2) / (math.sqrt(9.81 * 0.2) + 1.0)   # 0.1234 m
    assert O.radiating_levels(F, I, table, prm)[1] == pytest.approx(level)
    for k in (1, 3):
        depth = max(level - F1[S.Z, k], 0.0)
        assert F1[S.RHO, k] == pytest.approx(1000.0 * (1 + 1000.0 * 9.81 * depth / prm[S.P_B]) ** (1 / 7))


def test_wall_beyond_a_line_takes_the_wall_density_at_its_mirror():
    # wall at x = 0.41 beyond the outflow line; its mirror (0.39, -0.01) has one wall inside the
    # domain (0.385, -0.01) within 2h, and a wall beyond the line (0.43) that must not count
    F, I, cs, g, gi, prm, iprm = _few([(0.385, -0.01), (0.41, -0.01), (0.43, -0.01)],
                                      [S.WALL, S.WALL, S.WALL], [-1, -1, -1], rho=[1004.0, 1000.0, 1009.0])
    O.open_boundary_stage(F, I, TABLE, cs, g, gi, prm, iprm, 1e-4, False)
    F1, _ = by_pid(F, I)
    assert F1[S.RHO, 1] == pytest.approx(1004.0) and F1[S.RHO, 0] == 1004.0
    assert O.beyond_line(TABLE, -0.01) == 0 and O.beyond_line(TABLE, 0.2) == -1 and O.beyond_line(TABLE, 0.4) == 1


def test_removal_and_refill_by_hand():
    table = TABLE.copy()
    # outflow: one particle past its buffer end 0.46; inflow: one particle a row (5 rows below
    # 0.1), the last of row z = 0.03 at x_b - 3.5 dx (the reserve reaches x_b - 6 dx: 2 more), the
    # others at x_b - 5.5 dx (none)
    F, I = S.allocate(7)
    F[S.X] = [0.45, 0.47, -5.5 * DX, -3.5 * DX, -5.5 * DX, -5.5 * DX, -5.5 * DX]
    F[S.Z] = [0.05, 0.05, 0.01, 0.03, 0.05, 0.07, 0.09]
    I[S.KIND], I[S.BODY_INDEX] = [S.OUTFLOW] * 2 + [S.INFLOW] * 5, [1, 1] + [0] * 5
    assert list(O.removed_mask(F, I, table)) == [False, True] + [False] * 5
    x, z, ob = O.new_inflow_particles(F, I, table, DX)
    assert list(x) == pytest.approx([-4.5 * DX, -5.5 * DX]) and list(z) == pytest.approx([0.03, 0.03])
    assert list(ob) == [0, 0]
    F[S.X, 3] = -2.0 * DX                                       # inside the 3-layer buffer
    with pytest.raises(O.BufferExhausted, match="reserve ran out"):
        O.new_inflow_particles(F, I, table, DX)
    with pytest.raises(O.BufferExhausted, match="reserve ran out"):   # an empty row
        O.new_inflow_particles(F[:, :4], I[:, :4], table, DX)
    # half the reserve (0.06 m) at |u| = sqrt(2^2 + 0.5^2) and dt = 1e-4: 145 steps
    assert O.refill_interval(table, 1e-4, DX) == int(0.03 / (math.hypot(2.0, 0.5) * 1e-4))
    assert O.refill_interval(table, 0.0, DX) == 1


def test_refill_gives_new_ids_and_keeps_the_count_of_a_full_reserve():
    sim = Simulation.from_case(parse_case(STREAM))
    n0, inflow0 = sim.n, sim.counts["inflow"]
    sim.F[S.X, sim.I[S.KIND] == S.INFLOW] += 1.5 * DX             # one column and a half forward
    sim.F[S.X, sim.I[S.KIND] == S.OUTFLOW] += 0.05                 # two columns past the buffer end
    O.refill(sim)
    assert sim.counts["inflow"] == inflow0 + 5 and sim.counts["outflow"] == 15 - 10
    new = np.sort(sim.I[S.PID])[-5:]
    assert list(new) == list(range(n0, n0 + 5)) and sim.clock[S.C_NEXT_ID] == n0 + 5
    assert len(set(sim.I[S.PID])) == sim.n


def test_flux_of_a_uniform_stream_on_the_lattice_is_exact():
    # 7 columns of 12 rows (H = 0.24 m) at u = 0.7: Q = u H at any line
    x, z = np.meshgrid(0.01 + DX * np.arange(7), 0.01 + DX * np.arange(12))
    F, I = S.allocate(x.size)
    F[S.X], F[S.Z], F[S.U], F[S.RHO] = x.ravel(), z.ravel(), 0.7, 1000.0
    q = line_fluxes(np.array([0.05, 0.061, 0.0799]), 0.0, 1.0, DX, F, I, 1000.0 * DX * DX)
    assert q == pytest.approx(0.7 * 0.24, rel=1e-12)
    assert line_fluxes(np.array([0.05]), 0.0, 0.1, DX, F, I, 0.4)[0] == pytest.approx(0.7 * 0.1, rel=1e-12)


def test_inflow_that_overlaps_a_wall_is_refused(refused):
    text = STREAM.replace("[[-0.2, -0.06], [0.6, 0.0]]", "[[-0.2, -0.06], [0.6, 0.02]]")
    refused(text, "open_boundaries[0] (inlet).z", "overlaps walls[0].block")


def test_buffer_that_overlaps_another_is_refused(refused):
    text = STREAM.replace("{box: [[0.0, 0.0], [0.4, 0.1]], velocity: [1.0, 0.0]}",
                          "{box: [[0.0, 0.0], [0.1, 0.1]], velocity: [1.0, 0.0]}")
    text = text.replace("kind: outflow, x: 0.4,", "kind: outflow, x: 0.1,") + \
        "  - {name: outlet2, kind: outflow, x: 0.14, z: [0.0, 0.3], layers: 3}\n"
    refused(text, "open_boundaries[2] (outlet2).x",
                 "overlaps the buffer of open_boundaries[1] (outlet)")


def test_outflow_upstream_of_its_inflow_is_refused(refused):
    text = STREAM.replace("{box: [[0.0, 0.0], [0.4, 0.1]], velocity: [1.0, 0.0]}",
                          "{box: [[0.2, 0.0], [0.4, 0.1]], velocity: [1.0, 0.0]}")
    text = text.replace("kind: inflow, x: 0.0,", "kind: inflow, x: 0.2,").replace(
        "kind: outflow, x: 0.4,", "kind: outflow, x: -0.1,")
    refused(text, "open_boundaries[1] (outlet).x", "lies upstream of the inflow")


def test_zero_layers_are_refused(refused):
    text = STREAM.replace("velocity: [1.0, 0.0], layers: 3}", "velocity: [1.0, 0.0], layers: 0}")
    refused(text, "open_boundaries[0] (inlet).layers", "must be an integer >= 1")


def test_too_few_layers_for_the_kernel_support_are_refused(refused):
    text = STREAM.replace("velocity: [1.0, 0.0], layers: 3}", "velocity: [1.0, 0.0], layers: 2}")
    refused(text, "open_boundaries[0] (inlet).layers", "kernel support")


def test_outflow_level_outside_its_z_range_is_refused(refused):
    text = STREAM.replace("z: [0.0, 0.3], layers: 3}", "z: [0.0, 0.3], layers: 3, level: 0.5}")
    refused(text, "open_boundaries[1] (outlet).level", "outside its z range")


def test_inflow_level_below_its_top_row_is_refused(refused):
    text = STREAM.replace("velocity: [1.0, 0.0], layers: 3}", "velocity: [1.0, 0.0], layers: 3, level: 0.05}")
    refused(text, "open_boundaries[0] (inlet).level", "below its z[1]")


def test_inflow_velocity_out_of_the_domain_is_refused(refused):
    text = STREAM.replace("velocity: [1.0, 0.0], layers: 3}", "velocity: [-1.0, 0.0], layers: 3}")
    refused(text, "open_boundaries[0] (inlet).velocity", "points out of the domain")


def test_radiating_outflow_without_a_level_is_refused(refused):
    text = STREAM.replace("z: [0.0, 0.3], layers: 3}", "z: [0.0, 0.3], layers: 3, mean_velocity: 1.0}")
    refused(text, "open_boundaries[1] (outlet).mean_velocity", "needs a level")


def test_radiating_outflow_with_a_negative_mean_velocity_is_refused(refused):
    text = STREAM.replace("z: [0.0, 0.3], layers: 3}", "z: [0.0, 0.3], layers: 3, level: 0.1, "
                          "mean_velocity: -1.0}")
    refused(text, "open_boundaries[1] (outlet).mean_velocity", "points into the domain")


@pytest.mark.parametrize("lid, uncovered", [(None, "-0.12"), ("[[-0.06, 0.1], [0.0, 0.16]]", "-0.12"),
                                            ("[[-0.12, 0.1], [-0.02, 0.16]]", "-0.02"),
                                            ("[[-0.12, 0.12], [0.0, 0.16]]", "-0.12")])
def test_inflow_under_a_lid_without_a_whole_lid_is_refused(refused, lid, uncovered):
    """No lid, one over part of the buffer and reserve, or one off z[1] (a gap of a dx)."""
    text = LIDDED.replace("[[-0.12, 0.1], [0.0, 0.16]]", lid) if lid else \
        LIDDED.replace("  - block: {box: [[-0.12, 0.1], [0.0, 0.16]]}\n", "")
    refused(text, "open_boundaries[0] (inlet).level", f"uncovered from x = {uncovered}")
