"""The paper's claims, checked against this study's metrics (Dashtimanesh & Ghadimi 2014).

Section 6.1: the max RMS of elevation (Eq. 17) is small at Fr_T = 0.5, peaks near Fr_T = 1.5,
falls at Fr_T = 2.0-2.5 and levels off beyond; the wavelength and the wave slope follow linear
theory at Fr_T >= 2.5. Section 7: the rooster tail grows with Fr_L. Each claim gets what the
numbers say (``numbers``: agree / disagree / no data) and a ``verdict`` that also weighs the
evidence: "inconclusive" where a case it rests on has a non-stationary window or a max RMS below
its noise floor (or, for the wavelength, was measured from one crest's width: `half_wave_caveat`),
or where the bootstrap intervals (sphcore.study.uncertainty) overlap so that
the order is not resolved. Tolerances are config values (``claims`` in config/config.yaml).

The Fr_L gauges are judged on whether they reach the first crest of the wake: the highest
column of the mean profile must lie inside the gauge, not on its first or last EDGE_COLUMNS
columns (a surface that only falls from the transom, or still rises at the gauge's end). Where
it does not, the row says how far the gauge reaches, where the linear dry-transom wave (deep water)
puts its first crest (xi = pi U^2 / g, :func:`sphcore.study.waves.linear_profile`) and what a
gauge reaching it would cost (the plan of the same case with a longer gauge, sphcore.study.cost).
"""

from __future__ import annotations

import copy
import html
import math

import numpy as np
import pandas as pd

from sphcore.study import stationarity

COLUMNS = ("claim", "section", "numbers", "verdict", "evidence")
EDGE_COLUMNS = 2    # a maximum on the gauge's first or last 2 columns is no crest


def interval(row, unc: pd.DataFrame, name: str) -> tuple[float, float, float]:
    """(value, low, high) of a metric of a case: the bootstrap interval where the uncertainty
    table has one, else (value, value, value)."""
    v = float(row[name])
    if unc is not None and len(unc) and f"{name}_low" in unc:
        u = unc[unc["case"] == row["case"]]
        if len(u) and np.isfinite(u[f"{name}_low"].iloc[0]):
            return v, float(u[f"{name}_low"].iloc[0]), float(u[f"{name}_high"].iloc[0])
    return v, v, v


def quality(rows) -> list[str]:
    """Why these cases' numbers cannot settle a claim: non-stationary windows, max RMS below
    the noise floor (one entry per reason, naming the cases). A non-stationary case is also
    told as a drift beyond its noise or a window too short to tell
    (stationarity.drift_beyond_noise), where its row has the noise's count."""
    out = []
    moving = [r for r in rows if r["stationary"] != "yes"]
    if moving:
        kind = {True: [], False: []}
        for r in moving:
            real = stationarity.drift_beyond_noise(r.get("nonstationary_columns"),
                                                   r.get("nonstationary_columns_by_noise"))
            if real is not None:
                kind[real].append(r["case"])
        why = "; ".join(f"{text}: {', '.join(kind[key])}" for key, text in
                        ((True, "a drift beyond the noise"), (False, "windows too short to tell"))
                        if kind[key])
        out.append(f"non-stationary: {', '.join(r['case'] for r in moving)}"
                   + (f" ({why})" if why else ""))
    bad = [r["case"] for r in rows if r["below_noise_floor"] == "yes"]
    if bad:
        out.append(f"below noise floor: {', '.join(bad)}")
    return out


def half_wave_caveat(rows) -> list[str]:
    """The cases whose wavelength is twice the first crest's width at the mean level
    (metrics.wavelength's last resort, a gauge shorter than a wave): a steep crest is narrower
    than half a wave, by ka/pi for a second-order Stokes wave (5 % at ka = 0.17), so those
    numbers cannot settle a claim."""
    bad = [r["case"] for r in rows if r.get("wavelength_method") == "half_wave_zero_crossings"]
    return ([f"half-wave crossings (a steep crest reads short by ka/pi): {', '.join(bad)}"]
            if bad else [])


def verdict(agree: bool | None, resolved: bool, caveats: list[str]) -> tuple[str, str]:
    """(numbers, verdict) of a claim from whether the numbers agree, whether the intervals
    resolve the comparison, and the data-quality caveats."""
    if agree is None:
        return "no data", "inconclusive"
    numbers = "agree" if agree else "disagree"
    if caveats or not resolved:
        return numbers, "inconclusive"
    return numbers, numbers + "s"


def _fmt(v: tuple[float, float, float]) -> str:
    return f"{v[0]:.3g} [{v[1]:.3g}, {v[2]:.3g}]" if v[1] != v[2] else f"{v[0]:.3g}"


def _max_rms_claims(table, unc, tol) -> list[dict]:
    sweep = table[table["family"] == "fr_t"].sort_values("Fr_T")
    if sweep.empty:
        return []
    # Fr_T keys to 6 decimals: a case's Fr_T is U/sqrt(gT) recomputed (1.4999999999999998)
    rms = {round(float(r["Fr_T"]), 6): interval(r, unc, "max_rms") for _, r in sweep.iterrows()}
    every = [r for _, r in sweep.iterrows()]
    caveats = quality(every)
    note = ("; ".join(caveats) + ". ") if caveats else ""
    values = "; ".join(f"Fr_T {f:g}: {_fmt(v)}" for f, v in rms.items())
    peak_f = max(rms, key=lambda f: rms[f][0])
    peak = rms[peak_f]
    out = []
    # small at 0.5
    if 0.5 in rms:
        low = rms[0.5]
        agree = low[0] <= tol["small_fraction"] * peak[0]
        out.append(("max RMS is small at Fr_T = 0.5", "6.1",
                    *verdict(agree, low[2] < peak[1] or not agree, caveats),
                    f"{note}max RMS/T at 0.5 {_fmt(low)} against the sweep's peak {_fmt(peak)} at "
                    f"Fr_T {peak_f:g}; small: <= {tol['small_fraction']:g} of the peak"))
    # peaks near 1.5
    near = [f for f in rms if abs(f - 1.5) <= tol["peak_window"]]
    far = [f for f in rms if f not in near]
    agree = peak_f in near
    best_far = max(far, key=lambda f: rms[f][0]) if far else None
    best_near = max(near, key=lambda f: rms[f][0]) if near else None
    resolved = (best_far is None or best_near is None
                or rms[best_near][1] > rms[best_far][2] or rms[best_far][1] > rms[best_near][2])
    out.append(("max RMS peaks near Fr_T = 1.5", "6.1", *verdict(agree, resolved, caveats),
                f"{note}peak at Fr_T {peak_f:g} (near: within {tol['peak_window']:g} of 1.5); "
                f"{values}"))
    # falls at 2.0-2.5
    if all(f in rms for f in (1.5, 2.0, 2.5)):
        agree = rms[2.0][0] < rms[1.5][0] and rms[2.5][0] < rms[1.5][0]
        resolved = (rms[2.0][2] < rms[1.5][1] and rms[2.5][2] < rms[1.5][1]) or not agree
        out.append(("max RMS falls at Fr_T = 2.0-2.5", "6.1",
                    *verdict(agree, resolved, caveats),
                    f"{note}1.5: {_fmt(rms[1.5])}, 2.0: {_fmt(rms[2.0])}, 2.5: {_fmt(rms[2.5])}"))
    # levels off beyond
    beyond = [f for f in rms if f >= 2.5]
    if len(beyond) >= 2:
        v = np.array([rms[f][0] for f in beyond])
        spread = (v.max() - v.min()) / v.mean()
        out.append(("max RMS levels off beyond Fr_T = 2.5", "6.1",
                    *verdict(bool(spread <= tol["level_off_spread"]), True, caveats),
                    f"{note}spread (max - min)/mean {spread:.2f} over Fr_T "
                    f"{', '.join(f'{f:g}' for f in beyond)} (level: <= "
                    f"{tol['level_off_spread']:g}); {values}"))
    return [dict(zip(COLUMNS, r)) for r in out]


def _linear_claims(table, unc, tol) -> list[dict]:
    fast = table[(table["family"] == "fr_t") & (table["Fr_T"] >= 2.5 - 1e-9)].sort_values("Fr_T")
    out = []
    for name, col, lin, key in (("wavelength", "wavelength_m", "wavelength_linear_m",
                                 "wavelength_tolerance"),
                                ("wave slope", "wave_slope", "wave_slope_linear",
                                 "slope_tolerance")):
        if fast.empty:
            continue
        parts, ok, resolved, missing = [], [], True, False
        for _, r in fast.iterrows():
            v = interval(r, unc, col)
            if not math.isfinite(v[0]):
                missing = True
                parts.append(f"Fr_T {r['Fr_T']:g}: not found")
                continue
            ref = float(r[lin])
            within = abs(v[0] / ref - 1.0) <= tol[key]
            ok.append(within)
            # the interval decides only if it lies wholly inside or outside the tolerance band
            lo, hi = ref * (1.0 - tol[key]), ref * (1.0 + tol[key])
            resolved &= (lo <= v[1] and v[2] <= hi) or v[2] < lo or v[1] > hi
            parts.append(f"Fr_T {r['Fr_T']:g}: {_fmt(v)} / linear {ref:.3g} = "
                         f"{v[0] / ref:.3f}")
        agree = None if not ok else (all(ok) and not missing)
        caveats = quality([r for _, r in fast.iterrows()])
        if name == "wavelength":
            caveats += half_wave_caveat([r for _, r in fast.iterrows()])
        note = ("; ".join(caveats) + ". ") if caveats else ""
        out.append(dict(zip(COLUMNS, (
            f"{name} follows linear theory at Fr_T >= 2.5", "6.2",
            *verdict(agree, resolved, caveats),
            f"{note}within {tol[key]:.0%} of linear theory; " + "; ".join(parts)))))
    return out


def rooster_tail(profile: pd.DataFrame) -> dict:
    """The mean surface's highest column (``zeta_mean_m``, about still water): its height and
    position [m]; ``where``: "inside" the gauge (a crest where it stands above still water),
    "transom" (on the first
    EDGE_COLUMNS columns: the surface only falls from the transom) or "end" (on the last: it
    still rises); and the gauge's reach [m]."""
    zeta = profile["zeta_mean_m"].to_numpy()
    xi = profile["xi_m"].to_numpy()
    k = int(np.argmax(np.where(np.isfinite(zeta), zeta, -np.inf)))
    where = ("transom" if k < EDGE_COLUMNS else "end" if k >= len(xi) - EDGE_COLUMNS
             else "inside")
    return {"height_m": float(zeta[k]), "xi_m": float(xi[k]), "where": where,
            "reach_m": float(xi[-1])}


def is_crest(tail: dict) -> bool:
    """Whether a :func:`rooster_tail` is a crest: inside the gauge and above still water (a bump
    inside a stream depressed below still water, as a supercritical tank leaves it, is none)."""
    return tail["where"] == "inside" and tail["height_m"] > 0.0


def _rooster_claims(table, tails: dict, trim: float, crest_costs: dict) -> list[dict]:
    fr_l = table[(table["family"] == "fr_l") & np.isclose(table["trim_deg"], trim)]
    fr_l = fr_l.sort_values("Fr_L")
    rows = [r for _, r in fr_l.iterrows() if r["case"] in tails]
    if not rows:
        return []
    heights = [tails[r["case"]]["height_m"] for r in rows]
    caveats = quality(rows)
    note = ("; ".join(caveats) + ". ") if caveats else ""
    agree = bool(np.all(np.diff(heights) > 0.0)) if len(heights) > 1 else None
    out = [dict(zip(COLUMNS, (
        f"the rooster tail grows with Fr_L (trim {trim:g} deg)", "7",
        *verdict(agree, True, caveats),
        note + "; ".join(f"Fr_L {r['Fr_L']:g}: {tails[r['case']]['height_m'] * 100:.1f} cm at "
                         f"xi {tails[r['case']]['xi_m']:.2f} m" for r in rows))))]
    for r in rows:
        t = tails[r["case"]]
        if is_crest(t):
            text = (f"highest mean column {t['height_m'] * 100:.1f} cm at xi {t['xi_m']:.2f} m, "
                    f"inside the gauge (reach {t['reach_m']:.2f} m)")
            numbers = "agree"
        else:
            c = crest_costs.get(r["case"], {})
            shape = ("still rises at the gauge's end" if t["where"] == "end"
                     else "only falls from the transom" if t["where"] == "transom"
                     else f"stays below still water (highest {t['height_m'] * 100:.1f} cm at xi "
                          f"{t['xi_m']:.2f} m)")
            text = (f"the mean surface {shape}: reach {t['reach_m']:.2f} m; "
                    f"the linear first crest of deep water (a length scale, not a prediction: "
                    f"this tank is supercritical, Fr_H {r['depth_froude']:.1f}, with no steady "
                    f"wave train) lies at pi U^2/g = "
                    f"{c.get('crest_xi_m', math.nan):.2f} m; a gauge reaching it costs "
                    f"{c.get('particle_steps', math.nan):.3g} particle-steps "
                    f"({c.get('particles', 0):,} particles), "
                    f"{c.get('ratio', math.nan):.1f}x this case's plan")
            numbers = "disagree"
        out.append(dict(zip(COLUMNS, (f"the {r['case']} gauge reaches the first crest", "7",
                                      numbers, numbers + "s", text))))
    return out


def crest_cost(spec: dict, speed: float, g: float) -> dict:
    """Plan of the Fr_L case ``spec`` with its gauge reaching the linear first crest
    xi = pi U^2/g: particles, particle-steps and the ratio to the case as planned."""
    from sphcore.study.cost import estimate

    base = estimate(spec)
    crest = math.pi * speed ** 2 / g
    longer = copy.deepcopy(spec)
    longer["family_config"]["probe_length_m"] = max(crest * 1.05,
                                                    float(spec["family_config"]["probe_length_m"]))
    est = estimate(longer)
    steps = est["particles"] * est["steps"]
    return {"crest_xi_m": crest, "particles": est["particles"], "particle_steps": steps,
            "ratio": steps / (base["particles"] * base["steps"])}


def check_claims(table: pd.DataFrame, uncertainty: pd.DataFrame | None, tails: dict,
                 tolerances: dict, trim: float, crest_costs: dict | None = None) -> pd.DataFrame:
    """Every claim's row (COLUMNS) from the metrics table, the bootstrap intervals, the Fr_L
    rooster tails (:func:`rooster_tail` per case name) and the config's tolerances."""
    rows = (_max_rms_claims(table, uncertainty, tolerances)
            + _linear_claims(table, uncertainty, tolerances)
            + _rooster_claims(table, tails, trim, crest_costs or {}))
    return pd.DataFrame(rows, columns=list(COLUMNS))


def write_claims(claims: pd.DataFrame, out_csv, out_html, study: str) -> None:
    claims.to_csv(out_csv, index=False)
    counts = claims["verdict"].value_counts().to_dict()
    summary = ", ".join(f"{v} {k}" for k, v in sorted(counts.items()))
    body = claims.to_html(index=False, escape=True)
    with open(out_html, "w") as f:
        f.write(f"<html><head><meta charset='utf-8'></head><body><h3>The paper's claims, "
                f"checked on the {html.escape(study)} study</h3><p>{html.escape(summary)}</p>"
                f"{body}</body></html>\n")
