"""The cross-check report: report.md, a self-contained report.html and summary.json in one folder."""

from __future__ import annotations

import json
import platform
from collections.abc import Sequence
from importlib import metadata
from pathlib import Path
from typing import Any

from cases.atomic_io import staged_folder, write_text_atomic
from cases.builtin import BUILTIN_CASES
from cases.parameters import paper_6205
from comparisons.agreement.metrics import MetricResult, all_passed
from comparisons.reports.crossfigures import (
    envelope_spectra_figure,
    line_bars_figure,
    overlay_spectra_figure,
    phase_orbits_figure,
    time_signals_figure,
)
from comparisons.agreement.crosscheck import CrossCheck
from comparisons.reports.document import Document
from comparisons.reports.figures import save_figure
from cases.lines import dominant_order
from comparisons.reports.model_outputs import write_model_outputs

FRAME_NOTE = (
    "Frame: angles from +x, the direction of the radial load and the centre of the load zone "
    "(the paper's 'lowest point', 0 deg), positive in the direction of cage rotation; x is the "
    "paper's 'horizontal', gravity acts on -y. Lines: single-sided amplitudes of the shaft-centre "
    "acceleration at exactly n f_o over a whole number of ball-pass periods after the transient, every "
    "source through the identical pipeline (anti-aliased resampling to a common rate, same cut, same "
    "window, same estimator). The first model is the reference of the agreement metrics."
)


def software_versions() -> dict[str, str]:
    """Versions of Python and of the packages that shape the numbers."""
    found = {"python": platform.python_version()}
    for name in ("bearing-xcheck", "numpy", "scipy", "numba", "matplotlib", "exudyn", "trimesh", "manifold3d"):
        try:
            found[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            found[name] = "not installed"
    return found


def _verdict(passed: bool | None) -> str:
    return {True: "pass", False: "FAIL", None: "reported"}[passed]


def _metric_rows(metrics: Sequence[MetricResult]) -> list[list[str]]:
    rows = []
    for m in metrics:
        reference = "" if m.reference_value is None else f"{m.reference_value:.4g}"
        tolerance = "" if m.tolerance is None else f"{m.tolerance:.4g}"
        order = "-" if m.order is None else f"{m.order} f_o"
        rows.append([m.case, m.source, m.direction, order, m.metric, f"{m.value:.4g}", reference, tolerance, _verdict(m.passed)])
    return rows


def _claims_rows(check: CrossCheck) -> list[list[str]]:
    claim = BUILTIN_CASES[check.case.name].paper_claim if check.case.name in BUILTIN_CASES else "(not a paper case)"
    rows = []
    for source in check.processed:
        shown = []
        for direction, lines in source.lines.items():
            amplitudes = ", ".join(f"{a:.3g}" for a in lines.amplitudes)
            shown.append(f"{direction}: {dominant_order(lines, among=check.case.agreement.orders)} f_o largest ({amplitudes} m/s²)")
        rows.append([source.name, claim, "; ".join(shown)])
    return rows


def _summary(checks: Sequence[CrossCheck], wall_time_s: float) -> dict[str, Any]:
    return {
        "passed": all(all_passed(check.metrics) for check in checks),
        "wall_time_s": wall_time_s,
        "software": software_versions(),
        "cases": [
            {
                "case": check.case.describe(),
                "passed": all_passed(check.metrics),
                "measured": check.measured_path,
                "sources": {
                    source.name: {
                        "mode": source.mode,
                        "orders": list(next(iter(source.lines.values())).orders),
                        "amplitude_m_s2": {d: [float(a) for a in lines.amplitudes] for d, lines in source.lines.items()},
                        "peak_frequency_hz": {d: [float(f) for f in peaks] for d, peaks in source.peak_frequencies_hz.items()},
                        "fundamental_hz": source.fundamental_hz,
                        "kinematic_fundamental_hz": source.nominal_fundamental_hz,
                        "wall_time_s": check.responses[source.name].wall_time_s if source.name in check.responses else None,
                        "settings": check.responses[source.name].settings if source.name in check.responses else {},
                    }
                    for source in [*check.processed, *[s for s in check.envelope if s.measured]]
                },
                "metrics": [m.as_dict() for m in check.metrics],
            }
            for check in checks
        ],
    }


def _case_figures(check: CrossCheck, out_dir: Path) -> list[tuple[Path, str]]:
    folder = Path("figures")
    figures = [
        ("spectra", overlay_spectra_figure(check), "overlay spectra of the models"),
        ("lines", line_bars_figure(check), "lines f_o..n f_o, absolute and normalised"),
        ("time", time_signals_figure(check), "acceleration time signals"),
        ("phase", phase_orbits_figure(check), "phase trajectories and shaft-centre orbits"),
    ]
    if check.envelope:
        figures.append(("envelope", envelope_spectra_figure(check), "envelope spectra with the recording"))
        figures.append(("envelope-lines", line_bars_figure(check, envelope=True), "envelope lines with the recording"))
    written = []
    for kind, figure, caption in figures:
        relative = folder / f"{check.case.name}-{kind}.png"
        save_figure(figure, out_dir / relative)
        written.append((relative, f"{check.case.name}: {caption}"))
    return written


def write_cross_check_report(checks: Sequence[CrossCheck], out_dir: Path, wall_time_s: float) -> list[Path]:
    """Write figures, each run's own files, report.md, report.html and summary.json into ``out_dir``
    (all staged first: a failure half-way leaves ``out_dir`` as it was)."""
    with staged_folder(out_dir) as stage:
        document = Document("Cross-fidelity verification report")
        overall = all(all_passed(check.metrics) for check in checks)
        document.paragraph(FRAME_NOTE)
        document.paragraph(f"Overall: {'PASS' if overall else 'FAIL'}; total wall time {wall_time_s:.1f} s.")
        document.heading("Summary")
        summary_rows = []
        for check in checks:
            for m in check.metrics:
                if m.metric in ("dominant_order", "envelope_dominant_order") or m.passed is False:
                    summary_rows.append(_metric_rows([m])[0])
        document.table(["case", "source", "dir", "line", "metric", "value", "reference", "tolerance", "verdict"], summary_rows)
        for check in checks:
            document.heading(check.case.name)
            defects = ", ".join(f"{d.angle_deg:.4g} deg ({d.width_m * 1e3:.3g} x {d.depth_m * 1e3:.3g} mm)" for d in check.case.defects)
            document.paragraph(
                f"Defects: {defects or 'none'}; f_o = {check.case.outer_race_frequency_hz:.3f} Hz; "
                f"shaft {check.case.operating.shaft_speed_rpm:.1f} rpm; radial load {check.case.operating.radial_load_n:g} N."
                + (f" Recording: {check.measured_path}." if check.measured_path else "")
            )
            document.heading("The paper's claim and what each model shows", 3)
            document.table(["source", "paper", "this run"], _claims_rows(check))
            document.heading("Every metric", 3)
            document.table(["case", "source", "dir", "line", "metric", "value", "reference", "tolerance", "verdict"], _metric_rows(check.metrics))
            document.heading("Wall times", 3)
            document.table(["source", "wall time (s)", "settings"],
                           [[label, f"{r.wall_time_s:.2f}", json.dumps(r.settings)] for label, r in check.responses.items()])
            for relative, caption in _case_figures(check, stage):
                document.image(relative, caption)
            for label, response in check.responses.items():
                write_model_outputs(response, check.case, stage / check.case.name / label, figures=False)
        document.heading("Parameters and their sources")
        document.table(["parameter", "source"], [[k, v] for k, v in paper_6205().sources.items()])
        document.heading("Software")
        document.table(["package", "version"], [[k, v] for k, v in software_versions().items()])
        write_text_atomic(stage / "report.md", document.to_markdown())
        write_text_atomic(stage / "report.html", document.to_html(stage))
        write_text_atomic(stage / "summary.json", json.dumps(_summary(checks, wall_time_s), indent=2) + "\n")
    return [out_dir / p for p in (*document.images(), "report.md", "report.html", "summary.json")]
