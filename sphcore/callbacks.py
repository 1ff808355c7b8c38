"""Everything with side effects in a run is a callback with its own cadence (as TrixiParticles).

The time loop (`run.time_loop`) advances the simulation in chunks of jitted steps and, between
chunks, calls each callback's hooks in order:
- `at_event(sim)`: at every stop of the loop, the last one (t = end) included: open-boundary
  refills, probes, snapshots;
- `before_chunk(sim)`: before each further chunk: signals, wall-time limit, checkpoints; raising
  `RunInterrupted` there stops the run, after every callback's `on_interrupt` (the checkpoint);
- `after_chunk(sim)`: after each chunk: blow-up guard, progress.
A callback bounds the next chunk by `next_time()` (simulated time it must see) and
`max_steps(sim)`. `state()` / `restore(state)` carry its schedule through checkpoints; chunking
never changes the result, so a resumed run is bitwise identical to an uninterrupted one.
"""

import math
import signal
import time

from . import state as S
from .checkpoint import write_checkpoint
from .io import write_snapshot_file
from .openbc import BufferExhausted, refill

EVENT_EPS = 1e-9


class RunFailure(RuntimeError):
    """The run stopped on a failed check; the message is a one-line diagnosis."""


class RunInterrupted(RuntimeError):
    """SIGTERM, SIGINT or the wall-time limit: a checkpoint was written; resume with --resume."""

    def __init__(self, message, exit_code):
        super().__init__(message)
        self.exit_code = exit_code


class Callback:
    """No-op hooks; subclasses override what they need."""

    def at_event(self, sim):
        pass

    def before_chunk(self, sim):
        pass

    def after_chunk(self, sim):
        pass

    def on_interrupt(self, sim, stop):
        pass

    def next_time(self):
        return math.inf

    def max_steps(self, sim):
        return math.inf

    def state(self):
        return {}

    def restore(self, state):
        pass


class Every(Callback):
    """Acts at t = 0, every, 2 every, ... (the first step end at or past each); `key` names its
    counter in checkpoints."""

    key = ""

    def __init__(self, every):
        self.every = every
        self.k = 0

    def at_event(self, sim):
        t = sim.t
        if t >= self.k * self.every - EVENT_EPS:
            self.act(sim)
            # the next event lies beyond t + EVENT_EPS, the same absolute tolerance as the test
            # above: a chunk ends at the first step at or past t_event - EVENT_EPS, and a step
            # that ended inside (t_event - EVENT_EPS, t_event) once left k unchanged (an endless
            # loop of samples at one time: a Lobovsky run hung at t = 0.1394 s)
            self.k = max(self.k + 1, math.floor((t + EVENT_EPS) / self.every) + 1)

    def act(self, sim):
        raise NotImplementedError

    def next_time(self):
        return self.k * self.every

    def state(self):
        return {self.key: self.k}

    def restore(self, state):
        self.k = int(state[self.key])


class ProbeSampler(Every):
    """Probe and diagnostic samples every `probe_every` s of simulated time."""

    key = "k_probe"

    def __init__(self, every, recorder):
        super().__init__(every)
        self.recorder = recorder

    def act(self, sim):
        self.recorder.sample()


class SnapshotWriter(Every):
    """A particle snapshot file in the work folder every `snapshot_every` s."""

    key = "k_snap"

    def __init__(self, every, work):
        super().__init__(every)
        self.work = work

    def act(self, sim):
        write_snapshot_file(self.work.snapshot_path(self.k), sim)


class OpenBoundaryRefill(Callback):
    """Removes outflow particles past their buffers and tops up the inflows (`openbc.refill`) at
    the steps the clock schedules (C_REFILL_STEP, set from the state alone, so chunking and
    resuming never move them); the chunks end there."""

    def at_event(self, sim):
        if sim.obc.shape[0] and sim.step >= sim.clock[S.C_REFILL_STEP]:
            try:
                refill(sim)
            except BufferExhausted as err:
                raise RunFailure(f"{err} at t = {sim.t:.6g} s, step {sim.step}") from None

    def max_steps(self, sim):
        if not sim.obc.shape[0]:
            return math.inf
        return max(1, int(sim.clock[S.C_REFILL_STEP]) - sim.step)


class SignalWatch(Callback):
    """SIGTERM and SIGINT become a stop (exit 128 + signal) at the next chunk boundary."""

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

    def before_chunk(self, sim):
        if self.received is not None:
            name = signal.Signals(self.received).name
            raise RunInterrupted(f"{name} at t = {sim.t:.6g} s, step {sim.step}",
                                 128 + self.received)


class WallClock(Callback):
    """The run's wall time, carried through checkpoints; a limit (0 = none) stops it (exit 3)."""

    def __init__(self, limit_s=0.0):
        self.limit_s = limit_s
        self.before = 0.0
        self.start = time.perf_counter()

    def elapsed(self):
        """Wall time of this process's part of the run."""
        return time.perf_counter() - self.start

    def total(self):
        """Wall time of the whole run, earlier (resumed) parts included."""
        return self.before + self.elapsed()

    def before_chunk(self, sim):
        if self.limit_s and self.elapsed() > self.limit_s:
            raise RunInterrupted(f"wall-time limit {self.limit_s:g} s reached at t = "
                                 f"{sim.t:.6g} s, step {sim.step}", 3)

    def state(self):
        return {"wall_s": self.total()}

    def restore(self, state):
        self.before = float(state["wall_s"])


class Checkpointer(Callback):
    """A checkpoint every `every_minutes` of wall time and/or `every_steps` steps (0 = off), and
    one on any interrupt; it holds the state of all `callbacks` (their schedules)."""

    def __init__(self, folder, recorder, callbacks, every_minutes, every_steps, stream):
        self.folder, self.recorder, self.callbacks = folder, recorder, callbacks
        self.every_minutes, self.every_steps = every_minutes, every_steps
        self.stream = stream
        self.last = time.perf_counter()

    def write(self, sim):
        schedule = {}
        for cb in self.callbacks:
            schedule.update(cb.state())
        path, size, secs = write_checkpoint(self.folder, sim, self.recorder, schedule)
        self.stream.write(f"{sim.case.name}: checkpoint {path.name} ({size / 1e6:.1f} MB in "
                          f"{secs:.2f} s) at t = {sim.t:.6g} s\n")
        self.last = time.perf_counter()
        return path

    def before_chunk(self, sim):
        steps_due = self.every_steps and sim.step > 0 and sim.step % self.every_steps == 0
        minutes_due = self.every_minutes and \
            time.perf_counter() - self.last >= 60.0 * self.every_minutes
        if steps_due or minutes_due:
            self.write(sim)

    def on_interrupt(self, sim, stop):
        path = self.write(sim)
        stop.args = (f"{stop.args[0]}: checkpoint {path} written; continue with --resume",)

    def max_steps(self, sim):
        return self.every_steps - sim.step % self.every_steps if self.every_steps else math.inf


class BlowUpGuard(Callback):
    """After each chunk, the checks of `guards.Guard`; a failure writes a diagnostic snapshot,
    keeps the last good checkpoint and stops the run (RunFailure)."""

    def __init__(self, guard, work):
        self.guard, self.work = guard, work

    def after_chunk(self, sim):
        failure = self.guard.check()
        if failure:
            diag = self.work.root / "failure.h5"
            write_snapshot_file(diag, sim)
            raise RunFailure(f"{failure}; diagnostic snapshot {diag}, last good checkpoint "
                             f"kept in {self.work.checkpoints}")


class ProgressReport(Callback):
    """The progress bar or log lines (`progress.Progress`) after each chunk."""

    def __init__(self, bar):
        self.bar = bar

    def after_chunk(self, sim):
        self.bar.update(sim.t, sim.dt, sim.step)
