"""Figures of a cross-check: overlay spectra, line bars, time signals, phase trajectories and orbits
of every source side by side, on the cross-check's channel (the envelope spectra against a recording
are ``comparisons.reports.envelope_shape``)."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from comparisons.agreement.crosscheck import CrossCheck
from comparisons.agreement.metrics import normalised_signature
from comparisons.reports.figures import (
    SPECTRUM_LIMIT_ORDERS,
    TRAJECTORY_PERIODS,
    TRAJECTORY_POINTS,
    figure_grid,
    peak_preserving_points,
    steady_samples,
)

COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple")


def overlay_spectra_figure(check: CrossCheck) -> Figure:
    """Display spectra of every model source, one panel per direction, n f_o marked."""
    directions = list(check.processed[0].spectra)
    figure, axes = figure_grid(len(directions), 1, 11.0, 3.2)
    f_o = check.case.outer_race_frequency_hz
    for axis, direction in zip(axes[:, 0], directions):
        for colour, source in zip(COLOURS, check.processed):
            spectrum = peak_preserving_points(source.spectra[direction].band(0.0, SPECTRUM_LIMIT_ORDERS * f_o))
            axis.semilogy(spectrum.frequencies_hz, spectrum.amplitudes, lw=0.8, color=colour, label=source.name)
        for order in range(1, int(SPECTRUM_LIMIT_ORDERS) + 1):
            axis.axvline(order * f_o, color="0.8", lw=0.6, ls="--", zorder=0)
        axis.set(xlabel="frequency (Hz)", ylabel=f"|A_{direction}| (m/s²)", title=f"{direction}: spectra (dashed: n f_o)")
        axis.legend()
    figure.suptitle(check.case.name)
    return figure


def line_bars_figure(check: CrossCheck, envelope: bool = False) -> Figure:
    """Lines of each source: absolute (log scale) and normalised to the largest compared line."""
    processed = check.envelope if envelope else check.processed
    directions = [d for d in processed[0].lines if all(d in s.lines for s in processed)]
    figure, axes = figure_grid(len(directions), 2, 11.0, 3.2)
    orders = np.array(processed[0].lines[directions[0]].orders)
    width = 0.8 / len(processed)
    for row, direction in enumerate(directions):
        for index, (colour, source) in enumerate(zip(COLOURS, processed)):
            amplitudes = source.lines[direction].amplitudes
            offset = (index - (len(processed) - 1) / 2) * width
            axes[row, 0].bar(orders + offset, amplitudes, width, color=colour, label=source.name)
            axes[row, 1].bar(orders + offset, normalised_signature(amplitudes), width, color=colour, label=source.name)
        kind = "envelope" if envelope else "acceleration"
        axes[row, 0].set(yscale="log", xticks=orders, xlabel="order n (line n f_o)", ylabel="amplitude (m/s²)",
                         title=f"{direction}: {kind} lines")
        axes[row, 1].set(xticks=orders, ylim=(0, 1.1), xlabel="order n", ylabel="line / largest line",
                         title=f"{direction}: normalised signature")
        axes[row, 1].legend()
    figure.suptitle(check.case.name + (" (envelope, with the recording)" if envelope else ""))
    return figure


def time_signals_figure(check: CrossCheck) -> Figure:
    """Acceleration of the cross-check's channel over five ball passes after the transient, one row per
    source (the shaft: x and y; another channel: its one signal)."""
    responses = list(check.responses.items())
    directions = check.directions
    figure, axes = figure_grid(len(responses), len(directions), 11.0, 2.6)
    start = check.case.simulation.transient_s
    stop = start + 5.0 / check.case.outer_race_frequency_hz
    for row, (label, response) in enumerate(responses):
        shown = (response.t_s >= start) & (response.t_s < stop)
        for column, direction in enumerate(directions):
            signal = response.channel_acceleration_m_s2(check.channel, direction)
            axes[row, column].plot(response.t_s[shown], signal[shown], lw=0.6, color=COLOURS[row % len(COLOURS)])
            axes[row, column].set(xlabel="time (s)", ylabel=f"a_{direction} (m/s²)", title=f"{label}: {direction}")
    figure.suptitle(f"{check.case.name}: time signals ({check.channel} channel)")
    return figure


def phase_orbits_figure(check: CrossCheck) -> Figure:
    """(x, v_x), (y, v_y) and the shaft-centre orbit over the first ball passes after the transient,
    one row per source."""
    responses = list(check.responses.items())
    figure, axes = figure_grid(len(responses), 3, 13.0, 3.6)
    for row, (label, response) in enumerate(responses):
        steady = steady_samples(response, check.case, TRAJECTORY_POINTS, TRAJECTORY_PERIODS)
        x, y = response.x_m[steady] * 1e6, response.y_m[steady] * 1e6
        vx, vy = response.vx_m_s[steady] * 1e3, response.vy_m_s[steady] * 1e3
        colour = COLOURS[row % len(COLOURS)]
        axes[row, 0].plot(x, vx, lw=0.4, color=colour)
        axes[row, 0].set(xlabel="x (µm)", ylabel="v_x (mm/s)", title=f"{label}: phase trajectory x")
        axes[row, 1].plot(y, vy, lw=0.4, color=colour)
        axes[row, 1].set(xlabel="y (µm)", ylabel="v_y (mm/s)", title=f"{label}: phase trajectory y")
        axes[row, 2].plot(x, y, lw=0.4, color=colour)
        axes[row, 2].set(xlabel="x (µm)", ylabel="y (µm)", title=f"{label}: shaft-centre orbit")
    figure.suptitle(f"{check.case.name}: phase trajectories and orbits")
    return figure
