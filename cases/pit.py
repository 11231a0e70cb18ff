"""The pit: a round, flat-bottomed hole in the outer or inner raceway, its axis along the raceway
normal at a centred pit, or in a ball, its axis along the ball's radius through its centre (the
CWRU faults are electro-discharge pits of this kind on all three parts, issues 11 and 19)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from cases.defect_shape import DefectShape, FileKey
from cases.errors import CaseError
from cases.geometry import BearingGeometry

_MM = 1e-3


@dataclass(frozen=True)
class Pit(DefectShape):
    """A pit of diameter 2 r centred at (θ_s, z_s = ``axial_offset_m``).

    Footprint on the raceway: the disc t² + (z - z_s)² < r² (t along the raceway, the chord
    convention, so at z_s it spans θ_s ± arcsin(r / R)). Wall: the cylinder of radius r about the
    radial line through its centre, the raceway normal there for a centred pit (as the CWRU pits
    are); off the centre plane the groove normal tilts by arcsin(z_s / r_g), 3.4 deg at 0.25 mm,
    which this shape does not follow, so that its footprint stays that disc. Bottom: d' radially
    outside the healthy surface (a plane bottom would lie deeper at the rim by at most
    r² / (2 r_g), r_g the groove radius: 0.9 µm for the 0.1778 mm CWRU pit, 8.4 µm for the
    0.5334 mm one, below the 2 % to which the meshes are checked).
    """

    shape_name: ClassVar[str] = "pit"
    along_key: ClassVar[str] = "diameter_mm"
    file_keys: ClassVar[tuple[FileKey, ...]] = (
        FileKey("angle_deg", "angle_rad", math.pi / 180.0, low=None),
        FileKey("diameter_mm", "diameter_m", _MM),
        FileKey("depth_mm", "depth_m", _MM),
        FileKey("axial_offset_mm", "axial_offset_m", _MM, low=None, default=0.0),
    )

    angle_rad: float
    diameter_m: float
    depth_m: float
    axial_offset_m: float = 0.0

    def __post_init__(self) -> None:
        self._check_own_ranges()

    @property
    def radius_m(self) -> float:
        return 0.5 * self.diameter_m

    @property
    def half_width_m(self) -> float:
        """The pit's radius: half its extent along the raceway through its centre."""
        return self.radius_m

    @property
    def axial_extent_m(self) -> tuple[float, float] | None:
        return self.axial_offset_m - self.radius_m, self.axial_offset_m + self.radius_m

    def path_half_width_m(self, z_m: float = 0.0) -> float:
        """Half the chord of the pit's disc at axial position ``z_m``."""
        across = z_m - self.axial_offset_m
        return math.sqrt(self.radius_m**2 - across**2) if abs(across) < self.radius_m else 0.0

    def covers(self, tangential_m: np.ndarray, axial_m: np.ndarray) -> np.ndarray:
        return tangential_m**2 + (np.asarray(axial_m) - self.axial_offset_m) ** 2 < self.radius_m**2

    def validate(self, geometry: BearingGeometry, field: str) -> None:
        """Diameter below the ball diameter, inside its raceway's groove, depth below the part's wall."""
        if self.diameter_m >= geometry.ball_diameter_m:
            raise CaseError(
                f"{field}.diameter_mm: {self.diameter_m * 1e3:g} is outside the allowed range "
                f"(0, {geometry.ball_diameter_m * 1e3:g}) (below the ball diameter)"
            )
        super().validate(geometry, field)
        if self.part != "ball":
            self._require_within_groove(geometry, field, "diameter_mm", self.diameter_m)

    def label(self) -> str:
        """``pit 0.1778 dia. x 0.2794 mm at 90 deg`` (diameter x depth), off-centre adding ``, at z +0.3 mm``."""
        text = f"pit {self.diameter_m * 1e3:.4g} dia. x {self.depth_m * 1e3:.4g} mm at {self.angle_deg:.4g} deg"
        return text + (f", at z {self.axial_offset_m * 1e3:+.4g} mm" if self.axial_offset_m else "") + self._part_label()
