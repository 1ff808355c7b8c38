"""The study tiers (README, "Tiers"): separate folders, and the standard tier sized to an
overnight run on 2 cores by the plan's own cost estimate."""
from pathlib import Path

import pytest
import yaml

from sphcore.study.config import check_config, results_dir
from sphcore.study.cost import plan_table

ROOT = Path(__file__).resolve().parents[2]
TIERS = ["config/smoke.yaml", "config/config.yaml", "config/flume.yaml", "config/standard.yaml",
         "config/paper.yaml"]
BUDGET_S = 10 * 3600   # an overnight run: 10 h on 2 cores


def load(name):
    return check_config(yaml.safe_load((ROOT / name).read_text()))


def cost_s(cfg):
    """The plan's total at the config's planning rate on 2 threads (what the plan prints)."""
    return plan_table(cfg, 2 * cfg["simulate"]["planning_rate"]).cost_s.sum()


def test_each_tier_has_its_own_folder():
    dirs = [results_dir(load(name)) for name in TIERS]
    assert dirs == ["results/smoke", "results/quick", "results/flume", "results/standard",
                    "results/paper"]


def test_standard_tier_fits_the_night_at_the_finest_fr_l_resolution():
    cfg = load("config/standard.yaml")
    assert cfg["resolution"]["fr_t_draft_over_dx"] >= 8
    assert cost_s(cfg) <= BUDGET_S
    finer = {**cfg, "resolution": {**cfg["resolution"],
                                   "fr_l_draft_over_dx": cfg["resolution"]["fr_l_draft_over_dx"] + 1}}
    assert cost_s(finer) > BUDGET_S   # one more particle across the Fr_L draft does not fit
    assert cost_s(cfg) == pytest.approx(35155, abs=1)   # the figure in the config and README
