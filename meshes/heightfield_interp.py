"""Interpolation of a height field d(θ, ψ) (numba kernels; see ``meshes.heightfield`` for the frame).

The grid holds d at θ_k = k Δθ (periodic) and ψ_j = ψ_0 + j Δψ. Along θ each row is piecewise
linear between samples, except in a *step cell* (k, k+1) where the surface jumps (a notch wall):
there ``step_fraction[j, k]`` = φ in (0, 1) places the jump at θ_k + φ Δθ (located on the mesh by
bisection), d = d_k before it and d_{k+1} after; NaN marks a smooth cell. Across ψ the two
neighbouring rows are blended linearly; ψ outside the grid is clamped to its edge rows (the mesh3d
law reads rows themselves, ``contact_rows``, and refuses a contact cut across beyond the grid).
"""

from __future__ import annotations

import math

import numba
import numpy as np


@numba.njit(cache=True)
def _row_at(grid_m, step_fraction, row, k, following, u) -> float:
    """d of ``row`` at u in [0, 1] of the cell (k, following)."""
    left, right = grid_m[row, k], grid_m[row, following]
    phi = step_fraction[row, k]
    if phi == phi:  # a step cell (NaN compares unequal)
        return left if u < phi else right
    return left + u * (right - left)


@numba.njit(cache=True)
def _rows(grid_m, across_first_rad, across_step_rad, across_rad):
    position = (across_rad - across_first_rad) / across_step_rad
    position = min(max(position, 0.0), grid_m.shape[0] - 1.0)
    row = min(int(math.floor(position)), grid_m.shape[0] - 2)
    return row, position - row


@numba.njit(cache=True)
def deviation_at_m(grid_m: np.ndarray, step_fraction: np.ndarray, around_step_rad: float, across_first_rad: float,
                   across_step_rad: float, around_rad: float, across_rad: float) -> float:
    """d(θ, ψ) (m) at one point, θ and ψ in rad."""
    columns = grid_m.shape[1]
    position = around_rad / around_step_rad
    k = int(math.floor(position))
    u = position - k
    k = k % columns
    following = (k + 1) % columns
    row, blend = _rows(grid_m, across_first_rad, across_step_rad, across_rad)
    low = _row_at(grid_m, step_fraction, row, k, following, u)
    high = _row_at(grid_m, step_fraction, row + 1, k, following, u)
    return low + blend * (high - low)


@numba.njit(cache=True)
def _positive_power_mean(low: float, high: float, exponent: float) -> float:
    """Mean of max(0, g)^p over a segment on which g runs linearly from ``low`` to ``high`` (exact:
    [max(0, g)^(p+1)] / ((p + 1) Δg), the midpoint value where Δg vanishes against g)."""
    if low <= 0.0 and high <= 0.0:
        return 0.0
    difference = high - low
    if abs(difference) <= 1e-9 * max(abs(low), abs(high)):
        return (0.5 * (low + high)) ** exponent
    if exponent == 1.0:  # the common case without powers: the trapezoid, or the wetted triangle
        if low >= 0.0 and high >= 0.0:
            return 0.5 * (low + high)
        positive = max(low, high)
        return 0.5 * positive * positive / (abs(low) + abs(high))
    return (max(high, 0.0) ** (exponent + 1.0) - max(low, 0.0) ** (exponent + 1.0)) / ((exponent + 1.0) * difference)


@numba.njit(cache=True)
def _row_on_piece(grid_m, step_fraction, row, k, following, u, middle) -> float:
    """d of ``row`` at u, on a piece of the cell whose midpoint ``middle`` says which side of a step it is."""
    left, right = grid_m[row, k], grid_m[row, following]
    phi = step_fraction[row, k]
    if phi == phi:
        return left if middle < phi else right
    return left + u * (right - left)


@numba.njit(cache=True)
def _piece_overlap(grid_m, step_fraction, row, blend, k, following, level_m, a, b, exponent) -> float:
    """Integral over the cell fraction [a, b] (no step inside) of max(0, level - d)^p (m^p x cell)."""
    if b <= a:
        return 0.0
    middle = 0.5 * (a + b)
    low_a = _row_on_piece(grid_m, step_fraction, row, k, following, a, middle)
    high_a = _row_on_piece(grid_m, step_fraction, row + 1, k, following, a, middle)
    low_b = _row_on_piece(grid_m, step_fraction, row, k, following, b, middle)
    high_b = _row_on_piece(grid_m, step_fraction, row + 1, k, following, b, middle)
    value_a = level_m - (low_a + blend * (high_a - low_a))
    value_b = level_m - (low_b + blend * (high_b - low_b))
    return (b - a) * _positive_power_mean(value_a, value_b, exponent)


@numba.njit(cache=True)
def mean_overlap_m(grid_m: np.ndarray, step_fraction: np.ndarray, around_step_rad: float, across_first_rad: float,
                   across_step_rad: float, around_low_rad: float, around_high_rad: float, across_rad: float,
                   level_m: float, exponent: float = 1.0) -> float:
    """Power mean of order p = ``exponent`` over θ in [low, high] (rad, low < high) of the overlap
    max(0, level - d(θ, ψ)) (m), (mean of overlap^p)^(1/p), exact for the interpolated field: the
    mean overlap of a strip whose rigid interference is ``level_m`` over a surface that falls away
    by d (p = 1), or the overlap whose p-th power is the strip's mean of overlap^p (a cell whose
    force goes as overlap^p, so a wall crossing it weighs the wetted part by its area)."""
    columns = grid_m.shape[1]
    row, blend = _rows(grid_m, across_first_rad, across_step_rad, across_rad)
    start, end = around_low_rad / around_step_rad, around_high_rad / around_step_rad
    total = 0.0
    position = start
    while position < end:
        k_unwrapped = int(math.floor(position))
        first, last = position - k_unwrapped, min(end - k_unwrapped, 1.0)
        k = k_unwrapped % columns
        following = (k + 1) % columns
        # cut the piece at the steps of both rows, so that d is linear on every sub-piece
        cut_a, cut_b = last, last
        phi = step_fraction[row, k]
        if phi == phi and first < phi < last:
            cut_a = phi
        phi = step_fraction[row + 1, k]
        if phi == phi and first < phi < last:
            cut_b = phi
        if cut_a > cut_b:
            cut_a, cut_b = cut_b, cut_a
        total += (_piece_overlap(grid_m, step_fraction, row, blend, k, following, level_m, first, cut_a, exponent)
                  + _piece_overlap(grid_m, step_fraction, row, blend, k, following, level_m, cut_a, cut_b, exponent)
                  + _piece_overlap(grid_m, step_fraction, row, blend, k, following, level_m, cut_b, last, exponent))
        if end - k_unwrapped <= 1.0:
            break
        position = float(k_unwrapped + 1)
    mean = total / (end - start)
    return mean if exponent == 1.0 else mean ** (1.0 / exponent)


@numba.njit(cache=True)
def deviation_many_m(grid_m, step_fraction, around_step_rad, across_first_rad, across_step_rad, around_rad, across_rad):
    out = np.empty(around_rad.size)
    for index in range(around_rad.size):
        out[index] = deviation_at_m(grid_m, step_fraction, around_step_rad, across_first_rad, across_step_rad,
                                    around_rad[index], across_rad[index])
    return out


def rough_cell_prefix(grid_m: np.ndarray, step_fraction: np.ndarray) -> np.ndarray:
    """(columns + 1,) running count of the cells (k, k+1) that are not flat nominal torus (d != 0 at
    either end in any row, or a wall): ``is_nominal`` answers for any θ range in O(1)."""
    nonzero = np.any(grid_m != 0.0, axis=0)
    rough = nonzero | np.roll(nonzero, -1) | np.any(np.isfinite(step_fraction), axis=0)
    return np.concatenate(([0], np.cumsum(rough))).astype(np.int64)


@numba.njit(cache=True)
def is_nominal(prefix: np.ndarray, around_step_rad: float, around_low_rad: float, around_high_rad: float) -> bool:
    """True if d = 0 for every ψ over θ in [low, high] (rad, low < high, less than a turn)."""
    columns = prefix.size - 1
    first = int(math.floor(around_low_rad / around_step_rad))
    last = int(math.floor(around_high_rad / around_step_rad))
    if last - first >= columns:
        return prefix[columns] == 0
    first_wrapped, last_wrapped = first % columns, last % columns
    if first_wrapped <= last_wrapped:
        return prefix[last_wrapped + 1] - prefix[first_wrapped] == 0
    return prefix[columns] - prefix[first_wrapped] + prefix[last_wrapped + 1] == 0


@numba.njit(cache=True)
def contact_rows(rows: int, across_first_rad: float, across_step_rad: float, stride: int, low_rad: float,
                 high_rad: float) -> tuple[int, int]:
    """The grid rows (first, last, inclusive, ``stride`` apart, in phase with the middle row) whose ψ lies
    in [low, high] (rad), clipped to the grid: a contact cut across the groove along the rows reads each
    row as it was ray cast, never a blend of two (which would widen a pit's side walls by a row)."""
    middle = (rows - 1) // 2
    first = middle + stride * int(math.ceil(((low_rad - across_first_rad) / across_step_rad - middle) / stride))
    last = middle + stride * int(math.floor(((high_rad - across_first_rad) / across_step_rad - middle) / stride))
    while first < 0:
        first += stride
    while last > rows - 1:
        last -= stride
    return first, last
