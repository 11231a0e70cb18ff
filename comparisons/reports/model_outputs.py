"""What one model run leaves in its output folder: response.npz, lines.json and figures."""

from __future__ import annotations

import json
from pathlib import Path

from cases.atomic_io import write_text_atomic
from cases.case import Case
from cases.response import Response
from comparisons.reports.figures import phase_and_orbit_figure, save_figure, time_and_spectrum_figure
from comparisons.signals.response_lines import lines_document, response_lines


def write_model_outputs(response: Response, case: Case, out_dir: Path, figures: bool = True,
                        compared_channels: dict[str, str] | None = None) -> list[Path]:
    """Write the run's files into ``out_dir`` (each atomically; other files are left alone).

    Everything is computed before the first file is written, so a failure leaves nothing.
    ``figures=False`` writes only response.npz and lines.json (a report draws its own figures).
    ``compared_channels``: in a report, the channel the run was compared on (``{"models": "shaft",
    "recording": "sensor"}``), written to lines.json as ``compared_on``.
    """
    document = lines_document(response, case, response_lines(response, case))
    if compared_channels:
        document["compared_on"] = dict(compared_channels)
    figures = {
        "time_spectrum.png": time_and_spectrum_figure(response, case),
        "phase_orbit.png": phase_and_orbit_figure(response, case),
    } if figures else {}
    out_dir.mkdir(parents=True, exist_ok=True)
    written = [response.save_npz(out_dir / "response.npz")]
    written.append(write_text_atomic(out_dir / "lines.json", json.dumps(document, indent=2) + "\n"))
    written += [save_figure(figure, out_dir / name) for name, figure in figures.items()]
    return written
