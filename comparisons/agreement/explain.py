"""Physical reasons a model can disagree with a stated result, computed from the case itself."""

from __future__ import annotations

import math

import numpy as np

from cases.case import Case
from cases.defects import Defect, wrap_angle_rad
from cases.static import static_equilibrium


def unloaded_defects(case: Case) -> list[Defect]:
    """Defects where a ball carries no load at rest (δ = x cos θ + y sin θ - c <= 0, c = P_d / 2 + e): outside the load zone."""
    static = static_equilibrium(case.with_defects(()))
    return [
        d
        for d in case.defects
        if static.x_m * math.cos(d.angle_rad) + static.y_m * math.sin(d.angle_rad) - case.radial_clearance_m <= 0.0
    ]


def contact_resonance_hz(case: Case) -> float:
    """Natural frequency along x of the shaft on its linearised Hertz contacts at rest (Hz).

    k_xx = Σ_j 1.5 K δ_j^{1/2} cos² θ_j over the loaded balls, f = sqrt(k_xx / m) / 2π.
    """
    static = static_equilibrium(case.with_defects(()))
    deflection = np.clip(
        static.x_m * np.cos(static.ball_angle_rad) + static.y_m * np.sin(static.ball_angle_rad) - case.radial_clearance_m,
        0.0,
        None,
    )
    stiffness = np.sum(1.5 * case.combined_constant_n_m15 * np.sqrt(deflection) * np.cos(static.ball_angle_rad) ** 2)
    return math.sqrt(stiffness / case.operating.mass_kg) / (2.0 * math.pi)


def simultaneous_defect_pairs(case: Case) -> list[tuple[Defect, Defect]]:
    """Pairs of defects struck at the same instant: their interval is a multiple of the ball spacing."""
    spacing = case.geometry.ball_spacing_rad
    radius_m = case.geometry.outer_raceway_radius_m
    tolerance = 2.0 * max((d.half_span_rad(radius_m) for d in case.defects), default=0.0)
    pairs = []
    for i, first in enumerate(case.defects):
        for second in case.defects[i + 1 :]:
            interval = abs(wrap_angle_rad(second.angle_rad - first.angle_rad))
            remainder = abs(interval - spacing * round(interval / spacing))
            if remainder < tolerance:
                pairs.append((first, second))
    return pairs


def explain(case: Case, model_order: int, stated_order: int) -> str:
    """Why the model's dominant order may differ from the stated one, where the physics tells."""
    reasons = []
    unloaded = unloaded_defects(case)
    if unloaded:
        angles = ", ".join(f"{d.angle_deg:.4g} deg" for d in unloaded)
        reasons.append(f"defect at {angles} lies outside the load zone and carries no load, so it adds no impact")
    for first, second in simultaneous_defect_pairs(case):
        reasons.append(
            f"defects at {first.angle_deg:.4g} and {second.angle_deg:.4g} deg are a whole number of ball spacings "
            "apart, so both are struck at once and act as one"
        )
    if model_order > stated_order:
        reasons.append(
            f"one impact per ball pass excites the contact resonance near {contact_resonance_hz(case):.0f} Hz, so the "
            "lines rise with n towards it and the highest compared order wins unless the defect spacing cancels it"
        )
    return "; ".join(reasons) if reasons else "no physical reason found in the case; a finding"
