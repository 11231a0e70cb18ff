"""Boussinesq influence coefficients and their discrete convolution by zero-padded FFT.

Surface displacement of an elastic half-space under a normal pressure p (Boussinesq), for two
bodies pressed together and summed (their combined normal displacement):

    u(x, y) = (η / π) ∬ p(ξ, ζ) / √((x-ξ)² + (y-ζ)²) dξ dζ,   η = (1-ν_I²)/E_I + (1-ν_II²)/E_II.

For a uniform unit pressure on the rectangle |ξ| <= c, |ζ| <= d (Love 1929, Phil. Trans. A 228)
the integral is the double difference of the primitive of 1/r,

    Φ(s, t) = s asinh(t/|s|) + t asinh(s/|t|)    (∂²Φ/∂s∂t = 1/√(s²+t²)),

    u(x, y) = (η/π) [Φ(x+c, y+d) - Φ(x-c, y+d) - Φ(x+c, y-d) + Φ(x-c, y-d)].

(The textbook form s ln(t + r) + t ln(s + r) differs from Φ by s ln|s| + t ln|t|, which cancels
in the double difference; Φ avoids the cancellation of ln(t + r) for t < 0.)

The convolution u_ij = Σ K_{i-k, j-l} p_kl over an n_x x n_y grid is done exactly (no periodic
wrap-around) by the discrete-convolution FFT of Liu, Wang & Liu 2000 (Wear 243, 101-111): the
kernel for offsets -(n-1)..(n-1) in wrap-around order in a 2n_x x 2n_y array, the pressure
zero-padded to the same size, product of their FFTs, the first n_x x n_y of the inverse.
"""

from __future__ import annotations

import numpy as np
from scipy import fft

from cases.geometry import BearingGeometry
from cases.hertz import contact_compliance_per_pa
from contact.grid import ContactGrid


def compliance_per_pa(geometry: BearingGeometry) -> float:
    """η = 2 (1 - ν²) / E (1/Pa): ball and ring of the case's one steel (``cases.hertz``)."""
    return contact_compliance_per_pa(geometry.elastic_modulus_pa, geometry.poisson_ratio)


def _primitive(s: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Φ(s, t) = s asinh(t/|s|) + t asinh(s/|t|), continuous with Φ = 0 on the axes' terms."""
    with np.errstate(divide="ignore", invalid="ignore"):
        first = np.where(s != 0.0, s * np.arcsinh(t / np.abs(s)), 0.0)
        second = np.where(t != 0.0, t * np.arcsinh(s / np.abs(t)), 0.0)
    return first + second


def rectangle_influence_m_per_pa(
    x_m: np.ndarray, y_m: np.ndarray, half_x_m: float, half_y_m: float, compliance_per_pa: float
) -> np.ndarray:
    """Combined normal displacement (m) at (x, y) per pascal of uniform pressure on |ξ|<=c, |ζ|<=d.

    ``compliance_per_pa`` is η above (2 (1 - ν²) / E for two bodies of one steel).
    """
    c, d = half_x_m, half_y_m
    total = (
        _primitive(x_m + c, y_m + d)
        - _primitive(x_m - c, y_m + d)
        - _primitive(x_m + c, y_m - d)
        + _primitive(x_m - c, y_m - d)
    )
    return compliance_per_pa / np.pi * total


class Convolver:
    """u = K * p on one grid: the kernel's FFT computed once, then two real FFTs per product."""

    def __init__(self, grid: ContactGrid, compliance_per_pa: float) -> None:
        nx, ny = grid.shape
        offsets_x = np.concatenate((np.arange(nx), [0], np.arange(-nx + 1, 0))) * grid.cell_rolling_m
        offsets_y = np.concatenate((np.arange(ny), [0], np.arange(-ny + 1, 0))) * grid.cell_axial_m
        kernel = rectangle_influence_m_per_pa(
            offsets_x[:, None],
            offsets_y[None, :],
            0.5 * grid.cell_rolling_m,
            0.5 * grid.cell_axial_m,
            compliance_per_pa,
        )
        kernel[nx, :] = 0.0  # offset ±n never occurs between two cells of the grid
        kernel[:, ny] = 0.0
        self.shape = (nx, ny)
        self._padded = (2 * nx, 2 * ny)
        self._kernel_spectrum = fft.rfft2(kernel, workers=1)

    def __call__(self, pressure_pa: np.ndarray) -> np.ndarray:
        """Displacement (m) at every cell centre from the cell pressures (Pa), shape (n_x, n_y).

        The 2D transforms are split by axis so that the zero rows of the padded pressure are
        never transformed along y and the unused rows of the result never transformed back.
        """
        nx, ny = self.shape
        spectrum = fft.fft(fft.rfft(pressure_pa, n=2 * ny, axis=1, workers=1), n=2 * nx, axis=0, workers=1)
        spectrum *= self._kernel_spectrum
        rows = fft.ifft(spectrum, axis=0, workers=1)[:nx]
        return fft.irfft(rows, n=2 * ny, axis=1, workers=1)[:, :ny]
