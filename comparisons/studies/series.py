"""The paper's Section 4 series with every model side by side: phase trajectories, orbits,
frequency waterfalls (Figs. 19, 31, 37) and a table of the paper's claims against each model."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure

from cases.builtin import BUILTIN_CASES, series_cases
from cases.case import Case
from cases.errors import CaseError
from cases.lines import LineAmplitudes, dominant_order
from cases.response import Response
from comparisons.agreement.explain import explain
from comparisons.reports.bundle import report_bundle
from comparisons.reports.figures import phase_and_orbit_figure, plt
from comparisons.runs.executor import run_jobs
from comparisons.runs.specs import ModelSpec
from comparisons.signals.response_lines import response_lines
from comparisons.signals.spectra import amplitude_spectrum

STUDIES = ("defect-number", "distribution", "interval", "width")
WATERFALL_ORDERS = 6


@dataclass(frozen=True)
class StudyRow:
    """One case of a series through one model, with the paper's stated main order."""

    case: Case
    source: str
    response: Response
    lines: dict[str, LineAmplitudes]
    stated_order: int | None

    @property
    def model_order(self) -> int:
        return dominant_order(self.lines["x"], among=(1, 2, 3))

    @property
    def verdict(self) -> str:
        if self.stated_order is None:
            return "no spectral claim"
        return "agree" if self.model_order == self.stated_order else "disagree"


def waterfall_figure(series: str, source: str, rows: Sequence[StudyRow]) -> Figure:
    """Amplitude over frequency of the x acceleration for each case, cases stacked front to back."""
    figure = plt.figure(figsize=(11, 6), constrained_layout=True)
    axis = figure.add_subplot(projection="3d")
    for index, row in enumerate(rows):
        f_o = row.case.outer_race_frequency_hz
        spectrum = amplitude_spectrum(row.response.ax_m_s2, row.response.sampling_rate_hz, row.case.simulation.transient_s)
        band = spectrum.band(0.0, (WATERFALL_ORDERS + 0.5) * f_o)
        axis.plot(band.frequencies_hz, np.full_like(band.frequencies_hz, index), band.amplitudes, lw=0.8)
    axis.set_yticks(range(len(rows)), [row.case.name for row in rows], fontsize=7)
    axis.set(xlabel="frequency (Hz)", zlabel="|A_x| (m/s²)", title=f"{series}: frequency waterfall, {source}")
    axis.view_init(elev=25, azim=-70)
    return figure


def run_study(
    series: str,
    specs: Sequence[ModelSpec],
    cache_dir: Path | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> list[StudyRow]:
    """Every case of the series through every model (cached, on the executor)."""
    if series not in STUDIES:
        raise CaseError(f"study: unknown study {series!r}; allowed: {list(STUDIES)}")
    cases = series_cases(series)
    jobs = [(spec, case) for case in cases for spec in specs]
    responses = run_jobs(jobs, cache_dir, workers, scheduler, progress).responses
    return [
        StudyRow(case, spec.label, response, response_lines(response, case), BUILTIN_CASES[case.name].paper_main_order)
        for (spec, case), response in zip(jobs, responses)
    ]


def _row_cells(row: StudyRow) -> list[str]:
    amplitudes = ", ".join(f"{a:.3g}" for a in row.lines["x"].amplitudes[:3])
    stated = "-" if row.stated_order is None else f"{row.stated_order} f_o"
    reason = explain(row.case, row.model_order, row.stated_order) if row.verdict == "disagree" else ""
    return [row.case.name, BUILTIN_CASES[row.case.name].paper_claim, stated, row.source,
            f"{row.model_order} f_o ({amplitudes} m/s²)", row.verdict, reason]


def write_study_report(series: str, rows: Sequence[StudyRow], out_dir: Path) -> list[Path]:
    """Figures per case and model, a waterfall per model, and study.md / study.html / study.json
    (staged: a failure half-way leaves ``out_dir`` as it was)."""
    with report_bundle(out_dir, f"Study: {series}", "study") as bundle:
        document = bundle.document
        document.paragraph(
            "Paper: Li et al. 2022, Section 4. Dominant order: the largest of the x-acceleration lines at "
            "f_o, 2f_o, 3f_o after the transient. Where the model and the paper disagree, the reason column gives "
            "what the physics of the case tells (computed from its static load zone, defect spacing and contact resonance)."
        )
        document.table(["case", "paper", "paper's main order", "model", "model (x: f_o, 2f_o, 3f_o)", "verdict", "reason"],
                       [_row_cells(row) for row in rows])
        sources = list(dict.fromkeys(row.source for row in rows))
        for source in sources:
            waterfall = waterfall_figure(series, source, [r for r in rows if r.source == source])
            bundle.figure(f"{series}-{source}-waterfall", waterfall,
                          f"{series}: frequency waterfall ({source})")
        for row in rows:
            bundle.figure(f"{row.case.name}-{row.source}-phase", phase_and_orbit_figure(row.response, row.case),
                          f"{row.case.name}: phase trajectories and orbit ({row.source})")
        bundle.summary = [
            {"case": row.case.name, "source": row.source, "stated_order": row.stated_order,
             "model_order": row.model_order, "verdict": row.verdict,
             "amplitude_m_s2": {d: [float(a) for a in lines.amplitudes] for d, lines in row.lines.items()}}
            for row in rows
        ]
    return bundle.written
