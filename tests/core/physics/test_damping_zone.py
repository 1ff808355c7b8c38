"""A standing wave absorbed by a damping zone (sphcore.damping; Altomare et al. 2017).

Water H = 0.3 m deep in a tank 2 m long, dx = 0.025, the paper's model, starts at rest with the
surface of its second sloshing mode, a cos(pi x / 1 m), a = 0.03 m (1.2 dx): antinodes at the
walls and the middle, lambda = 2 m, kH = 0.94, period 2 pi / sqrt(g k tanh kH) = 1.32 s.
Undamped, the surface's standard deviation at the left antinode (x = 0.1 m) falls from 0.0171 m
over 0-1 s to 0.0089 m over 2-3 s (the coarse model's own damping; measured). A zone from
x = 0.5 m (no damping) to the right wall (full from 2 m), beta = 5 1/s, the fluid at rest as its
target, leaves 0.0013 m over 2-3 s (measured; a zone from 1 m at beta = 10 left 0.0029 m, at
beta = 30 0.0033 m: a zone much faster than the wave's period freezes its water and reflects
instead of absorbing). Targets: the damped late standard deviation at most a third of the
undamped one, which keeps at least 0.25 a; the gauge is outside the zone.
"""

import h5py
import numpy as np
import pytest

from sphcore.run import run_case

DX, H, L, A = 0.025, 0.3, 2.0, 0.03
T_END, LATE = 3.0, 2.0
GAUGES = [0.1, 1.0]


def sloshing(make_case, damped):
    case = {
        "name": "sloshing-damped" if damped else "sloshing", "dx": DX,
        "viscosity": {"model": "laminar_sps"},
        "time": {"end": T_END, "snapshot_every": 1.0, "probe_every": 0.02},
        "fluid": [{"box": [[0.0, 0.0], [L, H]], "wave": {"amplitude": A, "wavelength": L}}],
        "walls": [{"tank": {"box": [[0.0, 0.0], [L, 2.0 * H]], "layers": 3, "open_top": True}}],
        "probes": [{"name": "level", "kind": "surface", "x": GAUGES, "z": [0.0, 2.0 * H]}]}
    if damped:
        case["damping_zones"] = [{"name": "right", "x": [0.5, 2.0], "beta": 5.0}]
    return make_case(case)


@pytest.fixture(scope="module")
def runs(make_case, tmp_path_factory):
    out = {}
    for damped in (False, True):
        path = tmp_path_factory.mktemp("slosh") / "slosh.h5"
        run_case(sloshing(make_case, damped), path, progress=False)
        with h5py.File(path) as f:
            out[damped] = (f["probes/level/t"][()], f["probes/level/z_surface"][()])
    return out


def late_std(run, column):
    """The surface's standard deviation over the late window (about its mean: the lattice's
    still level lies a fraction of dx off H)."""
    t, z = run
    return float(z[t >= LATE - 1e-9, column].std())


def test_the_zone_absorbs_the_standing_wave(runs):
    free, damped = late_std(runs[False], 0), late_std(runs[True], 0)
    assert free >= 0.25 * A, (free, damped)
    assert damped <= free / 3.0, (free, damped)
