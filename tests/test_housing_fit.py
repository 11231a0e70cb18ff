"""Identification of the housing from CWRU's healthy recording (issue 18) and the ``housing-fit`` command.
Runs in about 8 s (CI; three fits of a 5 s, 48 kHz recording)."""

import tomllib
from pathlib import Path

import numpy as np
import pytest

from cases.housing import CWRU_RESONATORS, Housing, Resonator, housing_from_file
from comparisons.cli.commands import main
from comparisons.recordings.readers import read_recording
from comparisons.studies.housing_fit import DEFAULT_BAND_HZ, fit_housing

HEALTHY = Path(__file__).resolve().parents[2] / "shared" / "data" / "cwru" / "normal_0_97.mat"


def test_the_fit_reproduces_the_committed_cwru_housing_and_follows_the_spectrum():
    """The committed ``cases.housing.CWRU_RESONATORS`` are this fit's output (copied, on purpose; this test
    keeps them in step with the fit). Tolerances: 1e-6 on f_r and ζ_r (least squares from the same start;
    measured identical). The fit's rms residual over 2-5.5 kHz is 2.46 dB (measured; held below 3 dB, and
    a single resonator, the simplest model, stays above it: 3.36 dB measured)."""
    recording = read_recording(HEALTHY)
    fit = fit_housing(recording.signal_m_s2, recording.sampling_rate_hz, DEFAULT_BAND_HZ, 3, HEALTHY.name)
    found = [(r.frequency_hz, r.damping_ratio) for r in fit.housing.resonators]
    np.testing.assert_allclose(found, CWRU_RESONATORS, rtol=1e-6)
    assert fit.residual_db < 3.0
    single = fit_housing(recording.signal_m_s2, recording.sampling_rate_hz, DEFAULT_BAND_HZ, 1, HEALTHY.name)
    assert single.residual_db > fit.residual_db + 0.5
    assert all(DEFAULT_BAND_HZ[0] < f < DEFAULT_BAND_HZ[1] and 0.01 < zeta < 0.2 for f, zeta in found)


def test_the_command_writes_a_housing_table_the_case_files_read(tmp_path, capsys):
    out = tmp_path / "housing.toml"
    assert main(["housing-fit", str(HEALTHY), "--out", str(out)]) == 0
    housing = housing_from_file(tomllib.loads(out.read_text())["housing"])
    assert isinstance(housing, Housing) and all(isinstance(r, Resonator) for r in housing.resonators)
    np.testing.assert_allclose([(r.frequency_hz, r.damping_ratio) for r in housing.resonators], CWRU_RESONATORS,
                               rtol=1e-12)  # written with repr: every digit survives the file
    assert "normal_0_97.mat" in housing.resonators[0].sources["frequency_hz"]
    assert "wrote" in capsys.readouterr().out


@pytest.mark.parametrize("arguments, message", [
    (["--band", "2000"], "--band"),
    (["--band", "2000,30000"], "--band"),
    (["--resonators", "0"], "--resonators"),
    (["--resonators", "40"], "--resonators"),
])
def test_bad_options_exit_2_naming_the_option(tmp_path, capsys, arguments, message):
    out = tmp_path / "housing.toml"
    assert main(["housing-fit", str(HEALTHY), "--out", str(out), *arguments]) == 2
    assert message in capsys.readouterr().err
    assert not out.exists()
