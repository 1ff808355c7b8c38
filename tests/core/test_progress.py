"""Progress lines (sphcore.progress): the rate and the ETA of a resumed run count from its resume."""

import io

from sphcore import progress


def test_rate_and_eta_count_from_where_the_run_resumed(monkeypatch):
    clock = iter([100.0, 110.0])
    monkeypatch.setattr(progress.time, "perf_counter", lambda: next(clock))
    bar = progress.Progress("c", 15.0, 10, stream=io.StringIO(), interactive=False, t0=10.0, step0=1000)
    # 200 steps and 1 s of flow in 10 s of wall time since the resume at t = 10 s: 4 s to go
    line = bar.line(11.0, 1e-4, 1200)
    assert "step 1200  20 steps/s  ETA 0:00:40" in line


def test_a_fresh_run_counts_from_zero(monkeypatch):
    clock = iter([0.0, 10.0])
    monkeypatch.setattr(progress.time, "perf_counter", lambda: next(clock))
    bar = progress.Progress("c", 15.0, 10, stream=io.StringIO(), interactive=False)
    assert "50 steps/s  ETA 0:02:20" in bar.line(1.0, 1e-4, 500)
