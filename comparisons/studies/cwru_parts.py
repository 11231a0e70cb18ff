"""The CWRU inner-race and ball cases against their recordings on their line families (issue 19).

``run_cwru_parts(out_dir, specs, notes, workers, cache_dir)`` is the part of ``bearing-xcheck run
--cwru`` for ``cwru-ir007``, ``cwru-ir021``, ``cwru-b007`` and ``cwru-b021``
(``cases.builtin_cwru_parts``): every model on every case, one run each, so that a model that
refuses a part (``ModelEntry.supported_parts``: a CaseError before it simulates) or fails is named
per case in the report instead of stopping the job; the recordings' envelope families
(``comparisons.agreement.families``: 2-5 kHz, lines m BPFI + k f_r or 2 n BSF + k FTF, the
recording's carrier searched within its slip allowance) with every line's height over the local
median, issue 19's quoted heights beside them, McFadden and Smith's (1984) load-zone sidebands
(ε = 0.5) beside the inner-race ones, and for every model that ran the family metrics against the
recording and issue 19's goal on the inner race (BPFI within 0.5 % of the recording's; the
-/+ f_r and -/+ 2 f_r sidebands' ratios to BPFI within 2 x of the recording's). Writes
``cwru_parts.md``/``.html``/``.json`` and ``figures/cwru-parts-<case>.png``.

The ball recordings carry 2 x BSF weakly or not at all (heights of a few times the local median,
where noise alone reads about 1 at a fixed frequency and about 2, up to 5, at a carrier found by the
search over 201 frequencies: ``tests/test_families.py``): the tables show their heights as they are.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path

from cases.builtin import builtin_case, recording_path
from cases.builtin_cwru_parts import CWRU_PART_CASES
from cases.errors import CaseError, SolverError
from cases.housing import Housing
from comparisons.agreement.crosscheck import case_for_recording
from comparisons.agreement.families import (
    CARRIER_TOLERANCE,
    SIDEBAND_RATIO_FACTOR,
    FamilyMetric,
    SourceFamily,
    case_family,
    envelope_families,
    family_agreement,
)
from comparisons.agreement.load_zone import USUAL_EPSILON, load_zone_sideband_ratios
from comparisons.agreement.sources import source_for_recording, source_from_measured
from comparisons.recordings.measured import MeasuredRecording, load_measured
from comparisons.reports.bundle import report_bundle
from comparisons.reports.family_figures import family_spectrum_figure
from comparisons.runs.executor import run_jobs
from comparisons.runs.specs import ModelSpec
from comparisons.studies.cwru_housing import with_housing

ISSUE_HEIGHTS = {  # issue 19's quoted envelope heights over the local median (2-5 kHz), by (m, k)
    "cwru-ir007": {(1, 0): 259.0, (2, 0): 97.0, (3, 0): 104.0, (1, -2): 88.0, (1, 2): 54.0, (1, -1): 17.0, (1, 1): 14.0},
    "cwru-ir021": {(1, 0): 181.0, (1, -1): 57.0, (1, 1): 77.0},
}
ISSUE_BALL_HEIGHTS = (2.0, 5.0)  # issue 19: the ball recordings' 2 BSF at 2-5 x the local median
GOAL_LINES = ((1, -2), (1, -1), (1, 1), (1, 2))  # issue 19's goal: BPFI -/+ f_r, -/+ 2 f_r over BPFI


@dataclass
class PartResult:
    """One case: its part, the recording's and each model's envelope family (recording first), the
    models that did not run (label: why), and every family metric of each model against the recording."""

    case: str
    part: str
    recording: str
    families: list[SourceFamily]
    refused: dict[str, str] = field(default_factory=dict)
    metrics: list[FamilyMetric] = field(default_factory=list)


def part_recordings(names: Sequence[str] = CWRU_PART_CASES) -> dict[str, MeasuredRecording]:
    """The drive-end recording (m/s²) of each named case, read where it lives."""
    return {name: load_measured(recording_path(name)) for name in names}


def part_result(name: str, specs: Sequence[ModelSpec], recording: MeasuredRecording, workers: int | None = None,
                cache_dir: Path | None = None, housing: Housing | None = None) -> PartResult:
    """Case ``name`` (with ``housing`` if given) through every spec (each on its own; a refusal or
    failure is kept by label) and its recording, every source on the case's family."""
    case = case_for_recording(with_housing([builtin_case(name)], housing)[0], recording)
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
    metrics = [m for source in families[1:]
               for m in family_agreement(name, families[0], source, case.agreement.signature_tolerance)]
    return PartResult(name, families[0].lines.family.part, recording.describe(), families, refused, metrics)


def goal_rows(result: PartResult) -> list[list[str]]:
    """Issue 19's goal on an inner-race case, per model: BPFI offset and the four sideband factors."""
    if result.part != "inner":
        return []
    measured = result.families[0]
    rows = []
    for source in result.families[1:]:
        offset = source.searched_carrier_hz / measured.searched_carrier_hz - 1.0
        factors = [next(m for m in result.metrics if m.source == source.name and m.metric == "sideband_ratio_factor"
                        and m.line == source.lines.family.label(line)).value for line in GOAL_LINES]
        met = abs(offset) <= CARRIER_TOLERANCE and all(f <= SIDEBAND_RATIO_FACTOR for f in factors)
        rows.append([result.case, source.name, f"{source.searched_carrier_hz:.3f}", f"{measured.searched_carrier_hz:.3f}",
                     f"{100 * offset:+.3f} %", *[f"{f:.3g}" for f in factors], "yes" if met else "no"])
    return rows


def family_rows(result: PartResult) -> list[list[str]]:
    """Per line: frequency, the recording's amplitude, height, issue 19's height and ratio to the
    carrier, McFadden-Smith's ratio (inner race), and each model's amplitude and ratio."""
    measured = result.families[0]
    family = measured.lines.family
    predicted = load_zone_sideband_ratios(USUAL_EPSILON, (1, 2)) if result.part == "inner" else {}
    issue = ISSUE_HEIGHTS.get(result.case, {})
    rows = []
    for line in family.lines:
        order, sideband = line
        cells = [family.label(line), f"{family.frequency_hz(line):.2f}", f"{measured.lines.amplitude(line):.4g}",
                 f"{measured.lines.height(line):.3g}", f"{issue[line]:g}" if line in issue else "",
                 "" if sideband == 0 else f"{measured.lines.sideband_ratio(line):.3f}",
                 f"{predicted[abs(sideband)]:.3f}" if sideband and abs(sideband) in predicted else ""]
        for source in result.families[1:]:
            cells += [f"{source.lines.amplitude(line):.4g}", "" if sideband == 0 else f"{source.lines.sideband_ratio(line):.3f}"]
        rows.append(cells)
    return rows


def _family_header(result: PartResult) -> list[str]:
    header = ["line", "Hz (recording)", "recording (m/s²)", "height over local median", "issue 19 height",
              "ratio to carrier", f"McFadden-Smith ε = {USUAL_EPSILON:g}"]
    for source in result.families[1:]:
        header += [f"{source.name} (m/s²)", f"{source.name} ratio"]
    return header


GOAL_HEADER = ["case", "model", "model BPFI (Hz, searched)", "recording BPFI (Hz, searched)", "offset (goal 0.5 %)",
               *[f"factor {label} (goal 2)" for label in ("BPFI - 2 f_r", "BPFI - f_r", "BPFI + f_r", "BPFI + 2 f_r")],
               "goal met"]


def status_rows(results: Sequence[PartResult], specs: Sequence[ModelSpec]) -> list[list[str]]:
    """Per case and model: ran, or why not."""
    return [[r.case, r.part, spec.label, "ran" if spec.label not in r.refused else f"not run: {r.refused[spec.label]}"]
            for r in results for spec in specs]


def _summary(results: Sequence[PartResult], notes: Sequence[str]) -> dict:
    cases = []
    for r in results:
        family = r.families[0].lines.family
        cases.append({
            "case": r.case, "part": r.part, "lines": [family.label(line) for line in family.lines],
            "kinematic_carrier_hz": family.kinematic_carrier_hz, "modulation_hz": family.modulation_hz,
            "sources": {s.name: {"measured": s.measured, "carrier_hz": s.lines.family.carrier_hz,
                                 "searched_carrier_hz": s.searched_carrier_hz,
                                 "amplitudes_m_s2": [float(a) for a in s.lines.amplitudes],
                                 "heights": [float(h) for h in s.lines.heights], "window_s": s.lines.window_s}
                        for s in r.families},
            "refused": r.refused, "metrics": [m.as_dict() for m in r.metrics],
            "issue_heights": {r.families[0].lines.family.label(k): v for k, v in ISSUE_HEIGHTS.get(r.case, {}).items()},
        })
    return {"notes": list(notes), "load_zone_sideband_ratios": load_zone_sideband_ratios(USUAL_EPSILON, (1, 2)),
            "cases": cases}


def write_parts_report(results: Sequence[PartResult], specs: Sequence[ModelSpec], notes: Sequence[str],
                       out_dir: Path) -> list[Path]:
    """``cwru_parts.md``, ``cwru_parts.html``, ``cwru_parts.json`` and one figure per case."""
    predicted = load_zone_sideband_ratios(USUAL_EPSILON, (1, 2))
    with report_bundle(out_dir, "CWRU inner-race and ball cases: line families against the recordings (envelope)",
                       "cwru_parts") as bundle:
        document = bundle.document
        for note in notes:
            document.paragraph(note)
        document.paragraph(
            "Envelope 2-5 kHz of every source at 12 kHz; lines m BPFI + k f_r (inner race) or 2 n BSF + k FTF (ball) at "
            "the case's kinematics, the recording's carrier searched within its slip allowance (1 %), its f_r and FTF "
            "from the file's speed. Height: a line over the median of the envelope spectrum within +-20 Hz of it "
            "(+-3 Hz left out); noise alone reads about 1 at a fixed frequency and about 2, up to 5, at a carrier "
            f"found by the search. McFadden and Smith (1984), load zone with ε = {USUAL_EPSILON:g}: BPFI -/+ f_r at "
            f"{predicted[1]:.3f} and -/+ 2 f_r at {predicted[2]:.3f} of BPFI. Issue 19 quotes the ball recordings' 2 BSF at "
            f"{ISSUE_BALL_HEIGHTS[0]:g}-{ISSUE_BALL_HEIGHTS[1]:g} x the local median: their heights are in the tables as "
            "measured, weak where they are weak.")
        document.heading("Models per case", 3)
        document.table(["case", "part", "model", "status"], status_rows(results, specs))
        goals = [row for r in results for row in goal_rows(r)]
        document.heading("Issue 19's goal on the inner race (every model that ran)", 3)
        if goals:
            document.table(GOAL_HEADER, goals)
        else:
            document.paragraph("No model ran on an inner-race case: the goal is not measured.")
        for r in results:
            document.heading(f"{r.case} ({r.part}): the family's lines", 3)
            document.table(_family_header(r), family_rows(r))
            bundle.figure(f"cwru-parts-{r.case}", family_spectrum_figure(r.case, r.families),
                          f"{r.case}: envelope spectra with the family and its sidebands marked")
            failing = [m for m in r.metrics if m.passed is False]
            if r.metrics:
                document.details(f"{r.case}: every family metric ({len(failing)} failing)").table(
                    ["source", "line", "metric", "value", "recording's", "tolerance", "verdict"],
                    [[m.source, m.line or "", m.metric, f"{m.value:.4g}",
                      "" if m.reference_value is None else f"{m.reference_value:.4g}",
                      "" if m.tolerance is None else f"{m.tolerance:g}",
                      {True: "pass", False: "FAIL", None: ""}[m.passed]] for m in r.metrics])
        bundle.summary = _summary(results, notes)
    return bundle.written


def run_cwru_parts(out_dir: Path, specs: Sequence[ModelSpec], notes: Sequence[str] = (), workers: int | None = None,
                   cache_dir: Path | None = None, names: Sequence[str] = CWRU_PART_CASES,
                   recordings: dict[str, MeasuredRecording] | None = None, housing: Housing | None = None) -> list[Path]:
    """The inner-race and ball cases (``names``) through ``specs`` (as ``comparisons.studies.cwru.cwru_specs``
    chose them; ``notes`` its notes) against their recordings, each case with ``housing`` (None: as
    built); writes the report, returns its files."""
    recordings = recordings if recordings is not None else part_recordings(names)
    results = [part_result(name, specs, recordings[name], workers, cache_dir, housing) for name in names]
    return write_parts_report(results, specs, [*notes, *_refusal_notes(results, specs)], Path(out_dir))


def _refusal_notes(results: Sequence[PartResult], specs: Sequence[ModelSpec]) -> list[str]:
    notes = []
    for spec in specs:
        refused = [r.case for r in results if spec.label in r.refused]
        if refused:
            notes.append(f"{spec.label} did not run on {', '.join(refused)} (the reason per case below)")
    return notes

