"""Smoothing kernels (docs/design.md section 2): normalisation, support, gradient, lattice sums.

Every check is against an exact value: the plane integral of W is 1 (Gauss-Legendre on the
polynomial pieces of W(r) r, exact to round-off), W and F vanish for q >= 2, F r is dW/dr (central
difference), and on the dx lattice with h = 1.3 dx the Shepard sum sum_j V_j W_ij and the
gradient consistency -sum_j V_j x_ij^2 F_ij are 1 up to the lattice's discretisation error.
"""

import math

import numpy as np
import pytest

from sphcore.kernels import (CUBIC_SPLINE, WENDLAND_C2, kernel_alpha, kernel_f, kernel_f_reciprocal,
                             kernel_w)
from sphcore.registry import KERNEL

H = 0.026  # any h: the checks are scale free


def w_of(kernel, r, h=H):
    return np.array([kernel_w(kernel, float(x), h, kernel_alpha(kernel, h)) for x in np.atleast_1d(r)])


def f_of(kernel, r, h=H):
    return np.array([kernel_f(kernel, float(x), h, kernel_alpha(kernel, h)) for x in np.atleast_1d(r)])


def reference_w(name, q, h=H):
    """The formulas of docs/design.md section 2, written out independently."""
    q = np.asarray(q, dtype=float)
    if name == "cubic_spline":
        a = 10.0 / (7.0 * math.pi * h * h)
        return np.where(q <= 1, a * (1 - 1.5 * q ** 2 + 0.75 * q ** 3),
                        np.where(q <= 2, a * 0.25 * (2 - q) ** 3, 0.0))
    a = 7.0 / (4.0 * math.pi * h * h)
    return np.where(q <= 2, a * (1 - q / 2) ** 4 * (2 * q + 1), 0.0)


@pytest.mark.parametrize("name", ["cubic_spline", "wendland_c2"])
def test_kernel_matches_design_formula(name):
    q = np.linspace(0.0, 2.5, 251)
    got, ref = w_of(KERNEL.code(name), q * H), reference_w(name, q)
    err = np.max(np.abs(got - ref)) / ref.max()
    assert err < 1e-14, f"{name}: max |W - W_design| / W(0) = {err:.2e} (tolerance 1e-14)"


@pytest.mark.parametrize("name", ["cubic_spline", "wendland_c2"])
def test_normalisation(name):
    """2 pi int_0^2h W(r) r dr = 1; W r is a polynomial of degree <= 6 on [0, h] and [h, 2h],
    so 12-point Gauss-Legendre on each piece is exact."""
    kernel = KERNEL.code(name)
    x, wts = np.polynomial.legendre.leggauss(12)
    total = 0.0
    for a, b in ((0.0, H), (H, 2.0 * H)):
        r = 0.5 * (b - a) * x + 0.5 * (a + b)
        total += 0.5 * (b - a) * np.sum(wts * 2.0 * math.pi * r * w_of(kernel, r))
    assert abs(total - 1.0) < 1e-6, f"{name}: integral of W over the plane = {total:.12f} (tolerance 1e-6)"
    # and a Cartesian quadrature over the plane (midpoint rule, 800^2 cells over [-2h, 2h]^2)
    n = 800
    c = (np.arange(n) + 0.5) / n * 4.0 * H - 2.0 * H
    r = np.hypot(*np.meshgrid(c, c)).ravel()
    q = r / H
    plane = reference_w(name, q).sum() * (4.0 * H / n) ** 2  # design W (= solver W, test above)
    assert abs(plane - 1.0) < 1e-5, f"{name}: midpoint plane integral {plane:.8f} (tolerance 1e-5)"


@pytest.mark.parametrize("name", ["cubic_spline", "wendland_c2"])
def test_compact_support(name):
    kernel = KERNEL.code(name)
    q = np.array([2.0, 2.0 + 1e-12, 2.1, 3.0, 10.0])
    w, f = w_of(kernel, q * H), f_of(kernel, q * H)
    assert np.all(w == 0.0), f"{name}: W at q = {q} is {w} (must be exactly 0)"
    assert np.all(f == 0.0), f"{name}: F at q = {q} is {f} (must be exactly 0)"
    edge = w_of(kernel, (2.0 - 1e-6) * H)[0] / w_of(kernel, 0.0)[0]
    assert edge < 1e-15, f"{name}: W(2h - 1e-6 h) / W(0) = {edge:.2e}: W must go to 0 continuously"


@pytest.mark.parametrize("name", ["cubic_spline", "wendland_c2"])
def test_reciprocal_form_matches_f(name):
    """kernel_f_reciprocal (the pair loop's one division) returns F and 1/d for 0 <= r < 2h."""
    kernel = KERNEL.code(name)
    alpha = kernel_alpha(kernel, H)
    for r in np.linspace(0.0, 2.0 * H, 201)[:-1]:
        d = 3.7e-3 * (1.0 + r / H)
        fac, inv = kernel_f_reciprocal(kernel, float(r), H, alpha, d)
        ref = kernel_f(kernel, float(r), H, alpha)
        assert fac == pytest.approx(ref, rel=1e-13), f"{name}: F({r / H:.3f} h) = {fac}, kernel_f {ref}"
        assert inv == pytest.approx(1.0 / d, rel=1e-14), f"{name}: 1/d = {inv} at q = {r / H:.3f}"


@pytest.mark.parametrize("name", ["cubic_spline", "wendland_c2"])
def test_gradient_is_dw_dr(name):
    """F r = dW/dr (central difference, step 1e-6 h) for 0 < q < 2, and F(0) is finite."""
    kernel = KERNEL.code(name)
    r = np.linspace(0.005, 1.995, 400) * H
    d = 1e-6 * H
    fd = (w_of(kernel, r + d) - w_of(kernel, r - d)) / (2.0 * d)
    fr = f_of(kernel, r) * r
    err = np.max(np.abs(fr - fd)) / np.max(np.abs(fd))
    assert err < 1e-6, f"{name}: max |F r - dW/dr| / max |dW/dr| = {err:.2e} (tolerance 1e-6)"
    assert np.all(fr <= 0.0), f"{name}: dW/dr must be <= 0 (a positive value pulls particles together)"
    alpha = kernel_alpha(kernel, H)
    f0 = f_of(kernel, 0.0)[0]
    expected = (-3.0 if kernel == CUBIC_SPLINE else -5.0) * alpha / H ** 2
    assert f0 == pytest.approx(expected, rel=1e-14), f"{name}: F(0) = {f0}, expected {expected}"


def lattice(n=6):
    i = np.arange(-n, n + 1, dtype=float)
    x, z = np.meshgrid(i, i)
    return x.ravel(), z.ravel()


@pytest.mark.parametrize("name,tol", [("cubic_spline", 1e-3), ("wendland_c2", 2e-2)])
def test_lattice_sums(name, tol):
    """On the unit (dx) lattice with h = 1.3 dx: sum_j V_j W_ij and -sum_j V_j x_ij^2 F_ij are 1
    up to the lattice error (cubic spline 0.99995 and 1.0105; Wendland, wider and flatter at this
    h, 1.0105 and 0.974). A wrong alpha or a wrong factor in F is off by tens of %."""
    kernel = KERNEL.code(name)
    x, z = lattice()
    r = np.hypot(x, z)
    h = 1.3
    shepard = w_of(kernel, r, h).sum()
    grad = -(x * x * f_of(kernel, r, h)).sum()
    print(f"{name}: lattice sum {shepard:.6f}, gradient consistency {grad:.6f}")
    assert abs(shepard - 1.0) < tol, f"{name}: sum_j V_j W_ij = {shepard:.6f} (tolerance {tol})"
    assert abs(grad - 1.0) < 0.03, f"{name}: -sum_j V_j x_ij^2 F_ij = {grad:.6f} (tolerance 0.03)"
    # the first moment vanishes by symmetry
    first = np.abs((x * f_of(kernel, r, h)).sum())
    assert first < 1e-12, f"{name}: sum_j V_j x_ij F_ij = {first:.2e} (must be 0 by symmetry)"
