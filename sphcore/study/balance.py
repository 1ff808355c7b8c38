"""Mass balance of a transom run: how much fluid its open boundaries let in or out.

A towed tank holds its water, so its fluid mass is constant to round-off. A flume's inflow adds
fluid at a fixed rate and its outflow removes what reaches it; a radiating outflow (sphcore.openbc)
passes q = U H + (sqrt(g H) + U) eta_b for a buffer level eta_b above still water, so a level a
fraction of dx off still water for seconds drains or fills the whole flume. The change of the mean
level that a mass change dm means is dm / (rho0 L_s), L_s the free surface's length at t = 0:
from the transom to the outflow in a flume, the tank's length less the body's when towed.
"""

from __future__ import annotations

import math


def free_surface_length(plan) -> float:
    """L_s [m]: the free surface's length at t = 0 (module docstring)."""
    if plan.setup == "flume":
        return plan.outflow_x_m - plan.x_transom0_m
    return plan.tank_length_m - plan.body_length_m * math.cos(math.radians(plan.trim_deg))


def fluid_balance(plan, run: dict) -> dict:
    """The fluid's mass change from t = 0 to the window's end and over the window (fractions of
    its mass at t = 0), and the mean level change dm / (rho0 L_s) from t = 0 to the window's end
    in units of T; ``run`` a run.json (sphcore.study.surface: rho0, fluid_mass_kg_per_m).

    The Fr_L flume's stream has no still level to keep: it starts at the transom's edge, a guess
    that the settling corrects (its supercritical stream leaves the edge thinner), so its level
    change counts over the window only."""
    m = run["fluid_mass_kg_per_m"]
    m0, start, end = m["start"], m["window_start"], m["window_end"]
    ref = start if plan.setup == "flume" and plan.family == "fr_l" else m0
    level = (end - ref) / (run["rho0"] * free_surface_length(plan))
    return {"fluid_mass_change_run": end / m0 - 1.0,
            "fluid_mass_change_window": (end - start) / m0,
            "mean_level_change_over_T": level / plan.draft_m}
