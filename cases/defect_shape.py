"""The base of every defect shape: its case-file keys, their checks and its footprint geometry.

A shape is a frozen dataclass (SI fields) deriving from ``DefectShape``; ``cases.defects`` lists
the shapes and documents the API. Frame of ``cases``: angles from +x (the radial load
direction), positive in the direction of cage rotation; z along the bearing axis, z = 0 the
groove's centre plane (the plane of the ball centres). A defect's footprint is described in
(tangential, axial) coordinates on the outer raceway of radius R: a point at angle θ and axial
position z lies t = R sin(θ - θ_s) along the raceway from the centre θ_s (so a footprint
t in (-b, b) spans θ_s ± arcsin(b / R), the chord convention of Li et al. eq. 6) and z - z_s
across it.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from cases.errors import CaseError
from cases.geometry import BearingGeometry
from cases.validation import require_number, require_range


def wrap_angle_rad(angle_rad: float) -> float:
    """Wrap an angle into [-π, π)."""
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi


@dataclass(frozen=True)
class FileKey:
    """One key of a ``[[defects]]`` table: the key (its unit in the name), the dataclass field it
    sets, the factor from the key's unit to SI, and the allowed range in the key's unit.
    ``default`` (SI) is the value of an optional key when the file omits it; None marks a
    required key unless ``optional`` is set (an optional key whose absence means "none")."""

    key: str
    attribute: str
    to_si: float
    low: float | None = 0.0
    low_inclusive: bool = False
    high: float | None = None
    default: float | None = None
    optional: bool = False

    @property
    def required(self) -> bool:
        return self.default is None and not self.optional


class DefectShape(ABC):
    """A defect of the outer raceway. Subclasses are frozen dataclasses with at least the fields
    ``angle_rad`` (θ_s, rad), ``depth_m`` (d', radially into the ring, m) and ``axial_offset_m``
    (centre across the groove from its centre plane, m), and set ``shape_name`` (the case
    file's ``shape``), ``file_keys`` and ``along_key``."""

    shape_name: ClassVar[str]
    file_keys: ClassVar[tuple[FileKey, ...]]
    along_key: ClassVar[str]
    """The file key of the extent along the raceway (``width_mm``, ``diameter_mm``)."""
    angle_rad: float
    depth_m: float
    axial_offset_m: float

    # --- the case-file edge -------------------------------------------------------------
    @classmethod
    def from_file(cls, entry: Mapping[str, Any], field: str) -> DefectShape:
        """Build from one ``[[defects]]`` table (file units), refusing unknown, missing or
        out-of-range keys with one line naming ``{field}.{key}``."""
        allowed = ["shape", *(k.key for k in cls.file_keys)]
        unknown = sorted(set(entry) - set(allowed))
        if unknown:
            raise CaseError(f"{field}.{unknown[0]}: unknown key for shape {cls.shape_name!r}; allowed: {allowed}")
        needed = [k.key for k in cls.file_keys if k.required]
        missing = [key for key in needed if key not in entry]
        if missing:
            raise CaseError(f"{field}.{missing[0]}: missing key (a {cls.shape_name} needs {needed})")
        values = {
            k.attribute: require_number(f"{field}.{k.key}", entry[k.key]) * k.to_si for k in cls.file_keys if k.key in entry
        }
        cls.check_ranges(values, field)
        return cls(**values)

    @classmethod
    def check_ranges(cls, values_si: Mapping[str, float | None], field: str) -> None:
        """Check each given SI value against its key's range, worded in the key's unit."""
        for k in cls.file_keys:
            value = values_si.get(k.attribute)
            if value is None:
                continue
            require_range(
                f"{field}.{k.key}",
                value,
                low=None if k.low is None else k.low * k.to_si,
                high=None if k.high is None else k.high * k.to_si,
                low_inclusive=k.low_inclusive,
                to_file=1.0 / k.to_si,
            )

    def _check_own_ranges(self) -> None:
        """For ``__post_init__``: the same ranges as the file, named ``defect.{key}``."""
        self.check_ranges({k.attribute: getattr(self, k.attribute) for k in self.file_keys}, "defect")

    def describe(self) -> dict[str, Any]:
        """The defect in its case file's keys and units (optional keys only where not default)."""
        described: dict[str, Any] = {"shape": self.shape_name}
        for k in self.file_keys:
            value = getattr(self, k.attribute)
            if k.required or (value is not None and value != k.default):
                described[k.key] = value / k.to_si
        return described

    @abstractmethod
    def label(self) -> str:
        """A short line for listings and reports, in mm and deg (e.g. ``notch 0.2 x 0.1 mm at 20 deg``)."""

    @property
    def angle_deg(self) -> float:
        return math.degrees(self.angle_rad)

    # --- geometry on the raceway -----------------------------------------------------------
    @property
    @abstractmethod
    def half_width_m(self) -> float:
        """Half the defect's largest extent along the raceway (b_c of a notch, a pit's radius)."""

    @abstractmethod
    def path_half_width_m(self, z_m: float = 0.0) -> float:
        """Half the defect's extent along the raceway at axial position ``z_m`` (0 where the
        defect does not reach that z); at z = 0 this is what a ball rolling in the groove's
        centre plane crosses."""

    @property
    @abstractmethod
    def axial_extent_m(self) -> tuple[float, float] | None:
        """(lowest, highest) z the defect reaches across the groove; None: through the whole
        raceway width (and the lands)."""

    @abstractmethod
    def covers(self, tangential_m: np.ndarray, axial_m: np.ndarray) -> np.ndarray:
        """Whether the open footprint holds the points ``tangential_m`` along the raceway from
        the centre and ``axial_m`` (absolute z) across it (arrays broadcast)."""

    @property
    def is_through(self) -> bool:
        """True for a defect across the whole raceway width (the paper's notch)."""
        return self.axial_extent_m is None

    def half_span_rad(self, raceway_radius_m: float, z_m: float | None = None) -> float:
        """ΔΦ / 2 = arcsin(b / R) (Li et al. eqs 6, 18), b the largest half-width (z None) or the
        half-width at axial position ``z_m``."""
        half = self.half_width_m if z_m is None else self.path_half_width_m(z_m)
        return math.asin(half / raceway_radius_m)

    def edges_rad(self, raceway_radius_m: float, z_m: float | None = None) -> tuple[float, float]:
        """Entry and exit edge angles (rad, entry < exit, centre wrapped into [-π, π])."""
        centre = math.remainder(self.angle_rad, 2.0 * math.pi)
        half = self.half_span_rad(raceway_radius_m, z_m)
        return centre - half, centre + half

    def depth_at(self, angle_rad: np.ndarray, z_m: np.ndarray, raceway_radius_m: float) -> np.ndarray:
        """Radial depth (m) of the raceway below its healthy surface at (θ, z): d' inside the
        open footprint, 0 outside. Every shape is bottomed d' radially outside the healthy
        surface at every point of its footprint, like the notch."""
        delta = np.remainder(np.asarray(angle_rad, dtype=float) - self.angle_rad + math.pi, 2.0 * math.pi) - math.pi
        inside = (np.abs(delta) < 0.5 * math.pi) & self.covers(raceway_radius_m * np.sin(delta), np.asarray(z_m, dtype=float))
        return np.where(inside, self.depth_m, 0.0)

    def validate(self, geometry: BearingGeometry, field: str) -> None:
        """Refuse what this geometry cannot hold (file keys and units): the depth must stay
        below the ring's wall under the raceway; shapes add their own limits."""
        wall_m = geometry.outer_wall_m
        if self.depth_m >= wall_m:
            raise CaseError(
                f"{field}.depth_mm: {self.depth_m * 1e3:g} is outside the allowed range "
                f"(0, {wall_m * 1e3:g}) (below the outer ring's wall under the raceway)"
            )

    def _require_within_groove(self, geometry: BearingGeometry, field: str, key: str, extent_m: float) -> None:
        """Refuse an axial extent (key ``key``, m) that leaves the groove at this axial offset."""
        groove_m = geometry.outer_groove_half_width_m
        offset_m = abs(self.axial_offset_m)
        if offset_m >= groove_m:
            raise CaseError(
                f"{field}.axial_offset_mm: {self.axial_offset_m * 1e3:g} is outside the allowed range "
                f"({-groove_m * 1e3:g}, {groove_m * 1e3:g}) (inside the groove)"
            )
        room_m = 2.0 * (groove_m - offset_m)
        if extent_m > room_m * (1.0 + 1e-12):
            raise CaseError(
                f"{field}.{key}: {extent_m * 1e3:g} is outside the allowed range (0, {room_m * 1e3:g}] "
                f"(within the groove, {2e3 * groove_m:.4g} mm wide, at axial_offset_mm = {self.axial_offset_m * 1e3:g})"
            )
