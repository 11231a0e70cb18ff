"""Measured CWRU recordings: reading them, and their envelope spectra's ball-pass lines.

The recordings are read where they live, ``../shared/data/cwru/`` beside the repository (never
copied in). One fixed band for every file: 2-5 kHz, a structural resonance band of the test rig
(the README's suggestion). Measured with it (peak over the median of 10-1000 Hz, and the peak's
offset from n x 3.5848 x the file's speed), every faulty file has lines > 30 at f_o, 2 f_o, 3 f_o
and the healthy one < 3. But the lines sit 0.3 % above 3.5848 x speed: the shaft-rate line of the
raw spectrum confirms the file's speed and the 120 Hz mains line the sampling rate, so the
bearing's effective ratio is about 3.597. At 3 f_o that puts four of the five faulty files 1.03 to
1.26 Hz away, past the 1 Hz tolerance; those cases are strict xfails, and a separate test checks
that all lines are harmonics of one measured f_o within 0.5 % of the published ratio.
"""

from __future__ import annotations

import functools
import os
from pathlib import Path

import numpy as np
import pytest
import scipy.io

from cases.errors import CaseError
from comparisons.recordings.measured import STANDARD_GRAVITY_M_S2, load_measured
from comparisons.signals.spectra import Spectrum, envelope_spectrum

OUTER_RACE_RATIO = 3.5848
BAND_HZ = (2000.0, 5000.0)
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
# 3 f_o offsets measured with BAND_HZ (Hz): the line is 0.3 % above 3 x 3.5848 x speed.
THIRD_LINE_PAST_TOLERANCE = {
    "12k_Drive_End_OR007@3_0_144.mat": 1.26,
    "12k_Drive_End_OR007@6_0_130.mat": 1.03,
    "12k_Drive_End_OR007@12_0_156.mat": 1.06,
    "48k_Drive_End_OR007@6_0_135.mat": 1.12,
}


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


def _frequency_cases() -> list:
    cases = []
    for name in FAULTY:
        for order in (1, 2, 3):
            marks = []
            if order == 3 and name in THIRD_LINE_PAST_TOLERANCE:
                marks = [
                    pytest.mark.xfail(
                        strict=True,
                        reason=f"3 f_o measured {THIRD_LINE_PAST_TOLERANCE[name]} Hz above 3 x 3.5848 x speed",
                    )
                ]
            cases.append(pytest.param(name, order, marks=marks, id=f"{name}-{order}fo"))
    return cases


@pytest.mark.parametrize("name", FAULTY)
@pytest.mark.parametrize("order", [1, 2, 3])
def test_faulty_recordings_have_clear_envelope_lines(name: str, order: int) -> None:
    _, height = _line(name, order)
    assert height > 20


@pytest.mark.parametrize(("name", "order"), _frequency_cases())
def test_faulty_lines_are_within_1_hz_of_the_published_ratio(name: str, order: int) -> None:
    f_o_hz, _ = _envelope(name)
    frequency_hz, _ = _line(name, order)
    assert abs(frequency_hz - order * f_o_hz) <= LINE_TOLERANCE_HZ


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
