"""A result file assembled from a run in progress (or stopped): the newest checkpoint's probe and
diagnostic series and the snapshots written before it, so that a long run can be analysed while
it goes on. The file has the layout of a finished result (docs/interfaces.md), its series are
bitwise the first part of the finished run's, and /meta marks it `partial` with the checkpoint it
came from; the run's work folder is only read.
"""

from pathlib import Path

import numpy as np

from . import state as S
from .case import case_sha256
from .checkpoint import CheckpointError, latest_checkpoint
from .io import ResultError, WorkDir, write_result
from .recorder import probe_tables
from .registry import PARTICLE_KIND
from .solver import build_particles, sound_speed


def assemble_partial(case, out_path, dest):
    """Write dest from the work folder of `case` run with output out_path; returns a summary dict.

    ResultError when dest is the run's own output, the work folder holds no checkpoint, or its
    newest checkpoint belongs to another case or sphcore version.
    """
    work = WorkDir(out_path)
    if Path(dest).resolve() == work.out.resolve():
        raise ResultError(f"{dest}: is the run's own output, which the run writes when it ends; "
                          "choose another file for the partial result")
    try:
        data = latest_checkpoint(work.checkpoints, case) if work.checkpoints.is_dir() else None
    except CheckpointError as err:
        raise ResultError(f"{str(err).split(';')[0]}; give the case file and sphcore version "
                          "that the run was started with") from None
    if data is None:
        raise ResultError(f"{work.root}: no checkpoint to assemble from; wait for the run's first "
                          "checkpoint (--checkpoint-minutes / --checkpoint-steps)")
    snapshots = [work.snapshot_path(k) for k in range(int(data["k_snap"]))]
    missing = [p.name for p in snapshots if not p.exists()]
    if missing:
        raise ResultError(f"{work.snapshots}: snapshot {missing[0]} of the checkpoint is missing; "
                          "the work folder is damaged, resume or re-run the case")
    kinds = np.bincount(data["I"][S.KIND], minlength=len(PARTICLE_KIND.options))
    counts = {o.name: int(kinds[o.code]) for o in PARTICLE_KIND}
    clock = data["clock"]
    meta = {"case_yaml": case.source_text, "case_sha256": case_sha256(case),
            "n_fluid": counts["fluid"], "n_wall": counts["wall"], "n_body": counts["body"],
            "n_inflow": counts["inflow"], "n_outflow": counts["outflow"],
            "next_id": int(clock[S.C_NEXT_ID]), "h": case.h_over_dx * case.dx,
            "c0": sound_speed(case, build_particles(case)), "dx": case.dx,
            "steps": int(clock[S.C_STEP]),
            "wall_time_s": float(data["wall_s"]), "mls_fallbacks": int(clock[S.C_FALLBACKS]),
            "partial": True, "partial_from": data["path"].name, "t_end": float(clock[S.C_T])}
    write_result(dest, snapshots, data["diagnostics"], probe_tables(case, data["probes"]), meta)
    return {"output": str(dest), "snapshots": len(snapshots), "t": float(clock[S.C_T]),
            "steps": int(clock[S.C_STEP]), "checkpoint": data["path"].name}
