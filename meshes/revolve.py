"""Solids of revolution about the z axis from (r, z) cross-sections, at chosen angles.

trimesh's own revolve spaces its angles evenly; these take the angle nodes explicitly so
that notch edges can be mesh lines. Cross-sections are in metres; the output is outward
wound (counterclockwise sections in the (r, z) plane, r to the right, z up).
"""

from __future__ import annotations

import numpy as np
import trimesh

from meshes.grid import grid_triangles


def _polygon_area(section: np.ndarray) -> float:
    r, z = section[:, 0], section[:, 1]
    return 0.5 * float(np.sum(r * np.roll(z, -1) - np.roll(r, -1) * z))


def _sweep_vertices(section: np.ndarray, angles_rad: np.ndarray) -> np.ndarray:
    """Row-major (angle, section node) vertices."""
    cos, sin = np.cos(angles_rad)[:, None], np.sin(angles_rad)[:, None]
    r, z = section[None, :, 0], section[None, :, 1]
    return np.stack((r * cos, r * sin, np.broadcast_to(z, (angles_rad.size, section.shape[0]))), axis=-1).reshape(-1, 3)


def revolve_ring(section: np.ndarray, angles_rad: np.ndarray) -> trimesh.Trimesh:
    """A closed ring: the polygon ``section`` (m, 2) swept through the full turn at ``angles_rad``."""
    section = section if _polygon_area(section) > 0 else section[::-1]
    faces = grid_triangles(angles_rad.size, section.shape[0], wrap_rows=True)
    return trimesh.Trimesh(_sweep_vertices(section, angles_rad), faces, process=False)


def revolve_wedge(outer_chain: np.ndarray, inner_chain: np.ndarray, angles_rad: np.ndarray) -> trimesh.Trimesh:
    """A closed wedge between angles_rad[0] and angles_rad[-1] of the section between two chains.

    ``outer_chain`` and ``inner_chain`` (m, 2) are (r, z) points at the same ascending z, the
    outer at larger r; the flat end caps are triangulated as strips between paired points.
    """
    section = np.concatenate((outer_chain, inner_chain[::-1]))
    points = section.shape[0]
    rows = angles_rad.size
    faces = [grid_triangles(rows, points, wrap_rows=False)]
    pairs = outer_chain.shape[0]
    k = np.arange(pairs - 1)
    outer_k, outer_next = k, k + 1
    inner_k, inner_next = points - 1 - k, points - 2 - k
    start_cap = np.concatenate(
        (np.column_stack((outer_k, outer_next, inner_next)), np.column_stack((outer_k, inner_next, inner_k)))
    )
    faces.append(start_cap)
    faces.append(start_cap[:, ::-1] + (rows - 1) * points)
    return trimesh.Trimesh(_sweep_vertices(section, angles_rad), np.concatenate(faces), process=False)


def prism(footprint: np.ndarray, angle_rad: float, inner_radius_m: float, outer_radius_m: float) -> trimesh.Trimesh:
    """A closed prism along the radial line at ``angle_rad`` from ``inner_radius_m`` to ``outer_radius_m``.

    ``footprint`` (m, 2) is a convex polygon, counterclockwise, in (t, z): t along the tangent
    (the direction of increasing angle), z along the bearing axis; the prism's cross-section
    perpendicular to the radial line is that polygon at every radius.
    """
    radial = np.array([np.cos(angle_rad), np.sin(angle_rad), 0.0])
    tangent = np.array([-radial[1], radial[0], 0.0])
    axis = np.array([0.0, 0.0, 1.0])
    base = footprint[:, :1] * tangent + footprint[:, 1:] * axis
    vertices = np.concatenate((base + inner_radius_m * radial, base + outer_radius_m * radial))
    n = footprint.shape[0]
    k = np.arange(n)
    following = (k + 1) % n
    sides = np.concatenate((np.column_stack((k, following, following + n)), np.column_stack((k, following + n, k + n))))
    fan = np.column_stack((np.zeros(n - 2, dtype=int), np.arange(1, n - 1), np.arange(2, n)))
    faces = np.concatenate((sides, fan[:, ::-1], fan + n))
    mesh = trimesh.Trimesh(vertices, faces, process=False)
    if mesh.volume < 0.0:
        mesh.invert()
    return mesh
