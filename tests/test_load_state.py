"""The combined radial and axial equilibrium (``cases.load_state``) against closed forms and published relations.

All CI, under 2 s together (measured 0.6 s).
"""

import dataclasses
import math

import numpy as np
import pytest
from scipy.optimize import brentq

from cases import CaseError, builtin_case, case_from_mapping
from cases.load_state import solve_load_state
from cases.static import combined_equilibrium, static_equilibrium

HEALTHY = builtin_case("healthy")


def loaded(case, axial_load_n=0.0, radial_load_n=None, clearance_mm=0.0, gravity_m_s2=None):
    """The case with another axial and radial load, diametral clearance and gravity."""
    operating = dataclasses.replace(
        case.operating, axial_load_n=axial_load_n,
        radial_load_n=case.operating.radial_load_n if radial_load_n is None else radial_load_n,
        gravity_m_s2=case.operating.gravity_m_s2 if gravity_m_s2 is None else gravity_m_s2)
    geometry = dataclasses.replace(case.geometry, diametral_clearance_m=clearance_mm * 1e-3)
    return dataclasses.replace(case, geometry=geometry, operating=operating)


def closed_form_angle_rad(axial_load_n, ball_count, constant, centre_distance_m, free_angle_rad):
    """α of F_a / (Z K A^1.5) = sin α (cos α_0 / cos α - 1)^1.5 (Harris & Kotzalas ch. 7), by brentq on α."""
    target = axial_load_n / (ball_count * constant * centre_distance_m**1.5)
    return brentq(lambda a: math.sin(a) * (math.cos(free_angle_rad) / math.cos(a) - 1.0) ** 1.5 - target,
                  free_angle_rad + 1e-12, math.radians(89.0), xtol=1e-15)


@pytest.mark.parametrize("clearance_mm", [0.0, 0.01, 0.05])
@pytest.mark.parametrize("axial_load_n", [10.0, 100.0, 1000.0])
def test_pure_axial_load_gives_the_closed_form_contact_angle(clearance_mm, axial_load_n):
    """Every ball alike at α of the closed form; Q = F_a / (Z sin α); z = A cos α_0 tan α."""
    case = loaded(HEALTHY, axial_load_n, radial_load_n=0.0, clearance_mm=clearance_mm, gravity_m_s2=0.0)
    geometry = case.geometry
    state = combined_equilibrium(case)
    expected = closed_form_angle_rad(axial_load_n, geometry.ball_count, case.combined_constant_n_m15,
                                     geometry.curvature_centre_distance_m, geometry.free_contact_angle_rad)
    # the issue asks 0.1 %; measured worst over the 9 cases 6e-15 (angle), 1.6e-14 (loads), 6e-15 (z): two
    # independent root solves, each to ~1e-15; 1e-12 leaves room for rounding on other machines
    assert np.allclose(state.contact_angle_rad, expected, rtol=1e-12, atol=0.0)
    assert np.allclose(state.ball_load_n, axial_load_n / (geometry.ball_count * math.sin(expected)), rtol=1e-12)
    free = geometry.free_contact_angle_rad
    assert state.z_m == pytest.approx(geometry.curvature_centre_distance_m * math.cos(free) * math.tan(expected), rel=1e-12)
    assert abs(state.x_m) < 1e-20 and abs(state.y_m) < 1e-20  # symmetric: measured < 1.6e-21 m
    assert case.contact_angle_rad == pytest.approx(expected, rel=1e-12)


def test_free_contact_angle_is_harris():
    """cos α_0 = 1 - P_d / (2 A), A = (f_i + f_o - 1) D: for the 6205 (f_i 0.52, f_o 0.53, D 7.94 mm),
    A = 0.397 mm and P_d = 20 µm give α_0 = 12.89 deg (by hand: acos(1 - 0.02 / 0.794) = acos(0.97481))."""
    geometry = dataclasses.replace(HEALTHY.geometry, diametral_clearance_m=20e-6)
    assert geometry.curvature_centre_distance_m == pytest.approx(0.05 * 7.94e-3, rel=1e-12)
    assert math.degrees(geometry.free_contact_angle_rad) == pytest.approx(12.89, abs=0.005)  # the hand value, rounded to 0.01


@pytest.mark.parametrize("clearance_mm", [0.0, 0.02])
def test_without_axial_load_the_combined_equilibrium_is_the_radial_one(clearance_mm):
    """z = 0 and the same x, y and loads as ``static_equilibrium`` (fsolve, a different solver);
    zero clearance: Stribeck's Q_max = 4.37 F_r / Z (3 %: Z = 9 and the weight, as in test_kinematics_hertz)."""
    case = loaded(HEALTHY, 0.0, clearance_mm=clearance_mm)
    radial, combined = static_equilibrium(case), combined_equilibrium(case)
    assert combined.z_m == 0.0 and np.all(combined.contact_angle_rad == 0.0)
    # measured: x identical, y 3.3e-15 relative, loads 2.7e-14 N apart (of 48 N): the two solvers stop at
    # residuals of ~1e-14 N; 1e-12 leaves room for rounding elsewhere
    assert combined.x_m == pytest.approx(radial.x_m, rel=1e-12)
    assert combined.y_m == pytest.approx(radial.y_m, rel=1e-12)
    assert np.allclose(combined.ball_load_n, radial.ball_load_n, rtol=1e-12, atol=0.0)
    if clearance_mm == 0.0:
        assert combined.max_ball_load_n == pytest.approx(4.37 * 100.0 / 9, rel=0.03)
    else:  # the clearance P_d / 2 is lost by every ball: the shaft moves by it further
        assert combined.x_m > static_equilibrium(HEALTHY).x_m + 0.5 * clearance_mm * 1e-3


@pytest.mark.parametrize("ratio", [0.1, 1.0, 5.0, 50.0])
@pytest.mark.parametrize("clearance_mm", [0.0, 0.01])
def test_combined_loads_balance_and_follow_the_geometry(ratio, clearance_mm):
    """At F_a / F_r from 0.1 to 50, the returned ball loads along their contact angles sum to the applied
    loads, and each α_j, δ_j are those of the curvature centres' geometry (recomputed here by hand)."""
    case = loaded(HEALTHY, ratio * 100.0, clearance_mm=clearance_mm)
    state = combined_equilibrium(case)
    angles, alpha, load = state.ball_angle_rad, state.contact_angle_rad, state.ball_load_n
    sums = [load @ (np.cos(alpha) * np.cos(angles)), load @ (np.cos(alpha) * np.sin(angles)), load @ np.sin(alpha)]
    applied = [100.0, -case.operating.mass_kg * case.operating.gravity_m_s2, ratio * 100.0]
    # measured worst 7e-16 of the largest load; the solver accepts 1e-9 of the load, it reaches rounding
    assert np.allclose(sums, applied, rtol=0.0, atol=1e-13 * max(100.0, ratio * 100.0))
    radial = case.geometry.curvature_centre_distance_m - case.radial_clearance_m + state.x_m * np.cos(angles) \
        + state.y_m * np.sin(angles)
    assert np.allclose(np.tan(alpha), state.z_m / radial, rtol=1e-12)
    approach = np.hypot(radial, state.z_m) - case.geometry.curvature_centre_distance_m
    # s - A in the test cancels to rounding of A (1 ulp = 5e-20 m); measured worst 6e-20 m: 5e-19 is 10 ulps
    assert np.allclose(state.deflection_m, approach, rtol=0.0, atol=5e-19)
    assert np.allclose(load, case.combined_constant_n_m15 * np.clip(approach, 0, None) ** 1.5, rtol=1e-12, atol=1e-12)
    assert np.all(load > 0.0) == (ratio >= 1.0)  # an axial load of F_r or more loads every ball (measured)


@pytest.mark.parametrize("radial_n, weight_n, axial_n, clearance_m, first_rad", [
    (100.0, -3.2, 0.0, 50e-6, 0.0), (100.0, -3.2, 0.1, 100e-6, 0.0), (0.01, 0.0, 0.0, 10e-6, 0.3),
    (1.0, -3.2, 0.0, 100e-6, 0.3), (0.0, 0.0, 1e4, 0.0, 0.0), (1e4, 0.0, 1e-3, -5e-6, 0.3)])
def test_equilibrium_is_found_where_the_start_loads_one_ball_or_none(radial_n, weight_n, axial_n, clearance_m, first_rad):
    """Large clearances with a weight across the load (the ring must move sideways until a second ball
    engages: Newton's Jacobian is singular at the start), a tiny load between two balls, a preload:
    combinations Levenberg-Marquardt alone failed on (30 of 720 in a grid of clearance -5..100 µm,
    loads 0-1e4 N; the convex potential's trust-region Newton solves all 720). Measured balance: 1.8e-16
    to 8.3e-15 of the load; 1e-13 bounds it (the solver itself accepts 1e-9)."""
    angles = first_rad + 2.0 * math.pi * np.arange(9) / 9
    loads = (radial_n, weight_n, axial_n)
    state = solve_load_state(HEALTHY.geometry.curvature_centre_distance_m, clearance_m, HEALTHY.combined_constant_n_m15,
                             loads, angles)
    alpha, load = state.contact_angle_rad, state.ball_load_n
    sums = [load @ (np.cos(alpha) * np.cos(angles)), load @ (np.cos(alpha) * np.sin(angles)), load @ np.sin(alpha)]
    assert np.allclose(sums, loads, rtol=0.0, atol=1e-13 * max(np.linalg.norm(loads), 1.0))


def test_sjovall_half_load_zone_relation():
    """Published: a bearing of contact angle α under F_r and F_a = 1.216 F_r tan α has half its raceway
    loaded (ε = 0.5, J_a / J_r = 1.216) and Q_max = F_r / (Z J_r cos α) = 4.37 F_r / (Z cos α)
    (Sjövall's integrals, Harris & Kotzalas ch. 7; NSK technical report E728, section 5.1). Here α_0 =
    25 deg from the clearance and a light F_r = 10 N, so that α stays close to α_0 (24.96 deg measured).
    ε = (1 + δ_a tan α / δ_r) / 2 from the axial play beyond first contact δ_a and the radial δ_r = x."""
    centre = HEALTHY.geometry.curvature_centre_distance_m
    free = math.radians(25.0)
    radial_clearance = centre * (1.0 - math.cos(free))
    angles = 2.0 * math.pi * np.arange(9) / 9
    state = solve_load_state(centre, radial_clearance, HEALTHY.combined_constant_n_m15,
                             (10.0, 0.0, 1.216 * 10.0 * math.tan(free)), angles)
    epsilon = 0.5 * (1.0 + (state.z_m - centre * math.sin(free)) * math.tan(free) / state.x_m)
    # measured ε = 0.5083 and Q_max Z cos α / F_r = 4.3630 (0.16 % below 4.37): the integrals are for a
    # continuum of balls and a fixed angle, here Z = 9 and α varies with the load; held at abs 0.02 on ε
    # (2.4 x the 0.0083 measured) and rel 3e-3 on Q_max (1.9 x the 1.6e-3 measured; 4.37 is given to 3 digits)
    assert epsilon == pytest.approx(0.5, abs=0.02)
    assert state.max_ball_load_n * 9 * math.cos(state.contact_angle_rad[0]) / 10.0 == pytest.approx(4.37, rel=3e-3)


def test_keys_are_read_and_checked_in_file_units():
    document = {"name": "a", "base": "paper-6205", "geometry": {"diametral_clearance_mm": 0.012},
                "operating": {"axial_load_n": 20.0}}
    case = case_from_mapping(document)
    assert case.geometry.diametral_clearance_m == pytest.approx(12e-6)
    assert case.operating.axial_load_n == 20.0
    assert case.radial_clearance_m == pytest.approx(6e-6)
    with pytest.raises(CaseError, match=r"operating\.axial_load_n: -5 is outside the allowed range \[0, 100000\]"):
        case_from_mapping({**document, "operating": {"axial_load_n": -5.0}})
    with pytest.raises(CaseError, match=r"geometry\.diametral_clearance_mm: 0\.3 is outside the allowed range "
                                        r"\[0, 0\.232\d*\] \(a free contact angle of at most 45 deg"):
        case_from_mapping({**document, "geometry": {"diametral_clearance_mm": 0.3}})
    with pytest.raises(CaseError, match=r"geometry\.contact_angle_deg: 5 is outside the allowed range \[0, 0\] with"):
        case_from_mapping({**document, "geometry": {"diametral_clearance_mm": 0.012, "contact_angle_deg": 5.0}})


def test_an_axial_load_beyond_the_lands_is_refused():
    """The line of centres may not pass a groove's land (0.2 D_b above the bottom: 51.5 deg on f_o = 0.53);
    60 kN on a clearance of 0.23 mm turns it to 55.2 deg (measured)."""
    with pytest.raises(CaseError, match=r"operating\.axial_load_n: 60000 .* 55\.2 deg, beyond the groove's land at 51\.5"):
        loaded(HEALTHY, 60_000.0, clearance_mm=0.23)
