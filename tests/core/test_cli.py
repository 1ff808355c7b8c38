"""The command line refuses bad input with one line on stderr, exit 2, and no output file."""

import json
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

from sphcore.cli import main

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "dam_break.yaml"

TINY = """
name: tiny
dx: 0.05
time: {end: 0.02, snapshot_every: 0.01, probe_every: 0.005}
fluid:
  - box: [[0.0, 0.0], [0.5, 0.3]]
walls:
  - tank: {box: [[0.0, 0.0], [1.0, 0.6]]}
probes:
  - {name: gauge, kind: surface, x: [0.25], z: [0.0, 0.6]}
  - {name: p, kind: pressure, points: [[0.25, 0.05]]}
"""


def one_error_line(capsys, argv):
    code = main(argv)
    err = capsys.readouterr().err.strip()
    assert code == 2, f"exit code {code}, stderr {err!r}"
    assert "\n" not in err and "Traceback" not in err, err
    return err


@pytest.mark.parametrize("text, key", [
    ("", "empty"),
    ("name: [unclosed", "YAML"),
    (TINY.replace("dx: 0.05", "dx: -0.05"), "dx"),
    (TINY.replace("dx: 0.05", "dx: 0.05\nbogus: 1"), "bogus"),
    (TINY.replace("end: 0.02", "end: fast"), "time.end"),
    (TINY.replace("kind: pressure", "kind: thermometer"), "probes[1].kind"),
    (TINY.replace("dx: 0.05", "dx: 0.05\ngravity: [0.0, 0.0]"), "eos.coef_sound"),   # c0 = 0
    (TINY.replace("dx: 0.05", "dx: 0.05\nboundary: {velocity: no_slip}"), "boundary.velocity"),
])
def test_run_refuses_bad_case(tmp_path, capsys, text, key):
    case = tmp_path / "case.yaml"
    case.write_text(text)
    out = tmp_path / "out.h5"
    err = one_error_line(capsys, ["run", str(case), "-o", str(out)])
    assert key in err, err
    assert not out.exists() and not Path(str(out) + ".tmp").exists()
    assert not Path(str(out) + ".work").exists()       # nor a work folder


def test_run_refuses_missing_file_and_bad_flags(tmp_path, capsys):
    assert "nope.yaml" in one_error_line(capsys, ["run", str(tmp_path / "nope.yaml"), "-o", "x.h5"])
    assert "--threads" in one_error_line(capsys, ["run", str(EXAMPLE), "-o", "x.h5",
                                                  "--threads", "0"])
    assert "-o" in one_error_line(capsys, ["run", str(EXAMPLE)])
    assert not (Path.cwd() / "x.h5").exists()


def test_info_refuses_incomplete_file(tmp_path, capsys):
    bad = tmp_path / "bad.h5"
    with h5py.File(bad, "w") as f:
        f.create_group("meta")
    assert "incomplete" in one_error_line(capsys, ["info", str(bad)])
    text = tmp_path / "text.h5"
    text.write_text("not hdf5")
    assert "HDF5" in one_error_line(capsys, ["info", str(text)])


def test_run_check_info_end_to_end(tmp_path):
    case = tmp_path / "tiny.yaml"
    case.write_text(TINY)
    out = tmp_path / "tiny.h5"
    cmd = [sys.executable, "-m", "sphcore.cli"]
    check = subprocess.run(cmd + ["check", str(case)], capture_output=True, text=True)
    assert check.returncode == 0, check.stderr
    assert "first dt" in check.stdout and "particles" in check.stdout
    run = subprocess.run(cmd + ["run", str(case), "-o", str(out), "--threads", "1"],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "done" in run.stderr.splitlines()[-1]
    assert out.exists() and out.with_suffix(".xdmf").exists()
    info = subprocess.run(cmd + ["info", str(out)], capture_output=True, text=True)
    assert info.returncode == 0 and "complete" in info.stdout, info.stderr
    with h5py.File(out) as f:
        assert f["meta"].attrs["complete"]
        assert f["meta"].attrs["case_yaml"] == TINY
        assert len(f["snapshots"]) == 3
        assert f["probes/gauge/z_surface"].shape == (5, 1)
        assert set(f["snapshots/00000"]) == {"x", "z", "u", "w", "rho", "p", "kind", "id", "xz"}
        snap = f["snapshots/00000"]
        assert np.array_equal(snap["xz"][()], np.column_stack([snap["x"][()], snap["z"][()]]))
        assert np.array_equal(f["connectivity"][()], np.arange(len(snap["x"])))


@pytest.mark.parametrize("data", [b"\x00\xff\xfe\x00binary", b"name: caf\xe9\n", b"\x00\x01\x02\x03"])
def test_run_refuses_binary_or_non_utf8_case(tmp_path, capsys, data):
    case = tmp_path / "case.yaml"
    case.write_bytes(data)
    out = tmp_path / "out.h5"
    err = one_error_line(capsys, ["run", str(case), "-o", str(out)])
    assert err.startswith(f"sphcore: error: {case}: ") and ("UTF-8" in err or "YAML" in err), err
    assert not out.exists()


def test_schema_command_prints_the_published_schema(capsys):
    assert main(["schema"]) == 0
    printed = capsys.readouterr().out
    assert json.loads(printed)["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert printed == (ROOT / "docs" / "case.schema.json").read_text(), \
        "docs/case.schema.json is stale: run `sphcore schema > docs/case.schema.json`"


@pytest.mark.parametrize("flag, message", [
    (["--sizes", "abc"], "argument --sizes: expected an integer, got 'abc'"),
    (["--sizes", "25000,5"], "argument --sizes: must be >= 100, got 5"),
    (["--steps", "0"], "argument --steps: must be >= 1, got 0"),
    (["--threads", "1,0"], "argument --threads: must be >= 1, got 0"),
    (["--integrator", "euler"], "argument --integrator: invalid choice: 'euler'"),
])
def test_bench_flags_are_checked_before_any_run(flag, message, capsys):
    assert main(["bench", *flag]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith(f"sphcore: error: {message}") and "\n" not in err


@pytest.mark.parametrize("scheme", ["paper", "modern"])
def test_bench_cases_are_valid_near_their_target_sizes(scheme):
    """Each default size gives a case that sphcore accepts (a whole number of dx across the tank)
    with a particle count within 2 % of the target."""
    from sphcore import bench
    from sphcore.case import parse_case
    from sphcore.geometry import build_particles
    for target in bench.DEFAULT_SIZES:
        case = parse_case(bench.case_text(bench.dx_for(target), scheme))
        assert build_particles(case).x.size == pytest.approx(target, rel=0.02)
