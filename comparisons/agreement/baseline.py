"""Regression baseline: the lines each source gave once, and the drift of a new run from them."""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from cases.atomic_io import read_text_file, write_text_atomic
from cases.errors import CaseError
from cases.validation import require_range
from comparisons.agreement.crosscheck import CrossCheck
from comparisons.agreement.metrics import MetricResult

BASELINE_VERSION = 1
DEFAULT_DRIFT_TOLERANCE = 0.02  # of the largest line of that source and direction


def baseline_document(checks: Sequence[CrossCheck], drift_tolerance: float = DEFAULT_DRIFT_TOLERANCE) -> dict[str, Any]:
    """The lines of every case, source and direction, as a baseline file holds them."""
    return {
        "version": BASELINE_VERSION,
        "drift_tolerance": drift_tolerance,
        "cases": {
            check.case.name: {
                source.name: {
                    direction: {"orders": list(lines.orders), "amplitude_m_s2": [float(a) for a in lines.amplitudes]}
                    for direction, lines in source.lines.items()
                }
                for source in check.processed
            }
            for check in checks
        },
    }


def write_baseline(path: Path, checks: Sequence[CrossCheck]) -> Path:
    """Write (or replace) the baseline file atomically."""
    return write_text_atomic(path, json.dumps(baseline_document(checks), indent=2) + "\n")


def read_baseline(path: Path) -> dict[str, Any]:
    """Read a baseline file, refusing a missing or foreign one with a clear message."""
    if not Path(path).exists():
        raise CaseError(f"baseline: {path} does not exist (write one with --update-baseline)")
    text = read_text_file(path, "baseline")
    try:
        document = json.loads(text)
    except json.JSONDecodeError as error:
        raise CaseError(f"baseline: {path} is not valid JSON ({error})") from None
    if not isinstance(document, dict) or document.get("version") != BASELINE_VERSION:
        raise CaseError(f"baseline: {path} is not a version-{BASELINE_VERSION} baseline of bearing-xcheck")
    if not isinstance(document.get("cases"), dict):
        raise CaseError(f"baseline.cases: {path} has no table of cases")
    require_range("baseline.drift_tolerance", document.get("drift_tolerance", DEFAULT_DRIFT_TOLERANCE), low=0.0, high=1.0)
    return document


def drift_metrics(checks: Sequence[CrossCheck], baseline: dict[str, Any]) -> list[MetricResult]:
    """Per case, source, direction and line: change from the baseline over the largest baseline line.

    A case or source the baseline does not know is itself a failure (it cannot be checked).
    """
    tolerance = float(baseline.get("drift_tolerance", DEFAULT_DRIFT_TOLERANCE))
    results = []
    for check in checks:
        known_sources = baseline["cases"].get(check.case.name, {})
        for source in check.processed:
            for direction, lines in source.lines.items():
                entry = known_sources.get(source.name, {}).get(direction)
                if entry is None:
                    results.append(MetricResult(check.case.name, source.name, "baseline", direction, None,
                                                "baseline_missing", float("nan"), None, None, False))
                    continue
                reference = dict(zip(entry["orders"], entry["amplitude_m_s2"]))
                scale = max(reference.values()) or 1.0
                for order, amplitude in zip(lines.orders, lines.amplitudes):
                    if order not in reference:
                        continue
                    drift = abs(float(amplitude) - reference[order]) / scale
                    results.append(MetricResult(check.case.name, source.name, "baseline", direction, order,
                                                "baseline_drift", float(drift), float(reference[order]), tolerance,
                                                bool(np.isfinite(drift) and drift <= tolerance)))
    return results
