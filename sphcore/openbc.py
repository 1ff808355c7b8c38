"""Open boundaries: inflow and outflow buffers (Tafuni et al. 2018, CMAME 342:604, "A versatile
algorithm for the treatment of open boundary conditions in SPH"; free surfaces as Verbrugghe et
al. 2019), on vertical lines x = x_b with the flow in +x.

- Inflow: buffer particles (kind INFLOW) fill `layers` lattice columns upstream of x_b, plus a
  reserve of as many columns again behind them, rows from z[0] to z[1]. They move at the
  prescribed velocity, with the hydrostatic density below the inflow's level z_s (its `level`,
  by default z[1]: a stream with a free surface), rho = rho0 [1 + rho0 g (z_s - z) / B]^(1/gamma),
  and become fluid when they cross x_b. A level above z[1] is a stream under a lid (a plate on
  top of the buffer) whose pressure at the lid is rho0 g (z_s - z[1]).
- Outflow: a fluid particle that crosses x_b becomes an outflow buffer particle (kind OUTFLOW).
  It takes the velocity of the fluid at its mirror node (2 x_b - x, z), by the Shepard
  interpolation sum_j V_j f_j W / sum_j V_j W over fluid neighbours (zeroth-order extrapolation,
  a zero normal gradient as Tafuni et al. 2018), and moves with it. Its density is hydrostatic
  below the outflow's `level` where one is given: a subcritical stream (U < sqrt(g H)) needs one
  condition from downstream, and with velocity and density both extrapolated none is imposed and
  the level drifts (measured: a uniform stream at Froude number 0.45 drained by 1 dx over three
  flow-through times, its count falling 9 %). Without a level (a supercritical stream, whose
  outflow must impose nothing) the density is extrapolated too. Particles past the buffer
  (x > x_b + layers dx) are removed.
- A fixed level reflects a long wave that reaches it (the water behind a transom sloshes between
  the step and the outflow for as long as a run lasts). With a `mean_velocity` U as well, the
  outflow radiates: its level is z_s + (q_b - U H) / (sqrt(g H) + U), H = z_s - z[0], q_b the
  volume flux its buffer carries out, sum_b u_b dx^2 / (layers dx) (each buffer particle stands
  for a lattice cell dx^2, as the inflow's do; those past the buffer's end wait for the refill
  and do not count). This is the characteristic condition of Flather
  (1976, Mem. Soc. R. Sci. Liege 10:141) in transport form: a long wave of elevation eta
  carries u' = eta sqrt(g / H), so in a current U its flux is q' = H u' + U eta =
  (sqrt(g H) + U) eta, and the level the outflow holds is the wave's own: the wave leaves. In
  the mean the outflow passes U H, the flux of a stream U over H: the form in u' alone
  (level z_s + sqrt(H / g) (u_b - U)) would pass U times the buffer's depth, which a wave train
  at the outflow raises or lowers (measured in the flume: docs/verification.md).
- Walls: a wall particle gathers its dynamic-boundary density over the buffer particles too
  (`forces.interact`), so that the fluid that crosses an outflow line does not vanish from the
  support of the walls beside it (which would compress them without end). A wall particle beyond
  an open boundary's line (x < x_b of an inflow, x >= x_b of an outflow), where buffer particles
  appear and vanish, instead takes the Shepard density of the walls at its mirror node inside the
  domain (zero gradient, as the buffers). With mDBC the ghost nodes set every wall's density after.
- In the step (`open_boundary_stage`, after the predictor and after the corrector, as the bodies'
  motion; with the leapfrog after its drift, by dt, and after its kick, by 0): the buffer
  particles' motion and values, the walls beyond the lines, and at the end of the step the
  conversions (inflow -> fluid, fluid -> outflow), each particle written by its own thread only.
- Between chunks (`refill`, at steps decided by the state alone, so that chunking never changes
  the result): outflow particles past their buffer are removed and each inflow row is topped up
  on the dx lattice behind its last particle, with new ids from the clock's id counter (an id is
  never reused). The storage is resized there only, never inside the jitted step. The next refill
  is due after the number of steps in which the inflow moves half its reserve at the current dt.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from . import state as S
from .case.checks import INFLOW_RESERVE_FACTOR
from .eos import hydrostatic_density
from .geometry import lattice_axis
from .kernels import kernel_w
from .neighbours import N_SEGMENTS, cell_xz, segment, separation

# columns of the open-boundary table: kind (0 inflow, 1 outflow), x_b, z range, inflow velocity,
# buffer depth layers * dx, level of the hydrostatic density (its `level`; without one an
# inflow's z[1], an outflow's NaN: extrapolated), an outflow's mean_velocity (NaN: a fixed level)
B_KIND, B_X, B_ZLO, B_ZHI, B_U, B_W, B_DEPTH, B_LEVEL, B_UMEAN = range(9)
N_B_COLS = 9
IN, OUT = 0, 1


class BufferExhausted(RuntimeError):
    """An inflow's reserve ran out between two refills (one line)."""


def boundary_table(case) -> np.ndarray:
    """float64 (n_boundaries, N_B_COLS) of the case's open boundaries (zero rows: none)."""
    out = np.zeros((len(case.open_boundaries), N_B_COLS))
    for k, b in enumerate(case.open_boundaries):
        level = b.level if b.level is not None else (b.z[1] if b.kind == "inflow" else np.nan)
        u_mean = b.mean_velocity if b.mean_velocity is not None else np.nan
        out[k] = (IN if b.kind == "inflow" else OUT, b.x, b.z[0], b.z[1], b.velocity[0],
                  b.velocity[1], b.layers * case.dx, level, u_mean)
    return out


def initial_buffers(case):
    """(x, z, kind, boundary index, level of the hydrostatic density) of the buffer particles at
    t = 0.

    An inflow fills its buffer and reserve, lattice rows below its z[1]; an outflow its buffer,
    rows below the initial surface of the fluid box that reaches x_b (none if no box does), column
    by column, rows in z, x fastest as in geometry.lattice_fill.
    """
    dx, parts = case.dx, []
    for k, b in enumerate(case.open_boundaries):
        t = b.layers * dx
        if b.kind == "inflow":
            xs = b.x - INFLOW_RESERVE_FACTOR * t + (np.arange(INFLOW_RESERVE_FACTOR * b.layers) + 0.5) * dx
            top = b.z[1]
        else:
            xs = b.x + (np.arange(b.layers) + 0.5) * dx
            tops = [float(f.surface(np.array([b.x]))[0]) for f in case.fluid
                    if f.box[1][0] >= b.x - dx * (1.0 + 1e-9) and f.box[0][0] < b.x]
            top = min(max(tops), b.z[1]) if tops else b.z[0]
        zs = lattice_axis(b.z[0], top, dx)
        z, x = np.meshgrid(zs, xs, indexing="ij")
        kind = S.INFLOW if b.kind == "inflow" else S.OUTFLOW
        level = top if b.level is None else b.level
        parts.append((x.ravel(), z.ravel(), np.full(x.size, kind), np.full(x.size, k),
                      np.full(x.size, level)))
    if not parts:
        e = np.empty(0)
        return e, e, np.empty(0, np.int32), np.empty(0, np.int32), e
    return tuple(np.concatenate(p) for p in zip(*parts))


@njit(cache=True, inline="always")
def inflow_density(z, level, rho0, b, gamma, g):
    """Hydrostatic density below a buffer's level (rho0 above it)."""
    return hydrostatic_density(max(level - z, 0.0), rho0, b, gamma, g)


@njit(cache=True, inline="always")
def _mirror_sums(xp, zp, F, I, cell_start, g, gi, prm, iprm):
    """(sum V W, sum V W u, sum V W w, sum V W rho) over fluid neighbours of the point."""
    h, m, kalpha, kernel = prm[S.P_H], prm[S.P_M], prm[S.P_KALPHA], iprm[S.Q_KERNEL]
    h2x4 = 4.0 * h * h
    kind, x, z = I[S.KIND], F[S.X], F[S.Z]
    cx, cz = cell_xz(xp, zp, g, gi)
    den = su = sw = sr = 0.0
    for seg in range(N_SEGMENTS):
        j0, j1, sx, sz = segment(seg, cx, cz, cell_start, g, gi)
        for j in range(j0, j1):
            r2 = separation(xp, zp, x[j], z[j], sx, sz)[2]
            if kind[j] == S.FLUID and r2 < h2x4:
                rho = F[S.RHO, j]
                vw = m / rho * kernel_w(kernel, math.sqrt(r2), h, kalpha)
                den += vw
                su += vw * F[S.U, j]
                sw += vw * F[S.W, j]
                sr += vw * rho
    return den, su, sw, sr


@njit(cache=True, inline="always")
def beyond_line(table, x):
    """Index of the open boundary whose outside (x < x_b of an inflow, x >= x_b of an outflow)
    holds x, or -1."""
    for ob in range(table.shape[0]):
        if (table[ob, B_KIND] == IN and x < table[ob, B_X]) or \
                (table[ob, B_KIND] == OUT and x >= table[ob, B_X]):
            return ob
    return -1


@njit(cache=True, inline="always")
def _mirror_wall_density(xp, zp, table, F, I, cell_start, g, gi, prm, iprm):
    """Shepard density sum V W rho / sum V W of the wall particles inside the domain (beyond no
    line) around the point; NaN with none."""
    h, m, kalpha, kernel = prm[S.P_H], prm[S.P_M], prm[S.P_KALPHA], iprm[S.Q_KERNEL]
    h2x4 = 4.0 * h * h
    kind, x, z = I[S.KIND], F[S.X], F[S.Z]
    cx, cz = cell_xz(xp, zp, g, gi)
    den = sr = 0.0
    for seg in range(N_SEGMENTS):
        j0, j1, sx, sz = segment(seg, cx, cz, cell_start, g, gi)
        for j in range(j0, j1):
            r2 = separation(xp, zp, x[j], z[j], sx, sz)[2]
            if kind[j] == S.WALL and r2 < h2x4 and beyond_line(table, x[j]) < 0:
                rho = F[S.RHO, j]
                vw = m / rho * kernel_w(kernel, math.sqrt(r2), h, kalpha)
                den += vw
                sr += vw * rho
    return sr / den if den > 0.0 else np.nan


@njit(cache=True, parallel=True)
def open_boundary_stage(F, I, table, cell_start, g, gi, prm, iprm, hdt, end_of_step):
    """Move the buffer particles by hdt (half a step) and set their values (module docstring); at
    the end of a step convert inflow particles past x_b to fluid, fluid past an outflow to
    outflow. A no-op without open boundaries."""
    if table.shape[0] == 0:
        return
    n = F.shape[1]
    rho0, b, gamma, gmag = prm[S.P_RHO0], prm[S.P_B], prm[S.P_GAMMA], abs(prm[S.P_GZ])
    kind, index = I[S.KIND], I[S.BODY_INDEX]
    for i in prange(n):
        k = kind[i]
        if k == S.INFLOW:
            ob = index[i]
            u, w = table[ob, B_U], table[ob, B_W]
            F[S.X, i] += hdt * u
            F[S.Z, i] += hdt * w
            F[S.U, i] = u
            F[S.W, i] = w
            F[S.RHO, i] = inflow_density(F[S.Z, i], table[ob, B_LEVEL], rho0, b, gamma, gmag)
        elif k == S.OUTFLOW:
            ob = index[i]
            den, su, sw, sr = _mirror_sums(2.0 * table[ob, B_X] - F[S.X, i], F[S.Z, i], F, I,
                                           cell_start, g, gi, prm, iprm)
            if den > 0.0:
                F[S.U, i] = su / den
                F[S.W, i] = sw / den
                F[S.RHO, i] = sr / den
            F[S.X, i] += hdt * F[S.U, i]
            F[S.Z, i] += hdt * F[S.W, i]
            level = table[ob, B_LEVEL]
            if level == level and table[ob, B_UMEAN] != table[ob, B_UMEAN]:
                F[S.RHO, i] = inflow_density(F[S.Z, i], level, rho0, b, gamma, gmag)
        elif k == S.WALL:
            ob = beyond_line(table, F[S.X, i])
            if ob >= 0:
                rho = _mirror_wall_density(2.0 * table[ob, B_X] - F[S.X, i], F[S.Z, i], table, F,
                                           I, cell_start, g, gi, prm, iprm)
                if rho == rho:
                    F[S.RHO, i] = max(rho, rho0)
    levels = radiating_levels(F, I, table, prm)
    for i in prange(n):
        if kind[i] == S.OUTFLOW and levels[index[i]] == levels[index[i]]:
            F[S.RHO, i] = inflow_density(F[S.Z, i], levels[index[i]], rho0, b, gamma, gmag)
    if not end_of_step:
        return
    for i in prange(n):
        convert_particle(F, I, table, i)


@njit(cache=True)
def radiating_levels(F, I, table, prm):
    """The level of each radiating outflow, z_s + (q_b - U H) / (sqrt(g H) + U), q_b = sum_b u_b
    dx^2 / (layers dx) the flux of its buffer (Flather 1976 in transport form; module docstring),
    NaN for every other boundary (and for an outflow whose buffer is empty). A serial sum in the
    particles' order: the same at any thread count."""
    nb = table.shape[0]
    levels = np.full(nb, np.nan)
    if not np.any((table[:, B_KIND] == OUT) & (table[:, B_UMEAN] == table[:, B_UMEAN])):
        return levels                                  # no radiating outflow: no serial pass
    su = np.zeros(nb)
    count = np.zeros(nb)
    kind, index = I[S.KIND], I[S.BODY_INDEX]
    for i in range(F.shape[1]):
        # past the buffer's end a particle waits for the refill to remove it: it is not in the flux
        if kind[i] == S.OUTFLOW and F[S.X, i] <= table[index[i], B_X] + table[index[i], B_DEPTH]:
            su[index[i]] += F[S.U, i]
            count[index[i]] += 1.0
    cell = prm[S.P_M] / prm[S.P_RHO0]                  # dx^2: the lattice cell of a particle
    for ob in range(nb):
        u_mean = table[ob, B_UMEAN]
        if table[ob, B_KIND] == OUT and u_mean == u_mean and count[ob] > 0.0:
            z_s = table[ob, B_LEVEL]
            depth = z_s - table[ob, B_ZLO]
            flux = su[ob] * cell / table[ob, B_DEPTH]
            levels[ob] = z_s + (flux - u_mean * depth) / (math.sqrt(abs(prm[S.P_GZ]) * depth) + u_mean)
    return levels


@njit(cache=True, inline="always")
def convert_particle(F, I, table, i):
    """Inflow particle past its x_b -> fluid; fluid particle past an outflow's x_b (below its
    z[1]) -> outflow of that boundary. Writes particle i only."""
    k = I[S.KIND, i]
    x, z = F[S.X, i], F[S.Z, i]
    if k == S.INFLOW:
        if x >= table[I[S.BODY_INDEX, i], B_X]:
            I[S.KIND, i] = S.FLUID
            I[S.BODY_INDEX, i] = -1
            # its rates so far are a buffer's (it moved unaccelerated): the leapfrog's next half
            # kick reuses them (the symplectic step recomputes them first)
            F[S.AX, i] = 0.0
            F[S.AZ, i] = 0.0
            F[S.DRHO, i] = 0.0
    elif k == S.FLUID:
        for ob in range(table.shape[0]):
            if table[ob, B_KIND] == OUT and x >= table[ob, B_X] and z <= table[ob, B_ZHI]:
                I[S.KIND, i] = S.OUTFLOW
                I[S.BODY_INDEX, i] = ob
                break


def removed_mask(F, I, table) -> np.ndarray:
    """Particles to remove: outflow particles past the end of their buffer."""
    out = I[S.KIND] == S.OUTFLOW
    ob = np.where(out, I[S.BODY_INDEX], 0)
    end = table[ob, B_X] + table[ob, B_DEPTH] if table.shape[0] else np.zeros(ob.size)
    return out & (F[S.X] > end)


def new_inflow_particles(F, I, table, dx):
    """(x, z, boundary index) of the particles that top up each inflow row to its full reserve:
    lattice points dx apart behind the row's last particle, down to x_b - reserve (rows in z,
    x descending). BufferExhausted if a row is empty or its last particle lies inside the `layers`
    buffer."""
    xs, zs, obs = [], [], []
    kind, index, x, z = I[S.KIND], I[S.BODY_INDEX], F[S.X], F[S.Z]
    for ob in np.flatnonzero(table[:, B_KIND] == IN):
        x_b, depth = table[ob, B_X], table[ob, B_DEPTH]
        lo = x_b - INFLOW_RESERVE_FACTOR * depth
        mine = (kind == S.INFLOW) & (index == ob)
        for zr in lattice_axis(table[ob, B_ZLO], table[ob, B_ZHI], dx):
            row = mine & (np.abs(z - zr) < 0.5 * dx)
            back = float(x[row].min()) if row.any() else math.inf
            if back > x_b - depth + 0.5 * dx:
                raise BufferExhausted(
                    f"inflow {int(ob)}: the reserve ran out (last particle of the row z = {zr:.4g} m "
                    f"at x = {back:.5g} m); the inflow outran the refill")
            count = int(math.floor((back - lo) / dx - 0.5 + 1e-9))  # down to lo + dx/2
            new = back - dx * (np.arange(count) + 1.0)
            xs.append(new)
            zs.append(np.full(count, zr))
            obs.append(np.full(count, ob))
    if not xs:
        return np.empty(0), np.empty(0), np.empty(0, np.int64)
    return np.concatenate(xs), np.concatenate(zs), np.concatenate(obs).astype(np.int64)


def refill_interval(table, dt, dx) -> int:
    """Steps until the next refill: the inflow moves half its reserve at the current dt (at
    least 1 step; one step while dt is unknown, at t = 0)."""
    inflow = table[:, B_KIND] == IN
    if not inflow.any() or dt <= 0.0:
        return 1
    speed = float(np.max(np.hypot(table[inflow, B_U], table[inflow, B_W])))
    reserve = float(np.min(table[inflow, B_DEPTH])) * (INFLOW_RESERVE_FACTOR - 1)
    return max(1, int(0.5 * reserve / (speed * dt)))


def refill(sim) -> None:
    """Remove outflow particles past their buffer and top up the inflows (module docstring);
    schedule the next refill in the clock."""
    table, dx = sim.obc, sim.case.dx
    F, I = sim.F, sim.I
    keep = ~removed_mask(F, I, table)
    nx, nz, nob = new_inflow_particles(F, I, table, dx)
    if nx.size or not keep.all():
        F_add, I_add = S.allocate(nx.size)
        F_add[S.X], F_add[S.Z] = nx, nz
        F_add[S.U], F_add[S.W] = table[nob, B_U], table[nob, B_W]
        prm = sim.prm
        F_add[S.RHO] = [inflow_density(z, table[ob, B_LEVEL], prm[S.P_RHO0], prm[S.P_B],
                                       prm[S.P_GAMMA], abs(prm[S.P_GZ])) for z, ob in zip(nz, nob)]
        first = int(sim.clock[S.C_NEXT_ID])
        I_add[S.KIND], I_add[S.BODY_INDEX] = S.INFLOW, nob
        I_add[S.PID] = first + np.arange(nx.size)
        sim.clock[S.C_NEXT_ID] = first + nx.size
        sim.resize(np.concatenate([F[:, keep], F_add], axis=1),
                   np.concatenate([I[:, keep], I_add], axis=1))
    sim.clock[S.C_REFILL_STEP] = sim.step + refill_interval(table, sim.dt, dx)
