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
from functools import cached_property

import numpy as np

from cases import BearingGeometry
from cases.defects import DefectShape, require_through
from cases.hertz import hertz_deflection_m, outer_gap_curvature_per_m
from meshes import outer_raceway_profile

UNREACHABLE_SEGMENT_M = (0.0, 0.0, 1e-6, 0.0)
"""A 1 um segment at the bearing centre, a pitch radius away from every ball: it pads an arc to
the common length of the contact slots and never touches a ball."""


def lens_constant_m05(geometry: BearingGeometry) -> float:
    """A = (4/3) sqrt(2 / c) (m^0.5), c = 1/r - 1/R_o the gap curvature of the ball in the raceway."""
    curvature = outer_gap_curvature_per_m(geometry)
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
        return 1.0 + segment_m / (area * math.sqrt(hertz_deflection_m(load_n, outer_constant_n_m15)))

    return 2.0 * outer_constant_n_m15 / (area * (excess(loads_n[0]) + excess(loads_n[1])))


@dataclass(frozen=True)
class RacewaySegments:
    """Segments [p0x, p0y, p1x, p1y] (m) of the closed polyline, each clockwise (the balls on the
    right of p0 -> p1, as ObjectContactCurveCircles requires), ordered by midpoint angle from +x
    and grouped into arcs of ``segments_per_arc`` consecutive segments (the last one may be
    shorter); ``arc_start_rad`` is the midpoint angle of each arc's first segment (rad, in [0, 2 pi))."""

    segments_m: np.ndarray
    arc_start_rad: np.ndarray
    segments_per_arc: int

    @property
    def arc_count(self) -> int:
        return len(self.arc_start_rad)

    def arc(self, index: int) -> np.ndarray:
        return self.segments_m[index * self.segments_per_arc:(index + 1) * self.segments_per_arc]

    @cached_property
    def padded_arcs(self) -> tuple[np.ndarray, ...]:
        """Each arc's segments, the last arc padded with unreachable ones to ``segments_per_arc`` rows."""
        arcs = [self.arc(index) for index in range(self.arc_count)]
        padding = np.tile(UNREACHABLE_SEGMENT_M, (self.segments_per_arc - len(arcs[-1]), 1))
        arcs[-1] = np.vstack((arcs[-1], padding))
        return tuple(np.ascontiguousarray(rows) for rows in arcs)

    def arc_at(self, angle_rad: np.ndarray) -> np.ndarray:
        """The arc holding each angle (rad), counted on from arc 0 of the first turn (unwrapped:
        an angle one turn on is ``arc_count`` arcs on)."""
        turns = np.floor_divide(angle_rad, 2.0 * math.pi)
        within = angle_rad - 2.0 * math.pi * turns
        return np.searchsorted(self.arc_start_rad, within, side="right") - 1 + self.arc_count * turns.astype(int)

    def window(self, angle_rad: np.ndarray, margin_rad: float) -> tuple[np.ndarray, np.ndarray]:
        """First and last (unwrapped) arc numbers holding part of [angle - margin, angle + margin]."""
        angle = np.asarray(angle_rad, dtype=float)
        ends = self.arc_at(np.concatenate((np.ravel(angle) - margin_rad, np.ravel(angle) + margin_rad)))
        return ends[: angle.size].reshape(angle.shape), ends[angle.size:].reshape(angle.shape)

    def arcs_between(self, first: int, last: int) -> frozenset[int]:
        """The arc indices of the unwrapped arc numbers first..last (both included)."""
        return frozenset(arc % self.arc_count for arc in range(int(first), int(last) + 1))

    def arcs_near(self, angle_rad: float, margin_rad: float) -> frozenset[int]:
        """Arcs holding any part of [angle - margin, angle + margin] (rad)."""
        return self.arcs_between(*self.window(np.asarray(angle_rad), margin_rad))

    def slots_needed(self, margin_rad: float) -> int:
        """The most arcs a window of 2 x margin holds: the most is reached by a window that
        starts just before an arc's start (arcs around a notch span less angle: they hold its walls)."""
        starts = self.arc_start_rad - 1e-12
        return int(np.max(self.arc_at(starts + 2.0 * margin_rad) - self.arc_at(starts))) + 1


def raceway_segments(
    geometry: BearingGeometry, defects: Sequence[DefectShape], segment_m: float, arc_count: int
) -> RacewaySegments:
    """The notched profile of ``meshes`` as clockwise segments, split into about ``arc_count``
    arcs of equal segment count. The planar contact has no axial dimension: a pit or a
    partial-width notch is refused (one line naming the defect's key and ``--outer mesh3d``)."""
    require_through(defects, "the planar outer raceway (outer = 'planar')", "use --outer mesh3d")
    points = outer_raceway_profile(geometry, defects, segment_m).points_m[::-1]
    segments = np.hstack((points, np.roll(points, -1, axis=0)))
    middle = 0.5 * (segments[:, :2] + segments[:, 2:])
    angle = np.mod(np.arctan2(middle[:, 1], middle[:, 0]), 2.0 * math.pi)
    order = np.argsort(angle, kind="stable")
    per_arc = math.ceil(len(segments) / arc_count)
    return RacewaySegments(np.ascontiguousarray(segments[order]), angle[order][::per_arc].copy(), per_arc)
