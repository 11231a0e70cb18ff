"""The cross-section of the ring around a through notch, meshed for the finite-element compliance.

A through notch is the same at every position across the groove, so the ring near it is the
x-z section below extruded along y (``contact.fe_compliance`` expands the y dependence in
Fourier modes). Frame: x along the rolling direction, arc length at R_o from the notch centre
(the ring's curvature over the ±0.5 mm modelled is 1/R_o = 1/26 mm and left out, as the
half-space leaves it out); z normal to the raceway, 0 on it, negative into the ring (m).

The section is the block |x| <= L_x, -H <= z <= 0 less the notch (entry <= x <= exit,
z > -depth): a structured graded grid of right triangles (each grid rectangle halved, the
diagonals mirrored about x = 0). Along x the lines are the load cells' boundaries and midpoints
(``load_cell_edges_m``: cells of ``edge_cell_m`` at each wall growing by ``growth`` to ``cell_m``,
out to ``reach_m``, then growing to the block's side; two quadratic elements per cell: with one,
the strips' self-compliance is 2.1-3.0 % low against the closed-form half-space, with two
0.6-0.9 %); along z the same progression down from the raceway and up from the notch's bottom.
Why a structured grid and not a mesher: the notch's four corners are its only singular points
and a grid graded towards them and the raceway resolves them with elements whose sides are the
load cells' edges (the strip loads are then integrated exactly); and the notch's interior is a
region of the same grid (``notch_elements``), so the intact ring is the same mesh with those
elements and the difference of the two compliances carries no meshing noise.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from skfem import MeshTri

from cases.errors import CaseError


@dataclass(frozen=True)
class SectionSettings:
    """How the section is graded (m): the load cells along x and the block around them.

    ``edge_cell_m`` at each notch wall, growing by ``growth`` up to ``cell_m``; cells reach
    ``reach_m`` from the notch centre (beyond it no ball's contact grid reaches); the block is
    ``side_m`` from the notch centre to each side and ``depth_m`` deep, its elements growing by
    ``far_growth`` beyond the cells."""

    edge_cell_m: float = 2.5e-6
    cell_m: float = 10e-6
    growth: float = 1.3
    reach_m: float = 0.40e-3
    side_m: float = 4e-3
    depth_m: float = 4e-3
    far_growth: float = 1.5

    def __post_init__(self) -> None:
        if not 0.0 < self.edge_cell_m <= self.cell_m:
            raise CaseError(f"contact.fe.edge_cell_m: {self.edge_cell_m!r} is outside the allowed range (0, cell_m]")
        for name in ("growth", "far_growth"):
            value = getattr(self, name)
            if not 1.0 < value <= 2.0:
                raise CaseError(f"contact.fe.{name}: {value!r} is outside the allowed range (1, 2]")
        if not self.reach_m < self.side_m or not self.reach_m < self.depth_m:
            raise CaseError(f"contact.fe.reach_m: {self.reach_m!r} must be inside the block (side, depth)")

    def refined(self) -> SectionSettings:
        """Every cell and element half as long (the same block)."""
        return SectionSettings(0.5 * self.edge_cell_m, 0.5 * self.cell_m, self.growth, self.reach_m, self.side_m,
                               self.depth_m, self.far_growth)

    def larger_block(self) -> SectionSettings:
        """The same cells in a block twice as wide and deep (the far field's check)."""
        return SectionSettings(self.edge_cell_m, self.cell_m, self.growth, self.reach_m, 2 * self.side_m,
                               2 * self.depth_m, self.far_growth)


def graded_steps_m(first_m: float, largest_m: float, growth: float, length_m: float) -> np.ndarray:
    """Steps starting at ``first_m``, each ``growth`` x the last up to ``largest_m``, that add up
    to ``length_m`` exactly (the last steps stretched evenly)."""
    steps: list[float] = []
    total, step = 0.0, first_m
    while total + step < length_m - 0.5 * step:
        steps.append(step)
        total += step
        step = min(step * growth, largest_m)
    steps = steps or [length_m]
    scale = length_m / sum(steps)
    return np.asarray(steps) * scale


def _outward(start_m: float, steps: np.ndarray, direction: float) -> np.ndarray:
    return start_m + direction * np.concatenate(([0.0], np.cumsum(steps)))


def _mirrored_tensor(x: np.ndarray, z: np.ndarray) -> MeshTri:
    """Right triangles on the x-z grid, every rectangle's diagonal mirrored about x = 0 (so a
    section symmetric about the notch centre is meshed symmetrically)."""
    columns, rows = np.meshgrid(np.arange(x.size - 1), np.arange(z.size - 1), indexing="ij")
    columns, rows = columns.ravel(), rows.ravel()
    node = lambda i, j: i * z.size + j  # noqa: E731 (the grid's node numbering)
    a, b, c, d = node(columns, rows), node(columns + 1, rows), node(columns + 1, rows + 1), node(columns, rows + 1)
    right = 0.5 * (x[columns] + x[columns + 1]) > 0.0
    first = np.where(right, [a, b, c], [a, b, d])
    second = np.where(right, [a, c, d], [b, c, d])
    points = np.array(np.meshgrid(x, z, indexing="ij")).reshape(2, -1)
    return MeshTri(points, np.hstack((first, second)))


@dataclass(frozen=True)
class NotchSection:
    """The meshed section: ``mesh`` (metres), the load cells' x boundaries on the raceway either side
    of the notch (``load_cell_edges_m``: ascending, the notch's cells excluded by ``cell_is_surface``),
    the notch's interior elements and the notch itself."""

    mesh: MeshTri
    load_cell_edges_m: np.ndarray
    cell_is_surface: np.ndarray
    notch_elements: np.ndarray
    entry_m: float
    exit_m: float
    depth_m: float


def notch_section(entry_m: float, exit_m: float, notch_depth_m: float, settings: SectionSettings) -> NotchSection:
    """The graded section of the block around a through notch from ``entry_m`` to ``exit_m`` (x, m),
    ``notch_depth_m`` deep."""
    if not entry_m < exit_m or not 0.0 < notch_depth_m < settings.depth_m:
        raise CaseError(f"contact.fe: notch {entry_m!r}..{exit_m!r} m, depth {notch_depth_m!r} m is not inside the block")
    s = settings
    near = graded_steps_m(s.edge_cell_m, s.cell_m, s.growth, s.reach_m - exit_m)
    far = graded_steps_m(near[-1] * s.far_growth, s.side_m, s.far_growth, s.side_m - s.reach_m)
    outside = np.concatenate((near, far))
    inside = graded_steps_m(s.edge_cell_m, s.cell_m, s.growth, 0.5 * (exit_m - entry_m))
    right = _outward(exit_m, outside, 1.0)
    left = _outward(entry_m, outside, -1.0)
    middle = np.concatenate((_outward(entry_m, inside, 1.0), _outward(exit_m, inside, -1.0)))
    x = np.unique(np.round(np.concatenate((left, middle, right)), 15))
    half = graded_steps_m(s.edge_cell_m, s.cell_m, s.growth, 0.5 * notch_depth_m)
    below = graded_steps_m(s.edge_cell_m, s.depth_m, s.far_growth, s.depth_m - notch_depth_m)
    z = np.unique(np.round(np.concatenate((_outward(0.0, half, -1.0), _outward(-notch_depth_m, half, 1.0),
                                           _outward(-notch_depth_m, below, -1.0))), 15))
    cells = x[(x >= -s.reach_m - 1e-15) & (x <= s.reach_m + 1e-15)]
    x = np.union1d(x, 0.5 * (cells[1:] + cells[:-1]))  # two elements along each load cell
    mesh = _mirrored_tensor(x, z)
    centres = mesh.p[:, mesh.t].mean(axis=1)
    in_notch = (centres[0] > entry_m) & (centres[0] < exit_m) & (centres[1] > -notch_depth_m)
    mid = 0.5 * (cells[1:] + cells[:-1])
    surface = (mid < entry_m) | (mid > exit_m)
    return NotchSection(mesh, cells, surface, np.flatnonzero(in_notch), float(entry_m), float(exit_m),
                        float(notch_depth_m))
