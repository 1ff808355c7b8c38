"""Free-surface extraction: one run's HDF5 result -> CSV tables with units in the header.

Tables written by :func:`extract_case` (xi = distance behind the transom, zeta = elevation about
the still-water line, Z_FS - Z_T = surface above the transom's lower edge, as the paper plots):

* mean_profile.csv   xi_m, xi_over_T, zeta_mean_m, z_fs_minus_z_t_m, std_m, rms_over_T,
                     drift_m (linear drift over the window), drift_se_m (its standard error in
                     correlated noise), detrended_rms_over_T, valid_fraction
* timeseries.csv     t_s, in_window, xi_m, z_surface_m, zeta_m (long form, every gauge sample)
* profiles.csv       t_s, xi_m, zeta_m, z_fs_minus_z_t_m (instantaneous profiles in the window)
* force.csv          t_s, fx_N_per_m, fz_N_per_m, drag_N_per_m, in_window
* snapshot.csv       one particle snapshot in the window, near the body: t_s, xi_m, z_minus_z_t_m,
                     u_m_per_s, w_m_per_s, speed_m_per_s, kind
* run.json           the result's /meta (without the case text), the snapshot time,
                     bottom_gap_m: the window's mean gap under the body's bottom, per tenth of
                     its length from the bow (:func:`bottom_gaps`), rho0 and fluid_mass_kg_per_m:
                     the fluid's mass at t = 0, the window's start and its end (the
                     diagnostics' series, linearly interpolated; open boundaries change it),
                     spray_area_m2_per_m: [t, area] of each window snapshot, the fluid more
                     than SPRAY_HEIGHT_OVER_T T above still water on the bow's side of the
                     transom (:func:`spray_area`)
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from sphcore.io import open_result
from sphcore.registry import PARTICLE_KIND
from sphcore.study import metrics, stationarity
from sphcore.study.transom import FORCE_PROBE, LID_FORCE_PROBE, SURFACE_PROBE, CasePlan

OUTPUTS = ("mean_profile", "timeseries", "profiles", "force", "snapshot", "run")
BODY, FLUID = PARTICLE_KIND.code("body"), PARTICLE_KIND.code("fluid")
BOTTOM_SECTIONS = 10
# spray: fluid this many T above still water, above the body's own waves (about T high) and the
# surge a start sends ahead in a deep tank (docs/verification.md, "The Fr_L cases' bow spray")
SPRAY_HEIGHT_OVER_T = 4.0


def _attr(v):
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, np.generic):
        return v.item()
    return v


def read_result(path) -> dict:
    """The parts of a result file the study uses, as numpy arrays and plain values. ``fx`` is
    the body's x-force plus, in the Fr_L flume, its lid's (the bow's junction force each carries
    of the other: sphcore.study.flume.planing_sections); ``fz`` the body's alone."""
    with open_result(path) as f:
        meta = {k: _attr(v) for k, v in f["meta"].attrs.items() if k != "case_yaml"}
        wake, drag = f["probes"][SURFACE_PROBE], f["probes"][FORCE_PROBE]
        lid_fx = f["probes"][LID_FORCE_PROBE]["fx"][:] if LID_FORCE_PROBE in f["probes"] else 0.0
        out = {
            "meta": meta,
            "t": wake["t"][:], "xi": wake["x"][:], "x_abs": wake["x_abs"][:],
            "z": wake["z_surface"][:],
            "force_t": drag["t"][:], "fx": drag["fx"][:] + lid_fx, "fz": drag["fz"][:],
            "snapshot_times": {name: float(g.attrs["t"]) for name, g in f["snapshots"].items()},
            "rho0": float(yaml.safe_load(_attr(f["meta"].attrs["case_yaml"]))["rho0"]),
            "mass_t": f["diagnostics"]["t"][:], "mass": f["diagnostics"]["mass"][:],
        }
    return out


def read_snapshot(path, name: str) -> dict:
    with open_result(path) as f:
        g = f["snapshots"][name]
        return {k: g[k][:] for k in ("x", "z", "u", "w", "kind")}


def transom_x(result: dict, t: float) -> float:
    """x of the transom at time t, from the gauge's absolute positions (it rides with the body)."""
    origin = result["x_abs"][:, 0] - result["xi"][0]
    return float(np.interp(t, result["t"], origin))


def bottom_gaps(snap: dict, x_transom: float, still_z: float, sections: int = BOTTOM_SECTIONS):
    """Gap [m] between the body's lowest particles and the highest fluid particle beneath them,
    in each of `sections` equal lengths of the body from the bow to the transom; NaN where that
    length of the body lies above still water (a trimmed bow) or has no fluid beneath.

    An attached flow leaves about 1 dx (mDBC) or 2 dx (DBC: its gap of about h) between the
    particle rows; a cavity under the bottom shows as a larger gap (a single-phase model has no
    air, so a void under a 2D hull is at the atmosphere's pressure and nothing holds it closed).
    """
    body, fluid = snap["kind"] == BODY, snap["kind"] == FLUID
    xb, zb = snap["x"][body], snap["z"][body]
    if xb.size == 0:
        return np.full(sections, np.nan)
    far = xb.min() if abs(xb.min() - x_transom) > abs(xb.max() - x_transom) else xb.max()
    edges = np.linspace(far, x_transom, sections + 1)
    gaps = np.full(sections, np.nan)
    xf, zf = snap["x"][fluid], snap["z"][fluid]
    for k in range(sections):
        lo, hi = sorted((edges[k], edges[k + 1]))
        sec = (xb >= lo) & (xb <= hi)
        if not sec.any() or zb[sec].min() >= still_z:
            continue
        bottom = zb[sec].min()
        under = (xf >= lo) & (xf <= hi) & (zf < bottom)
        if under.any():
            gaps[k] = bottom - zf[under].max()
    return gaps


def spray_area(snap: dict, x_transom: float, bow_side: float, still_z: float, height: float,
               dx: float) -> float:
    """Area [m^2 per m of span] of the fluid more than ``height`` above still water on the bow's
    side of the transom (x - x_transom of sign ``bow_side``), each particle dx^2: the spray the
    body throws up. Its growth over the window is the flux thrown (metrics.spray_flux)."""
    fluid = snap["kind"] == FLUID
    ahead = bow_side * (snap["x"] - x_transom) > 0.0
    return float(np.count_nonzero(fluid & ahead & (snap["z"] > still_z + height))) * dx * dx


def window_snapshots(times: dict, start: float, end: float) -> list:
    """Names of the snapshots inside the window [start, end]."""
    return [n for n, t in times.items() if start - 1e-9 <= t <= end + 1e-9]


def pick_snapshot(times: dict, start: float, end: float) -> str:
    """The last snapshot inside the window, else the last one."""
    pool = window_snapshots(times, start, end) or list(times)
    return max(pool, key=lambda n: times[n])


def extract_case(run_path, plan: CasePlan, out: dict, instantaneous: int = 4,
                 result: dict | None = None) -> None:
    """Write the tables of one case; ``out`` maps each name of OUTPUTS to a path. ``result`` is
    ``read_result(run_path)`` where the caller has it already (one run, many windows)."""
    res = read_result(run_path) if result is None else result
    t, xi, z = res["t"], res["xi"], res["z"]
    T, still = plan.draft_m, plan.still_water_z_m
    mask = metrics.window_mask(t, plan.window_start_s, plan.end_s)
    zbar = metrics.mean_profile(z, mask)
    rms = metrics.rms_profile(z, mask, T)
    valid = np.isfinite(z[mask]).mean(axis=0) if mask.any() else np.zeros(len(xi))
    pd.DataFrame({"xi_m": xi, "xi_over_T": xi / T, "zeta_mean_m": zbar - still,
                  "z_fs_minus_z_t_m": zbar - plan.transom_z_m, "std_m": rms * T,
                  "rms_over_T": rms, "mean_se_m": stationarity.mean_standard_error(z, mask),
                  "drift_m": stationarity.drift_profile(t, z, mask),
                  "drift_se_m": stationarity.drift_standard_error(t, z, mask),
                  "detrended_rms_over_T": stationarity.detrended_rms_profile(t, z, mask, T),
                  "valid_fraction": valid}).to_csv(out["mean_profile"], index=False)

    nt, nx = z.shape
    pd.DataFrame({"t_s": np.repeat(t, nx), "in_window": np.repeat(mask, nx),
                  "xi_m": np.tile(xi, nt), "z_surface_m": z.ravel(),
                  "zeta_m": z.ravel() - still}).to_csv(out["timeseries"], index=False)

    idx = np.flatnonzero(mask)
    picks = idx[np.linspace(0, len(idx) - 1, min(instantaneous, len(idx))).round().astype(int)] \
        if len(idx) else np.array([nt - 1])
    rows = [pd.DataFrame({"t_s": t[i], "xi_m": xi, "zeta_m": z[i] - still,
                          "z_fs_minus_z_t_m": z[i] - plan.transom_z_m}) for i in np.unique(picks)]
    pd.concat(rows, ignore_index=True).to_csv(out["profiles"], index=False)

    ft = res["force_t"]
    sign = -1.0  # towed in -x, or the flume's stream in +x past the body (transom): drag = fx
    pd.DataFrame({"t_s": ft, "fx_N_per_m": res["fx"], "fz_N_per_m": res["fz"],
                  "drag_N_per_m": -sign * res["fx"],
                  "in_window": metrics.window_mask(ft, plan.window_start_s, plan.end_s)}
                 ).to_csv(out["force"], index=False)

    name = pick_snapshot(res["snapshot_times"], plan.window_start_s, plan.end_s)
    ts = res["snapshot_times"][name]
    snap = read_snapshot(run_path, name)
    x_t = transom_x(res, ts)
    xs = snap["x"] - x_t  # behind the transom is +x (towed in -x; the flume's stream in +x)
    keep = (xs >= -1.5 * plan.body_length_m) & (xs <= xi[-1] + 2 * plan.dx_m)
    speed = np.hypot(snap["u"], snap["w"])
    pd.DataFrame({"t_s": ts, "xi_m": xs[keep], "z_minus_z_t_m": snap["z"][keep] - plan.transom_z_m,
                  "u_m_per_s": snap["u"][keep], "w_m_per_s": snap["w"][keep],
                  "speed_m_per_s": speed[keep], "kind": snap["kind"][keep]}
                 ).to_csv(out["snapshot"], index=False)

    times = res["snapshot_times"]
    inside = window_snapshots(times, plan.window_start_s, plan.end_s) or [name]
    snaps = {n: read_snapshot(run_path, n) for n in inside}
    gaps = np.array([bottom_gaps(snaps[n], transom_x(res, times[n]), still) for n in inside])
    bow_side = -1.0   # behind the transom is +x (see xs above), the bow on the -x side
    spray = [[times[n], spray_area(snaps[n], transom_x(res, times[n]), bow_side, still,
                         SPRAY_HEIGHT_OVER_T * T, plan.dx_m)]
             for n in sorted(inside, key=times.get)]
    finite = np.isfinite(gaps)
    mean_gap = np.where(finite.any(axis=0), np.where(finite, gaps, 0.0).sum(axis=0)
                        / np.maximum(finite.sum(axis=0), 1), np.nan)
    info = dict(res["meta"], snapshot=name, snapshot_t_s=ts, samples=int(nt),
                window_samples=int(mask.sum()),
                bottom_gap_m=[None if not np.isfinite(v) else float(v) for v in mean_gap],
                spray_area_m2_per_m=spray, rho0=res["rho0"], fluid_mass_kg_per_m={
                    k: float(np.interp(v, res["mass_t"], res["mass"])) for k, v in
                    (("start", 0.0), ("window_start", plan.window_start_s), ("window_end", plan.end_s))})
    Path(out["run"]).write_text(json.dumps(info, indent=1, default=str) + "\n")
