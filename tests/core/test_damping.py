"""Damping zones (sphcore.damping): the relaxation of each fluid particle's velocity towards the
zone's target, u <- u_t + (u - u_t) max(0, 1 - dt beta f^2), checked value by value (both
components, or w only), and the case's refusals."""

import numpy as np
import pytest

from sphcore import damping as D
from sphcore import state as S
from sphcore.case import parse_case
from sphcore.solver import Simulation

TANK = """
name: tank
dx: 0.05
time: {end: 0.1, snapshot_every: 0.05, probe_every: 0.01, dt_fixed: 5.0e-4}
fluid:
  - {box: [[0.0, 0.0], [2.0, 0.5]], velocity: [1.0, 0.0]}
walls:
  - tank: {box: [[0.0, 0.0], [2.0, 1.0]], layers: 3, open_top: true}
damping_zones:
  - {name: aft, x: [1.0, 1.5], beta: 10.0, velocity: [0.5, 0.0]}
"""


def _state(x, kind, u, w):
    n = len(x)
    F, I = S.allocate(n)
    F[S.X], F[S.U], F[S.W] = x, u, w
    I[S.KIND] = kind
    return F, I


def test_factor_ramps_quadratically_and_saturates():
    dt, beta = 1e-3, 10.0
    for x, f in ((0.9, 0.0), (1.0, 0.0), (1.25, 0.5), (1.5, 1.0), (3.0, 1.0)):
        assert D.damping_factor(x, 1.0, 1.5, beta, dt) == pytest.approx(1.0 - dt * beta * f * f, abs=1e-15)
    # a zone facing -x: full at x1 < x0
    assert D.damping_factor(0.2, 1.0, 0.5, beta, dt) == pytest.approx(1.0 - dt * beta, abs=1e-15)
    assert D.damping_factor(2.0, 1.0, 1.5, beta, 1.0) == 0.0   # dt beta > 1: clipped at rest


def test_fluid_relaxes_to_the_target_and_nothing_else_moves():
    table = np.array([[1.0, 1.5, 10.0, 0.5, 0.0, 1.0]])
    x = np.array([0.5, 1.25, 1.25, 2.0])
    kind = np.array([S.FLUID, S.FLUID, S.WALL, S.FLUID], dtype=np.int32)
    F, I = _state(x, kind, np.full(4, 2.0), np.full(4, 0.3))
    dt = 1e-2
    D.damp_velocities(F, I, table, dt)
    r = np.array([1.0, 1.0 - dt * 10.0 * 0.25, 1.0, 1.0 - dt * 10.0])
    expected_u = np.where(kind == S.FLUID, 0.5 + 1.5 * r, 2.0)
    expected_w = np.where(kind == S.FLUID, 0.3 * r, 0.3)
    np.testing.assert_allclose(F[S.U], expected_u, rtol=0, atol=1e-15)
    np.testing.assert_allclose(F[S.W], expected_w, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(F[S.X], x)


def test_a_vertical_zone_relaxes_w_and_leaves_u():
    table = D.damping_table(parse_case(TANK.replace("velocity: [0.5, 0.0]}",
                                                    "velocity: [0.5, 0.0], components: vertical}")))
    np.testing.assert_array_equal(table, [[1.0, 1.5, 10.0, 0.5, 0.0, 0.0]])
    x = np.array([0.5, 1.25, 2.0])
    F, I = _state(x, np.full(3, S.FLUID, dtype=np.int32), np.full(3, 2.0), np.full(3, 0.3))
    dt = 1e-2
    D.damp_velocities(F, I, table, dt)
    np.testing.assert_array_equal(F[S.U], 2.0)
    np.testing.assert_allclose(F[S.W], 0.3 * np.array([1.0, 1.0 - dt * 2.5, 1.0 - dt * 10.0]),
                               rtol=0, atol=1e-15)


def test_an_unknown_component_choice_is_refused(refused):
    refused(TANK.replace("velocity: [0.5, 0.0]}", "velocity: [0.5, 0.0], components: horizontal}"),
            "damping_zones[0] (aft).components", "")


def test_a_stream_at_the_target_velocity_is_left_as_it_is():
    table = np.array([[0.0, 1.0, 10.0, 1.0, 0.0, 1.0]])
    F, I = _state(np.linspace(0.0, 2.0, 9), np.full(9, S.FLUID, dtype=np.int32), np.ones(9), np.zeros(9))
    D.damp_velocities(F, I, table, 1e-3)
    np.testing.assert_array_equal(F[S.U], 1.0)
    np.testing.assert_array_equal(F[S.W], 0.0)


def test_simulation_carries_the_table_and_applies_it_each_step():
    sims = {}
    for text in (TANK, TANK[:TANK.index("damping_zones")]):
        sim = Simulation.from_case(parse_case(text))
        sim.advance(1.0, 5)
        sims[len(sim.damping)] = sim
    damped, free = sims[1], sims[0]
    np.testing.assert_array_equal(damped.damping, [[1.0, 1.5, 10.0, 0.5, 0.0, 1.0]])
    assert damped.t == free.t and np.array_equal(damped.I[S.PID], free.I[S.PID])
    fluid = damped.I[S.KIND] == S.FLUID
    x = damped.F[S.X]
    # 5 steps of dt beta = 5e-3 pull u - 0.5 down by about 2.5 % in the full zone (x >= 1.5 m)
    du = damped.F[S.U] - free.F[S.U]
    full = fluid & (x >= 1.5)
    expected = -(free.F[S.U, full] - 0.5) * (1.0 - (1.0 - damped.dt * 10.0) ** 5)
    np.testing.assert_allclose(du[full], expected, rtol=0.2, atol=2e-4)
    # upstream of the ramp the flow only feels the zone through the pressure, within a few h
    assert np.all(np.abs(du[fluid & (x < 0.6)]) < 1e-3)


def test_a_ramp_shorter_than_dx_is_refused(refused):
    refused(TANK.replace("x: [1.0, 1.5]", "x: [1.0, 1.01]"),
                 "damping_zones[0] (aft).x", "shorter than dx")


def test_two_zones_of_one_name_are_refused(refused):
    text = TANK + "  - {name: aft, x: [0.5, 0.0]}\n"
    refused(text, "damping_zones[1] (aft).name", "duplicate name")


def test_a_negative_rate_is_refused(refused):
    refused(TANK.replace("beta: 10.0", "beta: -1.0"),
                 "damping_zones[0] (aft).beta", "")
