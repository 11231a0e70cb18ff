"""Triangles of a structured vertex grid, the shared connectivity of revolved rings and the band."""

from __future__ import annotations

import numpy as np


def grid_triangles(rows: int, cols: int, wrap_rows: bool) -> np.ndarray:
    """Two triangles per cell of a row-major (rows x cols) vertex grid.

    Columns always close (col cols-1 joins col 0); rows close too if ``wrap_rows``. For vertex
    (i, k), the cell's triangles are (i,k), (i+1,k), (i,k+1) and (i+1,k), (i+1,k+1), (i,k+1):
    their normal is (row direction) x (column direction).
    """
    row = np.arange(rows if wrap_rows else rows - 1)[:, None]
    col = np.arange(cols)[None, :]
    following_row, following_col = (row + 1) % rows, (col + 1) % cols
    a = (row * cols + col).ravel()
    b = (following_row * cols + col).ravel()
    c = (row * cols + following_col).ravel()
    d = (following_row * cols + following_col).ravel()
    return np.concatenate((np.column_stack((a, b, c)), np.column_stack((b, d, c))))
