"""Spectral lines at n f_o that neither leakage nor the sampling grid can fool.

Method. From ``start_s`` on, take the largest whole number P of fundamental periods the
signal holds, the window [t0, t0 + T] with T = P / f_o (t0 = ``start_s``; its end need not be a
sample). The coefficient of line n is

    c_n = sum_k w(t_k) x_k exp(-i 2 pi n f_o t_k) / sum_k w(t_k),

over the samples t_k inside the window, where w is the 4-term Nuttall window with continuous
first derivative, evaluated as a continuous function of time on exactly [t0, t0 + T].

Why this is exact. (1) The window is a cosine sum with harmonics 1..3 of 1/T, so its transform
vanishes at every nonzero multiple of P/T = f_o beyond 3/T: on any f_o-periodic signal the result
equals the plain whole-period Fourier coefficient (1/T) integral x exp(-i 2 pi n f_o t) dt, for any
P >= 4. (2) By Poisson summation the sum over samples equals that integral of the band-limited
(Whittaker-Shannon) interpolant plus the window's transform at >= 0.45 f_s away; w and w' vanish at
both ends, so the transform falls as 1/f^3 there and the remainder is negligible (1e-13 relative
on sinusoids): no fractional end sample, no interpolation, no resampling needed. (3) Off-line content (shaft-rate lines, a
resonance, an unfinished transient) at >= f_o / 2 from a line lies >= P/2 >= 5 bins away, outside the
window's main lobe (4 bins), and leaks at < -93 dB, where a rectangular whole-period window gives
-13 dB when P is odd.

What it cannot undo: content the sampling already folded onto the lines. Hence the refusal of
sampling rates below 20 x the highest requested line.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from cases.errors import CaseError
from cases.signal_checks import checked_signal, first_sample_at
from cases.validation import require_range

MIN_PERIODS = 10
MIN_WINDOW_S = 0.1
MIN_RATE_OVER_LINE = 20.0
# Nuttall (1981), 4-term window with continuous first derivative: w(0) = w(T) = 0, w'(0) = w'(T) = 0.
_NUTTALL = (0.355768, 0.487396, 0.144232, 0.012604)


@dataclass(frozen=True)
class LineAmplitudes:
    """Lines n f_o of one signal over ``periods_used`` whole periods (``window_s`` s) from ``start_s``.

    ``amplitudes``: single-sided peak amplitude per order, units of the signal.
    ``phases_rad``: phase of each line as A cos(2 pi n f_o t + phase), t = 0 at the first sample.
    """

    orders: tuple[int, ...]
    frequencies_hz: np.ndarray
    amplitudes: np.ndarray
    phases_rad: np.ndarray
    periods_used: int
    window_s: float
    sampling_rate_hz: float
    fundamental_hz: float
    start_s: float

    def amplitude(self, order: int) -> float:
        """Amplitude of line ``order`` (units of the signal)."""
        if order not in self.orders:
            raise CaseError(f"order: {order!r} was not measured; measured orders: {list(self.orders)}")
        return float(self.amplitudes[self.orders.index(order)])


def windowed_segment(
    values: np.ndarray, sampling_rate_hz: float, start_s: float, window_s: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(t_s, w, w x) over the samples inside [start_s, start_s + window_s]: the Nuttall window
    evaluated as a continuous function of time on exactly that interval."""
    first = first_sample_at(start_s, sampling_rate_hz)
    last = math.floor((start_s + window_s) * sampling_rate_hz + 1e-9)
    t_s = np.arange(first, last + 1) / sampling_rate_hz
    cos1 = np.cos(2.0 * math.pi * (t_s - start_s) / window_s)
    cos2 = 2.0 * cos1 * cos1 - 1.0  # cos 2φ and cos 3φ from cos φ (Chebyshev): one cosine per sample
    cos3 = (2.0 * cos2 - 1.0) * cos1
    a0, a1, a2, a3 = _NUTTALL
    window = a0 - a1 * cos1 + a2 * cos2 - a3 * cos3
    return t_s, window, window * values[first : last + 1]


_BLOCK = 1024  # samples per block of the Fourier sums


def fourier_sums(weighted: np.ndarray, first_index: int, sampling_rate_hz: float,
                 frequencies_hz: np.ndarray) -> np.ndarray:
    """sum_k weighted_k exp(-i 2 pi f t_k) for each f, t_k = (first_index + k) / sampling_rate_hz.

    In blocks of ``_BLOCK`` samples: exp(-i 2 pi f t) is the product of its value at the block's
    start and at the offset within the block, both evaluated directly (no recurrence: a few ulp
    whatever the length), so the sum is one product of the blocks with a small table; numpy's
    own loops (einsum), no BLAS call, whose threads contend with a process pool.
    """
    count = len(weighted)
    blocks = -(-count // _BLOCK)
    padded = np.zeros(blocks * _BLOCK)
    padded[:count] = weighted
    offsets = np.exp(-2j * math.pi * np.outer(np.arange(_BLOCK) / sampling_rate_hz, frequencies_hz))
    within = np.einsum("mj,jk->mk", padded.reshape(blocks, _BLOCK), np.concatenate([offsets.real, offsets.imag], axis=1))
    within = within[:, : len(frequencies_hz)] + 1j * within[:, len(frequencies_hz) :]
    starts_s = (first_index + _BLOCK * np.arange(blocks)) / sampling_rate_hz
    return np.sum(np.exp(-2j * math.pi * np.outer(starts_s, frequencies_hz)) * within, axis=0)


def _checked_orders(orders: Sequence[int]) -> tuple[int, ...]:
    checked = tuple(orders)
    if not checked or any(isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 1 for n in checked):
        raise CaseError(f"orders: {list(checked)!r} must be a non-empty list of integers >= 1")
    if len(set(checked)) != len(checked):
        raise CaseError(f"orders: {list(checked)!r} repeats an order")
    return tuple(int(n) for n in checked)


def line_amplitudes(
    signal: np.ndarray,
    sampling_rate_hz: float,
    fundamental_hz: float,
    orders: Sequence[int] = (1, 2, 3, 4, 5),
    start_s: float = 0.0,
) -> LineAmplitudes:
    """Amplitudes and phases of the lines ``orders`` x ``fundamental_hz`` of ``signal``.

    ``signal`` is uniformly sampled at ``sampling_rate_hz`` (Hz), first sample at t = 0 s; only
    samples from ``start_s`` (s) on are used. See the module docstring for the method.
    """
    values = checked_signal(signal, sampling_rate_hz, start_s)
    orders = _checked_orders(orders)
    require_range("fundamental_hz", fundamental_hz, low=0.0, low_inclusive=False)
    highest_line_hz = max(orders) * fundamental_hz
    if sampling_rate_hz < MIN_RATE_OVER_LINE * highest_line_hz:
        raise CaseError(
            f"sampling_rate_hz: {sampling_rate_hz:g} Hz is below {MIN_RATE_OVER_LINE:g} x the highest "
            f"requested line ({max(orders)} x {fundamental_hz:g} Hz = {highest_line_hz:g} Hz), i.e. below "
            f"{MIN_RATE_OVER_LINE * highest_line_hz:g} Hz; resample the source faster or request fewer orders"
        )
    available_s = (len(values) - 1) / sampling_rate_hz - start_s
    periods = math.floor(available_s * fundamental_hz + 1e-9)
    window_s = periods / fundamental_hz
    if periods < MIN_PERIODS or window_s < MIN_WINDOW_S - 1e-12:
        raise CaseError(
            f"signal: {available_s:g} s after start_s = {start_s:g} s hold {periods} whole periods of "
            f"{fundamental_hz:g} Hz ({window_s:g} s); at least {MIN_PERIODS} periods and "
            f"{MIN_WINDOW_S:g} s are needed"
        )
    _, window, weighted = windowed_segment(values, sampling_rate_hz, start_s, window_s)
    frequencies_hz = np.array(orders, dtype=float) * fundamental_hz
    first_index = first_sample_at(start_s, sampling_rate_hz)
    coefficients = fourier_sums(weighted, first_index, sampling_rate_hz, frequencies_hz) / window.sum()
    return LineAmplitudes(
        orders=orders,
        frequencies_hz=frequencies_hz,
        amplitudes=2.0 * np.abs(coefficients),
        phases_rad=np.angle(coefficients),
        periods_used=periods,
        window_s=window_s,
        sampling_rate_hz=float(sampling_rate_hz),
        fundamental_hz=float(fundamental_hz),
        start_s=float(start_s),
    )


def dominant_order(lines: LineAmplitudes, among: Sequence[int] = (1, 2, 3)) -> int:
    """The order in ``among`` with the largest amplitude (the first one on a tie)."""
    among = _checked_orders(among)
    return max(among, key=lines.amplitude)
