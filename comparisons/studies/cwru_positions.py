"""The envelope f_o line at every clock position of the 0.007 in pit, per model, beside the
recordings', and issue 17's goal verdict on it.

Per source (model or recording) and case set (radial only; the identified load state of
``cases.builtin.CWRU_LOAD_STATE``): the f_o envelope line at 6, 3 and 12 o'clock along x (the
load line) and direction-blind (sqrt(x² + y²), ``comparisons.studies.load_identification``; the
recording has x only), the ratios @3/@6 and @12/@6 of the direction-blind line, the order, and
the largest offset of the source's f_o from the recording's over the set's cases (%).

Goal (issue 17): a line at 3 and at 12 o'clock (each at least ``NO_LINE_FRACTION`` of the
largest), the recordings' strict order 6 > 3 > 12, both ratios within ``GOAL_RATIO_FACTOR`` of the
recordings' and every f_o within ``GOAL_F_O_PERCENT`` of the recording's.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from comparisons.agreement.crosscheck import CrossCheck

NO_LINE_FRACTION = 0.01
"""An f_o line below 1 % of the largest of the three positions shows no defect: the lumped model's
lines at 90 and 180 deg are about 1e-6 of its 0 deg line, the level of its healthy bearing (its
load zone ends at ±90 deg); the recordings' smallest is 20 % of their largest."""
TIE_FRACTION = 0.01  # two f_o lines within 1 % of the larger count as equal (no order between them)
GOAL_RATIO_FACTOR = 2.0
GOAL_F_O_PERCENT = 0.05
HOURS = (6, 3, 12)


def order_text(values: dict[int, float]) -> str:
    """``"6 > 3 > 12"`` (o'clock, highest f_o line first); ``=`` joins lines within TIE_FRACTION of
    each other, and every line below NO_LINE_FRACTION of the largest counts as no line (all equal)."""
    largest = max(values.values())
    shown = {hour: (v if v >= NO_LINE_FRACTION * largest else 0.0) for hour, v in values.items()}
    ranked = sorted(shown, key=shown.get, reverse=True)
    text = str(ranked[0])
    for previous, current in zip(ranked, ranked[1:]):
        tie = shown[previous] - shown[current] <= TIE_FRACTION * shown[previous]
        text += (" = " if tie else " > ") + str(current)
    return text


@dataclass(frozen=True)
class PositionRow:
    """One source on one case set: f_o lines (m/s²) by clock hour along x and direction-blind, the
    ratios (@3/@6, @12/@6) direction-blind and along x, the recordings', its (direction-blind)
    order, its f_o offsets from the recordings' by case (%), and each part of the goal."""

    case_set: str
    source: str
    along_x: dict[int, float]
    direction_blind: dict[int, float]
    ratios: tuple[float, float]
    ratios_along_x: tuple[float, float]
    measured_ratios: tuple[float, float]
    order: str
    f_o_offset_percent: dict[str, float]
    lines_at_3_and_12: bool
    measured_order: bool
    ratios_within_factor: bool
    f_o_within: bool

    @property
    def goal(self) -> bool:
        return self.lines_at_3_and_12 and self.measured_order and self.ratios_within_factor and self.f_o_within


def position_rows(checks: Sequence[CrossCheck], case_set: str, positions: dict[int, str],
                  f_o_cases: Sequence[str]) -> list[PositionRow]:
    """Rows of every source present at all three ``positions`` (clock hour -> case name) of the
    checks; f_o offsets over ``f_o_cases``. Empty if a position is missing."""
    by_case = {check.case.name: {s.name: s for s in check.envelope} for check in checks}
    if not all(name in by_case for name in positions.values()):
        return []
    sources = [s for s in by_case[positions[6]] if all(s in by_case[positions[h]] for h in HOURS)]
    if "measured" not in sources:
        return []

    def line(hour: int, source: str, blind: bool) -> float:
        lines = by_case[positions[hour]][source].lines
        x = float(lines["x"].amplitudes[0])
        return math.hypot(x, float(lines["y"].amplitudes[0])) if blind and "y" in lines else x

    def ratios(source: str, blind: bool = True) -> tuple[float, float]:
        return line(3, source, blind) / line(6, source, blind), line(12, source, blind) / line(6, source, blind)

    measured = ratios("measured")
    measured_order = order_text({h: line(h, "measured", True) for h in HOURS})
    rows = []
    for source in sources:
        blind = {h: line(h, source, True) for h in HOURS}
        own = ratios(source)
        offsets = {}
        for name in f_o_cases:
            if name in by_case and source in by_case[name]:
                f_o, recorded = (by_case[name][s].fundamental_hz["x"] for s in (source, "measured"))
                offsets[name] = 100.0 * (f_o / recorded - 1.0)
        order = order_text(blind)
        largest = max(blind.values())
        rows.append(PositionRow(
            case_set, source, {h: line(h, source, False) for h in HOURS}, blind, own, ratios(source, False), measured,
            order, offsets,
            lines_at_3_and_12=all(blind[h] >= NO_LINE_FRACTION * largest for h in (3, 12)),
            measured_order="=" not in order and order == measured_order,
            ratios_within_factor=all(1.0 / GOAL_RATIO_FACTOR <= o / m <= GOAL_RATIO_FACTOR for o, m in zip(own, measured)),
            f_o_within=all(abs(v) <= GOAL_F_O_PERCENT for v in offsets.values()),
        ))
    return rows


POSITION_HEADER = ["case set", "source", *[f"{h} o'clock x / blind (m/s²)" for h in HOURS], "@3/@6 blind (x)",
                   "@12/@6 blind (x)",
                   "recordings @3/@6, @12/@6", "order (o'clock)", "largest |f_o - recording's| (%)", "goal"]


def position_table(rows: Sequence[PositionRow]) -> list[list[str]]:
    """The rows of the clock-position table (``POSITION_HEADER``); the goal column names each part missed."""
    table = []
    for row in rows:
        missed = [text for ok, text in ((row.lines_at_3_and_12, "no line at 3 or 12"), (row.measured_order, "order"),
                                        (row.ratios_within_factor, "ratios beyond 2 x"),
                                        (row.f_o_within, f"f_o beyond {GOAL_F_O_PERCENT:g} %")) if not ok]
        offset = max((abs(v) for v in row.f_o_offset_percent.values()), default=0.0)
        table.append([row.case_set, row.source, *[f"{row.along_x[h]:.3g} / {row.direction_blind[h]:.3g}" for h in HOURS],
                      *[f"{b:.3f} ({x:.3f})" for b, x in zip(row.ratios, row.ratios_along_x)],
                      f"{row.measured_ratios[0]:.3f}, {row.measured_ratios[1]:.3f}", row.order,
                      "" if row.source == "measured" else f"{offset:.3f}",
                      "" if row.source == "measured" else ("reached" if row.goal else "missed: " + ", ".join(missed))])
    return table
