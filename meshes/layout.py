"""Cross-section dimensions of the rings and the cage, derived from a ``BearingGeometry``.

All lengths in metres, in the (r, z) half-plane of the frame of ``cases`` (z = bearing axis,
z = 0 the plane of the ball centres). The raceway grooves are circular arcs whose deepest
point lies on the contact circle (radius R_o, R_i), so the groove centre circles sit at
R_o - f_o D_b and R_i + f_i D_b (for a zero contact angle these are the curvature centres
of the ball-raceway contacts). Shoulder heights (``cases.geometry``, which also checks that the
ring is wider than the grooves and bounds a defect's axial extent by the groove), cage size and
pocket clearance are stated design choices; the 6205 catalogue gives only bore, outside diameter
and width.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from cases import BearingGeometry, CaseError

CAGE_HALF_THICKNESS_PER_BALL_DIAMETER = 0.1
CAGE_HALF_WIDTH_PER_BALL_DIAMETER = 0.75
POCKET_CLEARANCE_M = 0.1e-3


@dataclass(frozen=True)
class GrooveRing:
    """One ring's cross-section: a rectangle with a circular groove on the rolling side.

    ``sign`` is +1 for the outer ring (groove opens toward the axis) and -1 for the inner ring.
    """

    raceway_radius_m: float
    groove_radius_m: float
    land_radius_m: float
    back_radius_m: float
    half_width_m: float
    sign: int

    @property
    def groove_centre_radius_m(self) -> float:
        return self.raceway_radius_m - self.sign * self.groove_radius_m

    @property
    def groove_half_angle_rad(self) -> float:
        """Half the groove's arc, seen from the groove centre, up to the lands."""
        shoulder = self.sign * (self.raceway_radius_m - self.land_radius_m)
        return math.acos(1.0 - shoulder / self.groove_radius_m)

    @property
    def groove_half_width_m(self) -> float:
        """Axial half-width of the groove at the lands."""
        return self.groove_radius_m * math.sin(self.groove_half_angle_rad)


@dataclass(frozen=True)
class BearingLayout:
    """Rings, cage and pockets of one bearing (metres)."""

    outer: GrooveRing
    inner: GrooveRing
    pitch_radius_m: float
    ball_radius_m: float
    cage_half_thickness_m: float
    cage_half_width_m: float
    pocket_radius_m: float


def bearing_layout(geometry: BearingGeometry) -> BearingLayout:
    """Derive the layout, refusing a geometry whose rings or cage cannot be drawn."""
    shoulder = geometry.shoulder_height_m
    half_width = 0.5 * geometry.ring_width_m
    outer = GrooveRing(
        raceway_radius_m=geometry.outer_raceway_radius_m,
        groove_radius_m=geometry.outer_groove_radius_m,
        land_radius_m=geometry.outer_raceway_radius_m - shoulder,
        back_radius_m=0.5 * geometry.outer_ring_diameter_m,
        half_width_m=half_width,
        sign=1,
    )
    inner = GrooveRing(
        raceway_radius_m=geometry.inner_raceway_radius_m,
        groove_radius_m=geometry.inner_groove_radius_m,
        land_radius_m=geometry.inner_raceway_radius_m + shoulder,
        back_radius_m=0.5 * geometry.bore_diameter_m,
        half_width_m=half_width,
        sign=-1,
    )
    layout = BearingLayout(
        outer=outer,
        inner=inner,
        pitch_radius_m=0.5 * geometry.pitch_diameter_m,
        ball_radius_m=geometry.ball_radius_m,
        cage_half_thickness_m=CAGE_HALF_THICKNESS_PER_BALL_DIAMETER * geometry.ball_diameter_m,
        cage_half_width_m=CAGE_HALF_WIDTH_PER_BALL_DIAMETER * geometry.ball_diameter_m,
        pocket_radius_m=geometry.ball_radius_m + POCKET_CLEARANCE_M,
    )
    _check_layout(layout)
    return layout


def _check_layout(layout: BearingLayout) -> None:
    for name, ring in (("outer", layout.outer), ("inner", layout.inner)):
        if ring.sign * (ring.back_radius_m - ring.raceway_radius_m) <= 0.0:
            raise CaseError(f"geometry: the {name} ring has no wall under its raceway")
    cage_in = layout.pitch_radius_m - layout.cage_half_thickness_m
    cage_out = layout.pitch_radius_m + layout.cage_half_thickness_m
    if not layout.inner.land_radius_m < cage_in < cage_out < layout.outer.land_radius_m:
        raise CaseError(
            f"geometry: the cage (radii {cage_in * 1e3:.4g}-{cage_out * 1e3:.4g} mm) does not fit "
            f"between the ring lands ({layout.inner.land_radius_m * 1e3:.4g}-"
            f"{layout.outer.land_radius_m * 1e3:.4g} mm)"
        )
    if layout.cage_half_width_m >= layout.outer.half_width_m:
        raise CaseError(
            f"geometry.ring_width_mm: {2e3 * layout.outer.half_width_m:g} is outside the allowed range "
            f"({2e3 * layout.cage_half_width_m:.4g}, inf) (wider than the cage)"
        )
