"""Linear standing wave (sloshing mode 1) in a tank: period and viscous decay against linear
theory (docs/verification.md, "Reference solutions")."""

from __future__ import annotations

import math

import numpy as np

from sphcore.study.verification.table import G, _fig, _save, read_run, row


def standing_wave_omega(L, h, mode=1, g=G):
    """omega = sqrt(g k tanh(k h)), k = mode pi / L (Lamb 1932, section 257)."""
    k = mode * math.pi / L
    return math.sqrt(g * k * math.tanh(k * h))


def standing_wave_decay(L, h, nu, mode=1, g=G):
    """Amplitude decay rates (interior, walls) [1/s] of a standing wave in a tank.

    Interior (free-slip, Lamb 1932 section 348): 2 nu k^2. No-slip walls: the Stokes layers under
    the potential flow dissipate (rho/2) sqrt(nu omega / 2) U_s^2 per unit area (U_s the slip
    amplitude); with the wave energy E = rho g A^2 L / 4 this is derived here as
    gamma_w = sqrt(nu omega / 2) 2k / sinh(2kh) [1/2 + (sinh(2kh)/(2k) - h) / L]
    (bottom + two end walls; the bottom part is the classical k sqrt(nu omega/2) / sinh 2kh of a
    progressive wave, e.g. Mei 1989 section 8.2). Valid for a Stokes layer thin next to h and L.
    """
    k = mode * math.pi / L
    w = standing_wave_omega(L, h, mode, g)
    interior = 2.0 * nu * k * k
    walls = math.sqrt(nu * w / 2.0) * 2.0 * k / math.sinh(2 * k * h) \
        * (0.5 + (math.sinh(2 * k * h) / (2 * k) - h) / L)
    return interior, walls


def damped_cosine_fit(t, y):
    """Least-squares y = exp(-gamma t) (a cos wt + b sin wt) + c: (omega, gamma, amplitude).

    Variable projection: (a, b, c) linear for each (omega, gamma), found on a grid refined five
    times around the best point."""
    t, y = np.asarray(t, float), np.asarray(y, float)
    ok = np.isfinite(y)
    t, y = t[ok], y[ok]
    spec = np.abs(np.fft.rfft(y - y.mean(), 16 * len(y)))
    freqs = np.fft.rfftfreq(16 * len(y), d=np.median(np.diff(t)))
    w0 = 2 * math.pi * freqs[np.argmax(spec[1:]) + 1]

    def resid(w, g):
        e = np.exp(-g * t)
        A = np.c_[e * np.cos(w * t), e * np.sin(w * t), np.ones_like(t)]
        coef, *_ = np.linalg.lstsq(A, y, rcond=None)
        return float(np.sum((A @ coef - y) ** 2)), coef

    wc, gc, dw, dg = w0, 0.1, 0.2 * w0, 1.0
    for _ in range(6):
        ws = wc + np.linspace(-dw, dw, 21)
        gs = gc + np.linspace(-dg, dg, 21)
        best = min((resid(w, g)[0], w, g) for w in ws for g in gs)
        _, wc, gc = best
        dw, dg = dw / 5, dg / 5
    _, coef = resid(wc, gc)
    return {"omega": float(wc), "gamma": float(gc), "amplitude": float(math.hypot(coef[0], coef[1]))}


def standing_wave_signal(run):
    """(t, (eta(0.1) - eta(0.9)) / 2): the antisymmetric part of the two end gauges, mode 1
    without the even modes and the mean level."""
    lv = run["probes"]["level"]
    z = lv["z_surface"]
    return lv["t"], 0.5 * (z[:, 0] - z[:, -1])


def standing_wave_rows(runs: dict, spec) -> list:
    L, h, tol = spec["length_m"], spec["depth_m"], spec["tolerances"]
    rows = []
    w_ref = standing_wave_omega(L, h)
    t, y = standing_wave_signal(runs["inviscid"])
    fit = damped_cosine_fit(t, y)
    rows.append(row("standing wave", "period, nu = 1e-6", 2 * math.pi / fit["omega"], 2 * math.pi / w_ref,
                    tol["period_rel"], "rel", "s", "linear theory T1 = 2 pi / sqrt(g k tanh kh)"))
    gi, gw = standing_wave_decay(L, h, spec["nu_inviscid"])
    rows.append(row("standing wave", "damping ratio gamma/omega, nu = 1e-6 (numerical)",
                    fit["gamma"] / fit["omega"], (gi + gw) / w_ref, math.nan, "info", "-",
                    "physical value given as reference; the excess is the scheme's damping"))
    t, y = standing_wave_signal(runs["viscous"])
    fit = damped_cosine_fit(t, y)
    gi, gw = standing_wave_decay(L, h, spec["nu_viscous"])
    rows.append(row("standing wave", f"amplitude decay rate, nu = {spec['nu_viscous']:g}", fit["gamma"],
                    gi + gw, tol["decay_rel"], "rel", "1/s",
                    f"interior 2 nu k^2 = {gi:.4f} + Stokes layers {gw:.4f} (no-slip walls)"))
    rows.append(row("standing wave", f"period, nu = {spec['nu_viscous']:g}", 2 * math.pi / fit["omega"],
                    2 * math.pi / w_ref, tol["period_viscous_rel"], "rel", "s",
                    "the Stokes layers lower omega by about gamma_w"))
    return rows


def standing_wave_figure(runs, spec, out_png, out_pdf=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    L, h = spec["length_m"], spec["depth_m"]
    w = standing_wave_omega(L, h)
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.6))
    for ax, (label, nu) in zip(axes, (("inviscid", spec["nu_inviscid"]), ("viscous", spec["nu_viscous"]))):
        t, y = standing_wave_signal(runs[label])
        a0 = spec["amplitude_m"] * math.cos(math.pi * 0.1)  # the gauges sit at x = 0.1 and 0.9 m
        gi, gw = standing_wave_decay(L, h, nu)
        ax.plot(t, y * 1e3, "C0-", lw=1, label="SPH, (eta(0.1) - eta(0.9))/2")
        ax.plot(t, a0 * np.exp(-(gi + gw) * t) * np.cos(w * t) * 1e3, "k--", lw=0.8,
                label="linear theory (with viscous decay)")
        ax.set(xlabel="t [s]", ylabel="eta [mm]", title=f"standing wave, nu = {nu:g} m^2/s")
        ax.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, out_png, out_pdf)


def compare(inputs: dict, outputs: dict, vconfig: dict, refs: dict) -> list:
    """Rows and figure of the two standing-wave runs (inputs["inviscid"], inputs["viscous"])."""
    runs = {"inviscid": read_run(inputs["inviscid"]), "viscous": read_run(inputs["viscous"])}
    rows = standing_wave_rows(runs, vconfig["standing_wave"])
    standing_wave_figure(runs, vconfig["standing_wave"], *_fig(outputs, "figure"))
    return rows
