"""Against a recording, a case with a housing is compared where the sensor is (issue 18): the models' sensor
channel through the identical envelope pipeline, and the report says so beside the envelope's shape. CI: the
channel choice (3 s) and a short housed CWRU case against its recording (about 5 s); slow: the CWRU 6 o'clock
cases (about 30 s each on the shared machine, most of it the recording's f_o search and envelope)."""

import dataclasses

import numpy as np
import pytest

from cases import builtin_case
from cases.housing import cwru_housing
from cases.response import SENSOR
from comparisons.agreement.crosscheck import case_for_recording, evaluate
from comparisons.agreement.sources import source_for_recording
from comparisons.reports.envelope_shape import channel_sentence, envelope_shape_figure, signature_differences
from comparisons.studies.cwru import cwru_recordings
from comparisons.studies.cwru_goal import measure_goal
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


def test_against_a_recording_the_report_names_the_sensor_and_draws_the_envelope_beside_the_recording():
    """A housed CWRU case (0.3 s) with its recording: compared on the sensor, said so; the per-line differences
    the report tables (``signature_differences``, every model) are the envelope metric's for the reference
    model (two computations, equal to rounding: 1e-12); the shape figure draws every source's spectrum
    normalised to its largest compared line, so its highest line peak reads 1 within the display spectrum's
    Hann scalloping (a line between bins reads up to 15.1 % low, never high): measured 0.866 (model, 5 Hz
    bins) and 0.875 (recording); held to [0.849, 1.005]."""
    name = "cwru-or007-6"
    recording = cwru_recordings([name])[name]
    case = case_for_recording(builtin_case(name), recording)
    case = dataclasses.replace(case, housing=cwru_housing(),
                               simulation=dataclasses.replace(case.simulation, duration_s=0.3))
    check = evaluate(case, {"lumped": simulate(case)}, recording)
    assert check.channel == "shaft" and check.envelope_channel == SENSOR
    assert "against the recording on the sensor channel (the housing's accelerometer" in channel_sentence(check)
    metric = [m.value for m in check.metrics if m.metric == "envelope_signature_difference"]
    assert signature_differences(check)["lumped"] == pytest.approx(metric, abs=1e-12)
    assert {m.channel for m in check.metrics if m.metric.startswith("envelope_")} == {SENSOR}
    figure = envelope_shape_figure(check)
    drawn = [line for line in figure.axes[0].lines if len(line.get_xdata()) > len(case.agreement.orders)]
    assert len(drawn) == 2  # the model and the recording
    for line in drawn:
        x, y = line.get_xdata(), line.get_ydata()
        near = [y[np.abs(x - n) < 0.05].max() for n in case.agreement.orders]
        assert 0.849 <= max(near) <= 1.005, near
        assert x.max() <= 5.5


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


@pytest.mark.slow
def test_both_fidelities_against_the_6_oclock_recordings_with_the_identified_housing():
    """Issue 18's goal, measured (``comparisons.studies.cwru_goal.measure_goal``: lumped and mesh3d, CWRU housing,
    the built-in cases' 0.5 s; about 2.5 min on the shared machine). Per line 1-3 f_o |model - recording| of
    the normalised envelope lines: lumped OR007@6 0 / 0.125 / 0.273, OR021@6 0 / 0.048 / 0.097; mesh3d 0 / 0.110
    / 0.261 and 0 / 0.198 / 0.355 (without the housing mesh3d's largest are 0.391 and 0.393). Held to 0.01 (the
    runs are deterministic; a few times the rounding of the README's digits); the goal (0.25) is met by lumped
    on OR021@6 only, and every miss is the 3 f_o line."""
    rows = {(row.case, row.model): row for row in measure_goal(workers=1)}
    expected = {("cwru-or007-6", "lumped"): (0.0, 0.125, 0.273), ("cwru-or021-6", "lumped"): (0.0, 0.048, 0.097),
                ("cwru-or007-6", "multibody"): (0.0, 0.110, 0.261), ("cwru-or021-6", "multibody"): (0.0, 0.198, 0.355)}
    assert set(rows) == set(expected)
    for key, per_line in expected.items():
        assert rows[key].channel == SENSOR
        assert rows[key].per_line == pytest.approx(per_line, abs=0.01), key
    assert [key for key, row in rows.items() if row.met] == [("cwru-or021-6", "lumped")]
    assert all(int(np.argmax(row.per_line)) == 2 for row in rows.values())
