"""The solid parts of the bearing: outer ring, inner ring and balls with their defects, and cage.

Metres, frame of ``cases`` (z = bearing axis, z = 0 the ball-centre plane, angles from +x
counterclockwise seen from +z). Facets follow ``chord_tolerance_m``: no chord of a circle
of the model strays further than that from the circle. Defects are cut with manifold3d
(through trimesh), their edges and depths taken from ``cases.defects``: a notch by a wedge whose
radial walls sit at the exact edge angles (``edges_rad``), through the whole ring width or, for
a partial-width notch, between the planes z = z_s ± axial width / 2; a pit by a polygonal prism
about the radial line through its centre (its vertices on the circle, one at each end of the
diameters along and across the raceway), intersected with the shell d' outside the raceway
surface, so every bottom lies d' radially outside the healthy surface. The ring has node lines
EDGE_SAG_M-close either side of each notch edge (not on it: a wall plane through ring edges makes
manifold3d leave zero-area faces), so the edge vertices the cut creates lie within EDGE_SAG_M of
the raceway circle. The inner ring's cutters are the same wedges and prisms turned inwards
(``GrooveRing.sign``); a ball's pit is a cylinder along the ball's radius through its centre outside
the sphere r_b - d'.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import trimesh

from cases import BearingGeometry
from cases.defect_shape import ball_defect_direction
from cases.defects import DefectShape, Notch, Pit, validate_defects
from meshes.checks import MeshError, checked_solid
from meshes.circumference import CircumferenceNodes, NotchSpan, circumference_nodes, notch_spans
from meshes.layout import BearingLayout, GrooveRing, bearing_layout
from meshes.revolve import prism, revolve_ring, revolve_wedge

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


def _cutter_inner_radius_m(ring: GrooveRing) -> float:
    """A radius in the air on the ring's open side (inside the outer ring's bore-side opening, outside
    the inner ring's lands), as far again beyond the lands as they stand above the groove bottom."""
    return ring.land_radius_m - (ring.raceway_radius_m - ring.land_radius_m)


def _wedge(ring: GrooveRing, angles_rad: np.ndarray, depth_m: float, chord_tolerance_m: float,
           axial_m: tuple[float, float] | None = None) -> trimesh.Trimesh:
    """From the air on the ring's open side to depth d' into the ring beyond the rolling surface (radially
    outwards in the outer ring, inwards in the inner one), between the first and last of ``angles_rad``:
    across the whole ring (``axial_m`` None, reaching past both faces) or between the planes
    z = axial_m[0] and axial_m[1] inside the groove."""
    psi = _groove_angles(ring, chord_tolerance_m)
    if axial_m is None:
        surface = _rolling_surface(ring, psi, ring.half_width_m + ring.sign * (ring.raceway_radius_m - ring.land_radius_m))
    else:
        low, high = (math.asin(z / ring.groove_radius_m) for z in axial_m)
        psi = np.concatenate(([low], psi[(psi > low) & (psi < high)], [high]))
        surface = np.column_stack(
            (ring.groove_centre_radius_m + ring.sign * ring.groove_radius_m * np.cos(psi), ring.groove_radius_m * np.sin(psi))
        )
    deep = surface + np.array([ring.sign * depth_m, 0.0])
    air = np.column_stack((np.full(surface.shape[0], _cutter_inner_radius_m(ring)), surface[:, 1]))
    return revolve_wedge(deep, air, angles_rad) if ring.sign > 0 else revolve_wedge(air, deep, angles_rad)


def _span_angles(entry_rad: float, exit_rad: float, radius_m: float, chord_tolerance_m: float) -> np.ndarray:
    pieces = max(2, math.ceil((exit_rad - entry_rad) / _angle_step(radius_m, chord_tolerance_m)))
    return np.linspace(entry_rad, exit_rad, pieces + 1)


def _pit_cutter(ring: GrooveRing, pit: Pit, chord_tolerance_m: float) -> trimesh.Trimesh:
    """The pit's prism (axis the radial line through its centre) within the shell d' beyond the surface."""
    sides = 4 * max(4, math.ceil(math.pi / math.acos(1.0 - min(chord_tolerance_m / pit.radius_m, 1.0)) / 4.0))
    phi = 2.0 * math.pi * np.arange(sides) / sides
    footprint = np.column_stack((pit.radius_m * np.cos(phi), pit.axial_offset_m + pit.radius_m * np.sin(phi)))
    air_m = _cutter_inner_radius_m(ring)
    deep_m = ring.raceway_radius_m + 2.0 * ring.sign * pit.depth_m
    column = prism(footprint, pit.angle_rad, min(air_m, deep_m), max(air_m, deep_m))
    half = math.asin(min(1.0, 1.5 * pit.radius_m / min(air_m, deep_m)))
    angles = _span_angles(pit.angle_rad - half, pit.angle_rad + half, max(air_m, deep_m), chord_tolerance_m)
    shell = _wedge(ring, angles, pit.depth_m, chord_tolerance_m)
    return trimesh.boolean.intersection([column, shell], engine="manifold", check_volume=False)


def _defect_cutters(
    ring: GrooveRing, defects: Sequence[DefectShape], nodes: CircumferenceNodes, spans: Sequence[NotchSpan],
    chord_tolerance_m: float,
) -> list[trimesh.Trimesh]:
    """One cutter per defect. Through notches use the bottom nodes of ``nodes`` (built from the
    through notches' ``spans``) so their walls are exactly the ring's straddled edges."""
    cutters = []
    for corners, span in zip(nodes.corners, spans):
        cutters.append(_wedge(ring, nodes.angles_rad[corners[1] : corners[2] + 1], span.depth_m, chord_tolerance_m))
    for defect in defects:
        if isinstance(defect, Pit):
            cutters.append(_pit_cutter(ring, defect, chord_tolerance_m))
        elif not defect.is_through:
            entry, exit_ = defect.edges_rad(ring.raceway_radius_m)
            angles = _span_angles(entry, exit_, ring.raceway_radius_m + defect.depth_m, chord_tolerance_m)
            cutters.append(_wedge(ring, angles, defect.depth_m, chord_tolerance_m, defect.axial_extent_m))
    return cutters


def _ring_angles(nodes: CircumferenceNodes, edges_rad: np.ndarray, radius_m: float) -> np.ndarray:
    """The raceway's angle nodes with each notch edge (``edges_rad``, (k, 2)) replaced by (or, for
    an edge that is not a node, joined by) a node pair straddling it, within the nodes' one turn."""
    angles = nodes.angles_rad[nodes.offsets_m == 0.0]
    edges = np.asarray(edges_rad, dtype=float).reshape(-1, 2)
    if not len(edges):
        return angles
    spans_rad = edges[:, 1] - edges[:, 0]
    half_gap = np.minimum(math.sqrt(2.0 * EDGE_SAG_M / radius_m), 0.25 * spans_rad)[:, None]
    straddling = (edges[:, :, None] + np.array([-1.0, 1.0]) * half_gap[:, :, None]).ravel()
    turn_start = angles[0] - 2.0 * float(half_gap.max())  # the straddle pair of an edge on the first node
    outside = (straddling < turn_start) | (straddling >= turn_start + 2.0 * math.pi)
    straddling[outside] = turn_start + np.mod(straddling[outside] - turn_start, 2.0 * math.pi)
    kept = angles[~np.isin(angles, edges)]
    return np.sort(np.concatenate((kept, straddling)))


def build_outer_ring(
    geometry: BearingGeometry, defects: Sequence[DefectShape], chord_tolerance_m: float = 1e-6
) -> trimesh.Trimesh:
    """The outer ring with one cut per defect (outer-race defects only; validated with ``cases.validate_defects``)."""
    defects = _on_part(defects, "outer", "the outer ring")
    ring = bearing_layout(geometry).outer
    spans = notch_spans(geometry, defects, z_m=None)
    through = [span for span in spans if defects[span.defect_index].is_through]
    segment = ring.raceway_radius_m * _angle_step(ring.raceway_radius_m, chord_tolerance_m)
    nodes = circumference_nodes(ring.raceway_radius_m, through, segment, rounding=math.ceil)
    notched = [s for s in spans if isinstance(defects[s.defect_index], Notch)]
    edges = np.array([[s.entry_rad, s.exit_rad] for s in notched])
    solid = revolve_ring(_ring_section(ring, chord_tolerance_m), _ring_angles(nodes, edges, ring.raceway_radius_m))
    partial = [d for d in defects if not d.is_through]
    if spans:
        cutters = _defect_cutters(ring, partial, nodes, through, chord_tolerance_m)
        solid = trimesh.boolean.difference([solid, *cutters], engine="manifold", check_volume=False)
    return checked_solid(solid, "outer ring")


def build_inner_ring(
    geometry: BearingGeometry, defects: Sequence[DefectShape] = (), chord_tolerance_m: float = 1e-6
) -> trimesh.Trimesh:
    """The inner ring at t = 0 (its frame then the fixed one) with one cut per inner-race defect:
    a through notch by a wedge between its edge angles on R_i across the whole width, a partial
    notch between its planes z = const, a pit by its prism within the shell d' inside the raceway
    surface (every bottom d' radially inside the healthy surface). Nodes are even (the edges are
    the boolean's, not node lines, unlike the outer ring's)."""
    defects = _on_part(defects, "inner", "the inner ring")
    validate_defects(defects, geometry)
    ring = bearing_layout(geometry).inner
    solid = revolve_ring(_ring_section(ring, chord_tolerance_m), _even_angles(ring.land_radius_m, chord_tolerance_m))
    cutters = []
    for defect in defects:
        if isinstance(defect, Pit):
            cutters.append(_pit_cutter(ring, defect, chord_tolerance_m))
            continue
        entry, exit_ = defect.edges_rad(ring.raceway_radius_m)
        angles = _span_angles(entry, exit_, _cutter_inner_radius_m(ring), chord_tolerance_m)
        cutters.append(_wedge(ring, angles, defect.depth_m, chord_tolerance_m, defect.axial_extent_m))
    if cutters:
        solid = trimesh.boolean.difference([solid, *cutters], engine="manifold", check_volume=False)
    return checked_solid(solid, "inner ring")


def _on_part(defects: Sequence[DefectShape], part: str, builder: str) -> tuple[DefectShape, ...]:
    """``defects`` if every one sits on ``part``, else a MeshError naming the first that does not."""
    for index, defect in enumerate(defects):
        if defect.part != part:
            raise MeshError(f"defects[{index}]: {builder} holds {part} defects only, got one on part {defect.part!r}")
    return tuple(defects)


def _ball_pit_cutter(radius_m: float, pit: Pit, direction: np.ndarray, chord_tolerance_m: float) -> trimesh.Trimesh:
    """The pit's cylinder along ``direction`` (through the ball's centre at the origin) outside the
    sphere of radius r_b - d': its bottom d' below the ball's surface at every point."""
    sides = 4 * max(4, math.ceil(math.pi / math.acos(1.0 - min(chord_tolerance_m / pit.radius_m, 1.0)) / 4.0))
    phi = 2.0 * math.pi * np.arange(sides) / sides
    column = prism(pit.radius_m * np.column_stack((np.cos(phi), np.sin(phi))), 0.0, 0.0, 2.0 * radius_m)
    column.apply_transform(trimesh.geometry.align_vectors([1.0, 0.0, 0.0], direction))
    core = trimesh.creation.icosphere(subdivisions=BALL_SUBDIVISIONS + 1, radius=radius_m - pit.depth_m)
    return trimesh.boolean.difference([column, core], engine="manifold", check_volume=False)


def build_ball(geometry: BearingGeometry, defects: Sequence[DefectShape] = (), ball_angle_rad: float = 0.0,
               chord_tolerance_m: float = 1e-6) -> trimesh.Trimesh:
    """One ball centred at the origin at t = 0, at bearing angle θ_j = ``ball_angle_rad`` (which sets
    its e_r, e_θ), with each of its pits (``defects``: ball defects of this ball) cut in."""
    defects = _on_part(defects, "ball", "a ball")
    ball = trimesh.creation.icosphere(subdivisions=BALL_SUBDIVISIONS, radius=geometry.ball_radius_m)
    cutters = [_ball_pit_cutter(geometry.ball_radius_m, d, ball_defect_direction(d, ball_angle_rad), chord_tolerance_m)
               for d in defects]
    if cutters:
        ball = trimesh.boolean.difference([ball, *cutters], engine="manifold", check_volume=False)
    return checked_solid(ball, "ball")


def _ball_centres(layout: BearingLayout, ball_count: int, first_ball_angle_rad: float) -> np.ndarray:
    angles = first_ball_angle_rad + 2.0 * math.pi * np.arange(ball_count) / ball_count
    return np.column_stack((np.cos(angles), np.sin(angles), np.zeros(ball_count))) * layout.pitch_radius_m


def _balls(geometry: BearingGeometry, centres: np.ndarray, defects: Sequence[DefectShape],
           chord_tolerance_m: float) -> trimesh.Trimesh:
    """Every ball at its centre, ball j with the ball defects whose ``ball_index`` is j."""
    healthy = build_ball(geometry)
    balls = []
    for number, centre in enumerate(centres, start=1):
        own = [d for d in defects if d.ball_index == number]
        ball = build_ball(geometry, own, math.atan2(centre[1], centre[0]), chord_tolerance_m) if own else healthy.copy()
        balls.append(ball.apply_translation(centre))
    return checked_solid(trimesh.util.concatenate(balls), "balls")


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
    defects: Sequence[DefectShape],
    first_ball_angle_rad: float = 0.0,
    chord_tolerance_m: float = 1e-6,
) -> BearingSolids:
    """All parts at t = 0, ball 1 at ``first_ball_angle_rad`` (balls touch both raceways: no clearance),
    each defect cut into its part (``DefectShape.part``; a ball defect into ball ``ball_index``)."""
    layout = bearing_layout(geometry)
    centres = _ball_centres(layout, geometry.ball_count, first_ball_angle_rad)
    on = {part: tuple(d for d in defects if d.part == part) for part in ("outer", "inner", "ball")}
    return BearingSolids(
        outer_ring=build_outer_ring(geometry, on["outer"], chord_tolerance_m),
        inner_ring=build_inner_ring(geometry, on["inner"], chord_tolerance_m),
        balls=_balls(geometry, centres, on["ball"], chord_tolerance_m),
        cage=_cage(layout, centres, chord_tolerance_m),
    )
