"""Moving-block bootstrap (sphcore.study.uncertainty): coverage on AR(1) data, block length,
and the transom statistics on a synthetic wake."""
import math

import numpy as np
import pytest

from sphcore.study import uncertainty as U


def ar1(n, phi, rng, burn=200):
    e = rng.normal(size=n + burn)
    x = np.empty(n + burn)
    x[0] = e[0]
    for i in range(1, n + burn):
        x[i] = phi * x[i - 1] + e[i]
    return x[burn:]


def test_block_length_follows_the_correlation():
    rng = np.random.default_rng(0)
    white = U.block_length(rng.normal(size=1000))
    red = U.block_length(ar1(1000, 0.8, rng))
    # white: n^(1/3) = 10; AR(1) phi = 0.8: tau = (1 + phi)/(1 - phi) = 9, b ~ 18
    assert white == 10
    assert 12 <= red <= 30, red
    assert U.integrated_autocorrelation_time(ar1(20000, 0.5, rng)) == pytest.approx(3.0, rel=0.15)


def test_moving_block_resample_keeps_blocks():
    idx = U.moving_block_indices(10, 3, np.random.default_rng(1))
    assert idx.size == 10 and idx.min() >= 0 and idx.max() <= 9
    assert all(idx[k + 1] == idx[k] + 1 for k in (0, 1, 3, 4, 6, 7))


def test_coverage_of_the_mean_of_ar1():
    """95 % intervals of the mean of AR(1) (phi = 0.6, n = 400) cover the true mean 0 in about
    95 % of 200 series (the block bootstrap under-covers slightly: accept 85-99 %); the i.i.d.
    bootstrap (block 1) under-covers badly, which is why blocks are used."""
    rng = np.random.default_rng(2)
    series = [ar1(400, 0.6, rng) for _ in range(200)]
    hits = [U.bootstrap_ci(x, np.mean, n_boot=300, seed=k) for k, x in enumerate(series)]
    cover = np.mean([h["low"] <= 0.0 <= h["high"] for h in hits])
    iid = np.mean([(lambda r: r["low"] <= 0.0 <= r["high"])(U.bootstrap_ci(x, np.mean, block=1, n_boot=300, seed=k))
                   for k, x in enumerate(series[:100])])
    print(f"coverage: moving block {cover:.3f}, iid {iid:.3f}")
    assert 0.85 <= cover <= 0.99, cover
    assert iid < 0.80, iid


def test_transom_statistics_of_a_synthetic_wake():
    """A steady wake -T cos(k xi) plus AR(1) noise of std s: max RMS ~ s/T inside its interval,
    and the wave slope near that of the steady profile (2T / lambda)."""
    rng = np.random.default_rng(3)
    T, lam, dx, still = 0.05, 1.2, 0.02, 0.5
    xi = np.arange(dx, lam, 1.5 * dx)
    nt, s = 120, 0.005
    noise = np.stack([ar1(nt, 0.5, rng) for _ in xi], axis=1) * s / math.sqrt(1 / (1 - 0.25))
    z = still - T * np.cos(2 * np.pi * xi / lam)[None, :] + noise
    analysis = {"crossing_hysteresis_over_dx": 0.5, "smoothing_columns": 3}
    peak, slope, measured = U.transom_statistics(z, xi, still, T, dx, analysis)
    assert slope == pytest.approx(2 * T / lam, rel=0.1)
    from sphcore.study import metrics
    zeta = z.mean(axis=0) - still                      # the wavelength of the mean profile, as metrics
    assert measured == metrics.wavelength(xi, zeta, 0.5 * dx, 3)[0] and measured > 0.8 * lam
    res = U.bootstrap_ci(z, lambda a: U.transom_statistics(a, xi, still, T, dx, analysis)[0], n_boot=200)
    assert res["low"] <= peak <= res["high"] and res["std"] > 0
    assert 0.1 < peak < 0.3  # s/T = 0.1; the max over columns is above the typical column
