"""Both fidelities (and optionally a recording) on identical cases, and their agreement."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

from cases.case import Case
from cases.response import Response
from comparisons.agreement.metrics import MetricResult, agreement
from comparisons.recordings.measured import MeasuredRecording
from comparisons.runs.executor import run_jobs
from comparisons.runs.specs import ModelSpec
from comparisons.signals.spectra import DEFAULT_ENVELOPE_BAND_HZ
from comparisons.agreement.sources import ProcessedSource, Source, process_sources, source_from_measured, source_from_response



@dataclass(frozen=True)
class CrossCheck:
    """One case through every model: responses, processed lines and every agreement metric.

    ``processed``: the model sources on their acceleration lines (the first is the reference).
    ``envelope``: all sources, the recording included, on envelope lines (empty without one).
    """

    case: Case
    responses: dict[str, Response]
    processed: list[ProcessedSource]
    envelope: list[ProcessedSource]
    metrics: list[MetricResult]
    measured_path: str | None = None


def case_for_recording(case: Case, recording: MeasuredRecording | None) -> Case:
    """The case run at the recording's shaft speed, so that both share one f_o."""
    if recording is None:
        return case
    speed_rad_s = recording.shaft_speed_rpm * 2.0 * math.pi / 60.0
    return replace(case, operating=replace(case.operating, shaft_speed_rad_s=speed_rad_s))


def evaluate(
    case: Case, responses: dict[str, Response], recording: MeasuredRecording | None = None
) -> CrossCheck:
    """Process the responses (and the recording) identically and measure their agreement."""
    tolerances = case.agreement
    start_s = case.simulation.transient_s
    model_sources = [source_from_response(response, case) for response in responses.values()]
    model_sources = [replace(source, name=label) for source, label in zip(model_sources, responses)]
    processed = process_sources(model_sources, tolerances.orders, start_s)
    metrics = agreement(case.name, processed, tolerances)
    envelope: list[ProcessedSource] = []
    if recording is not None:
        sources: list[Source] = [*model_sources, source_from_measured(recording, case)]
        envelope = process_sources(sources, tolerances.orders, start_s, DEFAULT_ENVELOPE_BAND_HZ, tolerances.measured_slip_fraction)
        measured_tolerances = replace(tolerances, directions=("x",))
        envelope_metrics = agreement(case.name, envelope, measured_tolerances)
        metrics += [replace(m, metric=f"envelope_{m.metric}") for m in envelope_metrics if m.source == "measured"]
    return CrossCheck(case, responses, processed, envelope, metrics, str(recording.source_path) if recording else None)


def run_cross_checks(
    cases: Sequence[Case],
    specs: Sequence[ModelSpec],
    recordings: dict[str, MeasuredRecording] | None = None,
    workers: int | None = None,
    progress: Callable[[int, int], None] | None = None,
    cache_dir: Path | None = None,
    scheduler: str | None = None,
) -> list[CrossCheck]:
    """Every case through every model, the (case, model) runs spread over the cores (or a Dask
    scheduler), optionally cached. ``recordings`` maps a case name to a recording for that case."""
    recordings = recordings or {}
    prepared = [case_for_recording(case, recordings.get(case.name)) for case in cases]
    jobs = [(spec, case) for case in prepared for spec in specs]
    responses = run_jobs(jobs, cache_dir, workers, scheduler, progress).responses
    results = []
    for index, case in enumerate(prepared):
        chunk = responses[index * len(specs) : (index + 1) * len(specs)]
        by_label = {spec.label: response for spec, response in zip(specs, chunk)}
        results.append(evaluate(case, by_label, recordings.get(case.name)))
    return results
