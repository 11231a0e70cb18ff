"""The outer raceway's deviation from its healthy surface, sampled on a ball's contact grid.

A deviation source is any callable ``(angle_rad, axial_m) -> deviation_m`` (arrays broadcast):
the radial depth of the raceway below its healthy surface at angle θ (frame of ``cases``) and
axial position z, positive = material removed (it widens the gap). Two sources:

- ``height_field_deviation``: the ring's mesh ray-cast onto an angle grid
  (``meshes.heightfield``), the geometry the multibody model reads; z = r_g sin ψ;
- ``shape_deviation``: the defect shapes' own depth function (``cases`` ``depth_at``), exact
  edges, for checking the first.

On the grid of a ball whose contact point sits at θ_b, cell (x, y) lies at θ = θ_b + x / R_o
(x arc length at R_o) and z = y.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

import numpy as np

from cases.defect_shape import DefectShape
from cases.geometry import BearingGeometry
from contact.grid import ContactGrid

if TYPE_CHECKING:  # the height field is only read through its attributes
    from meshes.heightfield import HeightField

RacewayDeviation = Callable[[np.ndarray, np.ndarray], np.ndarray]


def shape_deviation(geometry: BearingGeometry, defects: Sequence[DefectShape]) -> RacewayDeviation:
    """The deepest of the defects' ``depth_at`` at (θ, z) on the outer raceway (m)."""
    radius_m = geometry.outer_raceway_radius_m

    def deviation_m(angle_rad: np.ndarray, axial_m: np.ndarray) -> np.ndarray:
        depth = np.zeros(np.broadcast_shapes(np.shape(angle_rad), np.shape(axial_m)))
        for defect in defects:
            depth = np.maximum(depth, defect.depth_at(angle_rad, axial_m, radius_m))
        return depth

    return deviation_m


def height_field_deviation(field: HeightField) -> RacewayDeviation:
    """The mesh's deviation d(θ, ψ) along the torus normal at ψ = arcsin(z / r_g) (m)."""

    def deviation_m(angle_rad: np.ndarray, axial_m: np.ndarray) -> np.ndarray:
        across = np.arcsin(np.clip(np.asarray(axial_m, dtype=float) / field.groove_radius_m, -1.0, 1.0))
        return field.deviation_m(angle_rad, across)

    return deviation_m


def deviation_on_grid(
    grid: ContactGrid, deviation: RacewayDeviation, ball_angle_rad: float, raceway_radius_m: float
) -> np.ndarray:
    """The deviation (m) at the cell centres of the grid of a ball at θ_b, shape (n_x, n_y)."""
    angle = ball_angle_rad + grid.rolling_m[:, None] / raceway_radius_m
    axial = np.broadcast_to(grid.axial_m[None, :], grid.shape)
    return np.asarray(deviation(np.broadcast_to(angle, grid.shape), axial), dtype=float)
