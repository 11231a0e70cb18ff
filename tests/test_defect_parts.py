"""cases: defects on the outer race, the inner race and a ball (issue 19): keys, checks, the models'
refusal, the line families against the published CWRU ratios and the CWRU inner-race and ball cases.

All CI, well under a second each (the two model refusals import the entries only: no simulation)."""

import math
import re
import tomllib

import numpy as np
import pytest
import scipy.io

from cases import BUILTIN_CASES, CaseError, Notch, Pit, builtin_case, defect_from_file, paper_6205
from cases.builtin import CWRU_PIT_DEPTH_M, CWRU_RECORDINGS, recording_path
from cases.builtin_cwru_parts import CWRU_PART_CASES, CWRU_PART_RECORDINGS
from cases.kinematics import line_family_hz
from cases.registry import registered_models
from cases.toml_io import case_from_mapping

BASE = paper_6205()
GEOMETRY = BASE.geometry
INCH_M = 25.4e-3


def _case(*defects):
    return builtin_case("healthy").with_defects(defects)


def test_outer_defects_describe_as_before_and_every_part_reads_back_from_its_description():
    # No part key for an outer defect: its description (and so every report and case file) is what it was.
    assert Notch(math.radians(10.0), 2e-4, 1e-4).describe() == {"shape": "notch", "angle_deg": pytest.approx(10.0, rel=1e-15),
                                                 "width_mm": 0.2, "depth_mm": 0.1}
    assert set(Pit(0.0, 1.778e-4, 2.794e-4).describe()) == {"shape", "angle_deg", "diameter_mm", "depth_mm"}
    for defect in (Notch(0.3, 2e-4, 1e-4, part="inner"), Pit(0.2, 3e-4, 1e-4, part="inner"),
                   Pit(0.5, 3e-4, 1e-4, part="ball", ball_index=4, polar_angle_rad=math.radians(60.0))):
        again = defect_from_file(defect.describe(), "defects[0]")
        assert again.part == defect.part and again.ball_index == defect.ball_index
        assert again.polar_angle_rad == pytest.approx(defect.polar_angle_rad, rel=1e-15)  # deg -> rad round trip
        assert again.describe() == defect.describe()


PIT = {"shape": "pit", "angle_deg": 0.0, "diameter_mm": 0.2, "depth_mm": 0.1}
BAD_TABLES = [
    ({"angle_deg": 0.0, "width_mm": 0.2, "depth_mm": 0.1, "part": "ball", "ball_index": 1},
     r"defects\[0\]\.shape: 'notch' cannot sit on part 'ball'"),
    ({**PIT, "part": "cage"}, r"defects\[0\]\.part: 'cage' is not a part .* \['outer', 'inner', 'ball'\]"),
    ({**PIT, "part": "ball"}, r"defects\[0\]\.ball_index: missing key"),
    ({**PIT, "part": "ball", "ball_index": 0}, r"defects\[0\]\.ball_index: 0 is outside the allowed range \[1, "),
    ({**PIT, "part": "ball", "ball_index": 1.5}, r"defects\[0\]\.ball_index: expected an integer"),
    ({**PIT, "part": "ball", "ball_index": 1, "polar_angle_deg": 181}, r"polar_angle_deg: 181 is outside .* \[0, 180\]"),
    ({**PIT, "ball_index": 1}, r"defects\[0\]\.ball_index: only a ball defect"),
    ({**PIT, "part": "inner", "polar_angle_deg": 45}, r"defects\[0\]\.polar_angle_deg: only a ball defect"),
]


@pytest.mark.parametrize("table, message", BAD_TABLES)
def test_a_bad_part_key_is_refused_naming_it(table, message):
    with pytest.raises(CaseError, match=message):
        defect_from_file(table, "defects[0]")


def test_the_part_sets_the_limits_each_defect_is_checked_against():
    inner_wall_mm = (GEOMETRY.inner_raceway_radius_m - 0.5 * GEOMETRY.bore_diameter_m) * 1e3  # 3.05 mm
    with pytest.raises(CaseError, match=rf"defects\[0\]\.depth_mm: 3.1 is outside the allowed range \(0, {inner_wall_mm:g}\) "
                                        r"\(below the inner ring's wall"):
        _case(Pit(0.0, 2e-4, 3.1e-3, part="inner"))
    _case(Pit(0.0, 2e-4, 2.8e-3, part="inner"))  # 2.8 mm fits the inner ring's wall but not the outer one's (2.51 mm)
    with pytest.raises(CaseError, match=r"defects\[0\]\.depth_mm: 2.8 is outside the allowed range \(0, 2.51\)"):
        _case(Pit(0.0, 2e-4, 2.8e-3))
    inner_room_mm = 2e3 * (GEOMETRY.inner_groove_half_width_m - 2.5e-3)
    with pytest.raises(CaseError, match=rf"defects\[0\]\.diameter_mm: 2 is outside the allowed range \(0, {inner_room_mm:.6g}\]"):
        _case(Pit(0.0, 2e-3, 1e-4, axial_offset_m=2.5e-3, part="inner"))
    with pytest.raises(CaseError, match=r"defects\[0\]\.depth_mm: 4 is outside the allowed range \(0, 3.97\) \(below the ball"):
        _case(Pit(0.0, 2e-4, 4e-3, part="ball", ball_index=1))
    with pytest.raises(CaseError, match=r"defects\[0\]\.diameter_mm: 8 is outside the allowed range \(0, 7.94\)"):
        _case(Pit(0.0, 8e-3, 1e-4, part="ball", ball_index=1))
    with pytest.raises(CaseError, match=r"defects\[0\]\.ball_index: 10 is outside the allowed range \[1, 9\]"):
        _case(Pit(0.0, 2e-4, 1e-4, part="ball", ball_index=10))
    with pytest.raises(CaseError, match=r"defects\[0\]\.axial_offset_mm: 0.1 is outside the allowed range \[0, 0\] on a ball"):
        _case(Pit(0.0, 2e-4, 1e-4, axial_offset_m=1e-4, part="ball", ball_index=1))


def test_defects_overlap_only_on_the_same_part_and_the_same_ball():
    # 0.2 mm pits: on R_i = 15.55 mm they need 2 arcsin(0.1 / 15.55) = 0.7369 deg, on the ball 2 arcsin(0.1 / 3.97) = 2.89 deg.
    inner = Pit(0.0, 2e-4, 1e-4, part="inner")
    assert _case(inner, Pit(0.0, 2e-4, 1e-4)).defects_on("inner") == (inner,)  # the same angle on another part
    _case(inner, Pit(math.radians(0.75), 2e-4, 1e-4, part="inner"))
    with pytest.raises(CaseError, match=r"defects\[1\]\.angle_deg: 0.7 overlaps defects\[0\] .* more than 0.7369 deg"):
        _case(inner, Pit(math.radians(0.7), 2e-4, 1e-4, part="inner"))
    on_ball = Pit(0.0, 2e-4, 1e-4, part="ball", ball_index=2)
    _case(on_ball, Pit(0.0, 2e-4, 1e-4, part="ball", ball_index=3))
    with pytest.raises(CaseError, match=r"defects\[1\]\.angle_deg: 0 overlaps defects\[0\] .* 2.5 deg apart"):
        # the same azimuth, 2.5 deg apart in polar angle: the great-circle separation counts, not the azimuth
        _case(on_ball, Pit(0.0, 2e-4, 1e-4, part="ball", ball_index=2, polar_angle_rad=math.radians(92.5)))
    with pytest.raises(CaseError, match=r"part: 'shaft' is not a part"):
        _case(inner).defects_on("shaft")


@pytest.mark.parametrize("model", ["multibody"])  # lumped carries every part (issue 19, tests/test_lumped_refusals.py)
@pytest.mark.parametrize("part, extra", [("ball", {"ball_index": 1})])  # multibody carries inner and ball (mesh3d,
# kinematic cage, issue 19): the free cage refuses a ball defect before any model is built
def test_both_models_refuse_a_defect_off_the_outer_race_before_simulating(model, part, extra):
    entry = registered_models()[model]
    case = _case(Pit(0.0, 2e-4, 1e-4), Pit(0.0, 2e-4, 1e-4, part=part, **extra))
    message = rf"defects\[1\]\.part: '{part}' is outside the allowed values \['outer', 'inner'\] of the {model}"
    with pytest.raises(CaseError, match=message):
        entry.run(case, entry.settings_type(cage="free"))


SHAFT_HZ = 1.0  # the published ratios are multiples of the shaft speed


def test_the_line_families_reproduce_the_published_cwru_ratios():
    """CWRU (data README): inner race 5.4152, rolling element (2 BSF) 4.7135, cage 0.39828, outer race 3.5848 x f_r."""
    # Tolerance: the published ratios are rounded to 5e-5 (half a unit of the 4th decimal; times the order m or n).
    # The cage ratio 0.39828 is good to 4 significant digits only against this geometry (ours 0.398309,
    # 2.9e-5 above; tests/test_kinematics_hertz.py holds it to 4 digits), so each FTF sideband adds 5e-5.
    inner = line_family_hz("inner", GEOMETRY, SHAFT_HZ, orders=(1, 2, 3), sidebands=(-2, -1, 0, 1, 2))
    for (m, k), hz in inner.items():
        assert hz == pytest.approx(m * 5.4152 + k, abs=m * 5e-5)
    ball = line_family_hz("ball", GEOMETRY, SHAFT_HZ, orders=(1, 2), sidebands=(-2, -1, 0, 1, 2))
    for (n, k), hz in ball.items():
        assert hz == pytest.approx(n * 4.7135 + k * 0.39828, abs=n * 5e-5 + abs(k) * 5e-5)
    outer = line_family_hz("outer", GEOMETRY, SHAFT_HZ)
    assert [outer[(n, 0)] for n in (1, 2, 3)] == pytest.approx([3.5848, 7.1696, 10.7544], abs=3 * 5e-5)
    # the line spacing is exactly the modulation: f_r on the inner race, FTF on a ball
    assert inner[(1, 1)] - inner[(1, 0)] == pytest.approx(SHAFT_HZ, rel=1e-12)
    with pytest.raises(ValueError, match="no sidebands"):
        line_family_hz("outer", GEOMETRY, SHAFT_HZ, sidebands=(1,))


def _file_rpm(path) -> float:
    number = re.search(r"(\d+)$", path.stem).group(1)
    return float(np.ravel(scipy.io.loadmat(path, variable_names=[f"X{number}RPM"])[f"X{number}RPM"])[0])


EXPECTED = {  # data README: file, part, diameter (in)
    "cwru-ir007": ("12k_Drive_End_IR007_0_105.mat", "inner", 0.007),
    "cwru-ir021": ("12k_Drive_End_IR021_0_209.mat", "inner", 0.021),
    "cwru-b007": ("12k_Drive_End_B007_0_118.mat", "ball", 0.007),
    "cwru-b021": ("12k_Drive_End_B021_0_222.mat", "ball", 0.021),
}


def test_the_cwru_inner_race_and_ball_cases_hold_their_pits_and_the_files_speeds():
    assert CWRU_PART_CASES == tuple(EXPECTED)
    for name, (file_name, part, diameter_in) in EXPECTED.items():
        entry = BUILTIN_CASES[name]
        (pit,) = entry.case.defects
        assert isinstance(pit, Pit) and pit.part == part and pit.ball_index == (1 if part == "ball" else None)
        assert pit.diameter_m == pytest.approx(diameter_in * INCH_M, rel=1e-12) and pit.depth_m == CWRU_PIT_DEPTH_M
        assert entry.recording == file_name
        assert entry.case.operating.shaft_speed_rpm == pytest.approx(_file_rpm(recording_path(name)), abs=1e-9)
        # the rest of the case is the outer-race CWRU case's (same rig, same operating point)
        twin = builtin_case("cwru-or007-6")
        assert entry.case.operating.radial_load_n == twin.operating.radial_load_n and entry.case.simulation == twin.simulation
    # not (yet) in run --cwru's set, which the models would refuse
    assert not set(EXPECTED) & {spec.name for spec in CWRU_RECORDINGS}
    assert len(CWRU_PART_RECORDINGS) == 4


def test_a_case_file_carries_the_part_keys_through():
    text = """
name = "parts"
base = "paper-6205"
[[defects]]
shape = "pit"
part = "inner"
angle_deg = 30.0
diameter_mm = 0.5334
depth_mm = 0.2794
[[defects]]
shape = "pit"
part = "ball"
ball_index = 9
polar_angle_deg = 80.0
angle_deg = 0.0
diameter_mm = 0.1778
depth_mm = 0.2794
"""
    case = case_from_mapping(tomllib.loads(text))
    inner, ball = case.defects
    assert (inner.part, ball.part, ball.ball_index) == ("inner", "ball", 9)
    assert ball.polar_angle_rad == pytest.approx(math.radians(80.0), rel=1e-15)
    assert case.defects_on("outer") == () and case.defects_on("ball") == (ball,)
    with pytest.raises(CaseError, match=r"defects\[1\]\.ball_index: 10 is outside the allowed range \[1, 9\]"):
        case_from_mapping(tomllib.loads(text.replace("ball_index = 9", "ball_index = 10")))
