"""``load_measured``: read a recording with keyword options (the call the CLI and tests use).

The readers and their choice live in :mod:`comparisons.recordings.readers`, the recording and
its options in :mod:`comparisons.recordings.recording`; this re-exports what callers need.
"""

from __future__ import annotations

from pathlib import Path

from comparisons.recordings.matlab import CWRU_CHANNELS
from comparisons.recordings.readers import READERS, read_recording
from comparisons.recordings.recording import (
    STANDARD_GRAVITY_M_S2,
    MeasuredRecording,
    RecordingOptions,
)

__all__ = ["CWRU_CHANNELS", "READERS", "STANDARD_GRAVITY_M_S2", "MeasuredRecording", "RecordingOptions", "load_measured"]


def load_measured(
    path: Path | str,
    channel: str | None = None,
    shaft_speed_rpm: float | None = None,
    sampling_rate_hz: float | None = None,
    *,
    kind: str = "auto",
    variable: str | None = None,
    unit: str | None = None,
    direction: str = "x",
) -> MeasuredRecording:
    """One channel of a recording in m/s² (see :class:`RecordingOptions` for every option).

    ``channel``: CWRU 'DE' (default), 'FE' or 'BA'; a CSV column; a .npy column index.
    ``shaft_speed_rpm`` and ``sampling_rate_hz`` override what the file says; ``kind`` is
    'auto' (by content), 'cwru', 'mat', 'csv' or 'npy'; ``variable`` names the signal of a
    generic .mat; ``unit`` 'g' or 'm/s^2' (CWRU: g; others default m/s²); ``direction`` the model
    direction ('x' or 'y') the recording is compared with.
    """
    options = RecordingOptions(
        kind=kind,
        channel=channel,
        variable=variable,
        sampling_rate_hz=sampling_rate_hz,
        shaft_speed_rpm=shaft_speed_rpm,
        unit=unit,
        direction=direction,
    )
    return read_recording(path, options)
