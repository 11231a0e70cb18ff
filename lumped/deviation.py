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
from cases.defects import DefectShape
from cases.errors import CaseError
from cases.geometry import BearingGeometry

BALL_PATH_Z_M = 0.0
"""The lumped model is planar: its balls roll in the groove's centre plane, z = 0, and see each
defect as ``cases.defects`` describes it there (``path_half_width_m``, ``edges_rad`` at z = 0;
the whole width for the paper's through notch)."""


@dataclass(frozen=True)
class DeviationShape:
    """Numbers of one defect as the integrator needs them (rad, m).

    λ = λ_max - R_λ (1 - cos(θ_s - θ_j)) between the edges ``edges_rad`` = θ_s ∓ ΔΦ_s/2, or with
    ``geometric`` the drop of a rigid ball of radius ``ball_radius_m`` over the edges of a notch
    on the raceway of radius ``raceway_radius_m``, bottomed at ``depth_m``. Span, edges and depth
    come from the defect's shape (``cases.defects``), on the raceway radius the law names.
    """

    centre_rad: float
    half_span_rad: float
    edges_rad: tuple[float, float]
    max_deviation_m: float
    curvature_radius_m: float
    geometric: bool = False
    raceway_radius_m: float = 0.0
    ball_radius_m: float = 0.0
    depth_m: float = 0.0


def ball_chord_drop_m(ball_radius_m: float, half_width_m: float) -> float:
    """C_dr = D_b/2 - sqrt((D_b/2)² - b_c²), Li et al. eq. (9): sag of the ball over the chord 2 b_c."""
    return ball_radius_m - math.sqrt(ball_radius_m**2 - half_width_m**2)


def raceway_chord_drop_m(raceway_radius_m: float, half_width_m: float) -> float:
    """C_do = R_o - sqrt(R_o² - b_c²), Li et al. eq. (10): sag of the raceway over the chord 2 b_c."""
    return raceway_radius_m - math.sqrt(raceway_radius_m**2 - half_width_m**2)


def max_deviation_m(geometry: BearingGeometry, defect: DefectShape) -> float:
    """λ_max = C_dr - C_do, Li et al. eq. (8), with b_c the defect's half-width on the ball path
    and R_o. Capped at the defect depth: a ball cannot drop deeper than the notch bottom."""
    half_width = defect.path_half_width_m(BALL_PATH_Z_M)
    drop = ball_chord_drop_m(geometry.ball_radius_m, half_width) - raceway_chord_drop_m(
        geometry.outer_raceway_radius_m, half_width
    )
    return min(drop, defect.depth_m)


def _on_span_radius(geometry: BearingGeometry, defect: DefectShape, span_radius_m: float, curvature_radius_m: float,
                    geometric: bool = False) -> DeviationShape:
    """The shape with span and edges of ``defect`` on the raceway radius ``span_radius_m``."""
    return DeviationShape(
        centre_rad=defect.angle_rad,
        half_span_rad=defect.half_span_rad(span_radius_m, BALL_PATH_Z_M),
        edges_rad=defect.edges_rad(span_radius_m, BALL_PATH_Z_M),
        max_deviation_m=max_deviation_m(geometry, defect),
        curvature_radius_m=curvature_radius_m,
        geometric=geometric,
        raceway_radius_m=geometry.outer_raceway_radius_m if geometric else 0.0,
        ball_radius_m=geometry.ball_radius_m if geometric else 0.0,
        depth_m=defect.depth_m if geometric else 0.0,
    )


def asymptotic(geometry: BearingGeometry, defect: DefectShape) -> DeviationShape:
    """Eq. (19) made consistent with eqs (6)-(10): span and curvature on the outer raceway R_o."""
    radius = geometry.outer_raceway_radius_m
    return _on_span_radius(geometry, defect, radius, radius)


def literal(geometry: BearingGeometry, defect: DefectShape) -> DeviationShape:
    """Eqs (18)-(19) as printed: span angle and curvature term with the inner raceway radius R_i."""
    radius = geometry.inner_raceway_radius_m
    return _on_span_radius(geometry, defect, radius, radius)


def rectangular(geometry: BearingGeometry, defect: DefectShape) -> DeviationShape:
    """The transient model of Zhao et al. (2019) that the paper argues against: λ = λ_max on the span."""
    return _on_span_radius(geometry, defect, geometry.outer_raceway_radius_m, 0.0)


def geometric(geometry: BearingGeometry, defect: DefectShape) -> DeviationShape:
    """Exact drop of a rigid ball of the case's diameter into the notch, limited by its bottom."""
    return _on_span_radius(geometry, defect, geometry.outer_raceway_radius_m, 0.0, geometric=True)


DEVIATION_LAWS: dict[str, Callable[[BearingGeometry, DefectShape], DeviationShape]] = {
    "asymptotic": asymptotic,
    "literal": literal,
    "rectangular": rectangular,
    "geometric": geometric,
}
DEFAULT_LAW = "asymptotic"


def deviation_shapes(case: Case, law: str = DEFAULT_LAW) -> list[DeviationShape]:
    """The shape of every defect of ``case`` under the named law.

    A defect that does not reach the ball path (z = 0: a pit or partial-width notch off the
    groove's centre plane) is refused: the planar model cannot see it.
    """
    if law not in DEVIATION_LAWS:
        raise CaseError(f"deviation_law: unknown law {law!r}; allowed: {sorted(DEVIATION_LAWS)}")
    for index, defect in enumerate(case.defects):
        if defect.path_half_width_m(BALL_PATH_Z_M) <= 0.0:
            raise CaseError(
                f"defects[{index}].axial_offset_mm: {defect.axial_offset_m * 1e3:g} puts the defect off the "
                f"ball path (z = 0); the lumped model is planar and sees defects only on the ball path"
            )
    return [DEVIATION_LAWS[law](case.geometry, defect) for defect in case.defects]
