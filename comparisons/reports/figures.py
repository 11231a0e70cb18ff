"""Figures like the paper's: acceleration in time and frequency (Fig. 4), phase trajectories and
shaft-centre orbit (Figs. 13-18). Headless (Agg); files written atomically."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from cases.atomic_io import write_with_atomic  # noqa: E402
from cases.case import Case  # noqa: E402
from cases.response import Response  # noqa: E402
from comparisons.signals.spectra import amplitude_spectrum  # noqa: E402

SPECTRUM_LIMIT_ORDERS = 8.5  # spectra are drawn up to 8.5 f_o, on a log scale


def save_figure(figure: Figure, path: Path) -> Path:
    """Write ``figure`` as PNG atomically and close it."""
    try:
        return write_with_atomic(path, lambda temporary: figure.savefig(temporary, dpi=110, format="png"))
    finally:
        plt.close(figure)


TRAJECTORY_POINTS = 8000  # a phase trajectory or orbit is drawn with at most this many points


def steady_samples(response: Response, case: Case, max_points: int | None = None) -> np.ndarray:
    """Indices of the samples after the transient, thinned to at most ``max_points`` for drawing.

    At 100 kHz a 0.3 s trajectory has 30 000 points; every third one still draws the ~2 kHz
    ringing with > 15 points per cycle, and layout and rendering get several times faster.
    """
    indices = np.flatnonzero(response.t_s >= case.simulation.transient_s)
    if max_points is None or len(indices) <= max_points:
        return indices
    return indices[:: int(np.ceil(len(indices) / max_points))]


def time_and_spectrum_figure(response: Response, case: Case) -> Figure:
    """Fig. 4 layout: acceleration along x and y over a few ball-pass periods, and its spectrum."""
    figure, axes = plt.subplots(2, 2, figsize=(11, 6.5), constrained_layout=True)
    f_o = case.outer_race_frequency_hz
    steady = steady_samples(response, case)
    shown = steady[response.t_s[steady] < case.simulation.transient_s + 5.0 / f_o]
    for row, direction in enumerate(("x", "y")):
        acceleration = response.acceleration_m_s2(direction)
        axes[row, 0].plot(response.t_s[shown], acceleration[shown], lw=0.7)
        axes[row, 0].set(xlabel="time (s)", ylabel=f"a_{direction} (m/s²)", title=f"{direction}: time response (5 ball passes)")
        spectrum = amplitude_spectrum(acceleration, response.sampling_rate_hz, case.simulation.transient_s)
        band = spectrum.frequencies_hz <= SPECTRUM_LIMIT_ORDERS * f_o
        axes[row, 1].semilogy(spectrum.frequencies_hz[band], spectrum.amplitudes[band], lw=0.8)
        for order in range(1, int(SPECTRUM_LIMIT_ORDERS) + 1):
            axes[row, 1].axvline(order * f_o, color="0.75", lw=0.6, ls="--", zorder=0)
        axes[row, 1].set(xlabel="frequency (Hz)", ylabel=f"|A_{direction}| (m/s²)",
                         title=f"{direction}: spectrum (dashed: n f_o)")
    figure.suptitle(f"{case.name}: {response.model} model, f_o = {f_o:.2f} Hz")
    return figure


def phase_and_orbit_figure(response: Response, case: Case) -> Figure:
    """Figs. 13-18 layout: (x, v_x), (y, v_y) and the shaft-centre orbit after the transient."""
    figure, axes = plt.subplots(1, 3, figsize=(13, 4.2), constrained_layout=True)
    steady = steady_samples(response, case, TRAJECTORY_POINTS)
    x_um, y_um = response.x_m[steady] * 1e6, response.y_m[steady] * 1e6
    vx, vy = response.vx_m_s[steady] * 1e3, response.vy_m_s[steady] * 1e3
    axes[0].plot(x_um, vx, lw=0.4)
    axes[0].set(xlabel="x (µm)", ylabel="v_x (mm/s)", title="phase trajectory, horizontal (x)")
    axes[1].plot(y_um, vy, lw=0.4)
    axes[1].set(xlabel="y (µm)", ylabel="v_y (mm/s)", title="phase trajectory, vertical (y)")
    axes[2].plot(x_um, y_um, lw=0.4)
    axes[2].set(xlabel="x (µm)", ylabel="y (µm)", title="shaft-centre orbit")
    figure.suptitle(f"{case.name}: {response.model} model")
    return figure
