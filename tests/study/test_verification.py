"""Verification suite (sphcore.study.verification): the analytic references against their check
values, the comparison functions on synthetic inputs, and the `verification` target's DAG (dry run).
The long runs themselves are the workflow's (`snakemake verification`), not CI's."""
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sphcore.study import verification as V

ROOT = Path(__file__).resolve().parents[2]


def test_row_criteria():
    assert V.row("c", "q", 1.03, 1.0, 0.05, "rel")["pass"] == "PASS"
    r = V.row("c", "q", 1.06, 1.0, 0.05, "rel")
    assert r["pass"] == "FAIL" and r["error"] == pytest.approx(0.06)
    assert V.row("c", "q", 0.1, 0.0, 0.2, "max")["pass"] == "PASS"
    assert V.row("c", "q", 0.3, 0.0, 0.2, "min")["pass"] == "PASS"
    b = V.row("c", "q", 2.5, (1.0, 2.0), (1.0, 2.0), "band")
    assert b["pass"] == "FAIL" and b["error"] == pytest.approx(0.5) and b["tolerance"] == "[1, 2]"
    nan = V.row("c", "q", float("nan"), 1.0, 0.1, "abs")
    assert nan["pass"] == "FAIL" and "NaN" in nan["note"]
    assert V.row("c", "q", 1.0, 1.0, math.nan, "info")["pass"] == "INFO"


@pytest.mark.parametrize("t, ref", [(0.0225, 4.466e-6), (0.045, 8.469e-6), (0.1125, 1.650e-5),
                                    (0.225, 2.220e-5), (50.0, 2.500e-5)])
def test_poiseuille_series_check_values(t, ref):
    assert V.poiseuille_series(5e-4, t, 1e-3, 1e-6, 2e-4) == pytest.approx(ref, rel=2e-4)


@pytest.mark.parametrize("t, ref", [(0.0225, 4.61e-7), (0.045, 2.390e-6), (0.1125, 7.257e-6),
                                    (0.225, 1.077e-5), (50.0, 1.25e-5)])
def test_couette_series_check_values(t, ref):
    assert V.couette_series(5e-4, t, 1e-3, 1e-6, 2.5e-5) == pytest.approx(ref, rel=3e-3)


@pytest.mark.parametrize("L, h, T1", [(1, 0.5, 1.1818), (1, 1, 1.1339), (2, 0.5, 1.9765), (1, 0.1, 2.0520)])
def test_standing_wave_period_examples(L, h, T1):
    assert 2 * math.pi / V.standing_wave_omega(L, h) == pytest.approx(T1, abs=1e-4)


def test_standing_wave_wall_damping_limits():
    """The bottom part of the Stokes-layer rate is the progressive wave's k sqrt(nu w/2)/sinh 2kh
    (long tank); the interior rate is 2 nu k^2."""
    nu = 1e-3
    gi, gw = V.standing_wave_decay(1e4, 0.5, nu, mode=10000)  # k = pi, tank 1e4 m long
    k, w = math.pi, V.standing_wave_omega(1e4, 0.5, 10000)
    assert gi == pytest.approx(2 * nu * k * k)
    assert gw == pytest.approx(k * math.sqrt(nu * w / 2) / math.sinh(2 * k * 0.5), rel=1e-3)


def test_damped_cosine_fit():
    t = np.arange(0, 6, 0.01)
    y = 0.02 * np.exp(-0.2 * t) * np.cos(5.3 * t + 0.3) + 0.001
    fit = V.damped_cosine_fit(t, y + 1e-4 * np.random.default_rng(0).normal(size=t.size))
    assert fit["omega"] == pytest.approx(5.3, rel=1e-3)
    assert fit["gamma"] == pytest.approx(0.2, rel=0.02)
    assert fit["amplitude"] == pytest.approx(0.02, rel=0.02)


def test_taylor_green_fields_and_rate():
    L = 1.0
    x, z = np.meshgrid(np.linspace(0, L, 101), np.linspace(0, L, 101))
    u, w, p = V.taylor_green_fields(x, z, L, 1.0)
    d = np.gradient(u, x[0], axis=1) + np.gradient(w, z[:, 0], axis=0)
    assert np.abs(d[2:-2, 2:-2]).max() < 1e-2
    assert V.taylor_green_ke_rate(0.01, 1.0) == pytest.approx(16 * math.pi**2 * 0.01)
    t = np.linspace(0, 1, 50)
    table = pd.DataFrame({"t_s": t, "kinetic_energy_J_per_m": 250 * np.exp(-1.5791367 * t),
                          "max_speed_m_per_s": np.exp(-0.78957 * t)})
    rows = V.taylor_green_rows(table, {"nu": 0.01, "length_m": 1.0, "fit_window_s": [0.1, 1.0],
                                       "tolerances": {"rate_rel": 0.05}})
    assert [r["pass"] for r in rows] == ["PASS", "PASS"]


def _refs():
    import yaml

    cfg = yaml.safe_load((ROOT / "config/verification.yaml").read_text())
    return cfg, {k: V.read_reference(ROOT / v) for k, v in cfg["references"].items()}


def test_reference_files_have_sources_and_columns():
    cfg, refs = _refs()
    for key, path in cfg["references"].items():
        head = (ROOT / path).read_text().splitlines()[:3]
        assert head[0].startswith("#") and any("Source paper" in h or "doi" in h for h in head), path
    assert {"T", "Z"} <= set(refs["martin_moyce"]) and {"tau", "eta"} <= set(refs["residual_height"])
    assert {"T", "p2.5", "median", "p97.5"} <= set(refs["lobovsky_sensor2"])


def test_dam_break_rows_on_a_shifted_reference():
    """An SPH front that is M&M's table led by 0.2 in T, with the M&M heights led by the same
    shift, passes the front, shift and height checks (the unshifted height, an INFO row, is off by
    the lead; heights not led read 0 there); a front 20 % too fast fails the speed."""
    cfg, refs = _refs()
    mm, hh = refs["martin_moyce"], refs["residual_height"]
    T = np.arange(0, 5.4, 0.05)  # tau up to 3.8, as the runs
    Z = np.interp(T + 0.2, np.r_[0, mm["T"]], np.r_[1, mm["Z"]])
    tau = T / math.sqrt(2)
    eta = np.interp(tau + 0.2 / math.sqrt(2), np.r_[0, hh["tau"]], np.r_[1, hh["eta"]])
    s = pd.DataFrame({"T": T, "Z": Z, "tau": tau, "eta": eta})
    rows = V.dam_break_rows(s, refs, cfg["dam_break"], "x")
    mm_rows = [r for r in rows if "K&O" not in r["quantity"] and "Koshizuka" not in r["quantity"]]
    assert [r["pass"] for r in mm_rows] == ["PASS"] * 4 + ["INFO"], mm_rows
    # unshifted, the led heights are off by the lead's drop: eta falls ~0.3 per unit tau
    assert 0.02 < mm_rows[4]["measured"] < 0.1 and "release" in mm_rows[4]["quantity"]
    same = s.assign(eta=np.interp(tau, np.r_[0, hh["tau"]], np.r_[1, hh["eta"]]))
    origin = [r for r in V.dam_break_rows(same, refs, cfg["dam_break"], "x") if "release" in r["quantity"]]
    assert origin[0]["measured"] == pytest.approx(0.0, abs=2e-3)  # the 0.05 T sampling
    lead = [r for r in rows if r["quantity"].startswith("lead")][0]
    assert lead["measured"] == pytest.approx(0.2, abs=0.03)
    fast = s.assign(Z=1 + 1.2 * (s["Z"] - 1))
    speed = V.dam_break_rows(fast, refs, cfg["dam_break"], "x")[0]
    assert speed["pass"] == "FAIL"


def test_lobovsky_rows_on_the_median():
    """The experiments' own median curve passes all three band checks."""
    cfg, refs = _refs()
    ref = refs["lobovsky_sensor2"]
    sel = ref["T"] <= 5.2
    s = pd.DataFrame({"T": ref["T"][sel], "p_star": ref["median"][sel]})
    rows = V.lobovsky_rows(s, ref, cfg["lobovsky"])
    assert [r["pass"] for r in rows] == ["PASS", "PASS", "PASS"], rows


def test_lobovsky_bulk_probe_is_an_info_row():
    """A run with the probe 3 dx inside the fluid gets its post-impact mean as a fourth, INFO row
    (the series from a run's probes, as the case file names them); a run without it has three."""
    import yaml

    from sphcore.study.verification.lobovsky import BULK_PROBE, lobovsky_series

    cfg, refs = _refs()
    t = np.arange(0.0, 0.9, 2e-4)
    T = t * math.sqrt(9.81 / 0.3)
    wall = np.where(T > 2.45, 0.6, np.nan) * 1000 * 9.81 * 0.3
    probes = {"sensor2": {"t": t, "p": np.column_stack([wall] * 3)},
              BULK_PROBE: {"t": t, "p": np.column_stack([wall * 1.5] * 3)}}
    case = yaml.safe_load((ROOT / "config/verification/lobovsky_h300.yaml").read_text())
    named = {p["name"]: p["points"] for p in case["probes"]}
    face = case["walls"][0]["tank"]["box"][1][0]
    assert [pt[0] for pt in named[BULK_PROBE]] == pytest.approx([face - 3 * case["dx"]] * 3)
    assert [pt[1] for pt in named[BULK_PROBE]] == [pt[1] for pt in named["sensor2"]]
    rows = V.lobovsky_rows(lobovsky_series({"probes": probes}), refs["lobovsky_sensor2"],
                           cfg["lobovsky"])
    assert [r["pass"] for r in rows] == ["PASS", "FAIL", "INFO", "PASS", "INFO"], rows
    assert rows[3]["measured"] == pytest.approx(0.6, rel=1e-6)
    assert rows[4]["measured"] == pytest.approx(0.9, rel=1e-6)
    del probes[BULK_PROBE]
    assert len(V.lobovsky_rows(lobovsky_series({"probes": probes}), refs["lobovsky_sensor2"],
                               cfg["lobovsky"])) == 4


def test_lobovsky_contact_spike_fails_the_1ms_peak_and_not_the_10ms_info_row():
    """The median with a contact spike p* = 8 for 0.4 ms at T = 2.45 (the weakly compressible
    impact's): the 1 ms peak rises by about 8 x 0.4 / 1 = 3.2 and fails; the 10 ms INFO row reads
    the median's 10 ms peak plus at most 8 x 0.4 / 10 = 0.32; the plain median reads its own."""
    cfg, refs = _refs()
    ref = refs["lobovsky_sensor2"]
    sel = (ref["T"] <= 5.2).to_numpy()
    T = ref["T"][sel].to_numpy()
    t = T / math.sqrt(9.81 / 0.3)
    spike = np.where(np.abs(t - 2.45 / math.sqrt(9.81 / 0.3)) < 0.2e-3, 8.0, 0.0)
    for extra, peak_pass in ((0.0, "PASS"), (spike, "FAIL")):
        p = ref["median"][sel].to_numpy() + extra
        s = pd.DataFrame({"t_s": t, "T": T, "p_star_raw": p,
                          "p_star": V.lobovsky.moving_average(t, p, 1e-3)})
        rows = {r["quantity"]: r for r in V.lobovsky_rows(s, ref, cfg["lobovsky"])}
        assert rows["peak p* at sensor 2 (1 ms average)"]["pass"] == peak_pass
        info = rows["peak p* at sensor 2 (10 ms average)"]
        assert info["pass"] == "INFO" and info["reference"] == pytest.approx(1.856, abs=0.01)
        # (the reference's samples are not evenly spaced, so the two averages span 197 and 200 samples)
        assert -0.005 <= info["measured"] - info["reference"] <= (0.33 if peak_pass == "FAIL" else 0.005)


def test_transom_verification_cases_follow_the_study_generator():
    import yaml

    from sphcore.study import transom

    cfg = yaml.safe_load((ROOT / "config/verification.yaml").read_text())
    base = yaml.safe_load((ROOT / cfg["base_study_config"]).read_text())
    cases = V.verification_transom_cases(cfg, base)
    conv = [n for n in cases if n.startswith("FrT2.00_Tdx")]
    assert conv == V.convergence_case_names(cfg, base) and len(conv) == 3
    mid = transom.plan_case(cases[conv[1]])
    assert mid.draft_over_dx == base["resolution"]["fr_t_draft_over_dx"]  # the study is the medium grid
    plans = [transom.plan_case(cases[n]) for n in conv]
    dxs = sorted(p.dx_m for p in plans)
    r = cfg["transom"]["convergence"]["ratio"]
    assert dxs[1] / dxs[0] == pytest.approx(r, rel=1e-3)   # a constant ratio (GCI), and
    assert dxs[2] / dxs[1] == pytest.approx(r, rel=1e-3)
    for p in plans:                                        # whole spacings across the draft
        assert p.draft_over_dx == round(p.draft_over_dx) and p.draft_m == pytest.approx(0.05)
    study = transom.study_cases(base)["FrT1.50"]
    assert cases["FrT1.50_full"] == study  # the full model is the study's own case
    assert cases["FrT1.50_no_sps"]["physics"]["viscosity"]["model"] == "laminar"


def test_verification_target_dry_run(tmp_path):
    """`snakemake -n verification` builds the whole DAG (no job runs)."""
    import shutil

    for name in ("Snakefile", "config", "workflow", "resources"):
        src = ROOT / name
        (shutil.copytree if src.is_dir() else shutil.copy)(src, tmp_path / name)
    exe = str(Path(sys.executable).parent / "snakemake")
    res = subprocess.run([exe, "-n", "-s", str(tmp_path / "Snakefile"), "-d", str(tmp_path),
                          "--cores", "2", "verification"], capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stderr[-3000:]
    for rule in ("verify_scheme_case", "verify_simulate", "verify_taylor_green_series",
                 "verify_floating_box", "verify_transom_gap", "verify_convergence",
                 "verify_ablation", "verification"):
        assert rule in res.stdout, rule


def test_every_compare_rule_names_a_registered_family():
    """The `family` param of each verify_compare rule is a key of the registry, and each family's
    module provides the comparison the registry calls."""
    import re

    smk = (ROOT / "workflow/rules/verification.smk").read_text()
    used = set(re.findall(r'family="(\w+)"', smk))
    assert used and used <= set(V.FAMILIES), used - set(V.FAMILIES)
    for name, fam in V.FAMILIES.items():
        assert fam.name == name and fam.compare is fam.module.compare


def test_unknown_family_is_refused(tmp_path):
    with pytest.raises(ValueError, match="unknown verification family"):
        V.run_comparison("no_such_family", {}, {"rows": str(tmp_path / "rows.csv")}, {"references": {}})


def _stream_run(level_error=0.0, leak=0.0):
    """A synthetic uniform-stream run on the verification family's spec: gauges at H plus
    level_error, a lattice stream at U, flux out = (1 - leak) flux in."""
    import yaml

    spec = yaml.safe_load((ROOT / "config/verification.yaml").read_text())["uniform_stream"]
    H, U, dx = spec["depth_m"], spec["speed_m_per_s"], spec["dx_m"]
    t = np.arange(0.0, 18.0 + 1e-9, 0.02)
    xs = np.arange(0.25, 6.0, 0.25)
    n = spec["length_m"] * H / dx ** 2
    x, z = np.meshgrid(np.arange(0.01, 6.0, dx), np.arange(0.01, H, dx))
    snap = {"x": x.ravel(), "z": z.ravel(), "u": np.full(x.size, U), "kind": np.zeros(x.size, int)}
    run = {"diag": {"t": t, "mass": np.full(t.size, n * 1000.0 * dx * dx)},
           "probes": {"level": {"t": t, "x": xs, "z_surface": np.full((t.size, xs.size), H + level_error)},
                      "inflow_flux": {"t": t, "x": np.array([0.51, 1.51]), "q": np.full((t.size, 2), U * H)},
                      "outflow_flux": {"t": t, "x": np.array([4.51, 5.51]),
                                       "q": np.full((t.size, 2), (1.0 - leak) * U * H)}},
           "snaps": [dict(snap, t=tt) for tt in np.arange(0.0, 18.01, 0.5)]}
    return run, spec


def test_uniform_stream_rows_pass_on_the_exact_stream_and_fail_on_a_leak():
    run, spec = _stream_run()
    rows = V.uniform_stream.uniform_stream_rows(run, spec)
    assert [r["pass"] for r in rows] == ["PASS"] * 4 + ["INFO"], rows
    run, spec = _stream_run(level_error=0.3 * spec["dx_m"], leak=0.02)
    verdict = {r["quantity"].split(",")[0].split(" / ")[0]: r["pass"]
               for r in V.uniform_stream.uniform_stream_rows(run, spec)}
    assert verdict["mean level - inflow depth"] == "FAIL"
    assert verdict["mean volume flux near the outflow"] == "FAIL"
