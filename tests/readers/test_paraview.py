"""ParaView opens the XDMF sidecar of a real (tiny) run: every time step has the result's points
and fields, a render coloured by pressure puts colour where the particles are, a corrupted
sidecar is caught, and `sphcore view --screenshot` gives the standard view offscreen.

Skipped (with the reason) where ParaView is absent; `make test-readers` installs it.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from sphcore.view import run_pvpython

from readers_lib import (OUTPUT, check_render, check_xdmf, corrupt_point_count, paraview_dump,
                         messages, paraview_missing, pvpython_command, run_sphcore,
                         tiny_dam_break)

pytestmark = [pytest.mark.readers,
              pytest.mark.skipif(paraview_missing() is not None,
                                 reason=paraview_missing() or "")]


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    folder = tmp_path_factory.mktemp("paraview")
    out = run_sphcore(tiny_dam_break(folder), folder / "out.h5")
    assert out.with_suffix(".xdmf").exists()
    return out


def test_paraview_reads_every_step_and_renders_pressure(tiny_run):
    OUTPUT.mkdir(parents=True, exist_ok=True)
    png = OUTPUT / "paraview_pressure.png"
    png.unlink(missing_ok=True)
    dump = tiny_run.parent / "dump.npz"
    assert check_xdmf(tiny_run.with_suffix(".xdmf"), tiny_run, dump, render=png) == []
    data = dict(np.load(dump))
    assert len(data["times"]) == 3
    assert png.exists() and png.stat().st_size > 1000
    assert check_render(png, data) == []


def test_render_check_catches_a_misplaced_camera(tiny_run, tmp_path):
    """The render check is not vacuous: the same image checked against particles shifted by a
    quarter of the view fails."""
    png = tmp_path / "p.png"
    proc, data = paraview_dump(tiny_run.with_suffix(".xdmf"), tmp_path / "d.npz", render=png)
    assert proc.returncode == 0, messages(proc)
    shifted = dict(data)
    k = int(data["render_step"])
    pts = data[f"{k}/points"].copy()
    pts[:, 0] += 0.5 * data["camera"][2]
    shifted[f"{k}/points"] = pts
    problems = check_render(png, shifted)
    assert problems != [], problems


def test_wrong_point_count_in_the_xdmf_fails(tiny_run, tmp_path):
    bad = corrupt_point_count(tiny_run.with_suffix(".xdmf"), tiny_run.parent / "corrupt.xdmf")
    problems = check_xdmf(bad, tiny_run, tmp_path / "dump.npz")
    assert problems, "a sidecar claiming one point fewer than the result was not caught"
    assert any("points" in p or "could not read" in p or "differs" in p for p in problems)


def test_missing_field_in_the_xdmf_fails(tiny_run, tmp_path):
    import re
    text = tiny_run.with_suffix(".xdmf").read_text()
    bad = tiny_run.parent / "nokind.xdmf"
    bad.write_text(re.sub(r'<Attribute Name="kind".*?</Attribute>', "", text))
    problems = check_xdmf(bad, tiny_run, tmp_path / "dump.npz")
    assert any("'kind'" in p for p in problems), problems


def assert_standard_view(png):
    """Grey wall particles and fluid particles in colour (the background is ParaView's blue
    grey, not neutral)."""
    import matplotlib.image as mpimg
    assert png.exists() and png.stat().st_size > 1000
    img = mpimg.imread(png)[..., :3]
    grey = (np.ptp(img, axis=2) < 0.05) & (img.mean(axis=2) < 0.8) & (img.mean(axis=2) > 0.2)
    colour = np.ptp(img, axis=2) > 0.2
    assert grey.sum() > 200, "no grey wall particles in the standard view"
    assert colour.sum() > 200, "no fluid particles coloured by speed in the standard view"


def test_sphcore_view_screenshot_offscreen(tiny_run):
    OUTPUT.mkdir(parents=True, exist_ok=True)
    shot = OUTPUT / "sphcore_view.png"
    shot.unlink(missing_ok=True)
    exe = shutil.which("sphcore", path=str(Path(sys.executable).parent)) or "sphcore"
    proc = subprocess.run([exe, "view", str(tiny_run), "--screenshot", str(shot)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, messages(proc)
    assert_standard_view(shot)


@pytest.mark.skipif(not shutil.which("paraview"), reason="no `paraview` (GUI) on PATH")
def test_paraview_gui_runs_the_view_script(tiny_run, tmp_path):
    """What `sphcore view OUT.xdmf` launches, made to save its view and exit (--exit)."""
    from sphcore.view import command
    argv, extra = command(tiny_run.with_suffix(".xdmf"), time=0.05)
    shot = tmp_path / "gui.png"
    env = {**os.environ, **extra, "SPHCORE_VIEW_SCREENSHOT": str(shot)}
    proc = subprocess.run(argv + ["--exit"], env=env, capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, messages(proc)
    assert_standard_view(shot)


def test_default_xdmf3_reader_opens_the_sidecar(tiny_run, tmp_path):
    """ParaView's default reader for .xdmf (its Xdmf3 reader) reads the sidecar too (it crashed
    on the X_Y geometry the sidecar used to have)."""
    script = tmp_path / "open.py"
    script.write_text("import sys\nfrom paraview.simple import OpenDataFile\n"
                      "r = OpenDataFile(sys.argv[1])\nprint('reader', r.GetXMLName())\n"
                      "for t in r.TimestepValues:\n"
                      "    r.UpdatePipeline(t)\n"
                      "    print('points', r.GetDataInformation().GetNumberOfPoints())\n")
    proc = run_pvpython(pvpython_command() + [str(script), str(tiny_run.with_suffix(".xdmf"))],
                        timeout=300)
    assert proc.returncode == 0, messages(proc)
    lines = proc.stdout.splitlines()
    assert lines[0].startswith("reader Xdmf3Reader"), lines[0]          # the default one
    assert lines[1:] == ["points 1418"] * 3, proc.stdout                 # every step, all points
