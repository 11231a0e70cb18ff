"""Case files in TOML: millimetres, degrees and rpm at this edge, SI inside.

    name = "two-defects-20deg"
    base = "paper-6205"
    [[defects]]
    angle_deg = 0.0
    width_mm = 0.2
    depth_mm = 0.1
    [[defects]]     # shapes: cases.defects.SHAPES ("notch" when omitted)
    shape = "pit"
    angle_deg = 90.0
    diameter_mm = 0.1778
    depth_mm = 0.2794
    [geometry]      # optional overrides, e.g. outer_groove_ratio = 0.53
    [operating]     # optional overrides, e.g. shaft_speed_rpm = 1800
    [simulation]    # optional overrides, e.g. duration_s = 0.4
    [agreement]     # optional cross-check tolerances
    [housing]       # optional: pedestal, resonators and sensor (cases.housing); none by default
"""

from __future__ import annotations

import tomllib
from dataclasses import replace
from pathlib import Path
from typing import Any

from cases.agreement import AgreementTolerances
from cases.atomic_io import read_text_file
from cases.builtin import BUILTIN_CASES, builtin_case
from cases.case import Case
from cases.conditions import OPERATING_KEYS_TO_SI, SIMULATION_KEYS_TO_SI
from cases.defects import DefectShape, defect_from_file
from cases.errors import CaseError
from cases.geometry import GEOMETRY_KEYS_TO_SI
from cases.housing import housing_from_file
from cases.parameters import parameter_set
from cases.validation import require_number

OPERATING_FILE_KEYS = tuple(OPERATING_KEYS_TO_SI)
"""The keys of a case file's ``[operating]`` table (units in the names)."""
_TOP_KEYS = {"name", "base", "defects", "geometry", "operating", "simulation", "agreement", "housing"}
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


def _converted(section: str, given: dict[str, Any], keys: dict[str, tuple[str, float]]) -> dict[str, Any]:
    """The table's values converted to SI fields (``ball_count`` kept as the integer it is).

    Ranges are checked by the dataclasses, which word their messages in these same keys and units.
    """
    _refuse_unknown(section, given, keys)
    values: dict[str, Any] = {}
    for key, raw in given.items():
        attribute, factor = keys[key]
        field = f"{section}.{key}"
        if key in ("ball_count", "seed"):
            values[attribute] = raw  # integers, checked as such by the dataclasses
        else:
            values[attribute] = require_number(field, raw) * factor
    return values


def _defects(document: dict[str, Any]) -> tuple[DefectShape, ...]:
    raw = document.get("defects", [])
    if not isinstance(raw, list):
        raise CaseError(f"defects: expected an array of tables [[defects]], got {type(raw).__name__}")
    return tuple(defect_from_file(entry, f"defects[{index}]") for index, entry in enumerate(raw))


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
    geometry = replace(base.geometry, **_converted("geometry", geometry_table, GEOMETRY_KEYS_TO_SI))
    operating = replace(base.operating, **_converted("operating", _table(document, "operating"), OPERATING_KEYS_TO_SI))
    simulation = replace(base.simulation, **_converted("simulation", _table(document, "simulation"), SIMULATION_KEYS_TO_SI))
    agreement = _agreement(_table(document, "agreement"))
    housing = housing_from_file(document["housing"]) if "housing" in document else None  # none: no housing
    return Case(document["name"], geometry, operating, _defects(document), simulation, agreement, housing)


def read_toml(path: Path, kind: str = "case file") -> dict[str, Any]:
    """Parse a TOML file, refusing a missing or malformed one with a CaseError naming it."""
    text = read_text_file(path, kind)
    try:
        return tomllib.loads(text)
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
