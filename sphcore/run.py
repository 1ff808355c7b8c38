"""The driver: the time loop in chunks between events, with probes, snapshots, checkpoints,
blow-up checks, signals, progress and the result file.

Each chunk is one call of the jitted `integrate.advance` (about CHUNK_SECONDS of wall time);
Python runs only between chunks, and chunking never changes the result, so a run resumed from a
checkpoint is bitwise identical to an uninterrupted one.
"""

import math
import signal
import sys
import time
from pathlib import Path

import numba
import numpy as np

from . import state as S
from .case import case_sha256
from .checkpoint import latest_checkpoint, restore, write_checkpoint
from .diagnostics import state_diagnostics
from .guards import Guard
from .io import WorkDir, write_result, write_snapshot_file
from .probes import SURFACE_THRESHOLD, body_forces, point_pressures, surface_heights
from .progress import Progress
from .solver import Simulation

CHUNK_SECONDS = 0.5
CHUNK_STEPS_MAX = 2000
EVENT_EPS = 1e-9


class RunFailure(RuntimeError):
    """The run stopped on a failed check; the message is a one-line diagnosis."""


class RunInterrupted(RuntimeError):
    """SIGTERM, SIGINT or the wall-time limit: a checkpoint was written; resume with --resume."""

    def __init__(self, message, exit_code):
        super().__init__(message)
        self.exit_code = exit_code


class Recorder:
    """Probe and diagnostic series, appended at each probe event."""

    def __init__(self, sim):
        self.sim = sim
        case = sim.case
        self.body_index = {b.name: k for k, b in enumerate(case.bodies)}
        self.series = {p.name: {"t": []} for p in case.probes}
        self.diagnostics = {k: [] for k in ("t", "dt", "kinetic_energy", "mass", "max_speed",
                                            "max_density_error")}

    def frame_x(self, frame, x):
        """Absolute x of probe positions x: as given in the fixed frame; for a body frame measured
        from its transom (aft end), positive behind it, i.e. away from the direction of travel.
        Heights are absolute in both frames."""
        x = np.asarray(x, dtype=np.float64)
        if frame == "fixed":
            return x
        k = self.body_index[frame]
        behind = 1.0 if self.sim.bodies[k, 0] <= 0.0 else -1.0
        return self.sim.aft_points[k, 0] + self.sim.body_offset(k)[0] + behind * x

    def sample(self):
        sim = self.sim
        args = (sim.F, sim.I, sim.cell_start, sim.g, sim.gi, sim.prm, sim.iprm)
        forces = None
        for p in sim.case.probes:
            rec = self.series[p.name]
            rec["t"].append(sim.t)
            if p.kind == "surface":
                xs = self.frame_x(p.frame, p.x)
                zs = surface_heights(xs, p.z[0], p.z[1], 0.25 * sim.case.dx, SURFACE_THRESHOLD,
                                     *args)
                rec.setdefault("x_abs", []).append(xs)
                rec.setdefault("z_surface", []).append(zs)
            elif p.kind == "pressure":
                pts = np.array(p.points, dtype=np.float64).reshape(-1, 2)
                pts[:, 0] = self.frame_x(p.frame, pts[:, 0])
                rec.setdefault("p", []).append(point_pressures(pts, *args))
            else:
                if forces is None:
                    forces = body_forces(sim.F, sim.I, len(sim.case.bodies), sim.prm[S.P_M])
                k = self.body_index[p.body]
                rec.setdefault("fx", []).append(forces[k, 0])
                rec.setdefault("fz", []).append(forces[k, 1])
        ke, mass, vmax, derr = state_diagnostics(sim.F, sim.I, sim.prm[S.P_RHO0], sim.prm[S.P_M])
        for key, value in zip(("t", "dt", "kinetic_energy", "mass", "max_speed",
                               "max_density_error"),
                              (sim.t, sim.clock[S.C_DT], ke, mass, vmax, derr)):
            self.diagnostics[key].append(value)

    def probe_tables(self):
        """{name: (attrs, arrays)} for io.write_result."""
        out = {}
        for p in self.sim.case.probes:
            rec = self.series[p.name]
            attrs = {"kind": p.kind}
            arrays = {"t": np.asarray(rec["t"])}
            if p.kind != "force":
                attrs["frame"] = p.frame
            if p.kind == "surface":
                arrays["x"] = np.asarray(p.x, dtype=np.float64)
                arrays["x_abs"] = np.asarray(rec.get("x_abs", []))
                arrays["z_surface"] = np.asarray(rec.get("z_surface", []))
            elif p.kind == "pressure":
                arrays["points"] = np.asarray(p.points, dtype=np.float64)
                arrays["p"] = np.asarray(rec.get("p", []))
            else:
                attrs["body"] = p.body
                arrays["fx"] = np.asarray(rec.get("fx", []))
                arrays["fz"] = np.asarray(rec.get("fz", []))
            out[p.name] = (attrs, arrays)
        return out


def set_threads(threads):
    """Set numba's thread count (numba ignores OMP_NUM_THREADS); None keeps its default."""
    if threads is not None:
        numba.set_num_threads(max(1, min(int(threads), numba.config.NUMBA_NUM_THREADS)))
    return numba.get_num_threads()


class _Signals:
    """Turns SIGTERM and SIGINT into a flag read between chunks (a checkpoint is then written)."""

    def __init__(self):
        self.received = None
        self.saved = {}

    def __enter__(self):
        for sig in (signal.SIGTERM, signal.SIGINT):
            try:
                self.saved[sig] = signal.signal(sig, self._handle)
            except ValueError:  # not the main thread
                pass
        return self

    def _handle(self, signum, frame):
        self.received = signum

    def __exit__(self, *exc):
        for sig, handler in self.saved.items():
            signal.signal(sig, handler)


def run_case(case, out_path, threads=None, progress=None, stream=None, resume=False,
             checkpoint_minutes=None, checkpoint_steps=None, max_wall_time_s=None):
    """Run a case to completion and write its result file; returns a summary dict.

    Raises RunFailure (a blow-up check fired; last good checkpoint kept, a diagnostic snapshot
    written) or RunInterrupted (signal or wall-time limit; checkpoint written).
    """
    threads = set_threads(threads)
    stream = sys.stderr if stream is None else stream
    every_min = case.checkpoint.every_minutes if checkpoint_minutes is None else checkpoint_minutes
    every_steps = case.checkpoint.every_steps if checkpoint_steps is None else checkpoint_steps
    wall_limit = case.checks.max_wall_time_s if max_wall_time_s is None else max_wall_time_s
    work = WorkDir(out_path)
    work.prepare(fresh=not resume)
    sim = Simulation.from_case(case)
    recorder = Recorder(sim)
    guard = Guard(sim)
    schedule = {"k_probe": 0, "k_snap": 0, "wall_s": 0.0}
    data = latest_checkpoint(work.checkpoints, case) if resume else None
    if data is not None:
        schedule = restore(sim, recorder, data)
        work.drop_snapshots_from(schedule["k_snap"])
        stream.write(f"{case.name}: resuming from {data['path'].name} (t = {sim.t:.6g} s, "
                     f"step {sim.step})\n")
    else:
        work.drop_snapshots_from(0)
    end, probe_every, snap_every = case.time.end, case.time.probe_every, case.time.snapshot_every
    bar = Progress(case.name, end, sim.n, stream=stream, interactive=progress)
    wall0 = last_ckpt = time.perf_counter()
    wall_before = schedule["wall_s"]
    chunk = 1
    with _Signals() as signals:
        while True:
            t = sim.t
            if t >= schedule["k_probe"] * probe_every - EVENT_EPS:
                recorder.sample()
                schedule["k_probe"] = math.floor(t / probe_every + EVENT_EPS) + 1
            if t >= schedule["k_snap"] * snap_every - EVENT_EPS:
                write_snapshot_file(work.snapshot_path(schedule["k_snap"]), sim)
                schedule["k_snap"] = math.floor(t / snap_every + EVENT_EPS) + 1
            if t >= end - EVENT_EPS:
                break
            now = time.perf_counter()
            interrupt = None
            if signals.received is not None:
                name = signal.Signals(signals.received).name
                interrupt = (f"{name} at t = {t:.6g} s, step {sim.step}", 128 + signals.received)
            elif wall_limit and now - wall0 > wall_limit:
                interrupt = (f"wall-time limit {wall_limit:g} s reached at t = {t:.6g} s, "
                             f"step {sim.step}", 3)
            due_steps = every_steps and sim.step > 0 and sim.step % every_steps == 0
            if interrupt or due_steps or (every_min and now - last_ckpt >= 60.0 * every_min):
                schedule["wall_s"] = wall_before + now - wall0
                path, size, secs = write_checkpoint(work.checkpoints, sim, recorder, schedule)
                stream.write(f"{case.name}: checkpoint {path.name} ({size / 1e6:.1f} MB in "
                             f"{secs:.2f} s) at t = {t:.6g} s\n")
                last_ckpt = time.perf_counter()
                if interrupt:
                    raise RunInterrupted(f"{interrupt[0]}: checkpoint {path} written; continue "
                                         f"with --resume", interrupt[1])
            max_steps = CHUNK_STEPS_MAX if not every_steps else \
                min(CHUNK_STEPS_MAX, every_steps - sim.step % every_steps)
            t_next = min(schedule["k_probe"] * probe_every, schedule["k_snap"] * snap_every, end)
            c0 = time.perf_counter()
            done = sim.advance(t_next - EVENT_EPS, min(chunk, max_steps))
            spent = time.perf_counter() - c0
            chunk = max(1, min(CHUNK_STEPS_MAX, int(done * CHUNK_SECONDS / max(spent, 1e-6))))
            failure = guard.check()
            if failure:
                diag = work.root / "failure.h5"
                write_snapshot_file(diag, sim)
                raise RunFailure(f"{failure}; diagnostic snapshot {diag}, last good checkpoint "
                                 f"kept in {work.checkpoints}")
            bar.update(sim.t, sim.clock[S.C_DT], sim.step)
    wall = wall_before + time.perf_counter() - wall0
    meta = {"case_yaml": case.source_text, "case_sha256": case_sha256(case),
            "n_fluid": sim.counts["fluid"], "n_wall": sim.counts["wall"],
            "n_body": sim.counts["body"], "h": sim.h, "c0": sim.c0, "dx": case.dx,
            "steps": sim.step, "wall_time_s": wall, "threads": threads,
            "mls_fallbacks": int(sim.clock[S.C_FALLBACKS])}
    snapshots = [work.snapshot_path(k) for k in range(schedule["k_snap"])]
    write_result(out_path, snapshots, recorder.diagnostics, recorder.probe_tables(), meta)
    work.remove()
    summary = {"name": case.name, "particles": sim.n, "steps": sim.step, "wall_time_s": wall,
               "particle_steps_per_s": sim.n * sim.step / wall if wall > 0 else 0.0,
               "output": str(Path(out_path))}
    bar.finish(summary)
    return summary
