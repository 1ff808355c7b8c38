"""Dam-break impact pressure, Lobovsky et al. (2014), H = 300 mm, sensor 2, against the
percentile band of the repeated experiments (resources/verification/; docs/verification.md).

Beside the sensor on the wall face, the probe ``BULK_PROBE`` reads the same heights 3 dx inside
the fluid, beyond the reach of the wall's own first fluid layer (its kernel support is 2.6-3 dx):
its post-impact mean is an INFO row, so that the table tells the wall treatment's effect on the
sensor from the flow's (a DBC wall's first fluid layer holds a lower pressure than the fluid
behind it; docs/verification.md, "The Lobovsky sensor and the wall's first layer").

The judged peak is the 1 ms average. A weakly compressible impact adds a spike of about
rho0 c0 u_n at first contact, a millisecond or two long: doubling c0 doubles it (docs/verification.md,
"The modern preset: A = 1 with the volume term"). An INFO row gives the peak of both the run
and the experiments' median averaged over ``peak_info_average_s`` (10 ms), where the spike is
spread out and the impact's hump remains."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pandas as pd

from sphcore.study.verification.table import G, _fig, _save, read_run, row


BULK_PROBE = "sensor2_bulk"


def moving_average(t, p, span_s):
    """p averaged over a centred window of span_s (a whole number of samples of the series t)."""
    n = max(1, int(round(span_s / np.median(np.diff(t)))))
    return np.convolve(p, np.ones(n) / n, mode="same")


def _p_star(pr, H, rho0, smooth_s):
    """(raw, moving-averaged) p* of a pressure probe: the mean over its points, 0 with no fluid."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # rows of no fluid: NaN
        p = np.nanmean(pr["p"], axis=1) / (rho0 * G * H)
    p = np.where(np.isfinite(p), p, 0.0)  # no fluid near the sensor yet: p = 0
    return p, moving_average(pr["t"], p, smooth_s)


def lobovsky_series(run, H=0.3, rho0=1000.0, smooth_s=1e-3, probe="sensor2"):
    """p* = p / (rho0 g H) at sensor 2 (mean over its face points), moving-averaged over
    ``smooth_s``, against T = t sqrt(g/H); with the run's ``BULK_PROBE`` also its p*
    (``p_star_bulk``, same average)."""
    pr = run["probes"][probe]
    t = pr["t"]
    p, ps = _p_star(pr, H, rho0, smooth_s)
    out = pd.DataFrame({"t_s": t, "T": t * math.sqrt(G / H), "p_star": ps, "p_star_raw": p})
    if BULK_PROBE in run["probes"]:
        out["p_star_bulk"] = _p_star(run["probes"][BULK_PROBE], H, rho0, smooth_s)[1]
    return out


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
    span = spec.get("peak_info_average_s")
    if span and "p_star_raw" in series:
        seconds_per_T = series["t_s"].iloc[-1] / T[-1]  # sqrt(H / g)
        slow = moving_average(series["t_s"].to_numpy(), series["p_star_raw"].to_numpy(), span)
        curves = {c: moving_average(rT * seconds_per_T, ref[c].to_numpy(), span)[rsel].max()
                  for c in ("p2.5", "median", "p97.5")}
        rows.append(row("Lobovsky H=300", f"peak p* at sensor 2 ({span * 1e3:g} ms average)",
                        float(slow[sel].max()) if sel.any() else math.nan, float(curves["median"]),
                        math.nan, "info", "p*",
                        f"reference: the median's peak at the same average (2.5-97.5 % "
                        f"[{curves['p2.5']:.3g}, {curves['p97.5']:.3g}]); the 1 ms row's excess is the "
                        "acoustic spike of first contact"))
    lo, hi = spec["plateau_window_T"]
    sel, rsel = (T >= lo) & (T <= hi), (rT >= lo) & (rT <= hi)
    mband = (float(ref["p2.5"][rsel].mean()), float(ref["p97.5"][rsel].mean()))
    rows.append(row("Lobovsky H=300", f"mean p* over {lo}<=T<={hi} (after the impact)",
                    float(p[sel].mean()) if sel.any() else math.nan, mband, mband, "band", "p*",
                    "band: window means of the 2.5 % and 97.5 % curves"))
    if "p_star_bulk" in series:
        bulk = series["p_star_bulk"].to_numpy()
        rows.append(row("Lobovsky H=300", f"mean p* over {lo}<=T<={hi}, 3 dx inside the fluid",
                        float(bulk[sel].mean()) if sel.any() else math.nan,
                        float(ref["median"][rsel].mean()), math.nan, "info", "p*",
                        f"the sensor's heights beyond the wall's first fluid layer; reference: the "
                        f"median's window mean (band [{mband[0]:.3g}, {mband[1]:.3g}])"))
    return rows


def lobovsky_figure(series, ref, out_png, out_pdf=None, slow_s=None):
    """p*(T) at sensor 2 against the experiments' band and median; with slow_s also the run's
    p* averaged over slow_s (the INFO row's average: the contact spike spread out)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 3.6))
    sel = ref["T"] <= series["T"].max()
    ax.fill_between(ref["T"][sel], ref["p2.5"][sel], ref["p97.5"][sel], color="0.8",
                    label="Lobovsky et al. 2014, 2.5-97.5 %")
    ax.plot(ref["T"][sel], ref["median"][sel], "k-", lw=0.8, label="median")
    ax.plot(series["T"], series["p_star"], "C3-", lw=1, label="SPH (1 ms average)")
    if slow_s and "p_star_raw" in series:
        ax.plot(series["T"], moving_average(series["t_s"].to_numpy(), series["p_star_raw"].to_numpy(),
                                            slow_s), "C1-", lw=1.2, label=f"SPH ({slow_s * 1e3:g} ms average)")
    if "p_star_bulk" in series:
        ax.plot(series["T"], series["p_star_bulk"], "C0--", lw=0.8, label="SPH, 3 dx inside the fluid")
    ax.set(xlabel="T = t sqrt(g/H)", ylabel="p / (rho g H)", xlim=(2.0, series["T"].max()),
           title="H = 300 mm, sensor 2 (15 mm)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    _save(fig, out_png, out_pdf)


def compare(inputs: dict, outputs: dict, vconfig: dict, refs: dict) -> list:
    """Rows of the Lobovsky run (inputs["run"]), its p*(T) series (outputs["series"]), figure."""
    s = lobovsky_series(read_run(inputs["run"]), vconfig["lobovsky"]["depth_m"])
    s.to_csv(outputs["series"], index=False)
    rows = lobovsky_rows(s, refs["lobovsky_sensor2"], vconfig["lobovsky"])
    lobovsky_figure(s, refs["lobovsky_sensor2"], *_fig(outputs, "figure"),
                    slow_s=vconfig["lobovsky"].get("peak_info_average_s"))
    return rows
