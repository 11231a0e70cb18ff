"""Fast kurtogram (Antoni 2007, MSSP 21, 108-124): the frequency band where a signal is most impulsive.

The band [0, f_s/2] is cut by a 1/3-binary tree of complex band-pass filters: level k
(k = 0, 1, 2, ...) holds 2^k bands of width f_s/2^(k+1); between levels k and k+1 the
intermediate level k + log2(3) - 1 (drawn as k.6) holds 3 x 2^(k-1) bands of width
f_s/(3 x 2^k), the three-way split of every band of level k-1. Each band's complex envelope
c(n) (its content shifted to base band and decimated) gives the spectral kurtosis

    K = <|c|^4> / <|c|^2>^2 - 2,

which is 0 for Gaussian noise (|c|^2 exponential: <|c|^4> = 2 <|c|^2>^2) and grows with
impulsiveness; c's mean is removed first, as in Antoni's reference code. The kurtogram is K
over (level, band), and the band of largest K is the one to demodulate. Implementation: the
tree starts from the analytic signal (scipy.signal.hilbert, no negative frequencies), so the
filters' transition bands past 0 Hz and f_s/2 find nothing there (from the real signal they
would fold each band edge's mirror image in, and a real Gaussian signal has K = 1, not 0).
Every split first shifts the band's lower edge to 0 Hz (a complex exponential), then filters
with one analytic low-pass prototype (pass band [0, 1/4] of the rate for two-way splits,
[0, 1/6] for three-way ones; Hamming-window FIR, 'valid' convolution, so no start-up transient
enters any estimate) and keeps every 2nd or 3rd sample. |c| does not depend on the phase of
the shift, so this equals the paper's filter-then-decimate tree.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import signal as sp_signal

from cases.errors import CaseError
from cases.signal_checks import checked_signal

_BINARY_TAPS = 32  # prototype of the two-way split: cutoff 1/8 of the rate (+ overlap), 32 taps
_TERNARY_TAPS = 48  # three-way split: cutoff 1/12, the same transition relative to the band
_OVERLAP = 1.1  # cutoffs 10 % wide, so adjacent bands overlap at their -6 dB edges
MIN_SAMPLES_PER_BAND = 128  # the deepest band keeps at least this many samples (K's std ~ 2/sqrt(B T))
TERNARY_OFFSET = math.log2(3.0) - 1.0  # level k + 0.585 lies between k and k + 1


@dataclass(frozen=True)
class Kurtogram:
    """Spectral kurtosis per band and the band of largest kurtosis.

    ``levels``: 0, 1, 1.585, 2, 2.585, ... (k + log2(3) - 1 for the three-way rows);
    ``kurtosis_by_level[i]``: K of each band of row i, lowest frequency first;
    ``kurtosis_map``: rows as drawn, each band's K repeated over its width on a grid of
    3 x 2^max_level columns spanning [0, f_s/2]; ``level``/``band_index``: the chosen band,
    ``band_hz`` its edges (Hz), ``centre_hz`` and ``bandwidth_hz``, ``kurtosis`` its K.
    """

    sampling_rate_hz: float
    levels: tuple[float, ...]
    kurtosis_by_level: tuple[np.ndarray, ...]
    kurtosis_map: np.ndarray
    level: float
    band_index: int
    band_hz: tuple[float, float]
    kurtosis: float

    @property
    def centre_hz(self) -> float:
        return 0.5 * (self.band_hz[0] + self.band_hz[1])

    @property
    def bandwidth_hz(self) -> float:
        return self.band_hz[1] - self.band_hz[0]


def band_edges_hz(sampling_rate_hz: float, level: float, band_index: int) -> tuple[float, float]:
    """Edges (Hz) of band ``band_index`` of row ``level`` (an integer k or k + log2(3) - 1)."""
    width_hz = band_width_hz(sampling_rate_hz, level)
    return band_index * width_hz, (band_index + 1) * width_hz


def band_width_hz(sampling_rate_hz: float, level: float) -> float:
    """Width (Hz) of every band of row ``level``: f_s / 2^(k+1), or f_s / (3 x 2^k) at k.585."""
    whole = math.floor(level + 1e-9)
    if abs(level - whole) < 1e-9:
        return sampling_rate_hz / 2.0 ** (whole + 1)
    return sampling_rate_hz / (3.0 * 2.0**whole)


def max_levels(sample_count: int) -> int:
    """Deepest binary level a signal of ``sample_count`` samples supports (>= 128 samples per band)."""
    return max(0, math.floor(math.log2(max(sample_count, 1) / MIN_SAMPLES_PER_BAND)))


def spectral_kurtosis(envelope: np.ndarray) -> float:
    """K = <|c|^4> / <|c|^2>^2 - 2 of a complex envelope c with its mean removed first (0 for
    circular Gaussian noise), as Antoni's reference code does: a constant offset of c (a tone at
    the frequency the band was shifted down from) says nothing about impulsiveness."""
    power = np.abs(envelope - envelope.mean()) ** 2
    mean_power = float(power.mean())
    if mean_power == 0.0:
        return 0.0
    return float(np.mean(power**2)) / mean_power**2 - 2.0


def _prototype(taps: int, pass_fraction: float) -> np.ndarray:
    """Analytic FIR with pass band [0, pass_fraction] of the rate: a real low-pass of cutoff
    pass_fraction / 2 (x overlap) moved up by pass_fraction / 2."""
    half = 0.5 * pass_fraction
    low_pass = sp_signal.firwin(taps, cutoff=2.0 * half * _OVERLAP, window="hamming")
    return low_pass * np.exp(2j * np.pi * half * np.arange(taps))


_BINARY = _prototype(_BINARY_TAPS, 0.25)
_TERNARY = _prototype(_TERNARY_TAPS, 1.0 / 6.0)


def _split(node: np.ndarray, parts: int) -> list[np.ndarray]:
    """The ``parts`` (2 or 3) sub-bands of a node whose content lies in [0, 1/2] of its rate,
    each shifted to [0, 1/2] of its own (decimated) rate."""
    prototype = _BINARY if parts == 2 else _TERNARY
    index = np.arange(len(node))
    children = []
    for part in range(parts):
        shifted = node * np.exp(-1j * np.pi * part / parts * index) if part else node
        children.append(np.convolve(shifted, prototype, mode="valid")[::parts])
    return children


def fast_kurtogram(signal: np.ndarray, sampling_rate_hz: float, levels: int) -> Kurtogram:
    """The fast kurtogram of ``signal`` (sampled at ``sampling_rate_hz``, Hz) down to binary
    level ``levels`` (rows 0, 1, 1.585, ..., levels - 1 + 0.585, levels).

    ``levels`` must lie in [1, log2(N / 128)] so that the narrowest band keeps 128 samples.
    """
    values = checked_signal(signal, sampling_rate_hz)
    deepest = max_levels(len(values))
    if not (isinstance(levels, int | np.integer) and 1 <= levels <= deepest):
        raise CaseError(
            f"levels: {levels!r} is outside the allowed range [1, {deepest}] (an integer; a {len(values)}-sample "
            f"signal keeps >= {MIN_SAMPLES_PER_BAND} samples in its narrowest band only down to level {deepest})"
        )
    analytic = sp_signal.hilbert(values - values.mean())
    rows: dict[float, np.ndarray] = {0.0: np.array([spectral_kurtosis(analytic)])}
    nodes = [analytic]
    for level in range(1, levels + 1):
        if level < levels:  # row level.585: the three-way split of every band of level - 1
            thirds = [child for node in nodes for child in _split(node, 3)]
            rows[level + TERNARY_OFFSET] = np.array([spectral_kurtosis(c) for c in thirds])
        nodes = [child for node in nodes for child in _split(node, 2)]
        rows[float(level)] = np.array([spectral_kurtosis(c) for c in nodes])
    ordered = sorted(rows)
    by_level = tuple(rows[level] for level in ordered)
    row, band = max(
        ((i, int(np.argmax(k))) for i, k in enumerate(by_level)), key=lambda item: by_level[item[0]][item[1]]
    )
    columns = 3 * 2**levels
    kurtosis_map = np.vstack([np.repeat(k, columns // len(k)) for k in by_level])
    return Kurtogram(
        sampling_rate_hz=float(sampling_rate_hz),
        levels=tuple(ordered),
        kurtosis_by_level=by_level,
        kurtosis_map=kurtosis_map,
        level=ordered[row],
        band_index=band,
        band_hz=band_edges_hz(sampling_rate_hz, ordered[row], band),
        kurtosis=float(by_level[row][band]),
    )


def envelope_band_from_kurtogram(
    signal: np.ndarray, sampling_rate_hz: float, highest_line_hz: float
) -> tuple[Kurtogram, tuple[float, float]]:
    """The kurtogram down to the narrowest bands still ``highest_line_hz`` wide (an envelope
    holds frequencies up to its band's width, so a narrower band could not carry that line), and
    its chosen band pulled 1 % of its width inside (0, f_s/2), as a band-pass needs (Hz)."""
    values = checked_signal(signal, sampling_rate_hz)
    if not (np.isfinite(highest_line_hz) and 0.0 < highest_line_hz < 0.25 * sampling_rate_hz):
        raise CaseError(
            f"highest_line_hz: {highest_line_hz:g} is outside the allowed range (0, {0.25 * sampling_rate_hz:g}) "
            f"(the widest binary band, level 1, is f_s/4 wide)"
        )
    by_width = math.floor(math.log2(sampling_rate_hz / (2.0 * highest_line_hz)))
    kurtogram = fast_kurtogram(values, sampling_rate_hz, max(1, min(by_width, max_levels(len(values)))))
    low_hz, high_hz = kurtogram.band_hz
    margin_hz = 0.01 * (high_hz - low_hz)
    return kurtogram, (max(low_hz, margin_hz), min(high_hz, 0.5 * sampling_rate_hz - margin_hz))
