"""Recording readers: the registry, the choice by kind or content, units, direction and bad input.

Every file here is written by the test itself (synthetic samples with known values), so each
expected value is exact: the unit conversion is 1 g = 9.80665 m/s² (CGPM 1901).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import scipy.io

from cases.errors import CaseError
from comparisons.recordings.measured import (
    READERS,
    STANDARD_GRAVITY_M_S2,
    RecordingOptions,
    load_measured,
)
from comparisons.recordings.readers import detect_kind, read_recording
from comparisons.recordings.recording import option_metadata, option_name, require_duration, require_duration_for_lines

SAMPLES = np.sin(np.arange(600) * 0.3)


@pytest.fixture()
def files(tmp_path: Path) -> dict[str, Path]:
    """One file of each kind holding SAMPLES; names that do not give the kind away."""
    paths = {
        "cwru": tmp_path / "12k_rig_7.mat",
        "mat": tmp_path / "bench.mat",
        "csv": tmp_path / "logger.dat",
        "npy": tmp_path / "capture.bin",
    }
    scipy.io.savemat(paths["cwru"], {"X007_DE_time": SAMPLES[:, None], "X007_FE_time": -SAMPLES[:, None], "X007RPM": 1750})
    scipy.io.savemat(paths["mat"], {"acc": SAMPLES[None, :], "grid": np.ones((3, 4)), "fs": 10_000.0})
    paths["csv"].write_text("accel\n" + "\n".join(f"{v:.17g}" for v in SAMPLES) + "\n")
    with open(paths["npy"], "wb") as handle:
        np.save(handle, SAMPLES)
    return paths


def test_registry_lists_every_reader() -> None:
    assert set(READERS) == {"cwru", "mat", "csv", "npy"}
    assert option_metadata("kind")["choices"] == ("auto", *READERS)
    assert option_name("variable") == "--measured-variable"


def test_kind_is_chosen_by_content_not_by_name(files: dict[str, Path]) -> None:
    assert {kind: detect_kind(path) for kind, path in files.items()} == {k: k for k in files}


def test_each_reader_returns_the_samples_in_m_s2(files: dict[str, Path]) -> None:
    cwru = load_measured(files["cwru"])
    assert (cwru.kind, cwru.unit, cwru.channel) == ("cwru", "g", "DE")
    assert (cwru.shaft_speed_rpm, cwru.sampling_rate_hz) == (1750.0, 12_000.0)
    np.testing.assert_array_equal(cwru.signal_m_s2, SAMPLES * STANDARD_GRAVITY_M_S2)
    mat = load_measured(files["mat"], variable="acc", sampling_rate_hz=10_000.0, shaft_speed_rpm=1800.0, unit="g")
    assert (mat.kind, mat.unit, mat.channel) == ("mat", "g", "acc")
    np.testing.assert_array_equal(mat.signal_m_s2, SAMPLES * STANDARD_GRAVITY_M_S2)
    csv = load_measured(files["csv"], sampling_rate_hz=10_000.0, shaft_speed_rpm=1800.0)
    assert (csv.kind, csv.unit, csv.channel) == ("csv", "m/s^2", "accel")
    np.testing.assert_allclose(csv.signal_m_s2, SAMPLES, rtol=1e-15)
    npy = load_measured(files["npy"], sampling_rate_hz=10_000.0, shaft_speed_rpm=1800.0, unit="m/s^2")
    assert (npy.kind, npy.unit, npy.channel) == ("npy", "m/s^2", "0")
    np.testing.assert_array_equal(npy.signal_m_s2, SAMPLES)


def test_direction_is_carried_and_stated(files: dict[str, Path]) -> None:
    assert load_measured(files["cwru"]).direction == "x"
    recording = load_measured(files["cwru"], direction="y")
    assert recording.direction == "y"
    assert "compared along y" in recording.describe() and "stored in g" in recording.describe()
    with pytest.raises(CaseError, match=r"^--measured-direction: 'z' is not allowed; allowed: x, y$"):
        load_measured(files["cwru"], direction="z")


def test_an_explicit_kind_overrides_the_content(files: dict[str, Path]) -> None:
    """A CWRU file read as a generic .mat: the user names the variable, the rate and the speed."""
    recording = load_measured(files["cwru"], kind="mat", variable="X007_FE_time", sampling_rate_hz=5_000.0, shaft_speed_rpm=900.0)
    assert (recording.kind, recording.unit, recording.sampling_rate_hz) == ("mat", "m/s^2", 5_000.0)
    np.testing.assert_array_equal(recording.signal_m_s2, -SAMPLES)
    with pytest.raises(CaseError, match=r"^--measured-kind: 'cwru' but bench.mat holds no CWRU channel .*allowed for it: mat"):
        load_measured(files["mat"], kind="cwru")
    with pytest.raises(CaseError, match="^--measured-kind: 'wav' is not allowed; allowed: auto, cwru, mat, csv, npy$"):
        load_measured(files["cwru"], kind="wav")


def test_a_mat_without_cwru_variables_needs_a_variable_and_a_rate(files: dict[str, Path]) -> None:
    not_cwru = r"^--measured-variable: bench.mat is not a CWRU file; name its signal variable, one of \['acc'\]$"
    with pytest.raises(CaseError, match=not_cwru):
        load_measured(files["mat"])
    with pytest.raises(CaseError, match=r"^--measured-variable: 'speed' is not in bench.mat; allowed: \['acc'\]$"):
        load_measured(files["mat"], variable="speed")
    with pytest.raises(CaseError, match=r"^--measured-variable: 'grid' in bench.mat has shape \(3, 4\); a recording is one"):
        load_measured(files["mat"], variable="grid")
    with pytest.raises(CaseError, match=r"^--measured-rate-hz: a generic Matlab file \(bench.mat\) does not store it; give"):
        load_measured(files["mat"], variable="acc", shaft_speed_rpm=1800.0)
    with pytest.raises(CaseError, match=r"^--measured-rpm: a generic Matlab file"):
        load_measured(files["mat"], variable="acc", sampling_rate_hz=10_000.0)


def test_units_are_converted_and_a_contradiction_is_refused(files: dict[str, Path]) -> None:
    in_g = load_measured(files["npy"], sampling_rate_hz=1e4, shaft_speed_rpm=1800.0, unit="g")
    np.testing.assert_array_equal(in_g.signal_m_s2, SAMPLES * 9.80665)
    assert load_measured(files["cwru"], unit="g").unit == "g"
    with pytest.raises(CaseError, match=r"^--measured-unit: 'm/s\^2' contradicts 12k_rig_7.mat, whose samples are in g"):
        load_measured(files["cwru"], unit="m/s^2")
    with pytest.raises(CaseError, match=r"^--measured-unit: 'mm/s' is not allowed; allowed: g, m/s\^2$"):
        load_measured(files["npy"], unit="mm/s")


def test_npy_columns_and_shapes(tmp_path: Path) -> None:
    np.save(tmp_path / "two.npy", np.stack([SAMPLES, 2 * SAMPLES], axis=1))
    recording = load_measured(tmp_path / "two.npy", channel="1", sampling_rate_hz=1e4, shaft_speed_rpm=1800.0)
    np.testing.assert_array_equal(recording.signal_m_s2, 2 * SAMPLES)
    no_column = r"^--channel: None is not a column of two.npy \(shape \(600, 2\)\); allowed: a column index 0 to 1$"
    with pytest.raises(CaseError, match=no_column):
        load_measured(tmp_path / "two.npy", sampling_rate_hz=1e4, shaft_speed_rpm=1800.0)
    np.save(tmp_path / "cube.npy", np.ones((2, 2, 2)))
    with pytest.raises(CaseError, match="allowed: real numbers, 1-D or 2-D"):
        load_measured(tmp_path / "cube.npy", sampling_rate_hz=1e4, shaft_speed_rpm=1800.0)
    with pytest.raises(CaseError, match=r"^--measured-rate-hz: a \.npy recording \(two.npy\) does not store it"):
        load_measured(tmp_path / "two.npy", channel="0", shaft_speed_rpm=1800.0)


def test_a_too_short_recording_says_how_long_it_is_and_must_be(files: dict[str, Path]) -> None:
    """600 samples at 12 kHz: 599 / 12000 = 0.0499167 s."""
    message = (
        r"^--measured: 12k_rig_7.mat channel DE is 0.0499167 s long \(600 samples at 12000 Hz\) "
        r"and must be at least 0.2 s long$"
    )
    recording = load_measured(files["cwru"])
    with pytest.raises(CaseError, match=message):
        require_duration(recording, 0.2)
    with pytest.raises(CaseError, match=r"must be at least 0.1 s long \(transient 0.1 s\)$"):
        require_duration(recording, 0.1, "transient 0.1 s")


def test_bad_overrides_name_their_option(files: dict[str, Path]) -> None:
    with pytest.raises(CaseError, match=r"^--measured-rpm: -5 is outside the allowed range \(0, inf\)$"):
        RecordingOptions(shaft_speed_rpm=-5.0)
    with pytest.raises(CaseError, match=r"^--measured-rate-hz: must be a finite number, got nan$"):
        RecordingOptions(sampling_rate_hz=float("nan"))
    with pytest.raises(CaseError, match=r"^--measured-rpm: expected a number, got '1800' \(str\)$"):
        RecordingOptions(shaft_speed_rpm="1800")


def test_undetectable_content_is_refused(tmp_path: Path) -> None:
    (tmp_path / "noise.bin").write_bytes(bytes(range(256)) * 4)
    unknown = r"^--measured-kind: cannot tell what kind of recording noise.bin is .*allowed: cwru, mat, csv, npy$"
    with pytest.raises(CaseError, match=unknown):
        read_recording(tmp_path / "noise.bin")


def test_cwru_file_with_two_recordings_picks_the_one_its_name_gives(tmp_path: Path) -> None:
    variables = {"X097_DE_time": np.ones((50, 1)), "X098_DE_time": 2 * np.ones((50, 1)), "X097RPM": 1797, "X098RPM": 1772}
    scipy.io.savemat(tmp_path / "12k_normal_1_98.mat", variables)
    recording = load_measured(tmp_path / "12k_normal_1_98.mat")
    assert recording.signal_m_s2[0] == pytest.approx(2 * STANDARD_GRAVITY_M_S2)
    assert (recording.shaft_speed_rpm, recording.sampling_rate_hz) == (1772.0, 12_000.0)
    scipy.io.savemat(tmp_path / "12k_other.mat", variables)
    with pytest.raises(CaseError, match="^--channel: 12k_other.mat holds several DE recordings"):
        load_measured(tmp_path / "12k_other.mat")
    scipy.io.savemat(tmp_path / "unknown_98.mat", {"X098_DE_time": np.ones((50, 1))})
    with pytest.raises(CaseError, match="^--measured-rate-hz: not stored in unknown_98.mat"):
        load_measured(tmp_path / "unknown_98.mat")
    with pytest.raises(CaseError, match="^--measured-rpm: unknown_98.mat has no X098RPM variable"):
        load_measured(tmp_path / "unknown_98.mat", sampling_rate_hz=12_000.0)


def test_missing_file_is_refused(tmp_path: Path) -> None:
    with pytest.raises(CaseError, match="^--measured: recording .* does not exist"):
        load_measured(tmp_path / "absent.mat")


def test_csv_with_a_time_column(tmp_path: Path) -> None:
    t_s = np.arange(100) / 20_000.0
    rows = "\n".join(f"{t:.17g},{np.sin(t * 700):.17g},{t:.17g}" for t in t_s)
    (tmp_path / "run.csv").write_text(f"time_s,accel_m_s2,other\n{rows}\n")
    recording = load_measured(tmp_path / "run.csv", channel="accel_m_s2", shaft_speed_rpm=1800.0)
    assert recording.sampling_rate_hz == pytest.approx(20_000.0, rel=1e-9)
    np.testing.assert_allclose(recording.signal_m_s2, np.sin(t_s * 700))
    with pytest.raises(CaseError, match=r"^--channel: run.csv has several signal columns \['accel_m_s2', 'other'\]"):
        load_measured(tmp_path / "run.csv", shaft_speed_rpm=1800.0)
    with pytest.raises(CaseError, match="^--measured-rate-hz: 10000 Hz contradicts"):
        load_measured(tmp_path / "run.csv", channel="other", shaft_speed_rpm=1800.0, sampling_rate_hz=10_000.0)
    with pytest.raises(CaseError, match="^--measured-rpm: a CSV recording"):
        load_measured(tmp_path / "run.csv", channel="accel_m_s2")


def test_csv_with_one_signal_column(tmp_path: Path) -> None:
    (tmp_path / "one.csv").write_text("0.5\n-0.25\n1.0\n")
    recording = load_measured(tmp_path / "one.csv", shaft_speed_rpm=1800.0, sampling_rate_hz=12_000.0)
    np.testing.assert_array_equal(recording.signal_m_s2, [0.5, -0.25, 1.0])
    assert (recording.channel, recording.sampling_rate_hz) == ("signal", 12_000.0)
    with pytest.raises(CaseError, match="^--measured-rate-hz: one.csv has no time_s column"):
        load_measured(tmp_path / "one.csv", shaft_speed_rpm=1800.0)


def test_a_recording_too_short_for_the_lines_says_what_the_lines_need(files: dict[str, Path]) -> None:
    """600 samples at 12 kHz (0.0499 s) against 0.01 s of transient + 10 periods of 1000 Hz x 0.99
    = 0.0101 s, at least 0.1 s (cases.lines): it must be 0.11 s long."""
    recording = load_measured(files["cwru"])
    message = (
        r"^--measured: 12k_rig_7.mat channel DE is 0.0499167 s long \(600 samples at 12000 Hz\) and must be at least "
        r"0.11 s long \(the 0.01 s transient cut plus 10 periods of f_o = 990 Hz, at least 0.1 s\)$"
    )
    with pytest.raises(CaseError, match=message):
        require_duration_for_lines(recording, 0.01, 1000.0, 0.01)
    np.save(files["npy"].parent / "long.npy", np.zeros(1201))  # 0.1 s at 12 kHz: just long enough
    long = load_measured(files["npy"].parent / "long.npy", sampling_rate_hz=12_000.0, shaft_speed_rpm=1800.0)
    require_duration_for_lines(long, 0.0, 1000.0)
