"""Bearing geometry: the dimensions both fidelities share (SI units, frame of ``cases``)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from cases.validation import require_int, require_range


@dataclass(frozen=True)
class BearingGeometry:
    """A deep-groove ball bearing.

    Groove curvature ratios are groove radius / ball diameter (f_i, f_o in Harris's notation).
    Ring outer diameter, bore and width are needed only for the solid meshes.
    Elastic constants enter the Hertz load-deflection constants.
    """

    ball_count: int
    ball_diameter_m: float
    pitch_diameter_m: float
    contact_angle_rad: float = 0.0
    inner_groove_ratio: float = 0.52
    outer_groove_ratio: float = 0.53
    outer_ring_diameter_m: float = 0.052
    bore_diameter_m: float = 0.025
    ring_width_m: float = 0.015
    elastic_modulus_pa: float = 206e9
    poisson_ratio: float = 0.3
    ball_density_kg_m3: float = 7850.0

    def __post_init__(self) -> None:
        require_int("geometry.ball_count", self.ball_count, low=3, high=200)
        require_range("geometry.ball_diameter_m", self.ball_diameter_m, low=0.0, low_inclusive=False)
        require_range(
            "geometry.pitch_diameter_m",
            self.pitch_diameter_m,
            low=self.ball_diameter_m,
            low_inclusive=False,
        )
        require_range(
            "geometry.contact_angle_rad", self.contact_angle_rad, low=0.0, high=math.pi / 4
        )
        for name in ("inner_groove_ratio", "outer_groove_ratio"):
            require_range(
                f"geometry.{name}",
                getattr(self, name),
                low=0.5,
                high=1.0,
                low_inclusive=False,
                high_inclusive=False,
            )
        require_range(
            "geometry.outer_ring_diameter_m",
            self.outer_ring_diameter_m,
            low=self.pitch_diameter_m + self.ball_diameter_m,
            low_inclusive=False,
        )
        require_range(
            "geometry.bore_diameter_m",
            self.bore_diameter_m,
            low=0.0,
            high=self.pitch_diameter_m - self.ball_diameter_m,
            low_inclusive=False,
            high_inclusive=False,
        )
        require_range("geometry.ring_width_m", self.ring_width_m, low=0.0, low_inclusive=False)
        require_range(
            "geometry.elastic_modulus_pa", self.elastic_modulus_pa, low=0.0, low_inclusive=False
        )
        require_range(
            "geometry.poisson_ratio",
            self.poisson_ratio,
            low=0.0,
            high=0.5,
            high_inclusive=False,
        )
        require_range(
            "geometry.ball_density_kg_m3", self.ball_density_kg_m3, low=0.0, low_inclusive=False
        )

    @property
    def ball_radius_m(self) -> float:
        return 0.5 * self.ball_diameter_m

    @property
    def outer_raceway_radius_m(self) -> float:
        """R_o: radius of the outer raceway's contact circle, (D_m + D_b cos α) / 2."""
        return 0.5 * (self.pitch_diameter_m + self.ball_diameter_m * math.cos(self.contact_angle_rad))

    @property
    def inner_raceway_radius_m(self) -> float:
        """R_i: radius of the inner raceway's contact circle, (D_m - D_b cos α) / 2."""
        return 0.5 * (self.pitch_diameter_m - self.ball_diameter_m * math.cos(self.contact_angle_rad))

    @property
    def outer_groove_radius_m(self) -> float:
        """Cross-section radius of the outer raceway groove, f_o D_b."""
        return self.outer_groove_ratio * self.ball_diameter_m

    @property
    def inner_groove_radius_m(self) -> float:
        """Cross-section radius of the inner raceway groove, f_i D_b."""
        return self.inner_groove_ratio * self.ball_diameter_m

    @property
    def ball_spacing_rad(self) -> float:
        """Angular pitch between neighbouring balls, 2π / Z."""
        return 2.0 * math.pi / self.ball_count

    @property
    def ball_mass_kg(self) -> float:
        return self.ball_density_kg_m3 * math.pi / 6.0 * self.ball_diameter_m**3
