"""The standard view of an sphcore result in ParaView: fluid particles coloured by velocity
magnitude, walls and body (particle kind != 0) in grey, 2D camera on the whole tank.

Runs inside ParaView (it is what `sphcore view` launches):
    pvpython particles_view.py OUT.xdmf [--time T] [--screenshot PNG] [--size W H]
    paraview --script=particles_view.py        (interactive; ParaView passes no arguments to
                                                the script: the file from $SPHCORE_VIEW_FILE,
                                                the time from $SPHCORE_VIEW_TIME, and a PNG to
                                                $SPHCORE_VIEW_SCREENSHOT if set)
Without --time the last snapshot is shown. The sidecar is opened with ParaView's "XDMF Reader"
(its default Xdmf3 reader reads it too).
"""

import argparse
import os
import sys

from paraview.simple import (Calculator, ColorBy, GetActiveViewOrCreate,
                             GetColorTransferFunction, GetScalarBar, GetTimeKeeper, Render,
                             RenameSource, ResetCamera, SaveScreenshot, SetActiveSource, Show,
                             Threshold, XDMFReader)

GREY = [0.55, 0.55, 0.55]


def parse(argv):
    ap = argparse.ArgumentParser(prog="particles_view.py")
    ap.add_argument("xdmf", nargs="?", default=os.environ.get("SPHCORE_VIEW_FILE"))
    ap.add_argument("--time", type=float, default=os.environ.get("SPHCORE_VIEW_TIME"),
                    help="snapshot time (default: the last snapshot)")
    ap.add_argument("--screenshot", default=None, help="save this PNG and exit")
    ap.add_argument("--size", type=int, nargs=2, default=[1200, 700], metavar=("W", "H"))
    args = ap.parse_args(argv)
    if not args.xdmf:
        ap.error("no XDMF file (argument or $SPHCORE_VIEW_FILE)")
    return args


def build(xdmf, time=None):
    reader = XDMFReader(FileNames=[os.path.abspath(xdmf)])
    RenameSource(os.path.basename(xdmf), reader)
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues or [0.0])
    t = times[-1] if time is None else min(times, key=lambda v: abs(v - time))

    fluid = Threshold(Input=reader, Scalars=["POINTS", "kind"], LowerThreshold=0,
                      UpperThreshold=0)
    RenameSource("fluid", fluid)
    speed = Calculator(Input=fluid, ResultArrayName="speed", Function="sqrt(u^2+w^2)")
    RenameSource("speed", speed)
    solid = Threshold(Input=reader, Scalars=["POINTS", "kind"], LowerThreshold=1,
                      UpperThreshold=127)
    RenameSource("walls and body", solid)

    view = GetActiveViewOrCreate("RenderView")
    view.OrientationAxesVisibility = 0
    view.InteractionMode = "2D"
    # the time keeper, not the animation scene: setting the scene's time from a start-up
    # script blocks ParaView 5.11's GUI
    GetTimeKeeper().Time = t
    view.ViewTime = t

    walls = Show(solid, view)
    walls.SetRepresentationType("Points")
    walls.PointSize = 3
    ColorBy(walls, None)
    walls.AmbientColor = GREY
    walls.DiffuseColor = GREY

    shown = Show(speed, view)
    shown.SetRepresentationType("Points")
    shown.PointSize = 3
    ColorBy(shown, ("POINTS", "speed"))
    lut = GetColorTransferFunction("speed")
    lut.ApplyPreset("Turbo", True)
    speed.UpdatePipeline(t)
    lo, hi = speed.PointData["speed"].GetRange()
    lut.RescaleTransferFunction(0.0, max(hi, 1e-6))
    shown.SetScalarBarVisibility(view, True)
    bar = GetScalarBar(lut, view)
    bar.Title = "velocity magnitude (m/s)"
    bar.ComponentTitle = ""

    SetActiveSource(reader)
    Render(view)
    view.CameraPosition = [0.0, 0.0, 1.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelProjection = 1
    ResetCamera(view)
    Render(view)
    return view


def main(argv):
    args = parse(argv)
    view = build(args.xdmf, args.time)
    screenshot = args.screenshot or os.environ.get("SPHCORE_VIEW_SCREENSHOT")
    if screenshot:
        SaveScreenshot(screenshot, view, ImageResolution=list(args.size))


# under `paraview --script` sys.argv is ParaView's own command line: take the file from the
# environment there, and the arguments under pvpython
main(sys.argv[1:] if os.environ.get("SPHCORE_VIEW_FILE") is None else [])
