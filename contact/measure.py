"""Contact size measured from a pressure field: half-lengths through the pressure peak.

Along the grid line through the peak, the pressed run is the unbroken stretch of cells with
p > 0 around it. Near a smooth contact edge p ∝ √(distance to the edge), so p² is linear
there: each end of the run is placed where the straight line through p² of its two outermost
cells reaches zero (sub-cell accuracy; it assumes only a square-root edge, not an ellipse).
"""

from __future__ import annotations

import numpy as np

from contact.grid import ContactGrid


def _run_end_m(coordinates_m: np.ndarray, squared: np.ndarray, inner: int, outer: int) -> float:
    """Where p² extrapolated from cells ``inner`` -> ``outer`` (outermost pressed) reaches zero."""
    slope = squared[outer] - squared[inner]
    if slope >= 0.0:  # not decreasing outwards: the run ends at the cell boundary
        return coordinates_m[outer] + 0.5 * (coordinates_m[outer] - coordinates_m[inner])
    return coordinates_m[outer] + (coordinates_m[outer] - coordinates_m[inner]) * squared[outer] / -slope


def pressed_half_length_m(coordinates_m: np.ndarray, pressure_pa: np.ndarray, peak: int) -> float:
    """Half the length of the pressed run through cell ``peak`` of a line of pressures."""
    pressed = pressure_pa > 0.0
    if not pressed[peak]:
        return 0.0
    low = peak
    while low > 0 and pressed[low - 1]:
        low -= 1
    high = peak
    while high < pressure_pa.size - 1 and pressed[high + 1]:
        high += 1
    step = coordinates_m[1] - coordinates_m[0]
    if high - low < 2:
        return 0.5 * step * (high - low + 1)
    squared = pressure_pa**2
    start = _run_end_m(coordinates_m, squared, low + 1, low)
    end = _run_end_m(coordinates_m, squared, high - 1, high)
    return 0.5 * (end - start)


def contact_semi_axes_m(grid: ContactGrid, pressure_pa: np.ndarray) -> tuple[float, float]:
    """(half-length along x, half-length along y) of the pressed region through the peak (m)."""
    if not (pressure_pa > 0.0).any():
        return 0.0, 0.0
    i, j = np.unravel_index(np.argmax(pressure_pa), pressure_pa.shape)
    return (
        pressed_half_length_m(grid.rolling_m, pressure_pa[:, j], int(i)),
        pressed_half_length_m(grid.axial_m, pressure_pa[i, :], int(j)),
    )
