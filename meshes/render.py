"""Headless pictures (matplotlib Agg, no OpenGL): shaded triangles and defect close-ups.

Defects of the outer ring: ``defect_picture``; of the inner ring or a ball: ``part_defect_picture``.
Shading is a painter's algorithm over 2D polygons: back faces culled, the rest sorted far to
near and lit by one directional light. Inputs in metres (frame of ``cases``); figures in mm.
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence

import numpy as np
import trimesh
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.collections import PolyCollection
from matplotlib.figure import Figure

from cases.defects import DefectShape
from meshes.measure import MeasuredDefect, MeasuredSection, meridian_section, rolling_radius_m

PART_COLOURS = {
    "outer_ring": (0.62, 0.66, 0.72),
    "inner_ring": (0.55, 0.60, 0.68),
    "balls": (0.85, 0.80, 0.55),
    "cage": (0.72, 0.45, 0.30),
}
NOTCH_COLOUR = "tab:red"
NOTCH_FACE_COLOUR = (0.85, 0.25, 0.2)


def _camera(forward: np.ndarray, up: np.ndarray) -> np.ndarray:
    """Rows: screen right, screen up, viewing direction (unit vectors)."""
    forward = forward / np.linalg.norm(forward)
    right = np.cross(forward, up)
    right /= np.linalg.norm(right)
    return np.vstack((right, np.cross(right, forward), forward))


def shade(ax: Axes, meshes: Sequence[tuple[trimesh.Trimesh, tuple[float, float, float]]], camera: np.ndarray) -> None:
    """Draw the meshes (coordinates scaled to mm) as seen along camera[2]."""
    polygons, depths, colours = [], [], []
    light = camera[2] + 0.6 * camera[1] - 0.3 * camera[0]
    light /= np.linalg.norm(light)
    for mesh, colour in meshes:
        normals = mesh.face_normals
        visible = normals @ camera[2] < 0.0
        corners = mesh.vertices[mesh.faces[visible]] @ camera.T * 1e3
        brightness = 0.35 + 0.65 * np.clip(-(normals[visible] @ light), 0.0, 1.0)
        polygons.append(corners[:, :, :2])
        depths.append(corners[:, :, 2].mean(axis=1))
        colours.append(brightness[:, None] * np.asarray(colour)[None, :])
    order = np.argsort(-np.concatenate(depths))
    collection = PolyCollection(
        np.concatenate(polygons)[order], facecolors=np.concatenate(colours)[order], edgecolors="none", antialiased=False
    )
    ax.add_collection(collection)
    ax.autoscale_view()
    ax.set_aspect("equal")


def _png(figure: Figure) -> bytes:
    FigureCanvasAgg(figure)
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=figure.dpi)
    return buffer.getvalue()


def assembly_picture(parts: dict[str, trimesh.Trimesh], notches: Sequence[MeasuredDefect], title: str) -> bytes:
    """The assembled bearing seen obliquely from +z, defect positions marked on the outer ring's face."""
    figure = Figure(figsize=(8.0, 8.0), dpi=110)
    ax = figure.add_subplot()
    camera = _camera(np.array([0.35, 0.55, -1.0]), np.array([0.0, 1.0, 0.0]))
    shade(ax, [(mesh, PART_COLOURS[name]) for name, mesh in parts.items()], camera)
    land_radius = float(np.linalg.norm(parts["outer_ring"].vertices[:, :2], axis=1).min())
    half_width = float(parts["outer_ring"].vertices[:, 2].max())
    for number, notch in enumerate(notches, start=1):
        point = np.array([math.cos(notch.angle_rad), math.sin(notch.angle_rad), 0.0]) * land_radius
        point[2] = half_width
        x, y, _ = camera @ point * 1e3
        ax.plot([x], [y], "o", ms=4, color=NOTCH_COLOUR)
        ax.annotate(str(number), (x, y), xytext=(6, 4), textcoords="offset points", color=NOTCH_COLOUR)
    if notches:
        listing = ", ".join(f"{k}: {n.angle_deg:.2f} deg" for k, n in enumerate(notches, start=1))
        ax.text(0.5, 0.02, f"defects on the raceway (marked at their angle on the front face) {listing}",
                transform=ax.transAxes, ha="center", color=NOTCH_COLOUR, wrap=True)
    ax.margins(0.15)
    ax.set_axis_off()
    ax.set_title(title)
    return _png(figure)


def _local_section(loop: np.ndarray, centre_rad: float, radius_m: float, window_m: float) -> np.ndarray:
    """The stretch of a closed loop around a notch as (arc length along the raceway, radial
    offset outside it), in mm, with one point beyond the window at each end."""
    angle = np.remainder(np.arctan2(loop[:, 1], loop[:, 0]) - centre_rad + math.pi, 2.0 * math.pi) - math.pi
    start = int(np.argmax(np.abs(angle)))
    angle, loop = np.roll(angle, -start), np.roll(loop, -start, axis=0)
    inside = np.nonzero(np.abs(angle) * radius_m <= window_m)[0]
    keep = slice(max(inside[0] - 1, 0), inside[-1] + 2)
    return np.column_stack((radius_m * angle[keep], np.linalg.norm(loop[keep], axis=1) - radius_m)) * 1e3


def _meridian_panel(ax: Axes, ring: trimesh.Trimesh, measured: MeasuredDefect, reference_angle_rad: float,
                    defect: DefectShape) -> None:
    """The rolling surface across the groove through the defect's centre and in a defect-free
    meridian, around the defect (the whole section for a through-width notch)."""
    section, reference = meridian_section(ring, measured.angle_rad), meridian_section(ring, reference_angle_rad)
    if measured.axial_extent_m is None:
        z_range = (float(section[..., 1].min()), float(section[..., 1].max()))
    else:
        low, high = measured.axial_extent_m
        z_range = (1.5 * low - 0.5 * high, 1.5 * high - 0.5 * low)
    z = np.linspace(*z_range, 4001)
    radius = rolling_radius_m(section, z) * 1e3
    healthy = rolling_radius_m(reference, z) * 1e3
    ax.plot(z * 1e3, -healthy, color="0.5", lw=1.0, label="defect-free meridian")
    ax.plot(z * 1e3, -radius, "k-", lw=1.2, label="meridian through the defect centre")
    depth = measured.depth_m * 1e3
    top = -float(np.nanmin(healthy))
    if measured.axial_extent_m is not None:
        low, high = (v * 1e3 for v in measured.axial_extent_m)
        level = top + 0.15 * depth
        ax.annotate("", (low, level), (high, level), arrowprops={"arrowstyle": "<->", "color": NOTCH_COLOUR})
        spec = defect.describe().get("axial_width_mm", 2e3 * defect.half_width_m)
        ax.text(0.5 * (low + high), level + 0.05 * depth, f"across {high - low:.4f} mm (spec {spec:.4f})\n"
                f"centre z = {0.5 * (low + high):+.4f} mm (spec {defect.axial_offset_m * 1e3:+.4f})",
                ha="center", va="bottom", color=NOTCH_COLOUR, fontsize=9)
        ax.set_ylim(-float(np.nanmax(radius)) - 0.3 * depth, top + 0.6 * depth)
    ax.set_xlim(z_range[0] * 1e3, z_range[1] * 1e3)
    ax.set_xlabel("across the raceway, z (mm)")
    ax.set_ylabel("radius, outward down (mm)")
    ax.set_title("meridian section through the centre", fontsize=10)
    ax.legend(loc="lower left", fontsize=8)


def defect_picture(
    ring: trimesh.Trimesh,
    loop: np.ndarray,
    profile_points: np.ndarray | None,
    measured: MeasuredDefect,
    defect: DefectShape,
    raceway_radius_m: float,
    reference_angle_rad: float,
    title: str,
) -> bytes:
    """Left: the ring's facets around the defect seen from the axis. Middle: the section along the
    raceway at the defect's axial centre (``loop``; ``profile_points`` overlaid where given).
    Right: the meridian section across the raceway through its centre."""
    figure = Figure(figsize=(18.0, 6.0), dpi=110)
    grid = figure.add_gridspec(1, 3, width_ratios=(1.0, 1.6, 1.2))
    left, middle, right = (figure.add_subplot(grid[k]) for k in range(3))
    width_m = 2.0 * defect.half_width_m
    window = 2.0 * width_m
    radial = np.array([math.cos(measured.angle_rad), math.sin(measured.angle_rad), 0.0])
    tangent = np.array([-radial[1], radial[0], 0.0])
    centroids = ring.triangles_center
    along = np.abs(centroids @ tangent) < 4.0 * window
    if not defect.is_through:
        along &= np.abs(centroids[:, 2] - measured.centre_z_m) < 4.0 * window
    rolling_side = np.linalg.norm(centroids[:, :2], axis=1) < raceway_radius_m + 2.0 * defect.depth_m
    not_a_face = np.abs(ring.face_normals[:, 2]) < 0.99
    chosen = np.nonzero(along & rolling_side & not_a_face & (centroids @ radial > 0.0))[0]
    corners = ring.vertices[ring.faces[chosen]]
    half_span = math.asin(0.5 * measured.along_m / raceway_radius_m) + 1e-9
    offset = np.remainder(np.arctan2(corners[..., 1], corners[..., 0]) - measured.angle_rad + math.pi, 2.0 * math.pi) - math.pi
    in_defect = np.abs(offset) <= half_span
    if measured.axial_extent_m is not None:
        low, high = measured.axial_extent_m
        in_defect &= (corners[..., 2] >= low - 1e-9) & (corners[..., 2] <= high + 1e-9)
    in_defect = in_defect.all(axis=1)
    camera = _camera(radial + 0.35 * tangent + np.array([0.0, 0.0, 0.25]), np.array([0.0, 0.0, 1.0]))
    groups = [(chosen[~in_defect], PART_COLOURS["outer_ring"]), (chosen[in_defect], NOTCH_FACE_COLOUR)]
    shade(left, [(ring.submesh([faces], append=True), colour) for faces, colour in groups if faces.size], camera)
    left.set_axis_off()
    left.set_title(f"raceway within {4e3 * window:.2g} mm of the {defect.shape_name}, seen from inside (its faces red)",
                   fontsize=10)
    loop_radius = float(np.median(np.linalg.norm(loop, axis=1)))
    section = _local_section(loop, measured.angle_rad, loop_radius, window)
    depth = measured.depth_m * 1e3
    middle.fill_between(section[:, 0], -section[:, 1], -1.5 * depth, color="0.85", label="ring (section of the mesh)")
    middle.plot(section[:, 0], -section[:, 1], "k-", lw=1.2, label=f"mesh section z = {measured.centre_z_m * 1e3:+.4g} mm")
    if profile_points is not None:
        profile = _local_section(profile_points, measured.angle_rad, raceway_radius_m, window)
        middle.plot(profile[:, 0], -profile[:, 1], ".", color="tab:blue", ms=3, label="profile nodes")
    _dimensions(middle, measured, defect, 0.0, width_m, window)
    middle.set_xlabel(f"along the raceway from the {defect.shape_name} centre (mm)")
    middle.set_ylabel("radially outward is down (mm)")
    middle.legend(loc="lower left", fontsize=8)
    _meridian_panel(right, ring, measured, reference_angle_rad, defect)
    figure.suptitle(title)
    return _png(figure)


def _dimensions(axis, measured: MeasuredSection, defect: DefectShape, centre_m: float, spec_along_m: float,
                window_m: float) -> None:
    """The measured extent along and depth of a defect drawn as dimension arrows on its section (mm),
    each beside its specification; the axis limits and the equal aspect of a section."""
    depth, half, middle = measured.depth_m * 1e3, 0.5 * measured.along_m * 1e3, centre_m * 1e3
    arrows = {"arrowstyle": "<->", "color": NOTCH_COLOUR}
    axis.annotate("", (middle - half, 0.15 * depth), (middle + half, 0.15 * depth), arrowprops=arrows)
    axis.text(middle, 0.2 * depth, f"{defect.along_key.removesuffix('_mm')} {measured.along_m * 1e3:.4f} mm "
              f"(spec {spec_along_m * 1e3:.4f})", ha="center", va="bottom", color=NOTCH_COLOUR)
    axis.annotate("", (middle + 1.4 * half, 0.0), (middle + 1.4 * half, -depth), arrowprops=arrows)
    axis.text(middle + 1.5 * half, -0.5 * depth, f"depth {depth:.4f} mm\n(spec {defect.depth_m * 1e3:.4f})",
              va="center", color=NOTCH_COLOUR)
    axis.set_aspect("equal")
    axis.set_ylim(-1.5 * depth, 0.6 * depth)
    axis.set_xlim(-window_m * 1e3, window_m * 1e3)


def part_defect_picture(mesh: trimesh.Trimesh, section: np.ndarray, frame: tuple[np.ndarray, ...],
                        measured: MeasuredSection, defect: DefectShape, title: str) -> bytes:
    """An inner-ring or ball defect. Left: the part's facets around it seen from outside (red: the faces
    whose centres lie in its footprint, centred where it was measured). Right: the plane section through
    its centre (``section``: ``meshes.measure.part_defect_section``; ``frame``: its point, normal,
    tangent and curvature centre)."""
    point, normal, tangent, _ = frame
    figure = Figure(figsize=(13.0, 6.0), dpi=110)
    left, right = figure.add_subplot(1, 2, 1), figure.add_subplot(1, 2, 2)
    window = 4.0 * defect.half_width_m
    offsets = mesh.triangles_center - point
    chosen = np.nonzero((np.linalg.norm(offsets, axis=1) < 2.0 * window) & (offsets @ normal > -3.0 * defect.depth_m))[0]
    across = np.cross(normal, tangent)  # e_z for the inner ring: the footprint's axial coordinate is z_s + this
    along = offsets[chosen] @ tangent - measured.offset_m
    red = defect.covers(along, offsets[chosen] @ across + defect.axial_offset_m)
    colour = PART_COLOURS["inner_ring" if defect.part == "inner" else "balls"]
    camera = _camera(-normal + 0.35 * tangent - 0.25 * np.cross(normal, tangent), np.cross(tangent, normal))
    groups = [(chosen[~red], colour), (chosen[red], NOTCH_FACE_COLOUR)]
    shade(left, [(mesh.submesh([faces], append=True), c) for faces, c in groups if faces.size], camera)
    left.set_axis_off()
    left.set_title(f"{defect.part} surface within {2e3 * window:.2g} mm of the {defect.shape_name}, "
                   "seen from outside (its faces red)", fontsize=10)
    for segment in section * 1e3:
        right.plot(segment[:, 0], -segment[:, 1], "k-", lw=1.2)
    _dimensions(right, measured, defect, measured.offset_m, 2.0 * defect.half_width_m, window)
    right.set_xlabel(f"along the section from the {defect.shape_name} centre (mm)")
    right.set_ylabel("below the healthy surface (mm)")
    right.set_title("plane section through the centre (mesh)", fontsize=10)
    figure.suptitle(title)
    return _png(figure)
