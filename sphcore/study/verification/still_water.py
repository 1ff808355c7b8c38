"""Still water in a tank against hydrostatics, p = rho0 g (H - z) (docs/verification.md,
"Reference solutions"): probe and particle pressures, surface level, residual motion, wall order."""

from __future__ import annotations

import math

import numpy as np

from sphcore.study.verification.table import G, _fig, _save, read_run, row


def still_water_rows(run, spec) -> list:
    """Hydrostatic pressure, surface level, residual speed and wall order of the still tank."""
    H, dx, rho0 = spec["depth_m"], spec["dx_m"], 1000.0
    w0, tol = spec["window_start_s"], spec["tolerances"]
    name = "still water"
    rows = []
    pr = run["probes"]["pressure"]
    late = pr["t"] >= w0 - 1e-9
    zs = pr["points"][:, 1]
    ref = rho0 * G * (H - zs)
    errs = pr["p"][late].mean(axis=0) / ref - 1.0
    for z, e in zip(zs, errs):
        rows.append(row(name, f"mean probe pressure at z = {z:.2f} m / rho0 g (H - z)", 1.0 + e, 1.0,
                        tol["pressure_rel"], "rel", "-", "time mean over the settled window"))
    grads, bottoms = [], []
    for s in run["snaps"]:
        if s["t"] < w0 - 1e-9:
            continue
        sel = (s["kind"] == 0) & (s["x"] > 0.25) & (s["x"] < 0.75) & (s["z"] < 0.8 * H)
        slope, p0 = np.polyfit(s["z"][sel], s["p"][sel], 1)
        grads.append(-slope / (rho0 * G))
        bottoms.append(p0 / (rho0 * G * H))
    rows.append(row(name, "pressure gradient -dp/dz / (rho0 g), particles, central half",
                    float(np.mean(grads)), 1.0, tol["pressure_rel"], "rel", "-",
                    "least squares over the fluid particles' EOS pressure, snapshots in the window"))
    rows.append(row(name, "bottom pressure (line extrapolated to z = 0) / rho0 g H",
                    float(np.mean(bottoms)), 1.0, tol["pressure_rel"], "rel", "-"))
    lv = run["probes"]["level"]
    late = lv["t"] >= w0 - 1e-9
    rows.append(row(name, "mean surface level - H, gauges", float(np.nanmean(lv["z_surface"][late]) - H) / dx,
                    0.0, tol["level_over_dx"], "abs", "dx", "threshold 0.4 gauge (sphcore.probes)"))
    d = run["diag"]
    c = math.sqrt(G * H)
    late = d["t"] >= w0 - 1e-9
    rows.append(row(name, "max particle speed in the window / sqrt(gH)", float(d["max_speed"][late].max()) / c,
                    0.0, tol["max_speed_over_sqrt_gh"], "max", "-",
                    "square start lattice relaxes (tests/core/physics/test_still_water.py)"))
    last = run["snaps"][-1]
    fl = last["kind"] == 0
    rms = math.sqrt(np.mean(last["u"][fl] ** 2 + last["w"][fl] ** 2)) / c
    rows.append(row(name, f"rms speed at t = {last['t']:.1f} s / sqrt(gH)", rms, 0.0,
                    tol["rms_speed_over_sqrt_gh"], "max", "-"))
    ke = d["kinetic_energy"]
    rows.append(row(name, "kinetic energy at the end / its peak", float(ke[-1] / ke.max()) if ke.max() > 0 else 0.0,
                    0.0, tol["ke_end_over_peak"], "max", "-", "the relaxation's energy must decay"))
    # order near the walls: distance of fluid to the nearest wall particle, drift of the wall layer
    s0 = run["snaps"][0]
    walls = np.c_[s0["x"][s0["kind"] == 1], s0["z"][s0["kind"] == 1]]
    fl0 = s0["kind"] == 0
    x0, z0 = s0["x"][fl0], s0["z"][fl0]
    near = (x0 < 2.6 * dx) | (x0 > spec["length_m"] - 2.6 * dx) | (z0 < 2.6 * dx)
    dmin, drift = np.inf, 0.0
    for s in run["snaps"]:
        f = s["kind"] == 0
        pts = np.c_[s["x"][f], s["z"][f]]
        for chunk in np.array_split(np.arange(len(pts)), max(1, len(pts) // 400)):
            d2 = ((pts[chunk, None, :] - walls[None, :, :]) ** 2).sum(-1).min(axis=1)
            dmin = min(dmin, float(np.sqrt(d2.min())))
        disp = np.hypot(s["x"][f][near] - x0[near], s["z"][f][near] - z0[near])
        drift = max(drift, float(np.sqrt(np.mean(disp ** 2))))
    rows.append(row(name, "closest fluid-wall particle distance over the run / dx", dmin / dx, 0.0,
                    tol["min_wall_distance_over_dx"], "min", "dx",
                    "start: 1 dx; below dx/2 the dynamic boundary let fluid in"))
    rows.append(row(name, "rms drift of the near-wall fluid (within 2h of a wall) / dx", drift / dx,
                    0.0, tol["near_wall_drift_over_dx"], "max", "dx", "largest over the snapshots"))
    return rows


def still_water_figure(run, spec, out_png, out_pdf=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    H, dx = spec["depth_m"], spec["dx_m"]
    fig, ax = plt.subplots(1, 3, figsize=(12, 3.6))
    s = run["snaps"][-1]
    f = s["kind"] == 0
    ax[0].plot(s["p"][f] / 1000.0, s["z"][f], ".", ms=2, alpha=0.4, label=f"particles, t = {s['t']:.1f} s")
    z = np.linspace(0, H, 50)
    ax[0].plot(1000 * G * (H - z) / 1000.0, z, "k-", label="rho0 g (H - z)")
    ax[0].set(xlabel="p [kPa]", ylabel="z [m]", title="pressure profile")
    ax[0].legend(fontsize=7)
    d = run["diag"]
    ax[1].semilogy(d["t"], d["kinetic_energy"] / (1000 * dx**2 * G * H), "-")
    ax[1].set(xlabel="t [s]", ylabel="KE / (m g H) [particles]", title="residual kinetic energy")
    lv = run["probes"]["level"]
    ax[2].plot(lv["t"], (lv["z_surface"] - H) / dx)
    ax[2].axhspan(-spec["tolerances"]["level_over_dx"], spec["tolerances"]["level_over_dx"], color="0.9")
    ax[2].set(xlabel="t [s]", ylabel="(z_s - H) / dx", title="surface gauges")
    fig.tight_layout()
    _save(fig, out_png, out_pdf)


def compare(inputs: dict, outputs: dict, vconfig: dict, refs: dict) -> list:
    """Rows and figure of the still-water run (inputs["run"])."""
    spec = vconfig["still_water"]
    run = read_run(inputs["run"])
    rows = still_water_rows(run, spec)
    still_water_figure(run, spec, *_fig(outputs, "figure"))
    return rows
