"""CLI options of the measured source, generated from ``RecordingOptions`` (one option per field),
and ``--envelope-band``."""

from __future__ import annotations

import argparse
import dataclasses

from comparisons.recordings.recording import RecordingOptions
from comparisons.signals.spectra import DEFAULT_ENVELOPE_BAND_HZ

_NUMERIC_FIELDS = ("sampling_rate_hz", "shaft_speed_rpm")


def _envelope_band(text: str) -> tuple[float, float] | str:
    """``auto`` or ``LOW,HIGH`` in Hz with 0 < LOW < HIGH."""
    if text.strip().lower() == "auto":
        return "auto"
    try:
        low, high = (float(part) for part in text.split(","))
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected auto or LOW,HIGH in Hz (e.g. 2000,5000), got {text!r}") from None
    if not 0.0 < low < high:
        raise argparse.ArgumentTypeError(f"{text!r}: needs 0 < LOW < HIGH (Hz)")
    return (low, high)


def add_recording_options(parser: argparse.ArgumentParser) -> None:
    """``--measured FILE``, one option per ``RecordingOptions`` field, and ``--envelope-band``."""
    group = parser.add_argument_group("measured source")
    group.add_argument("--measured", metavar="FILE", help="a recording (CWRU or other .mat, .csv, .npy) as a further source")
    for field in dataclasses.fields(RecordingOptions):
        meta = field.metadata
        group.add_argument(meta["option"], dest=f"measured_{field.name}", default=None, choices=meta.get("choices"),
                           type=float if field.name in _NUMERIC_FIELDS else str, help=meta["help"])
    low, high = DEFAULT_ENVELOPE_BAND_HZ
    group.add_argument("--envelope-band", type=_envelope_band, default=DEFAULT_ENVELOPE_BAND_HZ, metavar="LOW,HIGH|auto",
                       help=f"envelope band of the comparison with the recording, Hz (default {low:g},{high:g}); auto: "
                            "the band of largest spectral kurtosis of each source (fast kurtogram, Antoni 2007)")


def recording_options(arguments: argparse.Namespace) -> RecordingOptions:
    """The ``RecordingOptions`` the user gave (defaults for the rest)."""
    given = {f.name: getattr(arguments, f"measured_{f.name}") for f in dataclasses.fields(RecordingOptions)}
    return RecordingOptions(**{name: value for name, value in given.items() if value is not None})
