"""Line amplitudes at n f_o: exact on synthetic signals, blind to off-line content, rate-independent."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cases.errors import CaseError
from cases.lines import dominant_order, line_amplitudes
from cases.response import interval_mean_acceleration_m_s2
from comparisons.signals.spectra import amplitude_spectrum, envelope_spectrum, resample_uniform

F_O_HZ = 107.54
AMPLITUDES = np.array([1.0, 0.3, 0.05, 0.7, 0.02])
PHASES_RAD = np.array([0.3, -1.0, 2.0, 0.5, -2.5])
RING_HZ = 2000.0
RING_DECAY_1_S = 2000.0
FIRST_IMPACT_S = 0.0013


def sampled(rate_hz: float, duration_s: float) -> np.ndarray:
    return np.arange(int(duration_s * rate_hz)) / rate_hz


def harmonics(t_s: np.ndarray) -> np.ndarray:
    orders = np.arange(1, 6)[:, None]
    return AMPLITUDES @ np.cos(2 * math.pi * orders * F_O_HZ * t_s + PHASES_RAD[:, None]) + 0.4


def impacts(t_s: np.ndarray) -> np.ndarray:
    """Steady state of impacts every 1/f_o, each ringing e^(-s t) sin(2 pi f_r t): closed form."""
    period_s = 1.0 / F_O_HZ
    pole = -RING_DECAY_1_S + 2j * math.pi * RING_HZ
    since_impact_s = np.mod(t_s - FIRST_IMPACT_S, period_s)
    return np.imag(np.exp(pole * since_impact_s) / (1.0 - np.exp(pole * period_s)))


def impact_lines_exact(orders: range) -> np.ndarray:
    """2 f_o |H(n f_o)| with H the transform of one ringing."""
    omega = 2 * math.pi * F_O_HZ * np.array(orders)
    omega_r = 2 * math.pi * RING_HZ
    return 2 * F_O_HZ * np.abs(omega_r / ((RING_DECAY_1_S + 1j * omega) ** 2 + omega_r**2))


@pytest.mark.parametrize("rate_hz", [44_123.7, 12_345.6, 100_000.0])
@pytest.mark.parametrize("start_s", [0.0, 0.0123])
def test_sinusoids_at_the_lines_are_recovered_at_non_commensurate_rates(rate_hz: float, start_s: float) -> None:
    t_s = sampled(rate_hz, 0.37)
    lines = line_amplitudes(harmonics(t_s), rate_hz, F_O_HZ, start_s=start_s)
    np.testing.assert_allclose(lines.amplitudes, AMPLITUDES, rtol=1e-6)
    np.testing.assert_allclose(lines.phases_rad, PHASES_RAD, atol=1e-6)
    np.testing.assert_allclose(lines.frequencies_hz, F_O_HZ * np.arange(1, 6))
    assert lines.periods_used == math.floor(((len(t_s) - 1) / rate_hz - start_s) * F_O_HZ)
    assert lines.window_s == pytest.approx(lines.periods_used / F_O_HZ)


@pytest.mark.parametrize("duration_s", [0.11, 0.12, 0.37])
def test_strong_off_line_components_do_not_leak(duration_s: float) -> None:
    rate_hz = 44_123.7
    t_s = sampled(rate_hz, duration_s)
    between_lines = 10.0 * np.cos(2 * math.pi * 2.5 * F_O_HZ * t_s + 0.2)
    resonance = 20.0 * np.sin(2 * math.pi * RING_HZ * t_s)
    signal = harmonics(t_s) + between_lines + resonance
    lines = line_amplitudes(signal, rate_hz, F_O_HZ)
    np.testing.assert_allclose(lines.amplitudes, AMPLITUDES, rtol=1e-3)


def test_a_rectangular_whole_period_window_would_leak() -> None:
    """Why a taper: with an odd number of periods, 2.5 f_o leaks into 2 f_o and 3 f_o at -13 dB."""
    rate_hz = 44_123.7
    t_s = sampled(rate_hz, 0.11)
    signal = harmonics(t_s) + 10.0 * np.cos(2 * math.pi * 2.5 * F_O_HZ * t_s + 0.2)
    periods = line_amplitudes(signal, rate_hz, F_O_HZ).periods_used
    assert periods % 2 == 1
    whole = t_s < periods / F_O_HZ
    rectangular = 2 * abs(np.mean(signal[whole] * np.exp(-2j * math.pi * 3 * F_O_HZ * t_s[whole])))
    assert abs(rectangular / AMPLITUDES[2] - 1) > 1.0


def test_impact_train_lines_agree_at_two_sampling_rates_and_with_the_exact_value() -> None:
    fast = line_amplitudes(impacts(sampled(100_000.0, 0.5)), 100_000.0, F_O_HZ, start_s=0.05)
    slower = line_amplitudes(impacts(sampled(51_200.0, 0.5)), 51_200.0, F_O_HZ, start_s=0.05)
    np.testing.assert_allclose(slower.amplitudes, fast.amplitudes, rtol=0.02)
    for lines in (fast, slower):
        np.testing.assert_allclose(lines.amplitudes, impact_lines_exact(range(1, 6)), rtol=1e-4)


def test_a_plain_fft_at_12_8_khz_gets_the_impact_lines_wrong() -> None:
    """The point of the design: rfft of 4096 samples, nearest bin, misses the lines by > 2 %."""
    rate_hz = 12_800.0
    signal = impacts(sampled(rate_hz, 4096 / rate_hz))
    spectrum = 2 * np.abs(np.fft.rfft(signal)) / len(signal)
    bins = np.rint(F_O_HZ * np.arange(1, 4) * len(signal) / rate_hz).astype(int)
    errors = spectrum[bins] / impact_lines_exact(range(1, 4)) - 1
    assert np.max(np.abs(errors)) > 0.02


def test_resampled_sources_give_the_same_lines() -> None:
    """A source resampled 100 kHz -> 51.2 kHz through the anti-alias resampler keeps its lines."""
    signal = impacts(sampled(100_000.0, 0.5))
    resampled = resample_uniform(signal, 100_000.0, 51_200.0)
    assert len(resampled) == len(signal) * 512 // 1000
    original = line_amplitudes(signal, 100_000.0, F_O_HZ, start_s=0.05)
    again = line_amplitudes(resampled, 51_200.0, F_O_HZ, start_s=0.05)
    np.testing.assert_allclose(again.amplitudes, original.amplitudes, rtol=1e-3)


def test_resampler_refuses_a_ratio_it_cannot_hit_exactly() -> None:
    with pytest.raises(CaseError, match="target_rate_hz"):
        resample_uniform(np.zeros(100), 100_000.0, 100_000.0 * math.pi / 3)


def test_dominant_order() -> None:
    t_s = sampled(20_000.0, 0.2)
    signal = 0.2 * np.cos(2 * math.pi * F_O_HZ * t_s) + 0.5 * np.cos(4 * math.pi * F_O_HZ * t_s)
    lines = line_amplitudes(signal + np.cos(8 * math.pi * F_O_HZ * t_s), 20_000.0, F_O_HZ, orders=(1, 2, 3, 4))
    assert dominant_order(lines) == 2
    assert dominant_order(lines, among=(1, 2, 3, 4)) == 4
    with pytest.raises(CaseError, match="order"):
        dominant_order(lines, among=(5,))


def test_refuses_a_too_slow_sampling_rate() -> None:
    with pytest.raises(CaseError, match="sampling_rate_hz.*20 x the highest requested line"):
        line_amplitudes(np.zeros(20_000), 10_000.0, F_O_HZ)
    assert line_amplitudes(np.zeros(20_000), 10_000.0, F_O_HZ, orders=(1, 2, 3)).periods_used == 215


@pytest.mark.parametrize(
    ("duration_s", "fundamental_hz"),
    [(0.095, F_O_HZ), (0.5, 15.0)],
    ids=["shorter-than-0.1-s", "fewer-than-10-periods"],
)
def test_refuses_a_too_short_window(duration_s: float, fundamental_hz: float) -> None:
    with pytest.raises(CaseError, match="whole periods"):
        line_amplitudes(np.zeros(int(duration_s * 50_000)), 50_000.0, fundamental_hz)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"signal": np.zeros((10, 2))}, "signal"),
        ({"signal": np.full(10_000, np.nan)}, "signal"),
        ({"sampling_rate_hz": -1.0}, "sampling_rate_hz"),
        ({"fundamental_hz": 0.0}, "fundamental_hz"),
        ({"orders": (1, 1)}, "orders"),
        ({"orders": (0, 1)}, "orders"),
        ({"start_s": 5.0}, "start_s"),
    ],
)
def test_refuses_bad_input_naming_the_field(kwargs: dict, field: str) -> None:
    arguments = {"signal": np.zeros(50_000), "sampling_rate_hz": 50_000.0, "fundamental_hz": F_O_HZ}
    with pytest.raises(CaseError, match=field):
        line_amplitudes(**{**arguments, **kwargs})


def test_display_spectrum_reads_a_sinusoid_on_a_bin() -> None:
    rate_hz = 10_000.0
    t_s = sampled(rate_hz, 1.0)
    spectrum = amplitude_spectrum(0.3 + 2.0 * np.sin(2 * math.pi * 250.0 * t_s), rate_hz)
    assert spectrum.frequencies_hz[np.argmax(spectrum.amplitudes)] == pytest.approx(250.0)
    assert spectrum.amplitudes.max() == pytest.approx(2.0, rel=1e-9)
    assert spectrum.amplitudes[0] == pytest.approx(0.3, rel=1e-3)


def test_envelope_spectrum_of_impacts_shows_the_ball_pass_lines() -> None:
    rate_hz = 25_600.0
    spectrum = envelope_spectrum(impacts(sampled(rate_hz, 1.0)), rate_hz, band_hz=(1000.0, 3000.0))
    displayed = spectrum.band(50.0, 400.0)
    for order in (1, 2, 3):
        near = spectrum.band(order * F_O_HZ - 3, order * F_O_HZ + 3)
        assert near.amplitudes.max() > 20 * np.median(displayed.amplitudes)
    with pytest.raises(CaseError, match="band_hz"):
        envelope_spectrum(np.zeros(1000), rate_hz, band_hz=(3000.0, 20_000.0))


def test_the_anti_alias_mean_passes_94_percent_at_5_khz_at_51_2_khz() -> None:
    """The ±1-sample mean acceleration (v_(k+1) - v_(k-1)) / 2Δt of v = sin(ω t) is cos(ω t) times
    ω sinc: gain sin(ω Δt) / (ω Δt), closed form. At 5 kHz and 51.2 kHz output: 0.93836 (README:
    "still passes 94 %"); the implementation against the closed form to 2e-13 ω (central differences
    of a sine are exact up to round-off: measured 6.0e-14 ω on the interior, ω t up to 314 rad; 3.3 x),
    and the gain is the README's 94 % to its last digit (abs 0.005; 0.938). 1 ms."""
    rate_hz, frequency_hz = 51_200.0, 5_000.0
    omega = 2 * math.pi * frequency_hz
    t_s = sampled(rate_hz, 0.01)
    mean = interval_mean_acceleration_m_s2(np.sin(omega * t_s), rate_hz)[1:-1]  # the ends are one-sided
    gain = math.sin(omega / rate_hz) / (omega / rate_hz)
    np.testing.assert_allclose(mean, gain * omega * np.cos(omega * t_s[1:-1]), rtol=0, atol=2e-13 * omega)
    assert gain == pytest.approx(0.94, abs=0.005)
