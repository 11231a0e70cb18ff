"""Times at which a ball crosses a defect edge: known in advance, since θ_j is explicit in t (also with
random slip, whose offsets are drawn before the run)."""

from __future__ import annotations

import math

import numpy as np

from cases.slip import pass_start_times_s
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
    moving = moving_crossing_times_s(shapes, ball_count, first_ball_angle_rad, duration_s)
    shapes = [shape for shape in shapes if not _is_moving(shape)]
    if not shapes:
        return moving
    edges = np.array([edge for shape in shapes for edge in shape.edges_rad])
    ball_offsets = 2.0 * math.pi * np.arange(ball_count) / ball_count + first_ball_angle_rad
    cage_period_s = 2.0 * math.pi / cage_speed_rad_s
    first = np.mod(edges[:, None] - ball_offsets[None, :], 2.0 * math.pi).ravel() / cage_speed_rad_s
    revolutions = np.arange(int(math.ceil(duration_s / cage_period_s)) + 1)
    times = (first[:, None] + revolutions[None, :] * cage_period_s).ravel()
    times = np.unique(times[(times > 0.0) & (times < duration_s)])
    return np.union1d(times, moving) if moving.size else times


def _is_moving(shape: DeviationShape) -> bool:
    return hasattr(shape, "phase_speed_rad_s")  # lumped.part_deviation.MovingDeviationShape


def phase_crossing_times_s(edges_rad: np.ndarray, offsets_rad: np.ndarray, phase_speed_rad_s: float, low_s: float,
                           high_s: float) -> np.ndarray:
    """Times in (low_s, high_s) at which a phase offset + w t (each of ``offsets_rad``) reaches an edge + 2π n."""
    period_s = 2.0 * math.pi / abs(phase_speed_rad_s)
    sign = math.copysign(1.0, phase_speed_rad_s)
    first = np.mod(sign * (np.asarray(edges_rad)[:, None] - np.asarray(offsets_rad)[None, :]), 2.0 * math.pi).ravel()
    first = first / abs(phase_speed_rad_s) + math.floor(low_s / period_s) * period_s
    times = (first[:, None] + period_s * np.arange(int(math.ceil((high_s - low_s) / period_s)) + 2)[None, :]).ravel()
    return times[(times > low_s) & (times < high_s)]


def moving_crossing_times_s(shapes: list[DeviationShape], ball_count: int, first_ball_angle_rad: float,
                            duration_s: float, ball_angles_rad: np.ndarray | None = None) -> np.ndarray:
    """Sorted times in (0, duration_s) at which a ball crosses an edge of an inner-race or ball defect: its phase
    φ = w θ_j(0) + (dφ/dt) t - centre (``lumped.part_deviation``) reaches ±ΔΦ/2. ``ball_angles_rad``: θ_j(0) - θ_1 of
    every ball (default 2π(j-1)/Z)."""
    base = 2.0 * math.pi * np.arange(ball_count) / ball_count if ball_angles_rad is None else ball_angles_rad
    times = [np.empty(0)]
    for shape in shapes:
        if not _is_moving(shape):
            continue
        balls = base if shape.ball < 0 else base[shape.ball:shape.ball + 1]
        offsets = shape.cage_weight * (balls + first_ball_angle_rad)
        times.append(phase_crossing_times_s(np.array(shape.edges_rad), offsets, shape.phase_speed_rad_s, 0.0,
                                            duration_s))
    return np.unique(np.concatenate(times))


def slip_schedule(
    shapes: list[DeviationShape],
    cage_speed_rad_s: float,
    first_ball_angle_rad: float,
    duration_s: float,
    offsets_rad: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """Breakpoints and per-interval ball angles with random slip (``cases.slip``).

    Ball j is at θ_j = ω_c t + 2π(j-1)/Z + θ_1 + ε[n, j] during its pass n (``offsets_rad[n, j]``;
    passes start where its nominal angle crosses π). Returns (the sorted times in (0, duration_s)
    of every edge crossing and every pass start, the angles 2π(j-1)/Z + ε of every ball in each
    interval between them: one row per interval, breakpoints + 1 rows).
    """
    ball_count = offsets_rad.shape[1]
    period_s = 2.0 * math.pi / cage_speed_rad_s
    base = 2.0 * math.pi * np.arange(ball_count) / ball_count
    starts = pass_start_times_s(ball_count, cage_speed_rad_s, first_ball_angle_rad, duration_s)
    races = [shape for shape in shapes if _is_moving(shape) and shape.cage_weight != 0.0]  # inner race: θ_j slips
    edges = np.array([edge for shape in shapes if not _is_moving(shape) for edge in shape.edges_rad])
    spinning = [shape for shape in shapes if _is_moving(shape) and shape.cage_weight == 0.0]  # ball: no slip
    times = [np.concatenate(starts), moving_crossing_times_s(spinning, ball_count, first_ball_angle_rad, duration_s)]
    for j in range(ball_count):
        windows = np.concatenate(([0.0], starts[j], [duration_s]))
        for n, (low, high) in enumerate(zip(windows[:-1], windows[1:])):
            first = np.mod(edges - base[j] - first_ball_angle_rad - offsets_rad[n, j], 2.0 * math.pi) / cage_speed_rad_s
            crossings = (first[:, None] + period_s * np.arange(int(math.ceil(high / period_s)) + 1)[None, :]).ravel()
            times.append(crossings[(crossings > low) & (crossings < high)])
            for shape in races:
                offset = shape.cage_weight * (base[j] + offsets_rad[n, j] + first_ball_angle_rad)
                times.append(phase_crossing_times_s(np.array(shape.edges_rad), np.array([offset]),
                                                    shape.phase_speed_rad_s, low, high))
    breakpoints = np.unique(np.concatenate(times))
    breakpoints = breakpoints[(breakpoints > 0.0) & (breakpoints < duration_s)]
    bounds = np.concatenate(([0.0], breakpoints, [duration_s]))
    middles = 0.5 * (bounds[:-1] + bounds[1:])
    angles = np.empty((len(middles), ball_count))
    for j in range(ball_count):
        angles[:, j] = base[j] + offsets_rad[np.searchsorted(starts[j], middles, side="right"), j]
    return breakpoints, angles
