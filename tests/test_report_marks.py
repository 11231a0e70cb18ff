"""The report's lines tables mark the cells of failing metrics (acceleration and envelope alike)."""

import dataclasses

from cases import builtin_case
from comparisons.agreement.crosscheck import evaluate
from comparisons.reports.crosscheck_report import _lines_table
from lumped import simulate


def short(name):
    case = builtin_case(name)
    return dataclasses.replace(case, name="two-defects-20deg",
                               simulation=dataclasses.replace(case.simulation, duration_s=0.3))


def test_a_source_with_another_dominant_order_has_its_cells_marked():
    case = short("two-defects-20deg")
    # the second source is the one-notch bearing: its dominant order along x is not the 2-notch 2 f_o
    check = evaluate(case, {"lumped": simulate(case), "one-notch": simulate(short("single-defect"))})
    failing = [m for m in check.metrics if m.passed is False and m.direction == "x" and m.source == "one-notch"]
    assert failing, "the one-notch source must fail against the 2-notch reference"
    header, rows, marked = _lines_table(check, check.processed, "x", envelope=False)
    assert marked and all(row == 1 for row, _ in marked)  # only the failing source's row
    assert (1, len(header) - 1) in marked or any(0 < column < len(header) - 1 for _, column in marked)
