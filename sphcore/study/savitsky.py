"""Savitsky's empirical wake (free-surface) profiles behind a planing transom.

Status: THE WAKE FORMULAS ARE NOT IMPLEMENTED, because no citable copy of them was found.
============================================================================================

The paper reproduced here (Dashtimanesh & Ghadimi 2014, Figs. 1, 7, 9, 11) compares its SPH
profiles with "Savitsky's formulas", i.e. the empirical centreline and quarter-beam wake
profiles of

* D. Savitsky (1988), "Wake shapes behind planing hull forms", Proc. Int. High-Performance
  Vehicle Conf., Shanghai, pp. VII 1-15 (paper ref. [5]); and
* D. Savitsky & M. Morabito (2010), "Surface wave contours associated with the forebody wake
  of stepped planing hulls", Marine Technology 47(1) 1-16 (paper ref. [6], cited there as the
  2009 SNAME New York section meeting).

Those formulas give H/B (wake height over beam) as a function of X/B, the speed coefficient
C_V = U / sqrt(g B), the trim angle and the mean wetted length-beam ratio. Neither paper, nor
any published source restating their equations and coefficients (theses, conference papers,
open-source planing codes), was found in the stored material this project can read; the
searches made are listed in ``resources/savitsky/README.md``. docs/design.md section 3 forbids
writing the coefficients from memory, so:

* :func:`centerline_profile` and :func:`quarter_beam_profile` keep the intended signature but
  raise :class:`SavitskyFormulaUnavailable` (a ``NotImplementedError``);
* :data:`WAKE_FORMULAS_SOURCED` is ``False`` and :func:`wake_formulas_available` returns it, so
  the study must not draw a "Savitsky" curve (it may say in the caption that none is drawn and
  why).

To enable them later: obtain the primary paper (or a citing source that prints the equations),
implement the profiles here with the equation numbers, validity ranges (X/B, trim, C_V,
lambda) and sign convention in this docstring, add hand-worked test values, and set
:data:`WAKE_FORMULAS_SOURCED` to ``True``.

What is implemented (and where it comes from)
---------------------------------------------
:func:`speed_coefficient`: C_V = U / sqrt(g B), Savitsky's speed coefficient (beam Froude
number). The definition is the one of Savitsky (1964), "Hydrodynamic design of planing hulls",
Marine Technology 1(1) 71-95, as coded in

* knix2000/Savitsky, ``Savitsky.m`` @ cb1a6dadebfe30e3f686e2480cf773fe436daed6
  (``CV=V/sqrt(g*b)``), and
* openplaning 0.4.9 (PyPI wheel), ``openplaning/openplaning.py`` line 173
  (``'Fn (beam)', self.speed/np.sqrt(self.g*self.beam)``).

:func:`speed_coefficient_from_froude_length`: C_V = Fr_L sqrt(L / B), which follows from the
definitions Fr_L = U / sqrt(g L) and C_V = U / sqrt(g B) (algebra, no empirical content). For
the 2D study B and L are nominal config values (docs/design.md section 3) and must be stated with
every figure.
"""

from __future__ import annotations

import numpy as np

__all__ = [
    "WAKE_FORMULAS_SOURCED",
    "SavitskyFormulaUnavailable",
    "wake_formulas_available",
    "speed_coefficient",
    "speed_coefficient_from_froude_length",
    "centerline_profile",
    "quarter_beam_profile",
]

#: False: no citable source for the Savitsky (1988) / Savitsky & Morabito (2010) wake
#: equations was found (see resources/savitsky/README.md). The study must not draw them.
WAKE_FORMULAS_SOURCED: bool = False

_README = "resources/savitsky/README.md"


class SavitskyFormulaUnavailable(NotImplementedError):
    """Raised when a wake formula is requested whose coefficients have no citable source."""


def wake_formulas_available() -> bool:
    """Return whether the centreline / quarter-beam wake formulas are implemented (False)."""
    return WAKE_FORMULAS_SOURCED


def speed_coefficient(speed, beam, g: float = 9.81):
    """Savitsky's speed coefficient C_V = U / sqrt(g B) (dimensionless), vectorised.

    Parameters
    ----------
    speed : float or array_like
        Forward speed U [m/s] (its sign is ignored: C_V uses the magnitude).
    beam : float or array_like
        Beam B [m], > 0. For the 2D study this is a nominal config value.
    g : float
        Gravity [m/s^2], > 0.
    """
    u = np.abs(np.asarray(speed, dtype=float))
    b = np.asarray(beam, dtype=float)
    if np.any(b <= 0.0) or g <= 0.0:
        raise ValueError("beam and g must be positive")
    cv = u / np.sqrt(g * b)
    return float(cv) if np.ndim(cv) == 0 else cv


def speed_coefficient_from_froude_length(froude_length, length, beam):
    """C_V = Fr_L * sqrt(L / B), from Fr_L = U/sqrt(g L) and C_V = U/sqrt(g B). Vectorised."""
    fr = np.asarray(froude_length, dtype=float)
    ell = np.asarray(length, dtype=float)
    b = np.asarray(beam, dtype=float)
    if np.any(ell <= 0.0) or np.any(b <= 0.0):
        raise ValueError("length and beam must be positive")
    cv = np.abs(fr) * np.sqrt(ell / b)
    return float(cv) if np.ndim(cv) == 0 else cv


def _unavailable(name: str):
    raise SavitskyFormulaUnavailable(
        f"{name}: the Savitsky (1988) / Savitsky & Morabito (2010) wake equations are not "
        f"implemented because no citable source of their coefficients was found; see {_README}. "
        "Do not substitute coefficients from memory (docs/design.md section 3)."
    )


def centerline_profile(x_over_b, cv, trim_deg, lambda_w, *, extrapolate: bool = False):
    """Centreline wake height H/B behind the transom (NOT AVAILABLE).

    Intended signature: ``x_over_b`` distance behind the transom over beam (array), ``cv`` =
    U/sqrt(gB), ``trim_deg`` trim angle [deg], ``lambda_w`` mean wetted length-beam ratio;
    ``extrapolate`` would allow values outside the source's validity ranges.

    Raises
    ------
    SavitskyFormulaUnavailable
        Always, until a citable source is transcribed (see module docstring).
    """
    _unavailable("centerline_profile")


def quarter_beam_profile(x_over_b, cv, trim_deg, lambda_w, *, extrapolate: bool = False):
    """Quarter-beam wake height H/B behind the transom (NOT AVAILABLE).

    Same intended signature as :func:`centerline_profile`.

    Raises
    ------
    SavitskyFormulaUnavailable
        Always, until a citable source is transcribed (see module docstring).
    """
    _unavailable("quarter_beam_profile")
