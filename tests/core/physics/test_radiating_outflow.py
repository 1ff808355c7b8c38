"""A long wave leaving a stream through its outflow (sphcore.openbc): Flather's (1976) radiating
level against a level held fixed.

A stream 0.2 m deep at U = 0.3 m/s (Froude number 0.21) runs 2 m from an inflow to an outflow over
a floor, dx = 0.02, the paper's model. At t = 0 its surface carries a hump, a cos(pi (x - 1) / 2)
with a = 0.03 m (1.5 dx, 0.15 H), half a wavelength of 4 m long (kH = 0.31, a long wave), the water
at U everywhere. The hump splits into two long waves of a/2 that travel at c + U and c - U,
c = sqrt(g H) = 1.40 m/s: the downstream one reaches the outflow at about 0.6 s, the upstream one
the inflow (which holds the flux, a wall for the perturbation) at 0.9 s and, reflected, the outflow
at 2.1 s. From 2.5 s to 4 s:
- a fixed level reflects each wave (coefficient -1 for a pressure-release end): the channel
  still holds them, the surface's rms departure from H over the gauges 0.27 a (measured);
- the radiating level lets them out: what stays is the reflected part (0 for a linear long wave;
  the hump is 0.15 H high and 13 H long) and the gauge's noise: 0.087 a (measured; the level
  in the buffer's mean velocity instead of its flux gave 0.085 a).
Target: the radiating channel's late rms departure at most 1/2.5 of the fixed one's, and at most
a/10.
The radiating channel's mean level over that window is back within dx/4 of H (the hump's water has
left); the fixed one still holds the reflected trough.
"""

import h5py
import numpy as np
import pytest

from sphcore.run import run_case

DX, H, L, U, A = 0.02, 0.2, 2.0, 0.3, 0.03
T_END, LATE = 4.0, 2.5
GAUGES = [0.3, 0.7, 1.0, 1.3, 1.7]


def channel(make_case, radiating):
    outlet = {"name": "outlet", "kind": "outflow", "x": L, "z": [0.0, 2.5 * H], "layers": 3, "level": H}
    if radiating:
        outlet["mean_velocity"] = U
    return make_case({
        "name": "long-wave", "dx": DX, "viscosity": {"model": "laminar_sps"},
        "time": {"end": T_END, "snapshot_every": 1.0, "probe_every": 0.02},
        "fluid": [{"box": [[0.0, 0.0], [L, H]], "velocity": [U, 0.0],
                   "wave": {"amplitude": A, "wavelength": 2.0 * L, "phase_deg": -90.0}}],
        "walls": [{"block": {"box": [[-0.2, -0.06], [L + 0.2, 0.0]]}}],
        "open_boundaries": [
            {"name": "inlet", "kind": "inflow", "x": 0.0, "z": [0.0, H], "velocity": [U, 0.0], "layers": 3},
            outlet],
        "probes": [{"name": "level", "kind": "surface", "x": GAUGES, "z": [0.0, 2.5 * H]}]})


@pytest.fixture(scope="module")
def runs(make_case, tmp_path_factory):
    out = {}
    for radiating in (False, True):
        path = tmp_path_factory.mktemp("wave") / "wave.h5"
        run_case(channel(make_case, radiating), path, progress=False)
        with h5py.File(path) as f:
            t, z = f["probes/level/t"][()], f["probes/level/z_surface"][()]
        out[radiating] = (t, z)
    return out


def test_the_hump_is_there_and_splits(runs):
    # at 0.2 s the middle gauge still reads most of the hump, the outer ones less (split waves)
    t, z = runs[False]
    k = int(np.argmin(np.abs(t - 0.2)))
    assert z[k, GAUGES.index(1.0)] - H >= 0.6 * A
    assert z[k, 0] - H < 0.5 * A and z[k, -1] - H < 0.7 * A


def test_radiating_outflow_lets_the_long_wave_out(runs):
    # rms of the surface about the still level H over the late window and the gauges
    rms = {}
    for radiating, (t, z) in runs.items():
        late = t >= LATE - 1e-9
        rms[radiating] = float(np.sqrt(np.mean((z[late] - H) ** 2)))
    assert rms[False] >= 0.2 * A, rms                       # the fixed level keeps the wave
    assert rms[True] <= min(rms[False] / 2.5, 0.1 * A), rms


def test_radiating_level_returns_to_the_still_depth(runs):
    # the hump's water has left; the fixed level's channel still holds the reflected trough
    t, z = runs[True]
    late = t >= LATE - 1e-9
    assert np.all(np.abs(z[late].mean(axis=0) - H) <= 0.25 * DX), (z[late].mean(axis=0) - H) / DX
