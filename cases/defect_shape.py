"""The base of every defect shape: its case-file keys, their checks and its footprint geometry.

A shape is a frozen dataclass (SI fields) deriving from ``DefectShape``; ``cases.defects`` lists
the shapes and documents the API. Frame of ``cases``: angles from +x (the radial load
direction), positive in the direction of cage rotation; z along the bearing axis, z = 0 the
groove's centre plane (the plane of the ball centres). A defect's footprint is described in
(tangential, axial) coordinates on the raceway of radius R: a point at angle θ and axial
position z lies t = R sin(θ - θ_s) along the raceway from the centre θ_s (so a footprint
t in (-b, b) spans θ_s ± arcsin(b / R), the chord convention of Li et al. eq. 6) and z - z_s
across it.

Parts (issue 19; ``part``, ``PARTS``): "outer" (the default; θ in the fixed frame above, R = R_o),
"inner" (θ in the inner ring's frame, which coincides with the fixed frame at t = 0 and turns with
the shaft at +ω_s, R = R_i), "ball" (on ball ``ball_index`` j = 1..Z, the ball whose centre sits at
θ_j = θ_1 + 2π (j - 1) / Z at t = 0, θ_1 = ``simulation.first_ball_angle_deg``). A ball defect's
``angle_rad`` is the azimuth ψ of its centre about the ball's spin axis at t = 0, from the outward
radial direction e_r towards the direction of cage rotation e_θ, and ``polar_angle_rad`` φ its angle
from the spin axis +z (the bearing axis; at α = 0 the ball spins about it, about -z in this frame
under pure rolling with the outer ring fixed); φ = 90 deg, the default, is the equator that meets
both raceways (``ball_defect_direction``); R = the ball radius, the footprint's "axial" coordinate
r_b cos φ.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar

import numpy as np

from cases.errors import CaseError
from cases.geometry import BearingGeometry
from cases.validation import require_int, require_number, require_range

PARTS = ("outer", "inner", "ball")
"""The parts a defect can sit on (``part`` of a ``[[defects]]`` table, "outer" when omitted)."""
_PART_KEYS = ("part", "ball_index", "polar_angle_deg")


def wrap_angle_rad(angle_rad: float) -> float:
    """Wrap an angle into [-π, π)."""
    return (angle_rad + math.pi) % (2.0 * math.pi) - math.pi


def ball_defect_direction(defect: DefectShape, ball_angle_rad: float) -> np.ndarray:
    """Unit vector from a ball's centre to the centre of its ``defect`` at t = 0 (frame of ``cases``):
    sin φ cos ψ e_r + sin φ sin ψ e_θ + cos φ e_z, e_r and e_θ at the ball's angle θ_j."""
    radial = np.array([math.cos(ball_angle_rad), math.sin(ball_angle_rad), 0.0])
    tangent = np.array([-radial[1], radial[0], 0.0])
    polar, azimuth = defect.polar_angle_rad, defect.angle_rad
    return math.sin(polar) * (math.cos(azimuth) * radial + math.sin(azimuth) * tangent) + math.cos(polar) * np.array([0, 0, 1.0])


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


@dataclass(frozen=True, kw_only=True)
class _OnPart:
    """The part a defect sits on (keyword-only fields of every shape; see the module docstring)."""

    part: str = "outer"
    ball_index: int | None = None
    """j = 1..Z for a ball defect, None on a race."""
    polar_angle_rad: float = field(default=0.5 * math.pi)
    """φ from the ball's spin axis (ball defects only; 90 deg on a race, where it has no meaning)."""


class DefectShape(_OnPart, ABC):
    """A defect of a raceway or a ball. Subclasses are frozen dataclasses with at least the fields
    ``angle_rad`` (θ_s, rad), ``depth_m`` (d', radially into the part, m) and ``axial_offset_m``
    (centre across the groove from its centre plane, m), and set ``shape_name`` (the case
    file's ``shape``), ``file_keys``, ``along_key`` and ``parts`` (the parts it may sit on)."""

    parts: ClassVar[tuple[str, ...]] = PARTS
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
        allowed = ["shape", *(k.key for k in cls.file_keys), *_PART_KEYS]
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
        return cls(**values, **cls._part_from_file(entry, field))

    @classmethod
    def _part_from_file(cls, entry: Mapping[str, Any], field: str) -> dict[str, Any]:
        """``part``, ``ball_index`` and ``polar_angle_deg`` of a table, checked (fields, SI)."""
        part = entry.get("part", "outer")
        if part not in PARTS:
            raise CaseError(f"{field}.part: {part!r} is not a part of the bearing; allowed: {list(PARTS)}")
        if part not in cls.parts:
            raise CaseError(f"{field}.shape: {cls.shape_name!r} cannot sit on part {part!r}; a {cls.shape_name} "
                            f"sits on {list(cls.parts)} (a ball takes shape = 'pit')")
        fields: dict[str, Any] = {"part": part}
        for key in ("ball_index", "polar_angle_deg"):
            if key in entry and part != "ball":
                raise CaseError(f"{field}.{key}: only a ball defect (part = 'ball') has it, this one is on part {part!r}")
        if part == "ball":
            if "ball_index" not in entry:
                raise CaseError(f"{field}.ball_index: missing key (a ball defect names its ball, 1..Z)")
            fields["ball_index"] = require_int(f"{field}.ball_index", entry["ball_index"], low=1, high=200)
            if "polar_angle_deg" in entry:
                polar_deg = require_range(f"{field}.polar_angle_deg", entry["polar_angle_deg"], low=0.0, high=180.0)
                fields["polar_angle_rad"] = math.radians(polar_deg)
        return fields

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
        """For ``__post_init__``: the same ranges as the file, named ``defect.{key}``, and the part's keys."""
        self.check_ranges({k.attribute: getattr(self, k.attribute) for k in self.file_keys}, "defect")
        given: dict[str, Any] = {"part": self.part}
        if self.ball_index is not None:
            given["ball_index"] = self.ball_index
        if self.polar_angle_rad != 0.5 * math.pi:
            given["polar_angle_deg"] = math.degrees(self.polar_angle_rad)
        self._part_from_file(given, "defect")

    def _describe_part(self) -> dict[str, Any]:
        """The part keys where not default (nothing for an outer-race defect)."""
        if self.part == "outer":
            return {}
        described: dict[str, Any] = {"part": self.part}
        if self.part == "ball":
            described["ball_index"] = self.ball_index
            if self.polar_angle_rad != 0.5 * math.pi:
                described["polar_angle_deg"] = math.degrees(self.polar_angle_rad)
        return described

    def describe(self) -> dict[str, Any]:
        """The defect in its case file's keys and units (optional keys only where not default)."""
        described: dict[str, Any] = {"shape": self.shape_name}
        for k in self.file_keys:
            value = getattr(self, k.attribute)
            if k.required or (value is not None and value != k.default):
                described[k.key] = value / k.to_si
        return described | self._describe_part()

    @abstractmethod
    def label(self) -> str:
        """A short line for listings and reports, in mm and deg (e.g. ``notch 0.2 x 0.1 mm at 20 deg``)."""

    def _part_label(self) -> str:
        """What ``label`` appends for a defect off the outer race (nothing on it)."""
        if self.part == "inner":
            return " on the inner race"
        if self.part == "ball":
            polar = math.degrees(self.polar_angle_rad)
            return f" on ball {self.ball_index}" + ("" if polar == 90.0 else f", polar {polar:.4g} deg")
        return ""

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

    def surface_radius_m(self, geometry: BearingGeometry) -> float:
        """R of the surface the defect sits on: R_o, R_i (the raceway contact circles) or the ball radius."""
        return {"outer": geometry.outer_raceway_radius_m, "inner": geometry.inner_raceway_radius_m,
                "ball": geometry.ball_radius_m}[self.part]

    def validate(self, geometry: BearingGeometry, field: str) -> None:
        """Refuse what this geometry cannot hold (file keys and units): the depth must stay
        below the part's wall (the outer ring's under its raceway, D_o / 2 - R_o; the inner
        ring's, R_i - bore / 2; the ball's radius); a ball defect names one of the Z balls and
        is placed by its polar angle, not an axial offset; shapes add their own limits."""
        wall_m, where = {
            "outer": (geometry.outer_wall_m, "below the outer ring's wall under the raceway"),
            "inner": (geometry.inner_raceway_radius_m - 0.5 * geometry.bore_diameter_m,
                      "below the inner ring's wall under the raceway"),
            "ball": (geometry.ball_radius_m, "below the ball's radius"),
        }[self.part]
        if self.depth_m >= wall_m:
            raise CaseError(
                f"{field}.depth_mm: {self.depth_m * 1e3:g} is outside the allowed range "
                f"(0, {wall_m * 1e3:g}) ({where})"
            )
        if self.part != "ball":
            return
        require_int(f"{field}.ball_index", self.ball_index, low=1, high=geometry.ball_count)
        if self.axial_offset_m != 0.0:
            raise CaseError(f"{field}.axial_offset_mm: {self.axial_offset_m * 1e3:g} is outside the allowed range "
                            "[0, 0] on a ball (a ball defect is placed by polar_angle_deg)")

    def _require_within_groove(self, geometry: BearingGeometry, field: str, key: str, extent_m: float) -> None:
        """Refuse an axial extent (key ``key``, m) that leaves its raceway's groove at this axial offset."""
        groove_m = geometry.inner_groove_half_width_m if self.part == "inner" else geometry.outer_groove_half_width_m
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
