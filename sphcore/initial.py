"""Named analytic initial fields: `initial: {field: NAME, <params>}` in a case file.

A field gives every fluid particle its velocity and density at t = 0 from its position. Each entry
of FIELDS names its parameters (all numbers, SI units); the case schema's enum and parameter list
read FIELDS, so adding a field means adding one `Field` here.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Param:
    """A parameter of a field: name, unit, one-line account; positive says it must be > 0."""

    name: str
    unit: str
    summary: str
    positive: bool = True


@dataclass(frozen=True)
class Field:
    """function(x, z, rho0, b, gamma, **params) -> (u, w, rho) for the fluid particles."""

    name: str
    summary: str
    params: tuple[Param, ...]
    function: Callable


def tait_density(p, rho0, b, gamma):
    """The Tait EOS inverted without the background pressure: rho = rho0 (1 + p / B)^(1/gamma)."""
    return rho0 * (1.0 + p / b) ** (1.0 / gamma)


def taylor_green(x, z, rho0, b, gamma, *, speed, length):
    """u = -U cos(kx) sin(kz), w = U sin(kx) cos(kz), p = -(rho0 U^2/4)(cos 2kx + cos 2kz),
    k = 2 pi / L; rho from p by the inverted Tait EOS (p excludes the background pressure)."""
    k = 2.0 * math.pi / length
    u = -speed * np.cos(k * x) * np.sin(k * z)
    w = speed * np.sin(k * x) * np.cos(k * z)
    p = -0.25 * rho0 * speed * speed * (np.cos(2 * k * x) + np.cos(2 * k * z))
    return u, w, tait_density(p, rho0, b, gamma)


FIELDS = {f.name: f for f in (
    Field("taylor_green", "2D Taylor-Green vortex (Taylor & Green 1937); docs/verification.md, "
          "\"Taylor-Green\"",
          (Param("speed", "m/s", "velocity amplitude U", positive=False),
           Param("length", "m", "period L of the vortex array (k = 2 pi / L)")),
          taylor_green),
)}


def evaluate(field, x, z, rho0: float, b: float, gamma: float):
    """(u, w, rho) at the points (x, z) of a case's initial field (sphcore.case.InitialField)."""
    return FIELDS[field.field].function(np.asarray(x, dtype=float), np.asarray(z, dtype=float),
                                        rho0, b, gamma, **dict(field.params))


def markdown_table() -> str:
    """The fields as a Markdown table (for docs/interfaces.md)."""
    rows = [f"| `{f.name}` | " + ", ".join(f"`{p.name}` [{p.unit}]" for p in f.params) + f" | {f.summary} |"
            for f in FIELDS.values()]
    return "\n".join(["`initial.field` (sphcore/initial.py)", "", "| field | parameters | what |",
                      "|---|---|---|", *rows])
