"""The CWRU cases with a housing, and issue 18's goal against the recordings at 6 o'clock.

``bearing-xcheck run --cwru --housing cwru`` (or ``--housing FILE``, a TOML file with a ``[housing]``
table such as ``housing-fit`` writes; ``none``, the default, keeps the cases as built) runs every CWRU
case with that housing: the models are then set against each recording on their ``sensor`` channel
(``comparisons.agreement.sources.recording_channel``). The built-in cases stay without one, so that every
figure quoted for them keeps its meaning; the housing is the comparison's choice, named in its report.

Goal (issue 18): with the housing identified on the healthy ``normal_0_97.mat`` (``cases.housing.cwru_housing``;
no faulty recording is used in the fit), the envelope signature difference to the recording at 6 o'clock
(``cwru-or007-6``, ``cwru-or021-6``) at most 0.25 per line, for every model: :func:`goal_rows` of the checks,
tabled in the cwru report (``add_goal_section``); ``comparisons.studies.cwru_goal`` runs it on its own.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from cases.case import Case
from cases.errors import CaseError
from cases.housing import Housing, cwru_housing, housing_from_file
from cases.toml_io import read_toml
from comparisons.agreement.crosscheck import CrossCheck
from comparisons.reports.bundle import Bundle
from comparisons.reports.envelope_shape import signature_differences

HOUSING_CHOICES = ("none", "cwru")
"""``--housing`` besides a file: no housing (the cases as built) or ``cases.housing.cwru_housing``."""
GOAL_CASES = ("cwru-or007-6", "cwru-or021-6")
GOAL_PER_LINE = 0.25
"""Issue 18's goal: |model - recording| of each normalised envelope line at 6 o'clock."""


def housing_option(text: str) -> Housing | None:
    """``none``, ``cwru`` or the path of a TOML file holding a ``[housing]`` table; CaseError naming it otherwise."""
    if text == "none":
        return None
    if text == "cwru":
        return cwru_housing()
    path = Path(text)
    if not path.exists():
        raise CaseError(f"--housing: {text!r} is neither one of {list(HOUSING_CHOICES)} nor an existing file")
    document = read_toml(path, "housing file")
    if "housing" not in document:
        raise CaseError(f"--housing: {path} has no [housing] table (bearing-xcheck housing-fit writes one)")
    try:
        return housing_from_file(document["housing"])
    except CaseError as error:
        raise CaseError(f"--housing {path.name}: {error}") from None


def with_housing(cases: Sequence[Case], housing: Housing | None) -> list[Case]:
    """The cases with ``housing`` in place of theirs (None: the cases unchanged)."""
    return list(cases) if housing is None else [dataclasses.replace(case, housing=housing) for case in cases]


@dataclass(frozen=True)
class GoalRow:
    """One model at one case: per line |normalised envelope line - the recording's|, on ``channel``."""

    case: str
    model: str
    channel: str
    per_line: tuple[float, ...]

    @property
    def largest(self) -> float:
        return max(self.per_line)

    @property
    def met(self) -> bool:
        return self.largest <= GOAL_PER_LINE


def goal_rows(checks: Sequence[CrossCheck]) -> list[GoalRow]:
    """:class:`GoalRow` of every model in every check run with its recording."""
    return [GoalRow(check.case.name, model, str(check.envelope_channel), tuple(values))
            for check in checks if check.envelope for model, values in signature_differences(check).items()]


def goal_table(rows: Sequence[GoalRow]) -> tuple[list[str], list[list[str]]]:
    """Header and rows: per case and model the lines' differences, the largest, and the goal's verdict."""
    header = ["case", "model", "channel", "per line", "largest", f"goal <= {GOAL_PER_LINE:g}"]
    body = [[r.case, r.model, r.channel, ", ".join(f"{v:.3f}" for v in r.per_line), f"{r.largest:.3f}",
             "met" if r.met else f"missed by {r.largest - GOAL_PER_LINE:.3f}"] for r in rows]
    return header, body


def add_goal_section(bundle: Bundle, checks: Sequence[CrossCheck]) -> None:
    """The goal's table for the checks of the 6 o'clock cases (and their ``-axial`` twins) in ``bundle``."""
    rows = goal_rows([check for check in checks if check.case.name.startswith(GOAL_CASES)])
    if rows:
        bundle.document.heading(f"Issue 18's goal: envelope signature within {GOAL_PER_LINE:g} of the recording's "
                                "per line at 6 o'clock", 3)
        bundle.document.table(*goal_table(rows))
