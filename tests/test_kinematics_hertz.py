"""cases: kinematics and Hertz constants against published and independent references."""

import math

import pytest
from scipy.special import ellipe, ellipk

from cases import paper_6205
from cases.hertz import (
    combined_constant_n_m15,
    dimensionless_deflection,
    ellipticity,
    inner_constant_n_m15,
    inner_contact_curvature,
    load_deflection_constant,
    outer_constant_n_m15,
    outer_contact_curvature,
)
from cases.kinematics import (
    ball_spin_frequency_hz,
    cage_frequency_hz,
    cage_speed_rad_s,
    inner_race_frequency_hz,
    outer_race_frequency_hz,
)

GEOMETRY = paper_6205().geometry


def test_outer_race_frequency_matches_table_2():
    # Table 2 of the paper: 107.5 Hz at 1800 rpm; the paper quotes one decimal.
    assert outer_race_frequency_hz(GEOMETRY, 1800 / 60) == pytest.approx(107.5, abs=0.1)


@pytest.mark.parametrize(
    "function, published",
    [
        (outer_race_frequency_hz, 3.5848),
        (inner_race_frequency_hz, 5.4152),
        (cage_frequency_hz, 0.39828),
    ],
)
def test_defect_frequency_ratios_match_published_6205_to_four_digits(function, published):
    # The CWRU data set publishes these ratios for the same 6205 geometry; 4 significant digits.
    ratio = function(GEOMETRY, 1.0)
    assert f"{ratio:.4g}" == f"{published:.4g}"


def test_ball_defect_frequency_is_twice_spin_frequency_published_by_cwru():
    assert f"{2 * ball_spin_frequency_hz(GEOMETRY, 1.0):.5g}" == "4.7135"


def test_cage_speed_is_an_angular_velocity_consistent_with_frequency():
    shaft_rad_s = 1800 * 2 * math.pi / 60
    assert cage_speed_rad_s(GEOMETRY, shaft_rad_s) == pytest.approx(
        2 * math.pi * cage_frequency_hz(GEOMETRY, 30.0), rel=1e-12
    )


@pytest.mark.parametrize(
    "constant, expected",
    [
        (inner_constant_n_m15(GEOMETRY), 2.55e10),
        (outer_constant_n_m15(GEOMETRY), 2.36e10),
        (combined_constant_n_m15(inner_constant_n_m15(GEOMETRY), outer_constant_n_m15(GEOMETRY)), 8.67e9),
    ],
)
def test_hertz_constants_match_harris_reference_values(constant, expected):
    # Reference values for f_i = 0.52, f_o = 0.53 (Harris with exact elliptic integrals);
    # 3 % covers the steel constants (206 GPa here vs 207.5 GPa in Harris's 2.15e5 shorthand).
    assert constant == pytest.approx(expected, rel=0.03)


@pytest.mark.parametrize("curvature", [inner_contact_curvature(GEOMETRY), outer_contact_curvature(GEOMETRY)])
def test_ellipticity_solves_harris_curvature_difference_equation(curvature):
    kappa = ellipticity(curvature.curvature_difference)
    m = 1 - 1 / kappa**2
    recomputed = ((kappa**2 + 1) * ellipe(m) - 2 * ellipk(m)) / ((kappa**2 - 1) * ellipe(m))
    assert recomputed == pytest.approx(curvature.curvature_difference, abs=1e-12)


@pytest.mark.parametrize("curvature", [inner_contact_curvature(GEOMETRY), outer_contact_curvature(GEOMETRY)])
def test_constant_agrees_with_hamrock_brewe_approximation(curvature):
    # Independent reference: Hamrock & Brewe (1983) curve fits for κ, ℰ, ℱ (a few % accurate):
    # δ = ℱ [ 9/(2 ℰ R) (Q / (π κ E'))² ]^(1/3), 1/R = Σρ, E' = E / (1 - ν²) for two steel bodies.
    inverse_rx = 0.5 * curvature.curvature_sum_per_m * (1 + curvature.curvature_difference)
    inverse_ry = 0.5 * curvature.curvature_sum_per_m * (1 - curvature.curvature_difference)
    radius_ratio = inverse_rx / inverse_ry
    kappa = 1.0339 * radius_ratio**0.636
    big_e = 1.0003 + 0.5968 / radius_ratio
    big_f = 1.5277 + 0.6023 * math.log(radius_ratio)
    reduced_modulus = GEOMETRY.elastic_modulus_pa / (1 - GEOMETRY.poisson_ratio**2)
    load = 50.0
    deflection = big_f * (
        9 * curvature.curvature_sum_per_m / (2 * big_e) * (load / (math.pi * kappa * reduced_modulus)) ** 2
    ) ** (1 / 3)
    ours = load_deflection_constant(curvature, GEOMETRY.elastic_modulus_pa, GEOMETRY.poisson_ratio)
    assert ours == pytest.approx(load / deflection**1.5, rel=0.03)


def test_harris_steel_shorthand_reproduced():
    # Harris: K = 2.15e5 Σρ^(-1/2) δ*^(-3/2) in N and mm for steel (E = 207.5 GPa, ν = 0.3).
    curvature = inner_contact_curvature(GEOMETRY)
    delta_star = dimensionless_deflection(ellipticity(curvature.curvature_difference))
    shorthand = 2.15e5 * (curvature.curvature_sum_per_m / 1e3) ** -0.5 * delta_star**-1.5 * 1e3**1.5
    # Our constant scales with E/(1-ν²); convert the shorthand to E = 206 GPa.
    assert inner_constant_n_m15(GEOMETRY) == pytest.approx(shorthand * 206 / 207.5, rel=0.005)


def test_static_equilibrium_largest_ball_load_is_stribecks():
    """Stribeck: Q_max = 4.37 F_r / Z for zero clearance and point contact (Harris, ch. 6). With
    the shaft's weight (0.33 kg, 3.2 N) added to F_r = 100 N along another axis, and Stribeck's
    constant being a rounded fit for Z ~ 9-15, 3 % covers both."""
    from cases import builtin_case
    from cases.static import static_equilibrium

    static = static_equilibrium(builtin_case("healthy"))
    assert static.max_ball_load_n == pytest.approx(4.37 * 100.0 / 9, rel=0.03)
    resultant_n = math.hypot(static.ball_load_n @ [math.cos(a) for a in static.ball_angle_rad],
                             static.ball_load_n @ [math.sin(a) for a in static.ball_angle_rad])
    assert resultant_n == pytest.approx(math.hypot(100.0, builtin_case("healthy").operating.mass_kg * 9.81), rel=1e-9)
