"""The smoke study through the SLURM profile, checked against a local run (`make test-slurm`).

Needs a SLURM cluster whose `sbatch`/`squeue`/`scancel` work from here (tests/slurm/cluster.sh
up). Steps:
  1. two copies of the working tree (tracked and not-ignored files) under WORK/local and
     WORK/slurm: the study writes everything under results/smoke/ (its `study` key) relative
     to where it runs, so the two runs cannot share a tree;
  2. the local run: --profile workflow/profiles/default;
  3. the SLURM run: --profile workflow/profiles/slurm, unchanged; the profile's site variable
     TRANSOM_SLURM_PARTITION comes from the environment, and the executor plugin's status
     command is squeue (the test cluster has no accounting database, so no sacct). During the
     run the longest simulate job is interrupted on three attempts, each once it has written
     a checkpoint: `scancel --signal=TERM` (what SLURM's --signal=TERM@300 does before the time
     limit), SIGKILL of the solver process (no warning), a plain `scancel`; the fourth attempt
     (the profile's last retry) must resume and finish;
  4. checks: both runs succeeded; every file of the local run exists in the SLURM run; every
     dataset of every results/smoke/runs/*.h5 is bitwise identical (datasets only: attributes hold
     wall times); after SIGTERM the solver exited 143 with a checkpoint; every retry resumed
     from a checkpoint; no SLURM job ran longer than its time limit and no case needed more
     than its request (the table printed).
Both runs use config/smoke.yaml and tests/slurm/checkpoints.yaml (a checkpoint every 1.2 s).
Exit 0 when all checks pass, 1 otherwise (each failure on its own line), 2 on bad usage.
"""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
SNAKEMAKE = str(BIN / "snakemake")
CONFIGS = ["config/smoke.yaml", "tests/slurm/checkpoints.yaml"]
OUT = "results/smoke"   # the smoke study's folder (config/smoke.yaml's `study` key)
SLURM_ARGS = ["--slurm-status-command", "squeue", "--slurm-init-seconds-before-status-checks", "5",
              "--slurm-keep-successful-logs", "--verbose"]   # --verbose: the sbatch calls
TIMEOUT_S = 1200
SIM_PREFIX = "rule_simulate_wildcards_"


NAME = Path(sys.argv[0]).stem or "smoke_slurm"


def log(msg):
    print(f"{NAME}: {msg}", flush=True)


def fail(msg):
    print(f"{NAME}: error: {msg}", file=sys.stderr)
    sys.exit(2)


def sh(args, **kw):
    return subprocess.run(args, capture_output=True, text=True, **kw)


def copy_tree(dest):
    """The working tree's tracked and untracked-but-not-ignored files, into dest."""
    if dest.exists():
        shutil.rmtree(dest)
    res = sh(["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others",
              "--exclude-standard"])
    if res.returncode != 0:
        fail(f"git ls-files failed in {ROOT}: {res.stderr.strip()}")
    for rel in filter(None, res.stdout.split("\0")):
        src = ROOT / rel
        if not src.is_file():
            continue   # deleted in the working tree
        (dest / rel).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(src, dest / rel)


# ---- SLURM queries -------------------------------------------------------------------------

def simulate_jobs(run_id):
    """{jobid: (case, state)} of this run's simulate jobs that squeue still knows (MinJobAge)."""
    res = sh(["squeue", "--states=all", "--noheader", "--format=%i|%T|%j|%k"], timeout=30)
    jobs = {}
    for line in res.stdout.splitlines():
        parts = line.strip().split("|")
        if len(parts) == 4 and parts[2] == run_id and parts[3].startswith(SIM_PREFIX):
            jobs[parts[0]] = (parts[3][len(SIM_PREFIX):], parts[1])
    return jobs


def solver_pids(jobid):
    """PIDs of the `sphcore run` processes of a job (scontrol listpids)."""
    res = sh(["scontrol", "listpids", jobid], timeout=30)
    pids = []
    for line in res.stdout.splitlines()[1:]:
        pid = line.split()[0] if line.split() else ""
        try:
            cmd = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if any(c.endswith(b"sphcore") for c in cmd) and b"run" in cmd:
            pids.append(int(pid))
    return pids


def job_record(jobid):
    """`scontrol show job -o JOBID` as a dict (empty if SLURM forgot it)."""
    res = sh(["scontrol", "show", "job", "-o", jobid], timeout=30)
    rec = {}
    for tok in res.stdout.split():
        if "=" in tok:
            k, v = tok.split("=", 1)
            rec.setdefault(k, v)
    return rec


def minutes(slurm_time):
    """SLURM [D-]HH:MM:SS / MM:SS -> minutes (float)."""
    days = 0
    if "-" in slurm_time:
        d, slurm_time = slurm_time.split("-", 1)
        days = int(d)
    parts = [int(p) for p in slurm_time.split(":")]
    while len(parts) < 3:
        parts.insert(0, 0)
    h, m, s = parts
    return days * 1440 + h * 60 + m + s / 60.0


def newest_checkpoint_step(tree, case):
    folder = tree / OUT / "runs" / f"{case}.h5.work" / "checkpoints"
    steps = [int(m.group(1)) for p in folder.glob("ckpt-*.h5")
             if (m := re.fullmatch(r"ckpt-(\d+)\.h5", p.name))]
    return max(steps, default=None)


# ---- the runs ------------------------------------------------------------------------------

def run_local(tree, cores):
    cmd = [SNAKEMAKE, "--profile", "workflow/profiles/default", "--cores", str(cores),
           "--configfile", *CONFIGS]
    log(f"local run in {tree}: {' '.join(cmd[1:])}")
    t0 = time.time()
    with open(tree / "snakemake.log", "w") as out:
        rc = subprocess.run(cmd, cwd=tree, stdout=out, stderr=subprocess.STDOUT,
                            timeout=TIMEOUT_S).returncode
    log(f"local run: exit {rc} in {time.time() - t0:.0f} s")
    return rc


class Interrupter:
    """Interrupts the attempts of one simulate job while the SLURM run goes on: attempt 1 gets
    `scancel --signal=TERM` (SLURM's time-limit warning), attempt 2 a SIGKILL of the solver
    process (no warning: the OOM killer, a crash), attempt 3 a plain `scancel`; attempt 4 (the
    profile's last retry) must finish. Each is sent once the attempt has written a checkpoint
    newer than the one it started from, so that every attempt makes progress."""

    ACTIONS = {1: "TERM", 2: "KILL", 3: "CANCEL"}

    def __init__(self, tree, case, log_path):
        self.tree, self.case, self.log_path = tree, case, log_path
        self.run_id = None
        self.sent = []          # (attempt, action, jobid, checkpoint step when sent, result)
        self.attempts = {}      # case -> [jobid, ...] in submission order
        self.records = {}       # jobid -> latest scontrol record
        self.base_step = {}     # jobid -> newest checkpoint step when first seen running
        self.solver_logs = {}   # jobid -> the case's solver log as last read during the job

    def poll(self):
        if self.run_id is None:
            m = re.search(r"SLURM run ID: (\S+)", self.log_path.read_text(errors="replace"))
            if not m:
                return
            self.run_id = m.group(1)
        jobs = simulate_jobs(self.run_id)
        for jobid in sorted(jobs, key=lambda j: [int(x) for x in re.findall(r"\d+", j)]):
            case, state = jobs[jobid]
            ids = self.attempts.setdefault(case, [])
            if jobid not in ids:
                ids.append(jobid)
            rec = job_record(jobid)
            if rec:
                self.records[jobid] = rec
            # Snakemake deletes a rule's log before each attempt: keep each attempt's copy,
            # the last one read before the next attempt of the case was submitted
            if jobid == ids[-1] and state != "PENDING":
                solver_log = self.tree / OUT / "logs/simulate" / f"{case}.log"
                try:
                    self.solver_logs[jobid] = solver_log.read_text(errors="replace")
                except OSError:
                    pass
            if state != "RUNNING" or case != self.case:
                continue
            step = newest_checkpoint_step(self.tree, case)
            self.base_step.setdefault(jobid, step)
            attempt = ids.index(jobid) + 1
            action = self.ACTIONS.get(attempt)
            if action is None or any(s[0] == attempt for s in self.sent):
                continue
            if step is None or step == self.base_step[jobid]:
                continue
            if action == "KILL":
                pids = solver_pids(jobid)
                for pid in pids:
                    os.kill(pid, signal.SIGKILL)
                result = f"kill -KILL {pids}" if pids else "no solver process found"
            else:
                cmd = ["scancel", "--signal=TERM", jobid] if action == "TERM" else ["scancel", jobid]
                res = sh(cmd, timeout=30)
                result = f"{' '.join(cmd)}: exit {res.returncode} {res.stderr.strip()}".strip()
            log(f"{case} attempt {attempt} (job {jobid}, newest checkpoint step {step}): {result}")
            self.sent.append((attempt, action, jobid, step, result))


def run_slurm(tree, case, partition):
    cmd = [SNAKEMAKE, "--profile", "workflow/profiles/slurm", "--configfile", *CONFIGS,
           *SLURM_ARGS]
    env = dict(os.environ, TRANSOM_SLURM_PARTITION=partition)
    log(f"SLURM run in {tree}: TRANSOM_SLURM_PARTITION={partition} {' '.join(cmd[1:])}")
    t0 = time.time()
    log_path = tree / "snakemake.log"
    inter = Interrupter(tree, case, log_path)
    with open(log_path, "w") as out:
        proc = subprocess.Popen(cmd, cwd=tree, stdout=out, stderr=subprocess.STDOUT, env=env)
        try:
            while proc.poll() is None:
                if time.time() - t0 > TIMEOUT_S:
                    log(f"SLURM run: stopping it after {TIMEOUT_S} s")
                    proc.terminate()
                    proc.wait(120)
                    break
                inter.poll()
                time.sleep(0.5)
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.wait()
    inter.poll()   # the final records
    log(f"SLURM run: exit {proc.returncode} in {time.time() - t0:.0f} s")
    return proc.returncode, inter


# ---- checks --------------------------------------------------------------------------------

def result_files(tree):
    base = tree / OUT
    return {str(p.relative_to(base)) for p in base.rglob("*")
            if p.is_file() and ".h5.work" not in str(p)}


def compare_h5(a, b):
    """Differences between the datasets of two HDF5 files (names, dtype, shape, bytes)."""
    import h5py
    import numpy as np

    def datasets(f):
        out = {}
        f.visititems(lambda n, o: out.__setitem__(n, o) if isinstance(o, h5py.Dataset) else None)
        return out

    diffs = []
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        da, db = datasets(fa), datasets(fb)
        if set(da) != set(db):
            diffs.append(f"datasets differ: only local {sorted(set(da) - set(db))[:5]}, "
                         f"only SLURM {sorted(set(db) - set(da))[:5]}")
        for name in sorted(set(da) & set(db)):
            x, y = da[name][()], db[name][()]
            x, y = np.asarray(x), np.asarray(y)
            if x.dtype != y.dtype or x.shape != y.shape or x.tobytes() != y.tobytes():
                diffs.append(f"{name}: not bitwise identical")
    return diffs, len(da)


def check_sbatch_calls(log_path, cases, config, partition):
    """Each simulate sbatch call has the profile's --signal, the partition, the threads and
    memory of the config and the time limit the rule computes; returns the problems."""
    import yaml
    profile = yaml.safe_load((ROOT / "workflow/profiles/slurm/profile.yaml").read_text())
    extra = profile["set-resources"]["simulate"]["slurm_extra"].strip("'\"")
    sim = config["simulate"]
    calls = {}
    for line in log_path.read_text(errors="replace").splitlines():
        m = re.search(r"sbatch call: (sbatch .*--comment '?" + SIM_PREFIX + r"([^' ]+).*)", line)
        if m:
            calls.setdefault(m.group(2), []).append(m.group(1))
    problems = []
    for case in cases:
        if not calls.get(case):
            problems.append(f"{case}: no simulate sbatch call in {log_path}")
            continue
        for call in calls[case]:
            want = {"signal": re.escape(extra), "partition": rf"-p {re.escape(partition)}\b",
                    "threads": rf"--cpus-per-task[= ]{sim['threads']}\b",
                    "memory": rf"--mem[= ]{sim['mem_mb']}\b"}
            for what, pattern in want.items():
                if not re.search(pattern, call.replace("'", "")):
                    problems.append(f"{case}: sbatch call without {what} ({pattern}): {call}")
    n = sum(len(c) for c in calls.values())
    log(f"{n} simulate sbatch calls, each with {extra}, -p {partition}, "
        f"--cpus-per-task={sim['threads']}, --mem {sim['mem_mb']}" if not problems else
        f"{n} simulate sbatch calls: {len(problems)} problems")
    return problems


def runtime_table(cases, estimates, records, attempts, local_tree):
    """Prints case, request, estimate, local run, SLURM attempts; returns the problems found."""
    problems = []
    rows = []
    for case in cases:
        bench = local_tree / OUT / "benchmarks/simulate" / f"{case}.tsv"
        local_s = float(bench.read_text().splitlines()[1].split("\t")[0])
        jobs = attempts.get(case, [])
        if not jobs:
            problems.append(f"{case}: no SLURM simulate job seen")
            continue
        limits = set()
        used = []
        for jobid in jobs:
            rec = records.get(jobid, {})
            limit, run = rec.get("TimeLimit", "?"), rec.get("RunTime", "?")
            state, code = rec.get("JobState", "?"), rec.get("ExitCode", "?")
            limits.add(limit)
            used.append(f"{jobid}:{state}/{code}/{run}")
            if limit != "?" and run != "?" and minutes(run) > minutes(limit):
                problems.append(f"{case}: job {jobid} ran {run}, longer than its limit {limit}")
        limit = limits.pop() if len(limits) == 1 else "?"
        total = sum(minutes(records[j]["RunTime"]) * 60 for j in jobs
                    if records.get(j, {}).get("RunTime"))
        if limit == "?":
            problems.append(f"{case}: time limit unknown or not the same for every attempt")
        elif max(local_s, total) > minutes(limit) * 60:
            problems.append(f"{case}: needs {max(local_s, total):.0f} s, more than its request "
                            f"{limit}")
        rows.append((case, limit, estimates[case], local_s, total, len(jobs), " ".join(used)))
    print("\nsimulate jobs: requested runtime (SLURM time limit) vs measured. estimate: the "
          "planned compute time (particle-steps / planning_rate, before safety factor, floor "
          "and SIGTERM lead); local: the uninterrupted run's benchmark; SLURM: all attempts")
    print(f"{'case':18s} {'request':>8s} {'estim. s':>8s} {'local s':>8s} {'SLURM s':>8s} "
          f"{'jobs':>4s}  job:state/exit/runtime ...")
    for case, limit, est, local_s, total, n, used in rows:
        print(f"{case:18s} {limit:>8s} {est:8.1f} {local_s:8.1f} {total:8.0f} {n:4d}  {used}")
    print()
    return problems


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--work", default="results/slurm-test",
                    help="folder for the two copies of the tree (default: results/slurm-test)")
    ap.add_argument("--partition", default=os.environ.get("SLURM_TEST_PARTITION", "debug"),
                    help="the test cluster's partition, passed as TRANSOM_SLURM_PARTITION")
    ap.add_argument("--cores", type=int, default=2, help="cores of the local run (default: 2)")
    args = ap.parse_args(argv)
    if args.cores < 1:
        fail(f"--cores {args.cores}: must be at least 1")
    for tool in ("sbatch", "squeue", "scancel", "scontrol"):
        if not shutil.which(tool):
            fail(f"{tool} not found: start the test cluster (tests/slurm/cluster.sh up)")
    if sh(["sinfo", "--noheader"], timeout=30).returncode != 0:
        fail("sinfo fails: no SLURM cluster answers (tests/slurm/cluster.sh up; SLURM_CONF?)")

    sys.path.insert(0, str(ROOT))
    import yaml
    from sphcore.study import transom
    from snakemake.utils import update_config
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    for name in CONFIGS:
        update_config(config, yaml.safe_load((ROOT / name).read_text()))
    from sphcore.study.cost import particle_steps
    cases = transom.study_cases(config)
    target = max(cases, key=lambda name: particle_steps(cases[name]))   # interrupted three times

    work_dir = (ROOT / args.work).resolve()
    local, slurm = work_dir / "local", work_dir / "slurm"
    copy_tree(local)
    copy_tree(slurm)
    problems = []
    if run_local(local, args.cores) != 0:
        problems.append(f"the local run failed (see {local / 'snakemake.log'})")
    rc, inter = run_slurm(slurm, target, args.partition)
    if rc != 0:
        problems.append(f"the SLURM run failed (see {slurm / 'snakemake.log'})")

    # the simulate jobs were submitted with the profile's signal and the rule's resources
    problems += check_sbatch_calls(slurm / "snakemake.log", cases, config, args.partition)

    # every output of the local run exists in the SLURM run
    missing = sorted(result_files(local) - result_files(slurm))
    if missing:
        problems.append(f"missing in the SLURM run: {', '.join(missing[:10])}")
    leftovers = sorted(str(p) for p in (slurm / OUT / "runs").glob("*.h5.work"))
    if leftovers:
        problems.append(f"work folders left (a run did not finish): {leftovers}")
    n_files = len(result_files(local))

    # bitwise identical simulation results
    n_sets = 0
    runs = sorted((local / OUT / "runs").glob("*.h5"))
    for h5 in runs:
        other = slurm / OUT / "runs" / h5.name
        if not other.exists():
            continue
        diffs, n = compare_h5(h5, other)
        n_sets += n
        problems += [f"{h5.name}: {d}" for d in diffs]
        log(f"{h5.name}: {n} datasets, {'bitwise identical' if not diffs else 'DIFFERENT'}")

    # preemption: each attempt interrupted after a checkpoint, retried, resumed
    jobs = inter.attempts.get(target, [])
    print(f"\npreemption of {target}:")
    for i, jobid in enumerate(jobs, 1):
        rec = inter.records.get(jobid, {})
        sent = [x for x in inter.sent if x[2] == jobid]
        slurm_log = slurm / ".snakemake/slurm_logs/rule_simulate" / target / f"{jobid}.log"
        text = slurm_log.read_text(errors="replace") if slurm_log.exists() else ""
        m = re.search(r"returned non-zero exit status (-?\d+)|died with <Signals\.(\w+)", text)
        solver_exit = (m.group(1) or m.group(2)) if m else \
            ("0" if rec.get("JobState") == "COMPLETED" else "?")
        events = [l for l in inter.solver_logs.get(jobid, "").splitlines()
                  if "resuming from" in l or "stopped:" in l or ": done," in l]
        print(f"  attempt {i}: job {jobid} {rec.get('JobState', '?')} "
              f"ExitCode={rec.get('ExitCode', '?')} solver exit {solver_exit}; "
              f"sent: {sent[0][4] if sent else '-'}")
        for e in events:
            print(f"      {e}")
        action = Interrupter.ACTIONS.get(i)
        if action and not sent:
            problems.append(f"{target}: attempt {i} ended before a checkpoint: {action} not sent")
        if i > 1 and not any("resuming from" in e for e in events):
            problems.append(f"{target}: attempt {i} (job {jobid}) did not resume from a checkpoint")
        if action == "TERM" and sent:
            if solver_exit != "143" or not any("stopped: SIGTERM" in e for e in events):
                problems.append(f"{target}: after SIGTERM the solver exited {solver_exit} "
                                "without its SIGTERM checkpoint (expected exit 143)")
    if len(jobs) != len(Interrupter.ACTIONS) + 1 or \
            inter.records.get(jobs[-1] if jobs else "", {}).get("JobState") != "COMPLETED":
        problems.append(f"{target}: {len(jobs)} attempts, expected {len(Interrupter.ACTIONS)} "
                        "interrupted ones and a last one COMPLETED")
    others = {c: len(j) for c, j in inter.attempts.items() if c != target and len(j) != 1}
    if others:
        problems.append(f"cases retried without being interrupted: {others}")

    threads = config["simulate"]["threads"]
    rate = config["simulate"]["planning_rate"] * threads
    estimates = {c: particle_steps(cases[c]) / rate for c in cases}
    problems += runtime_table(sorted(cases), estimates, inter.records, inter.attempts, local)

    if problems:
        for p in problems:
            print(f"smoke_slurm: FAIL: {p}", file=sys.stderr)
        return 1
    log(f"PASS: {n_files} result files in both runs; {n_sets} datasets of {len(runs)} runs "
        f"bitwise identical; {target} interrupted {len(inter.sent)} times and resumed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
