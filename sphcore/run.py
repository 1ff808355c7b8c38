"""The driver: a short time loop over chunks of jitted steps, with callbacks between them, and
the result file.

Each chunk is one call of `integrate.advance` (about CHUNK_SECONDS of wall time), ending at the
next time a callback asks for; Python runs only between chunks (`callbacks`), and chunking never
changes the result, so a run resumed from a checkpoint is bitwise identical to an uninterrupted
one.
"""

import json
import sys
import time
from pathlib import Path

import numba

from . import state as S
from . import timers
from .callbacks import (EVENT_EPS, BlowUpGuard, Checkpointer, OpenBoundaryRefill, ProbeSampler,
                        ProgressReport, RunFailure, RunInterrupted, SignalWatch, SnapshotWriter,
                        WallClock)
from .case import case_sha256
from .checkpoint import latest_checkpoint, restore
from .guards import Guard
from .io import WorkDir, write_result
from .progress import Progress
from .recorder import Recorder
from .solver import Simulation

__all__ = ["RunFailure", "RunInterrupted", "run_case", "set_threads", "time_loop"]

CHUNK_SECONDS = 0.5
CHUNK_STEPS_MAX = 2000


def set_threads(threads):
    """Set numba's thread count (numba ignores OMP_NUM_THREADS); None keeps its default."""
    if threads is not None:
        numba.set_num_threads(max(1, min(int(threads), numba.config.NUMBA_NUM_THREADS)))
    return numba.get_num_threads()


def time_loop(sim, end, callbacks):
    """Advance sim to t = end in chunks, calling the callbacks' hooks between chunks."""
    chunk = 1
    while True:
        for cb in callbacks:
            cb.at_event(sim)
        if sim.t >= end - EVENT_EPS:
            return
        try:
            for cb in callbacks:
                cb.before_chunk(sim)
        except RunInterrupted as stop:
            for cb in callbacks:
                cb.on_interrupt(sim, stop)
            raise
        t_next = min([end] + [cb.next_time() for cb in callbacks])
        steps = int(min([chunk, CHUNK_STEPS_MAX] + [cb.max_steps(sim) for cb in callbacks]))
        c0 = time.perf_counter()
        done = sim.advance(t_next - EVENT_EPS, steps)
        spent = time.perf_counter() - c0
        chunk = max(1, min(CHUNK_STEPS_MAX, int(done * CHUNK_SECONDS / max(spent, 1e-6))))
        for cb in callbacks:
            cb.after_chunk(sim)


def run_case(case, out_path, threads=None, progress=None, stream=None, resume=False,
             checkpoint_minutes=None, checkpoint_steps=None, max_wall_time_s=None):
    """Run a case to completion and write its result file; returns a summary dict.

    Raises RunFailure (a blow-up check fired; last good checkpoint kept, a diagnostic snapshot
    written) or RunInterrupted (signal or wall-time limit; checkpoint written).
    """
    with SignalWatch() as signals:  # from the start: a signal during set-up stops at t = 0
        return _run(case, out_path, signals, threads, progress, stream, resume, checkpoint_minutes,
                    checkpoint_steps, max_wall_time_s)


def _run(case, out_path, signals, threads, progress, stream, resume, checkpoint_minutes,
         checkpoint_steps, max_wall_time_s):
    """run_case with `signals` watched."""
    threads = set_threads(threads)
    stream = sys.stderr if stream is None else stream
    every_min = case.checkpoint.every_minutes if checkpoint_minutes is None else checkpoint_minutes
    every_steps = case.checkpoint.every_steps if checkpoint_steps is None else checkpoint_steps
    wall_limit = case.checks.max_wall_time_s if max_wall_time_s is None else max_wall_time_s
    sim = Simulation.from_case(case)  # a case refused here leaves any earlier work folder as it was
    work = WorkDir(out_path)
    work.prepare(fresh=not resume)
    recorder = Recorder(sim)
    clock = WallClock(wall_limit)
    probes = ProbeSampler(case.time.probe_every, recorder)
    snapshots = SnapshotWriter(case.time.snapshot_every, work)
    schedule = [probes, snapshots, clock]
    data = latest_checkpoint(work.checkpoints, case) if resume else None
    if data is not None:
        state = restore(sim, recorder, data)
        for cb in schedule:
            cb.restore(state)
        stream.write(f"{case.name}: resuming from {data['path'].name} (t = {sim.t:.6g} s, "
                     f"step {sim.step})\n")
    work.drop_snapshots_from(snapshots.k)
    bar = Progress(case.name, case.time.end, sim.n, stream=stream, interactive=progress,
                   t0=sim.t, step0=sim.step)
    checkpointer = Checkpointer(work.checkpoints, recorder, schedule, every_min, every_steps,
                                stream)
    step0, k0, t0 = sim.step, timers.ticks(), time.perf_counter()
    time_loop(sim, case.time.end, [OpenBoundaryRefill(), probes, snapshots, signals, clock,
                                   checkpointer,
                                   BlowUpGuard(Guard(sim), work), ProgressReport(bar)])
    # where this process's time went: the step's phases, and "python" = the callbacks between chunks
    phases = timers.breakdown(sim.timers, timers.ticks() - k0, time.perf_counter() - t0,
                              sim.step - step0)
    wall = clock.total()
    meta = {"case_yaml": case.source_text, "case_sha256": case_sha256(case),
            "n_fluid": sim.counts["fluid"], "n_wall": sim.counts["wall"],
            "n_body": sim.counts["body"], "n_inflow": sim.counts["inflow"],
            "n_outflow": sim.counts["outflow"], "next_id": int(sim.clock[S.C_NEXT_ID]), "h": sim.h, "c0": sim.c0, "dx": case.dx,
            "steps": sim.step, "wall_time_s": wall, "threads": threads,
            "mls_fallbacks": int(sim.clock[S.C_FALLBACKS]),
            "phase_ms_per_step": json.dumps(phases)}
    snapshots_written = [work.snapshot_path(k) for k in range(snapshots.k)]
    write_result(out_path, snapshots_written, recorder.diagnostics, recorder.probe_tables(), meta)
    work.remove()
    summary = {"name": case.name, "particles": sim.n, "steps": sim.step, "wall_time_s": wall,
               "particle_steps_per_s": sim.n * sim.step / wall if wall > 0 else 0.0,
               "output": str(Path(out_path))}
    bar.finish(summary)
    return summary
