"""Which model specs ``run --cwru`` runs on the CWRU cases, and on which cases each of them runs.

A multibody spec whose outer raceway holds through-width notches only (``planar``, ``torus``,
``torus3d``) becomes ``outer = "mesh3d"``, the only representation meant to take a pit; on cases with
an axial load a 2-DOF lumped spec becomes its 3-DOF variant (mesh3d with the kinematic cage carries
the axial load as it is). Each change is named in a note.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

from cases.case import Case
from cases.errors import CaseError, SolverError
from comparisons.agreement.crosscheck import case_for_recording
from comparisons.recordings.measured import MeasuredRecording
from comparisons.runs.executor import run_jobs
from comparisons.runs.specs import ModelSpec, default_specs

THROUGH_ONLY_OUTER = ("planar", "torus", "torus3d")
PIT_OUTER = "mesh3d"


def _axial_variant(spec: ModelSpec) -> tuple[ModelSpec, str | None]:
    """A spec whose settings have ``degrees_of_freedom`` 2 (no axial dimension) becomes the 3-DOF variant."""
    if getattr(spec.settings, "degrees_of_freedom", None) != 2:
        return spec, None
    replaced = ModelSpec(spec.model, tuple((k, v) for k, v in spec.overrides if k != "degrees_of_freedom")
                         + (("degrees_of_freedom", 3),))
    return replaced, f"{spec.label}: the cases carry an axial load; ran {replaced.label} instead"


def cwru_specs(specs: Sequence[ModelSpec] | None, axial: bool = False) -> tuple[list[ModelSpec], list[str]]:
    """The model specs for the CWRU cases and notes on what was changed: a spec whose ``outer``
    raceway holds through-width notches only becomes ``outer = "mesh3d"``, or is dropped (and
    named) where its settings refuse that (None: every available model with its defaults); with
    ``axial`` (cases with an axial load) a 2-DOF spec becomes its 3-DOF variant."""
    specs = list(specs) if specs is not None else default_specs()
    chosen, notes = [], []
    for spec in specs:
        if axial:
            spec, note = _axial_variant(spec)
            notes += [note] if note else []
        outer = getattr(spec.settings, "outer", None)
        if outer in THROUGH_ONLY_OUTER:
            overrides = tuple((k, v) for k, v in spec.overrides if k != "outer") + (("outer", PIT_OUTER),)
            try:
                replaced = ModelSpec(spec.model, overrides)
            except CaseError as error:
                notes.append(f"{spec.label}: outer '{outer}' holds through-width notches only and "
                             f"outer '{PIT_OUTER}' is refused ({error}); {spec.model} not run")
                continue
            notes.append(f"{spec.label}: outer '{outer}' holds through-width notches only; ran {replaced.label} instead")
            spec = replaced
        chosen.append(spec)
    return chosen, notes


def runnable_specs(cases: Sequence[Case], specs: Sequence[ModelSpec], recordings: dict[str, MeasuredRecording],
                    workers: int | None, progress: Callable[[int, int], None] | None,
                    cache_dir: Path) -> tuple[dict[str, list[ModelSpec]], list[str]]:
    """Run each model on every case (into the cache); per case the specs that ran on it, and notes on the
    others' errors: a model that fails on one case (mesh3d on a case whose pit the solver cannot pass) is
    kept on the others, one that fails on every case is named once."""
    prepared = [case_for_recording(case, recordings.get(case.name)) for case in cases]
    total = len(prepared) * len(specs)
    kept: dict[str, list[ModelSpec]] = {case.name: [] for case in cases}
    notes = []
    for index, spec in enumerate(specs):
        offset = index * len(prepared)
        report = None if progress is None else (lambda done, _, offset=offset: progress(offset + done, total))
        try:
            run_jobs([(spec, case) for case in prepared], cache_dir, workers, None, report)
            failures = {}
        except (CaseError, SolverError):  # which cases: each again on its own (the cache holds those that ran)
            failures = {}
            for case in prepared:
                try:
                    run_jobs([(spec, case)], cache_dir, 1)
                except (CaseError, SolverError) as error:
                    failures[case.name] = error
        if len(failures) == len(prepared):
            notes.append(f"{spec.label} did not run on the CWRU cases: {next(iter(failures.values()))}")
            continue
        notes += [f"{spec.label} did not run on {name}: {error}" for name, error in failures.items()]
        for case in prepared:
            if case.name not in failures:
                kept[case.name].append(spec)
    return kept, notes
