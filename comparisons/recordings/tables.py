"""Plain files: CSV text (a named column, optional ``time_s`` column) and numpy ``.npy`` arrays.

Neither stores the shaft speed (``--measured-rpm`` is required) nor the unit (``--measured-unit``,
default m/s²); a CSV may carry its rate in a uniformly increasing ``time_s`` column.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from cases.errors import CaseError
from comparisons.recordings.recording import RawChannel, RecordingOptions, option_name

TIME_COLUMN = "time_s"


def _required(path: Path, options: RecordingOptions, name: str, unit_text: str, kind: str) -> float:
    value = getattr(options, name)
    if value is None:
        raise CaseError(f"{option_name(name)}: a {kind} recording ({path.name}) does not store it; give it in {unit_text} (> 0)")
    return value


def read_csv(path: Path, options: RecordingOptions) -> RawChannel:
    """One column of a CSV file (``--channel``; default the only signal column)."""
    speed_rpm = _required(path, options, "shaft_speed_rpm", "rpm", "CSV")
    try:
        with open(path, newline="", encoding="utf-8") as handle:
            rows = [row for row in csv.reader(handle) if row and any(cell.strip() for cell in row)]
    except (UnicodeDecodeError, csv.Error) as error:
        raise CaseError(f"--measured: {path.name} is not a UTF-8 CSV text file ({error.__class__.__name__})") from None
    if not rows:
        raise CaseError(f"--measured: {path.name} is empty")
    try:
        [float(cell) for cell in rows[0]]
        header = ["signal"] if len(rows[0]) == 1 else [TIME_COLUMN, "signal"]
    except ValueError:
        header, rows = [cell.strip() for cell in rows[0]], rows[1:]
    try:
        table = np.array([[float(cell) for cell in row] for row in rows], dtype=float)
    except ValueError as error:
        raise CaseError(f"--measured: {path.name} has a non-numeric value ({error})") from None
    if table.ndim != 2 or table.shape[1] != len(header) or len(table) < 2:
        raise CaseError(f"--measured: {path.name} must have {len(header)} numbers on every row and >= 2 rows")
    columns = dict(zip(header, table.T))
    signal_columns = [name for name in header if name != TIME_COLUMN]
    channel = options.channel
    if channel is None:
        if len(signal_columns) != 1:
            raise CaseError(f"{option_name('channel')}: {path.name} has several signal columns {signal_columns}; name one")
        channel = signal_columns[0]
    if channel not in signal_columns:
        raise CaseError(f"{option_name('channel')}: {channel!r} is not a column of {path.name}; allowed: {signal_columns}")
    rate_hz = _csv_rate_hz(path, columns.get(TIME_COLUMN), options.sampling_rate_hz)
    return RawChannel(columns[channel], rate_hz, speed_rpm, channel)


def _csv_rate_hz(path: Path, time_s: np.ndarray | None, sampling_rate_hz: float | None) -> float:
    option = option_name("sampling_rate_hz")
    if time_s is None:
        if sampling_rate_hz is None:
            raise CaseError(f"{option}: {path.name} has no {TIME_COLUMN} column; give the rate in Hz (> 0)")
        return sampling_rate_hz
    steps = np.diff(time_s)
    if not (np.all(steps > 0) and np.allclose(steps, steps.mean(), rtol=1e-6, atol=0.0)):
        raise CaseError(f"--measured: the {TIME_COLUMN} column of {path.name} is not uniformly increasing")
    from_time_hz = 1.0 / float(steps.mean())
    if sampling_rate_hz is not None and not math.isclose(from_time_hz, sampling_rate_hz, rel_tol=1e-6):
        raise CaseError(
            f"{option}: {sampling_rate_hz:g} Hz contradicts the {TIME_COLUMN} column of {path.name} ({from_time_hz:g} Hz)"
        )
    return from_time_hz


def read_npy(path: Path, options: RecordingOptions) -> RawChannel:
    """A 1-D ``.npy`` array, or one column (``--channel``, an index from 0) of a 2-D one."""
    rate_hz = _required(path, options, "sampling_rate_hz", "Hz", ".npy")
    speed_rpm = _required(path, options, "shaft_speed_rpm", "rpm", ".npy")
    try:
        array = np.load(path, allow_pickle=False)
    except (ValueError, OSError, EOFError) as error:
        raise CaseError(f"--measured: {path.name} is not a readable .npy array ({error})") from None
    if not (np.issubdtype(array.dtype, np.number) and np.isrealobj(array)) or array.ndim not in (1, 2):
        raise CaseError(
            f"--measured: {path.name} holds a {array.dtype} array of shape {array.shape}; allowed: real numbers, 1-D or 2-D"
        )
    if array.ndim == 1 or array.shape[1] == 1:
        if options.channel not in (None, "0"):
            raise CaseError(f"{option_name('channel')}: {options.channel!r} is not a column of {path.name}; allowed: 0")
        return RawChannel(array.ravel(), rate_hz, speed_rpm, "0")
    if options.channel not in [str(index) for index in range(array.shape[1])]:
        raise CaseError(
            f"{option_name('channel')}: {options.channel!r} is not a column of {path.name} (shape {array.shape}); "
            f"allowed: a column index 0 to {array.shape[1] - 1}"
        )
    return RawChannel(array[:, int(options.channel)], rate_hz, speed_rpm, options.channel)
