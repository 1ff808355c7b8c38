"""`sphcore view`: a result's particles in ParaView, in the standard view of
workflow/report/particles_view.py (fluid coloured by velocity magnitude, walls and body grey).

A thin launcher: `paraview --script=...` for the interactive view, or `pvpython ... --screenshot`
for a PNG without a window (under `xvfb-run` when there is no display: Debian's ParaView renders
through X). ParaView itself is not a dependency of sphcore.
"""

import os
import shutil
import subprocess
from pathlib import Path

# the script lives with the workflow's report files (editable install / checkout)
SCRIPT = Path(__file__).resolve().parents[1] / "workflow" / "report" / "particles_view.py"
INSTALL_HINT = "install ParaView (Debian: apt-get install paraview python3-paraview)"


class ViewError(Exception):
    """Bad input or no ParaView: reported as one line, exit code 2."""


class ViewFailed(Exception):
    """ParaView started but failed: reported as one line, exit code 1."""


def sidecar(path):
    """The XDMF file to open: the path itself, or the sidecar of a result .h5."""
    path = Path(path)
    if path.suffix == ".h5":
        path = path.with_suffix(".xdmf")
    elif path.suffix != ".xdmf":
        raise ViewError(f"{path}: expected an XDMF sidecar (OUT.xdmf) or a result (OUT.h5)")
    if not path.is_file():
        raise ViewError(f"{path}: no such file (`sphcore run CASE -o OUT.h5` writes OUT.xdmf)")
    return path.resolve()


def command(xdmf, screenshot=None, time=None, which=None, env=None):
    """(argv, extra environment) that opens xdmf in ParaView."""
    which = which or shutil.which
    env = os.environ if env is None else env
    if not SCRIPT.is_file():
        raise ViewError(f"{SCRIPT}: ParaView script missing (run from a transom-sph checkout)")
    extra = {}
    if screenshot is None:
        if not which("paraview"):
            raise ViewError(f"ParaView not found (no `paraview` on PATH); {INSTALL_HINT}")
        argv = ["paraview", f"--script={SCRIPT}"]
        extra["SPHCORE_VIEW_FILE"] = str(xdmf)
        if time is not None:
            extra["SPHCORE_VIEW_TIME"] = repr(float(time))
        return argv, extra
    if not which("pvpython"):
        raise ViewError(f"ParaView not found (no `pvpython` on PATH); {INSTALL_HINT}")
    argv = ["pvpython", str(SCRIPT), str(xdmf), "--screenshot", str(Path(screenshot).resolve())]
    if time is not None:
        argv += ["--time", repr(float(time))]
    if not env.get("DISPLAY"):
        if which("xvfb-run"):
            argv = ["xvfb-run", "-a", "-s", "-screen 0 1280x1024x24"] + argv
        else:  # an offscreen (EGL/OSMesa) build of ParaView needs no X server
            argv.insert(1, "--force-offscreen-rendering")
    return argv, extra


# what Debian's ParaView prints when its X connection fails at window creation: seen now and then
# on a loaded machine with a live X server, and gone on the next try
X_CONNECTION_LOST = "bad X server connection"
PVPYTHON_TRIES = 3


def run_pvpython(argv, env=None, timeout=None):
    """subprocess.run of a pvpython command, tried again (up to PVPYTHON_TRIES) only where
    ParaView lost its X connection while creating its window."""
    for _ in range(PVPYTHON_TRIES):
        proc = subprocess.run(argv, env=env, capture_output=True, text=True, timeout=timeout)
        if proc.returncode == 0 or X_CONNECTION_LOST not in proc.stdout + proc.stderr:
            break
    return proc


def _last_message(text):
    """The last line of ParaView's output that is not part of a stack trace."""
    lines = [ln.strip() for ln in text.splitlines()
             if ln.strip() and " 0x" not in ln and "Stack trace" not in ln]
    return lines[-1] if lines else "no message"


def view(path, screenshot=None, time=None):
    """Open a result in ParaView (interactive), or save its standard view to a PNG."""
    xdmf = sidecar(path)
    if screenshot is not None and not Path(screenshot).resolve().parent.is_dir():
        raise ViewError(f"{screenshot}: its folder does not exist")
    argv, extra = command(xdmf, screenshot, time)
    env = {**os.environ, **extra}
    if screenshot is None:
        code = subprocess.run(argv, env=env).returncode
        if code != 0:
            raise ViewFailed(f"ParaView exited with code {code}")
        return
    proc = run_pvpython(argv, env)
    if proc.returncode != 0 or not Path(screenshot).is_file():
        raise ViewFailed(f"pvpython exited with code {proc.returncode} without a screenshot: "
                         + _last_message(proc.stdout + "\n" + proc.stderr))
