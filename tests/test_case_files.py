"""cases: TOML case files, built-in cases and the validation of every rule."""

import math

import numpy as np
import pytest

from cases import BUILTIN_CASES, CaseError, Response, builtin_case, load_case_file, resolve_case

EXAMPLE = """
name = "two-defects-20deg"
base = "paper-6205"            # a built-in parameter set
[[defects]]
angle_deg = 0.0
width_mm = 0.2
depth_mm = 0.1
[[defects]]
angle_deg = 20.0
width_mm = 0.2
depth_mm = 0.1
[operating]                    # optional overrides
shaft_speed_rpm = 1800
radial_load_n = 100
[simulation]                   # optional overrides
duration_s = 0.4
transient_s = 0.1
"""


def write(tmp_path, text, name="case.toml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_issue_example_file_loads_in_si_units(tmp_path):
    case = load_case_file(write(tmp_path, EXAMPLE))
    assert case.name == "two-defects-20deg"
    assert [d.angle_rad for d in case.defects] == pytest.approx([0.0, math.radians(20.0)])
    assert case.defects[0].width_m == pytest.approx(0.2e-3)
    assert case.defects[0].depth_m == pytest.approx(0.1e-3)
    assert case.operating.shaft_speed_rad_s == pytest.approx(1800 * 2 * math.pi / 60)
    assert case.outer_race_frequency_hz == pytest.approx(107.54, abs=0.01)


def test_file_and_builtin_of_the_same_case_are_equal(tmp_path):
    assert load_case_file(write(tmp_path, EXAMPLE)) == builtin_case("two-defects-20deg")


def test_overrides_reach_every_section(tmp_path):
    text = EXAMPLE + "\n[geometry]\nouter_groove_ratio = 0.54\n[agreement]\norders = [1, 2, 3, 4]\nsignature_tolerance = 0.2\n"
    case = load_case_file(write(tmp_path, text))
    assert case.geometry.outer_groove_ratio == 0.54
    assert case.agreement.orders == (1, 2, 3, 4)
    assert case.agreement.signature_tolerance == 0.2


def test_builtin_series_are_complete():
    names = set(BUILTIN_CASES)
    assert {"healthy", "two-defects-20deg", "three-defects-13.33deg"} <= names
    assert {f"number-{n}" for n in range(6)} <= names
    assert {f"interval-{a}deg" for a in (10, 20, 30, 40, 90, 180)} <= names
    assert {f"width-{w / 10:.1f}mm" for w in range(1, 6)} <= names
    assert len([n for n in names if n.startswith("distribution-")]) == 7
    spacing = np.diff([d.angle_deg for d in builtin_case("three-defects-13.33deg").defects])
    assert spacing == pytest.approx([40 / 3, 40 / 3])


def test_resolve_prefers_builtin_names_and_reads_paths(tmp_path):
    assert resolve_case("healthy").defects == ()
    assert resolve_case(str(write(tmp_path, EXAMPLE))).name == "two-defects-20deg"


# One test per validation rule; each asserts that the message names the offending field.
BAD_FILES = {
    "unknown top-level key": ("colour = 'red'\n", "colour"),
    "unknown operating key": ("[operating]\nspeed_rpm = 1800\n", "operating.speed_rpm"),
    "unknown defect key": ("[[defects]]\nangle_deg = 0\nwidth_mm = 0.2\ndepth_mm = 0.1\nlength_mm = 1\n", "defects[0].length_mm"),
    "missing defect key": ("[[defects]]\nangle_deg = 0\nwidth_mm = 0.2\n", "defects[0].depth_mm"),
    "wrong type": ("[operating]\nradial_load_n = 'heavy'\n", "operating.radial_load_n"),
    "NaN": ("[[defects]]\nangle_deg = nan\nwidth_mm = 0.2\ndepth_mm = 0.1\n", "defects[0].angle_deg"),
    "width zero": ("[[defects]]\nangle_deg = 0\nwidth_mm = 0.0\ndepth_mm = 0.1\n", "defects[0].width_mm"),
    "width negative": ("[[defects]]\nangle_deg = 0\nwidth_mm = -0.2\ndepth_mm = 0.1\n", "defects[0].width_mm"),
    "width at ball diameter": ("[[defects]]\nangle_deg = 0\nwidth_mm = 7.94\ndepth_mm = 0.1\n", "defects[0].width_mm"),
    "depth zero": ("[[defects]]\nangle_deg = 0\nwidth_mm = 0.2\ndepth_mm = 0\n", "defects[0].depth_mm"),
    "speed zero": ("[operating]\nshaft_speed_rpm = 0\n", "operating.shaft_speed_rpm"),
    "speed negative": ("[operating]\nshaft_speed_rpm = -1800\n", "operating.shaft_speed_rpm"),
    "load negative": ("[operating]\nradial_load_n = -1\n", "operating.radial_load_n"),
    "overlapping defects": (
        "[[defects]]\nangle_deg = 0\nwidth_mm = 0.2\ndepth_mm = 0.1\n"
        "[[defects]]\nangle_deg = 0.3\nwidth_mm = 0.2\ndepth_mm = 0.1\n",
        "defects[1]",
    ),
    "duplicate angle after wrapping": (
        "[[defects]]\nangle_deg = -5\nwidth_mm = 0.2\ndepth_mm = 0.1\n"
        "[[defects]]\nangle_deg = 355\nwidth_mm = 0.2\ndepth_mm = 0.1\n",
        "defects[1].angle_deg",
    ),
    "transient not shorter than duration": ("[simulation]\nduration_s = 0.2\ntransient_s = 0.2\n", "simulation.transient_s"),
    "sampling too slow for the lines": ("[simulation]\nsampling_rate_hz = 5000\n", "simulation.sampling_rate_hz"),
    "agreement orders out of range": ("[agreement]\norders = [1, 9]\n", "agreement.orders"),
}


@pytest.mark.parametrize("rule", sorted(BAD_FILES))
def test_each_validation_rule_names_the_field(tmp_path, rule):
    body, field = BAD_FILES[rule]
    text = 'name = "bad"\nbase = "paper-6205"\n' + body
    with pytest.raises(CaseError) as error:
        load_case_file(write(tmp_path, text))
    assert field in str(error.value)


def test_unknown_base_is_named(tmp_path):
    with pytest.raises(CaseError, match=r"base: unknown parameter set 'nsk-9999'.*paper-6205"):
        load_case_file(write(tmp_path, 'name = "x"\nbase = "nsk-9999"\n'))


@pytest.mark.parametrize("missing", ["name", "base"])
def test_missing_required_key_is_named(tmp_path, missing):
    lines = {"name": 'name = "x"\n', "base": 'base = "paper-6205"\n'}
    text = "".join(line for key, line in lines.items() if key != missing)
    with pytest.raises(CaseError, match=rf"^case.toml: {missing}: missing key"):
        load_case_file(write(tmp_path, text))


def test_range_message_states_value_and_allowed_range(tmp_path):
    text = 'name = "x"\nbase = "paper-6205"\n[operating]\nradial_load_n = -3\n'
    with pytest.raises(CaseError, match=r"operating.radial_load_n: -3 is outside the allowed range \[0, inf\)"):
        load_case_file(write(tmp_path, text))


def test_unknown_builtin_case_lists_known_ones():
    with pytest.raises(CaseError, match=r"unknown built-in case 'nope'.*healthy"):
        resolve_case("nope")


def test_response_round_trips_through_npz(tmp_path):
    t = np.arange(100) / 1e4
    response = Response(t, np.sin(t), np.cos(t), t, t, t, t, case_name="c", model="m", settings={"a": 1}, wall_time_s=0.5)
    path = response.save_npz(tmp_path / "response.npz")
    loaded = Response.load_npz(path)
    assert loaded.case_name == "c" and loaded.model == "m" and loaded.settings == {"a": 1}
    np.testing.assert_array_equal(loaded.x_m, response.x_m)
    with np.load(path) as raw:  # readable by any numpy user, without this package
        assert {"t_s", "x_m", "y_m", "vx_m_s", "vy_m_s", "ax_m_s2", "ay_m_s2"} <= set(raw.files)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["response.npz"]  # no temporary left behind
