"""A pytest helper: put the cross-fidelity check into your own test suite.

    from comparisons.testing import assert_agreement

    def test_my_bearing_models_agree():
        assert_agreement("my-case.toml")
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from cases.case import Case
from cases.toml_io import resolve_case
from comparisons.agreement.baseline import drift_metrics, read_baseline
from comparisons.agreement.crosscheck import CrossCheck, run_cross_checks
from comparisons.agreement.metrics import MetricResult
from comparisons.runs.specs import ModelSpec, default_specs


def assert_agreement(
    case: Case | str,
    specs: Sequence[ModelSpec] | None = None,
    baseline: Path | str | None = None,
) -> CrossCheck:
    """Run ``case`` through the models and raise AssertionError naming every failing metric.

    ``case`` is a Case, a built-in name or a TOML path; ``specs`` defaults to every installed
    model; ``baseline`` adds the drift check against a baseline file.
    """
    resolved = resolve_case(case) if isinstance(case, str) else case
    check = run_cross_checks([resolved], list(specs or default_specs()), workers=1)[0]
    failures: list[MetricResult] = [m for m in check.metrics if m.passed is False]
    if baseline is not None:
        failures += [m for m in drift_metrics([check], read_baseline(Path(baseline))) if m.passed is False]
    if failures:
        raise AssertionError("cross-fidelity disagreement:\n" + "\n".join(m.describe() for m in failures))
    return check
