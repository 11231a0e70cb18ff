"""The CWRU inner-race and ball cases against their recordings on their line families (issue 19).

``cross_check_parts(chosen, axial_chosen, workers, cache_dir)`` runs, for ``bearing-xcheck run --cwru``
(``comparisons.studies.cwru_parts_report.run_cwru_parts``), ``cwru-ir007``, ``cwru-ir021``,
``cwru-b007`` and ``cwru-b021``
(``cases.builtin_cwru_parts``) in two sets as the outer-race cases: as built (radial load only) and
under the rig's identified load state (``cases.builtin.CWRU_LOAD_STATE``: P_d, the radial load's
direction and the OR007 files' axial load, identified on the outer-race recordings only, so nothing
in it is fitted to these recordings; run by the 3-DOF variant of a 2-DOF spec, as
``comparisons.studies.cwru.cwru_specs(axial=True)`` chooses). Every model runs on every case on its
own, so that a model that refuses a part (``ModelEntry.supported_parts``: a CaseError before it
simulates) or fails is named per case in the report instead of stopping the job.

Every source goes through the envelope family of its case (``comparisons.agreement.families``:
2-5 kHz, lines m BPFI + k f_r or 2 n BSF + k FTF, the recording's carrier searched within its slip
allowance), each model is measured against the recording, and issue 19's goal is tabled for the
inner race (``comparisons.studies.cwru_parts_report``). The ball recordings carry 2 x BSF weakly
or not at all (heights of a few times the local median, where noise alone reads about 1 at a fixed
frequency and about 2, up to 5, at a carrier found by the search over 201 frequencies:
``tests/test_families.py``): the tables show their heights as they are.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

from cases.builtin import CWRU_LOAD_STATE, CWRU_PIT_DEPTH_M, LOAD_STATE_SUFFIX, builtin_case, cwru_case, recording_path
from cases.builtin_cwru_parts import CWRU_PART_CASES, CWRU_PART_RECORDINGS
from cases.builtin_cwru_parts import load_state_part_case as cwru_loaded_part_case
from cases.case import Case
from cases.errors import CaseError, SolverError
from cases.housing import Housing
from comparisons.agreement.crosscheck import case_for_recording
from comparisons.agreement.families import FamilyMetric, SourceFamily, case_family, envelope_families, family_agreement
from comparisons.agreement.sources import source_for_recording, source_from_measured
from comparisons.recordings.measured import MeasuredRecording, load_measured
from comparisons.runs.executor import run_jobs
from comparisons.runs.specs import ModelSpec
from comparisons.studies.cwru_housing import with_housing

RADIAL_ONLY, LOAD_STATE = "radial only", "identified load state"
LOAD_STATE_SOURCE = "cwru-or007-6"
"""The outer-race case whose identified load state (P_d, θ_r, the OR007 files' F_a) the part cases take."""
Chosen = tuple[Sequence[ModelSpec], Sequence[str]]
"""Model specs and the notes on how they were chosen (``comparisons.studies.cwru.cwru_specs``)."""


@dataclass
class PartResult:
    """One case of one set: its part, the models tried, the recording's and each model's envelope
    family (recording first), the models that did not run (label: why), every family metric of each
    model against the recording and of each further model against the first."""

    case: str
    case_set: str
    part: str
    recording: str
    models: list[str]
    families: list[SourceFamily]
    refused: dict[str, str] = field(default_factory=dict)
    metrics: list[FamilyMetric] = field(default_factory=list)
    model_metrics: list[FamilyMetric] = field(default_factory=list)
    """Every further model against the first that ran (the fidelities' agreement on the family)."""


def part_recordings(names: Sequence[str] = CWRU_PART_CASES) -> dict[str, MeasuredRecording]:
    """The drive-end recording (m/s²) of each named case, read where it lives."""
    return {name: load_measured(recording_path(name)) for name in names}


def load_state_part_case(name: str) -> Case:
    """Built-in part case ``name`` under the identified load state (named ``<name>-axial``; an inner-race pit on
    the loaded inner track, with its evidence: ``cases.builtin_cwru_parts``)."""
    spec = next(s for s in CWRU_PART_RECORDINGS if s.name == name)
    loaded = cwru_case(spec.name + LOAD_STATE_SUFFIX, 1e-4, 6, spec.file_speed_rpm,
                       load_state=CWRU_LOAD_STATE.for_case(LOAD_STATE_SOURCE))
    return cwru_loaded_part_case(spec, loaded, CWRU_PIT_DEPTH_M)


def part_result(case: Case, case_set: str, specs: Sequence[ModelSpec], recording: MeasuredRecording,
                workers: int | None = None, cache_dir: Path | None = None) -> PartResult:
    """``case`` through every spec (each on its own; a refusal or failure is kept by label) and
    its recording, every source on the case's family."""
    case = case_for_recording(case, recording)
    responses, refused = {}, {}
    for spec in specs:
        try:
            responses[spec.label] = run_jobs([(spec, case)], cache_dir, workers).responses[0]
        except (CaseError, SolverError) as error:
            refused[spec.label] = str(error)
    sources = [source_from_measured(recording, case)]
    sources += [replace(source_for_recording(response, case, recording.direction), name=label)
                for label, response in responses.items()]
    families = envelope_families(sources, case_family(case), recording.direction, case.simulation.transient_s,
                                 slip_fraction=case.agreement.measured_slip_fraction)
    tolerance = case.agreement.signature_tolerance
    metrics = [m for source in families[1:] for m in family_agreement(case.name, families[0], source, tolerance)]
    between = [m for source in families[2:] for m in family_agreement(case.name, families[1], source, tolerance)]
    return PartResult(case.name, case_set, families[0].lines.family.part, recording.describe(),
                      [spec.label for spec in specs], families, refused, metrics, between)


def cross_check_parts(chosen: Chosen, axial_chosen: Chosen | None = None, workers: int | None = None,
                      cache_dir: Path | None = None, names: Sequence[str] = CWRU_PART_CASES,
                      recordings: dict[str, MeasuredRecording] | None = None,
                      housing: Housing | None = None) -> tuple[list[PartResult], list[str]]:
    """The cases ``names`` as built through ``chosen`` and, with ``axial_chosen``, under the identified
    load state through those specs; each with ``housing`` (None: as built). Returns the results and notes."""
    recordings = recordings if recordings is not None else part_recordings(names)
    sets = [(RADIAL_ONLY, chosen, [builtin_case(n) for n in names])]
    if axial_chosen is not None:
        sets.append((LOAD_STATE, axial_chosen, [load_state_part_case(n) for n in names]))
    results, notes = [], []
    for label, (specs, set_notes), cases in sets:
        found = [part_result(case, label, specs, recordings[name], workers, cache_dir)
                 for name, case in zip(names, with_housing(cases, housing))]
        notes += [f"{label}: {note}" for note in [*set_notes, *refusal_notes(found, specs)]]
        results += found
    return results, notes


def refusal_notes(results: Sequence[PartResult], specs: Sequence[ModelSpec]) -> list[str]:
    """One note per model that did not run on some of the cases."""
    notes = []
    for spec in specs:
        refused = [r.case for r in results if spec.label in r.refused]
        if refused:
            notes.append(f"{spec.label} did not run on {', '.join(refused)} (the reason per case below)")
    return notes

