"""Fast kurtogram (Antoni 2007) against references derived here.

- Gaussian noise: the spectral kurtosis K = <|c|^4>/<|c|^2>^2 - 2 of a circular complex Gaussian
  envelope is 0. Its estimator over M independent samples has variance 4/M (delta method with the
  exponential law of |c|^2, below); a band of width B observed for T seconds holds M = B T
  independent samples, so each band must lie within 5 x 2/sqrt(B T) of 0 (5 standard
  deviations: ~6e-7 chance per band; the filters' overlap makes the effective B a little wider,
  so the real spread is smaller: measured 0.7-1.0 x 2/sqrt(B T) over 20 seeds). The variance:
  y = |c|^2 is exponential with mean s, so Var(y^2) = 20 s^4, Var(y) = s^2, Cov(y, y^2) = 4 s^3;
  the derivatives of m2/m1^2 are 1/s^2 and -4/s, giving (20 + 16 - 2 x 4 x 4)/M = 4/M.
- A pure tone has a constant-modulus envelope c_n = A e^(j theta n) through any linear filter and
  decimation (theta: its offset from the band's lower edge over the band's rate, radians per
  sample). K removes c's mean m first (Antoni's reference code); with r = |m|/A, the exact result
  is 0 <= K + 1 <= 4 r^2 / (1 - r^2) (|c - m|^2 = A^2 (1 + r^2 - 2 r cos phi_n) with <cos phi> = r
  and r^2 <= <cos^2 phi> <= 1), and r <= 1 / (N |sin(theta/2)|) over N samples.
- A constant added to a band's complex envelope (a tone exactly at the band's lower edge, which the
  tree shifts to 0 Hz) leaves that band's K unchanged: K removes the mean.
- An impulse train ringing a resonance: the band of largest K contains the resonance.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cases.errors import CaseError
from comparisons.signals.kurtogram import (
    TERNARY_OFFSET,
    band_width_hz,
    envelope_band_from_kurtogram,
    fast_kurtogram,
    spectral_kurtosis,
)

RATE_HZ = 12_000.0


def test_rows_tile_the_band_as_a_one_third_binary_tree() -> None:
    kurtogram = fast_kurtogram(np.random.default_rng(0).standard_normal(20_000), RATE_HZ, 4)
    expected_levels = (0.0, 1.0, 1 + TERNARY_OFFSET, 2.0, 2 + TERNARY_OFFSET, 3.0, 3 + TERNARY_OFFSET, 4.0)
    assert kurtogram.levels == pytest.approx(expected_levels)
    assert [len(row) for row in kurtogram.kurtosis_by_level] == [1, 2, 3, 4, 6, 8, 12, 16]
    for level, row in zip(kurtogram.levels, kurtogram.kurtosis_by_level):
        assert len(row) * band_width_hz(RATE_HZ, level) == pytest.approx(RATE_HZ / 2)
    assert kurtogram.kurtosis_map.shape == (8, 3 * 2**4)
    assert kurtogram.kurtosis == kurtogram.kurtosis_map.max()
    assert kurtogram.bandwidth_hz == pytest.approx(band_width_hz(RATE_HZ, kurtogram.level))


def test_gaussian_noise_has_kurtosis_near_zero_in_every_band() -> None:
    duration_s, levels = 4.0, 6
    noise = np.random.default_rng(7).standard_normal(int(duration_s * RATE_HZ))
    kurtogram = fast_kurtogram(noise, RATE_HZ, levels)
    for level, row in zip(kurtogram.levels, kurtogram.kurtosis_by_level):
        tolerance = 5.0 * 2.0 / math.sqrt(band_width_hz(RATE_HZ, level) * duration_s)
        assert np.max(np.abs(row)) < tolerance, f"level {level:.3f}: {np.round(row, 3)} beyond ±{tolerance:.3f}"


def test_a_pure_tone_has_kurtosis_minus_one_in_the_band_holding_it() -> None:
    """1234 Hz over exactly 1 s (whole periods, so the analytic signal of the record is exact).

    Each band's rate is twice its width and it keeps at least rate x 1 s - 48 samples (each split's
    'valid' convolution drops fewer than 48 taps of the band's rate in all: 24 + 8 + 4 + ...), so
    r <= 1 / ((rate - 48) |sin(theta / 2)|). Measured K + 1 from 0 (level 0) to 1.6e-5 (level 5), 0.03
    to 0.48 of the bound; 1e-12 covers round-off."""
    tone_hz, duration_s = 1234.0, 1.0
    time_s = np.arange(int(duration_s * RATE_HZ)) / RATE_HZ
    kurtogram = fast_kurtogram(3.0 * np.sin(2 * np.pi * tone_hz * time_s), RATE_HZ, 5)
    for level, row in zip(kurtogram.levels, kurtogram.kurtosis_by_level):
        width_hz = band_width_hz(RATE_HZ, level)
        band = int(tone_hz // width_hz)
        theta = 2 * np.pi * (tone_hz - band * width_hz) / (2 * width_hz)
        ratio = 1.0 / ((2 * width_hz * duration_s - 48) * abs(math.sin(theta / 2)))
        excess = row[band] + 1.0
        assert -1e-12 <= excess <= 4 * ratio**2 / (1 - ratio**2) + 1e-12, f"level {level:.3f}: K + 1 = {excess:.3g}"


def test_a_constant_offset_of_the_complex_envelope_leaves_kurtosis_unchanged() -> None:
    """Round-off only: measured relative change 0, 8.9e-16 and 2.6e-14 (the last offset 1e3 x the
    rms of c cancels 6 digits), held to 1e-13."""
    envelope = _ringing_impulses(1300.0, 0)[:5000] * np.exp(0.7j * np.arange(5000))
    kurtosis = spectral_kurtosis(envelope)
    for offset in (0.3, -2.0 + 5.0j, 1e3 * np.sqrt(np.mean(np.abs(envelope) ** 2))):
        assert spectral_kurtosis(envelope + offset) == pytest.approx(kurtosis, rel=1e-13)


def _ringing_impulses(resonance_hz: float, seed: int) -> np.ndarray:
    """2 s: impulses every 1/97.3 s ring a resonance (damping ratio 0.08: decay 1/(2 pi 0.08 f)
    = 1.2 ms at 1.3 kHz, well inside the 10.3 ms period) at half the rms of unit white noise, plus
    a 29.9 Hz shaft line of amplitude 5 that carries most of the power but no impulses."""
    count = int(2.0 * RATE_HZ)
    time_s = np.arange(count) / RATE_HZ
    impulses = np.zeros(count)
    impulses[(np.arange(0.003, 2.0, 1 / 97.3) * RATE_HZ).astype(int)] = 1.0
    decay_s = time_s[:400]
    ringing = np.exp(-0.08 * 2 * np.pi * resonance_hz * decay_s) * np.sin(2 * np.pi * resonance_hz * decay_s)
    bursts = np.convolve(impulses, ringing)[:count]
    bursts *= 0.5 / np.sqrt(np.mean(bursts**2))
    return bursts + np.random.default_rng(seed).standard_normal(count) + 5.0 * np.sin(2 * np.pi * 29.9 * time_s)


@pytest.mark.parametrize("resonance_hz", [1300.0, 4200.0])
@pytest.mark.parametrize("seed", [0, 1])
def test_an_impulse_train_ringing_a_resonance_selects_a_band_containing_it(resonance_hz: float, seed: int) -> None:
    kurtogram = fast_kurtogram(_ringing_impulses(resonance_hz, seed), RATE_HZ, 6)
    low_hz, high_hz = kurtogram.band_hz
    assert low_hz <= resonance_hz <= high_hz
    assert kurtogram.kurtosis > 0.5  # 3.4 standard deviations (2/sqrt(B T) = 0.146) of the narrowest band's noise


@pytest.mark.parametrize("resonance_hz", [1300.0, 4200.0])
def test_a_tone_at_the_chosen_bands_lower_edge_changes_neither_its_kurtosis_nor_the_choice(resonance_hz: float) -> None:
    """The tree shifts the band's lower edge to 0 Hz, so a tone there (1000 or 3000 Hz: whole periods
    in the 2 s record, so its analytic signal is exact) is a constant of that band's complex
    envelope. Its rms 2.1 exceeds the noise's 1: without the mean removed (measured before the
    fix) the band's K fell from 0.85 to -0.71 (1300 Hz) and from 1.61 to -0.47 (4200 Hz) and the
    choice moved to 1125-1500 Hz and 4000-5000 Hz. Measured relative change with the mean removed:
    6.3e-14 and 3.0e-13 (round-off of the larger envelope); held to 1e-12."""
    signal = _ringing_impulses(resonance_hz, 0)
    plain = fast_kurtogram(signal, RATE_HZ, 6)
    time_s = np.arange(len(signal)) / RATE_HZ
    toned = fast_kurtogram(signal + 3.0 * np.sin(2 * np.pi * plain.band_hz[0] * time_s), RATE_HZ, 6)
    assert (toned.level, toned.band_index) == (plain.level, plain.band_index)
    assert toned.kurtosis == pytest.approx(plain.kurtosis, rel=1e-12)


def test_levels_beyond_what_the_signal_supports_are_refused() -> None:
    noise = np.random.default_rng(0).standard_normal(4096)  # log2(4096 / 128) = 5
    with pytest.raises(CaseError, match=r"^levels: 6 is outside the allowed range \[1, 5\]"):
        fast_kurtogram(noise, RATE_HZ, 6)
    with pytest.raises(CaseError, match=r"^levels: 0 is outside"):
        fast_kurtogram(noise, RATE_HZ, 0)


def test_envelope_band_keeps_bands_wide_enough_for_the_highest_line_and_inside_the_band_pass_range() -> None:
    """3 f_o = 323 Hz at 12 kHz: level 4 bands are 375 Hz wide, level 5 ones 187.5 Hz (too narrow)."""
    signal = _ringing_impulses(5100.0, 0)
    kurtogram, band_hz = envelope_band_from_kurtogram(signal, RATE_HZ, 323.0)
    assert max(kurtogram.levels) == 4.0
    low_hz, high_hz = kurtogram.band_hz
    assert high_hz == RATE_HZ / 2  # the resonance's band reaches Nyquist here ...
    assert band_hz == (low_hz, high_hz - 0.01 * (high_hz - low_hz))  # ... and is pulled 1 % inside
    with pytest.raises(CaseError, match=r"^highest_line_hz: 4000 is outside the allowed range \(0, 3000\)"):
        envelope_band_from_kurtogram(signal, RATE_HZ, 4000.0)
