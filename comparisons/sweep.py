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
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

from cases.case import Case
from cases.defects import Defect
from cases.errors import CaseError
from cases.toml_io import case_from_mapping, read_toml
from cases.validation import require_number


def _defect_angles(case: Case, value: Any) -> Case:
    if not isinstance(value, list) or not case.defects:
        raise CaseError("sweep.defect_angles_deg: each value is a list of angles, and the base needs one defect")
    template = case.defects[0]
    angles = [math.radians(require_number("sweep.defect_angles_deg", a)) for a in value]
    return case.with_defects(tuple(Defect(a, template.width_m, template.depth_m) for a in angles))


def _all_defects(field: str, attribute: str) -> Callable[[Case, Any], Case]:
    def apply(case: Case, value: Any) -> Case:
        size_m = require_number(f"sweep.{field}", value) * 1e-3
        return case.with_defects(tuple(replace(d, **{attribute: size_m}) for d in case.defects))

    return apply


def _operating(field: str, attribute: str, factor: float) -> Callable[[Case, Any], Case]:
    def apply(case: Case, value: Any) -> Case:
        return replace(case, operating=replace(case.operating, **{attribute: require_number(f"sweep.{field}", value) * factor}))

    return apply


SWEEP_PARAMETERS: dict[str, Callable[[Case, Any], Case]] = {
    "defect_angles_deg": _defect_angles,
    "width_mm": _all_defects("width_mm", "width_m"),
    "depth_mm": _all_defects("depth_mm", "depth_m"),
    "radial_load_n": _operating("radial_load_n", "radial_load_n", 1.0),
    "shaft_speed_rpm": _operating("shaft_speed_rpm", "shaft_speed_rad_s", 2.0 * math.pi / 60.0),
    "eccentricity_mm": _operating("eccentricity_mm", "eccentricity_m", 1e-3),
    "damping_n_s_m": _operating("damping_n_s_m", "damping_n_s_m", 1.0),
}


def _label(value: Any) -> str:
    return "/".join(f"{v:g}" for v in value) if isinstance(value, list) else f"{value:g}"


def sweep_cases(base: Case, grid: list[tuple[str, list[Any]]]) -> list[Case]:
    """Every combination of the grid's values applied to ``base``, named after them."""
    for parameter, values in grid:
        if parameter not in SWEEP_PARAMETERS:
            raise CaseError(f"sweep.parameter: unknown parameter {parameter!r}; allowed: {sorted(SWEEP_PARAMETERS)}")
        if not isinstance(values, list) or not values:
            raise CaseError(f"sweep.values: {parameter} needs a non-empty list of values, got {values!r}")
    cases = []
    for combination in itertools.product(*(values for _, values in grid)):
        case = base
        for (parameter, _), value in zip(grid, combination):
            case = SWEEP_PARAMETERS[parameter](case, value)
        label = ",".join(f"{parameter}={_label(value)}" for (parameter, _), value in zip(grid, combination))
        cases.append(replace(case, name=f"{base.name}[{label}]"))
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
        return sweep_cases(case_from_mapping(document), grid)
    except CaseError as error:
        raise CaseError(f"{path.name}: {error}") from None
