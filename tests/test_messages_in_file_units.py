"""Every check of a case file, derived ones included, names the file's own key and unit (issue 9
item 3): a bad TOML file is loaded and the one-line message must carry `section.key_unit: value`
in the file's units and the allowed range in the same units."""

from __future__ import annotations

import re

import pytest

from cases import CaseError, load_case_file

HEADER = 'name = "bad"\nbase = "paper-6205"\n'
NOTCH = "[[defects]]\nangle_deg = 0\nwidth_mm = 0.2\ndepth_mm = 0.1\n"

# body of the file -> exact start of the message after the file name (value and range in file units)
CASES = {
    # derived from other geometry values (pitch + ball = 46.98 mm, pitch - ball = 31.1 mm)
    "outer ring too small": ("[geometry]\nouter_ring_diameter_mm = 40\n",
                             "geometry.outer_ring_diameter_mm: 40 is outside the allowed range (46.98, inf)"),
    "outer ring below a larger pitch": ("[geometry]\npitch_diameter_mm = 61.1\nouter_ring_diameter_mm = 52\n",
                                        "geometry.outer_ring_diameter_mm: 52 is outside the allowed range (69.04, inf)"),
    "bore too large": ("[geometry]\nbore_diameter_mm = 35\n",
                       "geometry.bore_diameter_mm: 35 is outside the allowed range (0, 31.1)"),
    "pitch below the ball": ("[geometry]\npitch_diameter_mm = 5\n",
                             "geometry.pitch_diameter_mm: 5 is outside the allowed range (7.94, inf)"),
    "contact angle in degrees": ("[geometry]\ncontact_angle_deg = 50\n",
                                 "geometry.contact_angle_deg: 50 is outside the allowed range [0, 45]"),
    "modulus in GPa": ("[geometry]\nelastic_modulus_gpa = -206\n",
                       "geometry.elastic_modulus_gpa: -206 is outside the allowed range (0, inf)"),
    "groove ratio": ("[geometry]\nouter_groove_ratio = 0.5\n",
                     "geometry.outer_groove_ratio: 0.5 is outside the allowed range (0.5, 1)"),
    "ring narrower than the groove": (
        "[geometry]\nring_width_mm = 5\n",
        "geometry.ring_width_mm: 5 is outside the allowed range (6.58589, inf) (wider than the raceway grooves)",
    ),
    "speed in rpm": ("[operating]\nshaft_speed_rpm = -1800\n",
                     "operating.shaft_speed_rpm: -1800 is outside the allowed range (0, inf)"),
    "eccentricity in mm": ("[operating]\neccentricity_mm = 0.2\n",
                           "operating.eccentricity_mm: 0.2 is outside the allowed range [-0.1, 0.1]"),
    "mass": ("[operating]\nmass_kg = 0\n", "operating.mass_kg: 0 is outside the allowed range (0, inf)"),
    "transient derived from the duration": ("[simulation]\nduration_s = 0.3\ntransient_s = 0.3\n",
                                            "simulation.transient_s: 0.3 is outside the allowed range [0, 0.3)"),
    "sampling rate derived from f_o": ("[simulation]\nsampling_rate_hz = 5000\n",
                                       "simulation.sampling_rate_hz: 5000 is outside the allowed range [10754.4, 1e+07]"),
    "first ball angle": ("[simulation]\nfirst_ball_angle_deg = inf\n",
                         "simulation.first_ball_angle_deg: must be a finite number"),
    "notch wider than the ball": ("[[defects]]\nangle_deg = 0\nwidth_mm = 8\ndepth_mm = 0.1\n",
                                  "defects[0].width_mm: 8 is outside the allowed range (0, 7.94)"),
    "notch deeper than the wall": ("[[defects]]\nangle_deg = 0\nwidth_mm = 0.2\ndepth_mm = 3\n",
                                   "defects[0].depth_mm: 3 is outside the allowed range (0, 2.51)"),
    "partial notch wider than the groove": (
        "[[defects]]\nangle_deg = 0\nwidth_mm = 0.2\ndepth_mm = 0.1\naxial_width_mm = 7\n",
        "defects[0].axial_width_mm: 7 is outside the allowed range (0, 6.58589]"),
    "partial notch off the groove": (
        "[[defects]]\nangle_deg = 0\nwidth_mm = 0.2\ndepth_mm = 0.1\naxial_width_mm = 1\naxial_offset_mm = 3\n",
        "defects[0].axial_width_mm: 1 is outside the allowed range (0, 0.585894]"),
    "offset on a through notch": ("[[defects]]\nangle_deg = 0\nwidth_mm = 0.2\ndepth_mm = 0.1\naxial_offset_mm = 1\n",
                                  "defects[0].axial_offset_mm: 1 needs axial_width_mm"),
    "negative axial width": ("[[defects]]\nangle_deg = 0\nwidth_mm = 0.2\ndepth_mm = 0.1\naxial_width_mm = -1\n",
                             "defects[0].axial_width_mm: -1 is outside the allowed range (0, inf)"),
    "pit wider than the groove": ('[[defects]]\nshape = "pit"\nangle_deg = 0\ndiameter_mm = 7\ndepth_mm = 0.2\n',
                                  "defects[0].diameter_mm: 7 is outside the allowed range (0, 6.58589]"),
    "pit past the groove's edge": (
        '[[defects]]\nshape = "pit"\nangle_deg = 0\ndiameter_mm = 0.5\ndepth_mm = 0.2\naxial_offset_mm = 3.2\n',
        "defects[0].diameter_mm: 0.5 is outside the allowed range (0, 0.185894]"),
    "pit centre outside the groove": (
        '[[defects]]\nshape = "pit"\nangle_deg = 0\ndiameter_mm = 0.1\ndepth_mm = 0.2\naxial_offset_mm = -4\n',
        "defects[0].axial_offset_mm: -4 is outside the allowed range (-3.29295, 3.29295)"),
    "pit deeper than the wall": ('[[defects]]\nshape = "pit"\nangle_deg = 0\ndiameter_mm = 0.5\ndepth_mm = 2.6\n',
                                 "defects[0].depth_mm: 2.6 is outside the allowed range (0, 2.51)"),
    "pit of zero diameter": ('[[defects]]\nshape = "pit"\nangle_deg = 0\ndiameter_mm = 0\ndepth_mm = 0.2\n',
                             "defects[0].diameter_mm: 0 is outside the allowed range (0, inf)"),
    "pit without its diameter": ('[[defects]]\nshape = "pit"\nangle_deg = 0\ndepth_mm = 0.2\n',
                                 "defects[0].diameter_mm: missing key"),
    "a notch key on a pit": ('[[defects]]\nshape = "pit"\nangle_deg = 0\ndiameter_mm = 0.2\nwidth_mm = 0.2\ndepth_mm = 0.2\n',
                             "defects[0].width_mm: unknown key for shape 'pit'"),
    "agreement tolerance": ("[agreement]\nsignature_tolerance = 2\n",
                            "agreement.signature_tolerance: 2 is outside the allowed range [0, 1]"),
    "agreement slip": ("[agreement]\nmeasured_slip_fraction = 0.5\n",
                       "agreement.measured_slip_fraction: 0.5 is outside the allowed range [0, 0.1]"),
    "ball count not an integer": ("[geometry]\nball_count = 9.5\n", "geometry.ball_count: expected an integer, got 9.5"),
    "speed not a number": ('[operating]\nshaft_speed_rpm = "fast"\n', "operating.shaft_speed_rpm: expected a number, got 'fast'"),
    "unknown geometry key": ("[geometry]\nball_diameter_m = 0.008\n", "geometry.ball_diameter_m: unknown key; allowed:"),
    "unknown shape": ('[[defects]]\nshape = "spall"\nangle_deg = 0\n', "defects[0].shape: 'spall' is not a defect shape"),
    "pit overlapping a notch": (NOTCH + '[[defects]]\nshape = "pit"\nangle_deg = 0.5\ndiameter_mm = 0.5\ndepth_mm = 0.1\n',
                                "defects[1].angle_deg: 0.5 overlaps defects[0] (angle_deg = 0)"),
    "partial notches overlap even axially apart": (
        "[[defects]]\nangle_deg = 0\nwidth_mm = 0.2\ndepth_mm = 0.1\naxial_width_mm = 1\naxial_offset_mm = -1\n"
        "[[defects]]\nangle_deg = 0.2\nwidth_mm = 0.2\ndepth_mm = 0.1\naxial_width_mm = 1\naxial_offset_mm = 1\n",
        "defects[1].angle_deg: 0.2 overlaps defects[0] (angle_deg = 0)"),
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_message_names_the_file_key_in_its_unit(tmp_path, name):
    body, expected = CASES[name]
    path = tmp_path / "bad.toml"
    path.write_text(HEADER + body, encoding="utf-8")
    with pytest.raises(CaseError) as error:
        load_case_file(path)
    message = str(error.value)
    assert "\n" not in message
    assert message.startswith(f"bad.toml: {expected}"), message
    if "unknown key" not in message:  # (an unknown SI-named key is quoted back as given)
        assert not re.search(r"_(m|rad|pa|rad_s)\b", message.split(":")[1]), message  # no SI field names


def test_the_meshes_draw_the_groove_that_bounds_the_defects():
    """The groove width that bounds a defect in ``cases`` is the one the ring mesh is built with."""
    from cases import paper_6205
    from meshes.layout import bearing_layout

    geometry = paper_6205().geometry
    assert bearing_layout(geometry).outer.groove_half_width_m == pytest.approx(geometry.outer_groove_half_width_m, rel=1e-12)
