"""Displacement-deviation laws λ_jk of a ball inside an outer-raceway defect.

The paper's laws have the form, for a ball at angle θ_j inside the span of defect k,

    λ_jk = λ_max,k - R_λ [1 - cos(θ_sk - θ_j)],   |θ_sk - θ_j| < ΔΦ_sk / 2,

and differ only in the span radius (eqs 6/18), the curvature radius R_λ (eqs 7/19) and λ_max
(eqs 8-10). The ``geometric`` law is the exact radial drop of a rigid ball over the two notch
edges, which is zero at the edges and λ_max in the middle, as the paper's text says eq. 7 should
be. See ``lumped/NOTES.md`` for the inconsistencies of the printed equations.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

from cases.case import Case
from cases.defects import Defect, span_rad
from cases.errors import CaseError
from cases.geometry import BearingGeometry


@dataclass(frozen=True)
class DeviationShape:
    """Numbers of one defect as the integrator needs them (rad, m).

    λ = λ_max - R_λ (1 - cos(θ_s - θ_j)) on the span, or with ``geometric`` the drop of a rigid
    ball over the edges of a notch on the raceway of radius ``raceway_radius_m``, bottomed at
    ``depth_m``.
    """

    centre_rad: float
    half_span_rad: float
    max_deviation_m: float
    curvature_radius_m: float
    geometric: bool = False
    raceway_radius_m: float = 0.0
    ball_radius_m: float = 0.0
    depth_m: float = 0.0

    @property
    def edges_rad(self) -> tuple[float, float]:
        """(entry, exit) = θ_s ∓ ΔΦ_s / 2."""
        return self.centre_rad - self.half_span_rad, self.centre_rad + self.half_span_rad


def ball_chord_drop_m(ball_radius_m: float, half_width_m: float) -> float:
    """C_dr = D_b/2 - sqrt((D_b/2)² - b_c²), Li et al. eq. (9): sag of the ball over the chord 2 b_c."""
    return ball_radius_m - math.sqrt(ball_radius_m**2 - half_width_m**2)


def raceway_chord_drop_m(raceway_radius_m: float, half_width_m: float) -> float:
    """C_do = R_o - sqrt(R_o² - b_c²), Li et al. eq. (10): sag of the raceway over the chord 2 b_c."""
    return raceway_radius_m - math.sqrt(raceway_radius_m**2 - half_width_m**2)


def max_deviation_m(geometry: BearingGeometry, defect: Defect) -> float:
    """λ_max = C_dr - C_do, Li et al. eq. (8), with b_c = half the defect width and R_o.

    Capped at the defect depth: a ball cannot drop deeper than the notch bottom.
    """
    drop = ball_chord_drop_m(geometry.ball_radius_m, defect.half_width_m) - raceway_chord_drop_m(
        geometry.outer_raceway_radius_m, defect.half_width_m
    )
    return min(drop, defect.depth_m)


def asymptotic(geometry: BearingGeometry, defect: Defect) -> DeviationShape:
    """Eq. (19) made consistent with eqs (6)-(10): span and curvature on the outer raceway R_o."""
    radius = geometry.outer_raceway_radius_m
    return DeviationShape(
        defect.angle_rad, 0.5 * span_rad(defect, radius), max_deviation_m(geometry, defect), radius
    )


def literal(geometry: BearingGeometry, defect: Defect) -> DeviationShape:
    """Eqs (18)-(19) as printed: span angle and curvature term with the inner raceway radius R_i."""
    radius = geometry.inner_raceway_radius_m
    return DeviationShape(
        defect.angle_rad, 0.5 * span_rad(defect, radius), max_deviation_m(geometry, defect), radius
    )


def rectangular(geometry: BearingGeometry, defect: Defect) -> DeviationShape:
    """The transient model of Zhao et al. (2019) that the paper argues against: λ = λ_max on the span."""
    radius = geometry.outer_raceway_radius_m
    return DeviationShape(defect.angle_rad, 0.5 * span_rad(defect, radius), max_deviation_m(geometry, defect), 0.0)


def geometric(geometry: BearingGeometry, defect: Defect) -> DeviationShape:
    """Exact drop of a rigid ball of the case's diameter into the notch, limited by its bottom."""
    radius = geometry.outer_raceway_radius_m
    return DeviationShape(
        defect.angle_rad,
        0.5 * span_rad(defect, radius),
        max_deviation_m(geometry, defect),
        0.0,
        True,
        radius,
        geometry.ball_radius_m,
        defect.depth_m,
    )


DEVIATION_LAWS: dict[str, Callable[[BearingGeometry, Defect], DeviationShape]] = {
    "asymptotic": asymptotic,
    "literal": literal,
    "rectangular": rectangular,
    "geometric": geometric,
}
DEFAULT_LAW = "asymptotic"


def deviation_shapes(case: Case, law: str = DEFAULT_LAW) -> list[DeviationShape]:
    """The shape of every defect of ``case`` under the named law."""
    if law not in DEVIATION_LAWS:
        raise CaseError(f"deviation_law: unknown law {law!r}; allowed: {sorted(DEVIATION_LAWS)}")
    return [DEVIATION_LAWS[law](case.geometry, defect) for defect in case.defects]
