"""Bearing geometry: the dimensions both fidelities share (SI units, frame of ``cases``)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from cases.validation import file_keys_by_attribute, require_file_range, require_int

SHOULDER_HEIGHT_PER_BALL_DIAMETER = 0.2
"""Height of the outer and inner ring lands above the groove bottom, per ball diameter: a stated
design choice (the 6205 catalogue gives only bore, outside diameter and width); it fixes the
groove's axial width at the lands."""

GEOMETRY_KEYS_TO_SI: dict[str, tuple[str, float]] = {
    "ball_count": ("ball_count", 1.0),
    "ball_diameter_mm": ("ball_diameter_m", 1e-3),
    "pitch_diameter_mm": ("pitch_diameter_m", 1e-3),
    "contact_angle_deg": ("contact_angle_rad", math.pi / 180.0),
    "inner_groove_ratio": ("inner_groove_ratio", 1.0),
    "outer_groove_ratio": ("outer_groove_ratio", 1.0),
    "outer_ring_diameter_mm": ("outer_ring_diameter_m", 1e-3),
    "bore_diameter_mm": ("bore_diameter_m", 1e-3),
    "ring_width_mm": ("ring_width_m", 1e-3),
    "elastic_modulus_gpa": ("elastic_modulus_pa", 1e9),
    "poisson_ratio": ("poisson_ratio", 1.0),
    "ball_density_kg_m3": ("ball_density_kg_m3", 1.0),
    "diametral_clearance_mm": ("diametral_clearance_m", 1e-3),
}
"""Case-file key of ``[geometry]`` -> (BearingGeometry field, factor from the key's unit to SI)."""

_FILE_KEY_OF = file_keys_by_attribute(GEOMETRY_KEYS_TO_SI)


def _groove_half_width_m(groove_radius_m: float, shoulder_m: float) -> float:
    return groove_radius_m * math.sin(math.acos(1.0 - shoulder_m / groove_radius_m))


@dataclass(frozen=True)
class BearingGeometry:
    """A deep-groove ball bearing.

    Groove curvature ratios are groove radius / ball diameter (f_i, f_o in Harris's notation).
    Ring outer diameter, bore and width are needed only for the solid meshes.
    Elastic constants enter the Hertz load-deflection constants.
    ``diametral_clearance_m``: P_d, the diametral play of the mounted, unloaded bearing (outer
    raceway diameter - inner raceway diameter - 2 D_b at the groove bottoms); with it the
    contact angle follows from the loads (``cases.load_state``), so ``contact_angle_rad`` must
    then stay 0 (checked by ``Case``).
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
    diametral_clearance_m: float = 0.0

    def __post_init__(self) -> None:
        """Check every field; messages name the ``[geometry]`` key of a case file and its unit."""
        require_int("geometry.ball_count", self.ball_count, low=3, high=200)

        def check(attribute: str, **bounds: object) -> None:
            require_file_range("geometry", attribute, getattr(self, attribute), _FILE_KEY_OF, **bounds)

        check("ball_diameter_m", low=0.0, low_inclusive=False)
        check("pitch_diameter_m", low=self.ball_diameter_m, low_inclusive=False, note="above the ball diameter")
        check("contact_angle_rad", low=0.0, high=math.pi / 4)
        for name in ("inner_groove_ratio", "outer_groove_ratio"):
            check(name, low=0.5, high=1.0, low_inclusive=False, high_inclusive=False)
        check(
            "outer_ring_diameter_m",
            low=self.pitch_diameter_m + self.ball_diameter_m,
            low_inclusive=False,
            note="above pitch diameter + ball diameter",
        )
        check(
            "bore_diameter_m",
            low=0.0,
            high=self.pitch_diameter_m - self.ball_diameter_m,
            low_inclusive=False,
            high_inclusive=False,
            note="below pitch diameter - ball diameter",
        )
        grooves_m = 2.0 * max(self.outer_groove_half_width_m, self.inner_groove_half_width_m)
        check("ring_width_m", low=grooves_m, low_inclusive=False, note="wider than the raceway grooves")
        check("elastic_modulus_pa", low=0.0, low_inclusive=False)
        check("poisson_ratio", low=0.0, high=0.5, high_inclusive=False)
        check("ball_density_kg_m3", low=0.0, low_inclusive=False)
        check("diametral_clearance_m", low=0.0, high=2.0 * self.curvature_centre_distance_m * (1.0 - math.sqrt(0.5)),
              note="a free contact angle of at most 45 deg, 2 A (1 - cos 45 deg)")

    @property
    def curvature_centre_distance_m(self) -> float:
        """A = (f_i + f_o - 1) D_b: distance between the two groove curvature centres at first contact (Harris)."""
        return (self.inner_groove_ratio + self.outer_groove_ratio - 1.0) * self.ball_diameter_m

    @property
    def free_contact_angle_rad(self) -> float:
        """α_0 of cos α_0 = 1 - P_d / (2 A): the contact angle at first contact under a pure axial load (Harris)."""
        return math.acos(1.0 - self.diametral_clearance_m / (2.0 * self.curvature_centre_distance_m))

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
    def shoulder_height_m(self) -> float:
        """Height of both rings' lands above their groove bottoms (SHOULDER_HEIGHT_PER_BALL_DIAMETER D_b)."""
        return SHOULDER_HEIGHT_PER_BALL_DIAMETER * self.ball_diameter_m

    @property
    def outer_groove_half_width_m(self) -> float:
        """Axial half-width of the outer groove at its lands: r_g sin(arccos(1 - shoulder / r_g))."""
        return _groove_half_width_m(self.outer_groove_radius_m, self.shoulder_height_m)

    @property
    def inner_groove_half_width_m(self) -> float:
        """Axial half-width of the inner groove at its lands (the same shoulder height)."""
        return _groove_half_width_m(self.inner_groove_radius_m, self.shoulder_height_m)

    @property
    def outer_wall_m(self) -> float:
        """Radial wall of the outer ring under its raceway: D_o / 2 - R_o."""
        return 0.5 * self.outer_ring_diameter_m - self.outer_raceway_radius_m

    @property
    def ball_spacing_rad(self) -> float:
        """Angular pitch between neighbouring balls, 2π / Z."""
        return 2.0 * math.pi / self.ball_count

    @property
    def ball_mass_kg(self) -> float:
        return self.ball_density_kg_m3 * math.pi / 6.0 * self.ball_diameter_m**3
