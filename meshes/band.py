"""The outer raceway across the contact width as a uniform triangle band, notches included.

Frame of ``cases``, metres. Rows run around the circumference at equal steps of the groove
angle ψ (z = r_g sin ψ); along each row the nodes are those of the profile (the same
angles and notch offsets at every row), so every notch edge is a straight mesh line across
the band and the band's row at z = 0 is the profile. Inside a notch the band follows its
radial walls and its bottom, d' outside the raceway surface at every z.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import trimesh

from cases import BearingGeometry, CaseError
from cases.defects import DefectShape, require_through
from meshes.circumference import circumference_nodes, notch_spans
from meshes.contact import outer_contact_semi_major_m
from meshes.grid import grid_triangles
from meshes.layout import GrooveRing, bearing_layout
from meshes.quality import TriangleQuality, triangle_quality
from meshes.solids import build_inner_ring, build_outer_ring

REFERENCE_BALL_LOAD_N = 100.0


@dataclass(frozen=True)
class RacewayBand:
    """The band mesh (normals toward the balls, i.e. toward the axis) and its computed figures.

    ``torus_deviation_max_m`` / ``_rms_m``: distance of the flat triangles from the ideal groove
    torus, sampled at centroids and edge midpoints of every triangle off the notches.
    ``notch_columns[i]`` are the column indices (within a row) of notch i's four corners.
    """

    mesh: trimesh.Trimesh
    edge_m: float
    half_width_m: float
    rows: int
    columns: int
    quality: TriangleQuality
    torus_deviation_max_m: float
    torus_deviation_rms_m: float
    notch_columns: np.ndarray


def checked_band_half_width_m(geometry: BearingGeometry, half_width_m: float | None, part: str = "outer") -> float:
    """The band's half-width across the groove (m): the given one, refused outside the ``part`` ring's
    groove, or by default the Hertz semi-major axis at REFERENCE_BALL_LOAD_N."""
    groove_half_width_m = getattr(bearing_layout(geometry), part).groove_half_width_m
    if half_width_m is None:
        half_width_m = outer_contact_semi_major_m(geometry, REFERENCE_BALL_LOAD_N)
    if not 0.0 < half_width_m < groove_half_width_m:
        raise CaseError(
            f"band half_width_mm: {half_width_m * 1e3:g} is outside the allowed range "
            f"(0, {groove_half_width_m * 1e3:.4g}) (within the groove)"
        )
    return half_width_m


def _torus_deviation(ring: GrooveRing, points: np.ndarray) -> np.ndarray:
    rho = np.hypot(points[..., 0], points[..., 1])
    return np.abs(np.hypot(rho - ring.groove_centre_radius_m, points[..., 2]) - ring.groove_radius_m)


def outer_raceway_band(
    geometry: BearingGeometry,
    defects: Sequence[DefectShape],
    edge_m: float = 20e-6,
    half_width_m: float | None = None,
) -> RacewayBand:
    """Build the band ±``half_width_m`` axially about z = 0 with edges close to ``edge_m``.

    By default the half-width is the Hertz semi-major axis of the outer contact at
    REFERENCE_BALL_LOAD_N = 100 N, about twice the largest ball load of the paper's 6205
    under 100 N radial load (Stribeck: 4.37 F_r / Z = 49 N), so the whole contact ellipse
    stays on the band with margin. Quads are split into right triangles (min angle ~45 deg). The
    height field passes its own half-width, sized from its case's load
    (``meshes.heightfield.field_half_width_m``).
    """
    ring = bearing_layout(geometry).outer
    require_through(defects, "the triangle band (every row the same profile)", "use meshes.ring_rolling_surface")
    half_width_m = checked_band_half_width_m(geometry, half_width_m)
    nodes = circumference_nodes(ring.raceway_radius_m, notch_spans(geometry, defects), edge_m)
    psi_max = math.asin(half_width_m / ring.groove_radius_m)
    steps = max(1, math.ceil(ring.groove_radius_m * psi_max / edge_m))
    psi = np.linspace(-psi_max, psi_max, 2 * steps + 1)
    row_radius = ring.groove_centre_radius_m + ring.groove_radius_m * np.cos(psi)
    rho = row_radius[:, None] + nodes.offsets_m[None, :]
    z = np.broadcast_to((ring.groove_radius_m * np.sin(psi))[:, None], rho.shape)
    vertices = np.stack((rho * np.cos(nodes.angles_rad), rho * np.sin(nodes.angles_rad), z), axis=-1).reshape(-1, 3)
    faces = grid_triangles(psi.size, nodes.angles_rad.size, wrap_rows=False)
    on_raceway = (nodes.offsets_m == 0.0)[faces % nodes.angles_rad.size].all(axis=1)
    corners = vertices[faces[on_raceway]]
    samples = np.concatenate((corners.mean(axis=1, keepdims=True), 0.5 * (corners + np.roll(corners, -1, axis=1))), axis=1)
    deviation = _torus_deviation(ring, samples)
    return RacewayBand(
        mesh=trimesh.Trimesh(vertices, faces, process=False),
        edge_m=edge_m,
        half_width_m=half_width_m,
        rows=psi.size,
        columns=nodes.angles_rad.size,
        quality=triangle_quality(vertices, faces),
        torus_deviation_max_m=float(deviation.max()),
        torus_deviation_rms_m=float(np.sqrt(np.mean(deviation**2))),
        notch_columns=nodes.corners,
    )


def ring_rolling_surface(
    geometry: BearingGeometry,
    defects: Sequence[DefectShape],
    half_width_m: float | None = None,
    chord_tolerance_m: float = 1e-6,
    part: str = "outer",
) -> trimesh.Trimesh:
    """The outer (or, ``part = "inner"``, the inner) ring's rolling surface within ±``half_width_m`` of
    z = 0, every defect shape of that part cut in.

    An open surface (normals toward the balls): ``build_outer_ring`` (``build_inner_ring``) intersected
    (manifold3d) with the slab |z| <= half_width_m, less the slab's faces and the ring's back (bore): the raceway, and
    the walls and bottoms of the notches and pits it holds,
    for readers (e.g. a height field) of defects the uniform band cannot draw. Default half-width
    as for the band (the Hertz semi-major axis at REFERENCE_BALL_LOAD_N).
    """
    ring = getattr(bearing_layout(geometry), part)
    half_width_m = checked_band_half_width_m(geometry, half_width_m, part)
    size = 4.0 * max(ring.back_radius_m, ring.raceway_radius_m)
    slab = trimesh.creation.box(extents=(size, size, 2.0 * half_width_m))
    builder = build_outer_ring if part == "outer" else build_inner_ring
    solid = trimesh.boolean.intersection([builder(geometry, defects, chord_tolerance_m), slab], engine="manifold")
    centres = solid.triangles_center
    on_cut = np.abs(np.abs(centres[:, 2]) - half_width_m) < 1e-9  # manifold3d rounds the cut to ~1e-12 m
    rolling = ring.sign * (np.hypot(centres[:, 0], centres[:, 1]) - 0.5 * (ring.raceway_radius_m + ring.back_radius_m)) < 0.0
    return solid.submesh([np.nonzero(rolling & ~on_cut)[0]], append=True)
