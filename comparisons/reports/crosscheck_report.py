"""The cross-check report: report.md, a self-contained report.html and summary.json in one folder."""

from __future__ import annotations

import json
import math
import platform
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from cases.builtin import BUILTIN_CASES
from cases.case import Case
from cases.lines import dominant_order
from cases.parameters import paper_6205
from cases.registry import package_versions
from comparisons.agreement.crosscheck import CrossCheck
from comparisons.agreement.metrics import MetricResult, all_passed, normalised_signature
from comparisons.agreement.sources import ProcessedSource, recording_channel
from comparisons.reports.bundle import Bundle, report_bundle
from comparisons.reports.crossfigures import (
    line_bars_figure,
    overlay_spectra_figure,
    phase_orbits_figure,
    time_signals_figure,
)
from comparisons.reports.envelope_shape import SHAPE_LIMIT_ORDERS, channel_sentence, envelope_shape_figure
from comparisons.reports.model_outputs import write_model_outputs
from comparisons.signals.spectra import DEFAULT_ENVELOPE_BAND_HZ

FRAME_NOTE = (
    "Frame: angles from +x, the direction of the radial load and the centre of the load zone "
    "(the paper's 'lowest point', 0 deg), positive in the direction of cage rotation; x is the "
    "paper's 'horizontal', gravity acts on -y. Lines: single-sided amplitudes of the acceleration of the "
    "channel each case names (shaft: the shaft centre, along x and y; sensor: the housing's accelerometer) "
    "at exactly n f_o over a whole number of ball-pass periods after the transient, every "
    "source through the identical pipeline (anti-aliased resampling to a common rate, same cut, same "
    "window, same estimator). The first model is the reference of the agreement metrics."
)


def software_versions() -> dict[str, str]:
    """Versions of Python and of the packages that shape the numbers."""
    return {"python": platform.python_version(),
            **package_versions("bearing-xcheck", "numpy", "scipy", "numba", "matplotlib", "exudyn", "trimesh", "manifold3d")}


def _verdict(passed: bool | None) -> str:
    return {True: "pass", False: "FAIL", None: "reported"}[passed]


METRIC_HEADER = ["case", "source", "dir", "line", "metric", "value", "reference", "tolerance", "verdict"]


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
            largest = dominant_order(lines, among=check.case.agreement.orders)
            shown.append(f"{direction}: {largest} f_o largest ({amplitudes} m/s²)")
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
                "measured": check.recording,
                "channel": check.channel,
                "envelope_channel": check.envelope_channel,
                "sources": {
                    source.name: {
                        "mode": source.mode,
                        "orders": list(next(iter(source.lines.values())).orders),
                        "amplitude_m_s2": {d: [float(a) for a in lines.amplitudes] for d, lines in source.lines.items()},
                        "peak_frequency_hz": {d: [float(f) for f in peaks] for d, peaks in source.peak_frequencies_hz.items()},
                        "fundamental_hz": source.fundamental_hz,
                        "kinematic_fundamental_hz": source.nominal_fundamental_hz,
                        "envelope_band_hz": {d: list(b) for d, b in source.envelope_band_hz.items()},
                        "wall_time_s": check.responses[source.name].wall_time_s if source.name in check.responses else None,
                        "settings": check.responses[source.name].settings if source.name in check.responses else {},
                    }
                    for source in [*check.processed, *[s for s in check.envelope if s.measured]]
                },
                "metrics": [m.as_dict() for m in check.metrics],
                "fixed_band_passed": check.fixed_band_passed,
            }
            for check in checks
        ],
    }


def _case_figures(check: CrossCheck) -> list[tuple[str, Figure, str]]:
    figures = [
        ("spectra", overlay_spectra_figure(check), "overlay spectra of the models"),
        ("lines", line_bars_figure(check), "lines f_o..n f_o, absolute and normalised"),
        ("time", time_signals_figure(check), "acceleration time signals"),
        ("phase", phase_orbits_figure(check), "phase trajectories and shaft-centre orbits"),
    ]
    if check.envelope:
        figures.append(("envelope", envelope_shape_figure(check),
                        f"envelope spectra beside the recording's ({check.envelope_channel} channel), normalised, "
                        f"0-{SHAPE_LIMIT_ORDERS:g} f_o"))
        figures.append(("envelope-lines", line_bars_figure(check, envelope=True), "envelope lines with the recording"))
    return [(f"{check.case.name}-{kind}", figure, f"{check.case.name}: {caption}") for kind, figure, caption in figures]


def _lines_table(check: CrossCheck, sources: Sequence[ProcessedSource], direction: str,
                 envelope: bool) -> tuple[list[str], list[list[str]], set[tuple[int, int]]]:
    """Every source's lines at the compared orders side by side: amplitude and normalised signature
    (with random slip: band amplitudes, and the exact lines beside them).

    A cell is marked where a metric of that source, direction and line failed (a failing
    dominant order marks the source's whole row of signatures).
    """
    orders = check.case.agreement.orders
    unit = "(envelope)" if envelope else "(m/s²)"
    banded = any(direction in source.exact_lines for source in sources)
    kind = "band " if banded else ""
    header = ["source", *[f"{kind}{n} f_o {unit}" for n in orders], *[f"{n} f_o norm." for n in orders],
              *([f"exact {n} f_o" for n in orders] if banded else []), "dominant"]
    failed = [m for m in check.metrics if m.passed is False and m.direction == direction
              and m.metric.startswith("envelope_") == envelope]
    rows, marked = [], set()
    for r, source in enumerate(sources):
        lines = source.lines[direction]
        signature = normalised_signature(np.array([lines.amplitude(n) for n in orders]))
        exact = [f"{source.exact_lines[direction].amplitude(n):.4g}" for n in orders] if banded else []
        rows.append([source.name, *[f"{lines.amplitude(n):.4g}" for n in orders], *[f"{v:.3f}" for v in signature],
                     *exact, f"{dominant_order(lines, among=orders)} f_o"])
        for m in failed:
            if m.source != source.name:
                continue
            if m.order in orders:
                index = orders.index(m.order)
                marked |= {(r, 1 + index), (r, 1 + len(orders) + index)}
            else:
                marked.add((r, len(header) - 1))
    return header, rows, marked



def _load_state_sentence(case: Case) -> str:
    """The axial load and clearance, and the loaded contact angle every f_o of the case is taken at (if set)."""
    if case.operating.axial_load_n == 0.0 and case.geometry.diametral_clearance_m == 0.0:
        return ""
    return (f" Axial load {case.operating.axial_load_n:g} N, diametral clearance "
            f"{case.geometry.diametral_clearance_m * 1e6:g} µm: f_o at the loaded contact angle "
            f"{math.degrees(case.contact_angle_rad):.2f} deg.")


def _compared_channels(check: CrossCheck, response) -> dict[str, str]:
    """lines.json's ``compared_on``: the channel this run is compared on with the other models and, with a
    recording, against it."""
    channels = {"models": check.channel}
    if check.recording:
        channels["recording"] = recording_channel(response)
    return channels


def _case_section(bundle: Bundle, check: CrossCheck) -> None:
    document = bundle.document
    document.heading(check.case.name)
    passed = all_passed(check.metrics)
    failures = [m for m in check.metrics if m.passed is False]
    document.banner(f"{check.case.name}: " + ("every metric agrees" if passed else
                    f"{len(failures)} metric(s) fail: " + "; ".join(m.describe() for m in failures[:3])
                    + (" ..." if len(failures) > 3 else "")), passed)
    defects = "; ".join(d.label() for d in check.case.defects)
    document.paragraph(
        f"Defects: {defects or 'none'}; f_o = {check.case.outer_race_frequency_hz:.3f} Hz; "
        f"shaft {check.case.operating.shaft_speed_rpm:.1f} rpm; radial load {check.case.operating.radial_load_n:g} N."
        + _load_state_sentence(check.case)
        + (f" Recording: {check.recording}." if check.recording else "")
    )
    document.paragraph(channel_sentence(check))
    for direction in check.directions:
        document.heading(f"Lines along {direction}" if direction in ("x", "y") else f"Lines of the {direction} channel", 3)
        document.table(*_lines_table(check, check.processed, direction, envelope=False))
    if check.envelope:
        direction = next(d for s in check.envelope if s.measured for d in s.lines)
        document.heading(f"Envelope lines (with the recording, along {direction}; models on the "
                         f"{check.envelope_channel} channel)", 3)
        document.table(*_lines_table(check, check.envelope, direction, envelope=True))
        bands = "; ".join(f"{s.name} ({d}) {b[0]:.0f}-{b[1]:.0f} Hz" for s in check.envelope
                          for d, b in s.envelope_band_hz.items())
        document.paragraph(f"Envelope bands: {bands}." + (
            "" if check.fixed_band_passed is None else
            f" With the fixed {DEFAULT_ENVELOPE_BAND_HZ[0]:.0f}-{DEFAULT_ENVELOPE_BAND_HZ[1]:.0f} Hz band the envelope "
            f"metrics would {'pass' if check.fixed_band_passed else 'fail'}: the chosen bands "
            + ("leave the verdict unchanged." if check.fixed_band_passed == all_passed(
                [m for m in check.metrics if m.metric.startswith("envelope_")]) else "change the verdict.")))
    document.heading("The paper's claim and what each model shows", 3)
    document.table(["source", "paper", "this run"], _claims_rows(check))
    for name, figure, caption in _case_figures(check):
        bundle.figure(name, figure, caption)
    details = document.details(f"{check.case.name}: every metric, run settings and wall times")
    details.table(METRIC_HEADER, _metric_rows(check.metrics))
    details.table(["source", "wall time (s)", "setting", "value"],
                  [[label, f"{r.wall_time_s:.2f}", key, json.dumps(value)] for label, r in check.responses.items()
                   for key, value in r.settings.items()])
    for label, response in check.responses.items():
        written = write_model_outputs(response, check.case, bundle.stage / check.case.name / label, figures=False,
                                      compared_channels=_compared_channels(check, response))
        bundle.files += [path.relative_to(bundle.stage) for path in written]


def write_cross_check_report(checks: Sequence[CrossCheck], out_dir: Path, wall_time_s: float) -> list[Path]:
    """Write figures, each run's own files, report.md, report.html and summary.json into ``out_dir``
    (all staged first: a failure half-way leaves ``out_dir`` as it was)."""
    with report_bundle(out_dir, "Cross-fidelity verification report", "report", "summary.json") as bundle:
        document = bundle.document
        overall = all(all_passed(check.metrics) for check in checks)
        failing = [check.case.name for check in checks if not all_passed(check.metrics)]
        document.banner(
            f"{len(checks) - len(failing)} of {len(checks)} case(s) agree across "
            f"{', '.join(dict.fromkeys(s.name for c in checks for s in c.processed))}"
            + (f"; failing: {', '.join(failing)}" if failing else "") + f"; total wall time {wall_time_s:.1f} s.",
            overall,
        )
        document.paragraph(FRAME_NOTE)
        for check in checks:
            _case_section(bundle, check)
        parameters = document.details("Parameters and their sources")
        parameters.table(["parameter", "source"], [[k, v] for k, v in paper_6205().sources.items()])
        software = document.details("Software")
        software.table(["package", "version"], [[k, v] for k, v in software_versions().items()])
        bundle.summary = _summary(checks, wall_time_s)
    return bundle.written
