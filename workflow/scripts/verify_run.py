"""Run one verification case with `sphcore run`; a failed run is a result (an ablation variant or a
scheme that blows up): its one-line diagnosis goes to the status file instead of failing the DAG,
and the comparison reports it as a FAIL. A complete result of the same case file already at the
run path is kept (not re-run). A run stopped from outside (a signal, the wall-time limit) is no
result: the job fails without a status file, and its rerun resumes from the checkpoint."""
import json
import subprocess
import sys
from pathlib import Path

from sphcore.case import case_sha256, load_case
from sphcore.checkpoint import CheckpointError, latest_checkpoint
from sphcore.io import ResultError, open_result
from sphcore.study.verification.table import interrupted

case_path, run, log = snakemake.input.case, Path(snakemake.params.run), Path(snakemake.log[0])
case = load_case(case_path)
sha = case_sha256(case)
status = None
try:
    with open_result(run, case_sha256=sha):
        status = {"ok": True, "reason": "", "reused": True}
except ResultError:
    try:        # resume an interrupted run of this case file; another case's checkpoints start over
        resume = latest_checkpoint(Path(f"{run}.work") / "checkpoints", case) is not None
    except CheckpointError:
        resume = False
    cmd = [snakemake.params.solver, "run", case_path, "-o", str(run), "--threads", str(snakemake.threads),
           "--progress", "log"] + (["--resume"] if resume else [])
    with open(log, "a") as out:
        rc = subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT).returncode
    if interrupted(rc):
        sys.exit(f"{case_path}: sphcore run stopped (exit {rc}) after a checkpoint; rerun the job to resume")
    lines = [ln for ln in log.read_text().splitlines() if ln.strip()]
    status = {"ok": rc == 0, "returncode": rc, "reused": False,
              "reason": "" if rc == 0 else (lines[-1] if lines else f"exit {rc}")}
status["run"] = str(run)
Path(snakemake.output.status).write_text(json.dumps(status, indent=1) + "\n")
