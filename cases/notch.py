"""The notch: a rectangular groove across the outer or the inner raceway (Li et al. hypothesis 3),
through the whole raceway width or, with ``axial_width_m``, only part of it (issue 11). A ball has
no raceway to run a notch across: a notch on ``part = "ball"`` is refused (a ball takes a pit)."""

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
class Notch(DefectShape):
    """A notch of width 2 b_c along the raceway (the chord at R: it spans θ_s ± arcsin(b_c / R))
    and depth d' (the paper's d'), with walls in radial planes and its bottom d' radially outside
    the healthy surface. ``axial_width_m`` None: through the raceway and lands (the paper's notch);
    otherwise it spans z in axial_offset_m ± axial_width_m / 2 with walls in planes z = const."""

    shape_name: ClassVar[str] = "notch"
    parts: ClassVar[tuple[str, ...]] = ("outer", "inner")
    along_key: ClassVar[str] = "width_mm"
    file_keys: ClassVar[tuple[FileKey, ...]] = (
        FileKey("angle_deg", "angle_rad", math.pi / 180.0, low=None),
        FileKey("width_mm", "width_m", _MM),
        FileKey("depth_mm", "depth_m", _MM),
        FileKey("axial_width_mm", "axial_width_m", _MM, optional=True),
        FileKey("axial_offset_mm", "axial_offset_m", _MM, low=None, default=0.0),
    )

    angle_rad: float
    width_m: float
    depth_m: float
    axial_width_m: float | None = None
    axial_offset_m: float = 0.0

    def __post_init__(self) -> None:
        self._check_own_ranges()

    @property
    def half_width_m(self) -> float:
        """b_c, half the notch width."""
        return 0.5 * self.width_m

    @property
    def axial_extent_m(self) -> tuple[float, float] | None:
        if self.axial_width_m is None:
            return None
        return self.axial_offset_m - 0.5 * self.axial_width_m, self.axial_offset_m + 0.5 * self.axial_width_m

    def _across(self, axial_m: np.ndarray) -> np.ndarray:
        if self.axial_width_m is None:
            return np.ones(np.shape(axial_m), dtype=bool)
        return np.abs(np.asarray(axial_m) - self.axial_offset_m) < 0.5 * self.axial_width_m

    def path_half_width_m(self, z_m: float = 0.0) -> float:
        return self.half_width_m if bool(self._across(np.asarray(z_m))) else 0.0

    def covers(self, tangential_m: np.ndarray, axial_m: np.ndarray) -> np.ndarray:
        return (np.abs(tangential_m) < self.half_width_m) & self._across(axial_m)

    def validate(self, geometry: BearingGeometry, field: str) -> None:
        """Width below the ball diameter, depth below the wall, a partial notch inside the groove."""
        if self.width_m >= geometry.ball_diameter_m:
            raise CaseError(
                f"{field}.width_mm: {self.width_m * 1e3:g} is outside the allowed range "
                f"(0, {geometry.ball_diameter_m * 1e3:g}) (below the ball diameter)"
            )
        super().validate(geometry, field)
        if self.axial_width_m is None:
            if self.axial_offset_m != 0.0:
                raise CaseError(
                    f"{field}.axial_offset_mm: {self.axial_offset_m * 1e3:g} needs axial_width_mm "
                    "(a notch without it runs through the whole raceway width)"
                )
            return
        self._require_within_groove(geometry, field, "axial_width_mm", self.axial_width_m)

    def label(self) -> str:
        """``notch 0.2 x 0.1 mm at 20 deg`` (width x depth), a partial one adding ``, 1 mm across at z +0.5 mm``."""
        text = f"notch {self.width_m * 1e3:.4g} x {self.depth_m * 1e3:.4g} mm at {self.angle_deg:.4g} deg"
        if self.axial_width_m is not None:
            text += f", {self.axial_width_m * 1e3:.4g} mm across at z {self.axial_offset_m * 1e3:+.4g} mm"
        return text + self._part_label()
