"""Hertz point-contact load-deflection constants of a ball on its raceways.

Q = K δ^{3/2} (Li et al. eq. 11). The constants follow Harris & Kotzalas, *Rolling Bearing
Analysis* (5th ed., 2007), ch. 6: curvature sum Σρ and difference F(ρ) (Table 6.1 /
eqs 2.27-2.31 of the 4th ed.), the ellipticity κ solved from F(ρ) with exact complete
elliptic integrals, the dimensionless deflection δ*, and

    δ = (δ*/2) [3 Q η / (2 Σρ)]^{2/3} Σρ,   η = (1-ν_I²)/E_I + (1-ν_II²)/E_II,

so K = (2/δ*)^{3/2} · 2 / (3 η) · Σρ^{-1/2}. For bearing steel this is Harris's shorthand
K = 2.15e5 Σρ^{-1/2} δ*^{-3/2} (N, mm). Li et al. eq. (13) prints the exponent of n_δ as
+3/2; Harris's form, used here, has -3/2. The combined constant is eq. (12).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cases.geometry import BearingGeometry


@dataclass(frozen=True)
class ContactCurvature:
    """Curvature sum Σρ (1/m) and curvature difference F(ρ) (dimensionless) of one contact."""

    curvature_sum_per_m: float
    curvature_difference: float


def _ball_raceway_curvature(
    ball_diameter_m: float, rolling_curvature_per_m: float, groove_curvature_per_m: float
) -> ContactCurvature:
    ball_curvature = 2.0 / ball_diameter_m
    total = 2.0 * ball_curvature + rolling_curvature_per_m + groove_curvature_per_m
    difference = (rolling_curvature_per_m - groove_curvature_per_m) / total
    return ContactCurvature(total, difference)


def inner_contact_curvature(geometry: BearingGeometry) -> ContactCurvature:
    """Ball on inner raceway: convex rolling circle 1/R_i, concave groove -1/(f_i D_b)."""
    return _ball_raceway_curvature(
        geometry.ball_diameter_m,
        1.0 / geometry.inner_raceway_radius_m,
        -1.0 / geometry.inner_groove_radius_m,
    )


def outer_contact_curvature(geometry: BearingGeometry) -> ContactCurvature:
    """Ball on outer raceway: concave rolling circle -1/R_o, concave groove -1/(f_o D_b)."""
    return _ball_raceway_curvature(
        geometry.ball_diameter_m,
        -1.0 / geometry.outer_raceway_radius_m,
        -1.0 / geometry.outer_groove_radius_m,
    )


def _curvature_difference_of_ellipticity(kappa: float) -> float:
    """F(ρ) = [(κ²+1) ℰ - 2 ℱ] / [(κ²-1) ℰ], with modulus k² = 1 - 1/κ² (Harris)."""
    from scipy.special import ellipe, ellipk  # scipy loads when a constant is computed, not with ``cases``

    m = 1.0 - 1.0 / kappa**2
    big_e = ellipe(m)
    big_f = ellipk(m)
    return ((kappa**2 + 1.0) * big_e - 2.0 * big_f) / ((kappa**2 - 1.0) * big_e)


def ellipticity(curvature_difference: float) -> float:
    """κ = a/b of the contact ellipse, solved exactly from F(ρ) in (0, 1)."""
    if not 0.0 < curvature_difference < 1.0:
        raise ValueError(f"curvature difference F(rho) must lie in (0, 1), got {curvature_difference}")
    from scipy.optimize import brentq  # scipy loads when a constant is computed, not with ``cases``

    return brentq(
        lambda k: _curvature_difference_of_ellipticity(k) - curvature_difference,
        1.0 + 1e-9,
        1e3,
        xtol=1e-14,
    )


def dimensionless_deflection(kappa: float) -> float:
    """δ* = (2ℱ/π) [π / (2 κ² ℰ)]^{1/3} (Harris)."""
    from scipy.special import ellipe, ellipk

    m = 1.0 - 1.0 / kappa**2
    return 2.0 * ellipk(m) / math.pi * (math.pi / (2.0 * kappa**2 * ellipe(m))) ** (1.0 / 3.0)


def contact_compliance_per_pa(elastic_modulus_pa: float, poisson_ratio: float) -> float:
    """η = 2 (1 - ν²) / E (1/Pa): the elastic constant of a contact between two bodies of one material.

    Harris & Kotzalas (5th ed., 2007), ch. 6: η = (1-ν_I²)/E_I + (1-ν_II²)/E_II; Johnson,
    *Contact Mechanics* (1985), ch. 4, calls the same sum 1/E* (so η = 1/E* here).
    """
    return 2.0 * (1.0 - poisson_ratio**2) / elastic_modulus_pa


def hertz_deflection_m(load_n: float | np.ndarray, constant_n_m15: float) -> float | np.ndarray:
    """δ = (Q / K)^{2/3} (m): the approach under the load Q (N) of a contact Q = K δ^{3/2} (Li et al. eq. 11)."""
    return (load_n / constant_n_m15) ** (2.0 / 3.0)


def outer_gap_curvature_per_m(geometry: BearingGeometry) -> float:
    """c = 1/r - 1/R_o (1/m): curvature of the gap between a ball (radius r) and the outer raceway
    (radius R_o) in the rolling plane; a distance s along the raceway from the contact the gap
    has opened by c s² / 2 (to second order)."""
    return 1.0 / geometry.ball_radius_m - 1.0 / geometry.outer_raceway_radius_m


def load_deflection_constant(
    curvature: ContactCurvature, elastic_modulus_pa: float, poisson_ratio: float
) -> float:
    """K (N/m^1.5) of one point contact between two bodies of the same material."""
    eta = contact_compliance_per_pa(elastic_modulus_pa, poisson_ratio)
    delta_star = dimensionless_deflection(ellipticity(curvature.curvature_difference))
    return (2.0 / delta_star) ** 1.5 * 2.0 / (3.0 * eta) / math.sqrt(curvature.curvature_sum_per_m)


def inner_constant_n_m15(geometry: BearingGeometry) -> float:
    """K_i: ball on the inner raceway, N/m^1.5."""
    return load_deflection_constant(
        inner_contact_curvature(geometry), geometry.elastic_modulus_pa, geometry.poisson_ratio
    )


def outer_constant_n_m15(geometry: BearingGeometry) -> float:
    """K_o: ball on the outer raceway, N/m^1.5."""
    return load_deflection_constant(
        outer_contact_curvature(geometry), geometry.elastic_modulus_pa, geometry.poisson_ratio
    )


def combined_constant_n_m15(inner_n_m15: float, outer_n_m15: float) -> float:
    """K = 1 / [(1/K_o)^{2/3} + (1/K_i)^{2/3}]^{3/2}, Li et al. eq. (12): both contacts in series."""
    return 1.0 / ((1.0 / outer_n_m15) ** (2.0 / 3.0) + (1.0 / inner_n_m15) ** (2.0 / 3.0)) ** 1.5
