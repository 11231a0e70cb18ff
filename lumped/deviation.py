"""Displacement-deviation laws λ_jk of a ball inside an outer-raceway defect.

The paper's laws have the form, for a ball at angle θ_j inside the span of defect k,

    λ_jk = λ_max,k - R_λ [1 - cos(θ_sk - θ_j)],   |θ_sk - θ_j| < ΔΦ_sk / 2,

and differ only in the span radius (eqs 6/18), the curvature radius R_λ (eqs 7/19) and λ_max
(eqs 8-10). The ``geometric`` law is the exact radial drop of a rigid ball over the two notch
edges, which is zero at the edges and λ_max in the middle, as the paper's text says eq. 7 should
be. See ``lumped/NOTES.md`` for the inconsistencies of the printed equations.

Where a ball meets a defect across the groove (``contact_track_z_m``): on the groove's centre plane
z = 0 without an axial load (the paper's planar model, bit for bit), and under one where its outer
contact runs at the loaded contact angle, z = r_o sin α(θ_s) on the side the axial load pushes the
inner ring to (+z for F_a on +z), so an off-centre pit or a partial notch is seen where that track
crosses it and a centred pit can lie outside every contact (as in mesh3d, whose contact moves across
the groove with α).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from cases.case import Case
from cases.defects import DefectShape
from cases.errors import CaseError
from cases.geometry import BearingGeometry
from cases.load_state import ball_contacts

BALL_PATH_Z_M = 0.0
"""Without an axial load every contact runs in the groove's centre plane, z = 0, and each ball sees
a defect as ``cases.defects`` describes it there (``path_half_width_m``, ``edges_rad`` at z = 0;
the whole width for the paper's through notch)."""


def contact_track_z_m(case: Case, defect: DefectShape) -> float:
    """z (m, from the groove's centre plane) of the outer contact of a ball crossing ``defect``.

    0 without an axial load (every contact angle 0: the 2-DOF model, and the 3-DOF one at F_a = 0,
    exactly). With one, the outer contact lies on the line of centres at r_o = f_o D_b from the outer
    groove's curvature centre (fixed at z = 0): z = r_o sin α = r_o z_i / s, with the inner ring's
    axial offset z_i, s the curvature centres' distance and α the contact angle of the healthy load
    state (``Case.load_state``) evaluated at the defect's own azimuth θ_s, i.e. of whichever ball is
    crossing it (all balls cross it at that azimuth; α varies around the ring with the radial load:
    9.40-9.43 deg, z 0.687-0.690 mm on ``cwru-or007-*-axial``). The sign is that of z_i, +z for F_a
    on +z: the inner ring pushes the ball towards +z into the outer groove's +z flank. Taken at rest,
    not from the running state: the defect's edges must be known before the run (``lumped.schedule``
    lands on them); the dynamic ball loads (1.07-1.47 x static over the CWRU pits) move α and so the
    track by a few µm, against the pits' 89-267 µm radii.
    """
    if case.operating.axial_load_n == 0.0:
        return BALL_PATH_Z_M
    state, geometry = case.load_state, case.geometry
    _, _, distance, _ = ball_contacts(geometry.curvature_centre_distance_m, case.radial_clearance_m, state.x_m,
                                      state.y_m, state.z_m, np.array([defect.angle_rad]))
    return float(geometry.outer_groove_radius_m * state.z_m / distance[0])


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


def max_deviation_m(geometry: BearingGeometry, defect: DefectShape, track_z_m: float = BALL_PATH_Z_M) -> float:
    """λ_max = C_dr - C_do, Li et al. eq. (8), with b_c the defect's half-width on the contact track
    (at axial position ``track_z_m``) and R_o. Capped at the defect depth: a ball cannot drop deeper
    than the notch bottom. R_o also off the centre plane: the footprint is described on it
    (``cases.defect_shape``); the contact circle at 9.4 deg is 0.2 % smaller, C_do about 1 % of λ_max."""
    half_width = defect.path_half_width_m(track_z_m)
    drop = ball_chord_drop_m(geometry.ball_radius_m, half_width) - raceway_chord_drop_m(
        geometry.outer_raceway_radius_m, half_width
    )
    return min(drop, defect.depth_m)


def _on_span_radius(geometry: BearingGeometry, defect: DefectShape, track_z_m: float, span_radius_m: float,
                    curvature_radius_m: float, geometric: bool = False) -> DeviationShape:
    """The shape with span and edges of ``defect`` where the track at ``track_z_m`` crosses it, on the
    raceway radius ``span_radius_m`` (a zero span where the track misses it)."""
    return DeviationShape(
        centre_rad=defect.angle_rad,
        half_span_rad=defect.half_span_rad(span_radius_m, track_z_m),
        edges_rad=defect.edges_rad(span_radius_m, track_z_m),
        max_deviation_m=max_deviation_m(geometry, defect, track_z_m),
        curvature_radius_m=curvature_radius_m,
        geometric=geometric,
        raceway_radius_m=geometry.outer_raceway_radius_m if geometric else 0.0,
        ball_radius_m=geometry.ball_radius_m if geometric else 0.0,
        depth_m=defect.depth_m if geometric else 0.0,
    )


def asymptotic(geometry: BearingGeometry, defect: DefectShape, track_z_m: float = BALL_PATH_Z_M) -> DeviationShape:
    """Eq. (19) made consistent with eqs (6)-(10): span and curvature on the outer raceway R_o."""
    radius = geometry.outer_raceway_radius_m
    return _on_span_radius(geometry, defect, track_z_m, radius, radius)


def literal(geometry: BearingGeometry, defect: DefectShape, track_z_m: float = BALL_PATH_Z_M) -> DeviationShape:
    """Eqs (18)-(19) as printed: span angle and curvature term with the inner raceway radius R_i."""
    radius = geometry.inner_raceway_radius_m
    return _on_span_radius(geometry, defect, track_z_m, radius, radius)


def rectangular(geometry: BearingGeometry, defect: DefectShape, track_z_m: float = BALL_PATH_Z_M) -> DeviationShape:
    """The transient model of Zhao et al. (2019) that the paper argues against: λ = λ_max on the span."""
    return _on_span_radius(geometry, defect, track_z_m, geometry.outer_raceway_radius_m, 0.0)


def geometric(geometry: BearingGeometry, defect: DefectShape, track_z_m: float = BALL_PATH_Z_M) -> DeviationShape:
    """Exact drop of a rigid ball of the case's diameter into the notch, limited by its bottom."""
    return _on_span_radius(geometry, defect, track_z_m, geometry.outer_raceway_radius_m, 0.0, geometric=True)


DEVIATION_LAWS: dict[str, Callable[[BearingGeometry, DefectShape, float], DeviationShape]] = {
    "asymptotic": asymptotic,
    "literal": literal,
    "rectangular": rectangular,
    "geometric": geometric,
}
DEFAULT_LAW = "asymptotic"


def deviation_shapes(case: Case, law: str = DEFAULT_LAW) -> list[DeviationShape]:
    """The shape of every defect of ``case`` under the named law, where the contact track
    (``contact_track_z_m``) crosses it; outer-race defects only (another part: a CaseError naming
    ``defects[i].part``).

    Without an axial load a defect off the ball path (z = 0: a pit or partial-width notch off the
    groove's centre plane) is refused: the planar model cannot see it, whatever the load. Under an
    axial load the track follows the load state, and a defect it misses (a centred pit at a contact
    angle of some degrees) gets a zero span: no ball meets it, as in mesh3d (tests/test_lumped_3dof.py).
    """
    if law not in DEVIATION_LAWS:
        raise CaseError(f"deviation_law: unknown law {law!r}; allowed: {sorted(DEVIATION_LAWS)}")
    for index, defect in enumerate(case.defects):
        if defect.part != "outer":
            raise CaseError(f"defects[{index}].part: {defect.part!r} is outside the allowed values ['outer'] of "
                            "lumped.deviation.deviation_shapes (inner-race and ball defects: lumped.part_deviation.model_shapes)")
    tracks = [contact_track_z_m(case, defect) for defect in case.defects]
    for index, defect in enumerate(case.defects):
        if case.operating.axial_load_n == 0.0 and defect.path_half_width_m(BALL_PATH_Z_M) <= 0.0:
            raise CaseError(
                f"defects[{index}].axial_offset_mm: {defect.axial_offset_m * 1e3:g} puts the defect off the "
                f"ball path (z = 0); without an axial load the lumped model sees defects only on the ball path"
            )
    return [DEVIATION_LAWS[law](case.geometry, defect, z_m) for defect, z_m in zip(case.defects, tracks)]
