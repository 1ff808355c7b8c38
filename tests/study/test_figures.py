"""Figures mark what limits a case: the flags of the metrics table."""
import matplotlib

matplotlib.use("Agg")
import pandas as pd  # noqa: E402

from sphcore.study import figures  # noqa: E402


def test_fig3_and_fig5_mark_a_hull_bottom_cavity(tmp_path):
    rows = [{"case": f"FrT{f:.2f}", "Fr_T": f, "T_m": 0.05, "T_over_dx": 2.0, "dx_m": 0.025,
             "max_rms_cm": 1.0 + f, "max_rms_detrended_cm": 0.5 + f, "noise_floor_cm": 0.03,
             "below_noise_floor": "no", "stationary": "yes", "wave_slope": 0.05,
             "flags": flags} for f, flags in ((1.5, ""), (2.5, "non-stationary; hull-bottom cavity"))]
    path = tmp_path / "m.csv"
    pd.DataFrame(rows).to_csv(path, index=False)
    for draw, y in ((figures.max_rms, "max_rms_cm"), (figures.wave_slope, "wave_slope")):
        ax = draw({"metrics": [path]}, {}).axes[0]
        marked = [line for line in ax.lines if line.get_label().startswith("hull-bottom cavity")]
        assert len(marked) == 1 and list(marked[0].get_xdata()) == [2.5], draw.__name__


def test_fig3_and_fig5_mark_a_flume_that_lost_or_gained_fluid(tmp_path):
    flagged = {1.5: "", 2.0: "fluid lost", 2.5: "non-stationary; fluid gained", 3.0: "hull-bottom cavity"}
    rows = [{"case": f"FrT{f:.2f}", "Fr_T": f, "T_m": 0.05, "T_over_dx": 2.0, "dx_m": 0.025,
             "max_rms_cm": 1.0 + f, "max_rms_detrended_cm": 0.5 + f, "noise_floor_cm": 0.03,
             "below_noise_floor": "no", "stationary": "yes", "wave_slope": 0.05,
             "flags": flags} for f, flags in flagged.items()]
    path = tmp_path / "m.csv"
    pd.DataFrame(rows).to_csv(path, index=False)
    for draw in (figures.max_rms, figures.wave_slope):
        ax = draw({"metrics": [path]}, {}).axes[0]
        marked = [line for line in ax.lines if line.get_label().startswith("fluid lost or gained")]
        assert len(marked) == 1 and list(marked[0].get_xdata()) == [2.0, 2.5], draw.__name__
