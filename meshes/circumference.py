"""The defective outer raceway along its circumference, as nodes (angle, radial offset).

Shared by the profile polyline, the triangle band and the solid ring so that all three put
the defect edges on the same angles. Frame of ``cases``: angles from +x, positive in the
direction of cage rotation (counterclockwise seen from +z). The edges and depths come from the
defect shapes of ``cases.defects`` (``edges_rad``: a notch of (θ_s, 2 b_c, d') spans
θ_s ± arcsin(b_c / R_o), Li et al. eq. 6); a span has radial walls and its bottom lies d'
radially outside the raceway. Offsets are metres outward from the raceway surface (0 on the
raceway, d' on a defect bottom).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from cases import BearingGeometry
from cases.defects import DefectShape, validate_defects


@dataclass(frozen=True)
class NotchSpan:
    """One defect on the circumference: entry and exit edge angles (rad, entry < exit), depth (m)."""

    defect_index: int
    entry_rad: float
    exit_rad: float
    depth_m: float


@dataclass(frozen=True)
class CircumferenceNodes:
    """A closed loop of nodes counterclockwise; node n-1 connects back to node 0.

    ``corners[i]`` holds the node indices of notch i's raceway entry edge, its bottom entry
    corner, its bottom exit corner and its raceway exit edge; ``defect_indices[i]`` says which
    defect of the input it is (notches are ordered by angle).
    """

    angles_rad: np.ndarray
    offsets_m: np.ndarray
    corners: np.ndarray
    defect_indices: tuple[int, ...]


def notch_spans(
    geometry: BearingGeometry, defects: Sequence[DefectShape], z_m: float | None = 0.0
) -> list[NotchSpan]:
    """Validated spans sorted counterclockwise, the first entry edge in [-π, π).

    ``z_m``: the axial position of the section (defects not reaching it are left out); None: each
    defect at its widest (``half_width_m``), whatever its axial extent.
    """
    validate_defects(defects, geometry)
    radius = geometry.outer_raceway_radius_m
    spans = []
    for index, defect in enumerate(defects):
        if z_m is not None and defect.path_half_width_m(z_m) == 0.0:
            continue
        entry, exit_ = defect.edges_rad(radius, z_m)
        spans.append(NotchSpan(index, entry, exit_, defect.depth_m))
    spans.sort(key=lambda s: s.entry_rad)
    return spans


def circumference_nodes(
    radius_m: float,
    spans: Sequence[NotchSpan],
    segment_m: float,
    rounding: Callable[[float], int] = round,
) -> CircumferenceNodes:
    """Nodes at ``segment_m`` spacing, each stretch divided evenly so the notch edges are nodes.

    Raceway arcs use their length at ``radius_m``, notch bottoms at ``radius_m`` + depth, walls
    their depth. ``rounding`` turns length / segment_m into a count: ``round`` for segments as
    close to ``segment_m`` as possible, ``math.ceil`` for segments no longer than it.
    """

    def pieces(length_m: float) -> int:
        return max(1, int(rounding(length_m / segment_m)))

    if not spans:
        count = max(3, pieces(2.0 * math.pi * radius_m))
        angles = np.linspace(0.0, 2.0 * math.pi, count, endpoint=False)
        return CircumferenceNodes(angles, np.zeros(count), np.zeros((0, 4), dtype=int), ())
    angles: list[np.ndarray] = []
    offsets: list[np.ndarray] = []
    corners = []
    start = 0
    for position, span in enumerate(spans):
        wall = np.linspace(0.0, span.depth_m, pieces(span.depth_m) + 1)
        bottom_count = pieces((radius_m + span.depth_m) * (span.exit_rad - span.entry_rad))
        bottom = np.linspace(span.entry_rad, span.exit_rad, bottom_count + 1)[1:-1]
        following = spans[(position + 1) % len(spans)].entry_rad + (
            2.0 * math.pi if position + 1 == len(spans) else 0.0
        )
        arc_count = pieces(radius_m * (following - span.exit_rad))
        arc = np.linspace(span.exit_rad, following, arc_count + 1)[1:-1]
        angle_parts = [np.full(wall.size, span.entry_rad), bottom, np.full(wall.size, span.exit_rad), arc]
        offset_parts = [wall, np.full(bottom.size, span.depth_m), wall[::-1], np.zeros(arc.size)]
        angles.extend(angle_parts)
        offsets.extend(offset_parts)
        entry_bottom = start + wall.size - 1
        exit_bottom = entry_bottom + bottom.size + 1
        corners.append((start, entry_bottom, exit_bottom, exit_bottom + wall.size - 1))
        start += sum(piece.size for piece in angle_parts)
    return CircumferenceNodes(
        np.concatenate(angles),
        np.concatenate(offsets),
        np.asarray(corners, dtype=int),
        tuple(span.defect_index for span in spans),
    )
