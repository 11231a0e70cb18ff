"""The ``[housing]`` case table (issue 18): read, checked key by key, none by default; Response's named
channels in response.npz. Runs in about 1 s (CI)."""

import dataclasses
import math
import tomllib

import numpy as np
import pytest

from cases import builtin_case
from cases.errors import CaseError
from cases.housing import cwru_housing, housing_toml, sawalhi_randall_housing
from cases.response import SENSOR, Response
from cases.toml_io import case_from_mapping
from lumped import simulate

ANCHOR = """
[housing]
pedestal_mass_kg = 6.638
pedestal_stiffness_x_n_m = 1.51e7
pedestal_stiffness_y_n_m = 1.51e7
pedestal_damping_x_n_s_m = 2210.7
pedestal_damping_y_n_s_m = 2210.7
sensor_angle_deg = 180.0
sources = { pedestal_mass_kg = "Sawalhi and Randall 2008" }
[[housing.resonators]]
frequency_hz = 15000.0
damping_ratio = 0.05
mass_kg = 1.0
angle_deg = 180.0
"""


def document(text: str = ANCHOR) -> dict:
    return {"name": "housed", "base": "paper-6205", **tomllib.loads(text)}


def test_the_anchor_table_gives_sawalhi_and_randall_stiffness_and_damping():
    """The issue's public implementation: a 1 kg resonator at 8.8826e9 N/m and 9424.8 N s/m is 15 kHz, 5 %
    (k = m (2π f)², c = 2 ζ m 2π f, to the 5 digits quoted)."""
    housing = case_from_mapping(document()).housing
    resonator = housing.resonators[0]
    assert resonator.stiffness_n_m == pytest.approx(8.8826e9, rel=1e-5)
    assert resonator.damping_n_s_m == pytest.approx(9424.8, rel=1e-5)
    assert housing.sources["pedestal_mass_kg"] == "Sawalhi and Randall 2008"
    assert housing.sources["pedestal_stiffness_x_n_m"] == "given in the case file"
    assert housing.sensor_angle_rad == pytest.approx(math.pi)


def test_no_housing_by_default_and_a_written_table_reads_back_equal():
    assert case_from_mapping({"name": "plain", "base": "paper-6205"}).housing is None
    anchor = sawalhi_randall_housing()
    awkward = dataclasses.replace(anchor, sources={  # quotes, backslashes, a tab, non-ASCII in a source
        **anchor.sources, "pedestal_mass_kg": 'C:\\rig\\"notes".txt, tab\there, µ'})
    for housing in (sawalhi_randall_housing(), cwru_housing(), awkward):
        assert case_from_mapping(document(housing_toml(housing))).housing == housing


@pytest.mark.parametrize("old, new, message", [
    ("pedestal_mass_kg = 6.638", "pedestal_mass_kg = -1.0", "housing.pedestal_mass_kg: -1 is outside the allowed range (0,"),
    ("pedestal_damping_y_n_s_m = 2210.7", "pedestal_damping_y_n_s_m = -3.0", "housing.pedestal_damping_y_n_s_m: -3 is outside"),
    ("pedestal_stiffness_x_n_m = 1.51e7\n", "", "housing.pedestal_stiffness_x_n_m: missing key"),
    ("sensor_angle_deg = 180.0", "sensor_angle_deg = 400.0", "housing.sensor_angle_deg: 400 is outside the allowed range [-360,"),
    ("sensor_angle_deg = 180.0", 'sensor_angle_deg = "up"', "housing.sensor_angle_deg: expected a number"),
    ("damping_ratio = 0.05", "damping_ratio = 1.5", "housing.resonators[0].damping_ratio: 1.5 is outside"),
    ("frequency_hz = 15000.0", "frequency_hz = 0.0", "housing.resonators[0].frequency_hz: 0 is outside the allowed range (0,"),
    ("frequency_hz = 15000.0", "frequency_hz = 30000.0",
     "housing.resonators[0].frequency_hz: 30000 is outside the allowed range (0, 25000) (below a quarter of"),
    ("mass_kg = 1.0", "mass_kg = 1.0\ncolour = 3", "housing.resonators[0].colour: unknown key"),
    ("sources = {", "colour = 1\nsources = {", "housing.colour: unknown key"),
    ('pedestal_mass_kg = "Sawalhi and Randall 2008"', 'pedestal_mass_kg = 3',
     "housing.sources.pedestal_mass_kg: expected a non-empty string"),
])
def test_bad_values_name_the_key_the_value_and_the_range(old, new, message):
    text = ANCHOR.replace(old, new, 1)
    assert text != ANCHOR
    with pytest.raises(CaseError) as error:
        case_from_mapping(document(text))
    assert message in str(error.value)


def test_response_npz_carries_the_named_channels_for_plain_numpy(tmp_path):
    case = builtin_case("single-defect")
    case = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=0.2),
                               housing=sawalhi_randall_housing())
    response = simulate(case)
    assert response.channel_names == ("shaft", SENSOR)
    assert response.channel_angles_deg == {SENSOR: pytest.approx(180.0)}
    path = response.save_npz(tmp_path / "response.npz")
    with np.load(path, allow_pickle=False) as data:  # plain numpy: today's arrays and one more per channel
        assert {"t_s", "ax_m_s2", "ay_m_s2", "channel_sensor_m_s2"} <= set(data.files)
        np.testing.assert_array_equal(data["channel_sensor_m_s2"], response.channels[SENSOR])
    loaded = Response.load_npz(path)
    np.testing.assert_array_equal(loaded.channel_acceleration_m_s2(SENSOR), response.channels[SENSOR])
    np.testing.assert_array_equal(loaded.channel_acceleration_m_s2("shaft", "y"), response.ay_m_s2)
    with pytest.raises(ValueError, match="'pedestal' is not one of"):
        loaded.channel_acceleration_m_s2("pedestal")


def test_lines_json_says_which_channel_its_lines_use():
    from comparisons.signals.response_lines import lines_document, response_lines

    case = builtin_case("single-defect")
    case = dataclasses.replace(case, simulation=dataclasses.replace(case.simulation, duration_s=0.25))
    plain = simulate(case)
    document = lines_document(plain, case, response_lines(plain, case))
    assert document["channel"] == "shaft" and SENSOR not in document
    housed_case = dataclasses.replace(case, housing=cwru_housing())
    housed = simulate(housed_case)
    document = lines_document(housed, housed_case, response_lines(housed, housed_case))
    assert document["channel"] == "shaft"
    assert document[SENSOR]["angle_deg"] == pytest.approx(180.0)
    assert len(document[SENSOR]["amplitude_m_s2"]) == len(document["orders"])
    assert document[SENSOR]["dominant_order"] in (1, 2, 3)
