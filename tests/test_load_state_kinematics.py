"""Kinematics at the loaded contact angle: every case carries its own f_o. CI: 0.3 s, plus 3.9 s to import
comparisons.reports when this file runs alone (shared with the rest of the suite)."""

import dataclasses
import math

import pytest

from cases import BUILTIN_CASES, builtin_case
from cases.kinematics import (
    ball_spin_frequency_hz,
    cage_frequency_hz,
    cage_speed_rad_s,
    inner_race_frequency_hz,
    outer_race_frequency_hz,
)


def test_todays_cases_keep_their_f_o_bit_for_bit():
    """No clearance and no axial load: the geometry's own contact angle, f_o and ω_c exactly as before
    (every built-in case but the CWRU ones with the identified load state, ``-axial``)."""
    for name in BUILTIN_CASES:
        case = builtin_case(name)
        if case.operating.axial_load_n > 0.0:
            assert name.endswith("-axial")
            continue
        assert case.contact_angle_rad == case.geometry.contact_angle_rad
        assert case.outer_race_frequency_hz == outer_race_frequency_hz(case.geometry, case.operating.shaft_speed_hz)
        assert case.cage_speed_rad_s == cage_speed_rad_s(case.geometry, case.operating.shaft_speed_rad_s)


def test_a_clearance_without_axial_load_keeps_the_radial_contact_angle():
    """Pure radial load on a clearance: the balls stay at the groove bottoms (z = 0), α = 0, f_o unchanged."""
    case = builtin_case("cwru-or007-6")
    cleared = dataclasses.replace(case, geometry=dataclasses.replace(case.geometry, diametral_clearance_m=15e-6))
    assert cleared.contact_angle_rad == 0.0
    assert cleared.outer_race_frequency_hz == case.outer_race_frequency_hz


def test_an_axial_load_raises_f_o_as_the_cwru_lines_show():
    """The CWRU lines sit 0.19-0.38 % above 3.5848 f_r (README, Measured data): pure rolling at α puts
    f_o / f_r = (Z/2)(1 - (d/D) cos α). A 6205 on a 10 µm diametral clearance (inside the normal class) with
    10 N axial and the file's 50 N radial load: the case's f_o is that formula at its own loaded α, and it
    lands inside the measured band (measured: α = 9.18 deg, +0.33 %)."""
    case = builtin_case("cwru-or007-6")
    loaded = dataclasses.replace(
        case, geometry=dataclasses.replace(case.geometry, diametral_clearance_m=10e-6),
        operating=dataclasses.replace(case.operating, axial_load_n=10.0))
    geometry, shaft_hz = loaded.geometry, loaded.operating.shaft_speed_hz
    alpha = loaded.contact_angle_rad
    by_hand = 0.5 * geometry.ball_count * shaft_hz * (1.0 - geometry.ball_diameter_m / geometry.pitch_diameter_m
                                                       * math.cos(alpha))
    assert loaded.outer_race_frequency_hz == pytest.approx(by_hand, rel=1e-14)  # the same formula, rounding only
    assert loaded.cage_speed_rad_s == pytest.approx(2.0 * math.pi * by_hand / geometry.ball_count, rel=1e-14)
    rise = loaded.outer_race_frequency_hz / (3.5848 * shaft_hz) - 1.0
    assert 0.0019 <= rise <= 0.0038  # the measured band itself (3.5848 is rounded to 5e-5, 1.4e-5 relative)


@pytest.mark.parametrize("angle_deg", [0.0, 8.0, 25.0])
def test_kinematic_identities_at_any_contact_angle(angle_deg):
    """Harris ch. 8 identities: BPFO + BPFI = Z f_s; BPFO = Z FTF; BSF = (D_m / 2 D) f_s (1 - γ²) with
    γ = (D / D_m) cos α, i.e. BSF = (D_m / D) FTF (1 + γ); and α = 0 is the geometry's default."""
    geometry = builtin_case("healthy").geometry
    shaft_hz, alpha = 30.0, math.radians(angle_deg)
    outer = outer_race_frequency_hz(geometry, shaft_hz, alpha)
    inner = inner_race_frequency_hz(geometry, shaft_hz, alpha)
    cage = cage_frequency_hz(geometry, shaft_hz, alpha)
    spin = ball_spin_frequency_hz(geometry, shaft_hz, alpha)
    gamma = geometry.ball_diameter_m / geometry.pitch_diameter_m * math.cos(alpha)
    assert outer + inner == pytest.approx(geometry.ball_count * shaft_hz, rel=1e-14)
    assert outer == pytest.approx(geometry.ball_count * cage, rel=1e-14)
    assert spin == pytest.approx(geometry.pitch_diameter_m / geometry.ball_diameter_m * cage * (1.0 + gamma), rel=1e-14)
    if angle_deg == 0.0:
        assert outer == outer_race_frequency_hz(geometry, shaft_hz)


def test_the_report_states_the_contact_angle_its_f_o_is_taken_at():
    from comparisons.reports.crosscheck_report import _load_state_sentence

    case = builtin_case("cwru-or007-6")
    assert _load_state_sentence(case) == ""  # today's cases: the report's text unchanged
    loaded = dataclasses.replace(
        case, geometry=dataclasses.replace(case.geometry, diametral_clearance_m=10e-6),
        operating=dataclasses.replace(case.operating, axial_load_n=10.0))
    assert _load_state_sentence(loaded) == (" Axial load 10 N, diametral clearance 10 µm: f_o at the loaded "
                                            f"contact angle {math.degrees(loaded.contact_angle_rad):.2f} deg.")
    assert "9.18 deg" in _load_state_sentence(loaded)
