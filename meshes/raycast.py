"""Rays from the groove-centre circle of a torus onto a triangle mesh (numba, one thread).

Frame of ``cases`` (metres, z the bearing axis). A ray at (θ, ψ) starts on the groove-centre
circle of radius R_c at angle θ around z and runs along the torus normal (s cos ψ cos θ,
s cos ψ sin θ, sin ψ), s = ``side`` (+1 outward, the outer ring's groove; -1 inward, the inner ring's);
ψ is the angle across the groove seen from the groove centre (0 in the plane z = 0, positive toward +z).
The triangles are binned on a (θ, ψ) grid of cells so that a
ray tests only the few triangles whose angular box covers it. Möller-Trumbore intersection.
"""

from __future__ import annotations

import math

import numba
import numpy as np

NO_HIT = math.inf
"""Distance returned for a ray that meets no triangle."""


def triangle_angle_boxes(vertices_m: np.ndarray, faces: np.ndarray, centre_radius_m: float, side: int = 1) -> np.ndarray:
    """(faces, 4) [θ_low, θ_high, ψ_low, ψ_high] (rad) of each triangle seen from the groove centre;
    θ is unwrapped per triangle (θ_low in [-π, π), θ_high - θ_low < π)."""
    theta = np.arctan2(vertices_m[:, 1], vertices_m[:, 0])
    rho = np.hypot(vertices_m[:, 0], vertices_m[:, 1])
    psi = np.arctan2(vertices_m[:, 2], side * (rho - centre_radius_m))
    corners_theta = theta[faces]
    reference = corners_theta[:, :1]
    corners_theta = reference + np.remainder(corners_theta - reference + math.pi, 2.0 * math.pi) - math.pi
    low, high = corners_theta.min(axis=1), corners_theta.max(axis=1)
    shift = 2.0 * math.pi * np.floor((low + math.pi) / (2.0 * math.pi))
    corners_psi = psi[faces]
    return np.column_stack((low - shift, high - shift, corners_psi.min(axis=1), corners_psi.max(axis=1)))


@numba.njit(cache=True)
def _bin_triangles(boxes: np.ndarray, theta_cells: int, psi_low: float, psi_cell: float, psi_cells: int):
    """CSR lists (start per cell, triangle ids) of the triangles overlapping each (ψ, θ) cell."""
    theta_cell = 2.0 * math.pi / theta_cells
    counts = np.zeros(theta_cells * psi_cells + 1, np.int64)
    for pass_number in range(2):
        if pass_number == 1:
            for cell in range(1, counts.size):
                counts[cell] += counts[cell - 1]
            members = np.empty(counts[-1], np.int64)
            fill = counts.copy()
        for face in range(boxes.shape[0]):
            first_theta = int(math.floor((boxes[face, 0] + math.pi) / theta_cell))
            last_theta = int(math.floor((boxes[face, 1] + math.pi) / theta_cell))
            first_psi = max(0, int(math.floor((boxes[face, 2] - psi_low) / psi_cell)))
            last_psi = min(psi_cells - 1, int(math.floor((boxes[face, 3] - psi_low) / psi_cell)))
            for unwrapped in range(first_theta, last_theta + 1):
                column = unwrapped % theta_cells
                for row in range(first_psi, last_psi + 1):
                    cell = row * theta_cells + column
                    if pass_number == 0:
                        counts[cell + 1] += 1
                    else:
                        members[fill[cell]] = face
                        fill[cell] += 1
    return counts, members


@numba.njit(cache=True)
def _ray_distance(ox, oy, oz, dx, dy, dz, triangles, candidates) -> float:
    """Nearest positive distance from (ox, oy, oz) along the unit (dx, dy, dz) to any candidate
    triangle (Möller-Trumbore, scalar arithmetic: no temporary arrays)."""
    best = NO_HIT
    for face in candidates:
        ax, ay, az = triangles[face, 0, 0], triangles[face, 0, 1], triangles[face, 0, 2]
        e1x, e1y, e1z = triangles[face, 1, 0] - ax, triangles[face, 1, 1] - ay, triangles[face, 1, 2] - az
        e2x, e2y, e2z = triangles[face, 2, 0] - ax, triangles[face, 2, 1] - ay, triangles[face, 2, 2] - az
        px, py, pz = dy * e2z - dz * e2y, dz * e2x - dx * e2z, dx * e2y - dy * e2x
        determinant = e1x * px + e1y * py + e1z * pz
        if abs(determinant) < 1e-30:
            continue
        inverse = 1.0 / determinant
        sx, sy, sz = ox - ax, oy - ay, oz - az
        u = (sx * px + sy * py + sz * pz) * inverse
        if u < -1e-12 or u > 1.0 + 1e-12:
            continue
        qx, qy, qz = sy * e1z - sz * e1y, sz * e1x - sx * e1z, sx * e1y - sy * e1x
        v = (dx * qx + dy * qy + dz * qz) * inverse
        if v < -1e-12 or u + v > 1.0 + 1e-12:
            continue
        distance = (e2x * qx + e2y * qy + e2z * qz) * inverse
        if 0.0 < distance < best:
            best = distance
    return best


@numba.njit(cache=True)
def _cast_one(triangles, counts, members, theta_cells, psi_low, psi_cell, psi_cells, centre_radius_m, side,
              theta, psi) -> float:
    theta_cell = 2.0 * math.pi / theta_cells
    wrapped = (theta + math.pi) % (2.0 * math.pi) - math.pi
    column = min(theta_cells - 1, int(math.floor((wrapped + math.pi) / theta_cell)))
    row = min(psi_cells - 1, max(0, int(math.floor((psi - psi_low) / psi_cell))))
    cell = row * theta_cells + column
    cos_t, sin_t = math.cos(theta), math.sin(theta)
    return _ray_distance(centre_radius_m * cos_t, centre_radius_m * sin_t, 0.0, side * math.cos(psi) * cos_t,
                         side * math.cos(psi) * sin_t, math.sin(psi), triangles, members[counts[cell]:counts[cell + 1]])


@numba.njit(cache=True)
def _cast_grid(triangles, counts, members, theta_cells, psi_low, psi_cell, psi_cells, centre_radius_m, side,
               around_rad, across_rad) -> np.ndarray:
    distance = np.empty((across_rad.size, around_rad.size))
    for k in range(around_rad.size):
        for j in range(across_rad.size):
            distance[j, k] = _cast_one(triangles, counts, members, theta_cells, psi_low, psi_cell, psi_cells,
                                       centre_radius_m, side, around_rad[k], across_rad[j])
    return distance


@numba.njit(cache=True)
def _cast_pairs(triangles, counts, members, theta_cells, psi_low, psi_cell, psi_cells, centre_radius_m, side,
                around_rad, across_rad) -> np.ndarray:
    distance = np.empty(around_rad.size)
    for index in range(around_rad.size):
        distance[index] = _cast_one(triangles, counts, members, theta_cells, psi_low, psi_cell, psi_cells,
                                    centre_radius_m, side, around_rad[index], across_rad[index])
    return distance


class GrooveRayCaster:
    """Rays from the groove-centre circle (radius ``centre_radius_m``) onto a triangle mesh, outward
    (``side`` +1) or inward (-1) across the groove.

    ``cell_around_rad`` and ``cell_across_rad`` are the bin sizes in θ and ψ: any values give the
    same distances, they only set the cost (about a triangle's angular size is best). Rays with
    |ψ| beyond the mesh's ψ range are binned at its edge.
    """

    def __init__(self, vertices_m: np.ndarray, faces: np.ndarray, centre_radius_m: float,
                 cell_around_rad: float, cell_across_rad: float, side: int = 1) -> None:
        vertices = np.ascontiguousarray(vertices_m, dtype=float)
        boxes = triangle_angle_boxes(vertices, faces, centre_radius_m, side)
        psi_low, psi_high = float(boxes[:, 2].min()), float(boxes[:, 3].max())
        theta_cells = max(1, int(round(2.0 * math.pi / cell_around_rad)))
        psi_cells = max(1, int(math.ceil((psi_high - psi_low) / cell_across_rad)))
        psi_cell = (psi_high - psi_low) / psi_cells * (1.0 + 1e-12)
        counts, members = _bin_triangles(boxes, theta_cells, psi_low, psi_cell, psi_cells)
        self._arguments = (np.ascontiguousarray(vertices[faces]), counts, members, theta_cells, psi_low, psi_cell,
                           psi_cells, float(centre_radius_m), float(side))

    def grid(self, around_rad: np.ndarray, across_rad: np.ndarray) -> np.ndarray:
        """(across, around) distances (m) along the torus normal at every (ψ_j, θ_k); ``NO_HIT`` for a miss."""
        return _cast_grid(*self._arguments, np.ascontiguousarray(around_rad, dtype=float),
                          np.ascontiguousarray(across_rad, dtype=float))

    def rays(self, around_rad: np.ndarray, across_rad: np.ndarray) -> np.ndarray:
        """Distances (m) of the rays (θ_i, ψ_i), paired element by element."""
        return _cast_pairs(*self._arguments, np.ascontiguousarray(around_rad, dtype=float),
                           np.ascontiguousarray(across_rad, dtype=float))


def cast_from_groove_centre(vertices_m: np.ndarray, faces: np.ndarray, centre_radius_m: float,
                            around_rad: np.ndarray, across_rad: np.ndarray, cell_around_rad: float,
                            cell_across_rad: float) -> np.ndarray:
    """(across, around) distances (m) from the groove-centre circle to the mesh along the torus normal
    at every (ψ = across_rad[j], θ = around_rad[k]); ``NO_HIT`` where a ray meets nothing."""
    caster = GrooveRayCaster(vertices_m, faces, centre_radius_m, cell_around_rad, cell_across_rad)
    return caster.grid(around_rad, across_rad)
