"""Progress reporting: a bar on a terminal, plain periodic log lines otherwise, a final summary."""

import sys
import time

LOG_INTERVAL_S = 30.0


def _hms(seconds):
    seconds = int(max(seconds, 0))
    return f"{seconds // 3600:d}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


class Progress:
    """Reports simulated time, dt, steps/s and ETA for one run; the rate and the ETA count from
    where this process began (t0, step0: a resumed run's checkpoint)."""

    def __init__(self, name, t_end, particles, stream=None, interactive=None, t0=0.0, step0=0):
        self.stream = sys.stderr if stream is None else stream
        self.interactive = self.stream.isatty() if interactive is None else interactive
        self.name, self.t_end, self.particles = name, t_end, particles
        self.start = self.last = time.perf_counter()
        self.t0, self.step0 = t0, step0

    def line(self, t, dt, step):
        elapsed = time.perf_counter() - self.start
        rate = (step - self.step0) / elapsed if elapsed > 0 else 0.0
        eta = elapsed * (self.t_end - t) / (t - self.t0) if t > self.t0 else 0.0
        return (f"{self.name}: t = {t:.4f}/{self.t_end:g} s  dt = {dt:.3e} s  step {step}  "
                f"{rate:.0f} steps/s  ETA {_hms(eta)}")

    def update(self, t, dt, step):
        now = time.perf_counter()
        if self.interactive:
            if now - self.last < 0.2:
                return
            frac = min(t / self.t_end, 1.0)
            bar = "#" * int(30 * frac) + "-" * (30 - int(30 * frac))
            self.stream.write(f"\r[{bar}] {self.line(t, dt, step)}")
            self.stream.flush()
            self.last = now
        elif now - self.last >= LOG_INTERVAL_S:
            self.stream.write(self.line(t, dt, step) + "\n")
            self.stream.flush()
            self.last = now

    def finish(self, summary):
        if self.interactive:
            self.stream.write("\n")
        self.stream.write(
            f"{summary['name']}: done, {summary['particles']} particles, {summary['steps']} steps "
            f"in {_hms(summary['wall_time_s'])} ({summary['particle_steps_per_s']:.3g} "
            f"particle-steps/s) -> {summary['output']}\n")
        self.stream.flush()
