"""Taylor-Green vortex in a periodic square: the exact fields and the kinetic-energy decay rate
(docs/verification.md, "Reference solutions"), the series of a run, the rows and the figure."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from sphcore.study.verification.table import _fig, _save, row


def taylor_green_fields(x, z, L, U, rho0=1000.0):
    """u = -U cos(kx) sin(kz), w = U sin(kx) cos(kz), p = -(rho0 U^2/4)(cos 2kx + cos 2kz), k = 2pi/L."""
    k = 2.0 * math.pi / L
    u = -U * np.cos(k * x) * np.sin(k * z)
    w = U * np.sin(k * x) * np.cos(k * z)
    p = -0.25 * rho0 * U * U * (np.cos(2 * k * x) + np.cos(2 * k * z))
    return u, w, p


def taylor_green_ke_rate(nu, L):
    """Decay rate of the kinetic energy, 4 nu k^2 = 16 pi^2 nu / L^2 [1/s]."""
    return 16.0 * math.pi ** 2 * nu / L ** 2


def taylor_green_series(result_h5_path) -> pd.DataFrame:
    """t, kinetic energy and max speed of a Taylor-Green run (its /diagnostics), as
    taylor_green_rows reads them."""
    from sphcore.io import open_result

    with open_result(result_h5_path) as f:
        d = f["diagnostics"]
        return pd.DataFrame({"t_s": d["t"][:], "kinetic_energy_J_per_m": d["kinetic_energy"][:],
                             "max_speed_m_per_s": d["max_speed"][:]})


def decay_rate(t, y, t0, t1):
    """Least-squares slope of -ln y over t0 <= t <= t1."""
    t, y = np.asarray(t), np.asarray(y)
    sel = (t >= t0) & (t <= t1) & (y > 0)
    return float(-np.polyfit(t[sel], np.log(y[sel]), 1)[0])


def taylor_green_rows(table, spec) -> list:
    nu, L, tol = spec["nu"], spec["length_m"], spec["tolerances"]
    t0, t1 = spec["fit_window_s"]
    ref = taylor_green_ke_rate(nu, L)
    t = table["t_s"].to_numpy()
    ke_rate = decay_rate(t, table["kinetic_energy_J_per_m"], t0, t1)
    v_rate = decay_rate(t, table["max_speed_m_per_s"], t0, t1)
    return [row("Taylor-Green", f"kinetic-energy decay rate, fit {t0}-{t1} s", ke_rate, ref,
                tol["rate_rel"], "rel", "1/s", "exact 16 pi^2 nu / L^2"),
            row("Taylor-Green", f"max-speed decay rate, fit {t0}-{t1} s", v_rate, ref / 2.0,
                tol["rate_rel"], "rel", "1/s", "exact 8 pi^2 nu / L^2")]


def taylor_green_figure(table, spec, out_png, out_pdf=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = table["t_s"].to_numpy()
    ke = table["kinetic_energy_J_per_m"].to_numpy()
    fig, ax = plt.subplots(figsize=(5, 3.6))
    ax.semilogy(t, ke / ke[0], "o", ms=2.5, label="SPH")
    ax.semilogy(t, np.exp(-taylor_green_ke_rate(spec["nu"], spec["length_m"]) * t), "k-",
                label="exp(-16 pi^2 nu t / L^2)")
    ax.set(xlabel="t [s]", ylabel="KE / KE(0)", title=f"Taylor-Green, Re = {1.0 * spec['length_m'] / spec['nu']:.0f}")
    ax.legend(fontsize=8)
    fig.tight_layout()
    _save(fig, out_png, out_pdf)


def compare(inputs: dict, outputs: dict, vconfig: dict, refs: dict) -> list:
    """Rows and figure of the Taylor-Green series (inputs["series"], from the run's /diagnostics, taylor_green_series)."""
    table = pd.read_csv(inputs["series"])
    rows = taylor_green_rows(table, vconfig["taylor_green"])
    taylor_green_figure(table, vconfig["taylor_green"], *_fig(outputs, "figure"))
    return rows
