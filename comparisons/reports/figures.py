"""Figures like the paper's: acceleration in time and frequency (Fig. 4), phase trajectories and
shaft-centre orbit (Figs. 13-18). Headless (Agg); files written atomically.

Drawing cost does not grow with the run's length: the time panels show five ball passes, the
trajectories at most ``TRAJECTORY_PERIODS`` ball passes after the transient thinned to
``TRAJECTORY_POINTS``, and a spectrum is computed once per signal over at most the last
``SPECTRUM_SAMPLES`` samples (on a fast FFT length) and drawn through
:func:`peak_preserving_points`, the extremes of each of ``SPECTRUM_COLUMNS`` columns, which draws
like every bin at the figures' width (about 600 pixels per panel).
"""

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
from cases.signal_checks import first_sample_at  # noqa: E402
from comparisons.signals.spectra import Spectrum, amplitude_spectrum  # noqa: E402

SPECTRUM_LIMIT_ORDERS = 8.5  # spectra are drawn up to 8.5 f_o, on a log scale
SPECTRUM_COLUMNS = 1500  # a drawn spectrum keeps the lowest and highest bin of each of this many columns
SPECTRUM_SAMPLES = 2**18  # ... over at most this many samples (2.6 s at 100 kHz: 0.38 Hz bins, 2400 up to
# 8.5 f_o, more than the columns): the lines stand as high as in a longer record; the floor between
# them, the Hann window's leakage from the lines, stands higher (about 10 x against a 10 s record)
TRAJECTORY_POINTS = 8000  # a phase trajectory or orbit is drawn with at most this many points
TRAJECTORY_PERIODS = 20  # ... over at most this many ball-pass periods after the transient


MARGINS_IN = (0.85, 0.25, 0.7, 0.6)  # left, right, top, bottom (inches): tick labels, axis labels, titles
GAPS_IN = (0.95, 0.8)  # between columns and between rows (inches): a y label and a title with an x label


def figure_grid(rows: int, columns: int, width_in: float, row_height_in: float) -> tuple[Figure, np.ndarray]:
    """``rows`` x ``columns`` axes (always a 2-D array) on a figure ``width_in`` wide with rows
    ``row_height_in`` high, on fixed margins and gaps, titles at a fixed height above each axes:
    constrained layout and matplotlib's automatic title position measured every tick label at each
    save and made drawing a figure about 3 x dearer (no axes here has labels above it)."""
    height_in = rows * row_height_in
    with plt.rc_context({"axes.titley": 1.0}):
        figure, axes = plt.subplots(rows, columns, figsize=(width_in, height_in), squeeze=False)
    left, right, top, bottom = MARGINS_IN
    column_gap, row_gap = GAPS_IN
    axes_width = (width_in - left - right - (columns - 1) * column_gap) / columns
    axes_height = (height_in - top - bottom - (rows - 1) * row_gap) / rows
    figure.subplots_adjust(left=left / width_in, right=1.0 - right / width_in, top=1.0 - top / height_in,
                           bottom=bottom / height_in, wspace=column_gap / axes_width, hspace=row_gap / axes_height)
    return figure, axes


def save_figure(figure: Figure, path: Path) -> Path:
    """Write ``figure`` as PNG atomically and close it."""
    try:
        return write_with_atomic(path, lambda temporary: figure.savefig(temporary, dpi=110, format="png"))
    finally:
        plt.close(figure)


def steady_samples(response: Response, case: Case, max_points: int | None = None,
                   periods: float | None = None) -> np.ndarray:
    """Indices of the samples after the transient, over at most ``periods`` ball-pass periods,
    thinned to at most ``max_points`` for drawing.

    At 100 kHz a 0.2 s trajectory has 20 000 points; every third one still draws the ~2 kHz
    ringing with > 15 points per cycle, and layout and rendering get several times faster. A
    longer run repeats the same ball passes: thinning all of it would draw chords across the
    ringing (every 128th sample of a 10 s run), so it is cut to ``periods`` first.
    """
    start = first_sample_at(case.simulation.transient_s, response.sampling_rate_hz)
    stop = len(response.t_s)
    if periods is not None:
        stop = min(stop, start + int(np.ceil(periods / case.outer_race_frequency_hz * response.sampling_rate_hz)))
    step = 1 if max_points is None else max(1, int(np.ceil((stop - start) / max_points)))
    return np.arange(start, stop, step)


def peak_preserving_points(spectrum: Spectrum, columns: int = SPECTRUM_COLUMNS) -> Spectrum:
    """The bins to draw: the lowest and the highest of each of ``columns`` groups of consecutive
    bins, so that every line peak and every trough between them is drawn where it is."""
    count = len(spectrum.amplitudes)
    if count <= 2 * columns:
        return spectrum
    group = -(-count // columns)
    groups = -(-count // group)
    padded = np.pad(spectrum.amplitudes, (0, groups * group - count), mode="edge").reshape(groups, group)
    offsets = group * np.arange(groups)
    keep = np.unique(np.minimum(np.concatenate([offsets + np.argmin(padded, axis=1),
                                                offsets + np.argmax(padded, axis=1)]), count - 1))
    return Spectrum(spectrum.frequencies_hz[keep], spectrum.amplitudes[keep])


def fast_fft_length(count: int) -> int:
    """The largest 2^a 3^b 5^c <= ``count`` (an FFT of a length with a large prime factor is many
    times slower; a display spectrum may drop the last < 2 % of its samples)."""
    best, power2 = 1, 1
    while power2 <= count:
        power3 = power2
        while power3 <= count:
            power5 = power3
            while power5 * 5 <= count:
                power5 *= 5
            best = max(best, power5)
            power3 *= 3
        power2 *= 2
    return best


def display_spectrum(signal: np.ndarray, sampling_rate_hz: float, start_s: float, limit_hz: float) -> Spectrum:
    """Amplitude spectrum of the last ``SPECTRUM_SAMPLES`` samples of ``signal`` at most, none before
    ``start_s`` (s), over a fast FFT length, up to ``limit_hz`` (Hz), reduced to the points worth
    drawing (:func:`peak_preserving_points`)."""
    first = max(first_sample_at(start_s, sampling_rate_hz), len(signal) - SPECTRUM_SAMPLES)
    values = np.asarray(signal)[first : first + fast_fft_length(len(signal) - first)]
    return peak_preserving_points(amplitude_spectrum(values, sampling_rate_hz).band(0.0, limit_hz))


def time_and_spectrum_figure(response: Response, case: Case) -> Figure:
    """Fig. 4 layout: acceleration along x and y over a few ball-pass periods, and its spectrum."""
    figure, axes = figure_grid(2, 2, 11.0, 3.25)
    f_o = case.outer_race_frequency_hz
    shown = steady_samples(response, case, periods=5.0)
    for row, direction in enumerate(("x", "y")):
        acceleration = response.acceleration_m_s2(direction)
        axes[row, 0].plot(response.t_s[shown], acceleration[shown], lw=0.7)
        axes[row, 0].set(xlabel="time (s)", ylabel=f"a_{direction} (m/s²)", title=f"{direction}: time response (5 ball passes)")
        spectrum = display_spectrum(acceleration, response.sampling_rate_hz, case.simulation.transient_s,
                                    SPECTRUM_LIMIT_ORDERS * f_o)
        axes[row, 1].semilogy(spectrum.frequencies_hz, spectrum.amplitudes, lw=0.8)
        for order in range(1, int(SPECTRUM_LIMIT_ORDERS) + 1):
            axes[row, 1].axvline(order * f_o, color="0.75", lw=0.6, ls="--", zorder=0)
        axes[row, 1].set(xlabel="frequency (Hz)", ylabel=f"|A_{direction}| (m/s²)",
                         title=f"{direction}: spectrum (dashed: n f_o)")
    figure.suptitle(f"{case.name}: {response.model} model, f_o = {f_o:.2f} Hz")
    return figure


def phase_and_orbit_figure(response: Response, case: Case) -> Figure:
    """Figs. 13-18 layout: (x, v_x), (y, v_y) and the shaft-centre orbit after the transient."""
    figure, row = figure_grid(1, 3, 13.0, 4.2)
    axes = row[0]
    steady = steady_samples(response, case, TRAJECTORY_POINTS, TRAJECTORY_PERIODS)
    x_um, y_um = response.x_m[steady] * 1e6, response.y_m[steady] * 1e6
    vx, vy = response.vx_m_s[steady] * 1e3, response.vy_m_s[steady] * 1e3
    axes[0].plot(x_um, vx, lw=0.4)
    axes[0].set(xlabel="x (µm)", ylabel="v_x (mm/s)", title="phase trajectory, horizontal (x)")
    axes[1].plot(y_um, vy, lw=0.4)
    axes[1].set(xlabel="y (µm)", ylabel="v_y (mm/s)", title="phase trajectory, vertical (y)")
    axes[2].plot(x_um, y_um, lw=0.4)
    axes[2].set(xlabel="x (µm)", ylabel="y (µm)", title="shaft-centre orbit")
    passes = len(steady) * (steady[1] - steady[0]) / response.sampling_rate_hz * case.outer_race_frequency_hz
    figure.suptitle(f"{case.name}: {response.model} model, {passes:.3g} ball passes after the transient")
    return figure
