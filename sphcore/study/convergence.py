"""Grid convergence of a scalar from three resolutions: observed order and Roache's GCI.

Notation (Roache 1994, J. Fluids Eng. 116:405-413; Roache 1998, "Verification and Validation in
Computational Science and Engineering", ch. 5; the ASME procedure of Celik et al. 2008, J. Fluids
Eng. 130:078001): f1 on the finest grid (spacing dx1), f2 medium, f3 coarsest, ratios
r21 = dx2/dx1 > 1 and r32 = dx3/dx2 > 1 (equal unless given).

* convergence ratio R = (f2 - f1) / (f3 - f2): monotone convergence for 0 < R < 1, oscillatory
  for R < 0, divergence for R >= 1 (Stern et al. 2001, J. Fluids Eng. 123:793-802);
* observed order (Celik et al. 2008, Eq. 3): p = |ln|e32/e21| + q(p)| / ln r21 with
  q(p) = ln((r21^p - s)/(r32^p - s)), s = sign(e32/e21), e21 = f2 - f1, e32 = f3 - f2, solved by
  fixed-point iteration (q = 0 for a constant ratio: p = ln((f3 - f2)/(f2 - f1)) / ln r);
* relative change e21 = (f2 - f1) / f1; GCI_fine = Fs |e21| / (r21^p - 1), Fs = 1.25 (three
  grids); the medium grid's value carries GCI_medium = Fs |e21| r21^p / (r21^p - 1) (Roache's
  "coarse-grid" GCI of the pair 1-2); Richardson extrapolation f_ext = f1 + (f1 - f2)/(r21^p - 1);
  asymptotic-range check GCI_32 / (r21^p GCI_21), about 1 in the asymptotic range.

Honest handling of the other cases: with oscillatory convergence Richardson extrapolation does not
apply; the uncertainty is then estimated from the oscillation's range, U = Fs (max - min) / 2 of the
three values (Stern et al. 2001, Eq. 24 with their factor), stated relative to |f1|, for both the
fine and the medium grid; p is Celik's apparent order (s = -1), reported beside the flag, and no
extrapolated value is given. With divergence (or a zero change between two grids, where p is
undefined) no GCI is given (NaN) and the status says why.
"""

from __future__ import annotations

import math

FS_THREE_GRIDS = 1.25


def convergence_ratio(f1: float, f2: float, f3: float) -> float:
    """R = (f2 - f1) / (f3 - f2); +-inf when f3 == f2 and f2 != f1; NaN when all three agree."""
    num, den = f2 - f1, f3 - f2
    if den == 0.0:
        return math.nan if num == 0.0 else math.copysign(math.inf, num)
    return num / den


def convergence_type(f1: float, f2: float, f3: float) -> str:
    """'monotone' (0 < R < 1), 'oscillatory' (R < 0), 'divergent' (R >= 1, or f3 == f2 != f1),
    'converged' (f1 = f2 = f3), 'undefined' (a NaN value or f2 == f1 alone)."""
    if not all(math.isfinite(v) for v in (f1, f2, f3)):
        return "undefined"
    if f1 == f2 == f3:
        return "converged"
    R = convergence_ratio(f1, f2, f3)
    if R == 0.0:
        return "undefined"
    if math.isnan(R):
        return "undefined"
    if math.isinf(R):
        return "divergent"        # the two coarse grids agree and the fine one moves away
    if R < 0.0:
        return "oscillatory"
    if R < 1.0:
        return "monotone"
    return "divergent"


def observed_order(f1: float, f2: float, f3: float, r21: float, r32: float | None = None) -> float:
    """Celik et al.'s (2008) apparent order p (module docstring) for monotone or oscillatory
    convergence; NaN otherwise, or where the iteration does not settle."""
    if convergence_type(f1, f2, f3) not in ("monotone", "oscillatory"):
        return math.nan
    r32 = r21 if r32 is None else r32
    ratio = (f3 - f2) / (f2 - f1)
    s = math.copysign(1.0, ratio)
    p = abs(math.log(abs(ratio))) / math.log(r21)
    for _ in range(200):
        try:
            q = math.log((r21**p - s) / (r32**p - s))
        except (ValueError, ZeroDivisionError, OverflowError):
            return math.nan
        new = abs(math.log(abs(ratio)) + q) / math.log(r21)
        if abs(new - p) <= 1e-12 * max(1.0, abs(p)):
            return new
        p = new
    return math.nan


def gci(f1: float, f2: float, f3: float, r: float, fs: float = FS_THREE_GRIDS,
        r32: float | None = None) -> dict:
    """Observed order, GCI of the fine and medium grids (fractions of |f1|), extrapolated value;
    ``r`` is r21, ``r32`` defaults to it.

    Returns {f1, f2, f3, r21, r32, R, type, p, e21, gci_fine, gci_medium, f_extrapolated,
    asymptotic_ratio, note}. See the module docstring for the oscillatory and divergent cases.
    """
    r21, r32 = float(r), float(r if r32 is None else r32)
    kind = convergence_type(f1, f2, f3)
    finite = all(math.isfinite(v) for v in (f1, f2, f3))
    out = {"f1": f1, "f2": f2, "f3": f3, "r21": r21, "r32": r32,
           "R": convergence_ratio(f1, f2, f3) if finite else math.nan, "type": kind, "p": math.nan,
           "e21": math.nan, "gci_fine": math.nan, "gci_medium": math.nan,
           "f_extrapolated": math.nan, "asymptotic_ratio": math.nan, "note": ""}
    if kind == "undefined":
        out["note"] = "a value is missing, or only the two finest grids agree: no order"
        return out
    scale = abs(f1) if f1 != 0.0 else max(abs(f2), abs(f3), 1e-300)
    out["e21"] = (f2 - f1) / scale
    if kind == "converged":
        out.update(gci_fine=0.0, gci_medium=0.0, f_extrapolated=f1, note="identical on all grids")
        return out
    if kind == "oscillatory":
        u = fs * 0.5 * (max(f1, f2, f3) - min(f1, f2, f3)) / scale
        out.update(p=observed_order(f1, f2, f3, r21, r32), gci_fine=u, gci_medium=u,
                   note="oscillatory convergence: U = Fs (max - min)/2 of the three values "
                        "(Stern et al. 2001); no extrapolation")
        return out
    if kind == "divergent":
        out["note"] = "divergent (|f3 - f2| <= |f2 - f1|): no grid-convergence estimate"
        return out
    p = observed_order(f1, f2, f3, r21, r32)
    if not math.isfinite(p):
        out["note"] = "the order equation did not settle: no grid-convergence estimate"
        return out
    rp = r21 ** p
    e32 = (f3 - f2) / (abs(f2) if f2 != 0.0 else scale)
    g21 = fs * abs(out["e21"]) / (rp - 1.0)
    g32 = fs * abs(e32) / (r32 ** p - 1.0)
    out.update(p=p, gci_fine=g21, gci_medium=fs * abs(out["e21"]) * rp / (rp - 1.0),
               f_extrapolated=f1 + (f1 - f2) / (rp - 1.0),
               asymptotic_ratio=g32 / (rp * g21) if g21 > 0 else math.nan,
               note="monotone convergence")
    return out


def convergence_table(quantities: dict, dx: tuple, fs: float = FS_THREE_GRIDS):
    """A pandas table, one row per quantity: ``quantities`` maps a name to its three values in the
    order of ``dx`` (any order of resolutions; they are sorted fine to coarse here). The grid
    ratio must be constant (within 1 %)."""
    import pandas as pd

    order = sorted(range(3), key=lambda k: dx[k])
    d = [dx[k] for k in order]
    r21, r32 = d[1] / d[0], d[2] / d[1]
    if abs(r21 / r32 - 1.0) > 0.01:
        raise ValueError(f"grid ratios differ: {r21:.4f} and {r32:.4f} (use a constant ratio)")
    rows = []
    for name, values in quantities.items():
        v = [float(values[k]) for k in order]
        row = gci(v[0], v[1], v[2], r21, fs)
        rows.append({"quantity": name, "dx_fine": d[0], "dx_medium": d[1], "dx_coarse": d[2],
                     **row})
    return pd.DataFrame(rows)


def convergence_figure(table, series: dict, out_png, out_pdf=None, title: str = ""):
    """One panel per quantity: value against dx (log x), with the Richardson extrapolation and
    the GCI band of the fine grid where the convergence is monotone. ``series`` maps each
    quantity to (dx list, value list, unit label)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    n = len(series)
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 3.4), squeeze=False)
    rows = table.set_index("quantity")
    for ax, (name, (dxs, vals, label)) in zip(axes[0], series.items()):
        ax.plot(dxs, vals, "o-", color="C0", label="SPH")
        row = rows.loc[name]
        if math.isfinite(row["f_extrapolated"]):
            ax.axhline(row["f_extrapolated"], color="C1", ls="--",
                       label=f"Richardson, p = {row['p']:.2f}")
        if math.isfinite(row["gci_fine"]):
            f1 = row["f1"]
            ax.errorbar([row["dx_fine"]], [f1], yerr=[abs(f1) * row["gci_fine"]], color="C3",
                        capsize=4, label=f"GCI fine {100 * row['gci_fine']:.1f} % ({row['type']})")
        else:
            ax.plot([], [], " ", label=f"{row['type']}: no GCI")
        ax.set_xscale("log")
        ax.set_xlabel("dx [m]")
        ax.set_ylabel(label)
        ax.set_title(name, fontsize=9)
        ax.legend(fontsize=7)
    if title:
        fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    fig.savefig(out_png, dpi=130)
    if out_pdf:
        fig.savefig(out_pdf)
    plt.close(fig)
