"""The paper's claims checked on synthetic metrics tables whose answer is known."""
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from sphcore.study import claims, transom, waves

ROOT = Path(__file__).resolve().parents[2]
TOL = yaml.safe_load((ROOT / "config/config.yaml").read_text())["claims"]
FR_T = [0.5, 1.0, 1.5, 2.0, 2.5, 3.0, 3.5]
PAPER_RMS = [0.05, 0.20, 0.40, 0.25, 0.12, 0.11, 0.12]    # the trend of paper section 6.1


def sweep(rms=PAPER_RMS, wavelength_ratio=1.02, slope_ratio=0.97, stationary="yes"):
    rows = []
    for f, r in zip(FR_T, rms):
        lam = waves.deep_water_wavelength(f * math.sqrt(9.81 * 0.05))
        # Fr_T as the metrics table has it: U/sqrt(gT) recomputed, not the config's number
        rows.append({"case": transom.fr_t_name(f), "family": "fr_t",
                     "Fr_T": f * math.sqrt(9.81 * 0.05) / math.sqrt(9.81 * 0.05), "Fr_L": np.nan,
                     "trim_deg": 0.0, "max_rms": r, "stationary": stationary,
                     "below_noise_floor": "no", "wavelength_m": wavelength_ratio * lam,
                     "wavelength_linear_m": lam,
                     "wave_slope": slope_ratio * float(waves.linear_wave_slope(f)),
                     "wave_slope_linear": float(waves.linear_wave_slope(f)),
                     "depth_froude": 0.7, "U_m_per_s": f * math.sqrt(9.81 * 0.05)})
    return pd.DataFrame(rows)


def intervals(table, half_width):
    """Bootstrap-like intervals value +- half_width x value of every metric."""
    out = {"case": table["case"]}
    for col in ("max_rms", "wave_slope", "wavelength_m"):
        out[f"{col}_low"] = table[col] * (1 - half_width)
        out[f"{col}_high"] = table[col] * (1 + half_width)
    return pd.DataFrame(out)


def verdicts(table, unc=None, **kw):
    result = claims.check_claims(table, unc, {}, TOL, 4.0, **kw)
    return dict(zip(result["claim"], result["verdict"])), result


def test_the_paper_trend_with_tight_intervals_agrees_with_every_claim():
    table = sweep()
    got, _ = verdicts(table, intervals(table, 0.02))
    assert got == {"max RMS is small at Fr_T = 0.5": "agrees",
                   "max RMS peaks near Fr_T = 1.5": "agrees",
                   "max RMS falls at Fr_T = 2.0-2.5": "agrees",
                   "max RMS levels off beyond Fr_T = 2.5": "agrees",
                   "wavelength follows linear theory at Fr_T >= 2.5": "agrees",
                   "wave slope follows linear theory at Fr_T >= 2.5": "agrees"}


def test_a_peak_at_high_froude_disagrees():
    rms = [0.05, 0.1, 0.15, 0.2, 0.3, 0.6, 0.9]          # grows all the way: no peak at 1.5
    table = sweep(rms)
    got, _ = verdicts(table, intervals(table, 0.02))
    assert got["max RMS peaks near Fr_T = 1.5"] == "disagrees"
    assert got["max RMS falls at Fr_T = 2.0-2.5"] == "disagrees"
    assert got["max RMS levels off beyond Fr_T = 2.5"] == "disagrees"


def test_non_stationary_windows_or_wide_intervals_are_inconclusive_not_hidden():
    table = sweep(stationary="no")
    got, result = verdicts(table, intervals(table, 0.02))
    assert set(got.values()) == {"inconclusive"}
    assert set(result["numbers"]) == {"agree"}            # what the numbers say stays visible
    assert result["evidence"].str.contains("non-stationary: FrT").all()
    # with the noise's count, the evidence tells a real drift from a window too short to tell
    counted = table.assign(nonstationary_columns=[5, 50, 5, 5, 5, 5, 5],
                           nonstationary_columns_by_noise=[4.0, 10.0, 6.0, 4.0, 4.0, 4.0, 4.0])
    _, result = verdicts(counted, intervals(counted, 0.02))
    sweep_rows = result[result["claim"].str.startswith("max RMS")]["evidence"]
    assert sweep_rows.str.contains(
        r"\(a drift beyond the noise: FrT1.00; windows too short to tell: FrT0.50, FrT1.50").all()
    fast_rows = result[result["claim"].str.contains("linear theory")]["evidence"]
    assert fast_rows.str.contains(r"\(windows too short to tell: FrT2.50, FrT3.00").all()
    table = sweep()
    got, _ = verdicts(table, intervals(table, 0.6))        # peak not resolved from its neighbours
    assert got["max RMS peaks near Fr_T = 1.5"] == "inconclusive"


def test_wavelength_off_linear_theory_disagrees():
    table = sweep(wavelength_ratio=1.2, slope_ratio=0.5)
    got, _ = verdicts(table)
    assert got["wavelength follows linear theory at Fr_T >= 2.5"] == "disagrees"
    assert got["wave slope follows linear theory at Fr_T >= 2.5"] == "disagrees"


def test_wavelength_from_one_crest_width_is_inconclusive():
    table = sweep()
    table["wavelength_method"] = "crest_to_trough"
    got, _ = verdicts(table)
    assert got["wavelength follows linear theory at Fr_T >= 2.5"] == "agrees"
    table.loc[table["case"] == transom.fr_t_name(2.5), "wavelength_method"] = "half_wave_zero_crossings"
    got, rows = verdicts(table)
    assert got["wavelength follows linear theory at Fr_T >= 2.5"] == "inconclusive"
    evidence = rows.set_index("claim").loc["wavelength follows linear theory at Fr_T >= 2.5", "evidence"]
    assert "half-wave crossings" in evidence and transom.fr_t_name(2.5) in evidence
    assert got["wave slope follows linear theory at Fr_T >= 2.5"] == "agrees"


def test_rooster_tail_crest_is_found_inside_the_gauge_or_its_absence_said():
    xi = np.linspace(0.025, 2.0, 40)
    crest = pd.DataFrame({"xi_m": xi, "zeta_mean_m": -0.05 + 0.1 * np.exp(-((xi - 1.0) / 0.3) ** 2)})
    rising = pd.DataFrame({"xi_m": xi, "zeta_mean_m": 0.02 * xi})
    falling = pd.DataFrame({"xi_m": xi, "zeta_mean_m": -0.02 * xi})
    t = claims.rooster_tail(crest)
    assert t["where"] == "inside" and t["xi_m"] == pytest.approx(1.0, abs=0.03)
    assert t["height_m"] == pytest.approx(0.05, abs=1e-3)
    assert claims.rooster_tail(rising)["where"] == "end"
    assert claims.rooster_tail(falling)["where"] == "transom"


def test_rooster_tail_growth_and_the_cost_of_reaching_the_crest():
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    specs = transom.study_cases(config)
    rows, tails, costs = [], {}, {}
    for k, fr in enumerate((1.0, 1.75, 2.85)):
        name = transom.fr_l_name(fr, 4.0)
        plan = transom.plan_case(specs[name])
        rows.append({"case": name, "family": "fr_l", "Fr_T": plan.froude_t, "Fr_L": fr,
                     "trim_deg": 4.0, "max_rms": 0.3, "stationary": "yes",
                     "below_noise_floor": "no", "depth_froude": plan.depth_froude,
                     "U_m_per_s": plan.speed_m_per_s})
        tails[name] = {"height_m": 0.01 * (k + 1), "xi_m": 0.5, "where": "inside",
                       "reach_m": 2.0}
    table = pd.DataFrame(rows)
    result = claims.check_claims(table, None, tails, TOL, 4.0)
    assert result.set_index("claim").loc["the rooster tail grows with Fr_L (trim 4 deg)",
                                         "verdict"] == "agrees"
    # the fastest case's gauge ends before the crest: its row gives the reach and the cost
    name = transom.fr_l_name(2.85, 4.0)
    tails[name] = {**tails[name], "where": "end"}
    costs[name] = claims.crest_cost(specs[name], rows[2]["U_m_per_s"], 9.81)
    assert costs[name]["crest_xi_m"] == pytest.approx(math.pi * rows[2]["U_m_per_s"] ** 2 / 9.81)
    assert costs[name]["ratio"] > 2.0                      # a 25 m gauge against a 2 m one
    result = claims.check_claims(table, None, tails, TOL, 4.0, costs).set_index("claim")
    row = result.loc[f"the {name} gauge reaches the first crest"]
    assert row["verdict"] == "disagrees"
    assert "still rises" in row["evidence"] and "particle-steps" in row["evidence"]
    # a highest column inside the gauge but below still water (a bump in the stream that leaves
    # a dry transom in a supercritical tank) is no crest
    tails[name] = {**tails[name], "where": "inside", "height_m": -0.057, "xi_m": 1.28}
    row = claims.check_claims(table, None, tails, TOL, 4.0, costs).set_index("claim").loc[
        f"the {name} gauge reaches the first crest"]
    assert row["verdict"] == "disagrees" and "stays below still water" in row["evidence"]
