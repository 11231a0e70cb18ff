"""Where a model meets a recording: which channel of the models is compared, and the envelope spectrum's
shape in the band beside the recording's (issue 18).

The figure draws every source of a cross-check's envelope comparison (the models on their recording
channel, and the recording) over 0 to ``SHAPE_LIMIT_ORDERS`` f_o, each against its own f_o (a model's
kinematic f_o, the recording's effective one, ``comparisons.agreement.sources``), so that the lines
n f_o of every source stand at n; each spectrum is divided by its source's largest compared line, so
the heights at n are the normalised signature the agreement metrics compare.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure

from cases.response import SENSOR, SHAFT
from comparisons.agreement.crosscheck import CrossCheck
from comparisons.agreement.metrics import normalised_signature
from comparisons.reports.bundle import Bundle
from comparisons.reports.crossfigures import COLOURS
from comparisons.reports.figures import figure_grid, peak_preserving_points

SHAPE_LIMIT_ORDERS = 5.5  # drawn up to 5.5 f_o: the lines 1..5 f_o and the floor between them
SHAPE_LOW_ORDERS = 0.05  # from 0.05 f_o (about 5 Hz on CWRU): the mean removed leaves nothing below

CHANNEL_TEXT = {SHAFT: "the shaft centre's acceleration", SENSOR: "the housing's accelerometer, cases.housing"}


def channel_text(channel: str, angle_deg: float | None = None) -> str:
    """A channel's name with what it measures (and its direction, if given)."""
    along = "" if angle_deg is None else f", along {angle_deg:g} deg"
    return f"the {channel} channel ({CHANNEL_TEXT.get(channel, 'a named channel of the response')}{along})"


def channel_sentence(check: CrossCheck) -> str:
    """Which channel the models are compared on, with each other and against the recording."""
    angles = {a for r in check.responses.values() for name, a in r.channel_angles_deg.items() if name == SENSOR}
    sensor_angle = angles.pop() if len(angles) == 1 else None
    between = channel_text(check.channel, sensor_angle if check.channel == SENSOR else None)
    sentence = f"Channel: the models are compared with each other on {between}"
    if check.envelope_channel is None:
        return sentence + "."
    against = " and ".join(channel_text(c, sensor_angle if c == SENSOR else None)
                           for c in check.envelope_channel.split("/"))
    note = ("" if check.envelope_channel == SENSOR or check.case.housing is None else
            " (a model without the housing's channel is compared on its shaft)")
    return f"{sentence}; against the recording on {against}{note}, through the same envelope."


def envelope_shape_figure(check: CrossCheck) -> Figure:
    """The envelope spectra of the models (on their recording channel) and of the recording along the
    recording's direction, each over its own f_o and normalised to its largest compared line, lines n f_o
    dashed and each source's normalised line heights marked; linear above, logarithmic below."""
    measured = next(s for s in check.envelope if s.measured)
    direction = next(iter(measured.lines))
    orders = check.case.agreement.orders
    figure, axes = figure_grid(2, 1, 11.0, 3.4)
    for colour, source in zip(COLOURS, check.envelope):
        f_o = source.fundamental_hz[direction]
        spectrum = peak_preserving_points(source.spectra[direction].band(SHAPE_LOW_ORDERS * f_o, SHAPE_LIMIT_ORDERS * f_o))
        lines = np.array([source.lines[direction].amplitude(n) for n in orders])
        scale = float(np.max(lines)) or 1.0
        label = f"{source.name} (f_o {f_o:.2f} Hz)"
        for axis in axes[:, 0]:
            axis.plot(spectrum.frequencies_hz / f_o, spectrum.amplitudes / scale, lw=0.8, color=colour, label=label)
            axis.plot(orders, normalised_signature(lines), "o", color=colour, ms=5, mfc="none")
    for axis in axes[:, 0]:
        for order in range(1, math.floor(SHAPE_LIMIT_ORDERS) + 1):
            axis.axvline(order, color="0.8", lw=0.6, ls="--", zorder=0)
        axis.set(xlim=(0.0, SHAPE_LIMIT_ORDERS), xlabel="frequency / f_o of the source",
                 ylabel="envelope / largest line")
    axes[0, 0].set(ylim=(0.0, 1.15))
    axes[1, 0].set_yscale("log")
    axes[0, 0].legend(fontsize=8)
    bands = sorted({b for s in check.envelope for b in s.envelope_band_hz.values()})
    band_text = ", ".join(f"{low:.0f}-{high:.0f} Hz" for low, high in bands)
    axes[0, 0].set_title(f"envelope spectra ({band_text}), models on the {check.envelope_channel} channel; "
                         f"circles: the lines {', '.join(str(n) for n in orders)} f_o")
    figure.suptitle(f"{check.case.name}: envelope shape beside the recording's ({direction})")
    return figure


def signature_differences(check: CrossCheck) -> dict[str, list[float]]:
    """Per model: |its normalised envelope line - the recording's| at each compared order, along the
    recording's direction (the envelope metric ``signature_difference`` holds only the reference model's)."""
    measured = next(s for s in check.envelope if s.measured)
    direction = next(iter(measured.lines))
    orders = check.case.agreement.orders

    def signature(source) -> np.ndarray:
        return normalised_signature(np.array([source.lines[direction].amplitude(n) for n in orders]))

    theirs = signature(measured)
    return {s.name: [float(v) for v in np.abs(signature(s) - theirs)] for s in check.envelope if not s.measured}


def difference_table(check: CrossCheck) -> tuple[list[str], list[list[str]], set[tuple[int, int]]]:
    """:func:`signature_differences` as a table, the lines above the case's signature tolerance marked."""
    orders = check.case.agreement.orders
    tolerance = check.case.agreement.signature_tolerance
    rows, marked = [], set()
    for r, (name, differences) in enumerate(signature_differences(check).items()):
        rows.append([name, str(check.envelope_channel), *[f"{v:.3f}" for v in differences], f"{max(differences):.3f}"])
        marked |= {(r, 2 + k) for k, v in enumerate(differences) if v > tolerance}
    header = ["model", "channel", *[f"{n} f_o" for n in orders], "largest"]
    return header, rows, marked


def add_envelope_shapes(bundle: Bundle, checks: Sequence[CrossCheck], level: int = 3) -> dict[str, str]:
    """Per check run with a recording: its channel sentence and :func:`envelope_shape_figure` in ``bundle``;
    returns each such case's models' channel against the recording (``CrossCheck.envelope_channel``)."""
    shown = [check for check in checks if check.envelope]
    if not shown:
        return {}
    bundle.document.heading("Envelope spectra beside the recordings'", level)
    for check in shown:
        bundle.document.paragraph(f"{check.case.name}: {channel_sentence(check)} Per line, |model - recording| of the "
                                  f"normalised envelope lines (marked: above {check.case.agreement.signature_tolerance:g}):")
        bundle.document.table(*difference_table(check))
        bundle.figure(f"{check.case.name}-envelope-shape", envelope_shape_figure(check),
                      f"{check.case.name}: envelope spectra of the models ({check.envelope_channel} channel) and the "
                      f"recording, normalised to each one's largest line, 0-{SHAPE_LIMIT_ORDERS:g} f_o")
    return {check.case.name: str(check.envelope_channel) for check in shown}
