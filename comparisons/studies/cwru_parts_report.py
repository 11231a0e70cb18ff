"""The report of the CWRU inner-race and ball cases (issue 19): ``cwru_parts.md``, ``.html``, ``.json``.

Per set and case: which models ran (or why not), every line of the family with the recording's
amplitude and height over the local median, issue 19's quoted heights, each sideband's ratio to its
carrier beside McFadden and Smith's (1984) load zone and each model's; issue 19's goal on the inner
race (the model's BPFI within 0.5 % of the recording's; the BPFI -/+ f_r and -/+ 2 f_r ratios within
2 x of the recording's), the models against each other on the family, the ball cases' 2 BSF line of
each model beside the recording's, the load zone's sidebands for a few ε, every family metric, and
the envelope spectra with the family marked.
``run_cwru_parts`` is the whole job of ``run --cwru`` for these cases.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from cases.builtin import LOAD_STATE_SUFFIX
from cases.builtin_cwru_parts import CWRU_PART_CASES
from cases.housing import Housing
from comparisons.agreement.families import CARRIER_TOLERANCE, SIDEBAND_RATIO_FACTOR, dominant_line
from comparisons.agreement.load_zone import USUAL_EPSILON, load_zone_sideband_ratios
from comparisons.recordings.measured import MeasuredRecording
from comparisons.reports.bundle import report_bundle
from comparisons.reports.family_figures import family_spectrum_figure
from comparisons.studies.cwru_parts import Chosen, PartResult, cross_check_parts

ISSUE_HEIGHTS = {  # issue 19's quoted envelope heights over the local median (2-5 kHz), by (m, k)
    "cwru-ir007": {(1, 0): 259.0, (2, 0): 97.0, (3, 0): 104.0, (1, -2): 88.0, (1, 2): 54.0, (1, -1): 17.0, (1, 1): 14.0},
    "cwru-ir021": {(1, 0): 181.0, (1, -1): 57.0, (1, 1): 77.0},
}
ISSUE_BALL_HEIGHTS = (2.0, 5.0)  # issue 19: the ball recordings' 2 BSF at 2-5 x the local median
GOAL_LINES = ((1, -2), (1, -1), (1, 1), (1, 2))  # issue 19's goal: BPFI -/+ f_r, -/+ 2 f_r over BPFI
EPSILONS = (0.5, 1.0, 2.0, 5.0)  # the load zone's sidebands tabled for these load distribution factors
GOAL_HEADER = ["set", "case", "model", "model BPFI (Hz, searched)", "recording BPFI (Hz, searched)",
               "offset (goal 0.5 %)", *[f"factor BPFI {s} (goal 2)" for s in ("- 2 f_r", "- f_r", "+ f_r", "+ 2 f_r")],
               "goal met"]


def _issue_key(case: str) -> str:
    """The built-in case a (load-state) case was made from: issue 19's figures are the recording's."""
    return case.removesuffix(LOAD_STATE_SUFFIX)


def goal_rows(result: PartResult) -> list[list[str]]:
    """Issue 19's goal on an inner-race case, per model: BPFI offset and the four sideband factors."""
    if result.part != "inner":
        return []
    measured = result.families[0]
    rows = []
    for source in result.families[1:]:
        offset = source.searched_carrier_hz / measured.searched_carrier_hz - 1.0
        family = source.lines.family
        factors = [next(m.value for m in result.metrics if m.source == source.name and m.metric == "sideband_ratio_factor"
                        and m.line == family.label(line)) for line in GOAL_LINES]
        met = abs(offset) <= CARRIER_TOLERANCE and all(f <= SIDEBAND_RATIO_FACTOR for f in factors)
        rows.append([result.case_set, result.case, source.name, f"{source.searched_carrier_hz:.3f}",
                     f"{measured.searched_carrier_hz:.3f}", f"{100 * offset:+.3f} %", *[f"{f:.3g}" for f in factors],
                     "yes" if met else "no"])
    return rows


def ball_rows(result: PartResult) -> list[list[str]]:
    """A ball case, per model: its 2 BSF envelope line beside the recording's, and each one's largest line."""
    if result.part != "ball":
        return []
    measured = result.families[0]
    family = measured.lines.family
    recorded = measured.lines.amplitude((1, 0))
    return [[result.case_set, result.case, source.name, f"{source.lines.amplitude((1, 0)):.4g}", f"{recorded:.4g}",
             f"{measured.lines.height((1, 0)):.3g}", f"{source.lines.amplitude((1, 0)) / recorded:.3g}",
             family.label(dominant_line(source.lines)), family.label(dominant_line(measured.lines))]
            for source in result.families[1:]]


BALL_HEADER = ["set", "case", "model", "model 2 BSF (m/s²)", "recording 2 BSF (m/s²)", "recording's height",
               "model / recording", "model's largest line", "recording's largest line"]


def fidelity_rows(result: PartResult) -> list[list[str]]:
    """Each further model against the first: dominant line, largest signature difference and sideband factor."""
    rows = []
    for source in result.families[2:]:
        mine = [m for m in result.model_metrics if m.source == source.name]
        signature = max(m.value for m in mine if m.metric == "family_signature_difference")
        factors = [m.value for m in mine if m.metric == "sideband_ratio_factor"]
        family = source.lines.family
        rows.append([result.case_set, result.case, f"{source.name} vs {result.families[1].name}",
                     f"{family.label(dominant_line(source.lines))} / {family.label(dominant_line(result.families[1].lines))}",
                     f"{signature:.3f}", f"{max(factors):.3g}" if factors else "",
                     "yes" if all(m.passed is not False for m in mine) else "no"])
    return rows


FIDELITY_HEADER = ["set", "case", "models", "largest line", "largest signature difference (0.25)",
                   "largest sideband factor (2)", "every family metric passes"]


def family_rows(result: PartResult) -> list[list[str]]:
    """Per line: frequency, the recording's amplitude, height, issue 19's height and ratio to the
    carrier, McFadden-Smith's ratio (inner race), and each model's amplitude and ratio."""
    measured = result.families[0]
    family = measured.lines.family
    predicted = load_zone_sideband_ratios(USUAL_EPSILON, (1, 2)) if result.part == "inner" else {}
    issue = ISSUE_HEIGHTS.get(_issue_key(result.case), {})
    rows = []
    for line in family.lines:
        sideband = line[1]
        cells = [family.label(line), f"{family.frequency_hz(line):.2f}", f"{measured.lines.amplitude(line):.4g}",
                 f"{measured.lines.height(line):.3g}", f"{issue[line]:g}" if line in issue else "",
                 "" if sideband == 0 else f"{measured.lines.sideband_ratio(line):.3f}",
                 f"{predicted[abs(sideband)]:.3f}" if abs(sideband) in predicted else ""]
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


def status_rows(results: Sequence[PartResult]) -> list[list[str]]:
    """Per set, case and model: ran, or why not."""
    return [[r.case_set, r.case, r.part, label, f"not run: {r.refused[label]}" if label in r.refused else "ran"]
            for r in results for label in r.models]


def _summary(results: Sequence[PartResult], notes: Sequence[str]) -> dict:
    cases = []
    for r in results:
        family = r.families[0].lines.family
        cases.append({
            "case": r.case, "set": r.case_set, "part": r.part, "recording": r.recording,
            "lines": [family.label(line) for line in family.lines],
            "kinematic_carrier_hz": family.kinematic_carrier_hz, "modulation_hz": family.modulation_hz,
            "sources": {s.name: {"measured": s.measured, "carrier_hz": s.lines.family.carrier_hz,
                                 "searched_carrier_hz": s.searched_carrier_hz,
                                 "amplitudes_m_s2": [float(a) for a in s.lines.amplitudes],
                                 "heights": [float(h) for h in s.lines.heights], "window_s": s.lines.window_s}
                        for s in r.families},
            "refused": r.refused, "metrics": [m.as_dict() for m in r.metrics],
            "model_metrics": [m.as_dict() for m in r.model_metrics],
            "issue_heights": {family.label(k): v for k, v in ISSUE_HEIGHTS.get(_issue_key(r.case), {}).items()},
        })
    return {"notes": list(notes), "load_zone_sideband_ratios": {e: load_zone_sideband_ratios(e, (1, 2)) for e in EPSILONS},
            "cases": cases}


def _method_paragraph() -> str:
    predicted = load_zone_sideband_ratios(USUAL_EPSILON, (1, 2))
    return ("Envelope 2-5 kHz of every source at 12 kHz; lines m BPFI + k f_r (inner race) or 2 n BSF + k FTF (ball) at "
            "the case's kinematics, the recording's carrier searched within its slip allowance (1 %), its f_r and FTF "
            "from the file's speed. Height: a line over the median of the envelope spectrum within +-20 Hz of it "
            "(+-3 Hz left out); noise alone reads about 1 at a fixed frequency and about 2, up to 5, at a carrier found "
            f"by the search. McFadden and Smith (1984), load zone with ε = {USUAL_EPSILON:g}: BPFI -/+ f_r at "
            f"{predicted[1]:.3f} and -/+ 2 f_r at {predicted[2]:.3f} of BPFI. Issue 19 quotes the ball recordings' 2 BSF "
            f"at {ISSUE_BALL_HEIGHTS[0]:g}-{ISSUE_BALL_HEIGHTS[1]:g} x the local median: their heights are in the tables "
            "as measured, weak where they are weak.")


def write_parts_report(results: Sequence[PartResult], notes: Sequence[str], out_dir: Path) -> list[Path]:
    """``cwru_parts.md``, ``cwru_parts.html``, ``cwru_parts.json`` and one figure per case."""
    with report_bundle(out_dir, "CWRU inner-race and ball cases: line families against the recordings (envelope)",
                       "cwru_parts") as bundle:
        document = bundle.document
        for note in notes:
            document.paragraph(note)
        document.paragraph(_method_paragraph())
        document.heading("Models per case", 3)
        document.table(["set", "case", "part", "model", "status"], status_rows(results))
        goals = [row for r in results for row in goal_rows(r)]
        document.heading("Issue 19's goal on the inner race (every model that ran)", 3)
        if goals:
            document.table(GOAL_HEADER, goals)
        else:
            document.paragraph("No model ran on an inner-race case: the goal is not measured.")
        fidelities = [row for r in results for row in fidelity_rows(r)]
        if fidelities:
            document.heading("Between the models on each family (the first model that ran as reference)", 3)
            document.table(FIDELITY_HEADER, fidelities)
        balls = [row for r in results for row in ball_rows(r)]
        if balls:
            document.heading("Ball cases: each model's 2 BSF line beside the recording's", 3)
            document.table(BALL_HEADER, balls)
        document.heading("McFadden and Smith's load-zone sidebands over the carrier, by load distribution factor ε", 3)
        document.table(["ε", "BPFI -/+ f_r", "BPFI -/+ 2 f_r"],
                       [[f"{e:g}", *[f"{v:.3f}" for v in load_zone_sideband_ratios(e, (1, 2)).values()]] for e in EPSILONS])
        for r in results:
            document.heading(f"{r.case} ({r.part}, {r.case_set}): the family's lines", 3)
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


def run_cwru_parts(out_dir: Path, chosen: Chosen, axial_chosen: Chosen | None = None, workers: int | None = None,
                   cache_dir: Path | None = None, names: Sequence[str] = CWRU_PART_CASES,
                   recordings: dict[str, MeasuredRecording] | None = None, housing: Housing | None = None) -> list[Path]:
    """``comparisons.studies.cwru_parts.cross_check_parts`` and its report in ``out_dir``; returns the files written."""
    results, notes = cross_check_parts(chosen, axial_chosen, workers, cache_dir, names, recordings, housing)
    return write_parts_report(results, notes, Path(out_dir))
