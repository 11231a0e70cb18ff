"""The defect table of the lumped kernel (one row per defect, named columns) and the deviation λ_jk
of a ball inside a defect (eqs 7/19, or the rigid ball's geometric drop), compiled like ``lumped.kernel``."""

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
DEFECT_COLUMNS = 14

COSINE_FORM = 0.0
GEOMETRIC_FORM = 1.0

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
