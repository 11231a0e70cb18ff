"""The defect-shape abstraction of ``cases.defects`` (issue 9 item 4, issue 11): one place owns the
keys, units, checks, edge angles and the depth as a function of (angle, z) of every shape.

References: the span ΔΦ = 2 arcsin(b_c / R) of Li et al. eqs 6/18 (closed form), the chord of a
disc at distance u from its centre 2 sqrt(r² - u²) (closed form), and round trips through the
case file's own keys.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cases import CaseError, builtin_case, paper_6205
from cases.defects import SHAPES, Defect, DefectShape, Notch, Pit, defect_from_file, require_through, span_rad
from cases.toml_io import case_from_mapping

GEOMETRY = paper_6205().geometry
R_O = GEOMETRY.outer_raceway_radius_m


def test_the_registry_holds_the_shapes_and_notch_is_the_default():
    assert SHAPES == {"notch": Notch, "pit": Pit}
    assert Defect is Notch
    plain = defect_from_file({"angle_deg": 20.0, "width_mm": 0.2, "depth_mm": 0.1}, "defects[0]")
    assert plain == Defect(angle_rad=math.radians(20.0), width_m=0.2e-3, depth_m=0.1e-3)
    assert plain.is_through and plain.axial_extent_m is None
    assert plain.half_width_m == pytest.approx(0.1e-3) and plain.angle_deg == pytest.approx(20.0)


@pytest.mark.parametrize(
    "entry",
    [
        {"shape": "notch", "angle_deg": 20.0, "width_mm": 0.2, "depth_mm": 0.1},
        {"shape": "notch", "angle_deg": -40.0, "width_mm": 0.3, "depth_mm": 0.05, "axial_width_mm": 1.0, "axial_offset_mm": -0.5},
        {"shape": "pit", "angle_deg": 90.0, "diameter_mm": 0.1778, "depth_mm": 0.2794},
        {"shape": "pit", "angle_deg": 180.0, "diameter_mm": 0.5334, "depth_mm": 0.2794, "axial_offset_mm": 0.4},
    ],
)
def test_describe_gives_the_file_keys_back(entry):
    defect = defect_from_file(entry, "defects[0]")
    described = defect.describe()
    assert described == pytest.approx(entry)  # the same keys, the same values in file units
    assert defect_from_file(described, "defects[0]") == defect
    assert defect.label().startswith(f"{entry['shape']} ") and f"at {entry['angle_deg']:g} deg" in defect.label()


def test_the_notch_span_is_li_eq_6():
    notch = Notch(math.radians(10.0), 0.4e-3, 0.1e-3)
    entry, leaving = notch.edges_rad(R_O)
    half = math.asin(0.2e-3 / R_O)
    assert (entry, leaving) == pytest.approx((math.radians(10.0) - half, math.radians(10.0) + half), rel=1e-15)
    assert span_rad(notch, R_O) == pytest.approx(2.0 * half, rel=1e-15)
    inner_m = GEOMETRY.inner_raceway_radius_m
    assert span_rad(notch, inner_m) == pytest.approx(2.0 * math.asin(0.2e-3 / inner_m))


def test_a_pit_spans_the_chord_of_its_disc_at_each_z():
    pit = Pit(0.0, 0.5e-3, 0.2e-3, axial_offset_m=0.1e-3)
    for z in (0.1e-3, 0.0, 0.3e-3, -0.14e-3):
        u = z - 0.1e-3
        assert pit.path_half_width_m(z) == pytest.approx(math.sqrt(0.25e-3**2 - u**2), rel=1e-12)
        assert pit.half_span_rad(R_O, z) == pytest.approx(math.asin(pit.path_half_width_m(z) / R_O), rel=1e-12)
    assert pit.path_half_width_m(0.36e-3) == 0.0 and pit.half_width_m == 0.25e-3
    assert pit.axial_extent_m == pytest.approx((-0.15e-3, 0.35e-3))


def test_depth_at_is_the_depth_inside_the_footprint_and_zero_outside():
    pit = Pit(math.radians(30.0), 0.4e-3, 0.25e-3)
    notch = Notch(math.radians(-30.0), 0.2e-3, 0.1e-3, axial_width_m=1e-3, axial_offset_m=0.5e-3)
    through = Notch(math.radians(150.0), 0.2e-3, 0.1e-3)
    angle_of = lambda centre_deg, t_m: math.radians(centre_deg) + math.asin(t_m / R_O)  # noqa: E731
    inside = [(pit, angle_of(30, 0.1e-3), 0.1e-3), (notch, angle_of(-30, 0.099e-3), 0.9e-3),
              (through, angle_of(150, -0.09e-3), 7e-3)]
    outside = [(pit, angle_of(30, 0.15e-3), 0.15e-3), (notch, angle_of(-30, 0.0), -0.01e-3),
               (notch, angle_of(-30, 0.101e-3), 0.5e-3), (through, angle_of(150, 0.101e-3), 0.0), (pit, angle_of(210, 0.0), 0.0)]
    for defect, angle, z in inside:
        assert defect.depth_at(np.array([angle]), np.array([z]), R_O)[0] == defect.depth_m
    for defect, angle, z in outside:
        assert defect.depth_at(np.array([angle]), np.array([z]), R_O)[0] == 0.0
    grid = pit.depth_at(*np.meshgrid(np.linspace(0.5, 0.55, 7), np.linspace(-1e-4, 1e-4, 5)), R_O)
    assert grid.shape == (5, 7)  # arrays broadcast


def test_angles_wrap_in_depth_at_and_edges():
    notch = Notch(math.radians(359.9), 0.2e-3, 0.1e-3)
    assert notch.depth_at(np.array([math.radians(-0.1)]), np.array([0.0]), R_O)[0] == notch.depth_m
    entry, leaving = notch.edges_rad(R_O)
    assert -math.pi <= 0.5 * (entry + leaving) < math.pi


def test_the_case_carries_every_shape_and_describes_it():
    document = {
        "name": "mixed", "base": "paper-6205",
        "defects": [
            {"angle_deg": 0.0, "width_mm": 0.2, "depth_mm": 0.1},
            {"angle_deg": 200.0, "width_mm": 0.2, "depth_mm": 0.1, "axial_width_mm": 1.0},
            {"shape": "pit", "angle_deg": 90.0, "diameter_mm": 0.1778, "depth_mm": 0.2794},
        ],
    }
    case = case_from_mapping(document)
    assert [type(d) for d in case.defects] == [Notch, Notch, Pit]
    assert all(isinstance(d, DefectShape) for d in case.defects)
    assert case.describe()["defects"] == [{"shape": "notch", **entry} for entry in document["defects"]]


def test_builtin_cases_are_unchanged_through_notches():
    case = builtin_case("two-defects-20deg")
    assert case.defects == (Notch(0.0, 0.2e-3, 0.1e-3), Notch(math.radians(20.0), 0.2e-3, 0.1e-3))
    expected = {"shape": "notch", "angle_deg": 20.0, "width_mm": 0.2, "depth_mm": 0.1}
    assert case.describe()["defects"][1] == pytest.approx(expected)


def test_a_defect_built_in_code_is_checked_in_file_units():
    with pytest.raises(CaseError, match=r"^defect.width_mm: -0.2 is outside the allowed range \(0, inf\)$"):
        Notch(0.0, -0.2e-3, 0.1e-3)
    with pytest.raises(CaseError, match=r"^defect.diameter_mm: 0 is outside the allowed range \(0, inf\)$"):
        Pit(0.0, 0.0, 0.1e-3)
    with pytest.raises(CaseError, match=r"^defect.angle_deg: must be a finite number"):
        Pit(math.inf, 0.1e-3, 0.1e-3)


def test_models_without_an_axial_dimension_refuse_naming_the_key():
    defects = (Notch(0.0, 0.2e-3, 0.1e-3), Notch(1.0, 0.2e-3, 0.1e-3, axial_width_m=1e-3), Pit(2.0, 0.2e-3, 0.1e-3))
    require_through(defects[:1], "model m", "fix")
    with pytest.raises(CaseError, match=r"^defects\[1\].axial_width_mm: 1 is not a through-width notch; model m .*\(fix\)$"):
        require_through(defects, "model m", "fix")
    with pytest.raises(CaseError, match=r"^defects\[0\].shape: 'pit' is not a through-width notch"):
        require_through(defects[2:], "model m", "fix")


def test_the_planar_multibody_raceway_refuses_a_pit_naming_mesh3d():
    from multibody.raceway import raceway_segments

    with pytest.raises(CaseError, match=r"^defects\[0\].shape: 'pit' is not a through-width notch; the planar .*--outer mesh3d"):
        raceway_segments(GEOMETRY, (Pit(0.0, 0.1778e-3, 0.2794e-3),), 2.5e-6, 600)
