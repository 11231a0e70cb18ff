"""Measured CWRU recordings: reading them, and their envelope spectra's ball-pass lines.

The recordings are read where they live, ``../shared/data/cwru/`` beside the repository (never
copied in). One fixed band for every file: 2-5 kHz, a structural resonance band of the test rig
(the README's suggestion). Measured with it (peak over the median of 10-1000 Hz), every faulty
file has lines > 30 at f_o, 2 f_o, 3 f_o and the healthy one < 3.

Where the lines sit (benchmarks/cwru_line_offsets.py prints every number): 0.19-0.38 % above
n x 3.5848 x the file's speed, and that is the bearing's ratio f_o / f_r, not an error of the
speed, of the clock or of the peak picking:
- the shaft-rate line of the raw spectrum sits at -0.11 % to 0.00 % of the file's speed (the
  2-5 kHz envelope's: -0.04 % to 0.00 %; rounding the file's speed to 1 rpm is +-0.03 %), so a
  speed error explains at most a third of the excess, and with the opposite sign;
- the 120 Hz line (twice the mains frequency, the motor's magnetic pull) sits within +-0.03 %
  of 120 Hz, so the sampling clock is right;
- the peaks at n f_o, n = 1..5, are offset by n times one offset (offset / n equal within
  0.004 Hz, a 25th of a bin): the ratio is off, not the 3rd line. 3 x the f_o offset passes
  the 1 Hz tolerance once the ratio is 0.31 % high (1 Hz / 3 / 107.3 Hz), which is why four files
  (+0.32 to +0.38 %) failed at 3 f_o and OR021 (+0.19 %) did not;
- the ratio is higher than pure rolling can make it (slip slows the cage), and it differs between
  the bearings (3.5915 for OR021, 3.5962-3.5985 for the OR007 files), so it is not the nominal d
  and D (the same for every 6205) but a mounted state: f_o / f_r = (Z/2)(1 - (d/D) cos alpha) at a
  contact angle alpha of 6.9-9.9 deg, which a deep-groove bearing with radial clearance takes
  under an axial load (motor bearings are usually preloaded axially by a spring; the data set
  does not say). A normal (CN) clearance of a 25 mm bore bearing is 5-20 um (ISO 5753-1); with the
  case's groove ratios (A = (0.52 + 0.53 - 1) d = 0.397 mm) the free contact angle
  arccos(1 - P_d / 2A) reaches 12.9 deg at 20 um, and 6.9-9.9 deg needs 5.7-11.8 um.
So each line is expected within 1 Hz of n f_o(alpha) for some alpha in [0, 12.9 deg]; the
published ratio (alpha = 0) is that range's lower end.
"""

from __future__ import annotations

import dataclasses
import functools
import math
import os
from pathlib import Path

import numpy as np
import pytest
import scipy.io
from scipy import signal as sp_signal

from cases.errors import CaseError
from cases.kinematics import outer_race_frequency_hz
from cases.parameters import paper_6205
from comparisons.recordings.measured import STANDARD_GRAVITY_M_S2, load_measured
from comparisons.signals.kurtogram import envelope_band_from_kurtogram, spectral_kurtosis
from comparisons.signals.spectra import (
    DEFAULT_ENVELOPE_BAND_HZ,
    Spectrum,
    band_analytic_signal,
    envelope_signal,
    envelope_spectrum,
    peak_frequency_hz,
)

OUTER_RACE_RATIO = 3.5848
BAND_HZ = DEFAULT_ENVELOPE_BAND_HZ  # the fixed 2-5 kHz band the comparisons use
REFERENCE_BAND_HZ = (10.0, 1000.0)
SEARCH_HALF_WIDTH_HZ = 3.0
LINE_TOLERANCE_HZ = 1.0
FAULTY = (
    "12k_Drive_End_OR007@3_0_144.mat",
    "12k_Drive_End_OR007@6_0_130.mat",
    "12k_Drive_End_OR007@12_0_156.mat",
    "12k_Drive_End_OR021@6_0_234.mat",
    "48k_Drive_End_OR007@6_0_135.mat",
)
HEALTHY = "normal_0_97.mat"
CLEARANCE_MAX_M = 20e-6  # ISO 5753-1 group N (CN), bore over 24 up to 30 mm: 5-20 um
ANALYSIS_RATE_HZ = 1500.0
PROPORTIONAL_TOLERANCE_HZ = 0.01  # a tenth of the 12 kHz records' bin (1 / 10.2 s)


def _cwru_dir() -> Path:
    override = os.environ.get("BEARING_XCHECK_CWRU_DIR")
    candidates = [Path(override)] if override else []
    candidates += [
        Path(__file__).resolve().parents[2] / "shared" / "data" / "cwru",
        Path.cwd().parent / "shared" / "data" / "cwru",
    ]
    for candidate in candidates:
        if (candidate / HEALTHY).is_file():
            return candidate
    raise FileNotFoundError(f"CWRU recordings not found; looked in {[str(c) for c in candidates]}")


CWRU_DIR = _cwru_dir()


@functools.cache
def _envelope(name: str) -> tuple[float, Spectrum]:
    """The outer-race frequency n = 1 from the file's speed (Hz) and the envelope spectrum."""
    recording = load_measured(CWRU_DIR / name)
    spectrum = envelope_spectrum(recording.signal_m_s2, recording.sampling_rate_hz, band_hz=BAND_HZ)
    return OUTER_RACE_RATIO * recording.shaft_speed_hz, spectrum


def _line(name: str, order: int) -> tuple[float, float]:
    """Peak frequency (Hz) near ``order`` x f_o and its height over the median of the reference band."""
    f_o_hz, spectrum = _envelope(name)
    near = spectrum.band(order * f_o_hz - SEARCH_HALF_WIDTH_HZ, order * f_o_hz + SEARCH_HALF_WIDTH_HZ)
    peak = int(np.argmax(near.amplitudes))
    median = float(np.median(spectrum.band(*REFERENCE_BAND_HZ).amplitudes))
    return float(near.frequencies_hz[peak]), float(near.amplitudes[peak]) / median


@pytest.mark.parametrize("name", FAULTY)
@pytest.mark.parametrize("order", [1, 2, 3])
def test_faulty_recordings_have_clear_envelope_lines(name: str, order: int) -> None:
    _, height = _line(name, order)
    assert height > 20


def _free_contact_angle_rad(clearance_m: float) -> float:
    """alpha_0 = arccos(1 - P_d / 2A), A = (f_i + f_o - 1) d (Harris & Kotzalas 2007, ch. 2)."""
    geometry = paper_6205().geometry
    groove_distance_m = (geometry.inner_groove_ratio + geometry.outer_groove_ratio - 1.0) * geometry.ball_diameter_m
    return math.acos(1.0 - clearance_m / (2.0 * groove_distance_m))


def _ratio_at(contact_angle_rad: float) -> float:
    """f_o / f_r of the case's 6205 at a contact angle (rad)."""
    geometry = dataclasses.replace(paper_6205().geometry, contact_angle_rad=contact_angle_rad)
    return outer_race_frequency_hz(geometry, 1.0)


def test_the_ratio_bounds_match_the_published_ratio_and_the_clearance() -> None:
    assert _ratio_at(0.0) == pytest.approx(OUTER_RACE_RATIO, abs=5e-5)
    assert math.degrees(_free_contact_angle_rad(CLEARANCE_MAX_M)) == pytest.approx(12.89, abs=0.01)


@pytest.mark.parametrize("name", FAULTY)
@pytest.mark.parametrize("order", [1, 2, 3])
def test_faulty_lines_are_within_1_hz_of_n_f_o_at_a_contact_angle_the_clearance_allows(name: str, order: int) -> None:
    """Within 1 Hz of n x (Z/2)(1 - (d/D) cos alpha) x f_r for some alpha in [0, 12.9 deg] (module docstring)."""
    f_o_hz, _ = _envelope(name)
    shaft_hz = f_o_hz / OUTER_RACE_RATIO
    frequency_hz, _ = _line(name, order)
    lowest_hz = order * _ratio_at(0.0) * shaft_hz
    highest_hz = order * _ratio_at(_free_contact_angle_rad(CLEARANCE_MAX_M)) * shaft_hz
    assert lowest_hz - LINE_TOLERANCE_HZ <= frequency_hz <= highest_hz + LINE_TOLERANCE_HZ


@functools.cache
def _decimated(name: str) -> tuple[np.ndarray, np.ndarray, float, float]:
    """The raw signal and its 2-5 kHz envelope (mean removed), both anti-aliased down to
    ANALYSIS_RATE_HZ (every line looked at here lies below 600 Hz), the rate (Hz) and f_r (Hz)."""
    recording = load_measured(CWRU_DIR / name)
    rate_hz = recording.sampling_rate_hz
    envelope = envelope_signal(recording.signal_m_s2, rate_hz, BAND_HZ)
    factor = round(rate_hz / ANALYSIS_RATE_HZ)
    raw, enveloped = (sp_signal.resample_poly(values - values.mean(), 1, factor) for values in (recording.signal_m_s2, envelope))
    return raw, enveloped, rate_hz / factor, recording.shaft_speed_hz


@pytest.mark.parametrize("name", FAULTY)
def test_line_offsets_grow_in_proportion_to_the_order(name: str) -> None:
    """A ratio error moves n f_o by n times the f_o offset; a peak-picking artefact at 3 f_o would not."""
    _, envelope, rate_hz, shaft_hz = _decimated(name)
    nominal_hz = OUTER_RACE_RATIO * shaft_hz
    offsets_per_order_hz = [
        (peak_frequency_hz(envelope, rate_hz, n * nominal_hz, SEARCH_HALF_WIDTH_HZ) - n * nominal_hz) / n for n in range(1, 6)
    ]
    assert offsets_per_order_hz[0] > 0.0
    np.testing.assert_allclose(offsets_per_order_hz, offsets_per_order_hz[0], atol=PROPORTIONAL_TOLERANCE_HZ)


@pytest.mark.parametrize("name", FAULTY)
def test_the_spectrum_confirms_the_file_speed_and_the_clock(name: str) -> None:
    """The shaft-rate line explains less than half the line excess; the 120 Hz line sits within 0.05 %
    (a quarter of the smallest excess, 0.19 %)."""
    signal, envelope, rate_hz, shaft_hz = _decimated(name)
    nominal_hz = OUTER_RACE_RATIO * shaft_hz
    excess = peak_frequency_hz(envelope, rate_hz, nominal_hz, SEARCH_HALF_WIDTH_HZ) / nominal_hz - 1.0
    shaft_line_hz = peak_frequency_hz(signal, rate_hz, shaft_hz, 0.3)
    assert abs(shaft_line_hz / shaft_hz - 1.0) < 0.5 * excess
    assert peak_frequency_hz(signal, rate_hz, 120.0, 0.3) == pytest.approx(120.0, rel=5e-4)


@pytest.mark.parametrize("name", FAULTY)
def test_faulty_lines_are_harmonics_of_one_measured_f_o(name: str) -> None:
    f_o_hz, _ = _envelope(name)
    measured_f_o_hz = _line(name, 3)[0] / 3
    assert measured_f_o_hz == pytest.approx(f_o_hz, rel=0.005)
    for order in (1, 2, 3):
        assert abs(_line(name, order)[0] - order * measured_f_o_hz) <= LINE_TOLERANCE_HZ


@pytest.mark.parametrize("order", [1, 2, 3])
def test_healthy_recording_has_no_envelope_lines(order: int) -> None:
    _, height = _line(HEALTHY, order)
    assert height < 5


@pytest.mark.parametrize(
    ("name", "rate_hz", "speed_rpm", "variable"),
    [
        ("12k_Drive_End_OR007@3_0_144.mat", 12_000.0, 1797.0, "X144_DE_time"),
        ("48k_Drive_End_OR007@6_0_135.mat", 48_000.0, 1796.0, "X135_DE_time"),
        ("normal_0_97.mat", 48_000.0, 1796.0, "X097_DE_time"),
    ],
)
def test_reads_cwru_rate_speed_and_converts_g(name: str, rate_hz: float, speed_rpm: float, variable: str) -> None:
    recording = load_measured(CWRU_DIR / name)
    assert (recording.sampling_rate_hz, recording.shaft_speed_rpm, recording.channel) == (rate_hz, speed_rpm, "DE")
    raw_g = scipy.io.loadmat(CWRU_DIR / name)[variable].ravel()
    np.testing.assert_array_equal(recording.signal_m_s2, raw_g * STANDARD_GRAVITY_M_S2)
    overridden = load_measured(CWRU_DIR / name, channel="fe", shaft_speed_rpm=1750.0, sampling_rate_hz=24_000.0)
    assert (overridden.channel, overridden.shaft_speed_rpm, overridden.sampling_rate_hz) == ("FE", 1750.0, 24_000.0)


def test_cwru_channel_missing_from_a_file_is_refused() -> None:
    with pytest.raises(CaseError, match=r"^--channel: 'BA' is not in .*allowed: \['DE', 'FE'\]"):
        load_measured(CWRU_DIR / "48k_Drive_End_OR007@6_0_135.mat", channel="BA")
    with pytest.raises(CaseError, match="^--channel: 'XY'"):
        load_measured(CWRU_DIR / HEALTHY, channel="XY")


@pytest.mark.parametrize("name", FAULTY)
def test_kurtogram_band_kurtosis_matches_an_independent_band_pass(name: str) -> None:
    """The tree's K in its chosen band against K of the project's envelope (4th-order Butterworth,
    zero phase, |analytic signal|) of the same band: two different filters of one band (the tree's
    FIR cut-off lies 10 % past the band's half width, the Butterworth is -3 dB at the edges),
    measured 0-4 % apart on these files; held to 10 %. K of the complex envelope (the band's analytic
    signal): K removes its mean, which the magnitude's is not."""
    recording = load_measured(CWRU_DIR / name)
    signal, rate_hz = recording.signal_m_s2, recording.sampling_rate_hz
    kurtogram, band_hz = envelope_band_from_kurtogram(signal, rate_hz, 3 * OUTER_RACE_RATIO * recording.shaft_speed_hz)
    assert spectral_kurtosis(band_analytic_signal(signal, rate_hz, band_hz)) == pytest.approx(kurtogram.kurtosis, rel=0.10)
