"""A box floating at rest at draft T (a body with no motion) in a still tank: the fluid's force on
it is the buoyancy rho0 g T L (Archimedes), and the still-water surface right beside it stays at
the still-water level (hydrostatics; docs/verification.md, "floating box")."""

from __future__ import annotations

import numpy as np

from sphcore.study.verification.table import G, _fig, _save, read_run, row


def floating_box_rows(run, spec) -> list:
    """Buoyancy against rho0 g T L, and the mean surface beside the body against still water."""
    t, fz = run["probes"]["lift"]["t"], run["probes"]["lift"]["fz"]
    late = t >= spec["window_start_s"]
    buoyancy = 1000.0 * G * spec["draft_m"] * spec["length_m"]
    level = run["probes"]["level"]
    lt = level["t"] >= spec["window_start_s"]
    beside = np.abs(np.nanmean(level["z_surface"][lt], axis=0) - spec["still_water_z_m"]).max()
    tol = spec["tolerances"]
    return [row("floating box", "mean fluid force on the body, vertical", float(fz[late].mean()),
                buoyancy, tol["buoyancy_rel"], "rel", "N/m", "Archimedes rho0 g T L"),
            row("floating box", "max |mean surface - still water| beside the body / dx",
                beside / spec["dx_m"], 0.0, tol["level_over_dx"], "max", "dx",
                "gauge columns 1 and 2 dx from the body's faces")]


def floating_box_figure(run, spec, out_png, out_pdf=None):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 3.2))
    lift = run["probes"]["lift"]
    ax.plot(lift["t"], lift["fz"], lw=0.8, label="SPH, fluid force on the body")
    ax.axhline(1000.0 * G * spec["draft_m"] * spec["length_m"], color="k", ls="--",
               label=r"buoyancy $\rho_0 g T L$")
    ax.set_xlabel("t [s]")
    ax.set_ylabel("vertical force [N/m]")
    ax.legend(fontsize=8)
    _save(fig, out_png, out_pdf)


def compare(inputs: dict, outputs: dict, vconfig: dict, refs: dict) -> list:
    """Rows and figure of the floating-box run (inputs["run"])."""
    spec = vconfig["floating_box"]
    run = read_run(inputs["run"])
    floating_box_figure(run, spec, *_fig(outputs, "figure"))
    return floating_box_rows(run, spec)
