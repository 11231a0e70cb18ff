"""Defects of the outer race, the inner race and the balls: the shapes, their case-file keys,
checks and geometry, in one place.

API (SI inside, frame of ``cases``: θ from +x, positive with the cage; z the bearing axis, z = 0
the groove's centre plane; mm and deg only at the file edge and in ``describe``/``label``):

- ``DefectShape`` (``cases.defect_shape``), the base of every shape. Every shape has
  ``angle_rad`` (θ_s), ``depth_m`` (d', radial), ``axial_offset_m`` (z_s) and ``angle_deg``;
  ``shape_name`` (the file's ``shape``), ``file_keys`` (its TOML keys: key, field, factor
  to SI, range in the key's unit) and ``along_key`` (the key of its extent along the raceway).
  Geometry, R the raceway radius (R_o = ``geometry.outer_raceway_radius_m``):
    ``half_width_m``                   largest half-extent along the raceway (b_c; a pit's radius)
    ``path_half_width_m(z_m=0.0)``     half-extent along the raceway at axial position z
                                       (0 where the defect does not reach z; z = 0 is the ball path)
    ``half_span_rad(R, z_m=None)``     ΔΦ/2 = arcsin(b / R), eqs 6 (R_o) / 18 (R_i); b = half_width_m,
                                       or path_half_width_m(z_m) when z_m is given
    ``edges_rad(R, z_m=None)``         (entry, exit) = θ_s ∓ ΔΦ/2, θ_s wrapped into [-π, π]
    ``axial_extent_m``                 (z_low, z_high), or None for a through-width notch
    ``is_through``                     True for the paper's notch (across the whole raceway)
    ``covers(t_m, z_m)``               footprint test, t = R sin(θ - θ_s) along the raceway
    ``depth_at(angle_rad, z_m, R)``    radial depth below the healthy surface (m, arrays
                                       broadcast): d' inside the footprint, 0 outside
  Edges of the file: ``Shape.from_file(entry, field)`` builds one from a ``[[defects]]`` table;
  ``validate(geometry, field)`` applies the limits the bearing sets; ``describe()`` gives the
  defect in its file keys and units (dict, with ``shape``), ``label()`` one line of text.
- ``Notch(angle_rad, width_m, depth_m, axial_width_m=None, axial_offset_m=0.0)``
  (``cases.notch``): ``shape = "notch"``, the default. ``axial_width_m`` None: through the raceway
  width (the paper's notch); else a partial-width notch. ``Defect`` is the same class (the
  name every existing call site uses).
- ``Pit(angle_rad, diameter_m, depth_m, axial_offset_m=0.0)`` (``cases.pit``): ``shape = "pit"``,
  round and flat-bottomed, its axis the radial line through its centre (the raceway normal
  there for a centred pit); ``radius_m``.
- ``SHAPES``: shape name -> class, used by the TOML reader; ``defect_from_file(entry, field)``
  reads any shape; a new shape is one class plus one entry here.
- ``validate_defects(defects, geometry)``: every shape's own limits plus no two defects sharing
  or overlapping their angular extents on R_o (any shapes, at their widest; angles wrap).
- ``PARTS`` ("outer", "inner", "ball"): every shape has ``part`` ("outer" by default: a file or
  call without it is what it was), ``ball_index`` (j = 1..Z, ball defects) and ``polar_angle_rad``
  (φ on the ball, default 90 deg); frames in ``cases.defect_shape``; ``surface_radius_m(geometry)``
  is the R of its part. ``require_parts(defects, supported, model)``: refuse a defect on a part a
  model does not carry, naming ``defects[i].part`` (``ModelEntry.supported_parts`` applies it).
- ``require_through(defects, model, remedy)``: refuse, naming the defect's key, any defect that is
  not a through-width notch, for models that have no axial dimension to put it on.
- ``span_rad(defect, R)`` = ΔΦ = 2 arcsin(b_c / R); ``wrap_angle_rad``.

Case-file keys: notch ``angle_deg, width_mm, depth_mm`` [+ ``axial_width_mm``, ``axial_offset_mm``];
pit ``shape = "pit", angle_deg, diameter_mm, depth_mm`` [+ ``axial_offset_mm``]; either shape
[+ ``part = "inner"``], a pit [+ ``part = "ball", ball_index`` (+ ``polar_angle_deg``)]. Messages name
``defects[i].<key>`` with the value and the allowed range in the key's unit.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from cases.defect_shape import PARTS, DefectShape, FileKey, wrap_angle_rad
from cases.errors import CaseError
from cases.geometry import BearingGeometry
from cases.notch import Notch
from cases.pit import Pit

Defect = Notch
"""The paper's notch under the name the call sites use: ``Defect(angle_rad, width_m, depth_m)``."""

SHAPES: dict[str, type[DefectShape]] = {shape.shape_name: shape for shape in (Notch, Pit)}
"""Every defect shape by its case-file name (``shape = "..."``; "notch" when omitted)."""

DEFAULT_SHAPE = "notch"
_PART_NAMES = {"outer": "outer-race", "inner": "inner-race", "ball": "ball"}

__all__ = [
    "DEFAULT_SHAPE", "Defect", "DefectShape", "FileKey", "Notch", "PARTS", "Pit", "SHAPES",
    "defect_from_file", "require_parts", "require_through", "span_rad", "validate_defects", "wrap_angle_rad",
]


def span_rad(defect: DefectShape, raceway_radius_m: float) -> float:
    """ΔΦ_s = 2 arcsin(b_c / R), Li et al. eq. (6) (R = R_o) or eq. (18) (R = R_i)."""
    return 2.0 * defect.half_span_rad(raceway_radius_m)


def defect_from_file(entry: Mapping[str, Any], field: str) -> DefectShape:
    """One ``[[defects]]`` table (file units) as its shape, refused with one line naming the key."""
    if not isinstance(entry, Mapping):
        raise CaseError(f"{field}: expected a table (angle_deg, width_mm, depth_mm, ...), got {entry!r}")
    name = entry.get("shape", DEFAULT_SHAPE)
    if not isinstance(name, str) or name not in SHAPES:
        raise CaseError(f"{field}.shape: {name!r} is not a defect shape; allowed: {sorted(SHAPES)}")
    return SHAPES[name].from_file(entry, field)


def _separation_rad(a: DefectShape, b: DefectShape) -> float:
    """Angle between two defects' centres on their part: along the raceway, or the great-circle
    angle between two centres (ψ, φ) on the same ball."""
    if a.part != "ball":
        return abs(wrap_angle_rad(a.angle_rad - b.angle_rad))
    cosine = (math.cos(a.polar_angle_rad) * math.cos(b.polar_angle_rad)
              + math.sin(a.polar_angle_rad) * math.sin(b.polar_angle_rad) * math.cos(a.angle_rad - b.angle_rad))
    return math.acos(min(1.0, max(-1.0, cosine)))


def validate_defects(defects: Sequence[DefectShape], geometry: BearingGeometry) -> None:
    """Refuse defects that this geometry cannot hold, naming the defect's key and the limit.

    Each shape checks its own limits (extent below the ball diameter, depth below its part's wall,
    a partial defect inside its raceway's groove, a ball defect on one of the Z balls); no two
    defects on the same part (the same ball, for ball defects) may share or overlap an angular
    extent on its surface (R_o, R_i, the ball radius), whatever their axial positions (every
    model sees the defects in angle order; angles wrap: -5 deg and 355 deg are the same place).
    """
    for index, defect in enumerate(defects):
        if not isinstance(defect, DefectShape):
            raise CaseError(f"defects[{index}]: expected a defect shape ({sorted(SHAPES)}), got {defect!r}")
        defect.validate(geometry, f"defects[{index}]")
    for first in range(len(defects)):
        for second in range(first + 1, len(defects)):
            a, b = defects[first], defects[second]
            if (a.part, a.ball_index) != (b.part, b.ball_index):
                continue
            radius_m = a.surface_radius_m(geometry)
            separation = _separation_rad(a, b)
            if separation < 1e-9:
                raise CaseError(
                    f"defects[{second}].angle_deg: {b.angle_deg:g} is the same place as "
                    f"defects[{first}].angle_deg = {a.angle_deg:g} (angles wrap modulo 360)"
                )
            needed = a.half_span_rad(radius_m) + b.half_span_rad(radius_m)
            if separation <= needed:
                raise CaseError(
                    f"defects[{second}].angle_deg: {b.angle_deg:g} overlaps defects[{first}] "
                    f"(angle_deg = {a.angle_deg:g}): the centres are {math.degrees(separation):.4g} deg "
                    f"apart, the two need more than {math.degrees(needed):.4g} deg"
                )


def require_parts(defects: Sequence[DefectShape], supported: Sequence[str], model: str) -> None:
    """Refuse, one line naming its key, a defect on a part ``model`` does not carry (yet), e.g.
    ``defects[0].part: 'inner' is outside the allowed values ['outer'] of the lumped model``."""
    for index, defect in enumerate(defects):
        if defect.part not in supported:
            raise CaseError(f"defects[{index}].part: {defect.part!r} is outside the allowed values {list(supported)} "
                            f"of the {model} model (it does not carry {_PART_NAMES[defect.part]} defects yet)")


def require_through(defects: Sequence[DefectShape], model: str, remedy: str) -> None:
    """Refuse any defect that is not a through-width notch, one line naming its key, e.g.
    ``defects[1].shape: 'pit' is not a through-width notch; the planar outer raceway ... (remedy)``."""
    for index, defect in enumerate(defects):
        if not defect.is_through:
            key = "axial_width_mm" if isinstance(defect, Notch) else "shape"
            value = f"{defect.axial_width_m * 1e3:g}" if isinstance(defect, Notch) else repr(defect.shape_name)
            raise CaseError(
                f"defects[{index}].{key}: {value} is not a through-width notch; {model} represents "
                f"through-width notches only ({remedy})"
            )
