"""`sphcore view` without ParaView: bad input and an absent ParaView give one line and exit 2;
the launcher builds the commands it documents. (The real view is in test_paraview.py.)"""

import pytest

from sphcore import view as V
from sphcore.cli import main

pytestmark = pytest.mark.readers


def one_line_error(capsys):
    err = capsys.readouterr().err.strip()
    assert err.startswith("sphcore: error: ") and "\n" not in err, err
    return err


def test_missing_file(tmp_path, capsys):
    assert main(["view", str(tmp_path / "missing.xdmf")]) == 2
    assert "no such file" in one_line_error(capsys)


def test_not_a_result(tmp_path, capsys):
    case = tmp_path / "case.yaml"
    case.write_text("name: x\n")
    assert main(["view", str(case)]) == 2
    assert "expected an XDMF sidecar" in one_line_error(capsys)


def test_bad_time_flag(tmp_path, capsys):
    (tmp_path / "out.xdmf").write_text("<Xdmf/>")
    assert main(["view", str(tmp_path / "out.xdmf"), "--time", "soon"]) == 2
    one_line_error(capsys)


@pytest.mark.parametrize("flags", [[], ["--screenshot", "shot.png"]])
def test_paraview_absent(tmp_path, capsys, monkeypatch, flags):
    (tmp_path / "out.xdmf").write_text("<Xdmf/>")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setattr(V.shutil, "which", lambda name: None)
    assert main(["view", "out.h5", *flags]) == 2
    assert "ParaView not found" in one_line_error(capsys)


def test_commands(tmp_path):
    xdmf = tmp_path / "out.xdmf"
    everything = lambda name: f"/usr/bin/{name}"   # noqa: E731
    argv, extra = V.command(xdmf, time=0.25, which=everything, env={"DISPLAY": ":0"})
    assert argv == ["paraview", f"--script={V.SCRIPT}"]
    assert extra == {"SPHCORE_VIEW_FILE": str(xdmf), "SPHCORE_VIEW_TIME": "0.25"}
    argv, _ = V.command(xdmf, screenshot="s.png", time=0.5, which=everything, env={"DISPLAY": ":0"})
    assert argv[:3] == ["pvpython", str(V.SCRIPT), str(xdmf)] and argv[-2:] == ["--time", "0.5"]
    argv, _ = V.command(xdmf, screenshot="s.png", which=everything, env={})
    assert argv[0] == "xvfb-run" and "pvpython" in argv
    argv, _ = V.command(xdmf, screenshot="s.png", which=lambda n: None if n == "xvfb-run"
                        else f"/usr/bin/{n}", env={})
    assert argv[:2] == ["pvpython", "--force-offscreen-rendering"]
    assert V.SCRIPT.is_file()
