"""Sweeps: a TOML case file with ``[[sweep]]`` grids over defect angles, widths, loads, speeds.

    name = "load-sweep"
    base = "paper-6205"
    [[defects]]
    angle_deg = 0.0
    width_mm = 0.2
    depth_mm = 0.1
    [[sweep]]
    parameter = "radial_load_n"
    values = [50, 100, 200]
    [[sweep]]
    parameter = "width_mm"
    values = [0.1, 0.2, 0.3]

The grid is the Cartesian product of all ``[[sweep]]`` tables (9 cases above).

``width_mm`` sets every defect's extent along the raceway, in the key its shape names it by
(``along_key`` of ``cases.defects.SHAPES``: a notch's ``width_mm``, a pit's ``diameter_mm``);
``depth_mm`` every defect's depth.
"""

from __future__ import annotations

import copy
import itertools
from collections.abc import Callable, Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

from cases.case import Case
from cases.defects import DEFAULT_SHAPE, SHAPES
from cases.errors import CaseError
from cases.toml_io import OPERATING_FILE_KEYS, case_from_mapping, read_toml


def _defect_angles(document: dict[str, Any], value: Any) -> None:
    defects = document.get("defects")
    if not isinstance(value, list) or not isinstance(defects, list) or not defects or not isinstance(defects[0], dict):
        raise CaseError("sweep.defect_angles_deg: each value is a list of angles, and the base needs one defect")
    template = defects[0]
    document["defects"] = [{**template, "angle_deg": angle} for angle in value]


def _every_defect(key: str) -> Callable[[dict[str, Any], Any], None]:
    def apply(document: dict[str, Any], value: Any) -> None:
        for defect in document.get("defects", []):
            if isinstance(defect, dict):
                defect[key] = value

    return apply


def _every_defect_along(document: dict[str, Any], value: Any) -> None:
    """Each defect's extent along the raceway, in its shape's own key (``along_key``); a table
    whose shape is unknown keeps ``width_mm`` and is refused by the reader, naming its shape."""
    for defect in document.get("defects", []):
        if isinstance(defect, dict):
            name = defect.get("shape", DEFAULT_SHAPE)
            shape = SHAPES.get(name) if isinstance(name, str) else None
            defect[shape.along_key if shape is not None else "width_mm"] = value


def _operating(key: str) -> Callable[[dict[str, Any], Any], None]:
    def apply(document: dict[str, Any], value: Any) -> None:
        table = document.setdefault("operating", {})
        if isinstance(table, dict):
            table[key] = value

    return apply


SWEEP_PARAMETERS: dict[str, Callable[[dict[str, Any], Any], None]] = {
    "defect_angles_deg": _defect_angles,
    "width_mm": _every_defect_along,
    "depth_mm": _every_defect("depth_mm"),
    **{key: _operating(key) for key in OPERATING_FILE_KEYS},
}
"""What a ``[[sweep]]`` table may vary: each sets the case file's own key (file units), so a bad
value is refused exactly as in a case file, naming that key."""


def _label(value: Any) -> str:
    if isinstance(value, list):
        return "/".join(_label(v) for v in value)
    return f"{value:g}" if isinstance(value, (int, float)) and not isinstance(value, bool) else repr(value)


def sweep_cases(document: Mapping[str, Any], grid: list[tuple[str, list[Any]]]) -> list[Case]:
    """Every combination of the grid's values set in the case-file ``document`` (millimetres,
    degrees, rpm as in a case file), each validated and named after its values."""
    for parameter, values in grid:
        if parameter not in SWEEP_PARAMETERS:
            raise CaseError(f"sweep.parameter: unknown parameter {parameter!r}; allowed: {sorted(SWEEP_PARAMETERS)}")
        if not isinstance(values, list) or not values:
            raise CaseError(f"sweep.values: {parameter} needs a non-empty list of values, got {values!r}")
    cases = []
    for combination in itertools.product(*(values for _, values in grid)):
        changed = copy.deepcopy(dict(document))
        for (parameter, _), value in zip(grid, combination):
            SWEEP_PARAMETERS[parameter](changed, value)
        label = ",".join(f"{parameter}={_label(value)}" for (parameter, _), value in zip(grid, combination))
        try:
            case = case_from_mapping(changed)
        except CaseError as error:
            raise CaseError(f"sweep [{label}]: {error}") from None
        cases.append(replace(case, name=f"{case.name}[{label}]"))
    return cases


def load_sweep_file(path: Path | str) -> list[Case]:
    """The cases of a sweep file (a case file with ``[[sweep]]`` tables), each validated."""
    path = Path(path)
    document = read_toml(path, "sweep file")
    tables = document.pop("sweep", [])
    if not isinstance(tables, list) or not tables:
        raise CaseError(f"{path.name}: sweep: needs at least one [[sweep]] table with 'parameter' and 'values'")
    grid = []
    for index, table in enumerate(tables):
        if not isinstance(table, dict):
            raise CaseError(f"{path.name}: sweep[{index}]: expected a [[sweep]] table, got {table!r}")
        unknown = sorted(set(table) - {"parameter", "values"})
        if unknown or "parameter" not in table or "values" not in table:
            raise CaseError(f"{path.name}: sweep[{index}]: expected exactly the keys 'parameter' and 'values'")
        grid.append((table["parameter"], table["values"]))
    try:
        case_from_mapping(document)  # the base itself must be a valid case
        return sweep_cases(document, grid)
    except CaseError as error:
        raise CaseError(f"{path.name}: {error}") from None
