"""Per-phase wall-time counters of the jitted time loop (`sphcore bench --timers`).

`integrate.advance` reads the processor's cycle counter (LLVM's `readcyclecounter`, the TSC on
x86-64) around each phase of a step and adds the difference to `timers[phase]`; a few cycles a
phase, so it is always on. The counters never feed back into the state: results do not depend on
them. Ticks become seconds by the ratio of ticks to `time.perf_counter` over the timed interval.
On machines without a user-readable cycle counter (anything but x86-64) `ticks` returns 0 and the
breakdown is reported as unavailable.
"""

import platform

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.core import cgutils
from numba.extending import intrinsic

# the phases of a step, in the order they run (`breakdown` adds "python", the time outside them)
PHASES = ("sort", "filter", "mdbc", "eos", "interact", "sps_accept", "dt_limit", "predictor",
          "corrector", "shifting", "bodies", "open_boundaries", "damping")
(T_SORT, T_FILTER, T_MDBC, T_EOS, T_INTERACT, T_SPS, T_DT, T_PREDICTOR, T_CORRECTOR, T_SHIFTING,
 T_BODIES, T_OPEN, T_DAMPING) = range(len(PHASES))
N_TIMERS = len(PHASES)

AVAILABLE = platform.machine().lower() in ("x86_64", "amd64")


@intrinsic
def _readcyclecounter(typingctx):
    def codegen(context, builder, signature, args):
        fn = cgutils.get_or_insert_function(builder.module, ir.FunctionType(ir.IntType(64), []),
                                            "llvm.readcyclecounter")
        return builder.call(fn, [])
    return types.int64(), codegen


if AVAILABLE:
    @njit(cache=True)
    def ticks():
        """The processor's cycle counter."""
        return _readcyclecounter()
else:
    @njit(cache=True)
    def ticks():
        """No user-readable cycle counter here: always 0."""
        return 0


@njit(cache=True, inline="always")
def lap(timers, phase, t0):
    """Add the ticks since t0 to timers[phase]; returns the current ticks."""
    t1 = ticks()
    timers[phase] += t1 - t0
    return t1


def zeros():
    """A fresh set of counters."""
    return np.zeros(N_TIMERS, dtype=np.int64)


def breakdown(timers, ticks_elapsed, wall_s, steps):
    """{phase: ms per step} of the counters accumulated over an interval of wall_s seconds and
    ticks_elapsed ticks (both read around it), over `steps` steps, with "python" the rest of the
    interval; None where no cycle counter is available."""
    if not AVAILABLE or ticks_elapsed <= 0 or steps <= 0:
        return None
    ms = 1e3 * wall_s / ticks_elapsed / steps
    out = {name: ms * int(timers[k]) for k, name in enumerate(PHASES)}
    out["python"] = max(1e3 * wall_s / steps - sum(out.values()), 0.0)
    return out
