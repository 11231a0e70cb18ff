"""Outer-raceway defects: rectangular notches running axially across the raceway."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from cases.errors import CaseError
from cases.geometry import BearingGeometry
from cases.validation import require_range


def wrap_angle_rad(angle_rad: float) -> float:
    """Wrap an angle into [-π, π)."""
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi


@dataclass(frozen=True)
class Defect:
    """A notch in the outer raceway (Li et al. hypothesis 3: through the whole raceway axially).

    ``angle_rad`` is the notch centre θ_s in the frame of ``cases`` (from +x, the radial load
    direction, positive in the direction of cage rotation); ``width_m`` is measured along the
    raceway (2 b_c), ``depth_m`` radially into the ring (the paper's d').
    """

    angle_rad: float
    width_m: float
    depth_m: float

    def __post_init__(self) -> None:
        require_range("defect.angle_rad", self.angle_rad)
        require_range("defect.width_m", self.width_m, low=0.0, low_inclusive=False)
        require_range("defect.depth_m", self.depth_m, low=0.0, low_inclusive=False)

    @property
    def half_width_m(self) -> float:
        """b_c, half the notch width."""
        return 0.5 * self.width_m

    @property
    def angle_deg(self) -> float:
        return math.degrees(self.angle_rad)


def span_rad(defect: Defect, raceway_radius_m: float) -> float:
    """ΔΦ_s = 2 arcsin(b_c / R), Li et al. eq. (6) (R = R_o) or eq. (18) (R = R_i)."""
    return 2.0 * math.asin(defect.half_width_m / raceway_radius_m)


def validate_defects(defects: Sequence[Defect], geometry: BearingGeometry) -> None:
    """Refuse defects that this geometry cannot hold, naming the defect and the limit.

    Widths must be below the ball diameter, depths below the outer ring's wall under the
    groove, and no two notches may share or overlap an angular span on the outer raceway
    (angles wrap: -5 deg and 355 deg are the same place).
    """
    wall_m = 0.5 * geometry.outer_ring_diameter_m - geometry.outer_raceway_radius_m
    for index, defect in enumerate(defects):
        field = f"defects[{index}]"
        if defect.width_m >= geometry.ball_diameter_m:
            raise CaseError(
                f"{field}.width_mm: {defect.width_m * 1e3:g} is outside the allowed range "
                f"(0, {geometry.ball_diameter_m * 1e3:g}) (below the ball diameter)"
            )
        if defect.depth_m >= wall_m:
            raise CaseError(
                f"{field}.depth_mm: {defect.depth_m * 1e3:g} is outside the allowed range "
                f"(0, {wall_m * 1e3:g}) (below the outer ring's wall under the raceway)"
            )
    radius_m = geometry.outer_raceway_radius_m
    for first in range(len(defects)):
        for second in range(first + 1, len(defects)):
            a, b = defects[first], defects[second]
            separation = abs(wrap_angle_rad(a.angle_rad - b.angle_rad))
            if separation < 1e-9:
                raise CaseError(
                    f"defects[{second}].angle_deg: {b.angle_deg:g} is the same place as "
                    f"defects[{first}].angle_deg = {a.angle_deg:g} (angles wrap modulo 360)"
                )
            needed = 0.5 * (span_rad(a, radius_m) + span_rad(b, radius_m))
            if separation <= needed:
                raise CaseError(
                    f"defects[{second}]: overlaps defects[{first}]: their centres are "
                    f"{math.degrees(separation):.4g} deg apart, the notches need more than "
                    f"{math.degrees(needed):.4g} deg"
                )
