"""Agreement between sources at the lines n f_o: each metric with its number, tolerance and verdict.

Metrics, per direction (x, y, or the one direction of a named channel such as the housing's ``sensor``)
and compared against a reference source:
1. ``dominant_order``: the largest of the compared orders is the same;
2. ``signature``: each line divided by the largest compared line differs by <= a tolerance;
3. ``amplitude_ratio_db``: 20 log10(source / reference) per line, reported only (a rigid-ball
   deviation model and a geometric notch are expected to differ in level, as in the paper's FE check);
4. ``peak_frequency``: the spectral peak near n f_o lies within a tolerance of n f_o (every source).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import asdict, dataclass, replace

import numpy as np

from cases.agreement import AgreementTolerances
from cases.lines import dominant_order
from cases.response import SHAFT
from comparisons.agreement.sources import ProcessedSource


@dataclass(frozen=True)
class MetricResult:
    """One metric of one source against the reference, in one direction (and for one line), on one channel of
    the models (``shaft``: the shaft centre; ``sensor``: the housing's accelerometer, ``cases.response``)."""

    case: str
    source: str
    reference: str
    direction: str
    order: int | None
    metric: str
    value: float
    reference_value: float | None
    tolerance: float | None
    passed: bool | None
    channel: str = SHAFT

    def describe(self) -> str:
        """One line for a terminal: where, what, the numbers and the verdict."""
        line = f"line {self.order} f_o" if self.order is not None else "lines"
        verdict = {True: "pass", False: "FAIL", None: "reported"}[self.passed]
        reference = "" if self.reference_value is None else f" (reference {self.reference_value:.4g})"
        tolerance = "" if self.tolerance is None else f", tolerance {self.tolerance:.4g}"
        where = self.direction if self.channel == SHAFT else f"{self.channel} channel" + (
            "" if self.direction == self.channel else f", {self.direction}")
        return (
            f"{self.case} | {self.source} vs {self.reference} | {where} | {line} | "
            f"{self.metric} = {self.value:.4g}{reference}{tolerance}: {verdict}"
        )

    def as_dict(self) -> dict:
        return asdict(self)


def normalised_signature(amplitudes: np.ndarray) -> np.ndarray:
    """Each line divided by the largest of them (all zeros stay zeros)."""
    largest = float(np.max(amplitudes))
    return amplitudes / largest if largest > 0.0 else np.zeros_like(amplitudes)


def _peak_results(case: str, source: ProcessedSource, reference: str, tolerances: AgreementTolerances,
                  directions: Sequence[str]) -> list[MetricResult]:
    results = []
    for direction in directions:
        if direction not in source.lines:
            continue
        lines = source.lines[direction]
        nominal_hz = np.array(lines.orders) * source.nominal_fundamental_hz
        for order, target_hz, peak_hz in zip(lines.orders, nominal_hz, source.peak_frequencies_hz[direction]):
            tolerance = tolerances.peak_frequency_tolerance_hz
            if source.measured:
                tolerance += tolerances.measured_slip_fraction * target_hz
            offset = abs(peak_hz - target_hz)
            results.append(
                MetricResult(case, source.name, reference, direction, order, "peak_frequency_offset_hz",
                             float(offset), None, float(tolerance), bool(offset <= tolerance))
            )
    return results


def compare_sources(
    case: str, reference: ProcessedSource, source: ProcessedSource, tolerances: AgreementTolerances,
    directions: Sequence[str] | None = None,
) -> list[MetricResult]:
    """Metrics 1-3 of ``source`` against ``reference`` in every direction both have (of ``directions``,
    default the tolerances')."""
    results = []
    for direction in directions or tolerances.directions:
        if direction not in source.lines or direction not in reference.lines:
            continue
        ours, theirs = source.lines[direction], reference.lines[direction]
        ours_dominant = dominant_order(ours, among=tolerances.orders)
        theirs_dominant = dominant_order(theirs, among=tolerances.orders)
        results.append(
            MetricResult(case, source.name, reference.name, direction, None, "dominant_order",
                         float(ours_dominant), float(theirs_dominant), None,
                         (ours_dominant == theirs_dominant) if tolerances.require_same_dominant_order else None)
        )
        ours_amplitudes = np.array([ours.amplitude(n) for n in tolerances.orders])
        theirs_amplitudes = np.array([theirs.amplitude(n) for n in tolerances.orders])
        ours_signature = normalised_signature(ours_amplitudes)
        theirs_signature = normalised_signature(theirs_amplitudes)
        for index, order in enumerate(tolerances.orders):
            difference = abs(ours_signature[index] - theirs_signature[index])
            results.append(
                MetricResult(case, source.name, reference.name, direction, order, "signature_difference",
                             float(difference), None, tolerances.signature_tolerance,
                             bool(difference <= tolerances.signature_tolerance))
            )
            ratio_db = (
                20.0 * math.log10(ours_amplitudes[index] / theirs_amplitudes[index])
                if ours_amplitudes[index] > 0 and theirs_amplitudes[index] > 0
                else float("nan")
            )
            results.append(
                MetricResult(case, source.name, reference.name, direction, order, "amplitude_ratio_db",
                             ratio_db, None, None, None)
            )
    return results


def agreement(case: str, processed: Sequence[ProcessedSource], tolerances: AgreementTolerances,
              channel: str = SHAFT, directions: Sequence[str] | None = None) -> list[MetricResult]:
    """Every metric of every source against the first one (the reference), plus peak checks of all, on the
    models' ``channel``, in ``directions`` (default the tolerances'; a channel other than the shaft has
    one direction, its own name: :func:`comparisons.agreement.sources.source_from_channel`)."""
    directions = tuple(directions or tolerances.directions)
    reference = processed[0]
    results = _peak_results(case, reference, reference.name, tolerances, directions)
    for source in processed[1:]:
        results += compare_sources(case, reference, source, tolerances, directions)
        results += _peak_results(case, source, reference.name, tolerances, directions)
    return [replace(result, channel=channel) for result in results]


def all_passed(results: Sequence[MetricResult]) -> bool:
    """True when no metric failed (reported-only metrics do not count)."""
    return all(result.passed is not False for result in results)
