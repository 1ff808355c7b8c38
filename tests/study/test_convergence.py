"""Grid convergence (sphcore.study.convergence) on synthetic sequences with a known order."""
import math

import pytest

from sphcore.study.convergence import convergence_table, convergence_type, gci, observed_order


@pytest.mark.parametrize("p, r", [(1.0, 2.0), (2.0, 2.0), (2.0, math.sqrt(2.0)), (1.5, 1.5)])
def test_known_order_and_gci(p, r):
    """f(h) = f0 + C h^p: the observed order is p, Richardson gives f0, and the GCI of the fine
    grid bounds its true relative error (Fs = 1.25 > 1)."""
    f0, C, h1 = 2.0, 0.7, 0.01
    f1, f2, f3 = (f0 + C * (h1 * r**k) ** p for k in range(3))
    out = gci(f1, f2, f3, r)
    assert out["type"] == "monotone"
    assert out["p"] == pytest.approx(p, rel=1e-9), out
    assert out["f_extrapolated"] == pytest.approx(f0, rel=1e-9)
    true_fine = abs(f1 - f0) / abs(f1)
    assert out["gci_fine"] == pytest.approx(1.25 * true_fine, rel=1e-6)
    assert out["gci_medium"] == pytest.approx(1.25 * abs(f2 - f0) / abs(f1), rel=1e-6)
    assert out["asymptotic_ratio"] == pytest.approx(1.0, rel=0.05)


def test_oscillatory_divergent_and_flat_are_not_extrapolated():
    osc = gci(1.00, 1.05, 0.97, 2.0)
    assert osc["type"] == "oscillatory" and math.isnan(osc["f_extrapolated"])
    assert osc["gci_fine"] == pytest.approx(1.25 * 0.5 * 0.08 / 1.00)
    div = gci(1.0, 1.1, 1.15, 2.0)  # changes grow with refinement
    assert div["type"] == "divergent" and math.isnan(div["gci_fine"]) and math.isnan(div["p"])
    assert convergence_type(1.0, 1.0, 1.0) == "converged"
    assert gci(1.0, 1.0, 1.0, 2.0)["gci_fine"] == 0.0
    assert convergence_type(1.0, 1.0, 1.2) == "undefined"
    # the two coarse grids agree and the fine one differs (the flume's Fr_T = 2.5 wavelength on
    # T/dx = 8, 4, 2: 1.9875, 1.95, 1.95 m): R = -inf, a change that grew from zero
    flat = gci(1.9875, 1.95, 1.95, 2.0)
    assert flat["type"] == "divergent" and math.isnan(flat["gci_fine"]) and math.isnan(flat["p"])
    assert math.isnan(observed_order(1.0, float("nan"), 1.2, 2.0))


def test_table_sorts_resolutions_and_checks_the_ratio():
    f = lambda h: 1.0 + h**2  # noqa: E731
    t = convergence_table({"q": [f(0.04), f(0.01), f(0.02)]}, (0.04, 0.01, 0.02))
    assert t.loc[0, "dx_fine"] == 0.01 and t.loc[0, "p"] == pytest.approx(2.0)
    with pytest.raises(ValueError, match="grid ratios differ"):
        convergence_table({"q": [1, 2, 3]}, (0.01, 0.02, 0.03))


# Celik et al. (2008), J. Fluids Eng. 130:078001, Table 1 (the published worked example): three
# grids of N = 18000, 8000, 4500 cells (r21 = 1.5, r32 = 1.333) and their results, printed to the
# table's precision. These numbers were written down without the paper at hand (no copy was
# reachable when this test was written); the printed results follow from the printed inputs
# through the procedure, which supports them, but check them against the paper when you can.
CELIK_MONOTONE = {"f": (6.063, 5.972, 5.863), "r21": 1.5, "r32": 1.333, "p": 1.53,
                  "f_ext": 6.1685, "e_a21": 0.015, "e_ext21": 0.017, "gci_fine": 0.022}
# the same table's oscillatory column (N = 18000, 4500, 980: r21 = 2.0, r32 = 2.143)
CELIK_OSCILLATORY = {"f": (6.0042, 5.9624, 6.0909), "r21": 2.0, "r32": 2.143, "p": 1.5}


def test_celik_worked_example_monotone():
    c = CELIK_MONOTONE
    out = gci(*c["f"], c["r21"], r32=c["r32"])
    assert out["type"] == "monotone"
    assert out["p"] == pytest.approx(c["p"], abs=0.01)
    assert out["f_extrapolated"] == pytest.approx(c["f_ext"], abs=5e-4)
    assert abs(out["e21"]) == pytest.approx(c["e_a21"], abs=5e-4)
    f1, fx = c["f"][0], out["f_extrapolated"]
    assert abs((fx - f1) / fx) == pytest.approx(c["e_ext21"], abs=5e-4)
    assert out["gci_fine"] == pytest.approx(c["gci_fine"], abs=5e-4)


def test_celik_worked_example_oscillatory_order_is_reported_and_flagged():
    c = CELIK_OSCILLATORY
    out = gci(*c["f"], c["r21"], r32=c["r32"])
    assert out["type"] == "oscillatory"
    assert out["p"] == pytest.approx(c["p"], abs=0.05)
    assert math.isnan(out["f_extrapolated"])   # no Richardson extrapolation when oscillating
    # the range estimate of Stern et al. (2001), larger than Celik's 0.47 % from p
    assert out["gci_fine"] == pytest.approx(1.25 * 0.5 * (6.0909 - 5.9624) / 6.0042)


def test_constant_ratio_order_is_the_closed_form():
    f1, f2, f3 = 1.01, 1.04, 1.16
    assert observed_order(f1, f2, f3, 2.0) == pytest.approx(math.log(0.12 / 0.03) / math.log(2.0))
    assert observed_order(f1, f2, f3, 2.0, 2.0) == observed_order(f1, f2, f3, 2.0)
