"""The defect table of the lumped kernel (one row per defect shape, named columns) and the deviation λ_jk
of a ball inside a defect (eqs 7/19, or the rigid ball's geometric drop), compiled like ``lumped.kernel``.

Outer-race rows (FORM 0, 1) are fixed in space and evaluated from the ball's direction as before issue 19;
inner-race and ball rows (FORM 2, 3; ``lumped.part_deviation``) move and are followed by their phase φ
(:func:`phase_rad`), evaluated at each right-hand side for the balls inside them only."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# Columns of the defect table (one row per defect, see :func:`defect_table`).
CENTRE_RAD = 0  # θ_s
HALF_SPAN_RAD = 1  # ΔΦ_s / 2
MAX_DEVIATION_M = 2  # λ_max
CURVATURE_RADIUS_M = 3  # R_λ of λ = λ_max - R_λ (1 - cos(θ_s - θ_j))
FORM = 4  # COSINE_FORM or GEOMETRIC_FORM
COS_CENTRE = 5
SIN_CENTRE = 6
COS_ENTRY = 7  # cos, sin of the edge θ_s - ΔΦ_s/2
SIN_ENTRY = 8
COS_EXIT = 9  # cos, sin of the edge θ_s + ΔΦ_s/2
SIN_EXIT = 10
RACEWAY_RADIUS_M = 11  # R of the notched raceway (geometric form)
BALL_RADIUS_M = 12  # r (geometric form)
DEPTH_M = 13  # d' (geometric form)
PHASE_SPEED_RAD_S = 14  # moving rows: dφ/dt (ω_c - ω_i inner race, -ω_b ball)
CAGE_WEIGHT = 15  # moving rows: weight of θ_j(0) in φ (1 race, 0 ball)
BALL = 16  # moving rows: the one ball (0-based) a ball defect is on, -1 every ball
DEFECT_SIGN = 17  # moving geometric rows: +1 convex, -1 concave surface carrying the defect (radius col. 11)
MATING_SIGN = 18  # moving geometric rows: the same of the mating surface (radius col. 12)
DEFECT_COLUMNS = 19

COSINE_FORM = 0.0
GEOMETRIC_FORM = 1.0
MOVING_COSINE_FORM = 2.0
MOVING_GEOMETRIC_FORM = 3.0

_KERNEL = dict(cache=True, error_model="numpy", fastmath={"contract"})


def defect_table(shapes) -> np.ndarray:
    """One row per deviation shape (``lumped.deviation.DeviationShape``), columns named above."""
    table = np.zeros((len(shapes), DEFECT_COLUMNS))
    for k, shape in enumerate(shapes):
        entry, exit_ = shape.edges_rad
        row = table[k]
        row[CENTRE_RAD] = shape.centre_rad
        row[HALF_SPAN_RAD] = shape.half_span_rad
        row[MAX_DEVIATION_M] = shape.max_deviation_m
        row[CURVATURE_RADIUS_M] = shape.curvature_radius_m
        row[FORM] = GEOMETRIC_FORM if shape.geometric else COSINE_FORM
        if hasattr(shape, "phase_speed_rad_s"):  # lumped.part_deviation.MovingDeviationShape
            row[FORM] += MOVING_COSINE_FORM
            row[PHASE_SPEED_RAD_S] = shape.phase_speed_rad_s
            row[CAGE_WEIGHT] = shape.cage_weight
            row[BALL] = shape.ball
            row[DEFECT_SIGN] = shape.defect_sign
            row[MATING_SIGN] = shape.mating_sign
        else:
            row[BALL] = -1.0
        row[COS_CENTRE], row[SIN_CENTRE] = math.cos(shape.centre_rad), math.sin(shape.centre_rad)
        row[COS_ENTRY], row[SIN_ENTRY] = math.cos(entry), math.sin(entry)
        row[COS_EXIT], row[SIN_EXIT] = math.cos(exit_), math.sin(exit_)
        row[RACEWAY_RADIUS_M] = shape.raceway_radius_m
        row[BALL_RADIUS_M] = shape.ball_radius_m
        row[DEPTH_M] = shape.depth_m
    return table


@njit(**_KERNEL)
def edge_limited_radius_m(cos_to_edge, raceway_radius, ball_radius):
    """Largest radial position of a ball centre before the ball touches one notch edge (m).

    The edge is a point of the raceway circle (radius R) at angle Δ from the ball's radial line:
    |C - E|² = ρ² + R² - 2 ρ R cos Δ = r² has the smaller root ρ = R cos Δ - sqrt(r² - R² sin² Δ).
    """
    sin_squared = 1.0 - cos_to_edge * cos_to_edge
    if sin_squared < 0.0:
        sin_squared = 0.0
    under_root = ball_radius * ball_radius - raceway_radius * raceway_radius * sin_squared
    return raceway_radius * cos_to_edge - math.sqrt(under_root if under_root > 0.0 else 0.0)


@njit(**_KERNEL)
def geometric_deviation_m(cos_to_lower_edge, cos_to_upper_edge, raceway_radius, ball_radius, depth):
    """Radial drop of a rigid ball between the two edges of a notch, limited by its bottom (m).

    Zero when the ball sits on an edge, C_dr - C_do (eq. 8) midway, never below 0.
    """
    limit = raceway_radius + depth - ball_radius
    for cos_to_edge in (cos_to_lower_edge, cos_to_upper_edge):
        radius = edge_limited_radius_m(cos_to_edge, raceway_radius, ball_radius)
        if radius < limit:
            limit = radius
    drop = limit - (raceway_radius - ball_radius)
    return drop if drop > 0.0 else 0.0


@njit(**_KERNEL)
def _deviation_m(defects, k, cos_ball, sin_ball):
    """λ_jk of a ball at direction (cos θ_j, sin θ_j) inside defect k (eqs 7/19, or the geometric drop)."""
    if defects[k, FORM] == COSINE_FORM:
        cos_offset = defects[k, COS_CENTRE] * cos_ball + defects[k, SIN_CENTRE] * sin_ball
        return defects[k, MAX_DEVIATION_M] - defects[k, CURVATURE_RADIUS_M] * (1.0 - cos_offset)
    return geometric_deviation_m(
        defects[k, COS_ENTRY] * cos_ball + defects[k, SIN_ENTRY] * sin_ball,
        defects[k, COS_EXIT] * cos_ball + defects[k, SIN_EXIT] * sin_ball,
        defects[k, RACEWAY_RADIUS_M], defects[k, BALL_RADIUS_M], defects[k, DEPTH_M],
    )


@njit(**_KERNEL)
def is_moving(defects, k):
    """Whether row k is an inner-race or ball row, followed by its phase (FORM 2, 3)."""
    return defects[k, FORM] >= MOVING_COSINE_FORM


@njit(**_KERNEL)
def phase_rad(defects, k, ball_angle0_rad, t):
    """φ of moving row k for a ball at θ_j(0) = ``ball_angle0_rad`` (ball 1's θ_1 included) at time t,
    wrapped into [-π, π): 0 where the ball's contact faces the defect's centre (``lumped.part_deviation``)."""
    phase = defects[k, CAGE_WEIGHT] * ball_angle0_rad + defects[k, PHASE_SPEED_RAD_S] * t - defects[k, CENTRE_RAD]
    return (phase + math.pi) % (2.0 * math.pi) - math.pi


@njit(**_KERNEL)
def edge_drop_m(angle_rad, defect_radius, defect_sign, mating_radius, mating_sign):
    """Approach of two rigid surfaces in contact across one edge of a defect, the edge at ``angle_rad`` from the
    contact direction about the centre of the surface carrying it (radius ρ_d), against the mating surface (ρ_m):

        σ_d ρ_d (1 - cos a) + σ_m (ρ_m - sqrt(ρ_m² - ρ_d² sin² a)),   σ = +1 convex, -1 concave,

    i.e. the sags of the two surfaces across the edge's offset ρ_d sin a from the contact normal, in the
    cancellation-free forms 2 ρ sin²(a/2) and q² / (ρ + sqrt(ρ² - q²)). Zero at a = 0. With σ_d = -1 (the outer
    race) and a ball it is the outer-race drop of :func:`edge_limited_radius_m` (test).
    """
    half = math.sin(0.5 * angle_rad)
    offset = defect_radius * math.sin(angle_rad)
    under_root = mating_radius * mating_radius - offset * offset
    mating_sag = offset * offset / (mating_radius + math.sqrt(under_root if under_root > 0.0 else 0.0))
    return defect_sign * 2.0 * defect_radius * half * half + mating_sign * mating_sag


@njit(**_KERNEL)
def moving_deviation_m(defects, k, phase):
    """λ of a ball at phase φ inside moving row k: λ_max - R_λ (1 - cos φ) floored at 0, or the rigid drop over the
    two edges at φ ∓ ΔΦ/2 limited by the depth (``lumped.part_deviation``)."""
    if defects[k, FORM] == MOVING_COSINE_FORM:
        half = math.sin(0.5 * phase)
        deviation = defects[k, MAX_DEVIATION_M] - 2.0 * defects[k, CURVATURE_RADIUS_M] * half * half
        return deviation if deviation > 0.0 else 0.0
    deviation = defects[k, DEPTH_M]
    for edge in (-defects[k, HALF_SPAN_RAD], defects[k, HALF_SPAN_RAD]):
        drop = edge_drop_m(phase - edge, defects[k, RACEWAY_RADIUS_M], defects[k, DEFECT_SIGN],
                           defects[k, BALL_RADIUS_M], defects[k, MATING_SIGN])
        if drop < deviation:
            deviation = drop
    return deviation if deviation > 0.0 else 0.0
