"""Case files in TOML: millimetres, degrees and rpm at this edge, SI inside.

    name = "two-defects-20deg"
    base = "paper-6205"
    [[defects]]
    angle_deg = 0.0
    width_mm = 0.2
    depth_mm = 0.1
    [geometry]      # optional overrides, e.g. outer_groove_ratio = 0.53
    [operating]     # optional overrides, e.g. shaft_speed_rpm = 1800
    [simulation]    # optional overrides, e.g. duration_s = 0.4
    [agreement]     # optional cross-check tolerances
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import replace
from pathlib import Path
from typing import Any

from cases.agreement import AgreementTolerances
from cases.builtin import BUILTIN_CASES, builtin_case
from cases.case import Case
from cases.defects import Defect
from cases.errors import CaseError
from cases.parameters import parameter_set
from cases.validation import require_int, require_number, require_range

_RPM_TO_RAD_S = 2.0 * math.pi / 60.0

# TOML key -> (dataclass attribute, factor to SI, allowed range in the TOML key's own unit)
_GEOMETRY_KEYS: dict[str, tuple[str, float, tuple[float | None, float | None]]] = {
    "ball_diameter_mm": ("ball_diameter_m", 1e-3, (0.0, None)),
    "pitch_diameter_mm": ("pitch_diameter_m", 1e-3, (0.0, None)),
    "contact_angle_deg": ("contact_angle_rad", math.pi / 180.0, (0.0, 45.0)),
    "inner_groove_ratio": ("inner_groove_ratio", 1.0, (0.5, 1.0)),
    "outer_groove_ratio": ("outer_groove_ratio", 1.0, (0.5, 1.0)),
    "outer_ring_diameter_mm": ("outer_ring_diameter_m", 1e-3, (0.0, None)),
    "bore_diameter_mm": ("bore_diameter_m", 1e-3, (0.0, None)),
    "ring_width_mm": ("ring_width_m", 1e-3, (0.0, None)),
    "elastic_modulus_gpa": ("elastic_modulus_pa", 1e9, (0.0, None)),
    "poisson_ratio": ("poisson_ratio", 1.0, (0.0, 0.5)),
    "ball_density_kg_m3": ("ball_density_kg_m3", 1.0, (0.0, None)),
}
_OPERATING_KEYS: dict[str, tuple[str, float, tuple[float | None, float | None]]] = {
    "shaft_speed_rpm": ("shaft_speed_rad_s", _RPM_TO_RAD_S, (0.0, None)),
    "radial_load_n": ("radial_load_n", 1.0, (0.0, None)),
    "eccentric_load_n": ("eccentric_load_n", 1.0, (0.0, None)),
    "eccentricity_mm": ("eccentricity_m", 1e-3, (-0.1, 0.1)),
    "gravity_m_s2": ("gravity_m_s2", 1.0, (0.0, None)),
    "damping_n_s_m": ("damping_n_s_m", 1.0, (0.0, None)),
    "mass_kg": ("mass_kg", 1.0, (0.0, None)),
}
OPERATING_FILE_KEYS = tuple(_OPERATING_KEYS)
"""The keys of a case file's ``[operating]`` table (units in the names)."""
_SIMULATION_KEYS: dict[str, tuple[str, float, tuple[float | None, float | None]]] = {
    "duration_s": ("duration_s", 1.0, (0.0, 100.0)),
    "transient_s": ("transient_s", 1.0, (0.0, 100.0)),
    "sampling_rate_hz": ("sampling_rate_hz", 1.0, (1000.0, 1e7)),
    "first_ball_angle_deg": ("first_ball_angle_rad", math.pi / 180.0, (None, None)),
}
# Keys whose lower bound is exclusive (a zero would be meaningless).
_POSITIVE_KEYS = {
    "ball_diameter_mm", "pitch_diameter_mm", "outer_ring_diameter_mm", "bore_diameter_mm",
    "ring_width_mm", "elastic_modulus_gpa", "ball_density_kg_m3", "shaft_speed_rpm", "mass_kg",
    "duration_s", "inner_groove_ratio", "outer_groove_ratio", "poisson_ratio",
}
_DEFECT_KEYS = ("angle_deg", "width_mm", "depth_mm")
_TOP_KEYS = {"name", "base", "defects", "geometry", "operating", "simulation", "agreement"}
_AGREEMENT_KEYS = {
    "orders", "signature_tolerance", "peak_frequency_tolerance_hz",
    "require_same_dominant_order", "directions", "measured_slip_fraction",
}


def _table(document: dict[str, Any], key: str) -> dict[str, Any]:
    value = document.get(key, {})
    if not isinstance(value, dict):
        raise CaseError(f"{key}: expected a table [{key}], got {type(value).__name__}")
    return value


def _refuse_unknown(section: str, given: dict[str, Any], allowed: set[str] | dict[str, Any]) -> None:
    unknown = sorted(set(given) - set(allowed))
    if unknown:
        prefix = f"{section}." if section else ""
        raise CaseError(f"{prefix}{unknown[0]}: unknown key; allowed: {sorted(allowed)}")


def _converted(
    section: str, given: dict[str, Any], spec: dict[str, tuple[str, float, tuple[float | None, float | None]]]
) -> dict[str, float]:
    _refuse_unknown(section, given, spec)
    values: dict[str, float] = {}
    for key, raw in given.items():
        attribute, factor, (low, high) = spec[key]
        field = f"{section}.{key}"
        number = require_range(field, raw, low=low, high=high, low_inclusive=key not in _POSITIVE_KEYS)
        values[attribute] = number * factor
    return values


def _defects(document: dict[str, Any]) -> tuple[Defect, ...]:
    raw = document.get("defects", [])
    if not isinstance(raw, list):
        raise CaseError(f"defects: expected an array of tables [[defects]], got {type(raw).__name__}")
    defects = []
    for index, entry in enumerate(raw):
        field = f"defects[{index}]"
        if not isinstance(entry, dict):
            raise CaseError(f"{field}: expected a table with {list(_DEFECT_KEYS)}, got {entry!r}")
        _refuse_unknown(field, entry, set(_DEFECT_KEYS))
        missing = [key for key in _DEFECT_KEYS if key not in entry]
        if missing:
            raise CaseError(f"{field}.{missing[0]}: missing key (each defect needs {list(_DEFECT_KEYS)})")
        angle = require_number(f"{field}.angle_deg", entry["angle_deg"])
        width = require_range(f"{field}.width_mm", entry["width_mm"], low=0.0, low_inclusive=False)
        depth = require_range(f"{field}.depth_mm", entry["depth_mm"], low=0.0, low_inclusive=False)
        defects.append(Defect(math.radians(angle), width * 1e-3, depth * 1e-3))
    return tuple(defects)


def _agreement(given: dict[str, Any]) -> AgreementTolerances:
    _refuse_unknown("agreement", given, _AGREEMENT_KEYS)
    values = dict(given)
    for key in ("orders", "directions"):
        if key in values:
            if not isinstance(values[key], list):
                raise CaseError(f"agreement.{key}: expected a list, got {values[key]!r}")
            values[key] = tuple(values[key])
    for key in ("signature_tolerance", "peak_frequency_tolerance_hz", "measured_slip_fraction"):
        if key in values:
            values[key] = require_number(f"agreement.{key}", values[key])
    return AgreementTolerances(**values)


def case_from_mapping(document: dict[str, Any]) -> Case:
    """Build and validate a Case from a parsed TOML document (report units)."""
    _refuse_unknown("", document, _TOP_KEYS)
    for key in ("name", "base"):
        if key not in document:
            raise CaseError(f"{key}: missing key (a case file needs 'name' and 'base')")
        if not isinstance(document[key], str):
            raise CaseError(f"{key}: expected a string, got {document[key]!r}")
    base = parameter_set(document["base"])
    geometry_table = _table(document, "geometry")
    geometry_values = _converted("geometry", {k: v for k, v in geometry_table.items() if k != "ball_count"}, _GEOMETRY_KEYS)
    if "ball_count" in geometry_table:
        geometry_values["ball_count"] = require_int("geometry.ball_count", geometry_table["ball_count"], low=3, high=200)
    geometry = replace(base.geometry, **geometry_values)
    operating = replace(base.operating, **_converted("operating", _table(document, "operating"), _OPERATING_KEYS))
    simulation = replace(base.simulation, **_converted("simulation", _table(document, "simulation"), _SIMULATION_KEYS))
    agreement = _agreement(_table(document, "agreement"))
    return Case(document["name"], geometry, operating, _defects(document), simulation, agreement)


def read_toml(path: Path, kind: str = "case file") -> dict[str, Any]:
    """Parse a TOML file, refusing a missing or malformed one with a CaseError naming it."""
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise CaseError(f"{kind}: {path} does not exist") from None
    except (IsADirectoryError, PermissionError, UnicodeDecodeError) as error:
        raise CaseError(f"{kind}: {path} cannot be read as a TOML text file ({error.__class__.__name__})") from None
    except tomllib.TOMLDecodeError as error:
        raise CaseError(f"{kind}: {path} is not valid TOML ({error})") from None


def load_case_file(path: Path | str) -> Case:
    """Read and validate one TOML case file."""
    path = Path(path)
    document = read_toml(path)
    try:
        return case_from_mapping(document)
    except CaseError as error:
        raise CaseError(f"{path.name}: {error}") from None


def resolve_case(case_or_file: str) -> Case:
    """A built-in case by name, or a TOML file by path."""
    if case_or_file in BUILTIN_CASES:
        return builtin_case(case_or_file)
    if case_or_file.endswith(".toml") or Path(case_or_file).exists():
        return load_case_file(case_or_file)
    return builtin_case(case_or_file)
