"""Size of the Hertz contact ellipse of a ball on the outer raceway (Harris & Kotzalas, ch. 6)."""

from __future__ import annotations

import math

from scipy.special import ellipe

from cases import BearingGeometry
from cases.hertz import contact_compliance_per_pa, ellipticity, outer_contact_curvature


def outer_contact_semi_major_m(geometry: BearingGeometry, ball_load_n: float) -> float:
    """a = a* [3 Q η / (2 Σρ)]^{1/3}, a* = (2 κ² ℰ / π)^{1/3}: the half-length across the groove (m).

    η = 2 (1 - ν²) / E for ball and ring of the same steel, as in ``cases.hertz``.
    """
    curvature = outer_contact_curvature(geometry)
    kappa = ellipticity(curvature.curvature_difference)
    a_star = (2.0 * kappa**2 * ellipe(1.0 - 1.0 / kappa**2) / math.pi) ** (1.0 / 3.0)
    eta = contact_compliance_per_pa(geometry.elastic_modulus_pa, geometry.poisson_ratio)
    return a_star * (3.0 * ball_load_n * eta / (2.0 * curvature.curvature_sum_per_m)) ** (1.0 / 3.0)
