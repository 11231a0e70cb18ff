"""Notches measured back from geometry alone: a closed polyline or a plane section of a mesh.

Uses nothing from the builders: the raceway radius is the median radius of the polyline,
a notch is a run of points more than ``min_depth_m`` outside it, its depth is the largest
excursion, its edges are where the polyline crosses half that depth, its width the chord
between the edges on the raceway circle and its angle their midpoint (frame of ``cases``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import trimesh

from meshes.profile import RacewayProfile
from meshes.sections import raceway_loop

MIN_DEPTH_M = 1e-6


@dataclass(frozen=True)
class MeasuredNotch:
    """A notch as measured: centre angle (rad, in [-π, π)), chord width and depth (m)."""

    angle_rad: float
    width_m: float
    depth_m: float

    @property
    def angle_deg(self) -> float:
        return math.degrees(self.angle_rad)


def _crossing_angle(points: np.ndarray, excess: np.ndarray, order: np.ndarray, level: float) -> float:
    """Polar angle where the path through ``order`` first rises above ``level``, interpolated."""
    rising = np.nonzero(excess[order] > level)[0][0]
    a, b = order[rising - 1], order[rising]
    t = (level - excess[a]) / (excess[b] - excess[a])
    x, y = points[a] + t * (points[b] - points[a])
    return math.atan2(y, x)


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
        entry = _crossing_angle(points, excess, forward, 0.5 * depth)
        leaving = _crossing_angle(points, excess, forward[::-1], 0.5 * depth)
        span = (leaving - entry) % (2.0 * math.pi)
        centre = math.remainder(entry + 0.5 * span, 2.0 * math.pi)
        notches.append(MeasuredNotch(centre, 2.0 * reference * math.sin(0.5 * span), depth))
    return notches


def measure_mesh_notches(
    mesh: trimesh.Trimesh, z_m: float = 0.0, min_depth_m: float = MIN_DEPTH_M
) -> list[MeasuredNotch]:
    """Notches of the raceway loop where the plane z = ``z_m`` cuts an outer ring or a band."""
    return notches_in_polyline(raceway_loop(mesh, z_m), min_depth_m)


def measure_profile_notches(profile: RacewayProfile, min_depth_m: float = MIN_DEPTH_M) -> list[MeasuredNotch]:
    """Notches of a profile, from its points alone."""
    return notches_in_polyline(profile.points_m, min_depth_m)
