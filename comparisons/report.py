"""The main job's report: validation cases through every model, lines tabled, figures linked."""

from __future__ import annotations

import platform
from collections.abc import Sequence
from dataclasses import dataclass
from importlib import metadata
from pathlib import Path

from cases.atomic_io import write_text_atomic
from cases.builtin import BUILTIN_CASES
from cases.case import Case
from cases.parameters import paper_6205
from cases.response import Response
from comparisons.analysis import response_lines
from comparisons.lines import LineAmplitudes, dominant_order
from comparisons.outputs import write_model_outputs

FRAME_NOTE = (
    "Frame: angles from +x, the direction of the radial load and the centre of the load zone "
    "(the paper's 'lowest point', 0 deg), positive in the direction of cage rotation; x is the "
    "paper's 'horizontal'. Lines are single-sided amplitudes of the shaft-centre acceleration at "
    "exactly n f_o over a whole number of ball-pass periods after the transient."
)


@dataclass(frozen=True)
class ModelRun:
    """One model's response to one case, with its lines along x and y."""

    case: Case
    response: Response
    lines: dict[str, LineAmplitudes]


def run_entry(case: Case, response: Response) -> ModelRun:
    return ModelRun(case, response, response_lines(response, case))


def _versions() -> list[str]:
    names = ["bearing-xcheck", "numpy", "scipy", "numba", "matplotlib", "exudyn", "trimesh"]
    found = [f"Python {platform.python_version()}"]
    for name in names:
        try:
            found.append(f"{name} {metadata.version(name)}")
        except metadata.PackageNotFoundError:
            found.append(f"{name} (not installed)")
    return found


def _lines_table(runs: Sequence[ModelRun]) -> list[str]:
    orders = runs[0].lines["x"].orders
    header = "| model | dir | " + " | ".join(f"{n} f_o (m/s²)" for n in orders) + " | dominant of 1-3 |"
    rows = [header, "|" + "---|" * (len(orders) + 3)]
    for run in runs:
        for direction, lines in run.lines.items():
            values = " | ".join(f"{a:.4g}" for a in lines.amplitudes)
            rows.append(f"| {run.response.model} | {direction} | {values} | {dominant_order(lines)} f_o |")
    return rows


def _parameter_table() -> list[str]:
    rows = ["| parameter | source |", "|---|---|"]
    rows += [f"| {name} | {source} |" for name, source in paper_6205().sources.items()]
    return rows


def write_report(runs_by_case: dict[str, list[ModelRun]], out_dir: Path) -> Path:
    """Write each run's files into ``out_dir/<case>/<model>/`` and ``out_dir/report.md``."""
    lines = ["# Cross-fidelity report", "", FRAME_NOTE, ""]
    for case_name, runs in runs_by_case.items():
        case = runs[0].case
        claim = BUILTIN_CASES[case_name].paper_claim if case_name in BUILTIN_CASES else "(not a paper case)"
        defects = ", ".join(f"{d.angle_deg:.4g} deg" for d in case.defects) or "none"
        lines += [
            f"## {case_name}",
            "",
            f"Defects at {defects}; f_o = {case.outer_race_frequency_hz:.3f} Hz. Paper: {claim}.",
            "",
            *_lines_table(runs),
            "",
        ]
        for run in runs:
            folder = Path(case_name) / run.response.model
            write_model_outputs(run.response, case, out_dir / folder)
            lines += [
                f"**{run.response.model}** (wall time {run.response.wall_time_s:.2f} s):",
                "",
                f"![time and spectrum]({(folder / 'time_spectrum.png').as_posix()})",
                f"![phase and orbit]({(folder / 'phase_orbit.png').as_posix()})",
                "",
            ]
    lines += ["## Parameters and their sources", "", *_parameter_table(), ""]
    lines += ["## Software", "", *[f"- {v}" for v in _versions()], ""]
    return write_text_atomic(out_dir / "report.md", "\n".join(lines))
