"""The rigid gap between ball and raceway on the contact grid (m), before deformation.

The nominal surfaces enter as their osculating paraboloid,

    h₀(x, y) = ½ ρ_x x² + ½ ρ_y y²,   ρ_x = Σρ (1 + F(ρ)) / 2,   ρ_y = Σρ (1 - F(ρ)) / 2,

with Σρ and F(ρ) of ``cases.hertz`` (ρ_x = 2/D_b + 1/R_i on the inner raceway, 2/D_b - 1/R_o
on the outer; ρ_y = 2/D_b - 1/(f D_b)). Why the
paraboloid and not the exact sphere-torus gap: the half-space idealisation itself holds only to
first order in (contact size / radius), the same order at which the two gaps differ (the
quartic terms y⁴/8R³ of ball and groove add 0.7 % to the gap at the 49 N contact edge of the
6205 outer race; solved with the exact ball and separable groove/rolling sags on 256 x 256
cells, the 49 N semi-major axis comes out 0.56 % (outer) / 0.65 % (inner) shorter and the
approach 0.11 / 0.17 % larger), so the exact gap would buy no accuracy; with the paraboloid
the healthy solution converges to Hertz's, the law both models are calibrated to, and an edge
sweep measures the notch alone. The raceway's deviation (radial depth below the nominal raceway,
positive into the ring) adds to the gap.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

from cases.errors import CaseError
from cases.geometry import BearingGeometry
from cases.hertz import ContactCurvature, inner_contact_curvature, outer_contact_curvature
from contact.grid import ContactGrid

Raceway = Literal["outer", "inner"]
RACEWAYS: tuple[Raceway, ...] = ("outer", "inner")


def raceway_curvature(geometry: BearingGeometry, raceway: Raceway) -> ContactCurvature:
    """Σρ and F(ρ) of the ball on the outer or inner raceway (``cases.hertz``)."""
    if raceway == "outer":
        return outer_contact_curvature(geometry)
    if raceway == "inner":
        return inner_contact_curvature(geometry)
    raise CaseError(f"contact.raceway: {raceway!r} is not one of {RACEWAYS}")


def principal_curvatures_per_m(curvature: ContactCurvature) -> tuple[float, float]:
    """(ρ_x rolling direction, ρ_y across the groove), 1/m; ρ_x > ρ_y for F(ρ) > 0."""
    total, difference = curvature.curvature_sum_per_m, curvature.curvature_difference
    return 0.5 * total * (1.0 + difference), 0.5 * total * (1.0 - difference)


def paraboloid_gap_m(grid: ContactGrid, curvature: ContactCurvature) -> np.ndarray:
    """h₀ at the cell centres, shape (n_x, n_y)."""
    rolling, axial = principal_curvatures_per_m(curvature)
    return 0.5 * rolling * grid.rolling_m[:, None] ** 2 + 0.5 * axial * grid.axial_m[None, :] ** 2


def rigid_overlap_semi_axes_m(curvature: ContactCurvature, approach_m: float) -> tuple[float, float]:
    """Semi-axes (x, y) of the region where h₀ < δ: no pressure can lie outside it (m)."""
    rolling, axial = principal_curvatures_per_m(curvature)
    return float(np.sqrt(2.0 * approach_m / rolling)), float(np.sqrt(2.0 * approach_m / axial))
