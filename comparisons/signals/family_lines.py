"""The lines of a defect's family in one signal (issue 19): m x carrier + k x modulation, measured exactly.

A family (``cases.kinematics.line_family_hz``) is n f_o (outer race), m BPFI + k f_r (inner race)
or 2 n BSF + k FTF (ball). Its lines are not the harmonics of one fundamental, so the estimator
of ``cases.lines`` (whole periods of one fundamental) does not apply as it stands; here the same
4-term Nuttall window with continuous derivative (``cases.lines.windowed_segment``) spans the
whole record after ``start_s`` and each line is the window-weighted Fourier coefficient at its own
frequency (``cases.lines.fourier_sums``). That window's transform has its main lobe within ± 4
bins (1 bin = 1 / window) and leaks below -93 dB beyond, so two lines ``MIN_BINS_BETWEEN_LINES``
bins apart or more are measured apart: a family whose closest lines are nearer is refused.

A line's height is its amplitude over the local median of the signal's amplitude spectrum (Hann,
``comparisons.signals.spectra.amplitude_spectrum``) within ± ``LOCAL_HALF_WIDTH_HZ`` of it, the
± ``LOCAL_EXCLUDED_HZ`` around it left out (the local median of ``benchmarks/cwru_kurtogram.py``):
the measure a recording's lines are quoted in, since a noise floor varies along the envelope spectrum.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from cases.errors import CaseError
from cases.lines import fourier_sums, windowed_segment
from cases.signal_checks import checked_signal, first_sample_at
from comparisons.signals.spectra import Spectrum, amplitude_spectrum

MIN_BINS_BETWEEN_LINES = 4.5  # the Nuttall main lobe's half width is 4 bins (its transform is 0 at every whole bin
# from 4 on, < -93 dB between): 4.5 bins apart holds a line outside its neighbour's lobe with half a bin to spare
LOCAL_HALF_WIDTH_HZ = 20.0  # below the 6205's f_r (29.9 Hz at 1797 rpm): a sideband is not in its neighbour's floor
LOCAL_EXCLUDED_HZ = 3.0  # the line's own peak (a slipping recording's line spreads over +-1 Hz at 5 x BPFI)


@dataclass(frozen=True)
class Family:
    """The lines of one defect part: line (m, k) at ``m * carrier_hz + k * modulation_hz`` (Hz).

    ``carrier_hz``: the line (1, 0) the lines are taken at (f_o, BPFI or 2 BSF; a recording's is
    searched, see ``comparisons.agreement.families``); ``kinematic_carrier_hz``: pure rolling at
    the case's contact angle; ``modulation_hz``: 0 (outer), f_r (inner) or FTF (ball).
    """

    part: str
    carrier_hz: float
    kinematic_carrier_hz: float
    modulation_hz: float
    orders: tuple[int, ...]
    sidebands: tuple[int, ...]

    @property
    def lines(self) -> list[tuple[int, int]]:
        """Every (m, k), carriers' order first, then the sidebands from the lowest."""
        return [(m, k) for m in self.orders for k in self.sidebands]

    def frequency_hz(self, line: tuple[int, int]) -> float:
        order, sideband = line
        return order * self.carrier_hz + sideband * self.modulation_hz

    def frequencies_hz(self) -> np.ndarray:
        return np.array([self.frequency_hz(line) for line in self.lines])

    def label(self, line: tuple[int, int]) -> str:
        """``"2 BPFI - f_r"``, ``"4 BSF + 2 FTF"`` (the ball's carrier is 2 BSF), ``"3 f_o"``."""
        carrier, modulation = {"outer": ("f_o", ""), "inner": ("BPFI", "f_r"), "ball": ("BSF", "FTF")}[self.part]
        order, sideband = line
        multiple = 2 * order if self.part == "ball" else order
        text = carrier if multiple == 1 else f"{multiple} {carrier}"
        if sideband:
            size = "" if abs(sideband) == 1 else f"{abs(sideband)} "
            text += f" {'+' if sideband > 0 else '-'} {size}{modulation}"
        return text


@dataclass(frozen=True)
class FamilyLines:
    """One signal's lines of a family: ``amplitudes[i]`` of ``family.lines[i]`` (units of the
    signal, single-sided peak), ``heights[i]`` over the local median, over ``window_s`` seconds."""

    family: Family
    amplitudes: np.ndarray
    heights: np.ndarray
    window_s: float

    def amplitude(self, line: tuple[int, int]) -> float:
        return float(self.amplitudes[self._index(line)])

    def height(self, line: tuple[int, int]) -> float:
        return float(self.heights[self._index(line)])

    def sideband_ratio(self, line: tuple[int, int]) -> float:
        """Line (m, k) over its carrier (m, 0) (NaN when the carrier is 0)."""
        carrier = self.amplitude((line[0], 0))
        return self.amplitude(line) / carrier if carrier > 0.0 else float("nan")

    def _index(self, line: tuple[int, int]) -> int:
        if line not in self.family.lines:
            raise CaseError(f"line: {line!r} was not measured; measured: {self.family.lines}")
        return self.family.lines.index(line)


def amplitudes_at(signal: np.ndarray, sampling_rate_hz: float, frequencies_hz: Sequence[float],
                  start_s: float = 0.0) -> tuple[np.ndarray, float]:
    """Single-sided peak amplitudes (units of the signal) at each frequency (Hz) over the whole
    record from ``start_s`` (s), Nuttall-weighted; returns them and the window length (s)."""
    values = checked_signal(signal, sampling_rate_hz, start_s)
    window_s = (len(values) - 1) / sampling_rate_hz - start_s
    _, window, weighted = windowed_segment(values, sampling_rate_hz, start_s, window_s)
    sums = fourier_sums(weighted, first_sample_at(start_s, sampling_rate_hz), sampling_rate_hz,
                        np.asarray(frequencies_hz, dtype=float))
    return 2.0 * np.abs(sums) / window.sum(), window_s


def local_median(spectrum: Spectrum, centre_hz: float) -> float:
    """Median amplitude within ± LOCAL_HALF_WIDTH_HZ of ``centre_hz`` outside ± LOCAL_EXCLUDED_HZ."""
    around = spectrum.band(centre_hz - LOCAL_HALF_WIDTH_HZ, centre_hz + LOCAL_HALF_WIDTH_HZ)
    outside = around.amplitudes[np.abs(around.frequencies_hz - centre_hz) > LOCAL_EXCLUDED_HZ]
    if len(outside) == 0:
        raise CaseError(f"centre_hz: {centre_hz:g} Hz has no spectrum bins around it (resolution too coarse)")
    return float(np.median(outside))


def require_separated(family: Family, window_s: float) -> None:
    """Refuse a window too short to hold the family's closest lines apart (MIN_BINS_BETWEEN_LINES bins)."""
    frequencies = np.sort(family.frequencies_hz())
    closest_hz = float(np.min(np.diff(frequencies))) if len(frequencies) > 1 else np.inf
    needed_s = MIN_BINS_BETWEEN_LINES / closest_hz
    if window_s < needed_s:
        raise CaseError(f"signal: its {window_s:.4g} s after the start-up hold the {family.part} family's closest lines "
                        f"({closest_hz:.4g} Hz apart) within one window lobe; at least {needed_s:.4g} s are needed")


def family_lines(signal: np.ndarray, sampling_rate_hz: float, family: Family, start_s: float = 0.0) -> FamilyLines:
    """The family's lines in ``signal`` (sampled from t = 0 s at ``sampling_rate_hz``) from ``start_s`` on."""
    frequencies = family.frequencies_hz()
    if np.any(frequencies <= 0.0) or np.max(frequencies) >= 0.5 * sampling_rate_hz:
        raise CaseError(f"family: lines {frequencies.min():.4g}-{frequencies.max():.4g} Hz must lie in "
                        f"(0, {0.5 * sampling_rate_hz:g}) Hz (Nyquist of {sampling_rate_hz:g} Hz)")
    amplitudes, window_s = amplitudes_at(signal, sampling_rate_hz, frequencies, start_s)
    require_separated(family, window_s)
    spectrum = amplitude_spectrum(signal, sampling_rate_hz, start_s)
    floors = np.array([local_median(spectrum, f) for f in frequencies])
    heights = np.divide(amplitudes, floors, out=np.full_like(amplitudes, np.inf), where=floors > 0.0)
    return FamilyLines(family, amplitudes, heights, window_s)
