"""Display spectra of uniformly sampled signals: amplitude, envelope, and the resampler.

These are for looking at signals and for measured data. The line amplitudes the sources are
compared by come from :mod:`cases.lines`, which needs neither resampling nor windows
chosen by hand.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from cases.errors import CaseError
from cases.signal_checks import checked_signal, first_sample_at
from cases.validation import require_range

_MAX_RESAMPLING_DENOMINATOR = 1000
_BAND_PASS_ORDER = 4

DEFAULT_ENVELOPE_BAND_HZ = (2000.0, 5000.0)
"""The fixed envelope band (Hz): above the 6205 rig's structural lines, below its sensor roll-off (CWRU)."""


@dataclass(frozen=True)
class Spectrum:
    """A single-sided amplitude spectrum: peak amplitude (units of the signal) per frequency (Hz)."""

    frequencies_hz: np.ndarray
    amplitudes: np.ndarray

    def band(self, low_hz: float, high_hz: float) -> Spectrum:
        """The part of the spectrum with ``low_hz <= f <= high_hz``."""
        keep = (self.frequencies_hz >= low_hz) & (self.frequencies_hz <= high_hz)
        return Spectrum(self.frequencies_hz[keep], self.amplitudes[keep])


def _from_start(values: np.ndarray, sampling_rate_hz: float, start_s: float) -> np.ndarray:
    return values[first_sample_at(start_s, sampling_rate_hz) :]


def amplitude_spectrum(signal: np.ndarray, sampling_rate_hz: float, start_s: float = 0.0) -> Spectrum:
    """Hann-windowed single FFT of the signal from ``start_s`` (s) on.

    Amplitudes are single-sided peak amplitudes, corrected for the window's coherent gain, so a
    sinusoid on a bin reads its amplitude (between bins it reads up to 15 % low: a display
    spectrum, not a line measurement).
    """
    values = _from_start(checked_signal(signal, sampling_rate_hz, start_s), sampling_rate_hz, start_s)
    window = np.hanning(len(values))
    coefficients = np.fft.rfft(values * window) / window.sum()
    amplitudes = 2.0 * np.abs(coefficients)
    amplitudes[0] /= 2.0
    if len(values) % 2 == 0:
        amplitudes[-1] /= 2.0
    return Spectrum(np.fft.rfftfreq(len(values), 1.0 / sampling_rate_hz), amplitudes)


def envelope_signal(
    signal: np.ndarray, sampling_rate_hz: float, band_hz: tuple[float, float] = DEFAULT_ENVELOPE_BAND_HZ
) -> np.ndarray:
    """Envelope of the signal band-passed to ``band_hz`` (Hz), on the signal's own time base:
    the magnitude of :func:`band_analytic_signal`. Units of the signal."""
    return np.abs(band_analytic_signal(signal, sampling_rate_hz, band_hz))


def band_analytic_signal(
    signal: np.ndarray, sampling_rate_hz: float, band_hz: tuple[float, float] = DEFAULT_ENVELOPE_BAND_HZ
) -> np.ndarray:
    """Analytic signal (complex, units of the signal) of the signal band-passed to ``band_hz`` (Hz):
    zero-phase 4th-order Butterworth band-pass (applied forwards and backwards), then
    scipy.signal.hilbert. Its magnitude is the envelope; as a complex envelope it gives the band's
    spectral kurtosis (comparisons.signals.kurtogram.spectral_kurtosis)."""
    values = checked_signal(signal, sampling_rate_hz)
    low_hz, high_hz = band_hz
    nyquist_hz = 0.5 * sampling_rate_hz
    if not 0.0 < low_hz < high_hz < nyquist_hz:
        raise CaseError(
            f"band_hz: {band_hz!r} must satisfy 0 < low < high < Nyquist ({nyquist_hz:g} Hz)"
        )
    from scipy import signal as sp_signal  # loaded when a signal is filtered, not with the CLI's defaults

    sos = sp_signal.butter(_BAND_PASS_ORDER, band_hz, btype="bandpass", fs=sampling_rate_hz, output="sos")
    return sp_signal.hilbert(sp_signal.sosfiltfilt(sos, values))


def envelope_spectrum(
    signal: np.ndarray,
    sampling_rate_hz: float,
    band_hz: tuple[float, float] = DEFAULT_ENVELOPE_BAND_HZ,
    start_s: float = 0.0,
) -> Spectrum:
    """Amplitude spectrum of :func:`envelope_signal` from ``start_s`` (s) on, mean removed."""
    values = _from_start(checked_signal(signal, sampling_rate_hz, start_s), sampling_rate_hz, start_s)
    envelope = envelope_signal(values, sampling_rate_hz, band_hz)
    return amplitude_spectrum(envelope - envelope.mean(), sampling_rate_hz)


def resample_near(
    signal: np.ndarray, sampling_rate_hz: float, target_rate_hz: float, relative_tolerance: float = 1e-3
) -> tuple[np.ndarray, float]:
    """The signal resampled to the rate closest to ``target_rate_hz`` that a ratio up/down reaches.

    Polyphase FIR (scipy.signal.resample_poly, Kaiser window) with its anti-alias low-pass, so
    content above the new Nyquist frequency is removed, not folded. The ratio is the closest
    fraction with down <= 1000; the achieved rate (Hz) is returned with the samples and must lie
    within ``relative_tolerance`` of the target. A rate already that close is left untouched
    (two models on 100 kHz and 100.016 kHz grids are analysed at their own exact rates).
    """
    values = checked_signal(signal, sampling_rate_hz)
    require_range("target_rate_hz", target_rate_hz, low=0.0, low_inclusive=False)
    if abs(sampling_rate_hz / target_rate_hz - 1.0) <= relative_tolerance:
        return values.copy(), float(sampling_rate_hz)
    ratio = Fraction(target_rate_hz / sampling_rate_hz).limit_denominator(_MAX_RESAMPLING_DENOMINATOR)
    achieved_hz = float(ratio) * sampling_rate_hz
    if ratio == 0 or abs(achieved_hz / target_rate_hz - 1.0) > relative_tolerance:
        raise CaseError(
            f"target_rate_hz: {target_rate_hz:g} Hz is not within {relative_tolerance:g} of a ratio up/down "
            f"(down <= {_MAX_RESAMPLING_DENOMINATOR}) of sampling_rate_hz {sampling_rate_hz:g} Hz"
        )
    from scipy import signal as sp_signal

    return sp_signal.resample_poly(values, ratio.numerator, ratio.denominator), achieved_hz


def resample_uniform(signal: np.ndarray, sampling_rate_hz: float, target_rate_hz: float) -> np.ndarray:
    """The signal resampled from ``sampling_rate_hz`` to exactly ``target_rate_hz`` (Hz).

    As :func:`resample_near`, but the ratio must be exact (e.g. 100 kHz -> 12.8 kHz is 16/125);
    otherwise the output rate would not be the one asked for, and a CaseError says so.
    """
    values, _ = resample_near(signal, sampling_rate_hz, target_rate_hz, relative_tolerance=1e-12)
    return values


def peak_frequency_hz(
    signal: np.ndarray,
    sampling_rate_hz: float,
    near_hz: float,
    half_width_hz: float,
    start_s: float = 0.0,
    zero_padding: int = 16,
) -> float:
    """Frequency (Hz) of the largest spectral peak within ``near_hz`` ± ``half_width_hz``.

    Hann window, zero-padded FFT (``zero_padding`` x the record), then a parabola through the
    log-magnitudes of the highest bin and its neighbours: sub-bin accurate for an isolated line.
    """
    return float(peak_frequencies_hz(signal, sampling_rate_hz, [near_hz], half_width_hz, start_s, zero_padding)[0])


def peak_frequencies_hz(
    signal: np.ndarray,
    sampling_rate_hz: float,
    near_hz: Sequence[float],
    half_width_hz: float,
    start_s: float = 0.0,
    zero_padding: int = 16,
) -> np.ndarray:
    """:func:`peak_frequency_hz` near each of ``near_hz`` (Hz), from one zero-padded FFT."""
    values = _from_start(checked_signal(signal, sampling_rate_hz, start_s), sampling_rate_hz, start_s)
    length = zero_padding * len(values)
    magnitude = np.abs(np.fft.rfft((values - values.mean()) * np.hanning(len(values)), n=length))
    frequencies = np.fft.rfftfreq(length, 1.0 / sampling_rate_hz)
    return np.array([_parabolic_peak_hz(magnitude, frequencies, centre_hz, half_width_hz) for centre_hz in near_hz])


def _parabolic_peak_hz(magnitude: np.ndarray, frequencies: np.ndarray, near_hz: float, half_width_hz: float) -> float:
    inside = np.flatnonzero(np.abs(frequencies - near_hz) <= half_width_hz)
    if len(inside) < 3:
        raise CaseError(
            f"near_hz: {near_hz:g} ± {half_width_hz:g} Hz holds fewer than 3 spectral bins "
            f"(resolution {frequencies[1]:.3g} Hz)"
        )
    best = inside[np.argmax(magnitude[inside])]
    if best in (inside[0], inside[-1]):
        return float(frequencies[best])
    left, centre, right = np.log(magnitude[best - 1 : best + 2] + 1e-300)
    curvature = left - 2.0 * centre + right
    offset = 0.0 if curvature == 0.0 else 0.5 * (left - right) / curvature
    return float(frequencies[best] + offset * (frequencies[1] - frequencies[0]))
