"""Shape figures of a triangle mesh: how far it is from zero-area and sliver triangles."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class TriangleQuality:
    """Worst and typical triangle shapes: edge lengths in metres, angles in degrees.

    ``max_edge_ratio`` is the largest longest/shortest edge ratio of any one triangle.
    """

    count: int
    min_edge_m: float
    max_edge_m: float
    max_edge_ratio: float
    min_angle_deg: float
    min_area_m2: float


def triangle_quality(vertices: np.ndarray, faces: np.ndarray) -> TriangleQuality:
    """Compute the figures with numpy over all triangles at once."""
    corners = vertices[faces]
    edges = np.roll(corners, -1, axis=1) - corners
    lengths = np.linalg.norm(edges, axis=2)
    unit = edges / lengths[:, :, None]
    cosines = -np.einsum("ijk,ijk->ij", unit, np.roll(unit, 1, axis=1))
    angles = np.degrees(np.arccos(np.clip(cosines, -1.0, 1.0)))
    areas = 0.5 * np.linalg.norm(np.cross(edges[:, 0], edges[:, 1]), axis=1)
    return TriangleQuality(
        count=len(faces),
        min_edge_m=float(lengths.min()),
        max_edge_m=float(lengths.max()),
        max_edge_ratio=float((lengths.max(axis=1) / lengths.min(axis=1)).max()),
        min_angle_deg=float(angles.min()),
        min_area_m2=float(areas.min()),
    )
