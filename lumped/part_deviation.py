"""Deviation shapes of inner-race and ball defects (issue 19): the paper's laws on the part's own curvature.

Frame of ``cases``. A ball j sits at θ_j(t) = ω_c t + 2π(j-1)/Z + θ_1; the kernel follows each defect by
its *phase* φ (rad), the angle that is 0 where the ball's contact faces the defect's centre:

- inner race: the defect is fixed in the inner ring's frame (θ_d at t = 0) and turns at ω_i, so
  φ_j = θ_j(t) - (θ_d + ω_i t) = (θ_j(0) - θ_d) + (ω_c - ω_i) t; edges at φ = ±ΔΦ_i/2, ΔΦ_i/2 =
  arcsin(b_c / R_i) (eq. 18 on the raceway it sits on);
- ball ``ball_index`` j: under pure rolling on both races the ball turns at ω_b = ω_c (D_m + D_b cos α) / D_b
  relative to the cage, 2π BSF (Harris & Kotzalas ch. 8; ``cases.kinematics.ball_spin_frequency_hz``), about
  an axis perpendicular to its line of contact (-z at α = 0; tilted by α under an axial load, the axis for
  which BSF is the rolling speed at both contacts: tests/test_lumped_parts.py), so its defect's azimuth from the
  outer contact's direction is
  ψ(t) = ψ_0 - ω_b t; it meets the outer race at ψ ≡ 0 and the inner race at ψ ≡ π, once each per spin
  revolution (lines at 2 n BSF + k FTF): two shapes, φ = ψ - 0 and φ = ψ - π, each on ball j only,
  edges at φ = ±arcsin(b / r) on the ball's own radius r. The spin ignores random slip (a slipped
  ball's spin phase is not followed).

Depth of the drop, b the defect's half-width where the contact crosses it (the ball's equator for a
ball defect, i.e. the footprint's axial coordinate r cos φ_polar). Across a chord 2b a convex surface of
radius ρ falls away by C(ρ) = ρ - sqrt(ρ² - b²) from its tangent, a concave one rises by as much.
With the pit's chord facing the mating surface the two edges bridge it, so (eqs 8-10 for the outer race):

    outer race:            λ_max = C_dr - C_do        (the raceway curves towards the ball)
    inner race, ball on it: λ_max = C_dr + C_di        (the convex raceway falls away from the chord)
    ball defect on outer:   λ_max = C_dr - C_do,  on inner: C_dr + C_di

(the drop is the relative curvature of the two surfaces across the chord, whichever carries the
defect), each capped at the depth d'. Laws, as on the outer race (``lumped.deviation``):
``asymptotic`` λ = λ_max - R_λ (1 - cos φ) with R_λ the defect's own surface (R_i, or r for a ball:
eq. 7 on the part's own curvature), which at the edge is C_dr on the inner race (C_di = R_i (1 - cos
ΔΦ_i/2) exactly) and C_di or -C_do for a ball defect, floored at 0 (a deviation never adds
deformation); ``literal`` is the same (eqs 18-19 print R_i, which is the inner race's own radius;
for a ball the ball's); ``rectangular`` λ = λ_max over the span; ``geometric`` the exact drop of the
rigid bodies over the two edges (``lumped.defect_table.edge_drop_m``), 0 at either edge, λ_max midway.

Where the contacts meet these defects across the groove under an axial load (3-DOF), with the outer race's
convention (``lumped.deviation.contact_track_z_m``: +z for F_a on +z):

- inner race: the line of centres runs from the outer groove's curvature centre (z = 0) through the ball's
  centre to the inner groove's (at the ring's z_i), and the inner contact lies r_i = f_i D_b short of the
  latter on it, so in the inner ring's frame (the frame of its defects) at z = -r_i sin α
  (``inner_track_z_m``; -0.675 mm at the CWRU load state's 9.41 deg): the opposite flank to the outer
  contact's +r_o sin α, as mesh3d's torus contact puts it. A pit the track misses (a centred 0.18 mm pit
  there) gets a zero span, as on the outer race; without an axial load the track is z = 0 and a defect off
  it is refused.
- ball: the two contacts are antipodal on the ball (both on its line of centres) and the spin axis is
  perpendicular to that line, so both lie on the ball's equator about its spin axis at every α: a ball
  defect's ``polar_angle_deg`` is measured from that (tilted) axis and its chord on the equator is what
  both races meet, with and without an axial load (no change in the 3-DOF variant; a pit off the equator
  by more than its angular radius is refused as before).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cases.case import Case
from cases.defect_shape import DefectShape, wrap_angle_rad
from cases.errors import CaseError
from cases.kinematics import ball_spin_frequency_hz
from lumped.deviation import (
    BALL_PATH_Z_M,
    DEVIATION_LAWS,
    DeviationShape,
    ball_chord_drop_m,
    deviation_shapes,
    raceway_chord_drop_m,
)

CONVEX = 1.0
CONCAVE = -1.0
_COSINE_LAWS = ("asymptotic", "literal")


@dataclass(frozen=True)
class MovingDeviationShape(DeviationShape):
    """A deviation shape followed by its phase φ = ``cage_weight`` (θ_j(0)) + ``phase_speed_rad_s`` t - centre
    (rad), on every ball (``ball``: -1) or on ball ``ball`` (0-based) only. ``edges_rad`` = centre ∓ half span in
    that phase. The geometric drop is of a ``defect_sign`` surface of radius ``raceway_radius_m`` (the part
    carrying the defect) against a ``mating_sign`` one of radius ``ball_radius_m`` (CONVEX, CONCAVE seen from
    the other body)."""

    phase_speed_rad_s: float = 0.0
    cage_weight: float = 1.0
    ball: int = -1
    defect_sign: float = CONVEX
    mating_sign: float = CONVEX


def curvature_drop_m(radius_m: float, half_width_m: float, sign: float) -> float:
    """The signed sag of a surface across the chord 2 b: +C(ρ) convex (falls away), -C(ρ) concave (eqs 9-10)."""
    drop = ball_chord_drop_m(radius_m, half_width_m) if sign == CONVEX else raceway_chord_drop_m(radius_m, half_width_m)
    return sign * drop


def _shape(defect: DefectShape, half_width_m: float, defect_radius_m: float, defect_sign: float, mating_radius_m: float,
           mating_sign: float, law: str, centre_rad: float, phase_speed_rad_s: float, cage_weight: float,
           ball: int) -> MovingDeviationShape:
    half_span = math.asin(half_width_m / defect_radius_m)
    drop = curvature_drop_m(defect_radius_m, half_width_m, defect_sign) + curvature_drop_m(
        mating_radius_m, half_width_m, mating_sign)
    centre = wrap_angle_rad(centre_rad)
    return MovingDeviationShape(
        centre_rad=centre,
        half_span_rad=half_span,
        edges_rad=(centre - half_span, centre + half_span),
        max_deviation_m=min(drop, defect.depth_m),
        curvature_radius_m=defect_radius_m if law in _COSINE_LAWS else 0.0,
        geometric=law == "geometric",
        raceway_radius_m=defect_radius_m,
        ball_radius_m=mating_radius_m,
        depth_m=defect.depth_m,
        phase_speed_rad_s=phase_speed_rad_s,
        cage_weight=cage_weight,
        ball=ball,
        defect_sign=defect_sign,
        mating_sign=mating_sign,
    )


def inner_track_z_m(case: Case) -> float:
    """z (m, the inner ring's frame, from its groove's centre plane) of the inner contacts: 0 without an axial load,
    else -r_i sin α · sign(z_i), α the load-weighted contact angle of the healthy load state (``Case.contact_angle_rad``,
    the kinematics' own: the defect turns through every azimuth, and α_j varies over the loaded balls by 0.03 deg on
    the CWRU load state, 3 µm of track against the pits' 89-267 µm radii). Taken at rest, as the outer race's."""
    if case.operating.axial_load_n == 0.0:
        return BALL_PATH_Z_M
    side = math.copysign(1.0, case.load_state.z_m)
    return -side * case.geometry.inner_groove_radius_m * math.sin(case.contact_angle_rad)


def inner_race_shape(case: Case, defect: DefectShape, law: str) -> MovingDeviationShape:
    """An inner-race defect: centre θ_d in the inner ring's frame, phase speed ω_c - ω_i, span on R_i, its chord where
    the inner track (``inner_track_z_m``) crosses it (zero where the track misses it)."""
    geometry = case.geometry
    return _shape(defect, defect.path_half_width_m(inner_track_z_m(case)), geometry.inner_raceway_radius_m, CONVEX,
                  geometry.ball_radius_m, CONVEX, law, defect.angle_rad,
                  case.cage_speed_rad_s - case.operating.shaft_speed_rad_s, 1.0, -1)


def ball_spin_speed_rad_s(case: Case) -> float:
    """ω_b = 2π BSF: the ball's spin relative to the cage under pure rolling (rad/s, about -z)."""
    return 2.0 * math.pi * ball_spin_frequency_hz(case.geometry, case.operating.shaft_speed_hz, case.contact_angle_rad)


def ball_shapes(case: Case, defect: DefectShape, law: str, index: int) -> list[MovingDeviationShape]:
    """A ball defect's two shapes: against the outer race (facing out, φ = ψ) and the inner race (φ = ψ - π)."""
    geometry = case.geometry
    radius = geometry.ball_radius_m
    half_width = defect.path_half_width_m(radius * math.cos(defect.polar_angle_rad))  # its chord on the equator
    if half_width <= 0.0:
        reach = math.degrees(math.acos(min(1.0, defect.half_width_m / radius)))
        raise CaseError(
            f"defects[{index}].polar_angle_deg: {math.degrees(defect.polar_angle_rad):g} is outside the allowed range "
            f"({reach:.4g}, {180.0 - reach:.4g}) of the lumped model (the defect must reach the ball's equator, the "
            f"circle that meets the races)")
    speed = -ball_spin_speed_rad_s(case)
    ball = defect.ball_index - 1
    return [
        _shape(defect, half_width, radius, CONVEX, race_radius, race_sign, law, contact - defect.angle_rad, speed, 0.0,
               ball)
        for contact, race_radius, race_sign in ((0.0, geometry.outer_raceway_radius_m, CONCAVE),
                                                (math.pi, geometry.inner_raceway_radius_m, CONVEX))
    ]


def model_shapes(case: Case, law: str) -> list[DeviationShape]:
    """Every defect's shapes under ``law``: outer-race ones from ``lumped.deviation.deviation_shapes`` (unchanged),
    then the inner-race ones and two per ball defect (module docstring), in file order within each."""
    if law not in DEVIATION_LAWS:
        raise CaseError(f"deviation_law: unknown law {law!r}; allowed: {sorted(DEVIATION_LAWS)}")
    outer = case.defects_on("outer")
    if len(outer) == len(case.defects):
        return deviation_shapes(case, law)
    shapes: list[DeviationShape] = list(deviation_shapes(case.with_defects(outer), law)) if outer else []
    for index, defect in enumerate(case.defects):
        if defect.part == "inner":
            if case.operating.axial_load_n == 0.0 and defect.path_half_width_m(BALL_PATH_Z_M) <= 0.0:
                raise CaseError(
                    f"defects[{index}].axial_offset_mm: {defect.axial_offset_m * 1e3:g} puts the defect off the "
                    f"ball path (z = 0); without an axial load the lumped model sees inner-race defects only there")
            shapes.append(inner_race_shape(case, defect, law))
        elif defect.part == "ball":
            shapes.extend(ball_shapes(case, defect, law, index))
    return shapes
