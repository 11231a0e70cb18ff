"""The cross-check on a named channel (issue 18): the models compared where the housing's sensor is, with the
same metrics and tolerances as on the shaft, and the report saying which channel it compares.
CI: lumped on short housed validation cases (about 4 s with the report) and lumped against mesh3d on the short
2-notch case (about 10 s, the mesh3d run; 28 s on the loaded shared machine); slow: both validation cases
over their whole 0.4 s (about 40 s each on the shared machine)."""

import dataclasses
import json

import numpy as np
import pytest

from cases import builtin_case
from cases.errors import CaseError
from cases.housing import cwru_housing
from cases.lines import line_amplitudes
from cases.response import SENSOR
from comparisons.agreement.crosscheck import evaluate
from comparisons.agreement.metrics import all_passed
from comparisons.reports.crosscheck_report import write_cross_check_report
from comparisons.studies.cwru_housing import housing_option, with_housing
from lumped import LumpedSettings, simulate
from multibody import MultibodySettings
from multibody import simulate as simulate_multibody

ORDERS = (1, 2, 3)


def short(name: str, housing=None, duration_s: float = 0.16):
    """The validation case over 0.16 s after a 0.05 s start-up (as tests/test_crosscheck.py: >= 10 ball passes)."""
    case = builtin_case(name)
    simulation = dataclasses.replace(case.simulation, duration_s=duration_s, transient_s=0.05)
    return dataclasses.replace(case, simulation=simulation, housing=housing)


@pytest.fixture(scope="module")
def housed():
    """Each validation case with the CWRU housing through the lumped 2-DOF and 3-DOF variants (two models)."""
    found = {}
    for name in ("two-defects-20deg", "three-defects-13.33deg"):
        case = short(name, cwru_housing())
        found[name] = case, {"lumped": simulate(case), "lumped-3": simulate(case, LumpedSettings(degrees_of_freedom=3))}
    return found


@pytest.mark.parametrize(("name", "order"), [("two-defects-20deg", 2), ("three-defects-13.33deg", 3)])
def test_the_models_are_compared_on_the_sensor_channel_with_the_shaft_metrics(housed, name, order):
    """On ``sensor`` the compared lines are the sensor's own (the exact line estimator on the channel, to the
    last bit: the same code path), every metric says its channel, and the shaft's metrics (dominant order,
    signature within the case's 0.25, peak frequency within 1 Hz) are all there and pass between two
    lumped variants, whose sensor lines differ (3-DOF carries z)."""
    case, responses = housed[name]
    check = evaluate(case, responses, channel=SENSOR)
    assert check.channel == SENSOR and check.directions == (SENSOR,) and check.envelope_channel is None
    expected = line_amplitudes(responses["lumped"].channels[SENSOR], responses["lumped"].sampling_rate_hz,
                               case.outer_race_frequency_hz, ORDERS, case.simulation.transient_s).amplitudes
    assert np.array_equal(check.processed[0].lines[SENSOR].amplitudes, expected)
    shaft = line_amplitudes(responses["lumped"].ax_m_s2, responses["lumped"].sampling_rate_hz,
                            case.outer_race_frequency_hz, ORDERS, case.simulation.transient_s).amplitudes
    assert not np.allclose(expected / expected.max(), shaft / shaft.max(), atol=0.02)  # the channel did switch
    assert {m.channel for m in check.metrics} == {SENSOR} and {m.direction for m in check.metrics} == {SENSOR}
    kinds = {m.metric for m in check.metrics}
    assert kinds == {"dominant_order", "signature_difference", "amplitude_ratio_db", "peak_frequency_offset_hz"}
    assert all(m.passed for m in check.metrics if m.passed is not None)
    assert [m.value for m in check.metrics if m.metric == "dominant_order"] == [order]


def test_a_channel_the_response_lacks_is_refused_naming_it():
    case = short("two-defects-20deg")
    with pytest.raises(CaseError, match=r"channel: 'sensor' is not a channel of lumped .*\['shaft'\].*no \[housing\]"):
        evaluate(case, {"lumped": simulate(case)}, channel=SENSOR)


def test_the_report_and_lines_json_say_the_channel(housed, tmp_path):
    case, responses = housed["two-defects-20deg"]
    write_cross_check_report([evaluate(case, responses, channel=SENSOR)], tmp_path, 1.0)
    text = (tmp_path / "report.md").read_text()
    assert "compared with each other on the sensor channel (the housing's accelerometer" in text
    assert "Lines of the sensor channel" in text and "Lines along x" not in text
    summary = json.loads((tmp_path / "summary.json").read_text())["cases"][0]
    assert summary["channel"] == SENSOR and summary["envelope_channel"] is None
    lines = json.loads((tmp_path / case.name / "lumped" / "lines.json").read_text())
    assert lines["compared_on"] == {"models": SENSOR} and lines["channel"] == "shaft" and SENSOR in lines


def test_the_housing_option_reads_none_cwru_or_a_file(tmp_path):
    from cases.housing import housing_toml

    assert housing_option("none") is None and housing_option("cwru") == cwru_housing()
    path = tmp_path / "housing.toml"
    path.write_text(housing_toml(cwru_housing()))
    assert housing_option(str(path)) == cwru_housing()
    assert with_housing([builtin_case("single-defect")], cwru_housing())[0].housing == cwru_housing()
    with pytest.raises(CaseError, match="--housing: 'nowhere.toml' is neither one of"):
        housing_option("nowhere.toml")
    path.write_text("[other]\n")
    with pytest.raises(CaseError, match="has no \\[housing\\] table"):
        housing_option(str(path))


def fidelities_on_both_channels(case):
    """Lumped (reference) against mesh3d on one housed case: the cross-check on the shaft and on the sensor."""
    responses = {"lumped": simulate(case), "multibody": simulate_multibody(case, MultibodySettings(outer="mesh3d"))}
    return {channel: evaluate(case, responses, channel=channel) for channel in ("shaft", SENSOR)}


def largest_signature_difference(check) -> float:
    return max(m.value for m in check.metrics if m.metric == "signature_difference")


def assert_sensor_agrees_as_the_shaft(checks, order):
    """The shaft channel's metrics and tolerances (the case's [agreement]: same dominant order, each
    normalised line within 0.25, peaks within 1 Hz of n f_o) on the sensor, and the sensor's lines
    the dominant order the notches give."""
    shaft, sensor = checks["shaft"], checks[SENSOR]
    assert sensor.case.agreement == shaft.case.agreement
    assert {m.metric for m in sensor.metrics} == {m.metric for m in shaft.metrics}
    assert all_passed(shaft.metrics) and all_passed(sensor.metrics), [m.describe() for m in sensor.metrics
                                                                       if m.passed is False]
    assert [m.value for m in sensor.metrics if m.metric == "dominant_order"] == [order]


def test_lumped_and_mesh3d_agree_on_the_sensor_as_on_the_shaft_short():
    """2 notches, CWRU housing, 0.16 s. Measured (lumped vs mesh3d, lines 1-3 f_o): sensor 0.0011 / 0 / 0.084,
    shaft (x, the case's direction) 0.027 / 0 / 0.075; both within the shared 0.25 (the tolerance under test)."""
    assert_sensor_agrees_as_the_shaft(fidelities_on_both_channels(short("two-defects-20deg", cwru_housing())), 2)


@pytest.mark.slow
@pytest.mark.parametrize(("name", "order"), [("two-defects-20deg", 2), ("three-defects-13.33deg", 3)])
def test_lumped_and_mesh3d_agree_on_the_sensor_as_on_the_shaft(name, order):
    """The paper's validation cases over their 0.4 s with the CWRU housing: the same metrics pass on both
    channels. Measured (lines 1-3 f_o): 2 notches sensor 0.0011 / 0 / 0.084, shaft 0.027 / 0 / 0.075; 3 notches
    sensor 0.0014 / 0.062 / 0, shaft 0.0082 / 0.0125 / 0 (as the 0.16 s runs: periodic after the start-up);
    tolerance the case's 0.25 on both."""
    case = dataclasses.replace(builtin_case(name), housing=cwru_housing())
    assert_sensor_agrees_as_the_shaft(fidelities_on_both_channels(case), order)
