"""The outer raceway in the plane of the ball centres (z = 0), as a closed polyline.

Through-width notches appear with their full width; a pit or a partial-width notch appears as
its section by z = 0 (``DefectShape.edges_rad(R_o, 0.0)``) and is absent if it does not reach z = 0.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from cases import BearingGeometry
from cases.defects import DefectShape
from meshes.circumference import circumference_nodes, notch_spans


@dataclass(frozen=True)
class RacewayProfile:
    """Closed polyline of the outer raceway in the plane z = 0 (metres, frame of ``cases``).

    ``points_m`` (n, 2) runs counterclockwise; the last point connects back to the first.
    ``notch_corners[i]`` are the node indices of notch i's raceway entry edge, bottom entry
    corner, bottom exit corner and raceway exit edge; it belongs to
    ``defects[defect_indices[i]]``. ``radius_m`` is the raceway radius R_o.
    """

    points_m: np.ndarray
    segment_m: float
    radius_m: float
    notch_corners: np.ndarray
    defect_indices: tuple[int, ...]

    @property
    def segment_lengths_m(self) -> np.ndarray:
        """Length of each of the n segments, the closing one last."""
        return np.linalg.norm(np.roll(self.points_m, -1, axis=0) - self.points_m, axis=1)


def outer_raceway_profile(
    geometry: BearingGeometry, defects: Sequence[DefectShape], segment_m: float = 10e-6
) -> RacewayProfile:
    """Build the profile exactly: raceway arcs on R_o, radial notch walls, notch bottoms on R_o + d'.

    Every stretch (arc, wall, bottom) is split into equal segments as close to ``segment_m``
    as a whole number allows; the notch edges and bottom corners are nodes.
    """
    radius = geometry.outer_raceway_radius_m
    nodes = circumference_nodes(radius, notch_spans(geometry, defects, z_m=0.0), segment_m)
    radii = radius + nodes.offsets_m
    points = np.column_stack((radii * np.cos(nodes.angles_rad), radii * np.sin(nodes.angles_rad)))
    return RacewayProfile(points, segment_m, radius, nodes.corners, nodes.defect_indices)
