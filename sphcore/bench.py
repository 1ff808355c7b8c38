"""`sphcore bench`: the 2D dam break of the DualSPHysics example geometry (a 1 m x 2 m water
column in a 4 m x 3 m tank; laminar + SPS) at about 25k, 100k and 400k particles, with the paper's
scheme (cubic spline at h = 1.3 dx, DBC, MLS every 30 steps) or the modern one
(registry.SCHEME_PRESETS: its kernel and h too), and the scheme's
integrator or another. Each size and thread count runs in a fresh subprocess: after a warm-up
(compile excluded) it times a fixed number of steps and reports the throughput, the simulated time
and wall time per simulated second, the per-phase breakdown of the step (`timers`) and the peak
resident memory above the idle (warmed) process.
"""

import json
import math
import os
import subprocess
import sys
import time

DEFAULT_SIZES = (25_000, 100_000, 400_000)
DEFAULT_STEPS = 100
WARMUP_STEPS = 20
LAYERS = 3

CASE_TEMPLATE = """
name: bench-dam-break
dx: {dx}
gravity: [0.0, -9.81]
rho0: 1000.0
eos: {{gamma: 7, coef_sound: 10}}
viscosity: {{model: laminar_sps, nu: 1.0e-6, cs: 0.12, ci: 0.0066}}
scheme: {scheme}
{integrator}time: {{end: 1.0, cfl: 0.2, snapshot_every: 1.0, probe_every: 1.0}}
fluid:
  - box: [[0.0, 0.0], [1.0, 2.0]]
walls:
  - tank: {{box: [[0.0, 0.0], [4.0, 3.0]], layers: {layers}, open_top: true}}
"""


def dx_for(particles):
    """dx giving about `particles` in all: 2/dx^2 fluid + about LAYERS (4 + 2 * 3)/dx wall, with
    1/dx a whole number so that the tank and the column are whole numbers of dx (sphcore.case
    refuses a tank that is not)."""
    a, b = 2.0, LAYERS * 10.0
    inv = (-b + math.sqrt(b * b + 4.0 * a * particles)) / (2.0 * a)
    return 1.0 / max(1, round(inv))


def _rss_bytes(field):
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(field):
                return int(line.split()[1]) * 1024
    return 0


def _reset_peak_rss():
    """Reset VmHWM to the current RSS (Linux >= 4.0); False where not allowed."""
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
        return True
    except OSError:
        return False


def case_text(dx, scheme, integrator=None):
    """The bench case at spacing dx; integrator None keeps the scheme's."""
    line = f"integrator: {integrator}\n" if integrator else ""
    return CASE_TEMPLATE.format(dx=dx, layers=LAYERS, scheme=scheme, integrator=line)


def measure(target, steps, threads, scheme="paper", integrator=None):
    """Run one size in this process; returns the result row."""
    from . import timers
    from .case import parse_case
    from .run import set_threads
    from .solver import Simulation
    threads = set_threads(threads)
    warm = Simulation.from_case(parse_case(case_text(0.05, scheme, integrator)))
    warm.advance(1.0, WARMUP_STEPS)
    del warm
    idle = _rss_bytes("VmRSS:")
    _reset_peak_rss()
    sim = Simulation.from_case(parse_case(case_text(dx_for(target), scheme, integrator)))
    sim.advance(1.0, WARMUP_STEPS)
    sim.timers[:] = 0
    t_start = sim.t
    k0, t0 = timers.ticks(), time.perf_counter()
    done = sim.advance(1.0, steps)
    seconds, ticks = time.perf_counter() - t0, timers.ticks() - k0
    peak = _rss_bytes("VmHWM:")
    simulated = sim.t - t_start
    return {"particles": sim.n, "fluid": sim.counts["fluid"], "steps": done, "seconds": seconds,
            "particle_steps_per_s": sim.n * done / seconds, "threads": threads, "scheme": scheme,
            "integrator": sim.case.integrator, "evals_per_step": EVALS_PER_STEP[sim.case.integrator],
            "simulated_s": simulated, "wall_s_per_simulated_s": seconds / simulated,
            "bytes_per_particle": (peak - idle) / sim.n,
            "timers_ms_per_step": timers.breakdown(sim.timers, ticks, seconds, done)}


def run_bench(sizes=None, steps=None, threads=(None,), scheme="paper", integrator=None):
    """Yield one row per size and thread count, each measured in its own subprocess."""
    for target in sizes or DEFAULT_SIZES:
        for n_threads in threads:
            cmd = [sys.executable, "-m", "sphcore.bench", str(target), str(steps or DEFAULT_STEPS),
                   str(n_threads or 0), scheme, integrator or ""]
            out = subprocess.run(cmd, capture_output=True, text=True, env=os.environ.copy())
            if out.returncode != 0:
                raise RuntimeError(f"bench at {target} particles failed: "
                                   f"{out.stderr.strip()[-500:]}")
            yield json.loads(out.stdout.strip().splitlines()[-1])


def format_timers(row):
    """The per-phase breakdown of a row: one line per phase, ms per step and percent."""
    phases = row["timers_ms_per_step"]
    if phases is None:
        return "  (no per-phase timers: no user-readable cycle counter on this machine)"
    total = sum(phases.values())
    return "\n".join(f"  {name:<11s} {ms:8.3f} ms/step {100 * ms / total:5.1f} %"
                     for name, ms in phases.items() if ms > 0.0)


EVALS_PER_STEP = {"symplectic": 2, "leapfrog": 1}

if __name__ == "__main__":
    target, n_steps, n_threads = (int(v) for v in sys.argv[1:4])
    print(json.dumps(measure(target, n_steps, n_threads or None, sys.argv[4], sys.argv[5] or None)))
