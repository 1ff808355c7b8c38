"""Still water in a tank (reference 4.1): 1 m x 0.5 m of water, dx = 0.02 (25 particles deep),
laminar + SPS, MLS every 30 steps, run to t = 2 s through run_case (the result file's probes,
diagnostics and snapshots are what is checked).

What a correct solver gives, and why the tolerances:
- pressure: the weight of the column, p = rho0 g (H - z). Time-averaged over 1.5 - 2 s (25
  probe samples; the acoustic/settling oscillation has a std of ~1 %). The mean sits ~2.5 % above
  hydrostatic: the SPH pressure gradient -sum m (P_i/rho_i^2 + P_j/rho_j^2) grad W is not exactly
  grad P on a (disordered) particle set at h = 1.3 dx (on the square lattice its consistency sum
  is 1.0105, test_kernels), so the pressure that balances gravity differs from rho0 g depth by a
  few %. Tolerance 4 %: a missing term or factor (one-sided pressure sum, wrong g, wrong B
  scaling of the equilibrium) is off by far more.
- residual speed: the square start lattice is not a stable arrangement of SPH particles under a
  positive pressure (it relaxes towards a disordered, more hexagonal packing; Colagrossi et al.
  2012); this happens in a doubly periodic box without gravity or walls just as well, so it is a
  property of the start, not of the walls. The relaxation peaks at about 0.06 sqrt(gH) near
  t = 1 s and decays slowly with nu = 1e-6. Bound on 1.5 - 2 s: max speed < 0.06 sqrt(gH),
  rms < 0.015 sqrt(gH) (measured ~0.045 and ~0.01). An unbalanced pressure or a sign error gives
  O(sqrt(gH)).
- surface probe (threshold sphcore.probes.SURFACE_THRESHOLD): still level within dx/4 on
  average; single samples within dx/2 (the relaxation ripples the surface by ~0.15 dx).
"""

import math

import h5py
import numpy as np
import pytest

from sphcore.run import run_case

DX, H, LX, G, RHO0 = 0.02, 0.5, 1.0, 9.81, 1000.0
T_END, WINDOW = 2.0, 1.5
Z_PROBE = 0.1  # 5 dx above the bottom: a full kernel of fluid around it


@pytest.fixture(scope="module")
def still(make_case, tmp_path_factory):
    case = make_case({
        "name": "still-water", "dx": DX, "viscosity": {"model": "laminar_sps"},
        "density_filter": {"model": "mls", "every": 30},
        "time": {"end": T_END, "snapshot_every": 0.5, "probe_every": 0.02},
        "fluid": [{"box": [[0.0, 0.0], [LX, H]]}],
        "walls": [{"tank": {"box": [[0.0, 0.0], [LX, 0.8]], "layers": 3, "open_top": True}}],
        "probes": [
            {"name": "level", "kind": "surface", "frame": "fixed", "x": [0.25, 0.5, 0.75], "z": [0.0, 0.8]},
            {"name": "bottom", "kind": "pressure", "frame": "fixed",
             "points": [[0.25, Z_PROBE], [0.5, Z_PROBE], [0.75, Z_PROBE]]}]})
    path = tmp_path_factory.mktemp("still") / "still.h5"
    run_case(case, path, progress=False)
    out = {}
    with h5py.File(path, "r") as f:
        out["meta"] = dict(f["meta"].attrs)
        out["t"] = f["probes/bottom/t"][:]
        out["p"] = f["probes/bottom/p"][:]
        out["level"] = f["probes/level/z_surface"][:]
        out["diag"] = {k: f["diagnostics"][k][:] for k in f["diagnostics"]}
        out["snaps"] = [{k: g[k][:] for k in g} | {"t": g.attrs["t"]}
                        for g in (f["snapshots"][name] for name in sorted(f["snapshots"]))]
    return out


def late(still):
    return still["t"] >= WINDOW - 1e-9


def test_bottom_pressure_is_hydrostatic(still):
    p = still["p"][late(still)]
    ref = RHO0 * G * (H - Z_PROBE)
    mean = p.mean(axis=0) / ref - 1.0
    print(f"pressure probes at z = {Z_PROBE}: mean p / (rho0 g (H - z)) - 1 = {mean}, "
          f"std {p.std(axis=0) / ref}")
    assert np.all(np.abs(mean) < 0.04), \
        f"time-averaged probe pressure error {mean} of rho0 g (H - z) = {ref:.0f} Pa (tolerance 4 %)"


def test_kernel_free_bottom_pressure(still):
    """Least-squares line p(z) through the particles' EOS pressures in the central half of the
    tank, extrapolated to the bottom face, against rho0 g H (no interpolation kernel involved)."""
    errs = []
    for s in still["snaps"]:
        if s["t"] < WINDOW - 1e-9:
            continue
        sel = (s["kind"] == 0) & (s["x"] > 0.25) & (s["x"] < 0.75) & (s["z"] < 0.8 * H)
        slope, p0 = np.polyfit(s["z"][sel], s["p"][sel], 1)
        errs.append((p0 / (RHO0 * G * H) - 1.0, -slope / (RHO0 * G) - 1.0))
    errs = np.array(errs)
    print(f"extrapolated bottom pressure error {errs[:, 0]}, gradient error {errs[:, 1]}")
    assert np.all(np.abs(errs) < 0.04), f"bottom pressure / gradient error {errs} (tolerance 4 %)"


def test_surface_probe_reads_still_level(still):
    level = still["level"]
    first = (level[0] - H) / DX
    mean = (level[late(still)].mean(axis=0) - H) / DX
    worst = np.max(np.abs(level - H)) / DX
    print(f"surface probe - still level: t = 0 {first} dx, mean over 1.5-2 s {mean} dx, worst {worst:.3f} dx")
    assert np.all(np.abs(first) < 0.25), f"surface probe at t = 0 reads {first} dx off the still level (tol dx/4)"
    assert np.all(np.abs(mean) < 0.25), f"surface probe mean reads {mean} dx off the still level (tol dx/4)"
    assert worst < 0.5, f"a surface sample is {worst:.3f} dx off the still level (tolerance dx/2)"


def test_residual_speed(still):
    diag, c = still["diag"], math.sqrt(G * H)
    sel = diag["t"] >= WINDOW - 1e-9
    vmax = diag["max_speed"][sel].max() / c
    last = still["snaps"][-1]
    fl = last["kind"] == 0
    rms = math.sqrt(np.mean(last["u"][fl] ** 2 + last["w"][fl] ** 2)) / c
    peak = diag["max_speed"].max() / c
    print(f"max speed over 1.5-2 s {vmax:.4f} sqrt(gH) (peak {peak:.4f}), rms at t = {last['t']:.2f} s {rms:.4f} sqrt(gH)")
    assert vmax < 0.06, f"max speed {vmax:.4f} sqrt(gH) over 1.5-2 s (tolerance 0.06)"
    assert rms < 0.015, f"rms speed {rms:.4f} sqrt(gH) at the end (tolerance 0.015)"


def test_fluid_stays_in_the_tank_and_mass_is_conserved(still):
    meta, diag = still["meta"], still["diag"]
    n = int(meta["n_fluid"])
    m = RHO0 * DX ** 2
    for s in still["snaps"]:
        fl = s["kind"] == 0
        assert fl.sum() == n, f"t = {s['t']}: {fl.sum()} fluid particles, expected {n}"
        zmin, xmin, xmax = s["z"][fl].min(), s["x"][fl].min(), s["x"][fl].max()
        assert zmin > 0.0, f"t = {s['t']}: a fluid particle at z = {zmin:.4g}, below the bottom face z = 0"
        assert 0.0 < xmin and xmax < LX, f"t = {s['t']}: fluid x in [{xmin:.4g}, {xmax:.4g}], outside the walls [0, {LX}]"
    mass = diag["mass"]
    assert np.all(mass == mass[0]), f"fluid mass varies: {mass.min()!r} .. {mass.max()!r}"
    assert abs(mass[0] - n * m) <= n * 1e-15 * n * m, f"fluid mass {mass[0]!r}, N m = {n * m!r}"
