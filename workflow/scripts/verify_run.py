"""Run one verification case with `sphcore run`; a failed run is a result (an ablation variant or a
scheme that blows up): its one-line diagnosis goes to the status file instead of failing the DAG,
and the comparison reports it as a FAIL. A complete result of the same case file already at the
run path is kept (not re-run)."""
import json
import subprocess
from pathlib import Path

from sphcore.case import case_sha256, load_case
from sphcore.io import ResultError, open_result

case_path, run, log = snakemake.input.case, Path(snakemake.params.run), Path(snakemake.log[0])
sha = case_sha256(load_case(case_path))
status = None
try:
    with open_result(run, case_sha256=sha):
        status = {"ok": True, "reason": "", "reused": True}
except ResultError:
    cmd = [snakemake.params.solver, "run", case_path, "-o", str(run), "--threads", str(snakemake.threads),
           "--progress", "log"]
    with open(log, "w") as out:
        rc = subprocess.run(cmd, stdout=out, stderr=subprocess.STDOUT).returncode
    lines = [ln for ln in log.read_text().splitlines() if ln.strip()]
    status = {"ok": rc == 0, "returncode": rc, "reused": False,
              "reason": "" if rc == 0 else (lines[-1] if lines else f"exit {rc}")}
status["run"] = str(run)
Path(snakemake.output.status).write_text(json.dumps(status, indent=1) + "\n")
