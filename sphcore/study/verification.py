"""Verification of sphcore against exact and published answers: analytic references, reference
data, comparisons (one row each: case, quantity, measured, reference, error, tolerance, pass) and
their figures. Cases: config/verification/*.yaml; tolerances and their reasons:
config/verification.yaml; how to run and the results: docs/verification.md.

Row criteria (``criterion`` column):
* ``rel``: error = (measured - reference) / reference, pass if |error| <= tolerance;
* ``abs``: error = measured - reference, pass if |error| <= tolerance;
* ``max``: the measured number is itself an error or a bound; pass if measured <= tolerance;
* ``min``: pass if measured >= tolerance;
* ``band``: the reference is an interval [lo, hi] (reported in the tolerance column); error = the
  distance outside it (0 inside), pass if inside;
* ``info``: reported, not judged.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd

G = 9.81
ROOT = Path(__file__).resolve().parents[2]


# ============================================================================ rows
def row(case, quantity, measured, reference, tolerance, criterion="rel", unit="", note=""):
    """One comparison (see the module docstring for the criteria)."""
    m = float(measured) if measured is not None else math.nan
    ok = math.isfinite(m)
    if criterion == "rel":
        err = (m - reference) / reference if ok else math.nan
        passed = ok and abs(err) <= tolerance
    elif criterion == "abs":
        err = m - reference if ok else math.nan
        passed = ok and abs(err) <= tolerance
    elif criterion == "max":
        err, passed = m, ok and m <= tolerance
    elif criterion == "min":
        err, passed = m, ok and m >= tolerance
    elif criterion == "band":
        lo, hi = tolerance
        err = (max(lo - m, 0.0, m - hi)) if ok else math.nan
        passed = ok and lo <= m <= hi
        tolerance = f"[{lo:.4g}, {hi:.4g}]"
    elif criterion == "info":
        err, passed = math.nan, None
    else:
        raise ValueError(f"unknown criterion {criterion!r}")
    if not ok and criterion != "info":
        note = (note + "; " if note else "") + "not measured (NaN)"
    verdict = "INFO" if passed is None else ("PASS" if passed else "FAIL")
    ref = f"[{reference[0]:.4g}, {reference[1]:.4g}]" if isinstance(reference, (tuple, list)) \
        else reference
    return {"case": case, "quantity": quantity, "measured": m, "reference": ref, "error": err,
            "tolerance": tolerance, "criterion": criterion, "unit": unit, "pass": verdict,
            "note": note}


def write_rows(rows, path):
    pd.DataFrame(rows).to_csv(path, index=False)


def table_markdown(table) -> str:
    """The comparison table as GitHub markdown (numbers to 4 significant digits)."""
    def fmt(v):
        if isinstance(v, float):
            return "" if math.isnan(v) else f"{v:.4g}"
        return str(v)
    cols = ["case", "quantity", "measured", "reference", "error", "tolerance", "criterion", "pass"]
    lines = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for _, r in table.iterrows():
        lines.append("| " + " | ".join(fmt(r[c]) for c in cols) + " |")
    return "\n".join(lines) + "\n"


def read_reference(path) -> pd.DataFrame:
    return pd.read_csv(path, comment="#")


# ============================================================================ result files
def read_run(path) -> dict:
    """Diagnostics, probes and snapshots of a result file, as numpy arrays."""
    from sphcore.io import open_result

    with open_result(path) as f:
        out = {"meta": dict(f["meta"].attrs),
               "diag": {k: f["diagnostics"][k][:] for k in f["diagnostics"]},
               "probes": {name: {k: g[k][:] for k in g} for name, g in f["probes"].items()},
               "snaps": [dict({k: g[k][:] for k in g}, t=float(g.attrs["t"]))
                         for g in (f["snapshots"][n] for n in sorted(f["snapshots"]))]}
    return out


# ============================================================================ still water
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
                    "square start lattice relaxes (tests/test_still_water.py)"))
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


# ============================================================================ Morris et al. flows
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
        mid = np.abs(z - L / 2) < 0.5 * dx
        rows.append(row(flow, f"L2 error of u(z) / u_ref at t = {s['t']:.4f} s", l2, 0.0,
                        tol["l2_over_uref"], "max", "-", f"u_ref = {scale:.3g} m/s"))
        rows.append(row(flow, f"u(L/2) at t = {s['t']:.4f} s", float(u[mid].mean()) / scale,
                        float(exact(L / 2, s["t"])) / scale, tol["mid_over_uref"], "abs", "u_ref",
                        "series at the snapshot's time"))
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


# ============================================================================ Taylor-Green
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
    """t, kinetic energy and max speed of a Taylor-Green run (its /diagnostics), as taylor_green_rows reads."""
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


# ============================================================================ dam break
def dam_break_series(run, a=1.0):
    """Front Z(T) = max fluid x / a against T = t sqrt(2 g / a), and the back-wall height
    eta(tau) = (highest fluid particle within 1.5 dx of the back wall) / (2a), tau = t sqrt(g/a)."""
    dx = float(run["meta"]["dx"])
    rows = []
    for s in run["snaps"]:
        f = s["kind"] == 0
        x, z = s["x"][f], s["z"][f]
        wall = x < 1.5 * dx
        rows.append({"t_s": s["t"], "T": s["t"] * math.sqrt(2 * G / a), "Z": x.max() / a,
                     "tau": s["t"] * math.sqrt(G / a),
                     "eta": (z[wall].max() + 0.5 * dx) / (2 * a) if wall.any() else math.nan})
    return pd.DataFrame(rows)


def front_slope(T, Z, lo, hi):
    T, Z = np.asarray(T), np.asarray(Z)
    sel = (T >= lo) & (T <= hi)
    return float(np.polyfit(T[sel], Z[sel], 1)[0])


def front_time_shift(series, ref, lo, hi):
    """Mean of T_ref(Z_k) - T_SPH(Z_k) over the reference points with lo <= T <= hi, and the max
    |Z| residual of the shifted SPH front at those points."""
    T, Z = series["T"].to_numpy(), series["Z"].to_numpy()
    sel = (ref["T"] >= lo) & (ref["T"] <= hi)
    Tk, Zk = ref["T"][sel].to_numpy(), ref["Z"][sel].to_numpy()
    shift = float(np.mean(Tk - np.interp(Zk, Z, T)))
    resid = np.interp(Tk - shift, T, Z) - Zk
    return shift, float(np.abs(resid).max())


def dam_break_rows(series, refs, spec, label) -> list:
    tol = spec["tolerances"]
    mm, height, ko = refs["martin_moyce"], refs["residual_height"], refs["koshizuka_oka"]
    lo, hi = spec["slope_window_T"]
    rows = []
    s_sph = front_slope(series["T"], series["Z"], lo, hi)
    s_mm = front_slope(mm["T"], mm["Z"], lo, hi)
    rows.append(row(label, f"front speed dZ/dT, {lo}<=T<={hi}, vs Martin & Moyce Table 2", s_sph, s_mm,
                    tol["front_speed_rel"], "rel", "-"))
    shift, resid = front_time_shift(series, mm, *spec["shift_window_T"])
    rows.append(row(label, "lead of the SPH front on M&M (gate opening), T", shift, (0.0, tol["max_shift_T"]),
                    (0.0, tol["max_shift_T"]), "band", "T", "instantaneous release vs the lifted gate"))
    rows.append(row(label, "max |Z - Z_M&M| of the shifted front", resid, 0.0, tol["front_residual_Z"],
                    "max", "Z", "M&M T good to +-0.02"))
    # residual column height, with the front's gate shift converted to tau = T / sqrt(2)
    tau_shift = shift / math.sqrt(2.0)
    sel = height["tau"] <= spec["height_max_tau"]
    tau_k, eta_k = height["tau"][sel].to_numpy(), height["eta"][sel].to_numpy()
    eta_sph = np.interp(tau_k - tau_shift, series["tau"], series["eta"])
    rows.append(row(label, f"max |eta - eta_M&M|, back-wall height, tau <= {spec['height_max_tau']}",
                    float(np.abs(eta_sph - eta_k).max()), 0.0, tol["height_eta"], "max", "eta",
                    f"SPH shifted by the front's lead ({tau_shift:.3f} in tau)"))
    # Koshizuka & Oka experiment: speed, and the position within the experiments' mutual scatter
    klo, khi = spec["ko_slope_window_T"]
    rows.append(row(label, f"front speed dZ/dT, {klo}<=T<={khi}, vs Koshizuka & Oka", 
                    front_slope(series["T"], series["Z"], klo, khi), front_slope(ko["T"], ko["Z"], klo, khi),
                    tol["ko_front_speed_rel"], "rel", "-", "K&O: 30 frame/s video, digitised"))
    sel = (ko["T"] > 0) & (ko["T"] <= series["T"].max())
    zk = np.interp(ko["T"][sel] - shift, series["T"], series["Z"])
    rows.append(row(label, "max |Z - Z_K&O| (shifted as for M&M)", float(np.abs(zk - ko["Z"][sel]).max()),
                    0.0, tol["ko_front_residual_Z"], "max", "Z",
                    "K&O and M&M themselves differ by up to 0.3 in Z"))
    return rows


def dam_break_figure(series: dict, refs, out_png, out_pdf=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(10, 3.8))
    for k, (label, s) in enumerate(series.items()):
        ax[0].plot(s["T"], s["Z"], "-", color=f"C{k}", label=f"SPH {label}")
        ax[1].plot(s["tau"], s["eta"], "-", color=f"C{k}", label=f"SPH {label}")
    mm, ko, h = refs["martin_moyce"], refs["koshizuka_oka"], refs["residual_height"]
    ax[0].plot(mm["T"], mm["Z"], "ks", ms=4, label="Martin & Moyce 1952, Table 2")
    ax[0].plot(ko["T"], ko["Z"], "k^", mfc="none", ms=5, label="Koshizuka & Oka 1996, exp.")
    ax[0].set(xlabel="T = t sqrt(2g/a)", ylabel="Z = x_front / a", xlim=(0, 3.5), ylim=(1, 4.2),
              title="surge front (n^2 = 2)")
    ax[1].plot(h["tau"], h["eta"], "ks", ms=4, label="Martin & Moyce 1952")
    ax[1].set(xlabel="tau = t sqrt(g/a)", ylabel="eta = h / (2a)", xlim=(0, 4), title="height at the back wall")
    for a in ax:
        a.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, out_png, out_pdf)


# ============================================================================ Lobovsky impact
def lobovsky_series(run, H=0.3, rho0=1000.0, smooth_s=1e-3, probe="sensor2"):
    """p* = p / (rho0 g H) at sensor 2 (mean over its face points), moving-averaged over
    ``smooth_s``, against T = t sqrt(g/H)."""
    pr = run["probes"][probe]
    t = pr["t"]
    p = np.nanmean(pr["p"], axis=1) / (rho0 * G * H)
    p = np.where(np.isfinite(p), p, 0.0)  # no fluid near the sensor yet: p = 0
    n = max(1, int(round(smooth_s / np.median(np.diff(t)))))
    ps = np.convolve(p, np.ones(n) / n, mode="same")
    return pd.DataFrame({"t_s": t, "T": t * math.sqrt(G / H), "p_star": ps, "p_star_raw": p})


def first_above(T, p, level):
    idx = np.flatnonzero(np.asarray(p) > level)
    return float(np.asarray(T)[idx[0]]) if idx.size else math.nan


def lobovsky_rows(series, ref, spec) -> list:
    tol = spec["tolerances"]
    T, p = series["T"].to_numpy(), series["p_star"].to_numpy()
    rT = ref["T"].to_numpy()
    level = spec["arrival_level"]
    arr = first_above(T, p, level)
    band = (first_above(rT, ref["p97.5"], level), first_above(rT, ref["p2.5"], level))
    band = (band[0] - tol["arrival_slack_T"], band[1] + tol["arrival_slack_T"])
    rows = [row("Lobovsky H=300", f"impact arrival T (p* first > {level}), sensor 2", arr,
                band, band, "band", "T", "band: the 97.5 % / 2.5 % curves' arrival, +- the sampling slack")]
    lo, hi = spec["peak_window_T"]
    sel, rsel = (T >= lo) & (T <= hi), (rT >= lo) & (rT <= hi)
    peak = float(p[sel].max()) if sel.any() else math.nan
    pband = (float(ref["p2.5"][rsel].max()), float(ref["p97.5"][rsel].max()))
    rows.append(row("Lobovsky H=300", "peak p* at sensor 2 (1 ms average)", peak, pband, pband, "band",
                    "p*", "band: peaks of the 2.5 % and 97.5 % curves of ~100 runs"))
    lo, hi = spec["plateau_window_T"]
    sel, rsel = (T >= lo) & (T <= hi), (rT >= lo) & (rT <= hi)
    mband = (float(ref["p2.5"][rsel].mean()), float(ref["p97.5"][rsel].mean()))
    rows.append(row("Lobovsky H=300", f"mean p* over {lo}<=T<={hi} (after the impact)",
                    float(p[sel].mean()) if sel.any() else math.nan, mband, mband, "band", "p*",
                    "band: window means of the 2.5 % and 97.5 % curves"))
    return rows


def lobovsky_figure(series, ref, out_png, out_pdf=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 3.6))
    sel = ref["T"] <= series["T"].max()
    ax.fill_between(ref["T"][sel], ref["p2.5"][sel], ref["p97.5"][sel], color="0.8",
                    label="Lobovsky et al. 2014, 2.5-97.5 %")
    ax.plot(ref["T"][sel], ref["median"][sel], "k-", lw=0.8, label="median")
    ax.plot(series["T"], series["p_star"], "C3-", lw=1, label="SPH (1 ms average)")
    ax.set(xlabel="T = t sqrt(g/H)", ylabel="p / (rho g H)", xlim=(2.0, series["T"].max()),
           title="H = 300 mm, sensor 2 (15 mm)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, out_png, out_pdf)


# ============================================================================ standing wave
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


# ============================================================================ the transom
def transom_spec(base_config: dict, froude_t: float, draft_over_dx: float | None = None,
                 physics: dict | None = None) -> dict:
    """The study's case spec (sphcore.study.transom.study_cases) of Fr_T, at another resolution
    and/or with physics overrides (a mapping merged into the config's physics section)."""
    from sphcore.study import transom

    spec = dict(transom.study_cases(base_config)[transom.fr_t_name(froude_t)])
    if draft_over_dx is not None:
        spec["draft_over_dx"] = float(draft_over_dx)
    if physics:
        spec["physics"] = {**spec["physics"], **physics}
    return spec


def convergence_ladder(vconfig: dict, base_config: dict) -> list:
    """T/dx of the three transom grids, coarse to fine: the base study's T/dx (the medium grid)
    divided and multiplied by the ratio r (config/verification.yaml transom.convergence.ratio)."""
    r = float(vconfig["transom"]["convergence"]["ratio"])
    mid = float(base_config["resolution"]["fr_t_draft_over_dx"])
    return [round(mid / r, 4), round(mid, 4), round(mid * r, 4)]


def convergence_case_names(vconfig: dict, base_config: dict) -> list:
    fr = vconfig["transom"]["convergence"]["froude_t"]
    return [f"FrT{fr:.2f}_Tdx{k:.3f}" for k in convergence_ladder(vconfig, base_config)]


def linear_theory_case_names(vconfig: dict, base_config: dict) -> list:
    """transom.linear_theory_cases, with "convergence_finest" standing for the finest grid."""
    finest = convergence_case_names(vconfig, base_config)[-1]
    return [finest if n == "convergence_finest" else n for n in vconfig["transom"]["linear_theory_cases"]]


def verification_transom_cases(vconfig: dict, base_config: dict) -> dict:
    """name -> spec of every transom run of the verification: the Fr_T convergence ladder and the
    ablation variants (config/verification.yaml, section transom)."""
    tr = vconfig["transom"]
    cases = {}
    conv = tr["convergence"]
    for name, k in zip(convergence_case_names(vconfig, base_config), convergence_ladder(vconfig, base_config)):
        cases[name] = transom_spec(base_config, conv["froude_t"], k)
    ab = tr["ablation"]
    for fr in ab["froude_t"]:
        for variant, physics in ab["variants"].items():
            cases[f"FrT{fr:.2f}_{variant}"] = transom_spec(base_config, fr, None, physics)
    return cases


def transom_case_row(run_path, plan, analysis, out_dir, name, n_boot=1000, seed=0, level=0.95):
    """Extract the surface (sphcore.study.surface), the metrics row (sphcore.study.metrics) and
    the bootstrap intervals (sphcore.study.uncertainty) of one verification transom run."""
    from sphcore.study import metrics, surface, uncertainty

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = {k: out_dir / (f"{k}.json" if k == "run" else f"{k}.csv") for k in surface.OUTPUTS}
    surface.extract_case(run_path, plan, paths, 2)
    import json

    m = metrics.case_metrics(plan, pd.read_csv(paths["mean_profile"]), pd.read_csv(paths["force"]),
                             json.loads(paths["run"].read_text()), analysis)
    u = uncertainty.case_uncertainty(pd.read_csv(paths["timeseries"]), plan, analysis, n_boot, seed,
                                     level=level)
    u = {k: v for k, v in u.items() if k not in ("case", "max_rms", "wave_slope")}
    return {**m, **u, "case": name, "wavelength_finite_depth_m": plan.wavelength_m}


def transom_status_row(status_path, plan, analysis, out_dir, name, **bootstrap) -> dict:
    """The metrics row of a transom run from its status file (verify_run_transom.py): the full
    row (transom_case_row) when the run completed, else NaNs with the run's diagnosis."""
    import json

    status = json.loads(Path(status_path).read_text())
    if status["ok"]:
        out = transom_case_row(status["run"], plan, analysis, out_dir, name, **bootstrap)
        return {**out, "status": "ok", "reason": ""}
    nan = math.nan
    return {"case": name, "Fr_T": plan.froude_t, "T_over_dx": plan.draft_over_dx, "dx_m": plan.dx_m,
            "max_rms": nan, "max_rms_low": nan, "max_rms_high": nan, "max_rms_std": nan,
            "wave_slope": nan, "wave_slope_low": nan, "wave_slope_high": nan, "wave_slope_std": nan,
            "wavelength_m": nan, "wavelength_method": "none", "wavelength_linear_m": plan.deep_wavelength_m,
            "wavelength_finite_depth_m": plan.wavelength_m, "first_crest_xi_m": nan,
            "status": "failed", "reason": status["reason"]}


def transom_linear_rows(metrics_rows, spec) -> list:
    """Wavelength and first-crest position of the transom wave against linear theory (finite
    depth dispersion U^2 = (g/k) tanh(kH); first crest at lambda/2 for a dry transom, tau = 0)."""
    tol = spec["tolerances"]
    rows = []
    for m in metrics_rows:
        lam = m["wavelength_finite_depth_m"]
        name = f"transom {m['case']}"
        failed = m.get("status", "ok") == "failed"
        why = f"run failed: {m.get('reason')}; " if failed else ""
        rows.append(row(name, f"wavelength ({m['wavelength_method']}) / linear finite-depth lambda",
                        m["wavelength_m"] / lam, 1.0, tol["wavelength_rel"], "rel", "-",
                        why + f"lambda = {lam:.3f} m (deep water 2 pi U^2/g = {m['wavelength_linear_m']:.3f} m)"))
        rows.append(row(name, "first-crest position / (lambda/2)", m["first_crest_xi_m"] / (0.5 * lam), 1.0,
                        tol["crest_rel"], "rel", "-", why + f"linear: xi = lambda/2 = {0.5 * lam:.3f} m"))
    return rows


# ============================================================================ convergence, ablation
def dam_break_front_at(series, T_query):
    return float(np.interp(T_query, series["T"], series["Z"]))


def ablation_table(rows: list, froudes, variants) -> pd.DataFrame:
    """Max RMS and wave slope of each variant with bootstrap intervals and the change from the
    full model, in units of the full model's bootstrap standard error (|change| > 2 se: the term
    changes the result beyond the window's sampling noise)."""
    df = pd.DataFrame(rows).set_index("case")
    out = []
    for fr in froudes:
        full = df.loc[f"FrT{fr:.2f}_full"]
        for v in variants:
            r = df.loc[f"FrT{fr:.2f}_{v}"]
            rec = {"Fr_T": fr, "variant": v, "status": r.get("status", "ok"),
                   "reason": r.get("reason", "") if isinstance(r.get("reason", ""), str) else ""}
            for q in ("max_rms", "wave_slope"):
                se = math.hypot(full[f"{q}_std"], r[f"{q}_std"])
                rec.update({q: r[q], f"{q}_low": r[f"{q}_low"], f"{q}_high": r[f"{q}_high"],
                            f"{q}_change_pct": 100 * (r[q] / full[q] - 1) if full[q] else math.nan,
                            f"{q}_change_over_se": (r[q] - full[q]) / se if se > 0 else math.nan})
            out.append(rec)
    return pd.DataFrame(out)


def ablation_figure(table, out_png, out_pdf=None):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8))
    variants = list(dict.fromkeys(table["variant"]))
    froudes = sorted(set(table["Fr_T"]))
    width = 0.8 / len(variants)
    for ax, q, label in ((axes[0], "max_rms", "max RMS / T"), (axes[1], "wave_slope", "wave slope H/lambda")):
        for k, v in enumerate(variants):
            sub = table[table["variant"] == v].set_index("Fr_T").loc[froudes]
            x = np.arange(len(froudes)) + (k - (len(variants) - 1) / 2) * width
            yerr = np.vstack([sub[q] - sub[f"{q}_low"], sub[f"{q}_high"] - sub[q]]).clip(min=0)
            ax.bar(x, sub[q], width, yerr=yerr, capsize=3, label=v, color=f"C{k}")
        ax.set_xticks(np.arange(len(froudes)), [f"Fr_T = {f}" for f in froudes])
        ax.set_ylabel(label)
        ax.legend(fontsize=7)
    fig.suptitle("ablation of the model terms (95 % moving-block bootstrap intervals)", fontsize=10)
    fig.tight_layout()
    _save(fig, out_png, out_pdf)


def _save(fig, out_png, out_pdf=None):
    import matplotlib.pyplot as plt

    fig.savefig(out_png, dpi=130)
    if out_pdf:
        fig.savefig(out_pdf)
    plt.close(fig)


# ============================================================================ workflow entry points
def _fig(outputs, key):
    return outputs[f"{key}_png"], outputs.get(f"{key}_pdf")


def run_comparison(family: str, inputs: dict, outputs: dict, vconfig: dict) -> list:
    """One verification family: read its runs, write its rows (outputs["rows"]) and figures.

    ``inputs``/``outputs`` map names to paths (a Snakemake rule's named input and output)."""
    refs = {k: read_reference(ROOT / v if not Path(v).is_absolute() else v)
            for k, v in vconfig["references"].items()}
    rows = []
    if family == "still_water":
        spec = vconfig["still_water"]
        run = read_run(inputs["run"])
        rows = still_water_rows(run, spec)
        still_water_figure(run, spec, *_fig(outputs, "figure"))
    elif family == "channels":
        runs = {"poiseuille": read_run(inputs["poiseuille"]), "couette": read_run(inputs["couette"])}
        for flow, run in runs.items():
            rows += channel_rows(run, vconfig[flow], flow)
        channel_figure(runs, {f: vconfig[f] for f in runs}, *_fig(outputs, "figure"))
    elif family == "taylor_green":
        table = pd.read_csv(inputs["series"])
        rows = taylor_green_rows(table, vconfig["taylor_green"])
        taylor_green_figure(table, vconfig["taylor_green"], *_fig(outputs, "figure"))
    elif family == "dam_break":
        spec = vconfig["dam_break"]
        series = {}
        for res, path in zip(spec["resolutions"], inputs["runs"]):
            s = dam_break_series(read_run(path), spec["column_width_m"])
            s.insert(0, "dx_m", float(res))
            series[f"dx = {res}"] = s
            rows += dam_break_rows(s, refs, spec, f"dam break dx = {res}")
        pd.concat(series.values(), ignore_index=True).to_csv(outputs["series"], index=False)
        dam_break_figure(series, refs, *_fig(outputs, "figure"))
    elif family == "lobovsky":
        s = lobovsky_series(read_run(inputs["run"]), vconfig["lobovsky"]["depth_m"])
        s.to_csv(outputs["series"], index=False)
        rows = lobovsky_rows(s, refs["lobovsky_sensor2"], vconfig["lobovsky"])
        lobovsky_figure(s, refs["lobovsky_sensor2"], *_fig(outputs, "figure"))
    elif family == "standing_wave":
        runs = {"inviscid": read_run(inputs["inviscid"]), "viscous": read_run(inputs["viscous"])}
        rows = standing_wave_rows(runs, vconfig["standing_wave"])
        standing_wave_figure(runs, vconfig["standing_wave"], *_fig(outputs, "figure"))
    elif family == "transom_linear":
        metrics_rows = [pd.read_csv(p).iloc[0].to_dict() for p in inputs["metrics"]]
        rows = transom_linear_rows(metrics_rows, vconfig["transom"])
    else:
        raise ValueError(f"unknown verification family {family!r}")
    write_rows(rows, outputs["rows"])
    return rows


def convergence_outputs(inputs: dict, outputs: dict, vconfig: dict):
    """Dam-break front and transom (Fr_T = 2.0) max RMS / wave slope on three grids: the GCI
    table (outputs["table"]) and one figure per case."""
    from sphcore.study.convergence import convergence_figure, convergence_table

    db = pd.read_csv(inputs["dam_break"])
    Tq = vconfig["dam_break"]["convergence_T"]
    dxs, fronts = [], []
    for dx, s in db.groupby("dx_m"):
        dxs.append(float(dx))
        fronts.append(dam_break_front_at(s, Tq))
    t1 = convergence_table({f"dam-break front Z(T = {Tq})": fronts}, tuple(dxs))
    t1.insert(0, "case", "dam break")
    convergence_figure(t1, {f"dam-break front Z(T = {Tq})": (dxs, fronts, "Z = x_front / a")},
                       *_fig(outputs, "dam_break"), title="dam break, n^2 = 2, dx = 0.04, 0.02, 0.01 m")
    tm = pd.concat([pd.read_csv(p) for p in inputs["transom"]], ignore_index=True).sort_values("dx_m")
    dxt = tuple(tm["dx_m"])
    q = {"max RMS / T": list(tm["max_rms"]), "wave slope H/lambda": list(tm["wave_slope"]),
         "wavelength [m]": list(tm["wavelength_m"])}
    t2 = convergence_table(q, dxt)
    t2.insert(0, "case", tm["case"].iloc[0].split("_")[0])
    convergence_figure(t2, {k: (list(dxt), v, k) for k, v in q.items()}, *_fig(outputs, "transom"),
                       title=f"transom Fr_T = {vconfig['transom']['convergence']['froude_t']}, "
                             f"T/dx = {', '.join(f'{v:.3g}' for v in tm['T_over_dx'])}")
    table = pd.concat([t1, t2], ignore_index=True)
    table.to_csv(outputs["table"], index=False)
    return table


def ablation_outputs(inputs: dict, outputs: dict, vconfig: dict):
    ab = vconfig["transom"]["ablation"]
    rows = [pd.read_csv(p).iloc[0].to_dict() for p in inputs["metrics"]]
    table = ablation_table(rows, ab["froude_t"], list(ab["variants"]))
    table.to_csv(outputs["table"], index=False)
    ablation_figure(table, *_fig(outputs, "figure"))
    return table


def collect_table(row_files, out_csv, out_md, out_html):
    """All comparison rows -> the verification table (CSV, markdown, HTML for the report)."""
    table = pd.concat([pd.read_csv(p) for p in row_files], ignore_index=True)
    table.to_csv(out_csv, index=False)
    counts = table["pass"].value_counts().to_dict()
    summary = ", ".join(f"{k} {v}" for k, v in sorted(counts.items()))
    Path(out_md).write_text(f"Verification: {summary}\n\n" + table_markdown(table))
    colour = {"PASS": "#d9f2d9", "FAIL": "#f8d0d0", "INFO": "#eeeeee"}
    styled = table.to_html(index=False, float_format=lambda v: f"{v:.4g}", na_rep="")
    for k, c in colour.items():
        styled = styled.replace(f"<td>{k}</td>", f'<td style="background:{c}">{k}</td>')
    Path(out_html).write_text(f"<html><body><h2>Verification ({summary})</h2>\n{styled}\n</body></html>\n")
    return table
