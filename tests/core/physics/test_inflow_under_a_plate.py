"""A stream that enters under a plate (sphcore.openbc, an inflow whose level lies above its top
row): the flume's set-up in small (sphcore.study.flume). dx = 0.02, the gap under the plate
H - T = 0.2 m (10 rows), the plate 0.6 m long from the inflow line, the stream behind it
U = 1 m/s over H = 0.26 m; the inflow at U H / (H - T) = 1.3 m/s with the Bernoulli level
H - (U_in^2 - U^2) / (2 g); the modern scheme unshifted (the flume tier's), to t = 1.5 s.

Under the plate the stream is a channel flow: the time mean of u over 0.15-0.45 m from the inflow
(snapshots from 0.6 s), in the row next to the plate, lies within 3 % of the mean of rows 3-7
below it (a boundary layer could only slow it). That needs a lid of wall particles over the
inflow's buffer and reserve: without it the buffer's top rows have no neighbours above them and
the water enters along the plate as a jet (measured here: 1.59 against 1.31 m/s, +22 %; in the
flume at Fr_T = 1.5, T/dx = 4, +14 to +28 %, which left the step dry where the towed box is wet:
docs/verification.md, "The lid over the inflow"). So `sphcore check` refuses an inflow under a lid
without one; the case without it is run here with that check switched off.
"""

import h5py
import numpy as np
import pytest

from sphcore.case import checks
from sphcore.run import run_case

DX, GAP, H, PLATE, L, U, G = 0.02, 0.2, 0.26, 0.6, 1.6, 1.0, 9.81
U_IN = U * H / GAP
LEVEL = H - (U_IN**2 - U**2) / (2 * G)


def stream_under_a_plate(make_case, lid):
    walls = [{"block": {"box": [[-0.2, -0.06], [L + 0.2, 0.0]]}}]
    if lid:   # over the buffer and its reserve (2 x 3 columns), as thick as the plate's layers
        walls.append({"block": {"box": [[-6 * DX, GAP], [0.0, GAP + 3 * DX]]}})
    return make_case({
        "name": "under-a-plate", "dx": DX, "scheme": "modern", "shifting": {"model": "none"},
        "time": {"end": 1.5, "snapshot_every": 0.1, "probe_every": 0.05},
        "fluid": [{"box": [[0.0, 0.0], [PLATE, GAP]], "velocity": [U_IN, 0.0]},
                  {"box": [[PLATE, 0.0], [L, H]], "velocity": [U, 0.0]}],
        "walls": walls,
        "bodies": [{"name": "plate", "box": [[0.0, GAP], [PLATE, GAP + 0.14]], "layers": 3,
                    "motion": {"velocity": [0.0, 0.0]}}],
        "open_boundaries": [
            {"name": "inlet", "kind": "inflow", "x": 0.0, "z": [0.0, GAP], "velocity": [U_IN, 0.0],
             "layers": 3, "level": round(LEVEL, 6)},
            {"name": "outlet", "kind": "outflow", "x": L, "z": [0.0, 0.4], "layers": 3, "level": H}]})


def row_speeds(path):
    """Time-mean u of the rows under the plate (row 0 next to it), 0.15-0.45 m from the inflow."""
    rows = [[] for _ in range(10)]
    with h5py.File(path) as f:
        for snap in f["snapshots"].values():
            if snap.attrs["t"] < 0.6:
                continue
            x, z, u, kind = (snap[k][()] for k in ("x", "z", "u", "kind"))
            under = (kind == 0) & (x > 0.15) & (x < 0.45)
            for j, row in enumerate(rows):
                row.append(u[under & (np.abs(z - (GAP - (j + 0.5) * DX)) < 0.5 * DX)].mean())
    return np.array([np.mean(r) for r in rows])


@pytest.mark.parametrize("lid", [True, False])
def test_the_stream_under_a_plate_enters_as_a_channel_flow_only_under_a_lid(make_case, tmp_path,
                                                                           monkeypatch, lid):
    if not lid:   # `sphcore check` refuses this case (checks._check_lid): run it anyway to show why
        monkeypatch.setattr(checks, "_check_lid", lambda *args: None)
    path = tmp_path / "plate.h5"
    run_case(stream_under_a_plate(make_case, lid), path, progress=False)
    speeds = row_speeds(path)
    excess = speeds[0] / speeds[3:8].mean() - 1.0
    if lid:
        assert abs(excess) < 0.03, speeds
        assert speeds[3:8].mean() == pytest.approx(U_IN, rel=0.03)   # the gap's flux
    else:
        assert excess > 0.10, speeds                                # the jet along the plate
