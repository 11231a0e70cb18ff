"""The outer raceway as ObjectContactCurveCircles sees it: segments, arcs and the penalty law.

Frame of ``cases`` (metres, angles from +x, positive in the direction of cage rotation,
counterclockwise seen from +z). The segments come from ``meshes.outer_raceway_profile``, so the
defect response comes from the notched geometry itself.

Penalty law of contactModel 0 (measured by the press test, see ``multibody.calibration``): a
linear penalty k_c per unit length summed over the overlap lens of a ball of radius r in a
concave raceway of radius R gives F = k_c (A δ^1.5 + h δ), with A = (4/3) sqrt(2 / c),
c = 1/r - 1/R and h the segment length (one extra segment at full penetration).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from cases import BearingGeometry, Defect
from meshes import outer_raceway_profile

ARC_MARGIN_RAD = math.radians(1.0)
"""Arcs within this angle of a ball centre are active; the contact lens and a notch's corners
lie within 0.4 deg of the ball for the 6205, and a ball moves 0.04 deg per step."""


def lens_constant_m05(geometry: BearingGeometry) -> float:
    """A = (4/3) sqrt(2 / c) (m^0.5), c = 1/r - 1/R_o the gap curvature of the ball in the raceway."""
    curvature = 1.0 / geometry.ball_radius_m - 1.0 / geometry.outer_raceway_radius_m
    return 4.0 / 3.0 * math.sqrt(2.0 / curvature)


def penalty_force_n(geometry: BearingGeometry, penalty_n_m2: float, segment_m: float, deflection_m: np.ndarray) -> np.ndarray:
    """F = k_c (A δ^1.5 + h δ) (N) of one ball pressed δ (m) into the unnotched polyline."""
    deflection = np.clip(np.asarray(deflection_m, dtype=float), 0.0, None)
    return penalty_n_m2 * (lens_constant_m05(geometry) * deflection**1.5 + segment_m * deflection)


def calibrated_penalty_n_m2(
    geometry: BearingGeometry, outer_constant_n_m15: float, segment_m: float, loads_n: tuple[float, float]
) -> float:
    """k_c (N/m^2) for which F / (K_o δ^1.5) is centred (minimax) on the ball-load range ``loads_n``.

    With ρ(Q) = 1 + h / (A sqrt(δ(Q))), δ(Q) = (Q / K_o)^(2/3), the ratio F / (K_o δ^1.5) is
    k_c A ρ / K_o, monotonic in Q, so k_c = 2 K_o / (A (ρ(Q_lo) + ρ(Q_hi))).
    """
    area = lens_constant_m05(geometry)

    def excess(load_n: float) -> float:
        return 1.0 + segment_m / (area * math.sqrt((load_n / outer_constant_n_m15) ** (2.0 / 3.0)))

    return 2.0 * outer_constant_n_m15 / (area * (excess(loads_n[0]) + excess(loads_n[1])))


@dataclass(frozen=True)
class RacewaySegments:
    """Segments [p0x, p0y, p1x, p1y] (m) of the closed polyline, clockwise (the balls on the right
    of p0 -> p1, as ObjectContactCurveCircles requires), and the arc each belongs to."""

    segments_m: np.ndarray
    arc_index: np.ndarray
    arc_count: int

    def arc(self, index: int) -> np.ndarray:
        return self.segments_m[self.arc_index == index]

    def arcs_near(self, angle_rad: float) -> frozenset[int]:
        """Arcs holding any part of [angle - margin, angle + margin]."""
        width = 2.0 * math.pi / self.arc_count
        first = math.floor((angle_rad - ARC_MARGIN_RAD) / width) % self.arc_count
        last = math.floor((angle_rad + ARC_MARGIN_RAD) / width) % self.arc_count
        return frozenset((first, last))


def raceway_segments(
    geometry: BearingGeometry, defects: Sequence[Defect], segment_m: float, arc_count: int
) -> RacewaySegments:
    """The notched profile of ``meshes`` as clockwise segments, split by midpoint angle into arcs."""
    points = outer_raceway_profile(geometry, defects, segment_m).points_m[::-1]
    segments = np.hstack((points, np.roll(points, -1, axis=0)))
    middle = 0.5 * (segments[:, :2] + segments[:, 2:])
    angle = np.mod(np.arctan2(middle[:, 1], middle[:, 0]), 2.0 * math.pi)
    arc_index = np.minimum((angle / (2.0 * math.pi / arc_count)).astype(int), arc_count - 1)
    return RacewaySegments(np.ascontiguousarray(segments), arc_index, arc_count)
