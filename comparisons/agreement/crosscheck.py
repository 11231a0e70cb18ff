"""Both fidelities (and optionally a recording) on identical cases, and their agreement."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path

from cases.case import Case
from cases.kinematics import outer_race_frequency_hz
from cases.response import SHAFT, Response
from comparisons.agreement.metrics import MetricResult, agreement, all_passed
from comparisons.agreement.sources import (
    EnvelopeBand,
    ProcessedSource,
    Source,
    process_sources,
    recording_channel,
    source_for_recording,
    source_from_channel,
    source_from_measured,
)
from comparisons.recordings.measured import MeasuredRecording
from comparisons.recordings.recording import require_duration_for_lines
from comparisons.runs.executor import run_jobs
from comparisons.runs.specs import ModelSpec
from comparisons.signals.spectra import DEFAULT_ENVELOPE_BAND_HZ


@dataclass(frozen=True)
class CrossCheck:
    """One case through every model: responses, processed lines and every agreement metric.

    ``processed``: the model sources on their acceleration lines of ``channel`` (the first is the
    reference; ``shaft``: directions x, y; another channel, such as the housing's ``sensor``: one
    direction named after it). ``envelope``: all sources, the recording included, on envelope lines
    (empty without one), the models on ``envelope_channel`` (``sensor`` when the case has a housing,
    else ``shaft``; None without a recording).
    ``recording``: one line describing the recording (file, channel, unit, rate, direction).
    ``fixed_band_passed``: with ``envelope_band_hz = "auto"``, whether the envelope metrics
    would pass with the fixed band instead (``None`` otherwise), so a report can say whether
    the choice of band changes the verdict.
    """

    case: Case
    responses: dict[str, Response]
    processed: list[ProcessedSource]
    envelope: list[ProcessedSource]
    metrics: list[MetricResult]
    recording: str | None = None
    fixed_band_passed: bool | None = None
    channel: str = SHAFT
    envelope_channel: str | None = None

    @property
    def directions(self) -> tuple[str, ...]:
        """The directions of the models' lines compared (``x``, ``y``, or the channel's name)."""
        return tuple(self.processed[0].lines)


def _envelope_metrics(case: Case, sources: Sequence[Source], recording: MeasuredRecording,
                      band: EnvelopeBand, channel: str) -> tuple[list[ProcessedSource], list[MetricResult]]:
    """Every source on envelope lines in ``band`` and the recording's metrics against the reference."""
    tolerances = case.agreement
    envelope = process_sources(sources, tolerances.orders, case.simulation.transient_s, band, tolerances.measured_slip_fraction,
                               case.operating.slip_jitter)
    measured_tolerances = replace(tolerances, directions=(recording.direction,))
    metrics = agreement(case.name, envelope, measured_tolerances, channel)
    return envelope, [replace(m, metric=f"envelope_{m.metric}") for m in metrics if m.source == "measured"]


def case_for_recording(case: Case, recording: MeasuredRecording | None) -> Case:
    """The case run at the recording's shaft speed, so that both share one f_o."""
    if recording is None:
        return case
    speed_rad_s = recording.shaft_speed_rpm * 2.0 * math.pi / 60.0
    return replace(case, operating=replace(case.operating, shaft_speed_rad_s=speed_rad_s))


def evaluate(
    case: Case,
    responses: dict[str, Response],
    recording: MeasuredRecording | None = None,
    envelope_band_hz: EnvelopeBand = DEFAULT_ENVELOPE_BAND_HZ,
    channel: str = SHAFT,
) -> CrossCheck:
    """Process the responses (and the recording) identically and measure their agreement.

    The models are compared with each other on ``channel`` (``shaft``, or a named channel of every
    response such as ``sensor``: CaseError if one lacks it). With a recording every source also goes
    through the envelope (``envelope_band_hz``: a fixed band in Hz or ``"auto"``) and is compared along
    the recording's model direction, the models on :func:`~comparisons.agreement.sources.recording_channel`.
    """
    tolerances = case.agreement
    start_s = case.simulation.transient_s
    model_sources = [replace(source_from_channel(response, case, channel), name=label)
                     for label, response in responses.items()]
    directions = tolerances.directions if channel == SHAFT else (channel,)
    processed = process_sources(model_sources, tolerances.orders, start_s, slip_jitter=case.operating.slip_jitter)
    metrics = agreement(case.name, processed, tolerances, channel, directions)
    envelope: list[ProcessedSource] = []
    fixed_band_passed = envelope_channel = None
    if recording is not None:
        f_o_hz = outer_race_frequency_hz(case.geometry, recording.shaft_speed_hz, case.contact_angle_rad)
        require_duration_for_lines(recording, start_s, f_o_hz, tolerances.measured_slip_fraction)
        sources: list[Source] = [replace(source_for_recording(response, case, recording.direction), name=label)
                                 for label, response in responses.items()]  # the sensor's channel with a housing
        sources.append(source_from_measured(recording, case))
        envelope_channel = "/".join(sorted({recording_channel(response) for response in responses.values()}))
        envelope, envelope_metrics = _envelope_metrics(case, sources, recording, envelope_band_hz, envelope_channel)
        metrics += envelope_metrics
        if envelope_band_hz == "auto":
            fixed = _envelope_metrics(case, sources, recording, DEFAULT_ENVELOPE_BAND_HZ, envelope_channel)
            fixed_band_passed = all_passed(fixed[1])
    return CrossCheck(case, responses, processed, envelope, metrics, recording.describe() if recording else None,
                      fixed_band_passed, channel, envelope_channel)


def run_cross_checks(
    cases: Sequence[Case],
    specs: Sequence[ModelSpec],
    recordings: dict[str, MeasuredRecording] | None = None,
    workers: int | None = None,
    progress: Callable[[int, int], None] | None = None,
    cache_dir: Path | None = None,
    scheduler: str | None = None,
    envelope_band_hz: EnvelopeBand = DEFAULT_ENVELOPE_BAND_HZ,
    channel: str = SHAFT,
) -> list[CrossCheck]:
    """Every case through every model, the (case, model) runs spread over the cores (or a Dask
    scheduler), optionally cached. ``recordings`` maps a case name to a recording for that case;
    ``envelope_band_hz`` is the envelope band of the comparison with it (Hz, or ``"auto"``);
    ``channel`` the models' channel compared between them (:func:`evaluate`)."""
    recordings = recordings or {}
    prepared = [case_for_recording(case, recordings.get(case.name)) for case in cases]
    jobs = [(spec, case) for case in prepared for spec in specs]
    responses = run_jobs(jobs, cache_dir, workers, scheduler, progress).responses
    results = []
    for index, case in enumerate(prepared):
        chunk = responses[index * len(specs) : (index + 1) * len(specs)]
        by_label = {spec.label: response for spec, response in zip(specs, chunk)}
        results.append(evaluate(case, by_label, recordings.get(case.name), envelope_band_hz, channel))
    return results
