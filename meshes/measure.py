"""Defects measured back from geometry alone: a closed polyline or plane sections of a mesh.

Uses nothing from the builders: the raceway radius is the median radius of the polyline,
a notch is a run of points more than ``min_depth_m`` outside it, its depth is the largest
excursion, its edges are where the polyline crosses half that depth, its width the chord
between the edges on the raceway circle (``width_m``, right for radial walls) or between the
two crossing points themselves (``chord_m``, right for a pit's walls, parallel to its axis) and
its angle their midpoint (frame of ``cases``). The inner ring's and a ball's defects (issue 19) are
measured in one plane section through their centre (``measure_part_defect``). Across the raceway (``axial_extent_m``) a defect
is measured in the meridian half-plane through its centre: the rolling surface's radius there
less the radius in a defect-free meridian, its edges where that excess crosses half the depth.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import trimesh

from cases.defect_shape import ball_defect_direction
from cases.defects import DefectShape, Pit
from cases.geometry import BearingGeometry
from meshes.checks import MeshError
from meshes.profile import RacewayProfile
from meshes.sections import raceway_loop

MIN_DEPTH_M = 1e-6
SECTION_SHIFT_M = 1e-9


@dataclass(frozen=True)
class MeasuredNotch:
    """A notch as measured: centre angle (rad, in [-π, π)), chord width and depth (m)."""

    angle_rad: float
    width_m: float
    depth_m: float
    chord_m: float = math.nan

    @property
    def angle_deg(self) -> float:
        return math.degrees(self.angle_rad)


def _crossing_point(points: np.ndarray, excess: np.ndarray, order: np.ndarray, level: float) -> np.ndarray:
    """Point where the path through ``order`` first rises above ``level``, interpolated."""
    rising = np.nonzero(excess[order] > level)[0][0]
    a, b = order[rising - 1], order[rising]
    t = (level - excess[a]) / (excess[b] - excess[a])
    return points[a] + t * (points[b] - points[a])


def notches_in_polyline(points_m: np.ndarray, min_depth_m: float = MIN_DEPTH_M) -> list[MeasuredNotch]:
    """Notches of a closed counterclockwise polyline (n, 2) around the z axis, in polyline order."""
    radii = np.linalg.norm(points_m, axis=1)
    reference = float(np.median(radii))
    excess = radii - reference
    inside = excess > min_depth_m
    if not inside.any():
        return []
    shift = int(np.argmin(inside))
    points, excess, inside = (np.roll(a, -shift, axis=0) for a in (points_m, excess, inside))
    flags = inside.astype(np.int8)
    starts = np.nonzero(np.diff(flags) == 1)[0] + 1
    ends = np.nonzero(np.diff(flags) == -1)[0]
    if ends.size < starts.size:
        ends = np.append(ends, len(points) - 1)
    notches = []
    n = len(points)
    for start, end in zip(starts, ends):
        depth = float(excess[start : end + 1].max())
        forward = np.arange(start - 1, end + 2) % n
        entry_point = _crossing_point(points, excess, forward, 0.5 * depth)
        exit_point = _crossing_point(points, excess, forward[::-1], 0.5 * depth)
        entry, leaving = (math.atan2(y, x) for x, y in (entry_point, exit_point))
        span = (leaving - entry) % (2.0 * math.pi)
        centre = math.remainder(entry + 0.5 * span, 2.0 * math.pi)
        chord = float(np.linalg.norm(exit_point - entry_point))
        notches.append(MeasuredNotch(centre, 2.0 * reference * math.sin(0.5 * span), depth, chord))
    return notches


def measure_mesh_notches(
    mesh: trimesh.Trimesh, z_m: float = 0.0, min_depth_m: float = MIN_DEPTH_M
) -> list[MeasuredNotch]:
    """Notches of the raceway loop where the plane z = ``z_m`` cuts an outer ring or a band."""
    return notches_in_polyline(raceway_loop(mesh, z_m), min_depth_m)


def measure_profile_notches(profile: RacewayProfile, min_depth_m: float = MIN_DEPTH_M) -> list[MeasuredNotch]:
    """Notches of a profile, from its points alone."""
    return notches_in_polyline(profile.points_m, min_depth_m)


def meridian_section(mesh: trimesh.Trimesh, angle_rad: float) -> np.ndarray:
    """Segments (k, 2, 2) of (ρ, z) where the half-plane at ``angle_rad`` (holding the z axis) cuts the mesh."""
    radial = np.array([math.cos(angle_rad), math.sin(angle_rad), 0.0])
    segments = trimesh.intersections.mesh_plane(mesh, [-radial[1], radial[0], 0.0], [0.0, 0.0, 0.0])
    segments = segments[(segments @ radial > 0.0).all(axis=1)]
    return np.stack((segments @ radial, segments[:, :, 2]), axis=-1)


def rolling_radius_m(section: np.ndarray, z_m: np.ndarray) -> np.ndarray:
    """Radius of the surface nearest the axis at each z of a meridian section (NaN where none)."""
    z = np.atleast_1d(np.asarray(z_m, dtype=float))
    (r0, z0), (r1, z1) = section[:, 0].T, section[:, 1].T
    sloped = z0 != z1
    r0, z0, r1, z1 = r0[sloped], z0[sloped], r1[sloped], z1[sloped]
    t = (z[:, None] - z0) / (z1 - z0)
    radius = np.where((t >= 0.0) & (t <= 1.0), r0 + t * (r1 - r0), np.inf).min(axis=1)
    return np.where(np.isfinite(radius), radius, np.nan)


def _edge_m(excess, start_m: float, direction: float, level_m: float, limit_m: float, step_m: float) -> float | None:
    """First z from ``start_m`` in ``direction`` where ``excess(z)`` drops to ``level_m`` (bisected
    to 1e-12 m); None if it stays above up to ``limit_m`` (the defect runs off the section)."""
    samples = start_m + direction * np.arange(1, int(abs(limit_m - start_m) / step_m) + 1) * step_m
    below = np.nonzero(~(excess(samples) > level_m))[0]
    if not below.size:
        return None
    inside, outside = (start_m if below[0] == 0 else samples[below[0] - 1]), samples[below[0]]
    while abs(outside - inside) > 1e-12:
        middle = 0.5 * (inside + outside)
        inside, outside = (middle, outside) if excess(np.array([middle]))[0] > level_m else (inside, middle)
    return 0.5 * (inside + outside)


def axial_extent_m(
    mesh: trimesh.Trimesh, angle_rad: float, reference_angle_rad: float, centre_z_m: float, depth_m: float,
    step_m: float = 2e-6,
) -> tuple[float, float] | None:
    """(z_low, z_high) of a defect centred at (``angle_rad``, ``centre_z_m``) of depth ``depth_m``:
    where the meridian's rolling radius less that at the defect-free ``reference_angle_rad``
    crosses half the depth; None when the excess reaches the ends of the section (a defect
    through the whole width)."""
    section, reference = meridian_section(mesh, angle_rad), meridian_section(mesh, reference_angle_rad)
    z_low, z_high = float(section[..., 1].min()), float(section[..., 1].max())

    def excess(z: np.ndarray) -> np.ndarray:
        return rolling_radius_m(section, z) - rolling_radius_m(reference, z)

    ends = [_edge_m(excess, centre_z_m, sign, 0.5 * depth_m, limit, step_m) for sign, limit in ((-1.0, z_low), (1.0, z_high))]
    if ends[0] is None or ends[1] is None:
        return None
    return ends[0], ends[1]


@dataclass(frozen=True)
class MeasuredDefect:
    """A defect measured from a mesh: centre angle (rad), extent along the raceway in the plane
    z = ``centre_z_m`` (a notch's width between radial walls, a pit's diameter between its walls),
    depth (m) and extent across the raceway (None: through the whole width)."""

    angle_rad: float
    along_m: float
    depth_m: float
    centre_z_m: float
    axial_extent_m: tuple[float, float] | None

    @property
    def angle_deg(self) -> float:
        return math.degrees(self.angle_rad)

    def describe(self, along_key: str) -> dict[str, float]:
        """In a case file's units, the extent along the raceway under ``along_key`` (e.g. width_mm)."""
        described = {"angle_deg": self.angle_deg, along_key: self.along_m * 1e3, "depth_mm": self.depth_m * 1e3}
        if self.axial_extent_m is not None:
            low, high = self.axial_extent_m
            described |= {"axial_width_mm": float(high - low) * 1e3, "axial_offset_mm": float(0.5 * (low + high)) * 1e3}
        return described


def measure_defect(
    mesh: trimesh.Trimesh, defect: DefectShape, reference_angle_rad: float, index: int = 0
) -> MeasuredDefect:
    """Measure the defect of ``mesh`` nearest the spec ``defect`` (only where to look is taken
    from it: its angle, its axial centre, whether its walls are radial or parallel to its axis),
    ``reference_angle_rad`` a defect-free meridian; a MeshError names ``defects[index]`` if none."""
    centre_z = defect.axial_offset_m
    loop = raceway_loop(mesh, centre_z)
    found = notches_in_polyline(loop)
    distance = [abs(math.remainder(m.angle_rad - defect.angle_rad, 2.0 * math.pi)) for m in found]
    radius = float(np.median(np.linalg.norm(loop, axis=1)))
    if not found or min(distance) > 2.0 * defect.half_span_rad(radius):
        raise MeshError(f"defects[{index}]: no defect measured near {defect.angle_deg:g} deg")
    notch = found[distance.index(min(distance))]
    if isinstance(defect, Pit):
        along = notch.chord_m  # walls parallel to the pit's axis: their distance
    else:  # radial walls: the chord of their angles on the raceway circle at z = 0, as specified
        along = notch.width_m * float(np.median(np.linalg.norm(raceway_loop(mesh, 0.0), axis=1))) / radius
    extent = axial_extent_m(mesh, notch.angle_rad, reference_angle_rad, centre_z, notch.depth_m)
    return MeasuredDefect(notch.angle_rad, along, notch.depth_m, centre_z, extent)



@dataclass(frozen=True)
class MeasuredSection:
    """A defect of the inner ring or a ball measured in one plane section through its centre: extent
    along the section between the half-depth crossings (m), largest depth below the healthy radius (m)
    and the offset of the crossings' midpoint from where the section was centred (m, along ``tangent``)."""

    along_m: float
    depth_m: float
    offset_m: float

    def describe(self, along_key: str) -> dict[str, float]:
        return {along_key: self.along_m * 1e3, "depth_mm": self.depth_m * 1e3, "centre_offset_mm": self.offset_m * 1e3}


def section_drop(mesh: trimesh.Trimesh, point_m: np.ndarray, normal: np.ndarray, tangent: np.ndarray,
                 curvature_centre_m: np.ndarray, window_m: float, reach_m: float) -> np.ndarray:
    """Segments (k, 2, 2) of (t, drop) (m) of the mesh's section by the plane through ``point_m`` spanned
    by the surface's outward ``normal`` and ``tangent``: t along the tangent from ``point_m``, drop the
    largest distance from ``curvature_centre_m`` (the healthy surface's centre of curvature in that
    plane: the bearing axis for the inner ring, the ball's centre; a defect only lowers a convex part,
    and the facets' sag, 1 µm here, is the error) less the point's; segments within |t| < window and
    at most ``reach_m`` inside ``point_m`` (which keeps the far side of the part out)."""
    plane_normal = np.cross(normal, tangent)
    # 1 nm off the plane: a plane through a row of vertices (z = 0 of a ring, a ball's equator) cuts degenerately
    segments = trimesh.intersections.mesh_plane(mesh, plane_normal, point_m + SECTION_SHIFT_M * plane_normal)
    t = (segments - point_m) @ tangent
    keep = ((np.abs(t) < window_m) & ((segments - point_m) @ normal > -reach_m)).all(axis=1)
    distance = np.linalg.norm(segments[keep] - curvature_centre_m, axis=-1)
    return np.stack((t[keep], distance.max() - distance), axis=-1)


def measure_section_defect(segments: np.ndarray, min_depth_m: float = MIN_DEPTH_M) -> MeasuredSection:
    """The one defect of a ``section_drop`` section: its largest drop, and its extent between the
    outermost crossings of half that drop (interpolated on the segments that cross it)."""
    drop = segments[..., 1]
    depth = float(drop.max())
    if depth <= min_depth_m:
        raise MeshError(f"no defect in the section: largest drop {depth:.3g} m")
    level = 0.5 * depth
    crossing = (drop[:, 0] - level) * (drop[:, 1] - level) < 0.0
    (t0, t1), (d0, d1) = segments[crossing, :, 0].T, drop[crossing].T
    at = t0 + (level - d0) / (d1 - d0) * (t1 - t0)
    low, high = float(at.min()), float(at.max())
    return MeasuredSection(high - low, depth, 0.5 * (low + high))


def part_section_frame(defect: DefectShape, geometry: BearingGeometry, ball_angle_rad: float = 0.0
                       ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(point, outward normal, tangent, curvature centre) of the plane section through an inner-race
    defect (the plane z = z_s of the inner ring at t = 0, tangent e_θ) or a ball defect (the great
    circle of a ball centred at the origin, at bearing angle ``ball_angle_rad``, through the defect's
    centre along e_z x its direction: along the equator for φ = 90 deg)."""
    if defect.part == "inner":
        normal = np.array([math.cos(defect.angle_rad), math.sin(defect.angle_rad), 0.0])
        axis_point = np.array([0.0, 0.0, defect.axial_offset_m])
        return axis_point + geometry.inner_raceway_radius_m * normal, normal, np.cross([0.0, 0.0, 1.0], normal), axis_point
    if defect.part != "ball":
        raise MeshError(f"a plane section measures inner-race and ball defects, got part {defect.part!r}")
    normal = ball_defect_direction(defect, ball_angle_rad)
    across = np.cross([0.0, 0.0, 1.0], normal)
    tangent = across / np.linalg.norm(across) if np.linalg.norm(across) > 1e-9 else np.array([0.0, 1.0, 0.0])
    return geometry.ball_radius_m * normal, normal, tangent, np.zeros(3)


def part_defect_section(mesh: trimesh.Trimesh, defect: DefectShape, geometry: BearingGeometry,
                        ball_angle_rad: float = 0.0) -> np.ndarray:
    """``section_drop`` of ``mesh`` through the defect (``part_section_frame``), in a window of twice its
    extent either side and 3 x its depth deep (only where to look is taken from ``defect``)."""
    point, normal, tangent, centre = part_section_frame(defect, geometry, ball_angle_rad)
    return section_drop(mesh, point, normal, tangent, centre, 4.0 * defect.half_width_m, 3.0 * defect.depth_m)


def measure_part_defect(mesh: trimesh.Trimesh, defect: DefectShape, geometry: BearingGeometry,
                        ball_angle_rad: float = 0.0) -> MeasuredSection:
    """An inner-race defect of the inner ring ``mesh`` (at t = 0), or a ball defect of one ball ``mesh``
    (centred at the origin, at bearing angle ``ball_angle_rad``), measured in its plane section."""
    return measure_section_defect(part_defect_section(mesh, defect, geometry, ball_angle_rad))
