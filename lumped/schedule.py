"""Times at which a ball crosses a defect edge: known in advance, since θ_j is explicit in t."""

from __future__ import annotations

import math

import numpy as np

from lumped.deviation import DeviationShape


def edge_crossing_times_s(
    shapes: list[DeviationShape],
    ball_count: int,
    cage_speed_rad_s: float,
    first_ball_angle_rad: float,
    duration_s: float,
) -> np.ndarray:
    """Sorted times in (0, duration_s) at which any ball θ_j = ω_c t + 2π(j-1)/Z + θ_1 crosses an edge.

    These are the discontinuities of β_jk (eq. 17); an integrator that lands on every one of
    them integrates a smooth right-hand side between them.
    """
    if not shapes:
        return np.empty(0)
    edges = np.array([edge for shape in shapes for edge in shape.edges_rad])
    ball_offsets = 2.0 * math.pi * np.arange(ball_count) / ball_count + first_ball_angle_rad
    cage_period_s = 2.0 * math.pi / cage_speed_rad_s
    first = np.mod(edges[:, None] - ball_offsets[None, :], 2.0 * math.pi).ravel() / cage_speed_rad_s
    revolutions = np.arange(int(math.ceil(duration_s / cage_period_s)) + 1)
    times = (first[:, None] + revolutions[None, :] * cage_period_s).ravel()
    times = np.unique(times[(times > 0.0) & (times < duration_s)])
    return times
