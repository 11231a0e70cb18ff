"""Built-in cases: the paper's validation cases and its Section 4 series, no files needed."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from cases.case import Case
from cases.defects import Defect
from cases.errors import CaseError
from cases.parameters import paper_6205

WIDTH_M = 0.2e-3
DEPTH_M = 0.1e-3


@dataclass(frozen=True)
class BuiltinCase:
    """A named case, the paper series it belongs to, and what the paper says it shows.

    ``paper_main_order``: the order n whose line n f_o the paper calls the main component of the
    horizontal (x) spectrum, where it states one; None where it makes no spectral claim.
    """

    case: Case
    series: str
    paper_claim: str
    paper_main_order: int | None = None


def _case(name: str, angles_deg: Sequence[float], width_m: float = WIDTH_M) -> Case:
    base = paper_6205()
    defects = tuple(Defect(math.radians(a), width_m, DEPTH_M) for a in angles_deg)
    return Case(name, base.geometry, base.operating, defects, base.simulation)


def _build() -> dict[str, BuiltinCase]:
    entries: list[BuiltinCase] = [
        BuiltinCase(_case("healthy", ()), "validation", "Fig. 13: regular elliptical trajectories"),
        BuiltinCase(
            _case("single-defect", (0.0,)),
            "validation",
            "Fig. 14: one abrupt change in the horizontal velocity",
        ),
        BuiltinCase(
            _case("two-defects-20deg", (0.0, 20.0)),
            "validation",
            "Figs. 4, 7, 11: 2f_o is the main component (f_o, 3f_o weaker)",
            2,
        ),
        BuiltinCase(
            _case("three-defects-13.33deg", (0.0, 40.0 / 3.0, 80.0 / 3.0)),
            "validation",
            "Figs. 5, 8, 12: only 3f_o is detected",
            3,
        ),
    ]
    number_claims = {
        0: "Fig. 13: no defect, regular ellipse",
        1: "Fig. 14: one abrupt velocity change",
        2: "Fig. 15: two abrupt horizontal velocity changes",
        3: "Fig. 16: three abrupt horizontal velocity changes",
        4: "Fig. 17: four abrupt horizontal velocity changes",
        5: "Figs. 18-19: behaves like four defects; f_o is the main component, larger than with one",
    }
    for count, claim in number_claims.items():
        entries.append(
            BuiltinCase(
                _case(f"number-{count}", [10.0 * k for k in range(count)]),
                "defect-number",
                claim,
                1 if count == 5 else None,
            )
        )
    for first, second in [(0, 30), (-5, 25), (-10, 20), (-15, 15), (-20, 10), (-25, 5), (-30, 0)]:
        label = f"distribution-{'m' if first < 0 else ''}{abs(first)}-{second}"
        entries.append(
            BuiltinCase(
                _case(label, (float(first), float(second))),
                "distribution",
                "Figs. 20-24: horizontal trajectories hardly change; vertical abrupt changes go 1 -> 2 -> 1",
            )
        )
    interval_claims = {
        10: ("Figs. 25, 31: f_o is the main component", 1),
        20: ("Figs. 26, 31: 2f_o is the main component", 2),
        30: ("Figs. 27, 31: f_o is the main component", 1),
        40: ("Figs. 28, 31: like one defect; f_o is the main component", 1),
        90: ("Figs. 29, 31: f_o is the main component", 1),
        180: ("Figs. 30, 31: 2f_o is the main component", 2),
    }
    for interval, (claim, order) in interval_claims.items():
        entries.append(
            BuiltinCase(_case(f"interval-{interval}deg", (0.0, float(interval))), "interval", claim, order)
        )
    for width_tenths in range(1, 6):
        width_mm = width_tenths / 10.0
        entries.append(
            BuiltinCase(
                _case(f"width-{width_mm:.1f}mm", (0.0, 20.0), width_m=width_mm * 1e-3),
                "width",
                "Figs. 32-37: 2f_o is the main component and grows with the width",
                2,
            )
        )
    return {entry.case.name: entry for entry in entries}


BUILTIN_CASES: dict[str, BuiltinCase] = _build()
VALIDATION_CASES = ("two-defects-20deg", "three-defects-13.33deg")


def builtin_case(name: str) -> Case:
    """The built-in case called ``name``; a CaseError lists the known ones otherwise."""
    if name not in BUILTIN_CASES:
        raise CaseError(f"case: unknown built-in case {name!r}; allowed: {sorted(BUILTIN_CASES)}")
    return BUILTIN_CASES[name].case


def series_cases(series: str) -> list[Case]:
    """All built-in cases of one paper series, in the paper's order."""
    found = [entry.case for entry in BUILTIN_CASES.values() if entry.series == series]
    if not found:
        known = sorted({entry.series for entry in BUILTIN_CASES.values()})
        raise CaseError(f"series: unknown series {series!r}; allowed: {known}")
    return found
