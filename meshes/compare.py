"""Distances between closed polylines, for checking a profile against a plane section (metres)."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

NEAREST_VERTICES = 8


def distance_to_polyline(points: np.ndarray, polyline: np.ndarray) -> np.ndarray:
    """Distance of each point (m, 2) to the closed polyline (n, 2).

    Exact for the segments next to each point's nearest polyline vertices, which contain the
    nearest segment whenever the point lies near the polyline (the case checked here).
    """
    count = len(polyline)
    _, nearest = cKDTree(polyline).query(points, k=min(NEAREST_VERTICES, count))
    starts = np.concatenate((nearest, (nearest - 1) % count), axis=1)
    a, b = polyline[starts], polyline[(starts + 1) % count]
    ab = b - a
    t = np.clip(np.einsum("ijk,ijk->ij", points[:, None] - a, ab) / np.einsum("ijk,ijk->ij", ab, ab), 0.0, 1.0)
    return np.linalg.norm(points[:, None] - (a + t[..., None] * ab), axis=2).min(axis=1)


def _vertices_and_midpoints(polyline: np.ndarray) -> np.ndarray:
    return np.concatenate((polyline, 0.5 * (polyline + np.roll(polyline, -1, axis=0))))


def polyline_distance_m(first: np.ndarray, second: np.ndarray) -> float:
    """Symmetric (Hausdorff-like) distance, sampling each polyline at vertices and segment midpoints."""
    return float(
        max(
            distance_to_polyline(_vertices_and_midpoints(first), second).max(),
            distance_to_polyline(_vertices_and_midpoints(second), first).max(),
        )
    )
