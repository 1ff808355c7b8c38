"""Command line: `sphcore run | check | info | partial | schema | view | bench`.

Bad input (a case, a result file, a flag, a foreign checkpoint) gives one line on stderr and exit
code 2, before any computation; a failed run gives its one-line diagnosis and exit code 1; a run
stopped by SIGTERM/SIGINT exits 128 + signal, by its wall-time limit 3, after a checkpoint.
"""

import argparse
import json
import math
import os
import sys

from . import USER_WAIT_POLICY, __version__
from .registry import INTEGRATOR, SCHEME


class CliError(Exception):
    """A bad command line or input file: reported as one line, exit code 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise CliError(f"{message}; see `sphcore {self.prog.split()[-1]} --help`"
                       if " " in self.prog else f"{message}; see `sphcore --help`")


def _at_least(kind, minimum):
    """argparse type: a number of `kind` (int or float) >= minimum."""
    def parse(text):
        try:
            value = kind(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected {'an integer' if kind is int else 'a number'}"
                                             f", got {text!r}") from None
        if not value >= minimum:
            raise argparse.ArgumentTypeError(f"must be >= {minimum}, got {text}")
        return value
    return parse


_threads = _positive_int = _at_least(int, 1)


def _thread_list(text):
    """argparse type: comma-separated thread counts, each >= 1."""
    return [_threads(v) for v in text.split(",")]


def _size_list(text):
    """argparse type: comma-separated particle counts, each >= 100."""
    return [_at_least(int, 100)(v) for v in text.split(",")]

_non_negative = _at_least(float, 0.0)
_non_negative_int = _at_least(int, 0)


def build_parser():
    p = _Parser(prog="sphcore", description="2D weakly-compressible SPH solver")
    p.add_argument("--version", action="version", version=f"sphcore {__version__}")
    sub = p.add_subparsers(dest="command", required=True, parser_class=_Parser)
    r = sub.add_parser("run", help="run a case file")
    r.add_argument("case", help="case YAML file")
    r.add_argument("-o", "--output", required=True, help="result HDF5 file")
    r.add_argument("--threads", type=_threads, default=None, help="numba threads")
    r.add_argument("--progress", choices=("auto", "bar", "log"), default="auto",
                   help="progress display (default: bar on a terminal, log lines otherwise)")
    r.add_argument("--resume", action="store_true",
                   help="continue from the newest valid checkpoint in OUT.work/ (if any)")
    r.add_argument("--checkpoint-minutes", type=_non_negative, default=None,
                   help="checkpoint every so many wall-clock minutes (0 = off; default: case)")
    r.add_argument("--checkpoint-steps", type=_non_negative_int, default=None,
                   help="checkpoint every so many steps (0 = off; default: case)")
    r.add_argument("--max-wall-time", type=_non_negative, default=None, metavar="SECONDS",
                   help="checkpoint and stop (exit 3) after this wall time (default: case)")
    c = sub.add_parser("check", help="validate a case and print its size and time step")
    c.add_argument("case")
    i = sub.add_parser("info", help="summarise a result file")
    i.add_argument("result")
    a = sub.add_parser("partial", help="assemble a result file from a run in progress (its newest "
                       "checkpoint and the snapshots before it), for analysis while it goes on")
    a.add_argument("case", help="the run's case YAML file")
    a.add_argument("run_output", metavar="OUT.h5", help="the run's -o file (its OUT.h5.work/ is read)")
    a.add_argument("-o", "--output", required=True, help="partial result HDF5 file to write")
    sub.add_parser("schema", help="print the JSON Schema of case files (as docs/case.schema.json)")
    v = sub.add_parser("view", help="open a result's particles in ParaView (standard view)")
    v.add_argument("result", help="XDMF sidecar (OUT.xdmf) or result file (OUT.h5)")
    v.add_argument("--screenshot", metavar="PNG", default=None,
                   help="save the view to this PNG without a window (pvpython) and exit")
    v.add_argument("--time", type=_non_negative, default=None,
                   help="snapshot time (default: the last snapshot)")
    b = sub.add_parser("bench", help="dam-break benchmark at about 25k, 100k and 400k particles")
    b.add_argument("--json", action="store_true", help="one JSON object per line")
    b.add_argument("--sizes", type=_size_list, default=None,
                   help="comma-separated target particle counts (default 25000,100000,400000)")
    b.add_argument("--steps", type=_positive_int, default=None, help="timed steps per size (>= 1)")
    b.add_argument("--threads", type=_thread_list, default=None,
                   help="thread count, or comma-separated counts each run in turn (default: "
                        "numba's; with --timers 1,2)")
    b.add_argument("--scheme", choices=SCHEME.names, default=SCHEME.default,
                   help="numerical scheme (registry.SCHEME_PRESETS; default: the paper's)")
    b.add_argument("--integrator", choices=INTEGRATOR.names, default=None,
                   help="time integrator (default: the scheme's)")
    b.add_argument("--timers", action="store_true",
                   help="print each phase of the step in ms/step and percent")
    return p


def spin_when_dedicated(threads):
    """In a compute command: OpenMP threads wait spinning (OMP_WAIT_POLICY=ACTIVE) when this
    process has a core for each of its threads and the user set no policy. Sleeping threads take
    tens of microseconds to wake on a virtual machine, at each of the ~50 parallel loops of a step:
    measured on 2 cores at 25k particles, 2 threads, the step took 16 ms passive and 7-10 ms active
    (README, "Speed and memory"). Must run before numba starts its threads."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    import numba
    if USER_WAIT_POLICY is None and (threads or numba.config.NUMBA_NUM_THREADS) <= (cores or 1):
        os.environ["OMP_WAIT_POLICY"] = "ACTIVE"


def cmd_run(args):
    spin_when_dedicated(args.threads)
    from .case import load_case
    from .run import run_case
    case = load_case(args.case)
    progress = {"auto": None, "bar": True, "log": False}[args.progress]
    run_case(case, args.output, threads=args.threads, progress=progress, resume=args.resume,
             checkpoint_minutes=args.checkpoint_minutes, checkpoint_steps=args.checkpoint_steps,
             max_wall_time_s=args.max_wall_time)


def cmd_check(args):
    from .case import load_case
    from .solver import Simulation
    case = load_case(args.case)
    sim = Simulation.from_case(case)
    dt = sim.first_dt()
    c = sim.counts
    buffers = f", {c['inflow']} inflow, {c['outflow']} outflow buffer" if case.open_boundaries else ""
    print(f"case {case.name}: {sim.n} particles ({c['fluid']} fluid, {c['wall']} wall, "
          f"{c['body']} body{buffers})")
    print(f"dx = {case.dx:g} m, h = {sim.h:.6g} m, c0 = {sim.c0:.6g} m/s, first dt = {dt:.4e} s")
    print(f"estimated steps: {math.ceil(case.time.end / dt)} to t = {case.time.end:g} s "
          f"(at the first dt; motion shortens it)")


def cmd_info(args):
    from .io import open_result
    with open_result(args.result) as f:
        m = f["meta"].attrs
        state = (f"partial, to t = {m['t_end']:.6g} s from {m['partial_from']}" if m.get("partial")
                 else "complete")
        print(f"{args.result}: {state}, sphcore {m['sphcore_version']} ({m['git_revision'][:12]})")
        print(f"particles: {m['n_fluid']} fluid, {m['n_wall']} wall, {m['n_body']} body; "
              f"dx = {m['dx']:g} m, h = {m['h']:.6g} m, c0 = {m['c0']:.6g} m/s")
        d = f["diagnostics"]
        t = d["t"][:]
        print(f"time: 0 to {t[-1]:.6g} s in {m['steps']} steps, wall {m['wall_time_s']:.1f} s "
              f"on {m.get('threads', '?')} threads; MLS fallbacks {m['mls_fallbacks']}")
        phases = json.loads(m.get("phase_ms_per_step", "null"))
        if phases:
            total = sum(phases.values())
            print("per step: " + ", ".join(f"{k} {v:.3g} ms ({100 * v / total:.0f} %)" for k, v in
                                          sorted(phases.items(), key=lambda kv: -kv[1]) if v > 0))
        print(f"max |rho/rho0 - 1| = {d['max_density_error'][:].max():.3e}, max speed "
              f"{d['max_speed'][:].max():.4g} m/s, final kinetic energy "
              f"{d['kinetic_energy'][-1]:.4g} J/m")
        print(f"snapshots: {len(f['snapshots'])}; probes: "
              + ", ".join(f"{k} ({f['probes'][k].attrs['kind']}, {len(f['probes'][k]['t'])} samples)"
                          for k in f["probes"]))


def cmd_partial(args):
    from .case import load_case
    from .partial import assemble_partial
    done = assemble_partial(load_case(args.case), args.run_output, args.output)
    print(f"{done['output']}: {done['snapshots']} snapshots and the series to t = {done['t']:.6g} s "
          f"(step {done['steps']}) from {done['checkpoint']}")


def cmd_schema(args):
    from .case import schema_json
    sys.stdout.write(schema_json())


def cmd_view(args):
    from .view import ViewError, view
    try:
        view(args.result, screenshot=args.screenshot, time=args.time)
    except ViewError as err:
        raise CliError(str(err)) from None


def cmd_bench(args):
    from .bench import format_timers, run_bench
    threads = args.threads or ([1, 2] if args.timers else [None])
    spin_when_dedicated(max(t or 0 for t in threads) or None)
    for row in run_bench(sizes=args.sizes, steps=args.steps, threads=threads, scheme=args.scheme,
                         integrator=args.integrator):
        if args.json:
            print(json.dumps(row), flush=True)
            continue
        print(f"{row['particles']:>8d} particles ({row['fluid']} fluid), {row['scheme']} scheme, "
              f"{row['integrator']}, {row['threads']} thread(s): {row['steps']} steps, "
              f"{row['seconds'] / row['steps'] * 1e3:.2f} ms/step, "
              f"{row['particle_steps_per_s'] / 1e6:.3f} M particle-steps/s, "
              f"{row['wall_s_per_simulated_s']:.0f} s per simulated s, "
              f"{row['bytes_per_particle']:.0f} B/particle", flush=True)
        if args.timers:
            print(format_timers(row), flush=True)


COMMANDS = {"run": cmd_run, "check": cmd_check, "info": cmd_info, "partial": cmd_partial,
            "schema": cmd_schema,
            "view": cmd_view, "bench": cmd_bench}


def main(argv=None):
    from .case import CaseError
    from .checkpoint import CheckpointError
    from .io import ResultError
    from .run import RunFailure, RunInterrupted
    from .view import ViewFailed
    try:
        args = build_parser().parse_args(argv)
        COMMANDS[args.command](args)
    except (CliError, CaseError, ResultError, CheckpointError) as err:
        print(f"sphcore: error: {err}", file=sys.stderr)
        return 2
    except RunFailure as err:
        print(f"sphcore: run failed: {err}", file=sys.stderr)
        return 1
    except ViewFailed as err:
        print(f"sphcore: view failed: {err}", file=sys.stderr)
        return 1
    except RunInterrupted as err:
        print(f"sphcore: stopped: {err}", file=sys.stderr)
        return err.exit_code
    except OSError as err:
        print(f"sphcore: error: cannot write {err.filename or 'output'}: {err.strerror or err}; "
              "free space or choose another output folder", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("sphcore: interrupted", file=sys.stderr)
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
