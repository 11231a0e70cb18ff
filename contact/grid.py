"""The contact-plane grid: uniform rectangular cells, pressure and gap at the cell centres.

Frame of the contact (tangent plane of the raceway at the ball's nominal contact point):
x along the rolling direction (positive in the direction of cage rotation, x = R_o (θ - θ_j)
on the outer raceway), y across the groove (the bearing axis z for α = 0), origin below the
ball centre. Arrays are indexed [i_x, j_y]. Metres.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from cases.errors import CaseError


@dataclass(frozen=True)
class GridSettings:
    """How fine the grid is: cells along x (rolling) and y (across the groove).

    ``extent`` is the domain half-length in units of the contact's own size along each axis:
    Hertz semi-axes for a load-controlled solve, the rigid-overlap semi-axes for an
    approach-controlled one (see ``grid_around``).
    """

    rolling_cells: int = 128
    axial_cells: int = 128
    extent: float = 1.2

    def __post_init__(self) -> None:
        for name in ("rolling_cells", "axial_cells"):
            value = getattr(self, name)
            if not isinstance(value, int) or not 8 <= value <= 4096:
                raise CaseError(f"contact.{name}: {value!r} is outside the allowed range [8, 4096]")
        if not 1.0 < self.extent <= 4.0:
            raise CaseError(f"contact.extent: {self.extent!r} is outside the allowed range (1, 4]")

    def halved(self) -> GridSettings:
        """The same domain with cells half as long along both axes."""
        return GridSettings(2 * self.rolling_cells, 2 * self.axial_cells, self.extent)


@dataclass(frozen=True)
class ContactGrid:
    """``rolling_cells`` x ``axial_cells`` cells covering |x - centre_rolling_m| <= half_rolling_m,
    |y| <= half_axial_m (the centre moves off the ball by a fraction of a cell to put a defect
    edge on a cell boundary, ``contact.sweep``)."""

    rolling_cells: int
    axial_cells: int
    half_rolling_m: float
    half_axial_m: float
    centre_rolling_m: float = 0.0

    @property
    def cell_rolling_m(self) -> float:
        return 2.0 * self.half_rolling_m / self.rolling_cells

    @property
    def cell_axial_m(self) -> float:
        return 2.0 * self.half_axial_m / self.axial_cells

    @property
    def cell_area_m2(self) -> float:
        return self.cell_rolling_m * self.cell_axial_m

    @property
    def shape(self) -> tuple[int, int]:
        return (self.rolling_cells, self.axial_cells)

    @property
    def rolling_m(self) -> np.ndarray:
        """x of the cell centres (m)."""
        return (np.arange(self.rolling_cells) + 0.5) * self.cell_rolling_m - self.half_rolling_m + self.centre_rolling_m

    @property
    def axial_m(self) -> np.ndarray:
        """y of the cell centres (m)."""
        return (np.arange(self.axial_cells) + 0.5) * self.cell_axial_m - self.half_axial_m


def boundary_on(grid: ContactGrid, rolling_m: float) -> ContactGrid:
    """The grid moved along x by less than half a cell so that ``rolling_m`` is a cell boundary."""
    cell = grid.cell_rolling_m
    start = -grid.half_rolling_m + grid.centre_rolling_m
    offset = rolling_m - start - round((rolling_m - start) / cell) * cell
    return replace(grid, centre_rolling_m=grid.centre_rolling_m + offset)


def grid_around(settings: GridSettings, rolling_size_m: float, axial_size_m: float) -> ContactGrid:
    """The grid of ``settings`` over ± extent x (rolling_size_m, axial_size_m)."""
    return ContactGrid(
        settings.rolling_cells,
        settings.axial_cells,
        settings.extent * rolling_size_m,
        settings.extent * axial_size_m,
    )
