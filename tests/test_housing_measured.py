"""Against a recording, a case with a housing is compared where the sensor is (issue 18): the models' sensor
channel through the identical envelope pipeline. CI: the channel choice (3 s); slow: the CWRU 6 o'clock cases
(about 30 s each on the shared machine, most of it the recording's f_o search and envelope)."""

import dataclasses

import numpy as np
import pytest

from cases import builtin_case
from cases.housing import cwru_housing
from cases.response import SENSOR
from comparisons.agreement.crosscheck import case_for_recording, evaluate
from comparisons.agreement.sources import source_for_recording
from comparisons.studies.cwru import cwru_recordings
from lumped import simulate


def envelope_signature_difference(case, recording) -> float:
    check = evaluate(case, {"lumped": simulate(case)}, recording)
    found = {source.name: source.lines[recording.direction].amplitudes for source in check.envelope}
    model, measured = (found[name] / found[name].max() for name in ("lumped", "measured"))
    return float(np.max(np.abs(model - measured)))


def test_the_sensor_channel_is_what_a_recording_is_set_against():
    case = builtin_case("single-defect")
    case = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=0.25))
    plain = simulate(case)
    assert source_for_recording(plain, case, "x").accelerations_m_s2["x"] is plain.ax_m_s2
    housed = simulate(dataclasses.replace(case, housing=cwru_housing()))
    assert source_for_recording(housed, case, "x").accelerations_m_s2 == {"x": housed.channels[SENSOR]}


@pytest.mark.slow
@pytest.mark.parametrize(("name", "measured_shaft", "measured_sensor"), [("cwru-or007-6", 0.420, 0.273),
                                                                        ("cwru-or021-6", 0.328, 0.097)])
def test_the_housing_brings_the_envelope_signature_closer_to_the_recording(name, measured_shaft, measured_sensor):
    """Measured (lumped, cases as of this test's commit): OR007@6 0.420 on the shaft, 0.273 on the sensor; OR021@6
    0.328 and 0.097 (the issue's goal is 0.25 per line): the README's figures, held to 0.01 (the lines are
    deterministic; 0.01 is a few times the rounding of the quoted digits). Asserted too: the sensor is closer by
    at least 0.1 on both (measured 0.147 and 0.231)."""
    recording = cwru_recordings([name])[name]
    case = case_for_recording(builtin_case(name), recording)
    shaft = envelope_signature_difference(case, recording)
    sensor = envelope_signature_difference(dataclasses.replace(case, housing=cwru_housing()), recording)
    assert sensor < shaft - 0.1
    assert shaft == pytest.approx(measured_shaft, abs=0.01) and sensor == pytest.approx(measured_sensor, abs=0.01)
