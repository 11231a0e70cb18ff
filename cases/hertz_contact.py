"""Hertz point contact of a ball on a raceway at a given load: semi-axes, approach, peak pressure.

Harris & Kotzalas, *Rolling Bearing Analysis* (5th ed., 2007), ch. 6 (eqs 6.37-6.44 of the
4th ed.'s ch. 6), for two bodies of the same material, η = 2 (1 - ν²) / E:

    a = a* [3 Q η / (2 Σρ)]^{1/3},  a* = (2 κ² ℰ / π)^{1/3}    (semi-major, across the groove)
    b = b* [3 Q η / (2 Σρ)]^{1/3},  b* = (2 ℰ / (π κ))^{1/3}   (semi-minor, rolling direction)
    δ = (δ*/2) [3 Q η / (2 Σρ)]^{2/3} Σρ                        (approach of the two bodies)
    p_max = 3 Q / (2 π a b)

κ, ℰ, δ* and Σρ, F(ρ) are those of ``cases.hertz`` (same elliptic-integral solution), so
δ here is exactly (Q / K)^{2/3} with K from ``cases.hertz``. SI units: N, m, Pa.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from scipy.special import ellipe

from cases.hertz import ContactCurvature, contact_compliance_per_pa, dimensionless_deflection, ellipticity


@dataclass(frozen=True)
class HertzContact:
    """The Hertz solution of one ball-raceway contact at ``load_n``.

    The semi-major axis ``semi_major_m`` lies across the groove (axial direction for α = 0),
    the semi-minor ``semi_minor_m`` along the rolling direction, for a ball in a groove whose
    conformity is closer than its rolling-circle curvature (F(ρ) > 0, all deep-groove bearings).
    """

    load_n: float
    semi_major_m: float
    semi_minor_m: float
    approach_m: float
    peak_pressure_pa: float
    ellipticity: float


def hertz_contact(
    curvature: ContactCurvature, elastic_modulus_pa: float, poisson_ratio: float, load_n: float
) -> HertzContact:
    """The Hertz contact of two bodies of one steel (E, ν) with curvature ``curvature`` under Q."""
    if not load_n > 0.0:
        raise ValueError(f"Hertz contact needs a positive load, got {load_n} N")
    kappa = ellipticity(curvature.curvature_difference)
    big_e = ellipe(1.0 - 1.0 / kappa**2)
    eta = contact_compliance_per_pa(elastic_modulus_pa, poisson_ratio)
    scale_m = (3.0 * load_n * eta / (2.0 * curvature.curvature_sum_per_m)) ** (1.0 / 3.0)
    semi_major = (2.0 * kappa**2 * big_e / math.pi) ** (1.0 / 3.0) * scale_m
    semi_minor = (2.0 * big_e / (math.pi * kappa)) ** (1.0 / 3.0) * scale_m
    approach = 0.5 * dimensionless_deflection(kappa) * scale_m**2 * curvature.curvature_sum_per_m
    peak = 3.0 * load_n / (2.0 * math.pi * semi_major * semi_minor)
    return HertzContact(
        float(load_n), float(semi_major), float(semi_minor), float(approach), float(peak), float(kappa)
    )
