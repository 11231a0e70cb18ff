"""Plane sections z = const of a trimesh, chained into closed polylines (metres)."""

from __future__ import annotations

import numpy as np
import trimesh
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

MERGE_DISTANCE_M = 1e-10


def _signed_area(loop: np.ndarray) -> float:
    x, y = loop[:, 0], loop[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _merged_endpoints(points: np.ndarray) -> np.ndarray:
    """A label per point; points closer than MERGE_DISTANCE_M share a label."""
    pairs = cKDTree(points).query_pairs(MERGE_DISTANCE_M, output_type="ndarray")
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(points),) * 2)
    return connected_components(graph, directed=False)[1]


def _walk_loops(edges: np.ndarray, positions: np.ndarray) -> list[np.ndarray]:
    neighbours: dict[int, list[int]] = {}
    for a, b in edges:
        neighbours.setdefault(int(a), []).append(int(b))
        neighbours.setdefault(int(b), []).append(int(a))
    if any(len(n) != 2 for n in neighbours.values()):
        raise ValueError("the section is not a set of closed loops (the mesh is open across the plane)")
    loops, seen = [], set()
    for start in neighbours:
        if start in seen:
            continue
        loop, previous, current = [start], None, start
        seen.add(start)
        while True:
            a, b = neighbours[current]
            following = b if a == previous else a
            if following == start:
                break
            loop.append(following)
            seen.add(following)
            previous, current = current, following
        loops.append(positions[loop])
    return loops


def section_loops(mesh: trimesh.Trimesh, z_m: float = 0.0) -> list[np.ndarray]:
    """Closed loops (k, 2) of x, y where the plane z = ``z_m`` cuts the mesh, each counterclockwise."""
    segments = trimesh.intersections.mesh_plane(mesh, [0.0, 0.0, 1.0], [0.0, 0.0, z_m])
    if len(segments) == 0:
        return []
    points = segments[:, :, :2].reshape(-1, 2)
    labels = _merged_endpoints(points)
    edges = labels.reshape(-1, 2)
    edges = np.unique(np.sort(edges[edges[:, 0] != edges[:, 1]], axis=1), axis=0)
    positions = np.zeros((labels.max() + 1, 2))
    positions[labels] = points
    loops = _walk_loops(edges, positions)
    return [loop if _signed_area(loop) > 0 else loop[::-1] for loop in loops]


def raceway_loop(mesh: trimesh.Trimesh, z_m: float = 0.0) -> np.ndarray:
    """The loop of the section nearest the axis: the outer ring's raceway (or the band itself)."""
    loops = section_loops(mesh, z_m)
    if not loops:
        raise ValueError(f"the plane z = {z_m:g} m does not cut the mesh")
    return min(loops, key=lambda loop: float(np.median(np.linalg.norm(loop, axis=1))))
