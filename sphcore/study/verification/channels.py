"""Transient plane Poiseuille and Couette flows (Morris, Fox & Zhu 1997) against their series
solutions (docs/verification.md, "Reference solutions")."""

from __future__ import annotations

import math

import numpy as np

from sphcore.study.verification.table import _fig, _save, read_run, row

FLOWS = ("poiseuille", "couette")


def poiseuille_series(z, t, L, nu, F, terms=200):
    """Transient plane Poiseuille flow (Morris, Fox & Zhu 1997), u > 0 for F > 0:
    u = F/(2nu) z (L - z) - sum_n 4 F L^2/(nu pi^3 (2n+1)^3) sin((2n+1) pi z/L) exp(-(2n+1)^2 pi^2 nu t/L^2)."""
    z = np.asarray(z, dtype=float)
    u = F / (2.0 * nu) * z * (L - z)
    for n in range(terms):
        k = 2 * n + 1
        u = u - 4.0 * F * L * L / (nu * math.pi ** 3 * k ** 3) * np.sin(k * math.pi * z / L) \
            * math.exp(-k * k * math.pi ** 2 * nu * t / (L * L))
    return u


def couette_series(z, t, L, nu, V0, terms=200):
    """Transient Couette flow (Morris, Fox & Zhu 1997), plate z = L moving at V0 from t = 0:
    u = V0 z/L + sum_{n>=1} 2 V0/(n pi) (-1)^n sin(n pi z/L) exp(-n^2 pi^2 nu t/L^2)."""
    z = np.asarray(z, dtype=float)
    u = V0 * z / L
    for n in range(1, terms + 1):
        u = u + 2.0 * V0 / (n * math.pi) * (-1) ** n * np.sin(n * math.pi * z / L) \
            * math.exp(-n * n * math.pi ** 2 * nu * t / (L * L))
    return u


def centre_layers(z, L, dx):
    """Mask of the particle layer on the centre line z = L/2, or of the two layers either side of
    it when the channel holds an even number of layers (walls whose face, not their first particle
    layer, is the plate: mDBC): the particles within dx/4 of the nearest distance to L/2."""
    d = np.abs(np.asarray(z) - L / 2)
    return d <= d.min() + 0.25 * dx


def channel_rows(run, spec, flow: str) -> list:
    """L2 error of u(z) and the mid-channel speed at the check times, against the series."""
    L, nu, dx = spec["gap_m"], spec["nu"], spec["dx_m"]
    tol = spec["tolerances"]
    if flow == "poiseuille":
        F = spec["force_m_per_s2"]
        exact = lambda z, t: poiseuille_series(z, t, L, nu, F)  # noqa: E731
        scale = F * L * L / (8.0 * nu)
    else:
        V0 = spec["plate_speed_m_per_s"]
        exact = lambda z, t: couette_series(z, t, L, nu, V0)  # noqa: E731
        scale = V0
    rows = []
    for t_check in spec["check_times_s"]:
        s = min(run["snaps"], key=lambda s: abs(s["t"] - t_check))
        f = s["kind"] == 0
        z, u = s["z"][f], s["u"][f]
        l2 = float(np.sqrt(np.mean((u - exact(z, s["t"])) ** 2)) / scale)
        mid = centre_layers(z, L, dx)
        rows.append(row(flow, f"L2 error of u(z) / u_ref at t = {s['t']:.4f} s", l2, 0.0,
                        tol["l2_over_uref"], "max", "-", f"u_ref = {scale:.3g} m/s"))
        rows.append(row(flow, f"u(L/2) at t = {s['t']:.4f} s", float(u[mid].mean()) / scale,
                        float(exact(z[mid], s["t"]).mean()) / scale, tol["mid_over_uref"], "abs",
                        "u_ref", "series at the snapshot's time and the same particles"))
    return rows


def channel_figure(runs: dict, specs: dict, out_png, out_pdf=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(runs), figsize=(5.2 * len(runs), 3.8), squeeze=False)
    for ax, (flow, run) in zip(axes[0], runs.items()):
        spec = specs[flow]
        L, nu = spec["gap_m"], spec["nu"]
        zz = np.linspace(0, L, 100)
        for k, t_check in enumerate(spec["check_times_s"]):
            s = min(run["snaps"], key=lambda s: abs(s["t"] - t_check))
            f = s["kind"] == 0
            ex = poiseuille_series(zz, s["t"], L, nu, spec["force_m_per_s2"]) if flow == "poiseuille" \
                else couette_series(zz, s["t"], L, nu, spec["plate_speed_m_per_s"])
            ax.plot(ex * 1e6, zz * 1e3, "-", color=f"C{k}", lw=1)
            ax.plot(s["u"][f] * 1e6, s["z"][f] * 1e3, "o", color=f"C{k}", ms=2.5,
                    label=f"t = {s['t']:.3f} s")
        ax.set(xlabel="u [um/s]", ylabel="z [mm]", title=f"{flow}: SPH (dots), series (lines)")
        ax.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, out_png, out_pdf)


def compare(inputs: dict, outputs: dict, vconfig: dict, refs: dict) -> list:
    """Rows of both channel runs (inputs["poiseuille"], inputs["couette"]) and their figure."""
    runs = {flow: read_run(inputs[flow]) for flow in FLOWS}
    rows = []
    for flow, run in runs.items():
        rows += channel_rows(run, vconfig[flow], flow)
    channel_figure(runs, {f: vconfig[f] for f in runs}, *_fig(outputs, "figure"))
    return rows
