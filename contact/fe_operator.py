"""The combined compliance of ball and notched ring on one contact grid: Love's half-space plus the
notch's walls by finite elements.

    u = K_Love * p + Oᵀ C_walls (O p / ℓ) / Δx

``K_Love * p``: ``contact.influence.Convolver`` (ball and ring as half-spaces, η = 2 (1 - ν²)/E);
``C_walls``: what the notch's walls add to the ring's compliance, notched minus intact FE ring
(``contact.fe_compliance.ModeCompliance.walls_kernel``), between the FE strips along x (cells of
the section, in the ring's frame) and offsets j across the groove (the grid's own cells);
``O[b, i]``: the length of contact cell i inside strip b (the contact grid moves with the ball, the
strips stay with the ring), so ``O p / ℓ`` is each strip's mean pressure and ``Oᵀ u / Δx`` each
cell's mean displacement. The operator is symmetric positive definite like K_Love when ℓ_b C_walls
is symmetric (reciprocity) and adds compliance (the walls give way).
"""

from __future__ import annotations

import numpy as np
from scipy import fft

from contact.grid import ContactGrid
from contact.influence import Convolver

MODEL = "contact (FE walls)"
"""The name a ``SolverError`` gives as its model when the compliance is the FE one."""


class WallsKernel:
    """C_walls of one defect on one grid's cells across the groove, its y-spectrum computed once."""

    def __init__(self, kernel_baj: np.ndarray, edges_m: np.ndarray, surface: np.ndarray) -> None:
        strips, _, cross = kernel_baj.shape
        wrapped = np.concatenate((kernel_baj, np.zeros((strips, strips, 1)), kernel_baj[:, :, :0:-1]), axis=2)
        self.spectrum = fft.rfft(wrapped, axis=2)  # [b, a, ω], offsets -(n-1)..(n-1) in wrap-around order
        self.cross = cross
        self.low_m = edges_m[:-1][surface]
        self.high_m = edges_m[1:][surface]

    def overlap_m(self, cell_low_m: np.ndarray, cell_high_m: np.ndarray) -> np.ndarray:
        """O[b, i]: length of cell i (ring frame, m) inside strip b."""
        low = np.maximum(self.low_m[:, None], cell_low_m[None, :])
        high = np.minimum(self.high_m[:, None], cell_high_m[None, :])
        return np.clip(high - low, 0.0, None)


class WallsConvolver:
    """u = K_Love * p + the walls' part, for the grid of a ball whose contact point sits
    ``position_m`` (arc length at R_o) from the defect's centre; callable like ``Convolver``."""

    model = MODEL

    def __init__(self, love: Convolver, walls: WallsKernel, grid: ContactGrid, position_m: float) -> None:
        if grid.axial_cells != walls.cross:
            raise ValueError(f"the walls' kernel has {walls.cross} cells across, the grid {grid.axial_cells}")
        centres = position_m + grid.rolling_m
        overlap = walls.overlap_m(centres - 0.5 * grid.cell_rolling_m, centres + 0.5 * grid.cell_rolling_m)
        touched = overlap.any(axis=1)
        self.love = love
        self.shape = love.shape
        self._overlap = overlap[touched]
        self._mean = self._overlap / (walls.high_m - walls.low_m)[touched, None]
        self._spectrum = walls.spectrum[np.ix_(touched, touched)]
        self._cell_m = grid.cell_rolling_m

    def walls(self, pressure_pa: np.ndarray) -> np.ndarray:
        """The walls' part of the displacement (m) at every cell."""
        _, cross = self.shape
        strip_pressure = fft.rfft(self._mean @ pressure_pa, n=2 * cross, axis=1)
        strips = fft.irfft(np.einsum("baw,aw->bw", self._spectrum, strip_pressure), n=2 * cross, axis=1)[:, :cross]
        return self._overlap.T @ strips / self._cell_m

    def __call__(self, pressure_pa: np.ndarray) -> np.ndarray:
        """Displacement (m) at every cell centre from the cell pressures (Pa), shape (n_x, n_y)."""
        return self.love(pressure_pa) + self.walls(pressure_pa)
