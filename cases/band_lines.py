"""Band amplitudes around n f_o: the lines of a signal whose harmonics random slip has spread.

With random slip (``cases.slip``) the n-th harmonic is no longer one line: its coherent part
shrinks by the characteristic function of the timing error, and the rest spreads around n f_o.
The band amplitude gathers the power within ±h_n of n f_o,

    A_n = sqrt(4 Σ_{|f_k - n f_o| <= h_n} |X_k|² / (N Σ w²)),   X_k = Σ w x exp(-i 2π k m / N),

over the same whole-period Nuttall window as :func:`cases.lines.line_amplitudes`, so a pure
sinusoid reads its amplitude exactly (Parseval; the window's main lobe, ±4 bins, always lies
inside the band). The half-width h_n = max(3 n f_o j, 4 / T): three standard deviations of the
n-th harmonic's frequency spread for a jitter j (fraction of the ball spacing), never narrower
than the window's main lobe.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from cases.conditions import MAX_SLIP_JITTER
from cases.lines import LineAmplitudes, line_amplitudes, windowed_segment
from cases.validation import require_range

MAIN_LOBE_BINS = 4
SPREAD_IN_SIGMAS = 3.0


def band_half_widths_hz(fundamental_hz: float, orders: Sequence[int], jitter: float, window_s: float) -> np.ndarray:
    """h_n (Hz) for each order: max(3 n f_o j, 4 / T)."""
    return np.array([max(SPREAD_IN_SIGMAS * n * fundamental_hz * jitter, MAIN_LOBE_BINS / window_s) for n in orders])


def band_amplitudes(
    signal: np.ndarray,
    sampling_rate_hz: float,
    fundamental_hz: float,
    orders: Sequence[int] = (1, 2, 3, 4, 5),
    start_s: float = 0.0,
    jitter: float = 0.0,
) -> LineAmplitudes:
    """Band amplitudes around ``orders`` x ``fundamental_hz`` (units of the signal), phases of the exact lines.

    Same window, checks and refusals as :func:`cases.lines.line_amplitudes`; ``jitter`` sets the width.
    """
    require_range("jitter", jitter, low=0.0, high=MAX_SLIP_JITTER)
    exact = line_amplitudes(signal, sampling_rate_hz, fundamental_hz, orders, start_s)
    t_s, window, weighted = windowed_segment(np.asarray(signal, dtype=float), sampling_rate_hz, start_s, exact.window_s)
    spectrum = np.fft.rfft(weighted)
    frequencies_hz = np.fft.rfftfreq(len(t_s), 1.0 / sampling_rate_hz)
    power_norm = len(t_s) * float(np.sum(window**2))
    half_widths = band_half_widths_hz(fundamental_hz, exact.orders, jitter, exact.window_s)
    amplitudes = np.array([
        math.sqrt(4.0 * float(np.sum(np.abs(spectrum[np.abs(frequencies_hz - n * fundamental_hz) <= h]) ** 2)) / power_norm)
        for n, h in zip(exact.orders, half_widths)
    ])
    return LineAmplitudes(exact.orders, exact.frequencies_hz, amplitudes, exact.phases_rad, exact.periods_used,
                          exact.window_s, exact.sampling_rate_hz, exact.fundamental_hz, exact.start_s)
