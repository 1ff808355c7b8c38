"""Long runs that survive: kill-and-resume bitwise identity, signals, blow-up checks, integrity."""

import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import h5py
import numpy as np
import pytest

from sphcore.case import parse_case
from sphcore.cli import main
from sphcore.io import ResultError, open_result
from sphcore.run import RunFailure, RunInterrupted, run_case

CASE = """
name: resume-test
dx: 0.02
time: {end: 0.8, snapshot_every: 0.05, probe_every: 0.01}
checkpoint: {every_minutes: 0, every_steps: 100}
fluid:
  - box: [[0.0, 0.0], [0.4, 0.5]]
walls:
  - tank: {box: [[0.0, 0.0], [1.0, 0.8]]}
bodies:
  - name: hull
    box: [[0.5, 0.1], [0.8, 0.7]]
    motion: {velocity: [-0.5, 0.0], ramp: 0.1}
probes:
  - {name: gauge, kind: surface, x: [0.25], z: [0.0, 0.8]}
  - {name: wake, kind: surface, frame: hull, x: [0.0, 0.1], z: [0.0, 0.8]}
  - {name: bottom, kind: pressure, points: [[0.2, 0.02]]}
  - {name: drag, kind: force, body: hull}
"""
CMD = [sys.executable, "-m", "sphcore.cli", "run"]


def datasets(path):
    """{name: array} of every dataset in a result file."""
    out = {}
    with h5py.File(path, "r") as f:
        f.visititems(lambda name, obj: out.__setitem__(name, obj[()])
                     if isinstance(obj, h5py.Dataset) else None)
        out["meta_steps"] = f["meta"].attrs["steps"]
    return out


def assert_identical(a, b):
    da, db = datasets(a), datasets(b)
    assert da.keys() == db.keys()
    differ = [k for k in da if not np.array_equal(da[k], db[k], equal_nan=True)]
    assert not differ, f"datasets differ after resume: {differ[:5]}"


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    folder = tmp_path_factory.mktemp("resume")
    case = folder / "case.yaml"
    case.write_text(CASE)
    out = folder / "reference.h5"
    done = subprocess.run(CMD + [str(case), "-o", str(out), "--threads", "2"], capture_output=True,
                          text=True)
    assert done.returncode == 0, done.stderr
    return case, out


def newest_checkpoint(work):
    """Step of the newest checkpoint in a run's work folder (-1 when there is none)."""
    steps = [int(p.stem[5:]) for p in (work / "checkpoints").glob("ckpt-*.h5")]
    return max(steps, default=-1)


def test_sigkill_at_random_moments_then_resume_is_bitwise_identical(reference, tmp_path):
    """Each kill lands at a random moment after the run has written a checkpoint it had not
    written before, so the kills fall inside the run however fast the machine is."""
    case, ref = reference
    out = tmp_path / "killed.h5"
    work = Path(str(out) + ".work")
    rng = random.Random(20261214)
    kills, seen = 0, -1
    for attempt in range(12):
        proc = subprocess.Popen(CMD + [str(case), "-o", str(out), "--threads", "2", "--resume"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        if kills < 3:
            deadline = time.monotonic() + 120.0
            while proc.poll() is None and newest_checkpoint(work) <= seen \
                    and time.monotonic() < deadline:
                time.sleep(0.01)
            time.sleep(rng.uniform(0.0, 0.2))
            seen = newest_checkpoint(work)
            if proc.poll() is None:
                proc.send_signal(signal.SIGKILL)
                kills += 1
        proc.wait(timeout=120)
        if out.exists():
            break
    assert out.exists(), "the run never completed"
    assert kills >= 2, f"only {kills} kills landed before the run finished"
    assert not work.exists(), "work folder not cleaned after success"
    assert_identical(ref, out)


def test_sigterm_writes_checkpoint_and_resume_matches(reference, tmp_path):
    case, ref = reference
    out = tmp_path / "term.h5"
    proc = subprocess.Popen(CMD + [str(case), "-o", str(out), "--threads", "2"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    work = Path(str(out) + ".work")
    deadline = time.monotonic() + 120.0
    while not work.exists() and time.monotonic() < deadline:   # the signal is watched from here on
        time.sleep(0.05)
    time.sleep(1.0)                                              # and the run is under way
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 128 + signal.SIGTERM, err
    assert "SIGTERM" in err and "--resume" in err
    assert not out.exists()
    assert list((Path(str(out) + ".work") / "checkpoints").glob("ckpt-*.h5"))
    done = subprocess.run(CMD + [str(case), "-o", str(out), "--threads", "2", "--resume"],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert "resuming from" in done.stderr
    assert_identical(ref, out)


def test_leapfrog_run_stopped_by_its_wall_clock_resumes_bitwise_identical(tmp_path):
    """The leapfrog carries its last rates in the state: a run stopped every ~0.3 s of wall time
    and resumed each time ends identical to one uninterrupted run (modern scheme: mDBC and
    shifting too)."""
    case = parse_case(CASE.replace("end: 0.8", "end: 0.3") + "integrator: leapfrog\nscheme: modern\n")
    ref, out = tmp_path / "ref.h5", tmp_path / "stopped.h5"
    run_case(case, ref, threads=2, progress=False)
    stops = 0
    for attempt in range(200):
        try:
            run_case(case, out, threads=2, progress=False, resume=attempt > 0,
                     checkpoint_steps=10, max_wall_time_s=0.3)
            break
        except RunInterrupted:
            stops += 1
    assert stops >= 2, f"only {stops} stops before the run finished"
    assert_identical(ref, out)


def test_partial_result_is_the_first_part_of_the_finished_run(reference, tmp_path, capsys):
    """`sphcore partial` on a stopped run: its snapshots and series are bitwise the first part of
    the uninterrupted run's, and /meta says where it ends; its own output and a foreign case are
    refused in one line."""
    case_path, ref = reference
    case = parse_case(case_path.read_text())
    out, part = tmp_path / "run.h5", tmp_path / "part.h5"
    for attempt in range(200):
        with pytest.raises(RunInterrupted):
            run_case(case, out, threads=2, progress=False, resume=attempt > 0,
                     checkpoint_steps=100, max_wall_time_s=0.3)
        if len(list((tmp_path / "run.h5.work" / "snapshots").glob("*.h5"))) >= 3:
            break
    capsys.readouterr()
    assert main(["partial", str(case_path), str(out), "-o", str(part)]) == 0
    assert "snapshots and the series to t =" in capsys.readouterr().out
    got, full = datasets(part), datasets(ref)
    n = got["diagnostics/t"].size
    assert 0 < n < full["diagnostics/t"].size
    assert len({k.split("/")[1] for k in got if k.startswith("snapshots/")}) >= 3
    for key, value in got.items():
        if key.startswith("snapshots/") or key == "connectivity":
            assert np.array_equal(value, full[key], equal_nan=True), key
        elif key.startswith(("diagnostics/", "probes/")) and key.split("/")[-1] not in ("x", "points"):
            assert np.array_equal(value, full[key][:n], equal_nan=True), key
    with h5py.File(part, "r") as f:
        m = f["meta"].attrs
        last = got["diagnostics/t"][-1]   # the checkpoint lies between two probe samples
        assert m["partial"] and last <= m["t_end"] < last + 0.01 + 1e-9 and m["steps"] > 0
    assert main(["info", str(part)]) == 0
    assert "partial, to t =" in capsys.readouterr().out
    assert main(["partial", str(case_path), str(out), "-o", str(out)]) == 2
    other = tmp_path / "other.yaml"
    other.write_text(CASE.replace("velocity: [-0.5, 0.0]", "velocity: [-0.6, 0.0]"))
    assert main(["partial", str(other), str(out), "-o", str(part)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and "own output" in err[0] and "another case" in err[1]


def test_checkpoints_keep_last_two_and_foreign_one_is_refused(tmp_path, capsys):
    case = parse_case(CASE)
    out = tmp_path / "x.h5"
    with pytest.raises(RunInterrupted):
        run_case(case, out, progress=False, checkpoint_steps=50, max_wall_time_s=1.5)
    steps = sorted(int(p.stem[5:]) for p in (tmp_path / "x.h5.work" / "checkpoints").glob("*.h5"))
    assert len(steps) == 2 and steps[0] % 50 == 0, steps
    capsys.readouterr()
    other = tmp_path / "other.yaml"
    other.write_text(CASE.replace("velocity: [-0.5, 0.0]", "velocity: [-0.6, 0.0]"))
    code = main(["run", str(other), "-o", str(out), "--resume"])
    err = capsys.readouterr().err.strip()
    assert code == 2 and "another case" in err and "\n" not in err


@pytest.mark.parametrize("edit, message", [
    ({"checkpoint: {every_minutes: 0, every_steps: 100}":
      "checks: {density_band: 1.0e-5}"}, "outside rho0"),
    ({"checkpoint: {every_minutes: 0, every_steps: 100}":
      "checks: {dt_min_ratio: 0.999}"}, "time step collapsed"),
    ({"snapshot_every: 0.05": "snapshot_every: 0.05, dt_fixed: 0.004"}, "wall"),
    ({CASE[CASE.index("walls:"):]: ""}, "left the domain"),  # free fall, nothing below
])
def test_blowup_checks_stop_with_diagnosis(tmp_path, edit, message):
    text = CASE
    for old, new in edit.items():
        assert old in text
        text = text.replace(old, new)
    out = tmp_path / "blow.h5"
    with pytest.raises(RunFailure) as err:
        run_case(parse_case(text), out, progress=False)
    msg = str(err.value)
    assert message in msg, msg
    assert "\n" not in msg and "step" in msg
    assert not out.exists() and not Path(str(out) + ".tmp").exists()
    assert (tmp_path / "blow.h5.work" / "failure.h5").exists()


def test_nonfinite_state_is_caught(tmp_path):
    from sphcore import state as S
    from sphcore.guards import Guard
    from sphcore.solver import Simulation
    sim = Simulation.from_case(parse_case(CASE))
    guard = Guard(sim)
    assert guard.check() is None
    sim.F[S.U, 7] = np.nan
    msg = guard.check()
    assert msg and "non-finite" in msg and f"particle {int(sim.I[S.PID, 7])}" in msg


def test_wall_time_limit_exits_3_with_checkpoint(tmp_path, capsys):
    case = tmp_path / "c.yaml"
    case.write_text(CASE)
    code = main(["run", str(case), "-o", str(tmp_path / "w.h5"), "--max-wall-time", "0.000001"])
    err = capsys.readouterr().err
    assert code == 3 and "wall-time limit" in err
    assert list((tmp_path / "w.h5.work" / "checkpoints").glob("ckpt-*.h5"))


def test_integrity_and_write_errors(tmp_path, capsys, monkeypatch):
    case_path = tmp_path / "c.yaml"
    case_path.write_text(CASE.replace("end: 0.8", "end: 0.12"))
    out = tmp_path / "ok.h5"
    assert main(["run", str(case_path), "-o", str(out)]) == 0
    capsys.readouterr()
    case = parse_case(case_path.read_text())
    from sphcore.case import case_sha256
    open_result(out, case_sha256(case)).close()
    with pytest.raises(ResultError, match="another case"):
        open_result(out, "0" * 64)
    before = out.read_bytes()
    # disk full in the middle of the run: one line, exit 1, the earlier result untouched
    import sphcore.callbacks as run_module

    def full(*args, **kwargs):
        raise OSError(28, "No space left on device", str(out) + ".work/snapshots/00001.h5")
    calls = {"n": 0}
    real = run_module.write_snapshot_file

    def second_fails(*args, **kwargs):
        calls["n"] += 1
        return full() if calls["n"] == 2 else real(*args, **kwargs)
    monkeypatch.setattr(run_module, "write_snapshot_file", second_fails)
    assert main(["run", str(case_path), "-o", str(out)]) == 1
    err = capsys.readouterr().err.strip().splitlines()[-1]
    assert err.startswith("sphcore: error: cannot write") and "No space left" in err
    assert out.read_bytes() == before
    monkeypatch.undo()
    # an unwritable output place is refused before any computation: a parent that is a file ...
    blocker = tmp_path / "afile"
    blocker.write_text("")
    assert main(["run", str(case_path), "-o", str(blocker / "x.h5")]) == 2
    assert "cannot write" in capsys.readouterr().err


@pytest.mark.skipif(os.geteuid() == 0, reason="root ignores folder permissions")
def test_read_only_folder_is_refused(tmp_path, capsys):
    case_path = tmp_path / "c.yaml"
    case_path.write_text(CASE)
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    try:
        assert main(["run", str(case_path), "-o", str(ro / "x.h5")]) == 2
        assert "cannot write" in capsys.readouterr().err
    finally:
        ro.chmod(0o700)


STREAM = """
name: resume-stream
dx: 0.02
time: {end: 0.8, snapshot_every: 0.1, probe_every: 0.02}
checkpoint: {every_minutes: 0}
fluid:
  - {box: [[0.0, 0.0], [0.4, 0.1]], velocity: [1.0, 0.0]}
walls:
  - block: {box: [[-0.2, -0.06], [0.6, 0.0]]}
open_boundaries:
  - {name: inlet, kind: inflow, x: 0.0, z: [0.0, 0.1], velocity: [1.0, 0.0], layers: 3}
  - {name: outlet, kind: outflow, x: 0.4, z: [0.0, 0.3], layers: 3}
probes:
  - {name: level, kind: surface, x: [0.2], z: [0.0, 0.3]}
  - {name: q, kind: flux, x: [0.11, 0.31], z: [0.0, 0.3]}
"""


def test_open_boundaries_interrupted_and_resumed_are_bitwise_identical(tmp_path):
    """Buffers, created and removed particles, ids and the refill schedule go through the
    checkpoints: a run stopped by its wall-time limit again and again and resumed each time
    equals the uninterrupted run."""
    case = parse_case(STREAM)
    ref = tmp_path / "ref.h5"
    t0 = time.perf_counter()
    run_case(case, ref, threads=2, progress=False)
    # slices of an eighth of the uninterrupted run (at least 0.2 s): about 8 stops on any machine
    # (a fixed 0.2 s needed over 60 slices on a slow, shared 2-core machine)
    slice_s = max(0.2, (time.perf_counter() - t0) / 8.0)
    out = tmp_path / "stopped.h5"
    stops = 0
    for attempt in range(200):
        try:
            run_case(case, out, threads=2, progress=False, resume=attempt > 0,
                     max_wall_time_s=slice_s)
            break
        except RunInterrupted:
            stops += 1
    assert out.exists() and stops >= 2, stops
    assert_identical(ref, out)
    with h5py.File(ref) as f:
        n0 = len(f["snapshots/00000/id"])
        for name, snap in f["snapshots"].items():
            ids = snap["id"][()]
            assert len(np.unique(ids)) == len(ids) and np.all(np.diff(ids) > 0), name
        last = f["snapshots"][sorted(f["snapshots"])[-1]]
        assert last["id"][()].max() >= n0 + 100      # the inflow created particles, new ids
        assert 0 not in set(last["kind"][()][last["id"][()] < 20 * 5])   # the first fluid left
