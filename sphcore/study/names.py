"""Names of the transom study's cases: FrT1.50 (draft Froude number), FrL2.85_trim4.0 (length
Froude number and trim), Still_dx25.000mm (the still-water run of a resolution), FrT2.00_Tdx4.000
(a Fr_T case at another T/dx: the grids of a convergence ladder)."""

from __future__ import annotations

import re

_NAME_RE = re.compile(r"^(FrT(?P<frt>\d+\.\d{2})|FrL(?P<frl>\d+\.\d{2})_trim(?P<trim>-?\d+\.\d{1,2})"
                      r"|Still_dx(?P<dxmm>\d+\.\d{3})mm)$")


def fr_t_name(froude_t: float) -> str:
    return f"FrT{float(froude_t):.2f}"


def fr_l_name(froude_l: float, trim_deg: float) -> str:
    return f"FrL{float(froude_l):.2f}_trim{float(trim_deg):.1f}"


def ladder_name(froude_t: float, draft_over_dx: float) -> str:
    return f"{fr_t_name(froude_t)}_Tdx{float(draft_over_dx):.3f}"


def still_name(dx_m: float) -> str:
    return f"Still_dx{1e3 * float(dx_m):.3f}mm"


def case_name(family: str, froude: float, trim_deg: float, dx_m: float) -> str:
    """The name of a case of ``family`` ("fr_t", "fr_l" or "still")."""
    if family == "fr_t":
        return fr_t_name(froude)
    return fr_l_name(froude, trim_deg) if family == "fr_l" else still_name(dx_m)


def parse_name(name: str) -> dict:
    """'FrT1.50' -> {family: fr_t, froude: 1.5}; 'FrL2.85_trim4.0' -> {..., trim_deg: 4.0};
    'Still_dx25.000mm' -> {family: still, dx_m: 0.025}."""
    m = _NAME_RE.match(name)
    if not m:
        raise ValueError(f"not a transom case name: {name!r}")
    if m["frt"]:
        return {"family": "fr_t", "froude": float(m["frt"])}
    if m["dxmm"]:
        return {"family": "still", "dx_m": float(m["dxmm"]) / 1e3}
    return {"family": "fr_l", "froude": float(m["frl"]), "trim_deg": float(m["trim"])}
