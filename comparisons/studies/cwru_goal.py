"""Issue 18's goal measured on its own: the 6 o'clock CWRU cases with a housing through the models and their
recordings (``comparisons.studies.cwru_housing`` holds the goal and its table; ``run --cwru --housing cwru``
measures it with the whole job)."""

from __future__ import annotations

import dataclasses
from collections.abc import Callable, Sequence

from cases.builtin import builtin_case
from cases.housing import Housing, cwru_housing
from comparisons.runs.specs import ModelSpec
from comparisons.studies.cwru import cross_check_cwru
from comparisons.studies.cwru_housing import GOAL_CASES, GoalRow, goal_rows, with_housing


def measure_goal(specs: Sequence[ModelSpec] | None = None, housing: Housing | None = None,
                 names: Sequence[str] = GOAL_CASES, duration_s: float | None = None, workers: int | None = None,
                 progress: Callable[[int, int], None] | None = None) -> list[GoalRow]:
    """The goal's rows: the 6 o'clock cases (``names``) with ``housing`` (None: ``cwru_housing()``) through
    ``specs`` (None: every model) and their recordings (``cross_check_cwru``); ``duration_s`` shortens the
    runs (the start-up kept)."""
    cases = with_housing([builtin_case(name) for name in names], housing or cwru_housing())
    if duration_s is not None:
        cases = [dataclasses.replace(c, simulation=dataclasses.replace(c.simulation, duration_s=duration_s))
                 for c in cases]
    return goal_rows(cross_check_cwru(cases, specs, workers, progress).checks)
