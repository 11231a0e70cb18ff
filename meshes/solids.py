"""The solid parts of the bearing: notched outer ring, inner ring, balls and cage.

Metres, frame of ``cases`` (z = bearing axis, z = 0 the ball-centre plane, angles from +x
counterclockwise seen from +z). Facets follow ``chord_tolerance_m``: no chord of a circle
of the model strays further than that from the circle. Notches are cut with manifold3d
(through trimesh) by wedges whose radial walls sit at the exact notch edge angles. The ring
has node lines EDGE_SAG_M-close either side of each edge (not on it: a wall plane through
ring edges makes manifold3d leave zero-area faces), so the edge vertices the cut creates lie
within EDGE_SAG_M of the raceway circle.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import trimesh

from cases import BearingGeometry, Defect
from meshes.checks import checked_solid
from meshes.circumference import CircumferenceNodes, NotchSpan, circumference_nodes, notch_spans
from meshes.layout import BearingLayout, GrooveRing, bearing_layout
from meshes.revolve import revolve_ring, revolve_wedge

BALL_SUBDIVISIONS = 4
EDGE_SAG_M = 1e-9


@dataclass(frozen=True)
class BearingSolids:
    """Every part as a checked, watertight trimesh (metres)."""

    outer_ring: trimesh.Trimesh
    inner_ring: trimesh.Trimesh
    balls: trimesh.Trimesh
    cage: trimesh.Trimesh

    def parts(self) -> dict[str, trimesh.Trimesh]:
        return {
            "outer_ring": self.outer_ring,
            "inner_ring": self.inner_ring,
            "balls": self.balls,
            "cage": self.cage,
        }


def _angle_step(radius_m: float, chord_tolerance_m: float) -> float:
    """Largest angle whose chord on ``radius_m`` stays within the tolerance of the arc."""
    return 2.0 * math.acos(1.0 - min(chord_tolerance_m / radius_m, 1.0))


def _even_angles(radius_m: float, chord_tolerance_m: float) -> np.ndarray:
    count = max(8, math.ceil(2.0 * math.pi / _angle_step(radius_m, chord_tolerance_m)))
    return np.linspace(0.0, 2.0 * math.pi, count, endpoint=False)


def _groove_angles(ring: GrooveRing, chord_tolerance_m: float) -> np.ndarray:
    """Symmetric nodes over the groove arc, ψ = 0 (the raceway's deepest point) included."""
    half = ring.groove_half_angle_rad
    pieces = max(1, math.ceil(half / _angle_step(ring.groove_radius_m, chord_tolerance_m)))
    return np.linspace(-half, half, 2 * pieces + 1)


def _rolling_surface(ring: GrooveRing, psi: np.ndarray, half_width_m: float) -> np.ndarray:
    """(r, z) points of the land, groove and land at ascending z, from -half_width to +half_width."""
    groove = np.column_stack(
        (ring.groove_centre_radius_m + ring.sign * ring.groove_radius_m * np.cos(psi), ring.groove_radius_m * np.sin(psi))
    )
    ends = np.array([[ring.land_radius_m, -half_width_m], [ring.land_radius_m, half_width_m]])
    return np.concatenate((ends[:1], groove, ends[1:]))


def _ring_section(ring: GrooveRing, chord_tolerance_m: float) -> np.ndarray:
    surface = _rolling_surface(ring, _groove_angles(ring, chord_tolerance_m), ring.half_width_m)
    back = np.array([[ring.back_radius_m, ring.half_width_m], [ring.back_radius_m, -ring.half_width_m]])
    return np.concatenate((surface, back))


def _notch_cutters(
    ring: GrooveRing, nodes: CircumferenceNodes, depths_m: Sequence[float], chord_tolerance_m: float
) -> list[trimesh.Trimesh]:
    """One wedge per notch: from inside the ring's bore to depth d' beyond the rolling surface.

    The wedge reaches past both ring faces, so the notch runs across the whole raceway and
    lands; its bottom follows the surface d' further out at every z.
    """
    overhang = ring.half_width_m + (ring.raceway_radius_m - ring.land_radius_m)
    surface = _rolling_surface(ring, _groove_angles(ring, chord_tolerance_m), overhang)
    inner_radius = ring.land_radius_m - (ring.raceway_radius_m - ring.land_radius_m)
    inner = np.column_stack((np.full(surface.shape[0], inner_radius), surface[:, 1]))
    cutters = []
    for corners, depth in zip(nodes.corners, depths_m):
        angles = nodes.angles_rad[corners[1] : corners[2] + 1]
        outer = surface + np.array([depth, 0.0])
        cutters.append(revolve_wedge(outer, inner, angles))
    return cutters


def _ring_angles(nodes: CircumferenceNodes, spans: Sequence[NotchSpan], radius_m: float) -> np.ndarray:
    """The raceway's angle nodes with each notch edge replaced by a node pair straddling it."""
    angles = nodes.angles_rad[nodes.offsets_m == 0.0]
    edges = np.array([[span.entry_rad, span.exit_rad] for span in spans]).reshape(-1, 2)
    if not len(edges):
        return angles
    spans_rad = edges[:, 1] - edges[:, 0]
    half_gap = np.minimum(math.sqrt(2.0 * EDGE_SAG_M / radius_m), 0.25 * spans_rad)[:, None]
    straddling = (edges[:, :, None] + np.array([-1.0, 1.0]) * half_gap[:, :, None]).ravel()
    kept = angles[~np.isin(angles, edges)]
    return np.sort(np.concatenate((kept, straddling)))


def build_outer_ring(
    geometry: BearingGeometry, defects: Sequence[Defect], chord_tolerance_m: float = 1e-6
) -> trimesh.Trimesh:
    """The outer ring with one notch per defect (validated with ``cases.validate_defects``)."""
    ring = bearing_layout(geometry).outer
    spans = notch_spans(geometry, defects)
    segment = ring.raceway_radius_m * _angle_step(ring.raceway_radius_m, chord_tolerance_m)
    nodes = circumference_nodes(ring.raceway_radius_m, spans, segment, rounding=math.ceil)
    solid = revolve_ring(_ring_section(ring, chord_tolerance_m), _ring_angles(nodes, spans, ring.raceway_radius_m))
    if spans:
        cutters = _notch_cutters(ring, nodes, [span.depth_m for span in spans], chord_tolerance_m)
        solid = trimesh.boolean.difference([solid, *cutters], engine="manifold", check_volume=False)
    return checked_solid(solid, "outer ring")


def _inner_ring(layout: BearingLayout, chord_tolerance_m: float) -> trimesh.Trimesh:
    ring = layout.inner
    solid = revolve_ring(_ring_section(ring, chord_tolerance_m), _even_angles(ring.land_radius_m, chord_tolerance_m))
    return checked_solid(solid, "inner ring")


def _ball_centres(layout: BearingLayout, ball_count: int, first_ball_angle_rad: float) -> np.ndarray:
    angles = first_ball_angle_rad + 2.0 * math.pi * np.arange(ball_count) / ball_count
    return np.column_stack((np.cos(angles), np.sin(angles), np.zeros(ball_count))) * layout.pitch_radius_m


def _balls(layout: BearingLayout, centres: np.ndarray) -> trimesh.Trimesh:
    ball = trimesh.creation.icosphere(subdivisions=BALL_SUBDIVISIONS, radius=layout.ball_radius_m)
    balls = trimesh.util.concatenate([ball.copy().apply_translation(centre) for centre in centres])
    return checked_solid(balls, "balls")


def _cage(layout: BearingLayout, centres: np.ndarray, chord_tolerance_m: float) -> trimesh.Trimesh:
    """A ring of rectangular section at the pitch circle, less a spherical pocket per ball."""
    r_in = layout.pitch_radius_m - layout.cage_half_thickness_m
    r_out = layout.pitch_radius_m + layout.cage_half_thickness_m
    w = layout.cage_half_width_m
    band = revolve_ring(
        np.array([[r_in, -w], [r_out, -w], [r_out, w], [r_in, w]]), _even_angles(r_out, chord_tolerance_m)
    )
    pocket = trimesh.creation.icosphere(subdivisions=BALL_SUBDIVISIONS, radius=layout.pocket_radius_m)
    pockets = [pocket.copy().apply_translation(centre) for centre in centres]
    return checked_solid(trimesh.boolean.difference([band, *pockets], engine="manifold", check_volume=False), "cage")


def build_bearing(
    geometry: BearingGeometry,
    defects: Sequence[Defect],
    first_ball_angle_rad: float = 0.0,
    chord_tolerance_m: float = 1e-6,
) -> BearingSolids:
    """All parts, ball 1 at ``first_ball_angle_rad`` (balls touch both raceways: no clearance)."""
    layout = bearing_layout(geometry)
    centres = _ball_centres(layout, geometry.ball_count, first_ball_angle_rad)
    return BearingSolids(
        outer_ring=build_outer_ring(geometry, defects, chord_tolerance_m),
        inner_ring=_inner_ring(layout, chord_tolerance_m),
        balls=_balls(layout, centres),
        cage=_cage(layout, centres, chord_tolerance_m),
    )
