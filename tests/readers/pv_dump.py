"""Run under ParaView's pvpython (not the project's Python): open an sphcore XDMF sidecar the way
ParaView does, dump what it read, and render one snapshot coloured by pressure.

    pvpython pv_dump.py OUT.xdmf DUMP.npz [--render PNG --step K --width W --height H]

DUMP.npz holds `times` and, for every time step k, `k/points` (n x 3) and `k/<field>` for each
point array ParaView found. The render uses a parallel projection whose camera is written to
DUMP.npz (`camera`: focal x, focal y, parallel scale, width, height) so that a test can project
the particles onto the image: the image is centred on the focal point, and the parallel scale is
half the image height in metres. Points are drawn as square sprites `point_size` pixels wide, in
a two-colour map (blue at the 2nd percentile of the pressure, red at the 98th) on a white
background.
"""

import argparse

import numpy as np
from paraview import servermanager as sm
from paraview.simple import (ColorBy, GetActiveViewOrCreate, GetColorTransferFunction, Hide,
                             Render, SaveScreenshot, Show, XDMFReader)
from vtk.numpy_interface import dataset_adapter as dsa

POINT_SIZE = 3


def read_all(path):
    """The legacy XDMF reader (ParaView's "XDMF Reader"), as `sphcore view` opens the sidecar;
    test_default_xdmf3_reader_opens_the_sidecar checks ParaView's default reader too."""
    reader = XDMFReader(FileNames=[path])
    reader.UpdatePipelineInformation()
    times = list(reader.TimestepValues or [0.0])
    out = {"times": np.asarray(times, dtype=np.float64)}
    for k, t in enumerate(times):
        reader.UpdatePipeline(t)
        data = dsa.WrapDataObject(sm.Fetch(reader))
        out[f"{k}/points"] = np.asarray(data.Points)
        for name in data.PointData.keys():
            out[f"{k}/{name}"] = np.asarray(data.PointData[name])
    return reader, times, out


def render(reader, t, points, p, png, width, height):
    """Snapshot at time t coloured by p, camera on the particles' bounding box (5% margin)."""
    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = [width, height]
    view.ViewTime = t
    view.OrientationAxesVisibility = 0
    view.Background = [1.0, 1.0, 1.0]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    display = Show(reader, view)
    display.SetRepresentationType("Points")
    display.PointSize = POINT_SIZE
    try:
        display.RenderPointsAsSpheres = 0
    except AttributeError:
        pass
    ColorBy(display, ("POINTS", "p"))
    lut = GetColorTransferFunction("p")
    lo, hi = (float(v) for v in np.percentile(p, [2, 98]))   # a few outliers clipped
    if hi <= lo:
        hi = lo + 1.0
    lut.RGBPoints = [lo, 0.0, 0.0, 1.0, hi, 1.0, 0.0, 0.0]
    lut.ColorSpace = "RGB"
    lut.AutomaticRescaleRangeMode = "Never"
    lut.RescaleTransferFunction(lo, hi)
    display.SetScalarBarVisibility(view, False)
    Render(view)                     # the first render resets the camera: set ours after it
    x, y = points[:, 0], points[:, 1]
    cx, cy = 0.5 * (x.min() + x.max()), 0.5 * (y.min() + y.max())
    half_w, half_h = 0.5 * (x.max() - x.min()), 0.5 * (y.max() - y.min())
    scale = 1.05 * max(half_h, half_w * height / width)
    view.CameraParallelProjection = 1
    view.CameraPosition = [cx, cy, 10.0]
    view.CameraFocalPoint = [cx, cy, 0.0]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    view.CameraParallelScale = scale
    Render(view)
    SaveScreenshot(png, view, ImageResolution=[width, height], TransparentBackground=0)
    Hide(reader, view)
    return np.array([cx, cy, scale, width, height, POINT_SIZE], dtype=np.float64)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("xdmf")
    ap.add_argument("dump")
    ap.add_argument("--render", default=None)
    ap.add_argument("--step", type=int, default=-1)
    ap.add_argument("--width", type=int, default=800)
    ap.add_argument("--height", type=int, default=600)
    args = ap.parse_args()
    reader, times, out = read_all(args.xdmf)
    if args.render:
        k = args.step % len(times)
        out["camera"] = render(reader, times[k], out[f"{k}/points"], out[f"{k}/p"], args.render,
                               args.width, args.height)
        out["render_step"] = np.array(k)
    np.savez(args.dump, **out)


if __name__ == "__main__":
    main()
